"""Command line: ``p3p-classify solve | batch | derive | pose-batch | generate`` (thin client of the library API)."""
from __future__ import annotations

import argparse
import json
import sys
from concurrent.futures import ProcessPoolExecutor

from .numbers import InputError, json_number_to_rational, to_rational
from .report import result_to_dict

KEYS = ("p", "q", "r", "a", "b")


class _Number(str):
    """Marks a JSON number token, read exactly from its decimal text."""


def _solve_line(args):
    line, digits, exact = args
    from .solve import solve_point
    try:
        obj = json.loads(line, parse_float=_Number, parse_int=_Number)
    except json.JSONDecodeError as e:
        return {"error": f"not JSON: {e.msg} at column {e.colno}"}
    if not isinstance(obj, dict):
        return {"error": f"not a JSON object: {type(obj).__name__}"}
    echoed = {k: v for k, v in json.loads(line).items() if k not in KEYS}  # echoed unchanged
    try:
        missing = [k for k in KEYS if k not in obj]
        if missing:
            raise InputError(f"missing key(s): {', '.join(missing)}")
        params = []
        for k in KEYS:
            v = obj[k]
            if isinstance(v, _Number):
                params.append(json_number_to_rational(str(v)))
            elif isinstance(v, str):
                params.append(to_rational(v, k))
            else:
                raise InputError(f"{k}: expected a number or a rational string, got {json.dumps(v)}")
        out = result_to_dict(solve_point(tuple(params)), digits, exact)
        out["error"] = None
    except (InputError, ValueError, ArithmeticError) as e:
        out = {"error": str(e)}
    except Exception as e:      # an internal failure on one line must not stop the batch
        out = {"error": f"internal error: {type(e).__name__}: {e}"}
    clash = sorted(set(echoed) & (set(out) | {"components", "solutions", "error"}))
    merged = dict(echoed)
    merged.update(out)
    if clash:
        note = f"input key(s) {', '.join(clash)} clash with output keys; output kept"
        merged["error"] = note if merged.get("error") is None else merged["error"] + "; " + note
    return merged


def _cmd_solve(ns) -> int:
    from .solve import solve
    try:
        res = solve(*ns.params, verify=ns.verify)
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    d = result_to_dict(res, ns.digits, ns.exact)
    if ns.json:
        print(json.dumps(d, indent=2))
        return 0
    shown = [v.strip() for v in ns.params]
    print("parameters      " + " ".join(f"{k}={v}" for k, v in zip(KEYS, shown)))
    print(f"components      {d['components']}   triangular sets {d['triangular_sets']}")
    print(f"vanishing       {', '.join(d['vanishing']) or '-'}")
    print(f"solutions       {d['n_complex']} complex, {d['n_real']} real, {len(d['solutions'])} physical"
          + ("   INFINITE: curve(s) " + ", ".join(d["curves"]) if d["infinite"] else ""))
    for i, s in enumerate(d["solutions"]):
        print(f"  [{i}] x = {s['x']}\n      y = {s['y']}   multiplicity {s['multiplicity']}")
    failed = d["realizable"]["failed"]
    print(f"realizable      {d['realizable']['realizable']}" + (f"  (fails: {', '.join(failed)})" if failed else ""))
    for row in d["table1"]:
        flag = "  EXCEEDED" if row["exceeded"] else ""
        print(f"table 1         {row['set']} (C{row['component']}): {row['count']} <= {row['bound']}{flag}")
    for w in d["warnings"]:
        print(f"warning         {w}")
    return 0


def _solve_chunk(args):
    """Worker: a chunk of lines -> their output lines (JSON text) and error flags, in order."""
    lines, digits, exact = args
    out = []
    for ln in lines:
        d = _solve_line((ln, digits, exact))
        out.append((json.dumps(d), d.get("error") is not None))
    return out


def _chunks(lines, size):
    for i in range(0, len(lines), size):
        yield lines[i:i + size]


def _pool(workers: int):
    """A process pool whose workers start from this (warm) process when the platform allows."""
    import multiprocessing as mp
    from .solve import solve_point
    solve_point(tuple(to_rational(v) for v in ("1/3", "2/5", "-1/7", "6/5", "3/4")))   # compile and cache now
    try:
        context = mp.get_context("fork")
    except ValueError:           # no fork (Windows): workers import the package themselves
        context = None
    return ProcessPoolExecutor(workers, mp_context=context)


def _cmd_batch(ns) -> int:
    try:
        src = sys.stdin if ns.input == "-" else open(ns.input, encoding="utf-8")
        lines = [ln for ln in src.read().splitlines() if ln.strip()]
        dst = sys.stdout if ns.output == "-" else open(ns.output, "w", encoding="utf-8")
    except OSError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    show = ns.progress == "always" or (ns.progress == "auto" and sys.stderr.isatty())
    total, errors, done = len(lines), 0, 0
    # lines travel to the workers in chunks and come back as finished JSON text, so the
    # parent only writes; chunks are small enough to balance the load and feed the progress bar
    size = max(1, min(64, total // (8 * max(1, ns.workers)) or 1))
    jobs = [(chunk, ns.digits, ns.exact) for chunk in _chunks(lines, size)]
    pool = _pool(ns.workers - 1) if ns.workers > 1 and len(jobs) > 1 else None
    if pool:
        # this process is one of the K workers: it takes every K-th chunk itself and
        # collects the others, in order, from the K - 1 pool processes
        futures = {i: pool.submit(_solve_chunk, job) for i, job in enumerate(jobs) if i % ns.workers}
        results = (futures[i].result() if i in futures else _solve_chunk(job) for i, job in enumerate(jobs))
    else:
        results = map(_solve_chunk, jobs)
    try:
        for chunk in results:
            for text, bad in chunk:
                errors += bad
                dst.write(text + "\n")
            done += len(chunk)
            if show:
                _progress(done, total)
    finally:
        if pool:
            pool.shutdown()
    if show:
        print(file=sys.stderr)
    if dst is not sys.stdout:
        dst.close()
    print(f"batch: {total} lines, {total - errors} solved, {errors} with errors", file=sys.stderr)
    return 0


def _progress(done: int, total: int, width: int = 30) -> None:
    filled = width * done // max(total, 1)
    print(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} lines", end="", file=sys.stderr, flush=True)


def _cmd_derive(ns) -> int:
    from .derivation import check_names, run_checks
    if ns.list:
        for name, doc in check_names():
            print(f"{name:28s} {doc}")
        return 0
    only = [n for n in ns.only.split(",") if n.strip()] if ns.only else None
    try:
        ok, summary = run_checks(verbose=ns.verbose, only=only)
    except KeyError as e:
        print(f"error: {e.args[0]}", file=sys.stderr)
        return 2
    print(summary)
    return 0 if ok else 1


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="p3p-classify", description=__doc__)
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("solve", help="classify and solve one instance")
    s.add_argument("params", nargs=5, metavar=("P", "Q", "R", "A", "B"))
    s.add_argument("--digits", type=int, default=30)
    s.add_argument("--json", action="store_true")
    s.add_argument("--exact", action="store_true", help="include defining polynomials and isolating intervals")
    s.add_argument("--verify", action="store_true", help="cross-check with the independent route")
    s.set_defaults(func=_cmd_solve)
    bt = sub.add_parser("batch", help="solve a JSON-lines file of {p,q,r,a,b} objects")
    bt.add_argument("input")
    bt.add_argument("-o", "--output", default="-")
    bt.add_argument("--digits", type=int, default=30)
    bt.add_argument("--exact", action="store_true")
    bt.add_argument("--workers", type=int, default=1, help="processes to spread the lines over (order is kept)")
    bt.add_argument("--progress", choices=("auto", "always", "never"), default="auto",
                    help="progress bar on stderr (auto: when stderr is a terminal)")
    bt.set_defaults(func=_cmd_batch)
    d = sub.add_parser("derive", help="re-derive and check the decomposition table (exact proofs)")
    dmode = d.add_mutually_exclusive_group(required=True)
    dmode.add_argument("--check", action="store_true", help="run the checks; exit 0 only if all pass")
    dmode.add_argument("--list", action="store_true", help="list the check names with one-line descriptions")
    d.add_argument("--only", metavar="NAME[,NAME...]", help="with --check: run only these checks")
    d.add_argument("-v", "--verbose", action="store_true", help="print every check, its time and its proof")
    d.set_defaults(func=_cmd_derive)
    from .cli_geometry import add_commands
    add_commands(sub)            # pose-batch, generate
    return ap


def _protect_negatives(argv):
    """Let '-3/7' or '-1' be positional values: argparse would read them as options."""
    out = []
    for tok in argv:
        if len(tok) > 1 and tok[0] == "-" and (tok[1].isdigit() or tok[1] == "."):
            out.append(" " + tok)   # to_rational strips spaces
        else:
            out.append(tok)
    return out


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    ns = build_parser().parse_args(_protect_negatives(argv))
    return ns.func(ns)


if __name__ == "__main__":
    sys.exit(main())
