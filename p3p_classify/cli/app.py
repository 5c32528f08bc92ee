"""Command line of p3p_classify: ``p3p-classify COMMAND ...`` (``p3p-classify COMMAND --help`` for each).

Thin clients of the library.  Exit status: 0 done; 1 a failed check (``derive --check``) or a
file that cannot be read or written; 2 bad input or arguments; 3 a precision limit; 4 an
internal error (a bug: please report it); 130 interrupted (Ctrl-C); 141 the output pipe was
closed (quietly, as ``head`` expects).  Words of the output: docs/glossary.md.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
from functools import lru_cache

from p3p_classify import __version__
from p3p_classify.cli import geometry as cli_geometry
from p3p_classify.cli import groundtruth as cli_groundtruth
from p3p_classify.cli import maps as cli_maps
from p3p_classify.cli.args import positive_int, protect_values, restore_values
from p3p_classify.errors import InputError, describe, exit_code
from p3p_classify.exact.rationals import to_rational
from p3p_classify.io import lane
from p3p_classify.io.jsonl import exact_value, record
from p3p_classify.io.runner import add_stream_arguments, run
from p3p_classify.io.report import result_to_dict
from p3p_classify.io.words import REALIZABILITY, ROUTES, condition_phrase

KEYS = ("p", "q", "r", "a", "b")
#: what each parameter is, for ``solve --help``
PARAMETER_HELP = {"p": "2 cos(angle BOC), the angle between the rays to B and C",
                  "q": "2 cos(angle AOC)", "r": "2 cos(angle AOB)",
                  "a": "|BC|^2 / |AB|^2", "b": "|AC|^2 / |AB|^2"}
#: ``solve --verify [ROUTE]``: the routes (``--verify`` alone takes the first)
VERIFY_ROUTES = tuple(ROUTES)
WARM_POINT = ("1/3", "2/5", "-1/7", "6/5", "3/4")
GLOSSARY = "docs/glossary.md"


@lru_cache(maxsize=None)
def result_keys() -> tuple:
    """The keys of a result record (io.report decides them; read off one solved point)."""
    from p3p_classify.engine.solve import solve_point
    return tuple(result_to_dict(solve_point(tuple(to_rational(v) for v in WARM_POINT))))


def _params(obj) -> tuple:
    missing = [k for k in KEYS if k not in obj]
    if missing:
        raise InputError(f"missing key(s): {', '.join(missing)}")
    return tuple(exact_value(obj[k], k) for k in KEYS)


def _solve_params(obj, digits: int, exact: bool, solved=None) -> dict:
    from p3p_classify.engine.solve import solve_point
    params = _params(obj)
    # solved: (params, result or exception) the fast lane already has, used only for these very parameters
    res = solved[1] if solved is not None and solved[0] == params else solve_point(params)
    if isinstance(res, Exception):
        raise res
    return result_to_dict(res, digits, exact)


def solve_line(line: str, digits: int = 30, exact: bool = False, solved=None) -> dict:
    """One ``batch`` line: {p, q, r, a, b, ...} in, the result (or a specific error) out.

    A failed line carries every result key (null) and the error, so every line has the same keys.
    This is the general path (:func:`p3p_classify.io.jsonl.record`); ``batch`` runs
    :func:`batch_line`, which gives the same object faster on the common line shape.

    >>> solve_line('{"p": 0, "q": "1/2", "r": 0, "a": "1/3", "b": "2/3", "id": 7}')["solutions"][0]["x"]
    '4'
    >>> row = solve_line('{"p": 1, "id": 8}')
    >>> row["id"], row["components"], row["error"]
    (8, None, 'missing key(s): q, r, a, b')
    """
    keys = result_keys()
    return record(line, KEYS, lambda obj: _solve_params(obj, digits, exact, solved), keys, dict.fromkeys(keys))


_SOLVER: list = []          # (solve_point, FAST_ROUTE), imported on the first batch line


def batch_line(line: str, digits: int = 30, exact: bool = False):
    """:func:`solve_line`'s answer for one ``batch`` line, by the fast lane (:mod:`p3p_classify.io.lane`)
    when the line has the common shape and the certified fast path answers it -- then as its JSON
    text already (a ``str``, which the runner writes as it is); any other line, or any exception on the way,
    takes :func:`solve_line`, the reference (without solving the same parameters twice)."""
    obj = lane.parse(line, KEYS)
    if obj is None:
        return solve_line(line, digits, exact)
    if not _SOLVER:
        from p3p_classify.engine.solve import FAST_ROUTE, solve_point
        _SOLVER[:] = [solve_point, FAST_ROUTE]
    solve_point, fast_route = _SOLVER
    try:
        params = lane.exact_values(obj, KEYS)
    except Exception:                  # solve_line gives the line its error
        return solve_line(line, digits, exact)
    try:
        res = solve_point(params)
    except Exception as e:             # likewise, from the same exception
        return solve_line(line, digits, exact, (params, e))
    if res.route == fast_route:
        try:
            body = None if exact else lane.result_text(res, digits, result_to_dict)
            if body is not None:
                return lane.echo_text(obj, KEYS) + body
            row = lane.answer(obj, result_to_dict(res, digits, exact), KEYS, result_keys())
        except Exception:
            row = None
        if row is not None:
            return row
    return solve_line(line, digits, exact, (params, res))


# ---- solve: the text report ---------------------------------------------------------------------------

def _poly_text(coeffs) -> str:
    """Integer coefficients (constant term first) as a polynomial in t, e.g. 't^2 - 2'."""
    terms = []
    for k in range(len(coeffs) - 1, -1, -1):
        c = int(coeffs[k])
        if c == 0:
            continue
        mag = abs(c)
        body = ("" if mag == 1 and k else str(mag)) + ("" if k == 0 else "t" if k == 1 else f"t^{k}")
        terms.append(("- " if c < 0 else "+ ") + body)
    text = " ".join(terms) or "0"
    return text[2:] if text.startswith("+ ") else "-" + text[2:]


def _count(n: int, word: str) -> str:
    return f"{n} {word}" if n == 1 else f"{n} {word}s"


def _curve_lines(curves) -> list[str]:
    """Each curve of solutions ({"equation", "physical"}) in words."""
    return [f"{c['equation']} = 0, a curve of solutions: "
            + ("meets the physical region" if c["physical"] else "no physical point") for c in curves]


def _realizable_line(rep: dict) -> str:
    """``realizable`` in words: the failed scene conditions, or that no solution is physical."""
    if rep["realizable"]:
        return "yes, some real scene has these parameters"
    text = "no real scene has these parameters"
    if rep["failed"]:
        text += "; it fails: " + "; ".join(REALIZABILITY.get(k, k) for k in rep["failed"])
    if not rep["has_physical_solution"]:
        text += "; no physical solution"
    return text


def solve_text(d: dict, shown: list, verified: str | None = None) -> str:
    """The text report of ``solve`` for the record ``d`` (see :func:`io.report.result_to_dict`)."""
    lines = ["parameters      " + "  ".join(f"{k} = {v}" for k, v in zip(KEYS, shown))]
    sets = ", ".join(d["triangular_sets"])
    lines.append(("components      " if len(d["components"]) > 1 else "component       ")
                 + ", ".join(f"C{c}" for c in d["components"])
                 + f"  (triangular set{'s' if len(d['triangular_sets']) > 1 else ''} {sets})")
    if d["vanishing"]:
        for i, name in enumerate(d["vanishing"]):
            lines.append(("vanishing       " if i == 0 else " " * 16) + condition_phrase(name))
    else:
        lines.append("vanishing       none of the table's conditions")
    coplanar = "G" in d["vanishing"]
    lines.append("rays            " + ("coplanar rays (G = 0): the camera centre lies in the plane of A, B, C"
                                       if coplanar else "not coplanar"))
    lines.append(f"solutions       {d['n_complex']} complex, {d['n_real']} real, {len(d['solutions'])} physical"
                 + ("; and a curve of solutions" if d["infinite"] else ""))
    for i, s in enumerate(d["solutions"], 1):
        lines.append(f"  [{i}] x = {s['x']}")
        lines.append(f"      y = {s['y']}   multiplicity {s['multiplicity']}")
        for k in ("x", "y") if "exact" in s else ():
            form = s["exact"][k]
            lines.append(f"      {k} is the root of {_poly_text(form['polynomial'])} "
                         f"in [{form['interval'][0]}, {form['interval'][1]}]")
    for i, text in enumerate(_curve_lines(d["curves"]) if d["infinite"] else []):
        lines.append(("curve           " if i == 0 else " " * 16) + text)
    lines.append("realizable      " + _realizable_line(d["realizable"]))
    for row in d["table1"]:
        head = f"table 1         {row['set']} (C{row['component']}): "
        if row["bound"] is None:
            lines.append(head + f"a curve ({row['count']} isolated), no bound")
        elif row["exceeded"]:
            lines.append(head + f"{_count(row['count'], 'solution')} > bound {row['bound']}  EXCEEDED")
        else:
            lines.append(head + f"{_count(row['count'], 'solution')} <= bound {row['bound']}")
    for w in d["warnings"]:
        lines.append(f"warning         {w}")
    if verified:
        lines.append(f"verified        {ROUTES.get(verified, verified)} finds the same solutions and multiplicities")
    if d.get("verification"):
        from p3p_classify.verify.msolve import describe
        lines.append(f"verification    {describe(d['verification'])}")
    lines.append(f"words           {GLOSSARY}")
    return "\n".join(lines)


def _cmd_solve(ns) -> int:
    from p3p_classify.engine.solve import solve
    params = [ns.p, ns.q, ns.r, ns.a, ns.b]
    res = solve(*params, verify=ns.verify or False)
    d = result_to_dict(res, ns.digits, ns.exact)
    if res.verification is not None:
        d["verification"] = res.verification
    if ns.json:
        _flush_stdout(json.dumps({**d, "error": None}, indent=2))     # the batch format, as one object
    else:
        _flush_stdout(solve_text(d, [v.strip() for v in params], ns.verify))
    return 0


def _warm():
    result_keys()                   # solves one point: compiles and caches the engine


def _cmd_batch(ns) -> int:
    return run(ns, batch_line, (ns.digits, ns.exact), "batch", warm=_warm)


def _cmd_derive(ns) -> int:
    from p3p_classify.derive.registry import check_names, run_checks
    if ns.list:
        _flush_stdout("\n".join(f"{name:28s} {doc}" for name, doc in check_names()))
        return 0
    only = [n for n in ns.only.split(",") if n.strip()] if ns.only else None
    try:
        ok, summary = run_checks(verbose=ns.verbose, only=only)
    except KeyError as e:
        raise InputError(e.args[0]) from None
    _flush_stdout(summary)
    return 0 if ok else 1


def build_parser() -> argparse.ArgumentParser:
    """The argparse parser of every subcommand."""
    ap = argparse.ArgumentParser(prog="p3p-classify", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--version", action="version", version=f"p3p-classify {__version__}")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    s = sub.add_parser("solve", help="classify and solve one instance",
                       description="Classify and solve one instance exactly.  Values: integers, fractions "
                                   "(-3/7) or decimals (0.125, 1e-3), read exactly; negative values work "
                                   f"as they are.  Words of the output: {GLOSSARY}.")
    for k in KEYS:
        s.add_argument(k, metavar=k.upper(), help=PARAMETER_HELP[k])
    s.add_argument("--digits", type=positive_int, default=30, help="significant digits of each decimal (default 30)")
    s.add_argument("--json", action="store_true", help="print the batch format (one JSON object)")
    s.add_argument("--exact", action="store_true", help="also print each solution's defining polynomial and "
                                                         "isolating interval")
    s.add_argument("--verify", nargs="?", const=VERIFY_ROUTES[0], choices=VERIFY_ROUTES, default=None,
                   metavar="ROUTE", help="cross-check with another route and say so: "
                   + "; ".join(f"{k}: {v}" for k, v in ROUTES.items()) + f" (default {VERIFY_ROUTES[0]})")
    s.set_defaults(func=_cmd_solve)
    bt = sub.add_parser("batch", help="solve a JSON-lines file of objects with keys p, q, r, a, b",
                        description="Solve a JSON-lines file: every input line, blank lines included, gets "
                                    "exactly one output line, in order.")
    bt.add_argument("input", help="the JSON-lines file, or - for standard input")
    bt.add_argument("-o", "--output", default="-", help="output file (default -: standard output)")
    bt.add_argument("--digits", type=positive_int, default=30, help="significant digits of each decimal (default 30)")
    bt.add_argument("--exact", action="store_true", help="add each solution's defining polynomial and "
                                                          "isolating interval")
    bt.add_argument("--workers", type=positive_int, default=1, help="processes to spread the lines over "
                                                                     "(order is kept; default 1)")
    bt.add_argument("--progress", choices=("auto", "always", "never"), default="auto",
                    help="progress bar on stderr (auto: when stderr is a terminal)")
    add_stream_arguments(bt)            # --scheduler, --resume
    bt.set_defaults(func=_cmd_batch)
    d = sub.add_parser("derive", help="re-derive and check the decomposition table (exact proofs)")
    dmode = d.add_mutually_exclusive_group(required=True)
    dmode.add_argument("--check", action="store_true", help="run the checks; exit 0 only if all pass")
    dmode.add_argument("--list", action="store_true", help="list the check names with one-line descriptions")
    d.add_argument("--only", metavar="NAME[,NAME...]", help="with --check: run only these checks")
    d.add_argument("-v", "--verbose", action="store_true", help="print every check, its time and its proof")
    d.set_defaults(func=_cmd_derive)
    cli_geometry.add_commands(sub)      # pose-batch, generate
    cli_groundtruth.add_commands(sub)   # dataset, evaluate
    cli_maps.add_commands(sub)          # map
    return ap


def _say(text: str) -> None:
    """A line on stderr, even when stderr itself is gone."""
    try:
        print(text, file=sys.stderr, flush=True)
    except (OSError, ValueError):
        pass


def _drop_stdout() -> None:
    """Point stdout at /dev/null: what is buffered can no longer be written, and the interpreter's
    final flush must not raise again (it would print 'Exception ignored ...')."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):
        pass


def _flush_stdout(text: str | None = None) -> None:
    """Write ``text`` (a line) to stdout, or flush it; a write error says it was stdout."""
    try:
        if text is None:
            sys.stdout.flush()
        else:
            print(text)
    except BrokenPipeError:
        raise
    except OSError as e:
        raise OSError(e.errno, f"cannot write to standard output: {e.strerror}") from None


def main(argv=None) -> int:
    """Run the command line on ``argv`` (default ``sys.argv[1:]``); return the exit status.

    >>> main(["solve", "0", "1/2", "0", "1/3", "2/3", "--json"]) == 0      # doctest: +ELLIPSIS
    {...
    True
    """
    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        parser = build_parser()
        marked_argv, marked = protect_values(argv, parser)
        try:
            ns = restore_values(parser.parse_args(marked_argv), marked)
        except SystemExit as e:              # argparse: --help, --version, or a usage error
            _flush_stdout()
            return int(e.code or 0) if not isinstance(e.code, str) else 2
        code = ns.func(ns)
        _flush_stdout()
        return code
    except KeyboardInterrupt:
        _say("interrupted")
        return 130
    except BrokenPipeError:
        _drop_stdout()
        return 141
    except OSError as e:
        _drop_stdout()
        where = f" ({e.filename})" if e.filename else ""
        _say(f"error: {e.strerror or e}{where}")
        return 1
    except Exception as e:                   # P3PError: its exit code; anything else is a bug (4)
        _say(f"error: {describe(e)}")
        return exit_code(e)


if __name__ == "__main__":
    sys.exit(main())
