"""Cross-check of the engine against the independent route (evidence, not proof: see docs/decomposition.md).

For each point, every complex solution found by the independent route (shear + resultant +
factorisation over Q, :mod:`p3p_classify.verify.oracle`) must be found by the table-driven engine
with the same multiplicity, and vice versa (``solve_point(..., verify=True)`` raises
otherwise); at least one set must apply; no Table 1 bound may be exceeded.  Categories
(default run, instance counts in :data:`COUNTS`):

* every stratum sampler of :mod:`p3p_classify.research.strata`, intersections included;
* random rational scenes (exact generator), whose true solution must be found;
* random parameters through a known rational solution, which must be found;
* double solutions (det J = 0, the danger cylinder for real scenes): multiplicity >= 2;
* the certified fast path against the exact route, digit for digit;
* near-degenerate instances (almost double roots, roots or v almost 0, huge or tiny parameters):
  engine, exact route and oracle agree.
"""
import random

import pytest
from flint import fmpq

from p3p_classify.io.report import result_to_dict
from p3p_classify.engine.solve import solve_point
from p3p_classify.research.strata import SAMPLERS, double_point, through_point
from p3p_classify.table.formulas import sides_through, v_value
from p3p_classify.table.polynomials import es_polynomials

N_DEFAULT = 200
COUNTS = {"strata": N_DEFAULT * len(SAMPLERS), "scenes": 1000, "through a point": 1000, "double solutions": 1000,
          "fast vs exact route": 300}


def _check(pt):
    res = solve_point(pt, verify=True)       # raises OracleMismatch on any disagreement
    assert res.triangular_sets, pt
    assert not any(row["exceeded"] for row in res.table1), (pt, res.table1)
    return res


def _run(name, n, seed):
    rng = random.Random(seed)
    for _ in range(n):
        _check(SAMPLERS[name](rng))


def test_default_cross_check_has_at_least_2000_instances():
    assert sum(COUNTS.values()) >= 2000


@pytest.mark.parametrize("name", list(SAMPLERS))
def test_stratum_matches_oracle(name):
    _run(name, N_DEFAULT, seed=2026)


@pytest.mark.slow
@pytest.mark.parametrize("name", list(SAMPLERS))
def test_stratum_matches_oracle_long(name):
    _run(name, 5000, seed=7)


def _point_of(res, x, y):
    return [pt for pt in res.points if pt.x.rational == x and pt.y.rational == y]


def _scenes(n, seed):
    try:
        from p3p_classify.geometry.generator import generate
    except ImportError:
        pytest.skip("no scene generator")
    rng = random.Random(seed)
    for _ in range(n):
        rec = generate("generic", rng)
        t = rec["truth"]
        dA, dB, dC = (fmpq(d) for d in t["depths"])
        yield tuple(fmpq(t["params"][k]) for k in "pqrab"), (dA / dC, dB / dC)


def test_random_scenes_match_oracle_and_contain_the_truth():
    for pt, (x, y) in _scenes(COUNTS["scenes"], seed=11):
        res = _check(pt)
        hits = [s for s in res.solutions if s.x.rational == x and s.y.rational == y]
        assert len(hits) == 1 and hits[0].multiplicity >= 1, (pt, x, y)


def test_parameters_through_a_rational_point():
    rng = random.Random(5)
    for _ in range(COUNTS["through a point"]):
        pt, (x, y) = through_point(rng)
        res = _check(pt)
        if res.infinite:          # the point may lie on a curve of solutions
            continue
        assert len(_point_of(res, x, y)) == 1, (pt, x, y)


def test_double_solutions_have_multiplicity_at_least_two():
    rng = random.Random(9)
    seen = 0
    for _ in range(COUNTS["double solutions"]):
        pt, (x, y) = double_point(rng, positive=rng.random() < 0.5)
        res = _check(pt)
        if res.infinite:
            continue
        hit = _point_of(res, x, y)
        assert len(hit) == 1 and hit[0].multiplicity >= 2, (pt, x, y, [p.multiplicity for p in hit])
        seen += 1
    assert seen >= COUNTS["double solutions"] * 0.9


def test_fast_path_agrees_with_exact_route_digit_for_digit():
    """Same counts, same physical solutions, same 30 digits, same exact numbers."""
    rng = random.Random(17)
    pts = [pt for pt, _ in _scenes(COUNTS["fast vs exact route"] // 2, seed=3)]
    pts += [tuple(fmpq(rng.randint(-40, 40), rng.randint(1, 12)) for _ in range(5))
            for _ in range(COUNTS["fast vs exact route"] - len(pts))]
    fast_count = 0
    for pt in pts:
        fast = solve_point(pt)
        if fast.route != "fast path":
            continue
        fast_count += 1
        exact = solve_point(pt, fast_path=False)
        assert exact.route == "exact"
        assert (fast.n_complex, fast.n_real) == (exact.n_complex, exact.n_real), pt
        assert result_to_dict(fast, 30) == result_to_dict(exact, 30), pt
        for a in fast.points:
            assert sum(a.x.equals(b.x) and a.y.equals(b.y) and a.multiplicity == b.multiplicity
                       for b in exact.points) == 1, pt
    assert fast_count >= 0.8 * len(pts)


def test_samplers_land_on_their_strata():
    from p3p_classify.engine.classify import classify_point
    rng = random.Random(3)
    expect = {"K=0": ("K",), "a0=0": ("a0",), "M (TS3)": ("TS3a", "TS3b"), "b=0": ("b",),
              "coplanar rays": ("G",), "K=0,a0=0": ("K", "a0")}
    for name, conds in expect.items():
        for _ in range(20):
            values = classify_point(SAMPLERS[name](rng)).values
            assert all(values[c] == 0 for c in conds), name


def test_double_point_sampler_vanishes_the_jacobian():
    from p3p_classify.engine.multiplicity import jacobian
    from p3p_classify.exact.bivariate import in_y
    rng = random.Random(1)
    for _ in range(50):
        pt, (x, y) = double_point(rng)
        P1, P2 = es_polynomials(pt)
        J = jacobian(in_y(P1), in_y(P2))
        assert P1(x, y) == 0 and P2(x, y) == 0 and sum(c(x) * y ** j for j, c in enumerate(J)) == 0


# ---- near-degenerate instances for the certified fast path (review of issue 3) --------------------
#
# Where two roots almost coincide, a root, y or v is almost 0, or the parameters are huge or tiny,
# the fast path either certifies or hands over to the exact route; either way the answer must be
# the exact route's (digit for digit) and the oracle's (solutions and multiplicities).

_EPS = [fmpq(1, 10 ** k) for k in (8, 16, 30, 45, 60, 100)]


def _perturb(rng, params):
    p = list(params)
    i = rng.randrange(5)
    p[i] += rng.choice(_EPS) * rng.choice((1, -1)) * (1 + abs(p[i]))
    return tuple(p)


def _near_v_zero(rng):
    from p3p_classify.research.strata import small_rational
    while True:
        x, y = small_rational(rng, 1, 5, 7), small_rational(rng, 1, 5, 7)
        if x == 0 or y == 0:
            continue
        r = (x * x + y * y) / (x * y) + rng.choice(_EPS) * rng.choice((1, -1))
        p, q = small_rational(rng, -3, 3, 7), small_rational(rng, -3, 3, 7)
        return (p, q, r, *sides_through(x, y, p, q, r))


def _huge_tiny(rng):
    from p3p_classify.research.strata import small_rational
    big, tiny = fmpq(10 ** 200, 7), fmpq(1, 10 ** 200)
    return tuple(rng.choice((big, -big, tiny, -3 * tiny, small_rational(rng), small_rational(rng))) for _ in range(5))


NEAR_DEGENERATE = {
    "perturbed double solution": lambda rng: _perturb(rng, double_point(rng)[0]),
    "x near 0": lambda rng: through_point(rng, x=rng.choice(_EPS) * rng.choice((1, -1)))[0],
    "y near 0": lambda rng: through_point(rng, y=rng.choice(_EPS) * rng.choice((1, -1)))[0],
    "x = 0, perturbed": lambda rng: _perturb(rng, through_point(rng, x=fmpq(0))[0]),
    "y = 0, perturbed": lambda rng: _perturb(rng, through_point(rng, y=fmpq(0))[0]),
    "v near 0": _near_v_zero,
    "huge and tiny parameters": _huge_tiny,
}


def _oracle_physical_digits(params, digits):
    """The physical solutions by the independent route, as sorted (x, y) decimals of ``digits`` digits.

    x, y > 0 by exact signs; v > 0 by balls refined until they decide (v = 0 does not occur in
    these families: the engine would then report the solution as not physical, and the
    comparison below fails).
    """
    from flint import arb
    from p3p_classify.exact.precision import precision
    from p3p_classify.verify.oracle import oracle_solutions
    out = []
    for x, y, _ in oracle_solutions(*es_polynomials(params)):
        if not (x.is_real and y.is_real) or x.sign() <= 0 or y.sign() <= 0:
            continue
        prec = 64
        while True:
            with precision(prec):
                v = v_value(x.real_ball(prec), y.real_ball(prec), arb(params[2]))
            if v > 0 or v < 0:
                break
            prec *= 2
            assert prec < 1 << 16, params
        if v > 0:
            out.append((x, y))
    return [(x.digits(digits), y.digits(digits)) for x, y in out]


def _near_degenerate(name, n, seed):
    rng = random.Random(seed)
    routes = {"fast path": 0, "exact": 0}
    for _ in range(n):
        pt = NEAR_DEGENERATE[name](rng)
        res = _check(pt)                     # engine vs oracle: every complex solution and multiplicity
        routes[res.route] += 1
        if res.route == "fast path":         # fast path vs exact route: the whole record, digit for digit
            exact = solve_point(pt, fast_path=False)
            got, want = result_to_dict(res, 30), result_to_dict(exact, 30)
            assert got == want, pt
        else:                                # exact route vs oracle: the physical solutions' digits
            got = [(s["x"], s["y"]) for s in result_to_dict(res, 30)["solutions"]]
            assert sorted(got) == sorted(_oracle_physical_digits(pt, 30)), pt
    return routes


@pytest.mark.parametrize("name", list(NEAR_DEGENERATE))
def test_near_degenerate_instances_agree_with_exact_route_and_oracle(name):
    _near_degenerate(name, 15, seed=11)


def test_near_degenerate_families_reach_both_routes():
    routes = {"fast path": 0, "exact": 0}
    for name in NEAR_DEGENERATE:
        for k, v in _near_degenerate(name, 15, seed=11).items():
            routes[k] += v
    assert routes["fast path"] > 0 and routes["exact"] > 0, routes


@pytest.mark.slow
@pytest.mark.parametrize("name", list(NEAR_DEGENERATE))
def test_near_degenerate_instances_agree_long(name):
    _near_degenerate(name, 400, seed=12)
