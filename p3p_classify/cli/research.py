"""Command line for the research tools: ``family``, ``camera-map``, ``structure``, ``catalogue`` (and the output
checks ``map`` shares).

Output paths are checked before any computation, and a failed write (a full disk, a
closed pipe) prints an ``error:`` line instead of a traceback.
"""
from __future__ import annotations

import json
import os
import sys

from p3p_classify.errors import InputError, P3PError, exit_code

__all__ = ["add_commands", "check_output_path", "write_text", "progress_bar"]


def check_output_path(path: str | None, what: str = "output") -> None:
    """Raise InputError now if ``path`` cannot be written (missing folder, a folder, no permission)."""
    if path is None or path == "-":
        return
    if os.path.isdir(path):
        raise InputError(f"{what} {path!r} is a directory")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise InputError(f"{what} {path!r}: the directory {folder!r} does not exist")
    if os.path.exists(path) and not os.access(path, os.W_OK) or not os.path.exists(path) and \
            not os.access(folder, os.W_OK):
        raise InputError(f"{what} {path!r} is not writable")


def write_text(path: str, text: str) -> None:
    """Write ``text`` to ``path`` ('-': stdout); OSError becomes InputError with the reason in words."""
    try:
        if path == "-":
            sys.stdout.write(text)
            sys.stdout.flush()
        else:
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(text)
    except OSError as e:
        raise InputError(f"cannot write {'stdout' if path == '-' else repr(path)}: {e.strerror or e}") from None


def use_file_backend() -> None:
    """Pick matplotlib's non-interactive Agg backend: the CLI only writes PNG files.

    Only the command line does this; the plot functions of :mod:`p3p_classify.research` keep the
    caller's backend (a notebook's inline display).  Call it before the first pyplot import.
    """
    try:
        import matplotlib
    except ImportError:
        raise ImportError("plotting needs matplotlib: pip install 'p3p_classify[plot]'") from None
    matplotlib.use("Agg")


def save_figure(fig, path: str) -> None:
    try:
        fig.savefig(path, dpi=120, bbox_inches="tight")
    except OSError as e:
        raise InputError(f"cannot write {path!r}: {e.strerror or e}") from None


def progress_bar(enabled: bool, unit: str = "lines"):
    """A ``progress(done, total)`` callback drawing the stderr bar of :mod:`p3p_classify.io.runner`,
    counting ``unit`` (camera-map: "rows"; family: "values of t", the critical values and samples solved)."""
    if not enabled:
        return None
    from p3p_classify.io.runner import _progress

    def show(done, total):
        _progress(done, total, unit=unit)
        if done >= total:
            print(file=sys.stderr)
    return show


def _wants_progress(ns) -> bool:
    mode = getattr(ns, "progress", "auto")
    return mode == "always" or (mode == "auto" and sys.stderr.isatty())


def _fail(e: BaseException) -> int:
    print(f"error: {e}", file=sys.stderr)
    return exit_code(e) if isinstance(e, P3PError) else 2


# ---- family -------------------------------------------------------------------------------------------

def _points(text: str):
    rows = [r for r in text.split(";")]
    if len(rows) != 3:
        raise InputError(f"--points expects three points 'AX,AY,AZ;BX,BY,BZ;CX,CY,CZ', got {len(rows)}")
    out = []
    for name, row in zip("ABC", rows):
        vals = [v.strip() for v in row.split(",")]
        if len(vals) != 3:
            raise InputError(f"point {name} needs three coordinates, got {row!r}")
        out.append(vals)
    return out


def cmd_family(ns) -> int:
    from p3p_classify.research.families import family
    try:
        check_output_path(ns.png, "--png")
        lo, hi = (ns.range if ns.range else (None, None))
        progress = progress_bar(_wants_progress(ns), "values of t")
        if ns.params is not None:
            if ns.points is not None:
                raise InputError("--points goes with --camera (a camera path over world points A, B, C); "
                                 "a parameter family (--params) has no world points")
            fam = family(ns.params, lo=lo, hi=hi, progress=progress)
        else:
            if ns.points is None:
                raise InputError("--camera needs --points")
            fam = family(points=_points(ns.points), camera=ns.camera, lo=lo, hi=hi, progress=progress)
        if ns.json:
            write_text("-", json.dumps(fam.to_dict(ns.digits), indent=2) + "\n")
        else:
            write_text("-", _family_text(fam, ns.digits))
        if ns.png:
            from p3p_classify.research.families import plot_family
            use_file_backend()
            ax = plot_family(fam)
            save_figure(ax.figure, ns.png)
    except (P3PError, ImportError) as e:
        return _fail(e)
    return 0


def _fmt_counts(d) -> str:
    if not d.get("defined", True):
        return "undefined (pole of the parametrisation or camera on a world point)"
    from p3p_classify.research.curves import describe_counts
    if d["curve"]:
        return describe_counts(d)
    return describe_counts(d) + (f"; components {d['components']}" if d.get("components") is not None else "")


def _family_text(fam, digits: int) -> str:
    d = fam.to_dict(digits)
    lines = [f"family          {d['family']}",
             f"borders         {'proven complete' if d['proven'] else 'NOT proven complete'}"
             f" ({len(d['critical'])} critical values)"]
    if d["identically_zero"]:
        lines.append(f"on the strata   {', '.join(n + ' = 0' for n in d['identically_zero'])} for every t")
    for note in d["notes"]:
        lines.append(f"note            {note}")
    for iv, crit in zip(d["intervals"], d["critical"] + [None]):
        lo = "-inf" if iv["lo"] is None else iv["lo"]
        hi = "+inf" if iv["hi"] is None else iv["hi"]
        lines.append(f"  ({lo}, {hi})  {_fmt_counts(iv)}   [sample t = {iv['sample']}]")
        if crit is not None:
            lines.append(f"t = {crit['t']}  {_fmt_counts(crit)}"
                         + (f"; multiplicities {crit['multiplicities']}" if crit.get("multiplicities") else ""))
            lines.append(f"      root of {crit['polynomial']} in [{crit['interval'][0]}, {crit['interval'][1]}]:"
                         f" {'; '.join(crit['reasons'])}")
    return "\n".join(lines) + "\n"


# ---- camera-map ----------------------------------------------------------------------------------------

def cmd_camera_map(ns) -> int:
    from p3p_classify.io.runner import scheduler_map
    from p3p_classify.research.camera_maps import camera_map
    try:
        check_output_path(ns.output, "-o")
        check_output_path(ns.png, "--png")
        m = camera_map(_points(ns.points), ns.plane, ns.range[:2], ns.range[2:], ns.n, workers=ns.workers,
                       progress=progress_bar(_wants_progress(ns), "rows"), mapper=scheduler_map(ns.scheduler))
        write_text(ns.output, m.to_csv())
        if ns.png:
            from p3p_classify.research.slices import camera_slice, plot_borders
            use_file_backend()
            ax = m.plot()
            plot_borders(camera_slice(m.points, m.plane), ax, (m.u_values[0], m.u_values[-1]),
                         (m.v_values[0], m.v_values[-1]))
            save_figure(ax.figure, ns.png)
    except (P3PError, ImportError) as e:
        return _fail(e)
    from collections import Counter
    status = Counter(r[4] for r in m.rows)
    counts = sorted({r[3] for r in m.rows if r[3] is not None})
    print(f"camera-map: {len(m.rows)} cells, counts {counts}, " + ", ".join(f"{v} {k}" for k, v in sorted(status.items())),
          file=sys.stderr)
    return 0


# ---- structure -----------------------------------------------------------------------------------------

def cmd_structure(ns) -> int:
    from p3p_classify.research.structure import camera_structure, point_structure
    try:
        if ns.params is not None:
            if ns.points is not None:
                raise InputError("--points goes with --camera (a scene); a parameter point (--params) has "
                                 "no world points")
            values = [v.strip() for v in ns.params.split(",")]
            s = point_structure(values)
            text = _point_structure_text(values, s)
        else:
            if ns.points is None:
                raise InputError("--camera needs --points")
            points = _points(ns.points)
            camera = [v.strip() for v in ns.camera.split(",")]
            if len(camera) != 3:
                raise InputError(f"--camera expects three coordinates 'X,Y,Z', got {ns.camera!r}")
            s = camera_structure(points, camera)
            text = _camera_structure_text(ns.points, ns.camera, s)
        write_text("-", json.dumps(s, indent=2) + "\n" if ns.json else text)
    except P3PError as e:
        return _fail(e)
    return 0


_SIMPLE = {1: "simple", 2: "double", 3: "triple", 4: "quadruple"}


def _multiplicity_words(m) -> str:
    return f"multiplicity {m} ({_SIMPLE.get(m, f'{m}-fold')})"


def _curve_lines(s) -> list:
    return [f"curve           {c['equation']} = 0, a curve of solutions: "
            + ("it has physical points (infinitely many physical solutions)" if c["physical"]
               else "no physical point (outside the physical region)") for c in s["curves"]]


def _point_structure_text(values, s) -> str:
    from p3p_classify.research.curves import describe_counts
    from p3p_classify.table.decomposition import PARAMETERS
    lines = ["parameters      " + "  ".join(f"{k} = {v}" for k, v in zip(PARAMETERS, values)),
             f"components      {', '.join(f'C{c}' for c in s['components'])}",
             f"solutions       {describe_counts(s)}"]
    for i, sol in enumerate(s["solutions"], 1):
        m = sol["multiplicity"]
        note = {2: ": the scene with this pose has its camera on the danger cylinder",
                3: ": a triple solution (the camera of this pose on a special generatrix of the danger cylinder)"}
        lines.append(f"  [{i}] physical  x = {sol['x']}  y = {sol['y']}  {_multiplicity_words(m)}"
                     + note.get(m, "" if m == 1 else ": the camera of this pose on the danger cylinder"))
    if s["multiplicities"]:
        lines.append("isolated        multiplicities of every distinct isolated complex solution: "
                     + ", ".join(str(m) for m in s["multiplicities"]))
    lines += _curve_lines(s)
    return "\n".join(lines) + "\n"


def _camera_structure_text(points, camera, s) -> str:
    from p3p_classify.research.curves import describe_counts
    def yes(flag):
        return "yes" if flag else "no"
    true = s["true_multiplicity"]
    lines = [f"scene           A, B, C = {points}; camera O = {camera}",
             f"danger cylinder {yes(s['on_danger_cylinder'])}  (the cylinder through the circumcircle of A, B, C, "
             "perpendicular to their plane; decided in rationals)",
             f"generatrix      {yes(s['on_special_generatrix'])}  (a line of that cylinder where the true solution "
             "is triple)",
             f"circumcircle    {yes(s['on_circumcircle'])}  (the circle through A, B, C: a curve of solutions there)",
             f"rays            {'coplanar (the camera in the plane of A, B, C)' if s['coplanar_rays'] else 'not coplanar'}",
             f"solutions       {describe_counts(s)}  (in the rescaled unknowns xi, eta)",
             "true pose       (xi, eta) = (1, 1): " + ("on the curve of solutions" if true is None
                                                       else _multiplicity_words(true))]
    if s["multiplicities"]:
        lines.append("isolated        multiplicities of every distinct isolated complex solution: "
                     + ", ".join(str(m) for m in s["multiplicities"]))
    if s["physical_multiplicities"]:
        lines.append("physical        multiplicities of the isolated physical solutions: "
                     + ", ".join(str(m) for m in s["physical_multiplicities"]))
    lines += _curve_lines(s)
    return "\n".join(lines) + "\n"


# ---- catalogue ----------------------------------------------------------------------------------------

def cmd_catalogue(ns) -> int:
    from p3p_classify.research import catalogue
    try:
        rows = catalogue.load()
        if ns.json:
            write_text("-", "".join(json.dumps(r) + "\n" for r in rows))
        else:
            write_text("-", catalogue.summary_table(rows))
    except P3PError as e:
        return _fail(e)
    return 0


def add_commands(sub) -> None:
    from p3p_classify.cli.args import positive_int
    from p3p_classify.io.runner import add_scheduler_argument
    f = sub.add_parser("family", help="exact classification along a one-parameter family (critical values of t)")
    src = f.add_mutually_exclusive_group(required=True)
    src.add_argument("--params", metavar="P,Q,R,A,B",
                     help="five comma-separated rational expressions in t, e.g. 't,t,t,1,1'")
    src.add_argument("--camera", metavar="X,Y,Z", help="the camera centre O(t): three rational expressions in t")
    f.add_argument("--points", metavar="AX,AY,AZ;BX,BY,BZ;CX,CY,CZ", help="world points A, B, C (with --camera)")
    f.add_argument("--range", nargs=2, metavar=("LO", "HI"), help="restrict t to (LO, HI) (default: all of R)")
    f.add_argument("--json", action="store_true", help="print the result as JSON")
    f.add_argument("--digits", type=positive_int, default=20, help="significant digits of each critical value")
    f.add_argument("--png", help="draw the counts against t (needs matplotlib)")
    f.add_argument("--progress", choices=("auto", "always", "never"), default="auto",
                   help="progress bar on stderr (auto: when stderr is a terminal)")
    f.set_defaults(func=cmd_family)
    cm = sub.add_parser("camera-map", help="exact physical counts for camera positions on a grid over a plane")
    cm.add_argument("--points", required=True, metavar="AX,AY,AZ;BX,BY,BZ;CX,CY,CZ", help="world points A, B, C")
    cm.add_argument("--plane", required=True, metavar="PLANE",
                    help="'z=H' (u = X, v = Y), 'triangle' (the plane of A, B, C: origin A, u along B - A), "
                         "or 'PX,PY,PZ;D1X,D1Y,D1Z;D2X,D2Y,D2Z' (a point and two directions)")
    cm.add_argument("--range", required=True, nargs=4, metavar=("U0", "U1", "V0", "V1"))
    cm.add_argument("--n", required=True, type=positive_int, help="grid points per side (N x N cells)")
    cm.add_argument("-o", "--output", default="-", help="CSV file (default: stdout)")
    cm.add_argument("--png", help="also draw the map (needs matplotlib)")
    cm.add_argument("--workers", type=positive_int, default=1, help="processes (rows are spread over them)")
    cm.add_argument("--progress", choices=("auto", "always", "never"), default="auto",
                    help="progress bar on stderr (auto: when stderr is a terminal)")
    add_scheduler_argument(cm)          # one task per row, as --workers
    cm.set_defaults(func=cmd_camera_map)
    st = sub.add_parser("structure", help="multiplicity of each solution, and where the camera is "
                        "(danger cylinder, triple-solution generatrix, circumcircle), exactly")
    what = st.add_mutually_exclusive_group(required=True)
    what.add_argument("--params", metavar="P,Q,R,A,B", help="a parameter point: five comma-separated rationals")
    what.add_argument("--camera", metavar="X,Y,Z", help="the camera centre O of a scene (with --points)")
    st.add_argument("--points", metavar="AX,AY,AZ;BX,BY,BZ;CX,CY,CZ", help="world points A, B, C (with --camera)")
    st.add_argument("--json", action="store_true", help="print the result as JSON")
    st.set_defaults(func=cmd_structure)
    c = sub.add_parser("catalogue", help="the catalogue of strata: exact instances, components, rational scenes")
    c.add_argument("--json", action="store_true", help="print the catalogue records (JSON lines)")
    c.set_defaults(func=cmd_catalogue)
