"""Command line for ``p3p-classify map``: an exact solution-count map as CSV (and optionally a PNG)."""
from __future__ import annotations

import sys

from p3p_classify.exact.rationals import InputError


def _fixed(text: str) -> dict:
    out = {}
    for part in filter(None, (s.strip() for s in text.split(","))):
        key, sep, value = part.partition("=")
        if not sep:
            raise InputError(f"--fixed expects NAME=VALUE pairs, got {part!r}")
        out[key.strip()] = value.strip()
    return out


def cmd_map(ns) -> int:
    from p3p_classify.research.maps import count_map
    try:
        m = count_map(_fixed(ns.fixed), (ns.x[0], ns.x[1], ns.x[2], int(ns.x[3])),
                      (ns.y[0], ns.y[1], ns.y[2], int(ns.y[3])), ns.count)
    except (InputError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    text = m.to_csv()
    if ns.output == "-":
        sys.stdout.write(text)
    else:
        with open(ns.output, "w", encoding="utf-8") as fh:
            fh.write(text)
    if ns.png:
        try:
            ax = m.plot()
        except ImportError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
        ax.figure.savefig(ns.png, dpi=120, bbox_inches="tight")
    cells = len(m.x_values) * len(m.y_values)
    print(f"map: {cells} cells, counts {sorted({c for row in m.counts for c in row if c is not None})}, "
          f"{len(m.infinite)} on curves", file=sys.stderr)
    return 0


def add_commands(sub) -> None:
    from p3p_classify.cli import research as cli_research
    cli_research.add_commands(sub)      # family, catalogue
    mp = sub.add_parser("map", help="exact solution-count map over a grid of two parameters")
    mp.add_argument("--fixed", required=True, metavar="p=..,q=..,r=..",
                    help="the three parameters that stay fixed, e.g. p=1/2,q=1/2,r=1/2")
    mp.add_argument("--x", nargs=4, required=True, metavar=("NAME", "LO", "HI", "N"))
    mp.add_argument("--y", nargs=4, required=True, metavar=("NAME", "LO", "HI", "N"))
    mp.add_argument("--count", choices=("physical", "real", "complex", "multiple"), default="physical")
    mp.add_argument("-o", "--output", default="-", help="CSV file (default: stdout)")
    mp.add_argument("--png", help="also draw the map (needs the plot extra: matplotlib)")
    mp.set_defaults(func=cmd_map)
