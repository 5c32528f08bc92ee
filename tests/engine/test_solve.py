from fractions import Fraction

import pytest

from flint import fmpq

from p3p_classify.errors import InputError
from p3p_classify.verify.oracle import check_against_oracle
from p3p_classify.engine.solve import solve
from p3p_classify.table.formulas import sides_through, v_value


def test_generic_quartic_and_digits():
    res = solve("-1/3", "2/5", "-1/7", "6/5", "3/4", verify=True)
    assert res.components == [1] and res.n_complex == 4
    x, y = res.solutions[0].digits(40)
    assert len(x.replace(".", "").lstrip("0")) >= 40


def test_float_is_read_as_its_binary_value():
    a = solve(0.1, 0.2, 0.3, 1.1, 0.9)
    b = solve(Fraction(0.1), Fraction(0.2), Fraction(0.3), Fraction(1.1), Fraction(0.9))
    assert a.params == b.params


@pytest.mark.parametrize("bad", ["abc", "1/0", float("nan"), float("inf"), None, [1]])
def test_bad_input_specific_error(bad):
    with pytest.raises(InputError):
        solve(bad, 1, 1, 1, 1)


def test_generic_scene_uses_fast_path_and_materialises_lazily():
    res = solve("1558/7029", "19506/10153", "7814/14157", "17555016908/15000696323", "777528675/15000696323")
    assert res.route == "fast path"
    assert (res.n_complex, res.n_real, len(res.solutions)) == (4, 2, 2)
    x, y = res.solutions[1].digits(30)
    assert (x, y) == ("1.05263157894736842105263157895", "1.08421052631578947368421052632")   # 20/19, 103/95
    assert res.solutions[1].x.rational == fmpq(20, 19) and res.solutions[1].y.rational == fmpq(103, 95)
    assert res.solutions[0].x.rational is None and res.solutions[0].x.degree == 3
    assert len(res.points) == 4 and sum(not p.is_real for p in res.points) == 2
    assert all(p.multiplicity == 1 for p in res.points)
    check_against_oracle(res)


def test_fast_path_falls_back_on_a_double_root():
    # det J = 0 at a rational point: the quartic has a double root, so the exact route answers
    import random
    from p3p_classify.research.strata import double_point
    pt, (x, y) = double_point(random.Random(2))
    res = solve(*pt, verify=True)
    assert res.route == "exact"
    assert max(p.multiplicity for p in res.points) >= 2


def _two_rational_points(r, P1, P2):
    """(p, q, r, a, b) with the two rational solutions P1, P2 (p1, p2 are linear in (a, p) and (b, q))."""
    (x1, y1), (x2, y2) = P1, P2
    v1, v2 = v_value(x1, y1, r), v_value(x2, y2, r)

    def solve2(a11, a12, b1, a21, a22, b2):
        det = a11 * a22 - a12 * a21
        return (b1 * a22 - a12 * b2) / det, (a11 * b2 - b1 * a21) / det
    a, p = solve2(-v1, -y1, -(y1 * y1 + 1), -v2, -y2, -(y2 * y2 + 1))
    b, q = solve2(-v1, -x1, -(x1 * x1 + 1), -v2, -x2, -(x2 * x2 + 1))
    return p, q, r, a, b


def test_solutions_sorted_exactly_when_x_values_are_closer_than_any_midpoint():
    # two physical solutions x = 1/3 (y = 2) and x = 1/3 + 1e-50 (y = 1): 128-bit midpoints of x
    # tie, so sorting by midpoints put the second first (it has the smaller y)
    eps = fmpq(1, 10 ** 50)
    params = _two_rational_points(fmpq(1, 2), (fmpq(1, 3), fmpq(2)), (fmpq(1, 3) + eps, fmpq(1)))
    res = solve(*params, verify=True)
    xs = [pt.x.rational for pt in res.solutions[:2]]
    assert xs == [fmpq(1, 3), fmpq(1, 3) + eps]
    assert [pt.y.rational for pt in res.solutions[:2]] == [2, 1]


def test_y_of_nearly_equal_solutions_is_separated_at_working_precision():
    # image() evaluated h(x) at flint's default 53 bits, so y-values closer than that could
    # never be told apart: "could not separate candidate roots"
    eps = fmpq(1, 10 ** 50)
    params = _two_rational_points(fmpq(1, 2), (fmpq(1, 3), fmpq(2)), (fmpq(1, 3) + eps, fmpq(1)))
    res = solve(*params)
    assert len(res.real_solutions) == 4
    assert all(pt.y.degree >= 1 for pt in res.real_solutions)


@pytest.mark.parametrize("params", [
    (Fraction(1, 10 ** 200), Fraction(10 ** 200, 7), Fraction(-57, 5), Fraction(10 ** 200, 7), Fraction(55, 3)),
    (Fraction(1, 10 ** 200), Fraction(-3, 10 ** 200), Fraction(1, 10 ** 200), Fraction(7, 10 ** 200 + 1), "3/8"),
    (13, Fraction(-10 ** 200, 7), Fraction(53, 5), Fraction(7, 10 ** 200 + 1), 13),
])
def test_huge_and_tiny_parameters_finish(params, monkeypatch):
    # the roots' magnitudes span ~1300 bits or cluster: flint's complex_roots took minutes to
    # hours (the first one > 15 min); the Newton-polygon Aberth isolation takes < 1 s.
    # Counted instead of timed: every spread polynomial is isolated by Aberth, none falls back to flint
    from p3p_classify.exact import isolation
    from p3p_classify.io.report import result_to_dict
    aberth = []
    monkeypatch.setattr(isolation, "_isolate_spread",
                        lambda *a, _real=isolation._isolate_spread: aberth.append(_real(*a)) or aberth[-1])
    isolation.isolate_coeffs.cache_clear()
    res = solve(*params, verify=True)
    result_to_dict(res, 30)
    assert res.n_complex == 4
    assert aberth and all(got is not None for got in aberth)


def test_distances_are_correct_digits_and_refuse_v_not_positive():
    # X/c', Y/c', Z/c' were printed from one fixed-precision ball: at v = 1e-40 they came out as
    # '0' (cancellation), and at v < 0 as '0' instead of an error
    x = y = fmpq(1)
    p, q = fmpq(1, 3), fmpq(1, 5)
    for r, ok in ((fmpq(2) - fmpq(1, 10 ** 40), True), (fmpq(2) + fmpq(1, 10 ** 40), False)):
        res = solve(p, q, r, *sides_through(x, y, p, q, r))
        pt = next(s for s in res.real_solutions if s.x.rational == 1 and s.y.rational == 1)
        if ok:
            assert res.distances(pt, 30) == ("1" + "0" * 20 + "." + "0" * 9,) * 3    # 1 / sqrt(1e-40)
        else:
            with pytest.raises(ValueError, match="v = "):
                res.distances(pt, 30)
    res = solve(0, "1/2", 0, "1/3", "2/3")
    X, Y, Z = res.distances(res.solutions[0], 25)
    assert Z.startswith("0.210818510677891955") and len(X.replace("0.", "", 1)) == 25


def test_verify_also_checks_isolated_solutions_next_to_a_curve():
    # verify=True returned as soon as both routes saw a curve: a missing isolated point passed
    from p3p_classify.verify.oracle import OracleMismatch
    res = solve(-1, -1, -1, 1, 1)
    check_against_oracle(res)
    res.points = []
    with pytest.raises(OracleMismatch):
        check_against_oracle(res)


def test_distances_follow_the_precision_policy():
    # no built-in cap any more (was 2^20 bits): 400 digits are just computed; a caller's cap is a PrecisionError
    from p3p_classify.errors import PrecisionError
    from p3p_classify.exact.precision import precision_cap
    res = solve(0, "1/2", 0, "1/3", "2/3")
    X, Y, Z = res.distances(res.solutions[0], 400)
    assert Z.startswith("0.210818510677891955") and len(Z.replace("0.", "", 1)) == 400
    with precision_cap(128), pytest.raises(PrecisionError, match="digits of the distances"):
        res.distances(res.solutions[0], 30)


def test_vertical_curve_route_matches_gcd_and_the_independent_route():
    # TS17 / TS18 strata: the closed-form route must give flint's gcd of p1, p2 (monic, factorised), its
    # physical verdict and no isolated solution, as the oracle does
    import random as _random

    from p3p_classify.engine.classify import classify_point as _classify
    from p3p_classify.engine.physical import curve_is_physical as _curve_is_physical
    from p3p_classify.engine.solve import _vertical_curve
    from p3p_classify.engine.specialise import es_mpolys as _es_mpolys
    from p3p_classify.research.strata import SAMPLERS as _SAMPLERS
    from p3p_classify.verify.oracle import _isolated_next_to_curve

    rng = _random.Random(11)
    for name in ("b=0,a=1,q=2,p=r", "b=0,a=1,q=-2,p=-r"):
        for _ in range(15):
            params = _SAMPLERS[name](rng)
            cls = _classify(params)
            got = _vertical_curve(params, cls, cls.values)
            assert got is not None, params
            P1, P2 = _es_mpolys(params)
            factors = [f for f, _ in P1.gcd(P2).factor()[1]]
            assert [str(c) for c in got.curves] == [str(f) for f in factors]
            assert [c.physical for c in got.curves] == [_curve_is_physical(f, params[2]) for f in factors]
            assert got.points == [] and got.solutions == [] and got.infinite
            assert _isolated_next_to_curve(P1, P2) == []
    # no curve set applies: the route declines
    params = _SAMPLERS["generic"](rng)
    cls = _classify(params)
    assert _vertical_curve(params, cls, cls.values) is None


def test_vertical_curve_fixed_root_matches_the_specialised_line(monkeypatch):
    # a line set's f free of the parameters has its root read once: it must be the root of f specialised at
    # the point, and the route must answer alike when f is specialised at each point instead
    import random as _random

    from p3p_classify.engine import solve as _solve
    from p3p_classify.engine.classify import classify_point as _classify
    from p3p_classify.engine.specialise import univariate_at as _univariate_at
    from p3p_classify.io.report import result_to_dict as _to_dict
    from p3p_classify.research.strata import SAMPLERS as _SAMPLERS

    rng = _random.Random(5)
    cases = []
    for name in ("b=0,a=1,q=2,p=r", "b=0,a=1,q=-2,p=-r"):
        for _ in range(5):
            params = _SAMPLERS[name](rng)
            cls = _classify(params)
            line = next(n for n in cls.sets if n in _solve._LINE_SETS)
            fname, m = _solve._LINE_ROOTS[line]
            if m is not None:
                f = _univariate_at(fname, params, cls.values)
                assert f.degree() == 1 and f[0] * m[1] == m[0] * f[1]     # m = -c = n / d, f(c) = 0
            cases.append((params, cls, _to_dict(_solve._vertical_curve(params, cls, cls.values))))
    monkeypatch.setattr(_solve, "_LINE_ROOTS", {n: (f, None) for n, (f, _) in _solve._LINE_ROOTS.items()})
    monkeypatch.setattr(_solve, "_VERTICAL", {})
    for params, cls, want in cases:
        assert _to_dict(_solve._vertical_curve(params, cls, cls.values)) == want
