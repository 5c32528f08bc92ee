"""Cross-check of the engine against msolve (F4 + rational parametrisation + certified real root
isolation), which shares no code with the engine or with the independent route.

For each instance :func:`p3p_classify.verify.msolve.verify_with_msolve` checks: where msolve says
"not zero-dimensional" the engine reports a curve of solutions and conversely; otherwise the
numbers of complex solutions (distinct and with multiplicity), of real and of physical solutions
agree, and every real solution of the engine lies in exactly one msolve box (its certified balls
decide), a different box for each.  Instances (:func:`_tasks`):

* every sampler of :mod:`p3p_classify.research.strata` (each stratum of the table, the built-in
  intersections such as K = 0 with a0 = 0, double solutions, points through a rational solution);
* a grid of small values {0, +-1/2, +-1, +-3/2, +-2} for (p, q, r, a, b), which lands on many
  intersections of strata at once (p = +-r, q = +-2, a = 1, b = 0, a + b = 1, r = 0, ...);
* solutions on the boundary of the physical region: through a rational point with x = 0, y = 0
  or x = y;
* every kind of :mod:`p3p_classify.geometry.generator` (generic, danger cylinder, circumcircle and
  the degenerate strata), on the stratum and perturbed off it by 1/1000; parameters through
  ``scene(world, bearings).params``.

The strata actually met are counted as distinct sets of vanishing conditions of the table.
Skipped without msolve (``pip install 'p3p_classify[msolve]'``); the full run is ``-m slow``
(2 worker processes).
"""
import multiprocessing
import random
import time

import pytest
from flint import fmpq

from p3p_classify.engine.solve import solve_point
from p3p_classify.research.strata import SAMPLERS, through_point
from p3p_classify.verify import msolve as ms

try:
    ms.find_msolve()
except ms.MsolveUnavailable as exc:
    pytest.skip(f"msolve not installed: {exc}", allow_module_level=True)

GRID = [fmpq(n, 2) for n in range(-4, 5)]
BOUNDARY = {"x = 0": dict(x=fmpq(0)), "y = 0": dict(y=fmpq(0)), "x = y": "diagonal"}

# instances per task in the full run (the default run takes DEFAULT_SHARE of each)
SLOW = {"sampler": 420, "grid": 1500, "boundary": 250, "scene": 40, "scene perturbed": 20}
DEFAULT_SHARE = 0.01
MIN_SLOW_INSTANCES = 10_000


def _grid(rng):
    return tuple(rng.choice(GRID) for _ in range(5))


def _boundary(name):
    def sample(rng):
        if name == "x = y":
            v = fmpq(rng.choice([-1, 1]) * rng.randint(1, 42), rng.randint(1, 7))   # v = 0 would give x = y = 0
            return through_point(rng, x=v, y=v)[0]
        return through_point(rng, **BOUNDARY[name])[0]
    return sample


def _scene_sampler(kind, perturb):
    from p3p_classify.geometry.generator import generate
    from p3p_classify.geometry.scenes import scene

    def sample(rng):
        rec = generate(kind, rng, perturb=perturb)
        params = scene(rec["world"], rec["bearings"]).params
        assert params == tuple(fmpq(rec["truth"]["params"][k]) for k in "pqrab")
        return params
    return sample


def _tasks(share: float = 1.0):
    """(category, name, seed, count) for every family of instances."""
    from p3p_classify.geometry.generator import KINDS
    n = {k: max(1, round(v * share)) for k, v in SLOW.items()}
    tasks = [("sampler", name, 100 + i, n["sampler"]) for i, name in enumerate(SAMPLERS)]
    tasks += [("grid", "small values {0, +-1/2, +-1, +-3/2, +-2}", 200 + i, n["grid"] // 4) for i in range(4)]
    tasks += [("boundary", name, 300 + i, n["boundary"]) for i, name in enumerate(BOUNDARY)]
    tasks += [("scene", kind, 400 + i, n["scene"]) for i, kind in enumerate(KINDS)]
    tasks += [("scene perturbed", kind, 500 + i, n["scene perturbed"]) for i, kind in enumerate(KINDS)]
    return tasks


def _sampler(category, name):
    if category == "sampler":
        return SAMPLERS[name]
    if category == "grid":
        return _grid
    if category == "boundary":
        return _boundary(name)
    return _scene_sampler(name, "1/1000" if category == "scene perturbed" else None)


def _run_task(task):
    """Check ``count`` instances of one family; return counts, strata met and failures (never raises)."""
    category, name, seed, count = task
    rng, sample = random.Random(seed), _sampler(category, name)
    out = {"task": task, "instances": 0, "curves": 0, "real": 0, "physical": 0, "msolve_seconds": 0.0,
           "strata": set(), "failures": []}
    for _ in range(count):
        params = None
        try:
            params = sample(rng)
            res = solve_point(params)
            report = ms.verify_with_msolve(res)       # raises InternalError on any disagreement
            if report["zero_dimensional"]:
                assert report["n_real"] == res.n_real and report["n_physical"] == len(res.solutions), report
                assert report["in_one_box_each"] == res.n_real, report
                out["real"] += res.n_real
                out["physical"] += len(res.solutions)
            else:
                assert res.infinite, report
                out["curves"] += 1
            out["msolve_seconds"] += report["msolve_seconds"]
            out["strata"].add(tuple(sorted(res.vanishing)))
            out["instances"] += 1
        except Exception as e:  # collected and reported with the parameters, never lost in a worker
            out["failures"].append((category, name, None if params is None else [str(v) for v in params],
                                    f"{type(e).__name__}: {e}"))
    return out


def _cross_check(share: float, workers: int, capsys):
    tasks = _tasks(share)
    start = time.perf_counter()
    if workers > 1:
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            results = pool.map(_run_task, tasks, chunksize=1)
    else:
        results = [_run_task(t) for t in tasks]
    wall = time.perf_counter() - start
    failures = [f for r in results for f in r["failures"]]
    total = sum(r["instances"] for r in results)
    strata = set().union(*(r["strata"] for r in results))
    families = {(r["task"][0], r["task"][1]) for r in results}
    with capsys.disabled():
        print(f"\nmsolve cross-check: {total} instances in {len(families)} families "
              f"({sum(r['task'][0] == 'sampler' for r in results)} samplers), {len(strata)} distinct strata "
              f"(sets of vanishing conditions), {sum(r['curves'] for r in results)} curves of solutions, "
              f"{sum(r['real'] for r in results)} real and {sum(r['physical'] for r in results)} physical "
              f"solutions matched; {wall:.1f} s wall clock with {workers} worker{'s' if workers > 1 else ''}, "
              f"{sum(r['msolve_seconds'] for r in results):.1f} s of msolve processes in all; {len(failures)} failures")
        for f in failures[:20]:
            print("  FAILED", f)
    assert not failures, failures[:5]
    return total, strata, results


def test_msolve_agrees_on_a_sample_of_every_family(capsys):
    total, strata, results = _cross_check(DEFAULT_SHARE, 1, capsys)
    assert all(r["instances"] >= 1 for r in results)
    assert len(strata) >= 20, sorted(strata)


@pytest.mark.slow
def test_msolve_agrees_on_ten_thousand_instances(capsys):
    total, strata, results = _cross_check(1.0, 2, capsys)
    assert total >= MIN_SLOW_INSTANCES
    assert sum(r["curves"] for r in results) > 0          # the curve strata were met and recognised
    assert len(strata) >= 50, len(strata)
