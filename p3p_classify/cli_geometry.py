"""Command line for scenes: ``pose-batch`` (scenes -> poses) and ``generate`` (exact scenes).

Thin clients of :func:`p3p_classify.pose.solve_scene` and
:func:`p3p_classify.generator.generate`; registered on the main parser by :mod:`p3p_classify.cli`.
"""
from __future__ import annotations

import json
import random
import sys

from .cli import _Number          # JSON number tokens, read exactly from their decimal text
from .numbers import InputError, json_number_to_rational, to_rational

SCENE_KEYS = ("world", "bearings", "pixels", "K")


class _NonFinite(str):
    """NaN / Infinity / -Infinity, which Python's json module accepts: rejected with its name."""


def _exact_tree(value, where: str):
    """Nested lists of JSON numbers / rational strings -> nested lists of fmpq."""
    if isinstance(value, list):
        return [_exact_tree(v, f"{where}[{i}]") for i, v in enumerate(value)]
    if isinstance(value, _NonFinite):
        raise InputError(f"{where}: not a finite number: {value}")
    if isinstance(value, _Number):
        return json_number_to_rational(str(value))
    if isinstance(value, str):
        return to_rational(value, where)
    raise InputError(f"{where}: expected a number or a rational string, got {json.dumps(value)}")


def _decimal_bound(value) -> str:
    from decimal import Decimal
    return str(Decimal(int(value.p)) / Decimal(int(value.q)))


def pose_line(line: str, digits: int = 30) -> dict:
    """One pose-batch line: a JSON scene in, its poses (or a specific error) out."""
    from .geometry import scene
    from .pose import solve_scene
    try:
        obj = json.loads(line, parse_float=_Number, parse_int=_Number, parse_constant=_NonFinite)
    except json.JSONDecodeError as e:
        return {"poses": [], "selected": None, "error": f"not JSON: {e.msg} at column {e.colno}"}
    if not isinstance(obj, dict):
        return {"poses": [], "selected": None, "error": f"not a JSON object: {type(obj).__name__}"}
    echoed = {k: v for k, v in json.loads(line).items() if k not in SCENE_KEYS}
    try:
        if "world" not in obj:
            raise InputError("missing key: world")
        args = {k: _exact_tree(obj[k], k) for k in SCENE_KEYS if k in obj}
        s = scene(args.pop("world"), args.pop("bearings", None), pixels=args.pop("pixels", None),
                  K=args.pop("K", None))
        res = solve_scene(s, digits)
        out = {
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
            "error": None,
        }
    except (InputError, ValueError, ArithmeticError) as e:
        out = {"poses": [], "selected": None, "error": str(e)}
    clash = sorted(set(echoed) & set(out))
    merged = dict(echoed)
    merged.update(out)
    if clash:
        note = f"input key(s) {', '.join(clash)} clash with output keys; output kept"
        merged["error"] = note if merged.get("error") is None else merged["error"] + "; " + note
    return merged


def cmd_pose_batch(ns) -> int:
    try:
        src = sys.stdin if ns.input == "-" else open(ns.input, encoding="utf-8")
        lines = [ln for ln in src.read().splitlines() if ln.strip()]
        dst = sys.stdout if ns.output == "-" else open(ns.output, "w", encoding="utf-8")
    except OSError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    errors = 0
    for line in lines:
        out = pose_line(line, ns.digits)
        errors += out["error"] is not None
        dst.write(json.dumps(out) + "\n")
    if dst is not sys.stdout:
        dst.close()
    print(f"pose-batch: {len(lines)} lines, {len(lines) - errors} solved, {errors} with errors", file=sys.stderr)
    return 0


def cmd_generate(ns) -> int:
    from .generator import GenerationFailed, generate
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
    from .generator import KINDS
    pb = sub.add_parser("pose-batch", help="solve a JSON-lines file of scenes (world + bearings or pixels + K)")
    pb.add_argument("input")
    pb.add_argument("-o", "--output", default="-")
    pb.add_argument("--digits", type=int, default=30)
    pb.set_defaults(func=cmd_pose_batch)
    g = sub.add_parser("generate", help="write exact rational scenes with ground truth")
    g.add_argument("--kind", default="generic", choices=KINDS)
    g.add_argument("-n", type=int, default=1)
    g.add_argument("-o", "--output", default="-")
    g.add_argument("--seed", type=int, default=None)
    g.add_argument("--points", type=int, choices=(3, 4), default=4, help="include the fourth point D (default)")
    g.add_argument("--perturb", type=to_rational, default=None,
                   help="move C along its ray by the factor 1 + EPS (near-degenerate family)")
    g.set_defaults(func=cmd_generate)
