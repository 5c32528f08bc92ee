"""The physical-maximum search: the largest number of physical solutions of each triangular set, found
by exact solving on every stratum; results in ``p3p_classify/data/physical_maxima.json``.

Run it with ``python3 -m p3p_classify.errata search -o p3p_classify/data/physical_maxima.json`` (the
errata's Table 1 computation reads the file).  Points come from two sources: biased families
(:data:`FAMILIES`: free coordinates drawn toward realizable scenes, mapped onto their stratum by
:data:`p3p_classify.research.strata.PARAMETRISATIONS`, then hill-climbed) and the samplers of
:data:`p3p_classify.research.strata.SAMPLERS`.  Every count is exact; a physical solution is one in
``SolveResult.solutions`` (real, x > 0, y > 0, v > 0).  The file is package data, read with
:mod:`importlib.resources` (:func:`load_physical_maxima`), so an installed wheel has it.

>>> res = solve("1", "5/4", "1", "1", "7/9")
>>> count_by_set(res)
{'TS8': 2, 'TS11': 2}
"""
from __future__ import annotations

import json
import random
import time
from concurrent.futures import ProcessPoolExecutor
from fractions import Fraction
from importlib import resources
from pathlib import Path

from flint import fmpq

from p3p_classify.engine.physical import scene_conditions
from p3p_classify.engine.solve import solve, solve_point
from p3p_classify.errata.seed import SEED_TABLE1
from p3p_classify.research.strata import PARAMETRISATIONS, SAMPLERS
from p3p_classify.table.decomposition import ADDED, TABLE

__all__ = ["FAMILIES", "DATA_FILE", "physical_search", "load_physical_maxima", "check_witnesses", "count_by_set"]

#: the search's results, package data
DATA_FILE = resources.files("p3p_classify.data") / "physical_maxima.json"


def count_by_set(res, which: str = "solutions") -> dict:
    """For each triangular set that applies, how many of ``res.<which>`` it gives.

    ``which="solutions"``: the physical solutions; ``which="points"``: every distinct complex solution.
    A solution given by several sets counts for each of them.
    """
    return {ts: sum(1 for pt in getattr(res, which) if ts in pt.sets) for ts in res.triangular_sets}


def _draw(kind, rng):
    if kind == "c":            # |.| < 2: 2 cos of an angle in (0, pi)
        d = rng.randint(1, 24)
        return fmpq(rng.randint(-(2 * d - 1), 2 * d - 1), d)
    if kind == "pos":
        return fmpq(rng.randint(1, 48), rng.randint(1, 12))
    if kind == "unit":
        d = rng.randint(2, 24)
        return fmpq(rng.randint(1, d - 1), d)
    if kind == "big":          # |.| > 2
        return (2 + fmpq(rng.randint(1, 48), rng.randint(1, 12))) * rng.choice((-1, 1))
    return fmpq(rng.randint(-72, 72), rng.randint(1, 12))   # "any"


def _in_kind(kind, v) -> bool:
    return {"c": lambda: -2 < v < 2, "pos": lambda: v > 0, "unit": lambda: 0 < v < 1,
            "big": lambda: v > 2 or v < -2}.get(kind, lambda: True)()


# biased families: a stratum of strata.PARAMETRISATIONS and the kinds of its free coordinates, drawn
# toward realizable scenes (angles "c" in (-2, 2), ratios "pos" > 0, "unit" in (0, 1), "big" |.| > 2)
FAMILIES = {
    "generic": ("generic", ("c", "c", "c", "pos", "pos")),
    "a0=0": ("a0=0", ("c", "c", "c", "any")),
    "K=0": ("K=0", ("c", "c", "c", "pos")),
    "K=0,a0=0": ("K=0,a0=0", ("c", "c", "c")),
    "M (TS3)": ("M (TS3)", ("c", "c", "c")),
    "M,I6=0 (TS6)": ("M,I6=0 (TS6)", ("c", "c")),
    "Z: a=0,b=1": ("Z: a=0,b=1", ("c", "c", "c")),
    "Z: a=0,b=1 (|p|>2)": ("Z: a=0,b=1", ("big", "any", "any")),
    "r=0,a+b=1": ("r=0,a+b=1", ("c", "c", "unit")),
    "r=0,a+b=1,I8=0": ("r=0,a+b=1,I8=0", ("c", "c")),
    "p=r=0": ("p=r=0", ("c", "pos", "pos")),
    "p=r=0,a+b=1": ("p=r=0,a+b=1", ("c", "unit")),
    "p=q=0,a0=0 (TS12)": ("p=q=0,a0=0 (TS12)", ("c", "any")),
    "r=2,q=p,a0=0 (TS12)": ("r=2,q=p,a0=0 (TS12)", ("any", "any")),
    "r=-2,q=-p,a0=0 (TS12)": ("r=-2,q=-p,a0=0 (TS12)", ("any", "any")),
    "a=1,p=r (K=0)": ("a=1,p=r (K=0)", ("c", "c", "pos")),
    "a=1,p=-r (K=0)": ("a=1,p=-r (K=0)", ("c", "c", "pos")),
    "b=0 (|q|>2)": ("b=0", ("c", "big", "c", "pos")),
    "b=0,a=1 (|q|>2)": ("b=0,a=1", ("c", "big", "c")),
    "coplanar rays": ("coplanar rays", ("any", "any", "pos", "pos")),
    "coplanar rays,K=0": ("coplanar rays,K=0", ("any", "any", "pos")),
}


def _build(family, free):
    """The parameter point of ``family`` at the free coordinates ``free`` (None where undefined)."""
    return PARAMETRISATIONS[FAMILIES[family][0]](*free)


def _draw_free(family, rng):
    kinds = FAMILIES[family][1]
    if family == "generic" and rng.random() < 0.4:    # near the symmetric configuration p = q = r, a = b = 1
        t = _draw("c", rng)
        jitter = [fmpq(rng.randint(-3, 3), rng.randint(8, 64)) for _ in range(5)]
        f = [t + jitter[0], t + jitter[1], t + jitter[2], 1 + jitter[3], 1 + jitter[4]]
        if all(_in_kind(k, v) for k, v in zip(kinds, f)):
            return tuple(f)
    return tuple(_draw(k, rng) for k in kinds)


def _perturb(family, f, rng):
    kinds = FAMILIES[family][1]
    for _ in range(20):
        g = list(f)
        i = rng.randrange(len(g))
        step = g[i] + fmpq(rng.choice((-1, 1)) * rng.randint(1, 3), rng.randint(4, 96))
        simple = Fraction(int(step.p), int(step.q)).limit_denominator(720)   # keep witnesses short
        g[i] = fmpq(simple.numerator, simple.denominator)
        if _in_kind(kinds[i], g[i]):
            return tuple(g)
    return tuple(f)


def _height(wit) -> int:
    return sum(len(w) for w in wit["params"]) if wit else 1 << 30


class _Record:
    """Per-set maxima over the points seen (exact counts, witness parameters as strings)."""

    def __init__(self):
        self.sets: dict = {}
        self.joint: dict = {}      # "TS8+TS11" -> maxima of the total physical count
        self.evaluated = self.realizable = self.errors = 0

    def add(self, params, origin):
        try:
            res = solve_point(params)
        except Exception:      # noqa: BLE001 - an engine failure is recorded, never hidden
            self.errors += 1
            return None
        self.evaluated += 1
        real = bool(res.realizable.get("realizable"))
        self.realizable += real
        wit = {"params": [str(v) for v in params], "origin": origin}
        height = sum(len(w) for w in wit["params"])
        counts, complex_counts = count_by_set(res), count_by_set(res, "points")
        for ts in res.triangular_sets:
            phys, cplx = counts[ts], complex_counts[ts]
            s = self.sets.setdefault(ts, {"points": 0, "realizable_points": 0, "max_physical": -1,
                                          "max_physical_realizable": -1, "max_complex": -1, "curve_points": 0})
            s["points"] += 1
            s["realizable_points"] += real
            s["curve_points"] += bool(res.infinite)
            for key, wkey, val, ok in (("max_physical", "witness", phys, True),
                                       ("max_physical_realizable", "witness_realizable", phys, real),
                                       ("max_complex", "witness_complex", cplx, True)):
                if ok and (val > s[key] or (val == s[key] and height < _height(s.get(wkey)))):
                    s[key], s[wkey] = val, wit      # keep the shortest witness among the maximal ones
        if len(counts) > 1:                     # several sets at once: total physical per combination
            combo = self.joint.setdefault("+".join(res.triangular_sets), {})
            tot = len(res.solutions)
            for key, ok in (("max_total_physical", True), ("max_total_physical_realizable", real)):
                wkey = "witness" + ("_realizable" if key.endswith("realizable") else "")
                if ok and (tot > combo.get(key, -1)
                           or (tot == combo.get(key) and height < _height(combo.get(wkey)))):
                    combo[key] = tot
                    combo[wkey] = dict(wit, by_set=counts)
        return res, counts, real


def _run_family(job):
    family, seed, n_random, n_climb = job
    rng = random.Random(f"{seed}:{family}")
    rec = _Record()
    best: dict = {}      # (set, realizable?) -> (count, free)
    for i in range(n_random):
        free = params = None
        for _ in range(20):                       # bias: retry a few times for a realizable scene
            free = _draw_free(family, rng)
            params = _build(family, free)
            if params is not None and not scene_conditions(params)["failed"]:
                break
        if params is None:
            continue
        out = rec.add(params, f"family {family!r}, seed {seed}, draw {i}")
        if out is None:
            continue
        res, counts, real = out
        targets = dict(counts)
        if len(counts) > 1:                       # also climb the total of a combination of sets
            targets["+".join(res.triangular_sets)] = len(res.solutions)
        for ts, k in targets.items():
            for flag in ((False, True) if real else (False,)):
                if k > best.get((ts, flag), (-1, None))[0]:
                    best[(ts, flag)] = (k, free)
    # climb: perturb the best point of each set, keep moves that do not lower its physical count
    for (ts, flag), (k, free) in sorted(best.items()):
        cur = (k, free)
        for j in range(n_climb):
            cand = _perturb(family, cur[1], rng)
            params = _build(family, cand)
            if params is None:
                continue
            if flag and scene_conditions(params)["failed"]:
                continue
            out = rec.add(params, f"family {family!r}, seed {seed}, climb {ts}{' realizable' if flag else ''} step {j}")
            if out is None:
                continue
            res, counts, _ = out
            if "+" in ts:
                got = len(res.solutions) if "+".join(res.triangular_sets) == ts else None
            else:
                got = counts.get(ts)
            if got is not None and got >= cur[0]:
                cur = (got, cand)
    return family, "biased family", rec


def _run_sampler(job):
    name, seed, n = job
    rng = random.Random(f"{seed}:{name}")
    rec = _Record()
    for i in range(n):
        rec.add(SAMPLERS[name](rng), f"strata.SAMPLERS[{name!r}], seed {seed}, draw {i}")
    return name, "strata.SAMPLERS", rec


def _run_job(job):
    return _run_family(job[1:]) if job[0] == "family" else _run_sampler(job[1:])


def physical_search(n_random: int = 6000, n_climb: int = 600, n_sampler: int = 2000, seed: int = 2026,
                    workers: int = 2, families=None, samplers=None) -> dict:
    """Search every stratum for the largest number of physical solutions attributed to each set.

    For each biased family (:data:`FAMILIES`: exact rational parametrisations of the strata, drawn
    with |p|, |q|, |r| < 2 and a, b > 0 where the stratum allows it, retried up to 20 times for a
    realizable scene) ``n_random`` points, then ``n_climb`` hill-climbing steps from the best point of
    each set (all points, and realizable points only); for each ``strata.SAMPLERS`` entry ``n_sampler``
    points.  A physical solution is one in ``SolveResult.solutions`` (real, x > 0, y > 0, v > 0); it
    is attributed to every set in its ``sets``.  Returns the JSON-ready summary.
    """
    fams = list(FAMILIES) if families is None else list(families)
    samps = list(SAMPLERS) if samplers is None else list(samplers)
    jobs = [("family", f, seed, n_random, n_climb) for f in fams] + [("sampler", s, seed, n_sampler) for s in samps]
    t0 = time.time()
    if workers > 1:
        with ProcessPoolExecutor(workers) as pool:
            results = list(pool.map(_run_job, jobs))
    else:
        results = [_run_job(j) for j in jobs]
    sets: dict = {}
    joint: dict = {}
    sources = {}
    for name, kind, rec in results:
        source = f"{'family' if kind == 'biased family' else 'strata.SAMPLERS'}: {name}"
        sources[source] = {"kind": kind, "evaluated": rec.evaluated, "realizable": rec.realizable, "errors": rec.errors}
        for ts, s in rec.sets.items():
            m = sets.setdefault(ts, {"points": 0, "realizable_points": 0, "curve_points": 0, "max_physical": -1,
                                     "max_physical_realizable": -1, "max_complex": -1})
            for k in ("points", "realizable_points", "curve_points"):
                m[k] += s[k]
            for k, w in (("max_physical", "witness"), ("max_physical_realizable", "witness_realizable"),
                         ("max_complex", "witness_complex")):
                if s[k] > m[k] or (s[k] == m[k] and w in s and _height(s[w]) < _height(m.get(w))):
                    m[k], m[w] = s[k], s[w]
        for combo, c in rec.joint.items():
            j = joint.setdefault(combo, {})
            for k in ("max_total_physical", "max_total_physical_realizable"):
                w = "witness" + ("_realizable" if k.endswith("realizable") else "")
                if k in c and (c[k] > j.get(k, -1) or (c[k] == j[k] and _height(c[w]) < _height(j.get(w)))):
                    j[k], j[w] = c[k], c[w]
    by_name = {ts.name: ts for ts in TABLE}
    out_sets = {}
    for ts in TABLE:
        m = sets.get(ts.name, {"points": 0})
        m = dict(m, component=ts.component, table_bound=ts.bound,
                 seed_table1=SEED_TABLE1.get(ts.component) if ts.provenance != ADDED else None)
        out_sets[ts.name] = m
    return {
        "description": ("Largest number of physical solutions (real, x > 0, y > 0, v > 0) attributed to each"
                        " triangular set, found by exact search.  A found maximum is a LOWER BOUND on the true"
                        " physical maximum unless it equals the set's bound or docs/errata.md proves it."),
        "command": (f"python3 -m p3p_classify.errata search --n-random {n_random} --n-climb {n_climb}"
                    f" --n-sampler {n_sampler} --seed {seed}"),
        "seed": seed, "n_random": n_random, "n_climb": n_climb, "n_sampler": n_sampler,
        "points_evaluated": sum(s["evaluated"] for s in sources.values()),
        "elapsed_s": round(time.time() - t0, 1),
        "sources": sources,
        "sets": {k: out_sets[k] for k in by_name},
        "combinations": {k: joint[k] for k in sorted(joint)},
    }


def load_physical_maxima(path=DATA_FILE) -> dict:
    """The stored search results (package data unless ``path`` names another file)."""
    path = Path(path) if isinstance(path, str) else path
    with path.open(encoding="utf-8") as fh:
        return json.load(fh)


def check_witnesses(data: dict) -> list[str]:
    """Re-solve every stored witness; return the list of mismatches (empty when all reproduce)."""
    problems = []
    for combo, c in data.get("combinations", {}).items():
        for key, wkey in (("max_total_physical", "witness"), ("max_total_physical_realizable", "witness_realizable")):
            if wkey not in c:
                continue
            res = solve(*c[wkey]["params"])
            by_set = count_by_set(res)
            if "+".join(res.triangular_sets) != combo or len(res.solutions) != c[key] or by_set != c[wkey]["by_set"]:
                problems.append(f"{combo} {wkey}: stored {c[key]} {c[wkey]['by_set']}, got {len(res.solutions)} {by_set}")
    for name, s in data["sets"].items():
        for key, wkey, count_of in (("max_physical", "witness", "solutions"),
                                    ("max_physical_realizable", "witness_realizable", "solutions"),
                                    ("max_complex", "witness_complex", "points")):
            if wkey not in s:
                continue
            res = solve(*s[wkey]["params"])
            got = count_by_set(res, count_of).get(name, 0)
            if name not in res.triangular_sets or got != s[key]:
                problems.append(f"{name} {wkey}: stored {s[key]}, got {got} (sets {res.triangular_sets})")
            if wkey == "witness_realizable" and not res.realizable["realizable"]:
                problems.append(f"{name} {wkey}: not realizable")
    return problems

