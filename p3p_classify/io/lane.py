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

``pose-batch`` lines (generated scenes) carry nested keys to echo (``truth``): :func:`parse_raw`
reads the line's top-level object pair by pair with the same C scanner and keeps the text of every
key it passes through; that text is echoed as it is when it is the very text the general path
writes for it (:func:`echo_text`), else the line takes the general path.  Both lanes read numbers
by :func:`exact_numbers`, write their echoed keys by :func:`echo_text`, and check themselves
against the general path once per process and shape (:func:`verified`).

>>> parse('{"p": 1, "q": "1/2", "r": 0, "a": 2, "b": 3, "id": 7}', ("p", "q", "r", "a", "b"))["q"]
'1/2'
>>> parse('{"p": 1, "p": 2, "q": 0, "r": 0, "a": 2, "b": 3}', ("p", "q", "r", "a", "b")) is None
True
"""
from __future__ import annotations

import json
import re

from flint import fmpq

from p3p_classify.io.jsonl import (MAX_NESTING, _ENCODE, RawJSON, _NonFinite, _Number, _scan, echo, exact_value,
                                   merge)

__all__ = ["parse", "parse_raw", "exact_numbers", "exact_values", "answer", "verified", "result_text", "echo_text"]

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


#: the scanner for echoed keys: integers as int (what :func:`~p3p_classify.io.jsonl.echo` makes of
#: them), every other number and NaN/Infinity as text -- which the encoder then quotes, so that the
#: text check of :func:`parse_raw` sends such a line to the general path
_SCAN_ECHO = json.JSONDecoder(parse_float=_Number, parse_constant=_NonFinite).scan_once
_WS = re.compile(r"[ \t\n\r]*").match
#: the deepest an echoed value may be without a count (the line is level 1; the limit is MAX_NESTING)
_SHALLOW = MAX_NESTING - 1


def parse_raw(line, input_keys: tuple, required: tuple) -> tuple | None:
    """(object, texts) of a line whose echoed keys can be written as their input text, or None
    (take ``record``).  ``object`` is what :func:`p3p_classify.io.jsonl.record` parses for the input
    keys (number tokens as ``_Number``); ``texts`` maps every other key to its text in the line.

    A line gives None unless: it is decoded text without a backslash; it is one JSON object
    (whitespace around its tokens allowed); no top-level key occurs twice; the ``required`` keys are
    present; and each echoed key's text is exactly what the general path writes for it: the C
    encoder of its value gives the same text (so a nested duplicate key, a float, ``-0``, NaN, a
    non-ASCII character, other spacing: None), and it nests at most :data:`_SHALLOW` levels.
    """
    if type(line) is not str or "\\" in line:
        return None
    try:
        i = _WS(line, 0).end()
        if not line.startswith("{", i):
            return None
        i = _WS(line, i + 1).end()
        obj, texts = {}, {}
        while True:
            if not line.startswith('"', i):
                return None
            key, i = _SCAN(line, i)
            if key in obj:
                return None
            if line.startswith(": ", i):            # the separator json.dumps writes; any other below
                i += 2
            else:
                i = _WS(line, i).end()
                if not line.startswith(":", i):
                    return None
                i = _WS(line, i + 1).end()
            if key in input_keys:
                obj[key], i = _SCAN(line, i)
            else:
                value, end = _SCAN_ECHO(line, i)
                text = line[i:end]
                if _ENC(value) != text or (text.count("[") + text.count("{") > _SHALLOW
                                           and _depth(value) > _SHALLOW):
                    return None
                obj[key], texts[key], i = value, text, end
            if line.startswith(', "', i):
                i += 2
                continue
            i = _WS(line, i).end()
            c = line[i:i + 1]
            i = _WS(line, i + 1).end()
            if c == "}":
                break
            if c != ",":
                return None
    except Exception:               # not JSON (or a scanner's limit): record says why
        return None
    if i != len(line):
        return None
    for k in required:
        if k not in obj:
            return None
    return obj, texts


def _depth(value) -> int:
    return _scan(value)[0]


#: the simplest spellings of a rational: an integer, or a fraction with positive denominator, no
#: leading zeros, signs or spaces, at most 100 digits each (far inside the input size limit)
_SIMPLE = re.compile(r"-?[1-9][0-9]{0,99}/[1-9][0-9]{0,99}|-?(?:0|[1-9][0-9]{0,99})", re.ASCII)


_FULLMATCH = _SIMPLE.fullmatch


def exact_numbers(values, where: str) -> list | None:
    """``[exact_value(v, where) for v in values]`` when every value is a string or a JSON number token
    (else None): the simplest spellings read directly (the same fmpq), every other one by
    :func:`~p3p_classify.io.jsonl.exact_value` (which raises what the general path raises).  A lane
    never writes an error: ``where`` names the values for the message of a line the general path answers."""
    out = []
    for v in values:
        t = type(v)
        if t is not str and t is not _Number:
            return None
        if _FULLMATCH(v):
            num, _, den = v.partition("/")
            out.append(fmpq(int(num), int(den)) if den else fmpq(int(num)))
        else:
            out.append(exact_value(v, where))
    return out


def exact_values(obj: dict, keys: tuple) -> tuple:
    """``tuple(exact_value(obj[k], k) for k in keys)`` for an object from :func:`parse` (:func:`exact_numbers`)."""
    return tuple(exact_numbers([obj[k] for k in keys], ", ".join(keys)))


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
#: per key (the lane's shape and options): whether the lane gave the reference's bytes on its first line
_CHECKED: dict = {}


def verified(key, text: str, reference) -> bool:
    """Whether a lane may answer lines of ``key`` (a shape and its options): on the first call per
    process and key, ``text`` (the lane's output) is compared with ``reference()`` (the general
    path's, the same line); the answer is kept for every later call (then ``text`` is not read)."""
    ok = _CHECKED.get(key)
    if ok is None:
        try:
            ok = reference() == text
        except Exception:           # the general path fails where the lane did not: the lane is wrong
            ok = False
        _CHECKED[key] = ok
    return ok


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
    ok = verified(digits, text, lambda: _ENCODE(merge({}, {**reference(res, digits), "error": None}))[1:])
    return text if ok else None


def echo_text(obj: dict, input_keys: tuple, raw: dict | None = None) -> str:
    """The opening brace and the echoed keys of a lane line (each followed by ``, ``), as
    :func:`~p3p_classify.io.jsonl.merge` and :func:`~p3p_classify.io.jsonl.dumps` write them.
    ``raw``: the text of keys from :func:`parse_raw`, already checked to be what they would write."""
    text = "{"
    for k, v in obj.items():
        if k not in input_keys:
            if raw is not None:
                text += f'{_STR(k)}: {raw[k]}, '
                continue
            e = echo(v)
            text += f'{_STR(k)}: {e if type(e) is RawJSON else _ENC(e)}, '
    return text
