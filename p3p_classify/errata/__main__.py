"""``python3 -m p3p_classify.errata``: print the computations of the seed's errata.

Usage::

    python3 -m p3p_classify.errata --list            # names and titles
    python3 -m p3p_classify.errata ts3_constant      # one computation, printed, with its verdict
    python3 -m p3p_classify.errata all               # everything
    python3 -m p3p_classify.errata search -o p3p_classify/data/physical_maxima.json   # physical-maximum search

The exit status is 1 when a verdict is NOT CONFIRMED, 2 for an unknown name.  ``search`` runs
:func:`p3p_classify.research.search.physical_search` and prints or writes its JSON.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from p3p_classify.errata.catalogue import ERRATA, run
from p3p_classify.research.search import physical_search

__all__ = ["main"]


def main(argv=None) -> int:
    """Run the command line; returns the exit status (0, 1 when a verdict fails, 2 for an unknown name)."""
    ap = argparse.ArgumentParser(prog="python3 -m p3p_classify.errata",
                                 description="Print the computation behind an erratum and its verdict.")
    ap.add_argument("names", nargs="*", help="erratum names, 'all', or 'search'")
    ap.add_argument("--list", action="store_true", help="list the errata")
    ap.add_argument("--n-random", type=int, default=6000)
    ap.add_argument("--n-climb", type=int, default=600)
    ap.add_argument("--n-sampler", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("-o", "--output", default=None, help="search: write the JSON here (default: stdout)")
    ns = ap.parse_args(argv)
    if ns.list or not ns.names:
        for name, fn in ERRATA.items():
            print(f"{name:28s} {fn.meta[1]}")
        return 0
    if ns.names == ["search"]:
        data = physical_search(ns.n_random, ns.n_climb, ns.n_sampler, ns.seed, ns.workers)
        text = json.dumps(data, indent=1)
        if ns.output:
            Path(ns.output).write_text(text + "\n", encoding="utf-8")
            print(f"wrote {ns.output}: {data['points_evaluated']} points in {data['elapsed_s']} s",
                  file=sys.stderr)
        else:
            print(text)
        return 0
    names = list(ERRATA) if ns.names == ["all"] else ns.names
    unknown = [n for n in names if n not in ERRATA]
    if unknown:
        print(f"unknown erratum: {', '.join(unknown)} (see --list)", file=sys.stderr)
        return 2
    ok = True
    for name in names:
        rep = run(name)
        print(rep.text())
        print()
        ok &= rep.verdict
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
