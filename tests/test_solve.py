from fractions import Fraction

import pytest

from flint import fmpq

from p3p_classify.numbers import InputError
from p3p_classify.oracle import check_against_oracle
from p3p_classify.solve import solve


def test_issue_example_multiplicity_is_not_resultant_multiplicity():
    # p = r = 0, a = 1/3, b = 2/3, q = 1/2: Res_y has a double root x = 4, ES two simple solutions
    res = solve(0, "1/2", 0, "1/3", "2/3", verify=True)
    assert res.n_complex == 2
    assert [pt.multiplicity for pt in res.points] == [1, 1]
    assert all(pt.x.rational == 4 for pt in res.points)


def test_curve_of_solutions_is_reported():
    res = solve(-1, 1, 1, 1, 1, verify=True)
    assert res.infinite and res.curves == ["x - y - 1"]


def test_k_zero_reports_two_components():
    res = solve(1, 1, 1, 1, 1, verify=True)
    assert res.components == [10] and res.triangular_sets == ["TS10", "TS11"]
    assert res.n_complex == 3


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


def test_double_solution_has_multiplicity_two():
    # b = 0, x^2 - 2x + 1 = (x - 1)^2: every solution is a tangency
    res = solve(1, 2, 1, 3, 0, verify=True)
    assert sorted(pt.multiplicity for pt in res.points) == [2, 2]


# ---- the certified fast path -----------------------------------------------------------------------

def _random_quartics(n, seed):
    import random
    from flint import fmpz_poly
    rng = random.Random(seed)
    out = []
    while len(out) < n:
        k = len(out) % 4
        if k == 0:      # a rational root times a cubic
            u, v = rng.randint(-50, 50), rng.randint(1, 50)
            f = fmpz_poly([-u, v]) * fmpz_poly([rng.randint(-99, 99) for _ in range(4)])
        elif k == 1:    # four rational roots
            f = fmpz_poly([1])
            for _ in range(4):
                f *= fmpz_poly([-rng.randint(-30, 30), rng.randint(1, 9)])
        else:           # wide coefficient ranges
            f = fmpz_poly([rng.randint(-10 ** rng.randint(1, 25), 10 ** rng.randint(1, 25)) for _ in range(5)])
        if f.degree() == 4 and f.gcd(f.derivative()).degree() == 0:
            out.append(f)
    return out


def test_real_root_count_and_certified_roots_match_exact_isolation():
    from p3p_classify.algebraic import CertifiedRoot, certified_real_roots, real_root_count, roots_of
    certified = 0
    for f in _random_quartics(800, seed=4):
        coeffs = tuple(int(c) for c in reversed(f.coeffs()))
        exact = [z for z in roots_of(f) if z.is_real]
        count = real_root_count(*coeffs)
        assert count is None or count == len(exact), coeffs
        got = certified_real_roots(coeffs)
        if got is None:
            continue
        certified += 1
        assert len(got) == len(exact), coeffs
        for (enclosure, interval), z in zip(got, exact):
            assert interval.contains(enclosure) and enclosure.overlaps(z.real_ball(256)), coeffs
            r = CertifiedRoot(coeffs, enclosure, interval, 144)
            assert r.rational == z.rational and r.poly == z.poly, coeffs
            assert r.digits(40) == z.digits(40), coeffs
    assert certified >= 0.95 * 800


def test_generic_scene_uses_fast_path_and_materialises_lazily():
    res = solve("1558/7029", "19506/10153", "7814/14157", "17555016908/15000696323", "777528675/15000696323")
    assert res._points is None                          # answered by the certified fast path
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
    from p3p_classify.strata import double_point
    pt, (x, y) = double_point(random.Random(2))
    res = solve(*pt, verify=True)
    assert res._points is not None
    assert max(p.multiplicity for p in res.points) >= 2


def test_realizability_paths_agree_on_every_stratum():
    """The classifier-reuse path, the standalone path and a direct fmpq reading agree exactly."""
    import random

    from p3p_classify.classify import classify_point
    from p3p_classify.physical import realizability
    from p3p_classify.strata import SAMPLERS
    rng = random.Random(5)
    for name, sampler in SAMPLERS.items():
        for _ in range(40):
            pt = sampler(rng)
            p, q, r, a, b = pt
            direct = {"coplanar_rays": 4 - p * p - q * q - r * r + p * q * r == 0,
                      "angles_in_open_interval": all(-2 < v < 2 for v in (p, q, r)),
                      "seed_I0_nonzero": p * p + q * q + r * r - p * q * r - 1 != 0,
                      "triangle_inequalities": a > 0 and b > 0 and 2 * (a * b + a + b) - a * a - b * b - 1 > 0}
            alone = realizability(pt)
            assert realizability(pt, classify_point(pt).values) == alone, name
            assert {k: alone[k] for k in direct} == direct, name
