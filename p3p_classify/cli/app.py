"""Command line: ``p3p-classify solve | batch | derive | pose-batch | generate | map`` (thin client of the library API)."""
from __future__ import annotations

import argparse
import json
import sys

from p3p_classify.cli.args import positive_int, protect_negatives
from p3p_classify.io.jsonl import exact_value, record, run
from p3p_classify.exact.rationals import InputError, to_rational
from p3p_classify.io.report import result_to_dict
from p3p_classify.cli import geometry as cli_geometry
from p3p_classify.cli import groundtruth as cli_groundtruth
from p3p_classify.cli import maps as cli_maps

KEYS = ("p", "q", "r", "a", "b")


RESERVED = ("components", "solutions", "error")     # output keys that win even on a failed line


def _solve_params(obj, digits: int, exact: bool) -> dict:
    from p3p_classify.engine.solve import solve_point
    missing = [k for k in KEYS if k not in obj]
    if missing:
        raise InputError(f"missing key(s): {', '.join(missing)}")
    params = tuple(exact_value(obj[k], k) for k in KEYS)
    return result_to_dict(solve_point(params), digits, exact)


def solve_line(line: str, digits: int = 30, exact: bool = False) -> dict:
    """One ``batch`` line: {p, q, r, a, b, ...} in, the result (or a specific error) out."""
    return record(line, KEYS, lambda obj: _solve_params(obj, digits, exact), RESERVED)


def _cmd_solve(ns) -> int:
    from p3p_classify.engine.solve import solve
    try:
        res = solve(*ns.params, verify=ns.verify)
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    d = result_to_dict(res, ns.digits, ns.exact)
    if res.verification is not None:
        d["verification"] = res.verification
    if ns.json:
        print(json.dumps({**d, "error": None}, indent=2))     # the batch format, as one object
        return 0
    shown = [v.strip() for v in ns.params]
    print("parameters      " + " ".join(f"{k}={v}" for k, v in zip(KEYS, shown)))
    print(f"components      {d['components']}   triangular sets {d['triangular_sets']}")
    print(f"vanishing       {', '.join(d['vanishing']) or '-'}")
    print(f"solutions       {d['n_complex']} complex, {d['n_real']} real, {len(d['solutions'])} physical"
          + ("   INFINITE: curve(s) " + ", ".join(c["equation"] for c in d["curves"]) if d["infinite"] else ""))
    for i, s in enumerate(d["solutions"]):
        print(f"  [{i}] x = {s['x']}\n      y = {s['y']}   multiplicity {s['multiplicity']}")
    failed = d["realizable"]["failed"]
    print(f"realizable      {d['realizable']['realizable']}" + (f"  (fails: {', '.join(failed)})" if failed else ""))
    for row in d["table1"]:
        if row["bound"] is None:
            print(f"table 1         {row['set']} (C{row['component']}): a curve ({row['count']} isolated), no bound")
            continue
        relation = f"> {row['bound']}  EXCEEDED" if row["exceeded"] else f"<= {row['bound']}"
        print(f"table 1         {row['set']} (C{row['component']}): {row['count']} {relation}")
    for w in d["warnings"]:
        print(f"warning         {w}")
    if res.verification is not None:
        from p3p_classify.verify.msolve import describe
        print(f"verification    {describe(res.verification)}")
    return 0


def _warm():
    from p3p_classify.engine.solve import solve_point
    solve_point(tuple(to_rational(v) for v in ("1/3", "2/5", "-1/7", "6/5", "3/4")))


def _cmd_batch(ns) -> int:
    return run(ns, solve_line, (ns.digits, ns.exact), "batch", warm=_warm)


def _cmd_derive(ns) -> int:
    from p3p_classify.derive.registry import check_names, run_checks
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
    s.add_argument("--digits", type=positive_int, default=30, help="significant digits of each decimal (default 30)")
    s.add_argument("--json", action="store_true")
    s.add_argument("--exact", action="store_true", help="include defining polynomials and isolating intervals")
    s.add_argument("--verify", nargs="?", const=True, default=False, choices=["msolve"],
                   help="cross-check with the independent route; --verify msolve: with msolve (optional extra)")
    s.set_defaults(func=_cmd_solve)
    bt = sub.add_parser("batch", help="solve a JSON-lines file of {p,q,r,a,b} objects")
    bt.add_argument("input")
    bt.add_argument("-o", "--output", default="-")
    bt.add_argument("--digits", type=positive_int, default=30, help="significant digits of each decimal (default 30)")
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
    cli_geometry.add_commands(sub)      # pose-batch, generate
    cli_groundtruth.add_commands(sub)   # dataset, evaluate
    cli_maps.add_commands(sub)          # map
    return ap


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    ns = build_parser().parse_args(protect_negatives(argv))
    return ns.func(ns)


if __name__ == "__main__":
    sys.exit(main())
