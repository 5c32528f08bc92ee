"""Command line for scenes: ``pose-batch`` (scenes -> poses) and ``generate`` (exact scenes).

Thin clients of :func:`p3p_classify.geometry.pose.solve_scene` and
:func:`p3p_classify.geometry.generator.generate`; registered on the main parser by :mod:`p3p_classify.cli.app`.
"""
from __future__ import annotations

import argparse
import json
import os
import random
import sys

from p3p_classify.cli.args import positive_int
from p3p_classify.io.jsonl import dumps, exact_value, record
from p3p_classify.io.lane import _ENC, echo_text, exact_numbers, parse_raw, verified
from p3p_classify.io.runner import add_scheduler_argument, add_stream_arguments, run, scheduler_map
from p3p_classify.exact.rationals import InputError, to_rational
from p3p_classify.geometry.generator import KINDS

SCENE_KEYS = ("world", "bearings", "pixels", "K")
NO_POSES = {"poses": [], "selected": None}
#: the kinds one per line, quoted (kind names contain commas and spaces), for --help epilogs
KIND_HELP = "kinds (quote them on the command line):\n" + "\n".join(f"  '{k}'" for k in KINDS)


def kind_argument(text: str) -> str:
    """argparse type for --kind: a generator kind, with the quoted list when it is not one."""
    if text.strip() in KINDS:
        return text.strip()
    raise argparse.ArgumentTypeError(f"unknown kind {text.strip()!r}; choose from " + ", ".join(f"'{k}'" for k in KINDS))


def write_text(path: str, chunks) -> int:
    """Write text chunks to ``path`` (``-``: stdout); 0, or 1 with an ``error:`` line on a full disk.

    A reader that closes the pipe early (``| head``) ends the command quietly: stdout is pointed at
    /dev/null so that the interpreter's final flush cannot raise again.
    """
    dst = None
    try:
        dst = sys.stdout if path == "-" else open(path, "w", encoding="utf-8")
        for chunk in chunks:
            dst.write(chunk)
        dst.flush()
        if dst is not sys.stdout:
            dst.close()
        return 0
    except BrokenPipeError:
        raise                   # cli.app.main ends quietly with 141, as for every command
    except OSError as e:
        print(f"error: {e.strerror or e}: {path if path != '-' else 'stdout'}", file=sys.stderr)
        if dst is sys.stdout:
            _silence_stdout()
        elif dst is not None:
            try:
                dst.close()
            except OSError:
                pass
        return 1


def _silence_stdout() -> None:
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def _decimal_bound(value) -> str:
    from decimal import Decimal
    return str(Decimal(int(value.p)) / Decimal(int(value.q)))


def _binary(value):
    """JSON number tokens (str subclasses) -> their float64 binary value, exactly; lists recursively."""
    if isinstance(value, list):
        return [_binary(v) for v in value]
    if isinstance(value, str) and type(value) is not str:
        as_float = float(str(value))          # NaN/Infinity tokens and 1e400 give a specific InputError below
        return to_rational(as_float, f"the JSON number {value} read as a float64")
    return value


def _solve_scene(obj, digits: int, exact: bool = False, echo: bool = False, binary: bool = False) -> dict:
    if obj.get("world") is None:
        raise InputError("missing key: world")
    given = {k: obj[k] for k in SCENE_KEYS if obj.get(k) is not None}     # null counts as absent
    for k, v in given.items():
        if not isinstance(v, list):
            shown = str(v) if isinstance(v, str) and type(v) is not str else json.dumps(v)   # a JSON number token
            raise InputError(f"{k}: expected a list of rows, got {shown}")
    if binary:
        given = {k: _binary(v) for k, v in given.items()}
    return _scene_answer({k: _exact_rows(v, k) for k, v in given.items()}, digits, exact, echo)


def _scene_answer(rows: dict, digits: int, exact: bool, echo: bool) -> dict:
    """The output keys of a scene line from its exact rows (world, and bearings or pixels and K):
    the general path and the fast lane (:func:`pose_fast`) both end here."""
    from p3p_classify.geometry.scenes import scene
    from p3p_classify.geometry.pose import solve_scene
    s = scene(rows["world"], rows.get("bearings"), pixels=rows.get("pixels"), K=rows.get("K"))
    # echoed once scene() has validated the rows (a malformed row gets its specific error first)
    echoed = {k: [[str(c) for c in row] for row in v] for k, v in rows.items()} if echo else {}
    res = solve_scene(s, digits)
    return {
        **echoed,
        "poses": [pose.as_dict(digits, rationals=exact) for pose in res.poses],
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


def _exact_rows(value, key):
    """Rows of JSON values -> exact values, keeping those already exact (``--numbers binary`` made them fmpq)."""
    from flint import fmpq
    out = []
    for i, row in enumerate(value):
        if isinstance(row, list):
            out.append([c if isinstance(c, fmpq) else exact_value(c, f"{key}[{i}][{j}]", nested=True)
                        for j, c in enumerate(row)])
        else:
            out.append(row if isinstance(row, fmpq) else exact_value(row, f"{key}[{i}]", nested=True))
    return out


def pose_line(line: str, digits: int = 30, exact: bool = False, echo: bool = False, binary: bool = False) -> dict:
    """One pose-batch line: a JSON scene in, its poses (or a specific error) out.

    ``exact``: exact poses as "n/d"; ``echo``: the scene's world/bearings (pixels/K) echoed as "n/d";
    ``binary``: JSON numbers read as the float64 they denote (a float64 dataset fed back as is).
    This is the general path (:func:`p3p_classify.io.jsonl.record`); ``pose-batch`` runs
    :func:`pose_fast`, which gives the same bytes faster on the common line shape.
    """
    return record(line, SCENE_KEYS, lambda obj: _solve_scene(obj, digits, exact, echo, binary), tuple(NO_POSES), NO_POSES)


#: the scene keys of a line the fast lane takes (pixels and K: the general path)
LANE_KEYS = ("world", "bearings")


def _lane_rows(value, key: str, binary: bool):
    """The exact rows of a lane line's world or bearings when it is a list of lists of numbers or
    strings (else None): read by :func:`p3p_classify.io.lane.exact_numbers`, or with ``binary`` by
    the general path's :func:`_binary` and :func:`_exact_rows`."""
    if type(value) is not list:
        return None
    out = []
    for row in value:
        if type(row) is not list:
            return None
        cells = exact_numbers(row, key)
        if cells is None:
            return None
        out.append(cells)
    return _exact_rows(_binary(value), key) if binary else out


def pose_fast(line: str, digits: int = 30, exact: bool = False, echo: bool = False, binary: bool = False):
    """:func:`pose_line`'s answer for one ``pose-batch`` line, by the fast lane (:mod:`p3p_classify.io.lane`)
    when the line has the common shape (world and bearings, every other key echoed as its own text) and
    solves without error -- then as its JSON text already (a ``str``, which the runner writes as it is);
    any other line, any exception on the way, or a lane that gave other bytes than the general path on
    its first line, takes :func:`pose_line`, the reference."""
    parsed = parse_raw(line, SCENE_KEYS, LANE_KEYS)
    if parsed is None:
        return pose_line(line, digits, exact, echo, binary)
    obj, texts = parsed
    try:
        if len(texts) + len(LANE_KEYS) != len(obj):       # pixels or K (perhaps null): the general path
            return pose_line(line, digits, exact, echo, binary)
        rows = {}
        for k in LANE_KEYS:
            rows[k] = _lane_rows(obj[k], k, binary)
            if rows[k] is None:
                return pose_line(line, digits, exact, echo, binary)
        out = _scene_answer(rows, digits, exact, echo)
        for k in texts:
            if k in out or k in NO_POSES or k == "error":
                return pose_line(line, digits, exact, echo, binary)
        out["error"] = None
        text = echo_text(obj, SCENE_KEYS, texts) + _ENC(out)[1:]
    except Exception:                  # pose_line gives the line its error
        return pose_line(line, digits, exact, echo, binary)
    if verified(("pose-batch", digits, exact, echo, binary), text,
                lambda: dumps(pose_line(line, digits, exact, echo, binary))):
        return text
    return pose_line(line, digits, exact, echo, binary)


def cmd_pose_batch(ns) -> int:
    return run(ns, pose_fast, (ns.digits, ns.exact, ns.echo_input, ns.numbers == "binary"), "pose-batch")


def cmd_generate(ns) -> int:
    from p3p_classify.geometry.generator import GenerationFailed, scenes
    rng = random.Random(ns.seed)

    def lines():
        found = scenes(ns.kind, ns.n, rng, perturb=ns.perturb, mapper=scheduler_map(ns.scheduler))
        for i, scene_rec in enumerate(found):
            rec = {"id": i, **scene_rec}
            if ns.points == 3:
                rec["world"], rec["bearings"] = rec["world"][:3], rec["bearings"][:3]
            yield json.dumps(rec) + "\n"
    try:
        status = write_text(ns.output, lines())
    except (ValueError, GenerationFailed) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if status == 0:
        print(f"generate: {ns.n} {ns.kind} scene{'s' if ns.n != 1 else ''}", file=sys.stderr)
    return status


def add_commands(sub) -> None:
    """Register ``pose-batch`` and ``generate`` on the main parser's subcommands."""
    pb = sub.add_parser("pose-batch", help="solve a JSON-lines file of scenes (world + bearings or pixels + K)")
    pb.add_argument("input", help="JSON-lines file of scenes, or - for stdin")
    pb.add_argument("-o", "--output", default="-", help="output file (default stdout)")
    pb.add_argument("--digits", type=positive_int, default=30, help="significant digits of every number (default 30)")
    pb.add_argument("--exact", action="store_true", help="print exact poses as exact rationals \"n/d\" (others stay decimals)")
    pb.add_argument("--echo-input", action="store_true", help="echo world and bearings (or pixels and K) as exact rationals")
    pb.add_argument("--numbers", choices=("decimal", "binary"), default="decimal",
                    help="read JSON numbers as their decimal text (default: 0.1 is 1/10) or as the float64 they denote")
    pb.add_argument("--workers", type=positive_int, default=1, help="processes to spread the lines over (order is kept)")
    pb.add_argument("--progress", choices=("auto", "always", "never"), default="auto",
                    help="progress bar on stderr (auto: when stderr is a terminal)")
    add_stream_arguments(pb)            # --scheduler, --resume
    pb.set_defaults(func=cmd_pose_batch)
    g = sub.add_parser("generate", help="write exact rational scenes with ground truth",
                       formatter_class=argparse.RawDescriptionHelpFormatter, epilog=KIND_HELP)
    g.add_argument("--kind", default="generic", type=kind_argument, metavar="KIND",
                   help="the kind of scene (default generic); see the list below")
    g.add_argument("-n", type=positive_int, default=1, help="number of scenes (default 1)")
    g.add_argument("-o", "--output", default="-", help="output file (default stdout)")
    g.add_argument("--seed", type=int, default=None, help="random seed (default: a fresh one each run)")
    g.add_argument("--points", type=int, choices=(3, 4), default=4, help="4 (default) includes the fourth point D; 3 drops it")
    g.add_argument("--perturb", type=to_rational, default=None,
                   help="move C along its ray by the factor 1 + EPS (near-degenerate family)")
    add_scheduler_argument(g)           # the exact solves on the cluster; the random draws stay here
    g.set_defaults(func=cmd_generate)
