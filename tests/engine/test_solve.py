from fractions import Fraction

import pytest

from flint import fmpq

from p3p_classify.exact.rationals import InputError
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


def test_equality_of_algebraic_numbers_is_not_decided_by_overlapping_balls():
    from flint import acb, arb, fmpz_poly
    from p3p_classify.exact.algebraic import AlgebraicNumber, compare_real
    f = fmpz_poly([-2, 0, 1])
    plus = AlgebraicNumber(f, acb(arb("1.225", "0.225")), 64)      # [1, 1.45] isolates +sqrt(2)
    minus = AlgebraicNumber(f, acb(arb("-0.15", "1.35")), 64)      # [-1.5, 1.2] isolates -sqrt(2)
    assert plus.ball().overlaps(minus.ball())
    assert not plus.equals(minus) and compare_real(minus, plus) == -1
    assert plus.equals(AlgebraicNumber(f, acb(arb("1.4", "0.1")), 64))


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


def test_isolation_of_spread_and_clustered_roots_matches_complex_roots():
    import random
    from flint import ctx, fmpz_poly
    from p3p_classify.exact.algebraic import roots_of
    rng = random.Random(1)
    for _ in range(150):
        c = tuple(rng.randint(-10 ** 6, 10 ** 6) * 2 ** rng.choice((0, 150, 300)) for _ in range(rng.choice((3, 5, 9))))
        f = fmpz_poly(list(c))
        if c[-1] == 0 or c[0] == 0 or f.gcd(f.derivative()).degree() > 0:
            continue
        mine = [z.ball(64) for z in roots_of(f)]
        old = ctx.prec
        ctx.prec = 64
        try:
            ref = [z for z, _ in f.complex_roots()]
        finally:
            ctx.prec = old
        assert len(mine) == len(ref)
        for z in mine:
            hits = [w for w in ref if w.overlaps(z)]
            assert len(hits) == 1
            assert (hits[0].imag.is_exact() and hits[0].imag == 0) == (z.imag.is_exact() and z.imag == 0)


@pytest.mark.parametrize("text, value", [
    ("1" * 1000 + "/7", fmpq(int("1" * 500) * 10 ** 500 + int("1" * 500), 7)),     # the 1000-digit limit
    ("1e999", fmpq(10) ** 999),
    (" -.5e1 ", fmpq(-5)),
])
def test_long_and_exponent_texts_are_read_exactly(text, value):
    from p3p_classify.exact.rationals import to_rational
    assert to_rational(text) == value


@pytest.mark.parametrize("bad, words", [
    ("1e999999999", "exponent too large"),      # was a billion-digit integer (hang, memory)
    ("1e-999999999", "exponent too large"),
    ("1_000", "not a number"), ("\u0663", "not a number"), ("0x10", "not a number"),
    ("nan", "not a finite number"), ("-Infinity", "not a finite number"),
    ("abc", "not a number"), ("1/0", "zero denominator"), ("", "empty"),
    (True, "boolean"), (None, "not a number"), (1j, "not a number"), ([1], "not a number"),
])
def test_rejected_inputs_have_specific_messages(bad, words):
    # counted instead of timed: rejecting "1e999999999" must not build the billion-digit integer
    import tracemalloc
    from p3p_classify.exact.rationals import to_rational
    tracemalloc.start()
    try:
        with pytest.raises(InputError, match=words):
            to_rational(bad, "p")
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 10 ** 6


def test_numpy_and_decimal_inputs():
    from decimal import Decimal
    import numpy as np
    from p3p_classify.exact.rationals import to_rational
    assert to_rational(np.longdouble(0.5)) == fmpq(1, 2)
    assert to_rational(np.float32(0.1)) == fmpq(13421773, 134217728)
    with pytest.raises(InputError, match="boolean"):
        to_rational(np.bool_(True))
    with pytest.raises(InputError, match="not a finite"):
        to_rational(np.float64("nan"))
    with pytest.raises(InputError, match="exponent too large"):
        to_rational(Decimal("1e999999999"))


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
