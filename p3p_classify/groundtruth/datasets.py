"""Exact P3P datasets for evaluating float solvers (``p3p-classify dataset``).

Each record is one labelled scene (A, B, C, and a fourth point D) built by
:func:`p3p_classify.geometry.generator.generate` and then solved again, exactly, as labelled:

* ``id``, ``scene_id`` (shared by the relabellings of one scene), ``kind``, ``labelling``
  (which generated point became A, B, C: ``[1, 2, 0]`` means A is the generated B, ...);
* ``params`` (p, q, r, a, b as "n/d"), ``vanishing`` (the table's conditions that vanish
  exactly at them), ``components``, ``curve`` (a curve of solutions: no finite pose list)
  and ``curves``;
* the float64 inputs exactly as a peer receives them: ``world`` and ``bearings`` (unit
  bearings, each coordinate the exact rational rounded once to float64), ``image_points``
  and the ``K`` that maps bearings to them (``pixel = K (u/w, v/w, 1)``, rounded once);
* ``exact_input``: the exact rational world points and unit bearings (A, B, C, D) as "n/d";
* ``poses``: every exact physical pose (``R``, ``t``, ``depths`` as "n/d" when ``exact``,
  otherwise decimals with ``digits`` correct significant digits; ``multiplicity``),
  sorted as ``pose-batch`` sorts them, and ``true_index``, the true pose among them
  (``null`` on a curve);
* ``truth``: the true pose itself (``R``, ``t``, ``depths``, exact), also on a curve;
* ``rounding``: the exact solutions of the float64 input itself (:func:`rounding_control`).

Options: ``relabel`` (``none``, ``random``: one random labelling per scene, ``all``: the six
labellings as six records), ``fov_deg`` (every bearing within half that angle of the optical
axis; the kinds of :data:`~p3p_classify.geometry.generator.RIGHT_ANGLES` need more than 90 degrees,
see :func:`kinds_outside_fov`), ``depth_range`` (the scene scaled so that |OA|, |OB|, |OC| lie in it), ``world_offset``
(the world origin moved by a random vector of that size: the generator's world frame is already a
random rotation and translation).

>>> recs = dataset(["generic"], n=1, seed=0, rounding=False)
>>> sorted(k for k in recs[0] if k in ("id", "scene_id", "kind", "true_index", "curve"))
['curve', 'id', 'kind', 'scene_id', 'true_index']
>>> len(recs[0]["world"]), recs[0]["poses"][recs[0]["true_index"]]["exact"]
(3, True)
"""
from __future__ import annotations

import io
import itertools
import json
import math
import random
import warnings

from flint import arb, fmpq

from p3p_classify.errors import InputError, InternalError
from p3p_classify.exact import linalg as la
from p3p_classify.exact.precision import precision
from p3p_classify.exact.rationals import to_rational
from p3p_classify.geometry.generator import KINDS, RIGHT_ANGLES, generate
from p3p_classify.geometry.pose import solve_scene
from p3p_classify.geometry.scenes import scene
from p3p_classify.table.decomposition import CONDITIONS
from p3p_classify.table.polynomials import condition_value

__all__ = ["dataset", "scene_records", "rounding_control", "pose_distance", "load_dataset", "write_dataset",
           "check_records", "kinds_outside_fov", "SceneNotPlaced", "DatasetNote", "MIX", "RELABEL", "ROUNDING_ANGLE_TOL"]

#: the blend of ``--mix``: kind -> weight (each scene draws its kind with these odds)
MIX = {"generic": 4, "danger-cylinder": 2, **{k: 1 for k in KINDS if k not in ("generic", "danger-cylinder")}}
RELABEL = ("none", "random", "all")
#: float bearings have irrational cosines; the rounding control solves them on rational unit bearings this close
ROUNDING_ANGLE_TOL = fmpq(1, 10**40)
FLOAT_ARRAYS = ("world", "bearings", "image_points", "K")


class SceneNotPlaced(InputError):
    """No scene of a kind met the field of view / depth range within the attempt budget (rejection sampling)."""


def kinds_outside_fov(fov_deg) -> tuple:
    """The kinds no scene of which fits a field of view of ``fov_deg`` degrees (None: no limit): those with
    a right angle between two bearings (:data:`~p3p_classify.geometry.generator.RIGHT_ANGLES`) when
    ``fov_deg`` <= 90.  Two bearings within 45 degrees of the axis are at most 90 degrees apart, and exactly
    90 only at 45 degrees each, where cos 45 = sqrt(2)/2 is not the rational coordinate of a unit bearing.

    >>> kinds_outside_fov(60)
    ('r=0,a+b=1', 'r=0,a+b=1,I8=0', 'p=r=0', 'p=r=0,a+b=1')
    >>> kinds_outside_fov(120), kinds_outside_fov(None)
    ((), ())
    """
    if fov_deg is None or fov_deg > 90:
        return ()
    return tuple(RIGHT_ANGLES)


def _q(text) -> fmpq:
    return text if isinstance(text, fmpq) else to_rational(text)


def _f(v) -> float:
    """The float64 nearest an exact rational (Python's int division rounds correctly)."""
    v = fmpq(v)
    return int(v.p) / int(v.q)


def pose_distance(R, t, R_true, t_true) -> tuple[float, float]:
    """(rotation angle between R and R_true in radians, |t - t_true| / |t_true|).

    The angle is 2 asin(|R - R_true|_F / sqrt 8), exact for two rotations and accurate at small
    angles (arccos of the trace loses half the digits).  Entries may be fmpq, arb or floats;
    exact ones are compared in ball arithmetic at 128 bits, so distances far below 1e-16 are right.
    """
    with precision(128):
        # x * x, not x ** 2: python-flint's arb power is NaN on a ball that contains 0
        sq = lambda x: x * x  # noqa: E731
        dR = sum((sq(arb(_exactish(a)) - arb(_exactish(b))) for ra, rb in zip(R, R_true) for a, b in zip(ra, rb)), arb(0))
        dt = sum((sq(arb(_exactish(a)) - arb(_exactish(b))) for a, b in zip(t, t_true)), arb(0))
        nt = sum((sq(arb(_exactish(b))) for b in t_true), arb(0))
        chord = float((dR.sqrt() / arb(8).sqrt()).mid()) if dR.mid() > 0 else 0.0    # accurate to 2^-128
        rel = (dt / nt).sqrt() if nt.mid() > 0 else dt.sqrt()
    return 2 * math.asin(min(1.0, chord)), float(rel.mid())


def _exactish(v):
    if isinstance(v, (fmpq, arb)):
        return v
    if isinstance(v, str):
        return _q(v)
    return fmpq(*float(v).as_integer_ratio())


def rounding_control(world_f, bearings_f, R_true, t_true, digits: int = 20) -> dict:
    """The exact solutions of the float64 input itself, and how far the truth is from the nearest.

    The float64 coordinates are read as their exact binary values.  Their bearings are no longer
    exactly unit and their cosines are irrational, so the engine (which works over Q) solves them on
    rational unit bearings within ``ROUNDING_ANGLE_TOL`` (1e-40 rad, certified) of the float ones;
    ``max_angle_rad`` is that bound.  ``distance`` is max(rotation angle, relative translation) from
    the truth to the nearest exact pose (``null`` when there is none, or on a curve of solutions).
    The float input's own exact strata are not computed (a fifth of the dataset's time, and unused).
    """
    sc = scene([[to_rational(c) for c in P] for P in world_f], [[to_rational(c) for c in u] for u in bearings_f],
               angle_tol=ROUNDING_ANGLE_TOL, compare_strata=False)
    res = solve_scene(sc, digits)
    out = {"curve": res.infinite, "poses": [], "nearest": None, "distance": None,
           "max_angle_rad": None if sc.rationalised is None else float(sc.rationalised["max_angle_rad"]),
           }
    for i, pose in enumerate(res.poses):
        rot, tr = pose_distance(pose.R, pose.t, R_true, t_true)
        d = max(rot, tr)
        entries = pose.as_dict(digits, rationals=True)
        out["poses"].append({"R": entries["R"], "t": entries["t"], "multiplicity": pose.multiplicity, "distance": d})
        if out["distance"] is None or d < out["distance"]:
            out["nearest"], out["distance"] = i, d
    return out


def _camera_frame(rec) -> tuple:
    """The exact world points, unit bearings and true (R, t) of a generator record."""
    world = [tuple(_q(c) for c in P) for P in rec["world"]]
    bearings = [tuple(_q(c) for c in u) for u in rec["bearings"]]
    R = tuple(tuple(_q(c) for c in row) for row in rec["truth"]["R"])
    t = tuple(_q(c) for c in rec["truth"]["t"])
    return world, bearings, R, t


def _accept(world, bearings, R, t, rng, fov_deg, depth_range, world_offset):
    """Apply the field-of-view filter, the depth-range scaling and the world offset; None if rejected."""
    if fov_deg is not None:
        # a sampling filter, not a decision of the solver: the float cosine is enough here
        cos_half = math.cos(math.radians(fov_deg) / 2)
        if any(_f(u[2]) < cos_half for u in bearings):
            return None
    if depth_range is not None:
        lo, hi = depth_range
        depths = [la.norm2(la.add(la.matvec(R, P), t)) for P in world[:3]]     # squared, exact
        dmin, dmax = min(depths), max(depths)
        # scale s with s^2 dmin >= lo^2 and s^2 dmax <= hi^2: a rational s between the square-root bounds
        s_lo, s_hi = lo / math.sqrt(_f(dmin)), hi / math.sqrt(_f(dmax))
        if s_lo > s_hi:
            return None
        s = fmpq(round(rng.uniform(s_lo, s_hi) * 10**6), 10**6)
        lo2, hi2 = to_rational(float(lo)) ** 2, to_rational(float(hi)) ** 2
        if not (s * s * dmin >= lo2 and s * s * dmax <= hi2):      # the float bounds above were close: check exactly
            return None
        world, t = [la.scale(s, P) for P in world], la.scale(s, t)
    if world_offset:
        c = tuple(fmpq(rng.randint(-1000, 1000), 1000) * _q(world_offset) for _ in range(3))
        world = [la.add(P, c) for P in world]
        t = la.sub(t, la.matvec(R, c))                       # x_cam = R (X - c) + t  for the moved world
    return world, bearings, R, t


def _labelled(world, bearings, perm) -> tuple:
    order = list(perm) + list(range(3, len(world)))
    return [world[i] for i in order], [bearings[i] for i in order]


def _one_record(world, bearings, R, t, focal, digits, rounding) -> dict:
    """Solve one labelled exact scene and write every field of its record (see the module docstring)."""
    sc = scene(world[:3], bearings[:3])      # D is recorded, not used: no fourth-point selection to pay for
    res = solve_scene(sc, digits)
    truth = None
    if not res.infinite:
        for i, pose in enumerate(res.poses):
            if pose.exact and pose.R == R and pose.t == t:
                truth = i
        if truth is None:
            raise InternalError("the exact solve of a generated scene lost its true pose")
    f, cx, cy = focal
    K = ((f, 0, cx), (0, f, cy), (0, 0, 1))
    depths = [la.dot(la.add(la.matvec(R, P), t), u) for P, u in zip(world[:3], bearings[:3])]
    world_f = [[_f(c) for c in P] for P in world[:3]]
    bearings_f = [[_f(c) for c in u] for u in bearings[:3]]
    rec = {
        "params": dict(zip("pqrab", (str(v) for v in sc.params))),
        "vanishing": [n for n in CONDITIONS if condition_value(n, sc.params) == 0],
        "components": res.result.components,
        "curve": res.infinite,
        "curves": res.result.curves,
        "world": world_f,
        "bearings": bearings_f,
        "image_points": [[_f(f * u[0] / u[2] + cx), _f(f * u[1] / u[2] + cy)] for u in bearings[:3]],
        "K": [[_f(c) for c in row] for row in K],
        "fourth_point": {"world": [_f(c) for c in world[3]], "bearing": [_f(c) for c in bearings[3]]},
        "exact_input": {"world": [[str(c) for c in P] for P in world], "bearings": [[str(c) for c in u] for u in bearings]},
        "poses": [p.as_dict(digits, rationals=True) for p in res.poses],
        "true_index": truth,
        "truth": {"R": [[str(c) for c in row] for row in R], "t": [str(c) for c in t],
                  "depths": [str(d) for d in depths]},
        "flags": res.flags,
    }
    rec["rounding"] = rounding_control(world_f, bearings_f, R, t) if rounding else None
    return rec


def scene_records(kind: str, rng: random.Random, *, relabel: str = "none", fov_deg=None, depth_range=None,
                  world_offset=None, focal=(1, 0, 0), digits: int = 32, rounding: bool = True,
                  attempts: int = 200) -> list[dict]:
    """The records of one generated scene of ``kind``: one, or six with ``relabel="all"`` (no ids yet)."""
    if relabel not in RELABEL:
        raise InputError(f"relabel must be one of {', '.join(RELABEL)}, got {relabel!r}")
    focal = tuple(_q(v) for v in focal)
    for _ in range(attempts):
        base = _accept(*_camera_frame(generate(kind, rng)), rng, fov_deg, depth_range, world_offset)
        if base is not None:
            break
    else:
        raise SceneNotPlaced(f"no {kind} scene within the field of view / depth range in {attempts} attempts: "
                             "widen --fov or --depth-range")
    world, bearings, R, t = base
    perms = {"none": [(0, 1, 2)], "random": [tuple(rng.sample(range(3), 3))],
             "all": list(itertools.permutations(range(3)))}[relabel]
    out = []
    for perm in perms:
        w, b = _labelled(world, bearings, perm)
        rec = {"kind": kind, "labelling": list(perm)}
        rec.update(_one_record(w, b, R, t, focal, digits, rounding))
        out.append(rec)
    return out


def _scene_task(args):
    """(the records of one scene, the kinds a mix drew but could not place within the field of view)."""
    kind, seed, index, options = args
    # one generator per scene, seeded from (seed, kind, index): the same records for any --workers
    rng = random.Random(f"{seed}:{kind}:{index}")
    if kind != "mix":
        return scene_records(kind, rng, **options), ()
    names = [k for k in MIX if k not in kinds_outside_fov(options.get("fov_deg"))]
    missed: list = []
    while True:         # a kind that rejection sampling cannot place: draw again from the others
        kind = rng.choices(names, weights=[MIX[k] for k in names])[0]
        try:
            return scene_records(kind, rng, **options), tuple(missed)
        except SceneNotPlaced:
            missed.append(kind)
            names.remove(kind)
            if not names:
                raise


def dataset(kinds, n: int = 100, seed: int = 0, *, workers: int = 1, progress=None, mapper=None,
            **options) -> list[dict]:
    """``n`` scenes of each kind in ``kinds`` (a kind, or ``"mix"`` for the :data:`MIX` blend) as records.

    ``options`` go to :func:`scene_records` (relabel, fov_deg, depth_range, world_offset, focal,
    digits, rounding).  ``id`` counts records, ``scene_id`` counts scenes; both are in order of the
    kinds and then of the scenes, whatever ``workers`` is.  ``mapper``: an ordered ``map(fn, tasks)``
    used instead of ``workers`` (``--scheduler``: :func:`p3p_classify.io.runner.scheduler_map`).
    """
    kinds = [kinds] if isinstance(kinds, str) else list(kinds)
    for k in kinds:
        if k != "mix" and k not in KINDS:
            raise InputError(f"unknown kind {k!r}; the kinds are: " + "; ".join(f"'{x}'" for x in KINDS) + "; or 'mix'")
    if not isinstance(n, int) or n < 1:
        raise InputError(f"n must be a positive integer, got {n!r}")
    no_fit = kinds_outside_fov(options.get("fov_deg"))
    outside = [k for k in kinds if k in no_fit]
    if outside:
        raise InputError(f"kind {outside[0]!r} has a right angle ({' and '.join(RIGHT_ANGLES[outside[0]])}) between two "
                         f"bearings, and a field of view of {options['fov_deg']:g} degrees holds none (90 or less "
                         "never does): give --fov above 90")
    tasks = [(k, seed, i, options) for k in kinds for i in range(n)]
    if mapper is not None:
        groups = _with_progress(mapper(_scene_task, tasks), len(tasks), progress)
    elif workers > 1:
        from concurrent.futures import ProcessPoolExecutor
        with ProcessPoolExecutor(workers) as pool:
            groups = pool.map(_scene_task, tasks, chunksize=max(1, len(tasks) // (8 * workers)))
            groups = _with_progress(groups, len(tasks), progress)
    else:
        groups = _with_progress(map(_scene_task, tasks), len(tasks), progress)
    out, missed = [], {}
    for scene_id, (group, kinds_missed) in enumerate(groups):
        for rec in group:
            out.append({"id": len(out), "scene_id": scene_id, **rec})
        for k in kinds_missed:
            missed[k] = missed.get(k, 0) + 1
    left_out = list(no_fit) if "mix" in kinds else []
    if left_out or missed:
        notes = [f"the blend leaves out {', '.join(left_out)} (a right angle between two bearings does not fit a "
                 f"{options['fov_deg']:g} degree field of view)"] if left_out else []
        if missed:
            notes.append(", ".join(f"{k} ({count} draw{'s' if count > 1 else ''})" for k, count in missed.items())
                         + " found no scene within the field of view / depth range and drew again from the other kinds")
        warnings.warn(DatasetNote("mix: " + "; ".join(notes)), stacklevel=2)
    return out


class DatasetNote(UserWarning):
    """How a ``mix`` dataset departs from the :data:`MIX` blend (kinds left out or drawn again)."""


def _with_progress(groups, total, progress):
    done = []
    for i, g in enumerate(groups):
        done.append(g)
        if progress:
            progress(i + 1, total)
    return done


# ---- files: JSON lines, .npz, Parquet ---------------------------------------------------------------

def _format(path: str, fmt: str | None) -> str:
    if fmt:
        return fmt
    if path.endswith(".npz"):
        return "npz"
    if path.endswith(".parquet"):
        return "parquet"
    return "jsonl"


def write_dataset(records: list[dict], path_or_file, fmt: str | None = None) -> None:
    """Write records as JSON lines (default), ``.npz`` or ``.parquet`` (the ``parquet`` extra: pyarrow).

    ``path_or_file``: a file name (written as named, whatever its suffix: ``fmt`` wins over the
    suffix) or an open file (text for JSON lines, binary for npz and Parquet).
    JSON lines: one record a line.  npz: ``world``, ``bearings``, ``image_points`` and ``K`` as
    float64 arrays (records x points x coordinates), ``id``, ``scene_id``, ``true_index`` (-1 on a
    curve) as integers, ``curve`` as booleans, and every other field as one JSON text a record.
    Parquet: one row a record with the same fields, nested as in the JSON lines.
    """
    named = isinstance(path_or_file, str)
    fmt = _format(path_or_file if named else "", fmt)
    if fmt not in ("jsonl", "npz", "parquet"):
        raise InputError(f"unknown dataset format {fmt!r}: jsonl, npz or parquet")
    if fmt == "parquet":
        _pyarrow()                 # before the file is opened: a missing extra leaves no empty file
    if not named:
        _write_to(records, path_or_file, fmt)
        return
    with open(path_or_file, "w" if fmt == "jsonl" else "wb", **({"encoding": "utf-8"} if fmt == "jsonl" else {})) as dst:
        _write_to(records, dst, fmt)


def _write_to(records: list[dict], dst, fmt: str) -> None:
    if fmt == "jsonl":
        for rec in records:
            dst.write(json.dumps(rec) + "\n")
    elif fmt == "npz":
        import numpy as np
        arrays = {}
        for key in (records[0] if records else ()):
            values = [rec[key] for rec in records]
            if key in FLOAT_ARRAYS:
                arrays[key] = np.array(values, dtype=np.float64)
            elif key == "true_index":
                arrays[key] = np.array([-1 if v is None else v for v in values], dtype=np.int64)
            elif key in ("id", "scene_id"):
                arrays[key] = np.array(values, dtype=np.int64)
            elif key == "curve":
                arrays[key] = np.array(values, dtype=bool)
            else:
                arrays[key] = np.array([json.dumps(v) for v in values])
        # a file object keeps numpy from appending ".npz" to the name; a zip needs a seekable
        # file, so a pipe (standard output) gets the bytes built in memory
        buffer = io.BytesIO()
        np.savez_compressed(buffer, **arrays)
        dst.write(buffer.getvalue())
    else:
        pa, pq = _pyarrow()
        buffer = io.BytesIO()
        pq.write_table(pa.Table.from_pylist(records), buffer)
        dst.write(buffer.getvalue())


def _pyarrow():
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        raise InputError("Parquet needs pyarrow: pip install 'p3p_classify[parquet]'") from None
    return pa, pq


#: the fields :func:`p3p_classify.groundtruth.evaluate` reads from every record
NEEDED = ("id", "kind", "world", "bearings", "image_points", "K", "poses", "truth", "curve")


def check_records(records, source: str = "the dataset") -> list[dict]:
    """``records`` as a list, each checked to be a dataset record; an :class:`InputError` names the first that is not."""
    records = list(records)
    for number, rec in enumerate(records, 1):
        where = f"{source}, record {number}"
        if not isinstance(rec, dict):
            raise InputError(f"{where}: not a dataset record (a JSON object), got {type(rec).__name__}")
        missing = [k for k in NEEDED if k not in rec]
        if missing:
            hint = (" (this looks like `generate` output: build a dataset with `p3p-classify dataset`)"
                    if "world" in rec and "bearings" in rec else "")
            raise InputError(f"{where}: not a dataset record: no {', '.join(repr(k) for k in missing)}{hint}")
        for key in ("world", "bearings"):
            rows = rec[key]
            if not (isinstance(rows, list) and len(rows) >= 3 and all(
                    isinstance(row, list) and len(row) == 3
                    and all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in row) for row in rows[:3])):
                hint = (" (exact rationals as text are `generate` output: build a dataset with `p3p-classify dataset`)"
                        if isinstance(rows, list) and rows and isinstance(rows[0], list) and rows[0]
                        and isinstance(rows[0][0], str) else "")
                raise InputError(f"{where}: {key!r} must hold three float triples{hint}")
    return records


def load_dataset(path: str) -> list[dict]:
    """Read a dataset written by :func:`write_dataset` (any of the three formats) as a list of records.

    The format comes from the file's first bytes (a zip archive: npz; ``PAR1``: Parquet; else JSON
    lines), whatever its name; a file that is not a dataset gives an :class:`InputError` saying so.
    """
    with open(path, "rb") as src:    # a missing or unreadable file: the OSError, the same for every format
        magic = src.read(4)
    fmt = "npz" if magic == b"PK\x03\x04" else "parquet" if magic == b"PAR1" else "jsonl"
    if fmt == "npz":
        return check_records(_load_npz(path), path)
    if fmt == "parquet":
        _, pq = _pyarrow()
        try:
            table = pq.read_table(path)
        except Exception as e:          # pyarrow's ArrowInvalid and friends: not a Parquet file
            raise InputError(f"{path}: not a Parquet dataset: {e}") from None
        return check_records(table.to_pylist(), path)
    out = []
    with open(path, encoding="utf-8") as src:
        try:
            for number, line in enumerate(src, 1):
                if line.strip():
                    try:
                        out.append(json.loads(line))
                    except json.JSONDecodeError as e:
                        raise InputError(f"{path}:{number}: not JSON: {e.msg}") from None
        except UnicodeDecodeError:
            raise InputError(f"{path}: not a dataset (neither JSON lines, nor .npz, nor Parquet)") from None
    return check_records(out, path)


def _load_npz(path: str) -> list[dict]:
    import zipfile

    import numpy as np
    try:
        with np.load(path) as data:      # allow_pickle stays off: a dataset holds no Python objects
            keys = list(data.files)
            cols = {k: data[k] for k in keys}
    except (ValueError, OSError, zipfile.BadZipFile) as e:
        raise InputError(f"{path}: not an .npz dataset: {e}") from None
    if "id" not in cols:
        raise InputError(f"{path}: not an .npz dataset: no 'id' array")
    out = []
    for i in range(len(cols["id"])):
        rec = {}
        for k in keys:
            v = cols[k][i]
            if k in FLOAT_ARRAYS:
                rec[k] = v.tolist()
            elif k == "true_index":
                rec[k] = None if int(v) < 0 else int(v)
            elif k in ("id", "scene_id"):
                rec[k] = int(v)
            elif k == "curve":
                rec[k] = bool(v)
            else:
                rec[k] = json.loads(str(v))
        out.append(rec)
    return out
