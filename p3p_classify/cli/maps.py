"""Command line for ``p3p-classify map``: an exact solution-count map as CSV (and optionally a PNG)."""
from __future__ import annotations

import json
import sys

from p3p_classify.exact.rationals import InputError


MAX_CELLS = 250_000      # about 1 ms and a few hundred bytes per cell: larger grids are refused


def _fixed(text: str) -> dict:
    out = {}
    for part in filter(None, (s.strip() for s in text.split(","))):
        key, sep, value = part.partition("=")
        if not sep:
            raise InputError(f"--fixed expects NAME=VALUE pairs, got {part!r}")
        key = key.strip()
        if key in out:
            raise InputError(f"--fixed names {key!r} twice ({key}={out[key]} and {key}={value.strip()})")
        out[key] = value.strip()
    return out


def _size(text: str, axis: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise InputError(f"--{axis} N must be an integer, got {text!r}") from None
    if n < 2:
        raise InputError(f"--{axis} N must be at least 2, got {n}")
    return n


def _slice(fixed: dict, x_name: str, y_name: str):
    from p3p_classify.research.slices import parameter_slice
    from p3p_classify.table.decomposition import PARAMETERS
    if x_name not in PARAMETERS or y_name not in PARAMETERS or x_name == y_name:
        raise InputError("the axes must be two different parameters of p, q, r, a, b")
    missing = [k for k in PARAMETERS if k not in fixed and k not in (x_name, y_name)]
    if missing:
        raise InputError(f"--fixed must give {', '.join(missing)}")
    return parameter_slice(fixed, x_name, y_name)


def _border_list(slice_) -> list:
    """The exact border curves with the axes' own names for X and Y."""
    out = []
    for item in slice_.to_list():
        text = item["polynomial"].replace("X", "{X}").replace("Y", "{Y}")
        out.append({**item, "polynomial": text.format(X=slice_.x_name, Y=slice_.y_name)})
    return out


def cmd_map(ns) -> int:
    from p3p_classify.cli.research import check_output_path, progress_bar, save_figure, use_file_backend, write_text
    from p3p_classify.errors import P3PError, exit_code
    from p3p_classify.io.runner import scheduler_map
    from p3p_classify.research.maps import count_map
    try:
        check_output_path(ns.output, "-o")
        check_output_path(ns.png, "--png")
        nx, ny = _size(ns.x[3], "x"), _size(ns.y[3], "y")
        if nx * ny > MAX_CELLS:
            raise InputError(f"a {nx} x {ny} grid has {nx * ny} cells, more than the {MAX_CELLS} this command "
                             "computes in one run (about 1 ms and a few hundred bytes of output each): "
                             "split the range into several maps")
        check_output_path(ns.borders, "--borders")
        show = ns.progress == "always" or (ns.progress == "auto" and sys.stderr.isatty())
        fixed = _fixed(ns.fixed)
        slice_ = None
        if ns.borders or ns.png or ns.partition:
            slice_ = _slice(fixed, ns.x[0], ns.y[0])
        if ns.borders:
            write_text(ns.borders, json.dumps(_border_list(slice_), indent=2) + "\n")
        if ns.lower_cells and not ns.partition:
            raise InputError("--lower-cells goes with --partition")
        if ns.partition:
            if ns.scheduler:
                raise InputError("--scheduler spreads the rows of the grid; --partition runs in this process")
            from p3p_classify.research.slices import partition
            cells = partition(slice_, ns.x[1:3], ns.y[1:3], progress=progress_bar(show))
            out = {"x": ns.x[0], "y": ns.y[0], "fixed": fixed, "borders": _border_list(slice_), "cells": cells}
            lower = ""
            if ns.lower_cells:
                from p3p_classify.research.slice_cells import lower_cells
                out.update(lower_cells(slice_, ns.x[1:3], ns.y[1:3], fibres=ns.lower_cells == "all"))
                lower = f", {len(out['arcs'])} arcs over {len(out['critical_x'])} critical values" + (
                    f", {sum(len(f['points']) for f in out['fibres'])} points" if ns.lower_cells == "all" else "")
            write_text(ns.output, json.dumps(out, indent=1) + "\n")
            print(f"map: certified partition with {len(cells)} open cells{lower}, {len(slice_.borders)} border "
                  "curves", file=sys.stderr)
            return 0
        m = count_map(fixed, (ns.x[0], ns.x[1], ns.x[2], nx), (ns.y[0], ns.y[1], ns.y[2], ny), ns.count,
                      progress=progress_bar(show), mapper=scheduler_map(ns.scheduler))
        write_text(ns.output, m.to_csv())
        if ns.png:
            from p3p_classify.research.slices import plot_borders
            use_file_backend()
            ax = m.plot()
            plot_borders(slice_, ax, (m.x_values[0], m.x_values[-1]), (m.y_values[0], m.y_values[-1]))
            save_figure(ax.figure, ns.png)
    except (P3PError, ValueError, ImportError) as e:
        print(f"error: {e}", file=sys.stderr)
        return exit_code(e) if isinstance(e, P3PError) else 2
    cells = len(m.x_values) * len(m.y_values)
    print(f"map: {cells} cells, counts {sorted({c for row in m.counts for c in row if c is not None})}, "
          f"{len(m.infinite)} on curves", file=sys.stderr)
    return 0


def add_commands(sub) -> None:
    from p3p_classify.cli import research as cli_research
    from p3p_classify.io.runner import add_scheduler_argument
    cli_research.add_commands(sub)      # family, catalogue
    mp = sub.add_parser("map", help="exact solution-count map over a grid of two parameters")
    mp.add_argument("--fixed", required=True, metavar="p=..,q=..,r=..",
                    help="the three parameters that stay fixed, e.g. p=1/2,q=1/2,r=1/2")
    mp.add_argument("--x", nargs=4, required=True, metavar=("NAME", "LO", "HI", "N"))
    mp.add_argument("--y", nargs=4, required=True, metavar=("NAME", "LO", "HI", "N"))
    mp.add_argument("--count", choices=("physical", "real", "complex", "multiple"), default="physical")
    mp.add_argument("-o", "--output", default="-", help="CSV file (default: stdout)")
    mp.add_argument("--png", help="also draw the map (needs the plot extra: matplotlib)")
    mp.add_argument("--borders", metavar="FILE.json",
                    help="also write the exact border curves of the slice (polynomials in the two axes)")
    mp.add_argument("--partition", action="store_true",
                    help="instead of the grid, write (to -o, JSON) the certified partition: the open cells of "
                         "constant count, each with an exact sample point and its counts")
    mp.add_argument("--lower-cells", choices=("arcs", "all"), default=None,
                    help="with --partition, also the lower-dimensional cells (parameter slices): 'arcs' the arcs "
                         "of the border curves and the critical values, 'all' also the points and vertical "
                         "segments over each critical value (slower); counts exact at each cell's sample point")
    mp.add_argument("--progress", choices=("auto", "always", "never"), default="auto",
                    help="progress bar on stderr (auto: when stderr is a terminal)")
    add_scheduler_argument(mp)          # one task per row of the grid
    mp.set_defaults(func=cmd_map)
