"""Command line for ground truth: ``dataset`` (exact scenes for float solvers) and ``evaluate``.

Thin clients of :func:`p3p_classify.groundtruth.dataset` and :func:`p3p_classify.groundtruth.evaluate`;
registered on the main parser by :func:`p3p_classify.cli.app.build_parser`.
"""
from __future__ import annotations

import argparse
import json
import sys
import warnings

from p3p_classify.cli.args import positive_int
from p3p_classify.errors import InputError
from p3p_classify.io.runner import add_scheduler_argument, scheduler_map

__all__ = ["add_commands", "cmd_dataset", "cmd_evaluate"]


def _positive_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text.strip()!r}") from None
    if not v > 0 or v == float("inf"):
        raise argparse.ArgumentTypeError(f"must be a positive finite number, got {text.strip()}")
    return v


def _range(text: str) -> tuple[float, float]:
    lo, sep, hi = text.partition(",")
    if not sep:
        raise argparse.ArgumentTypeError(f"expected MIN,MAX, got {text.strip()!r}")
    lo, hi = _positive_float(lo), _positive_float(hi)
    if lo > hi:
        raise argparse.ArgumentTypeError(f"MIN must not exceed MAX, got {lo},{hi}")
    return lo, hi


def _fov(text: str) -> float:
    v = _positive_float(text)
    if v >= 180:
        raise argparse.ArgumentTypeError(f"the field of view must be below 180 degrees, got {v}")
    return v


def _progress(show: bool, what: str):
    if not show:
        return None

    def report(done, total):
        print(f"\r{what}: {done}/{total}", end="" if done < total else "\n", file=sys.stderr, flush=True)
    return report


def _show_progress(mode: str) -> bool:
    return mode == "always" or (mode == "auto" and sys.stderr.isatty())


def cmd_dataset(ns) -> int:
    from p3p_classify.cli.geometry import write_text
    from p3p_classify.geometry.generator import GenerationFailed
    from p3p_classify.groundtruth.datasets import DatasetNote, dataset, write_dataset
    if ns.mix and ns.kind:
        print("error: give --kind or --mix, not both", file=sys.stderr)
        return 2
    kinds = ["mix"] if ns.mix else (ns.kind or ["generic"])
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", DatasetNote)
            recs = dataset(kinds, ns.n, ns.seed, workers=ns.workers, mapper=scheduler_map(ns.scheduler),
                           relabel=ns.relabel, fov_deg=ns.fov,
                           depth_range=ns.depth_range, world_offset=ns.world_offset,
                           focal=(ns.focal, 0, 0), rounding=not ns.no_rounding,
                           progress=_progress(_show_progress(ns.progress), "dataset"))
    except GenerationFailed as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    for w in caught:            # how a mix departs from its blend, in words; other warnings as they came
        if issubclass(w.category, DatasetNote):
            print(f"note: {w.message}", file=sys.stderr)
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    fmt = ns.format
    if ns.output == "-" and fmt in (None, "jsonl"):
        status = write_text(ns.output, (json.dumps(r) + "\n" for r in recs))
    elif ns.output == "-":      # npz / Parquet bytes on standard output, as gzip does: not onto a terminal
        if sys.stdout.isatty():
            raise InputError(f"{fmt} is binary: give -o FILE or redirect standard output")
        write_dataset(recs, sys.stdout.buffer, fmt)
        sys.stdout.buffer.flush()
        status = 0
    else:                       # errors (P3PError, OSError) are reported by cli.app.main
        write_dataset(recs, ns.output, fmt)
        status = 0
    if status == 0:
        scenes = len({r["scene_id"] for r in recs})
        print(f"dataset: {len(recs)} records from {scenes} scenes ({', '.join(kinds)})", file=sys.stderr)
    return status


def cmd_evaluate(ns) -> int:
    from p3p_classify.cli.geometry import write_text
    from p3p_classify.groundtruth.datasets import load_dataset
    from p3p_classify.groundtruth.evaluation import evaluate
    data = load_dataset(ns.dataset)         # errors (P3PError, OSError) are reported by cli.app.main
    report = evaluate(data, ns.solver, tols=ns.tol or (1e-4, 1e-6, 1e-9), match_tol=ns.match_tol,
                      residual_tol=ns.residual_tol, rvec=ns.rvec, mapper=scheduler_map(ns.scheduler),
                      progress=_progress(_show_progress(ns.progress), "evaluate"))
    if ns.json:
        text = json.dumps(report.to_dict(), indent=1) + "\n"
    elif ns.markdown:
        text = report.markdown(ns.by_stratum)
    else:
        text = report.table(ns.by_stratum) + "\n"
    status = write_text(ns.output, [text])
    if ns.plots and status == 0:
        from p3p_classify.groundtruth.report import plots
        try:
            paths = plots(report, ns.plots)
        except ImportError:
            print("error: --plots needs matplotlib: pip install 'p3p_classify[plot]'", file=sys.stderr)
            return 1
        print(f"evaluate: plots in {', '.join(paths)}", file=sys.stderr)
    return status


def add_commands(sub) -> None:
    """Register ``dataset`` and ``evaluate`` on the main parser's subcommands."""
    from p3p_classify.cli.geometry import KIND_HELP, kind_argument
    from p3p_classify.groundtruth.datasets import MIX
    d = sub.add_parser("dataset", help="exact scenes with every exact pose, float64 inputs and the rounding control",
                       formatter_class=argparse.RawDescriptionHelpFormatter,
                       epilog=KIND_HELP + "\n\n--mix draws each scene's kind with these weights:\n"
                       + "\n".join(f"  {w}  '{k}'" for k, w in MIX.items()))
    d.add_argument("--kind", action="append", metavar="KIND", type=kind_argument,
                   help="generator kind (repeat for several; n scenes of each; default generic); see the list below")
    d.add_argument("--mix", action="store_true", help="n scenes of the documented blend of every kind (below)")
    d.add_argument("-n", type=positive_int, default=100, help="scenes per kind (default 100)")
    d.add_argument("--seed", type=int, default=0, help="random seed (default 0); the same records for any --workers")
    d.add_argument("--relabel", choices=("none", "random", "all"), default="none",
                   help="labelling of A, B, C: as generated, one random permutation, or all six as records "
                        "sharing a scene_id (default none)")
    d.add_argument("--fov", type=_fov, default=None, metavar="DEG",
                   help="full field of view in degrees: every bearing within DEG/2 of the optical axis (rejection)")
    d.add_argument("--depth-range", type=_range, default=None, metavar="MIN,MAX",
                   help="scale each scene so that |OA|, |OB|, |OC| lie in [MIN, MAX]")
    d.add_argument("--world-offset", type=_positive_float, default=None, metavar="S",
                   help="move the world origin by a random vector with coordinates in [-S, S]")
    d.add_argument("--focal", type=_positive_float, default=1.0,
                   help="focal length f of K = [[f,0,0],[0,f,0],[0,0,1]] for image_points (default 1: K = I)")
    d.add_argument("--no-rounding", action="store_true",
                   help="skip the rounding control (the exact solutions of the float64 input)")
    d.add_argument("-o", "--output", default="-", help="output file (default stdout); .npz and .parquet pick the format")
    d.add_argument("--format", choices=("jsonl", "npz", "parquet"), default=None,
                   help="file format (default from the file name, else JSON lines)")
    d.add_argument("--workers", type=positive_int, default=1, help="processes to spread the scenes over")
    add_scheduler_argument(d)
    d.add_argument("--progress", choices=("auto", "always", "never"), default="auto",
                   help="progress on stderr (auto: when stderr is a terminal)")
    d.set_defaults(func=cmd_dataset)
    e = sub.add_parser("evaluate", help="score float P3P solvers against an exact dataset")
    e.add_argument("dataset", help="a file written by `dataset` (JSON lines, .npz or .parquet)")
    e.add_argument("--solver", action="append", required=True, metavar="NAME",
                   help="opencv-p3p, opencv-ap3p, poselib, or module:function (f(bearings, world) -> [(R, t)]); repeat")
    e.add_argument("--rvec", action="store_true", help="module:function solvers return OpenCV's (rvec, tvec)")
    e.add_argument("--tol", type=_positive_float, action="append", metavar="TOL",
                   help="tolerance for 'found' (repeat; default 1e-4, 1e-6, 1e-9)")
    e.add_argument("--match-tol", type=_positive_float, default=None,
                   help="tolerance for matching, duplicates and spurious poses (default: the middle --tol)")
    e.add_argument("--residual-tol", type=_positive_float, default=1e-6,
                   help="largest bearing residual (radians) of a valid pose (default 1e-6)")
    fmt = e.add_mutually_exclusive_group()
    fmt.add_argument("--json", action="store_true", help="the report as JSON (rows: one per solver x kind)")
    fmt.add_argument("--markdown", action="store_true", help="the table as Markdown")
    e.add_argument("--by-stratum", action="store_true",
                   help="one table row per solver x kind x stratum (the vanishing conditions as labelled)")
    e.add_argument("-o", "--output", default="-", help="output file (default stdout)")
    e.add_argument("--plots", metavar="DIR", help="write found-rate bars and error plots (PNG) to DIR")
    e.add_argument("--progress", choices=("auto", "always", "never"), default="auto",
                   help="progress on stderr (auto: when stderr is a terminal)")
    add_scheduler_argument(e)           # each solver call is timed on the worker that makes it
    e.set_defaults(func=cmd_evaluate)
