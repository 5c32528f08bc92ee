"""Evaluate float P3P solvers on an exact dataset: where, exactly, does each one fail?

For every solver x kind (``rows``) and solver x kind x stratum (``strata_rows``; the stratum is
the set of table conditions that vanish for the record as labelled), over the scenes with a finite
pose list (``n``; curve scenes are counted apart, see below):

* ``found[tol]``: share of scenes where some returned pose is within ``tol`` of the true pose
  (distance = max(rotation angle, relative translation error), :func:`matcher.distance`);
* ``explained[tol]``: share of scenes missed at ``tol`` whose float64 input itself has no exact
  solution within ``tol`` of the truth (the record's rounding control): the input's fault, not the
  solver's; ``unexplained[tol]`` = 1 - found - explained;
* ``recovered``: mean share of the exact poses matched (at ``match_tol``, multiplicity-aware);
* per scene: ``spurious`` = ``nan`` (a non-finite entry) + ``invalid`` (not a rotation to 1e-6, a
  depth <= 0, or a bearing residual above ``residual_tol``) + ``unmatched`` (valid, but no exact
  pose within ``match_tol``); ``duplicates``: extra hits on an exact pose beyond its multiplicity;
  ``errors``: calls that raised;
* ``rotation_error`` / ``translation_error``: quantiles over the scenes of the distance from the
  truth to the nearest finite returned pose; ``time_us``: median and mean time of one call.

Curve scenes (``curve: true``: every pose on a curve is exact) are not scored for ``found``:
``curve_n`` counts them and ``curve_valid`` is the share where the solver returned at least one
valid pose.  A valid pose (rotation, positive depths, residual <= ``residual_tol``) explains the
exact input up to that residual, which is what lying on the curve of solutions means here.

>>> import numpy as np
>>> from p3p_classify.groundtruth.datasets import dataset
>>> data = dataset(["generic"], n=2, seed=0, rounding=False)
>>> def nothing(bearings, world):
...     return []
>>> rep = evaluate(data, [nothing])
>>> rep.rows[0]["found"], rep.rows[0]["n"]
({'1e-04': 0.0, '1e-06': 0.0, '1e-09': 0.0}, 2)
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from p3p_classify.errors import InputError
from p3p_classify.groundtruth.matcher import distance, distances, match
from p3p_classify.groundtruth.peers import get_solver, inputs_of

__all__ = ["evaluate", "Report", "tol_key", "DEFAULT_TOLS", "score_scene"]

DEFAULT_TOLS = (1e-4, 1e-6, 1e-9)
QUANTILES = (("median", 0.5), ("p90", 0.9), ("p99", 0.99), ("max", 1.0))
#: records per task on a cluster (``mapper``)
CHUNK = 128


def tol_key(tol: float) -> str:
    """A tolerance as a report key: '1e-06' (exponent form), or repr when that form would round it."""
    short = f"{tol:.0e}"
    return short if float(short) == tol else repr(float(tol))


def _as_float(text) -> float:
    if isinstance(text, (int, float)):
        return float(text)
    num, _, den = str(text).partition("/")
    if den:
        return int(num) / int(den)
    return float(num)


def _exact_poses(rec) -> list:
    return [(np.array([[_as_float(v) for v in row] for row in p["R"]]), np.array([_as_float(v) for v in p["t"]]))
            for p in rec.get("poses") or ()]


def _truth(rec):
    t = rec["truth"]
    return np.array([[_as_float(v) for v in row] for row in t["R"]]), np.array([_as_float(v) for v in t["t"]])


def _valid(R, t, X, bearings, residual_tol) -> bool:
    """A rotation (to 1e-6), every depth along its bearing > 0, every bearing residual <= residual_tol."""
    if abs(np.linalg.det(R) - 1) > 1e-6 or np.abs(R.T @ R - np.eye(3)).max() > 1e-6:
        return False
    cam = X @ R.T + t
    along = np.einsum("ij,ij->i", cam, bearings)
    if np.any(along <= 0):
        return False
    residual = np.arctan2(np.linalg.norm(np.cross(cam, bearings), axis=1), along)    # accurate near 0
    return bool(np.all(residual <= residual_tol))


def score_scene(rec, returned, tols, match_tol, residual_tol) -> dict:
    """Per-scene counts for one solver's answer ``returned`` (a list of (R, t)) on record ``rec``."""
    X, bearings = np.array(rec["world"], dtype=float)[:3], np.array(rec["bearings"], dtype=float)[:3]
    finite = [bool(np.all(np.isfinite(R)) and np.all(np.isfinite(t))) for R, t in returned]
    out = {"returned": len(returned), "nan": finite.count(False), "invalid": 0, "unmatched": 0, "duplicates": 0,
           "curve": bool(rec.get("curve"))}
    if out["curve"]:
        valid = [f and _valid(R, t, X, bearings, residual_tol) for f, (R, t) in zip(finite, returned)]
        out["valid"] = sum(valid)
        out["invalid"] = sum(1 for f, v in zip(finite, valid) if f and not v)
        return out
    exact = _exact_poses(rec)
    mult = [p.get("multiplicity") for p in rec["poses"]]
    d = distances(returned, exact)
    m = match(returned, exact, mult, match_tol, d)
    out["recovered"] = len({j for j in m.matched.values()}) / len(exact) if exact else None
    out["duplicates"] = len(m.duplicates)
    for i in m.unmatched:
        if not finite[i]:
            continue
        if _valid(*returned[i], X, bearings, residual_tol):
            out["unmatched"] += 1
        else:
            out["invalid"] += 1
    R0, t0 = _truth(rec)
    to_truth = distances(returned, [(R0, t0)])[:, 0] if returned else np.array([])
    best = int(np.argmin(to_truth)) if len(to_truth) and np.isfinite(to_truth).any() else None
    if best is not None:
        out["rotation_error"], out["translation_error"] = distance(*returned[best], R0, t0)
        out["truth_distance"] = float(to_truth[best])
    else:
        out["rotation_error"] = out["translation_error"] = out["truth_distance"] = None
    rounding = rec.get("rounding")
    out["found"], out["explained"] = {}, {}
    for tol in tols:
        hit = out["truth_distance"] is not None and out["truth_distance"] <= tol
        out["found"][tol_key(tol)] = hit
        if rounding is None:
            out["explained"][tol_key(tol)] = None
        else:
            input_far = rounding.get("distance") is None or rounding["distance"] > tol
            out["explained"][tol_key(tol)] = (not hit) and input_far
    return out


def _quantiles(values) -> dict | None:
    vals = np.array([v for v in values if v is not None], dtype=float)
    if not len(vals):
        return None
    return {name: float(np.quantile(vals, q)) for name, q in QUANTILES}


def _summarise(solver: str, kind: str, scores: list[dict], times: list[float], tols) -> dict:
    scored = [s for s in scores if not s["curve"]]
    curves = [s for s in scores if s["curve"]]
    n = len(scored)
    row = {"solver": solver, "kind": kind, "n": n, "curve_n": len(curves),
           "curve_valid": (sum(1 for s in curves if s["valid"]) / len(curves)) if curves else None}
    mean = (lambda key: sum(s[key] for s in scored) / n) if n else (lambda key: None)  # noqa: E731
    row["found"] = {tol_key(t): (sum(s["found"][tol_key(t)] for s in scored) / n if n else None) for t in tols}
    if n and all(s["explained"][tol_key(tols[0])] is not None for s in scored):
        row["explained"] = {tol_key(t): sum(s["explained"][tol_key(t)] for s in scored) / n for t in tols}
        row["unexplained"] = {k: 1 - row["found"][k] - row["explained"][k] for k in row["explained"]}
    else:
        row["explained"] = row["unexplained"] = None
    row["recovered"] = (sum(s["recovered"] for s in scored) / n) if n else None
    for key in ("nan", "invalid", "unmatched", "duplicates", "returned"):
        row[key] = mean(key)
    row["spurious"] = None if not n else row["nan"] + row["invalid"] + row["unmatched"]
    row["errors"] = sum(s.get("error", 0) for s in scores)
    row["rotation_error"] = _quantiles(s["rotation_error"] for s in scored)
    row["translation_error"] = _quantiles(s["translation_error"] for s in scored)
    row["time_us"] = {"median": float(np.median(times)) * 1e6, "mean": float(np.mean(times)) * 1e6} if times else None
    return row


@dataclass
class Report:
    """An evaluation as data: ``rows`` (solver x kind), ``strata_rows`` (x stratum) and ``meta``."""
    tolerances: list
    match_tol: str
    rows: list
    strata_rows: list
    meta: dict = field(default_factory=dict)
    #: (solver, kind) -> the distance from the truth to the nearest returned pose, per scored scene
    #: (None: nothing finite returned); for plots, not in :meth:`to_dict`
    distances: dict = field(default_factory=dict, repr=False)

    def to_dict(self) -> dict:
        return {"tolerances": self.tolerances, "match_tol": self.match_tol, "rows": self.rows,
                "strata_rows": self.strata_rows, "meta": self.meta}

    def table(self, by_stratum: bool = False) -> str:
        """The terminal table (see :mod:`p3p_classify.groundtruth.report`); ``by_stratum``: one row per stratum."""
        from p3p_classify.groundtruth.report import text_table
        return text_table(self, by_stratum)

    def markdown(self, by_stratum: bool = False) -> str:
        """The table in Markdown."""
        from p3p_classify.groundtruth.report import markdown
        return markdown(self, by_stratum)


def _score_record(rec, solvers, tols, match_tol, residual_tol):
    """Every solver on one record: ([(solver name, score, seconds of its call)], seconds in the
    calls, seconds around them).  The calls are timed here, where they run (a worker on a cluster)."""
    start = time.perf_counter()
    inputs = inputs_of(rec)
    results, spent = [], 0.0
    for solver in solvers:
        t0 = time.perf_counter()
        try:
            raw = solver.call(inputs)
            elapsed = time.perf_counter() - t0
            returned = solver.convert(raw)
            error = 0
        except Exception:                 # a peer that raises on one scene is counted, not fatal
            elapsed, returned, error = time.perf_counter() - t0, [], 1
        spent += elapsed
        score = score_scene(rec, returned, tols, match_tol, residual_tol)
        score["error"] = error
        results.append((solver.name, score, elapsed))
    return results, spent, time.perf_counter() - start - spent


def _score_chunk(job) -> list:
    """Worker: :func:`_score_record` for a chunk of records, with the solvers built here from their specs."""
    specs, rvec, recs, tols, match_tol, residual_tol = job
    solvers = [get_solver(s, rvec) for s in specs]
    return [_score_record(rec, solvers, tols, match_tol, residual_tol) for rec in recs]


def evaluate(data, solvers, *, tols=DEFAULT_TOLS, match_tol: float | None = None, residual_tol: float = 1e-6,
             rvec: bool = False, progress=None, mapper=None) -> Report:
    """Run every solver on every record of ``data`` (a path or a list of records) and score it.

    ``solvers``: built-in names (``opencv-p3p``, ``opencv-ap3p``, ``poselib``), ``module:function``
    strings, callables ``f(bearings, world) -> [(R, t), ...]`` or (name, callable) pairs; ``rvec``:
    user callables return (rvec, tvec).  ``match_tol`` (default: the middle tolerance) decides
    matching, duplicates and spurious poses.  ``mapper``: an ordered ``map(fn, chunks)`` that scores
    :data:`CHUNK` records per call elsewhere (``--scheduler``: :func:`p3p_classify.io.runner.scheduler_map`;
    a ``module:function`` solver must then be importable there); every call is still timed where it
    runs.  Returns a :class:`Report`.
    """
    from p3p_classify.groundtruth.datasets import check_records, load_dataset
    data = load_dataset(data) if isinstance(data, str) else check_records(data)
    tols = sorted((float(t) for t in tols), reverse=True)
    if not tols or any(not (t > 0) for t in tols):
        raise InputError(f"tolerances must be positive numbers, got {tols}")
    match_tol = tols[len(tols) // 2] if match_tol is None else float(match_tol)
    specs = list(solvers)
    solvers = [get_solver(s, rvec) for s in specs]
    if not solvers:
        raise InputError("give at least one solver")
    names = [s.name for s in solvers]
    if len(set(names)) != len(names):
        raise InputError(f"solver names repeat: {names}")
    if mapper is None:
        scored = (_score_record(rec, solvers, tols, match_tol, residual_tol) for rec in data)
    else:                                      # the solvers are built again where they run, from the specs
        jobs = ((specs, rvec, data[i:i + CHUNK], tols, match_tol, residual_tol) for i in range(0, len(data), CHUNK))
        scored = (one for block in mapper(_score_chunk, jobs) for one in block)
    per = {}                                   # (solver, kind, stratum) -> (scores, times)
    solver_time = overhead = 0.0
    for k, ((results, spent, over), rec) in enumerate(zip(scored, data)):      # in the order of the records
        stratum = ",".join(rec.get("vanishing") or ()) or "none"
        for name, score, elapsed in results:
            scores, times = per.setdefault((name, rec["kind"], stratum), ([], []))
            scores.append(score)
            times.append(elapsed)
        solver_time += spent
        overhead += over
        if progress:
            progress(k + 1, len(data))
    kinds = list(dict.fromkeys(rec["kind"] for rec in data))
    rows, strata_rows, distances_of = [], [], {}
    for name in names:
        for kind in kinds:
            keys = [key for key in per if key[0] == name and key[1] == kind]
            if not keys:
                continue
            scores = [s for key in keys for s in per[key][0]]
            rows.append(_summarise(name, kind, scores, [t for key in keys for t in per[key][1]], tols))
            distances_of[(name, kind)] = [s["truth_distance"] for s in scores if not s["curve"]]
            for key in sorted(keys, key=lambda k: k[2]):
                row = _summarise(name, kind, *per[key], tols)
                row["stratum"] = key[2]
                strata_rows.append(row)
    meta = {"records": len(data), "solvers": names, "residual_tol": residual_tol,
            "solver_time_per_scene_s": solver_time / max(len(data), 1),
            "overhead_per_scene_s": overhead / max(len(data), 1)}
    return Report([tol_key(t) for t in tols], tol_key(match_tol), rows, strata_rows, meta, distances_of)
