"""Command line for scenes: ``pose-batch`` (scenes -> poses) and ``generate`` (exact scenes).

Thin clients of :func:`p3p_classify.geometry.pose.solve_scene` and
:func:`p3p_classify.geometry.generator.generate`; registered on the main parser by :mod:`p3p_classify.cli.app`.
"""
from __future__ import annotations

import json
import random
import sys

from p3p_classify.cli.args import positive_int
from p3p_classify.io.jsonl import exact_value, record, run
from p3p_classify.exact.rationals import InputError, to_rational

SCENE_KEYS = ("world", "bearings", "pixels", "K")
NO_POSES = {"poses": [], "selected": None}


def _decimal_bound(value) -> str:
    from decimal import Decimal
    return str(Decimal(int(value.p)) / Decimal(int(value.q)))


def _solve_scene(obj, digits: int) -> dict:
    from p3p_classify.geometry.scenes import scene
    from p3p_classify.geometry.pose import solve_scene
    if obj.get("world") is None:
        raise InputError("missing key: world")
    given = {k: obj[k] for k in SCENE_KEYS if obj.get(k) is not None}     # null counts as absent
    for k, v in given.items():
        if not isinstance(v, list):
            shown = str(v) if isinstance(v, str) and type(v) is not str else json.dumps(v)   # a JSON number token
            raise InputError(f"{k}: expected a list of rows, got {shown}")
    args = {k: exact_value(v, k, nested=True) for k, v in given.items()}
    s = scene(args.pop("world"), args.pop("bearings", None), pixels=args.pop("pixels", None), K=args.pop("K", None))
    res = solve_scene(s, digits)
    return {
        "poses": [pose.as_dict(digits) for pose in res.poses],
        "selected": res.selected,
        "selection": res.selection,
        "components": res.result.components,
        "triangular_sets": res.result.triangular_sets,
        "infinite": res.infinite,
        "curves": res.result.curves,
        "params": [str(v) for v in s.params],
        "exact_parameters": s.exact,
        "rationalised": None if s.rationalised is None else {
            k: (_decimal_bound(v) if k == "max_angle_rad" else v) for k, v in s.rationalised.items()},
        "flags": res.flags,
    }


def pose_line(line: str, digits: int = 30) -> dict:
    """One pose-batch line: a JSON scene in, its poses (or a specific error) out."""
    return record(line, SCENE_KEYS, lambda obj: _solve_scene(obj, digits), tuple(NO_POSES), NO_POSES)


def cmd_pose_batch(ns) -> int:
    return run(ns, pose_line, (ns.digits,), "pose-batch")


def cmd_generate(ns) -> int:
    from p3p_classify.geometry.generator import GenerationFailed, generate
    rng = random.Random(ns.seed)
    try:
        dst = sys.stdout if ns.output == "-" else open(ns.output, "w", encoding="utf-8")
    except OSError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    try:
        for _ in range(ns.n):
            rec = generate(ns.kind, rng, perturb=ns.perturb)
            if ns.points == 3:
                rec["world"], rec["bearings"] = rec["world"][:3], rec["bearings"][:3]
            dst.write(json.dumps(rec) + "\n")
    except (ValueError, GenerationFailed) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    finally:
        if dst is not sys.stdout:
            dst.close()
    print(f"generate: {ns.n} {ns.kind} scenes", file=sys.stderr)
    return 0


def add_commands(sub) -> None:
    from p3p_classify.geometry.generator import KINDS
    pb = sub.add_parser("pose-batch", help="solve a JSON-lines file of scenes (world + bearings or pixels + K)")
    pb.add_argument("input")
    pb.add_argument("-o", "--output", default="-")
    pb.add_argument("--digits", type=positive_int, default=30, help="significant digits of every number (default 30)")
    pb.add_argument("--workers", type=positive_int, default=1, help="processes to spread the lines over (order is kept)")
    pb.add_argument("--progress", choices=("auto", "always", "never"), default="auto")
    pb.set_defaults(func=cmd_pose_batch)
    g = sub.add_parser("generate", help="write exact rational scenes with ground truth")
    g.add_argument("--kind", default="generic", choices=KINDS)
    g.add_argument("-n", type=int, default=1, help="number of scenes")
    g.add_argument("-o", "--output", default="-")
    g.add_argument("--seed", type=int, default=None)
    g.add_argument("--points", type=int, choices=(3, 4), default=4, help="include the fourth point D (default)")
    g.add_argument("--perturb", type=to_rational, default=None,
                   help="move C along its ray by the factor 1 + EPS (near-degenerate family)")
    g.set_defaults(func=cmd_generate)
