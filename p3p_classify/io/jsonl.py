"""JSON-lines plumbing shared by ``batch`` and ``pose-batch``.

* :func:`exact_value` reads a JSON value exactly: a JSON number from its decimal text
  (so 0.1 is 1/10), a string as an exact rational ("-3/7", "0.125"); NaN and Infinity
  (which Python's json accepts) are rejected by name.
* :func:`record` turns one input line into one output object.  It never raises: a bad
  line gets a specific ``error`` (also for a duplicate key, bytes that are not UTF-8, a blank
  line, nesting deeper than :data:`MAX_NESTING` levels, NaN or Infinity in an echoed key, which
  JSON does not allow), other input keys are echoed unchanged (a number that no float or int holds
  exactly, such as 1e400, stays its text: :class:`RawJSON`, written raw by :func:`dumps`), and
  output keys win over echoed keys of the same name, with the clash reported in ``error``.
  Messages come from :func:`p3p_classify.errors.describe` (internal failures say they are bugs).
* :func:`decode_line` and :func:`_lines` split and decode input bytes.  **Every input line gets
  exactly one output line, in order** (a blank line too, with ``"error": "blank line"``), so
  output line k answers input line k; a UTF-8 byte order mark before the first line is skipped;
  lines end at ``\n`` (a ``\r`` before it is dropped), nowhere else.  The streaming runner that
  reads files and writes the output is :mod:`p3p_classify.io.runner`.

>>> record('{"v": 0.1, "id": 7}', ("v",), lambda obj: {"value": str(exact_value(obj["v"], "v"))})
{'id': 7, 'value': '1/10', 'error': None}
>>> record('{"v": NaN}', ("v",), lambda obj: {"value": str(exact_value(obj["v"], "v"))})["error"]
'v: not a finite number: NaN'
"""
from __future__ import annotations

import json
from decimal import Decimal

from p3p_classify.errors import InputError, describe
from p3p_classify.exact.rationals import json_number_to_rational, to_rational

__all__ = ["exact_value", "record", "merge", "echo", "decode_line", "dumps", "RawJSON", "MAX_NESTING"]

#: Deepest nesting of arrays and objects a line may have (the line itself, an object, is level 1).
MAX_NESTING = 100


class _Number(str):
    """A JSON number token, read exactly from its decimal text."""


class _NonFinite(str):
    """NaN / Infinity / -Infinity."""


class RawJSON(str):
    """An echoed JSON number kept as its exact text (a float or int would change or lose it)."""


class _Undecodable(str):
    """An input line that is not UTF-8 (carries the decoder's message)."""


class _DuplicateKey(ValueError):
    pass


def _pairs(pairs):
    obj = {}
    for k, v in pairs:
        if k in obj:
            raise _DuplicateKey(k)
        obj[k] = v
    return obj


def _parse(line: str):
    return json.loads(line, parse_float=_Number, parse_int=_Number, parse_constant=_NonFinite,
                      object_pairs_hook=_pairs)


def echo(value):
    """An input value for the output, unchanged: numbers become int/float when that keeps their
    value exactly (and their text, up to formatting), else :class:`RawJSON`."""
    if isinstance(value, dict):
        return {k: echo(v) for k, v in value.items()}
    if isinstance(value, list):
        return [echo(v) for v in value]
    if isinstance(value, (_Number, _NonFinite)):
        text = str(value)
        if isinstance(value, _Number):
            if "." not in text and "e" not in text and "E" not in text:
                if len(text) < 4000:                  # int(str) refuses more than 4300 digits
                    return int(text)
            else:
                f = float(text)
                if f == f and abs(f) != float("inf") and Decimal(repr(f)) == Decimal(text):
                    return f
        return RawJSON(text)
    return value


#: ``json.dumps(obj, allow_nan=False)`` without building an encoder per call (the same bytes)
_ENCODE = json.JSONEncoder(allow_nan=False).encode


def dumps(obj) -> str:
    """``json.dumps`` (never NaN or Infinity), except that :class:`RawJSON` values are written as their text."""
    if not getattr(obj, "raw", False):
        return _ENCODE(obj)
    return _dump(obj)


def _dump(v) -> str:
    if isinstance(v, RawJSON):
        return str(v)
    if isinstance(v, dict):
        return "{" + ", ".join(json.dumps(str(k)) + ": " + _dump(x) for k, x in v.items()) + "}"
    if isinstance(v, list):
        return "[" + ", ".join(_dump(x) for x in v) + "]"
    return _ENCODE(v)


class _Record(dict):
    """An output object holding echoed :class:`RawJSON` numbers (``dumps`` writes them raw)."""
    raw = True


def _has_raw(v) -> bool:
    if isinstance(v, RawJSON):
        return True
    if isinstance(v, dict):
        return any(_has_raw(x) for x in v.values())
    if isinstance(v, list):
        return any(_has_raw(x) for x in v)
    return False


def exact_value(value, where: str, nested: bool = False):
    """A JSON scalar (or, with ``nested``, nested lists of them) as exact fmpq."""
    if nested and isinstance(value, list):
        return [exact_value(v, f"{where}[{i}]", True) for i, v in enumerate(value)]
    if isinstance(value, _NonFinite):
        raise InputError(f"{where}: not a finite number: {value}")
    if isinstance(value, _Number):
        return json_number_to_rational(str(value))
    if isinstance(value, str):
        return to_rational(value, where)
    raise InputError(f"{where}: expected a number or a rational string, got {json.dumps(value)}")


def _scan(value) -> tuple[int, bool]:
    """(nesting depth, whether NaN/Infinity occurs) of a parsed value, without recursion."""
    if not isinstance(value, (dict, list)):
        return 0, isinstance(value, _NonFinite)
    deepest, nonfinite, stack = 0, False, [(value, 1)]
    while stack:
        v, depth = stack.pop()
        if isinstance(v, (dict, list)):
            deepest = max(deepest, depth)
            if deepest > MAX_NESTING:
                break
            stack.extend((x, depth + 1) for x in (v.values() if isinstance(v, dict) else v))
        elif isinstance(v, _NonFinite):
            nonfinite = True
    return deepest, nonfinite


def record(line: str, input_keys, compute, reserved=(), on_error=None) -> dict:
    """One line in, one output object out (see the module docstring); ``compute(obj) -> dict``.

    ``reserved``: output keys that win over echoed input keys even when this line failed;
    ``on_error``: keys every failed line carries (e.g. an empty pose list).
    """
    failed = dict(on_error or {})

    def fail(message: str) -> dict:
        return {**failed, "error": message}

    if isinstance(line, _Undecodable):
        return fail(f"not UTF-8: {line}")
    if not line.strip():
        return fail("blank line")
    try:
        obj = _parse(line)
    except json.JSONDecodeError as e:
        return fail(f"not JSON: {e.msg} at column {e.colno}")
    except _DuplicateKey as e:
        return fail(describe(InputError(f"duplicate key {json.dumps(e.args[0])}")))
    except RecursionError:
        return fail(f"not JSON: nested too deeply (the limit is {MAX_NESTING} levels of arrays and objects)")
    if not isinstance(obj, dict):
        kind = {_Number: "number", _NonFinite: "number", str: "string", list: "array", bool: "boolean"}
        return fail(f"not a JSON object: {kind.get(type(obj), 'null' if obj is None else type(obj).__name__)}")
    scans = {k: _scan(v) for k, v in obj.items()}
    if 1 + max((d for d, _ in scans.values()), default=0) > MAX_NESTING:
        return fail(f"nested too deeply: the limit is {MAX_NESTING} levels of arrays and objects")
    not_json = [k for k, (_, nonfinite) in scans.items() if nonfinite and k not in input_keys]
    echoed = {k: echo(v) for k, v in obj.items() if k not in input_keys and k not in not_json}
    if not_json:
        out = fail(describe(InputError(f"{', '.join(not_json)}: NaN and Infinity are not JSON "
                                       "(write them as strings); the line is not solved")))
    else:
        try:
            out = compute(obj)
            out["error"] = None
        except Exception as e:       # input errors, and internal failures, which must not stop the batch
            out = fail(describe(e))
    return merge(echoed, out, reserved)


def merge(echoed: dict, out: dict, reserved=()) -> dict:
    """The output object of a line: the echoed input keys (:func:`echo`), then ``out`` (which has
    ``error``); output keys and ``reserved`` keys win over echoed keys, the clash is reported in
    ``error``.  :func:`record` and the fast lane (:mod:`p3p_classify.io.lane`) both end here."""
    clash = sorted(set(echoed) & (set(out) | set(reserved)))
    merged = {**echoed, **out}
    if clash:
        note = f"input key(s) {', '.join(clash)} clash with output keys; output kept"
        merged["error"] = note if merged.get("error") is None else merged["error"] + "; " + note
    if any(_has_raw(v) for k, v in echoed.items() if k not in out):
        merged = _Record(merged)
    return merged


INTERNAL = "internal error"          # how describe() starts the message of a bug


BOM = b"\xef\xbb\xbf"


def _lines(data: bytes) -> list[str]:
    """Every line of ``data``, blank ones included (a final newline ends the last line, it does not
    start another).  Split on newlines only (str.splitlines would also split inside JSON strings
    holding U+2028 and friends); each line decoded on its own, so one bad line cannot stop the batch."""
    if data.startswith(BOM):
        data = data[len(BOM):]
    pieces = data.split(b"\n")
    if pieces[-1] == b"":
        pieces.pop()
    return [decode_line(raw[:-1] if raw.endswith(b"\r") else raw) for raw in pieces]


def decode_line(raw: bytes) -> str:
    """One line's bytes (without its line end) as text; bytes that are not UTF-8 give the line
    :func:`record` answers with ``not UTF-8`` and the decoder's message."""
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as e:
        return _Undecodable(f"invalid byte {raw[e.start:e.start + 1]!r} at column {e.start + 1}")
