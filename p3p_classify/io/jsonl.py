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
* :func:`run` reads a file (or ``-``), spreads the lines over worker processes in
  order-preserving chunks, shows a progress bar and prints a one-line summary.  **Every input
  line gets exactly one output line, in order** (a blank line too, with ``"error": "blank
  line"``), so output line k answers input line k; a UTF-8 byte order mark before the first
  line is skipped; lines end at ``\n`` (a ``\r`` before it is dropped), nowhere else.

>>> record('{"v": 0.1, "id": 7}', ("v",), lambda obj: {"value": str(exact_value(obj["v"], "v"))})
{'id': 7, 'value': '1/10', 'error': None}
>>> record('{"v": NaN}', ("v",), lambda obj: {"value": str(exact_value(obj["v"], "v"))})["error"]
'v: not a finite number: NaN'
"""
from __future__ import annotations

import json
import sys
from concurrent.futures import ProcessPoolExecutor
from decimal import Decimal

from p3p_classify.errors import InputError, describe
from p3p_classify.exact.rationals import json_number_to_rational, to_rational

__all__ = ["exact_value", "record", "run", "dumps", "RawJSON", "MAX_NESTING"]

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


def _echo(value):
    """An input value for the output, unchanged: numbers become int/float when that keeps their
    value exactly (and their text, up to formatting), else :class:`RawJSON`."""
    if isinstance(value, dict):
        return {k: _echo(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_echo(v) for v in value]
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


def dumps(obj) -> str:
    """``json.dumps`` (never NaN or Infinity), except that :class:`RawJSON` values are written as their text."""
    if not getattr(obj, "raw", False):
        return json.dumps(obj, allow_nan=False)
    return _dump(obj)


def _dump(v) -> str:
    if isinstance(v, RawJSON):
        return str(v)
    if isinstance(v, dict):
        return "{" + ", ".join(json.dumps(str(k)) + ": " + _dump(x) for k, x in v.items()) + "}"
    if isinstance(v, list):
        return "[" + ", ".join(_dump(x) for x in v) + "]"
    return json.dumps(v, allow_nan=False)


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
    echoed = {k: _echo(v) for k, v in obj.items() if k not in input_keys and k not in not_json}
    if not_json:
        out = fail(describe(InputError(f"{', '.join(not_json)}: NaN and Infinity are not JSON "
                                       "(write them as strings); the line is not solved")))
    else:
        try:
            out = compute(obj)
            out["error"] = None
        except Exception as e:       # input errors, and internal failures, which must not stop the batch
            out = fail(describe(e))
    clash = sorted(set(echoed) & (set(out) | set(reserved)))
    merged = {**echoed, **out}
    if clash:
        note = f"input key(s) {', '.join(clash)} clash with output keys; output kept"
        merged["error"] = note if merged.get("error") is None else merged["error"] + "; " + note
    if any(_has_raw(v) for k, v in echoed.items() if k not in out):
        merged = _Record(merged)
    return merged


INTERNAL = "internal error"          # how describe() starts the message of a bug


def _run_chunk(args):
    """Worker: a chunk of lines -> their output lines (JSON text) and error messages (or None), in order."""
    fn, lines, extra = args
    out = []
    for ln in lines:
        d = fn(ln, *extra)
        try:
            text = dumps(d)
        except (TypeError, ValueError, RecursionError) as e:       # a bug: still one line for this input line
            d = {"error": describe(e)}
            text = dumps(d)
        out.append((text, d.get("error")))
    return out


def _ignore_interrupt():
    """Pool workers leave Ctrl-C to the parent, which stops them (no traceback from each worker)."""
    import signal
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _pool(workers: int, warm):
    """A process pool whose workers fork from this (warm) process when the platform allows."""
    import multiprocessing as mp
    warm()                        # compile and cache now, so forked workers start warm
    try:
        context = mp.get_context("fork")
    except ValueError:            # no fork (Windows): workers import the package themselves
        context = None
    return ProcessPoolExecutor(workers, mp_context=context, initializer=_ignore_interrupt)


def _stop(pool) -> None:
    """Stop a pool on Ctrl-C: cancel the queued chunks and let each worker finish the one it is on
    (workers ignore SIGINT; a killed worker can leave the executor's threads waiting forever)."""
    pool.shutdown(wait=True, cancel_futures=True)


def _progress(done: int, total: int, width: int = 30) -> None:
    filled = width * done // max(total, 1)
    print(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} lines", end="", file=sys.stderr, flush=True)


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
    out = []
    for raw in pieces:
        if raw.endswith(b"\r"):
            raw = raw[:-1]
        try:
            out.append(raw.decode("utf-8"))
        except UnicodeDecodeError as e:
            out.append(_Undecodable(f"invalid byte {raw[e.start:e.start + 1]!r} at column {e.start + 1}"))
    return out


def _close(dst) -> None:
    if dst is not sys.stdout:
        try:
            dst.close()
        except OSError:
            pass


def run(ns, fn, extra: tuple, label: str, warm=lambda: None) -> int:
    """Apply ``fn(line, *extra)`` to every line of ``ns.input``; write one line each to ``ns.output``.

    Exit status 0 when every line was answered (some may carry errors), 1 when the input
    cannot be read or the output cannot be written.  A closed standard output (BrokenPipeError)
    and Ctrl-C (KeyboardInterrupt, after the workers are stopped) reach the caller.
    """
    try:
        if ns.input == "-":
            data = sys.stdin.buffer.read()
        else:
            with open(ns.input, "rb") as src:
                data = src.read()
    except OSError as e:
        print(f"error: cannot read {ns.input}: {e.strerror or e}", file=sys.stderr)
        return 1
    lines = _lines(data)
    del data
    try:
        dst = sys.stdout if ns.output == "-" else open(ns.output, "w", encoding="utf-8")
    except OSError as e:
        print(f"error: cannot write {ns.output}: {e.strerror or e}", file=sys.stderr)
        return 1
    workers = getattr(ns, "workers", 1)
    progress = getattr(ns, "progress", "auto")
    show = progress == "always" or (progress == "auto" and sys.stderr.isatty())
    total, errors, internal, done = len(lines), 0, 0, 0
    # lines travel to the workers in chunks and come back as finished JSON text, so the
    # parent only writes; chunks are small enough to balance the load and feed the progress bar
    size = max(1, min(64, total // (8 * workers) or 1))
    jobs = [(fn, lines[i:i + size], extra) for i in range(0, total, size)]
    pool = _pool(workers - 1, warm) if workers > 1 and len(jobs) > 1 else None
    if pool:
        # this process is one of the K workers: it takes every K-th chunk itself and
        # collects the others, in order, from the K - 1 pool processes
        futures = {i: pool.submit(_run_chunk, job) for i, job in enumerate(jobs) if i % workers}
        results = (futures[i].result() if i in futures else _run_chunk(job) for i, job in enumerate(jobs))
    else:
        results = map(_run_chunk, jobs)
    try:
        for chunk in results:
            for text, error in chunk:
                if error is not None:
                    errors += 1
                    internal += error.startswith(INTERNAL)
                dst.write(text + "\n")
            done += len(chunk)
            if show:
                _progress(done, total)
        if dst is not sys.stdout:
            dst.close()                   # the final flush: a full disk shows here
    except BaseException as e:
        if pool:
            _stop(pool)
            pool = None
        if show:
            print(file=sys.stderr)
        if isinstance(e, OSError) and not isinstance(e, BrokenPipeError):
            _close(dst)
            if dst is sys.stdout:
                raise OSError(e.errno, f"cannot write to standard output: {e.strerror}") from None
            print(f"error: cannot write {ns.output}: {e.strerror or e}", file=sys.stderr)
            return 1
        _close(dst)                       # Ctrl-C: keep the lines written so far
        if isinstance(e, KeyboardInterrupt):
            print(f"{label}: interrupted after {done} of {total} lines", file=sys.stderr)
        raise
    finally:
        if pool:
            pool.shutdown()
    if show:
        print(file=sys.stderr)
    bugs = f" ({internal} internal: a bug, please report)" if internal else ""
    print(f"{label}: {total} lines, {total - errors} solved, {errors} with errors{bugs}", file=sys.stderr)
    return 0
