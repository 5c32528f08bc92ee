"""The fast lane of a JSON-lines runner: the common line shape read by a shortcut, all else by :func:`record`.

Nearly every line of a batch is one JSON object holding the input keys (``p, q, r, a, b``) and
perhaps an ``id``, each once, with plain values.  :func:`parse` reads such a line with the C JSON
scanner alone (no per-pair hook, no nesting scan) and returns the object exactly as
:func:`p3p_classify.io.jsonl.record` would have parsed it -- or None at the least doubt, and the
caller takes :func:`~p3p_classify.io.jsonl.record` (the general path, whose output is the
reference).  The lane decides nothing about the numbers: they stay the JSON tokens ``record``
sees (number text, or strings), read by the same :func:`~p3p_classify.io.jsonl.exact_value`;
the output object is built by the same :func:`~p3p_classify.io.jsonl.merge` and
:func:`~p3p_classify.io.jsonl.echo`.  What the lane shortcuts is only what cannot happen on its
shape: duplicate keys, nesting, NaN/Infinity, undecodable bytes, missing keys, key clashes.
The simplest spellings of a number ("-3/7", "12") are read directly (:func:`exact_values`), and
a result of the certified fast path is written from a template (:func:`result_text`) instead of
through its dictionary; everything about the result itself comes from the engine, unchanged.

A line takes the lane when all of these hold (else None):

* it is decoded text (not a line that failed UTF-8) without a backslash (so no escapes: every
  ``"`` of the line opens or closes a string);
* the C scanner reads it as a JSON object (a BOM, a blank line, bad JSON: an exception, so None);
* its keys are the input keys, each present, plus at most the ``optional`` ones;
* input keys hold a JSON number or a string; optional keys a number, a string, true, false or null
  (NaN/Infinity, arrays, objects: None);
* the line holds exactly two ``"`` per key and per string value: no key occurs twice (a repeated
  key that the scanner folded into one would add its quotes).

>>> parse('{"p": 1, "q": "1/2", "r": 0, "a": 2, "b": 3, "id": 7}', ("p", "q", "r", "a", "b"))["q"]
'1/2'
>>> parse('{"p": 1, "p": 2, "q": 0, "r": 0, "a": 2, "b": 3}', ("p", "q", "r", "a", "b")) is None
True
"""
from __future__ import annotations

import json
import re

from flint import fmpq

from p3p_classify.io.jsonl import _ENCODE, RawJSON, _NonFinite, _Number, echo, exact_value, merge

__all__ = ["parse", "exact_values", "answer", "result_text", "echo_text"]

#: the scanner of :func:`p3p_classify.io.jsonl.record` (the same number and constant hooks), minus
#: its per-pair duplicate check, which :func:`parse` replaces by counting quotes
_DECODER = json.JSONDecoder(parse_float=_Number, parse_int=_Number, parse_constant=_NonFinite)
_DECODE, _SCAN = _DECODER.decode, _DECODER.scan_once

_NUMBER_OR_TEXT = (str, _Number)
_PLAIN = (str, _Number, bool, type(None))


def parse(line, input_keys: tuple, optional: tuple = ("id",)) -> dict | None:
    """The object of a line of the common shape (see the module docstring), or None (take ``record``)."""
    if type(line) is not str or "\\" in line:
        return None
    try:
        if line[:1] == "{" and line[-1:] == "}":        # no space around: the scanner alone
            obj, end = _SCAN(line, 0)
            if end != len(line):
                return None
        else:
            obj = _DECODE(line)
    except Exception:               # not JSON (also a BOM, a blank line, deep nesting): record says why
        return None
    if type(obj) is not dict:
        return None
    strings, present = len(obj), 0
    for k, v in obj.items():
        t = type(v)
        if k in input_keys:
            if t not in _NUMBER_OR_TEXT:
                return None
            present += 1
        elif k in optional:
            if t not in _PLAIN:
                return None
        else:
            return None
        if t is str:
            strings += 1
    if present != len(input_keys) or line.count('"') != 2 * strings:
        return None
    return obj


#: the simplest spellings of a rational: an integer, or a fraction with positive denominator, no
#: leading zeros, signs or spaces, at most 100 digits each (far inside the input size limit)
_SIMPLE = re.compile(r"-?[1-9][0-9]{0,99}/[1-9][0-9]{0,99}|-?(?:0|[1-9][0-9]{0,99})", re.ASCII)


def exact_values(obj: dict, keys: tuple) -> tuple:
    """``tuple(exact_value(obj[k], k) for k in keys)`` for an object from :func:`parse`: the simplest
    spellings read directly (the same fmpq), every other one by :func:`~p3p_classify.io.jsonl.exact_value`."""
    out = []
    for k in keys:
        v = obj[k]
        if _SIMPLE.fullmatch(v):
            num, _, den = v.partition("/")
            out.append(fmpq(int(num), int(den)) if den else fmpq(int(num)))
        else:
            out.append(exact_value(v, k))
    return tuple(out)


def answer(obj: dict, out: dict, input_keys: tuple, reserved=()) -> dict | None:
    """The output object of a lane line whose computation gave ``out`` (the result keys; no error):
    what :func:`~p3p_classify.io.jsonl.record` returns for it.  None when an echoed key clashes with
    an output key (record reports the clash)."""
    echoed = {k: echo(v) for k, v in obj.items() if k not in input_keys}
    for k in echoed:
        if k in out or k in reserved or k == "error":
            return None
    out["error"] = None
    return merge(echoed, out, reserved)


# ---- the output line of a fast-path result, from a template --------------------------------------

_STR = json.encoder.c_encode_basestring_ascii or json.encoder.py_encode_basestring_ascii


def _encoder():
    """``json.dumps`` of engine values (no NaN, nothing circular) without the per-call set-up of
    ``json.dumps``: the C encoder built once -- checked to give ``json.dumps``'s bytes, else ``_ENCODE``."""
    try:
        encode = json.encoder.c_make_encoder(None, json.JSONEncoder().default, json.encoder.c_encode_basestring_ascii,
                                             None, ": ", ", ", False, False, False)

        def enc(value):
            return "".join(encode(value, 0))
        sample = {"a": [1, -2, None, True, False, "\u00e9\"x"], "b": {"c": 10 ** 30, "d": []}, "e": "", "f": 0.5}
        return enc if enc(sample) == _ENCODE(sample) else _ENCODE
    except Exception:               # no C encoder, or another signature
        return _ENCODE


_ENC = _encoder()
#: the text of the head of a result (components ... curves), per (components, sets, counts)
_HEADS: dict = {}
#: per number of digits: whether :func:`result_text` gave its reference's bytes on the first result
_CHECKED: dict = {}


def result_text(res, digits: int, reference) -> str | None:
    """The text of ``dumps(merge({}, {**reference(res, digits), "error": None}))`` after its opening
    brace, for a result of the certified fast path (no curve of solutions); ``reference`` is
    :func:`p3p_classify.io.report.result_to_dict`, the format.  None when ``res`` has another shape.

    The head (components ... curves) is a template per classification, the solutions are written
    here, the tail (vanishing ... error) is one call of the C encoder.  The first result of a
    process (per ``digits``) is also written from ``reference`` and compared: if the format has
    changed under the template, every later call returns None (the caller takes the general path)."""
    if res.infinite or res.curves:
        return None
    n_complex, n_real = res.n_complex, res.n_real
    if type(n_complex) is not int or type(n_real) is not int:
        return None
    key = (tuple(res.components), tuple(res.triangular_sets), n_complex, n_real)
    head = _HEADS.get(key)
    if head is None:
        head = (f'"components": {_ENC(key[0])}, "triangular_sets": {_ENC(key[1])}, '
                f'"n_complex": {n_complex}, "n_real": {n_real}, "infinite": false, "curves": [], "solutions": [')
        if len(_HEADS) < 4096:
            _HEADS[key] = head
    sols = []
    for pt in res.solutions:
        xs, ys = pt.digits(digits)
        m = pt.multiplicity
        if type(m) is not int or type(xs) is not str or type(ys) is not str:
            return None
        sols.append(f'{{"x": {_STR(xs)}, "y": {_STR(ys)}, "multiplicity": {m}}}')
    tail = _ENC({"vanishing": res.vanishing, "realizable": res.realizable, "table1": res.table1,
                 "warnings": res.warnings, "error": None})
    text = f'{head}{", ".join(sols)}], {tail[1:]}'
    ok = _CHECKED.get(digits)
    if ok is None:
        ok = _CHECKED[digits] = _ENCODE(merge({}, {**reference(res, digits), "error": None})) == "{" + text
    return text if ok else None


def echo_text(obj: dict, input_keys: tuple) -> str:
    """The opening brace and the echoed keys of a lane line (each followed by ``, ``), as
    :func:`~p3p_classify.io.jsonl.merge` and :func:`~p3p_classify.io.jsonl.dumps` write them."""
    text = "{"
    for k, v in obj.items():
        if k not in input_keys:
            e = echo(v)
            text += f'{_STR(k)}: {e if type(e) is RawJSON else _ENC(e)}, '
    return text
