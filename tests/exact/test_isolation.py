"""Certified isolation: disjoint balls one per root, validated Aberth for hard cases, Newton refinement."""
from __future__ import annotations

import random
from fractions import Fraction

import pytest
from flint import acb, arb, ctx, fmpz_poly

from p3p_classify.exact.isolation import isolate, isolate_coeffs, refine_real_root, sturm_real_root_count
from p3p_classify.exact.precision import precision


def _eps_quadratic(eps_exponent: int) -> tuple:
    """A conjugate pair -1 +- ~1e-150 i with ~1000-bit coefficients (from p = r = 1e-150, a = 1 on TS8)."""
    big = 10 ** (2 * eps_exponent)
    return (15 * big - 5, 30 * big - 11, 15 * big - 5)


def _assert_isolating(balls, poly, ref=None):
    if ref is None:
        with precision(4096):
            ref = [z for z, _ in poly.complex_roots()]
    assert len(balls) == len(ref) == poly.degree()
    for i, z in enumerate(balls):
        for w in balls[i + 1:]:
            assert not z.overlaps(w)
        assert sum(1 for r in ref if z.overlaps(r)) == 1


@pytest.mark.parametrize("exponent", [150, 300])
def test_a_nearly_real_conjugate_pair_gets_disjoint_balls(exponent):
    # at 64 bits the Aberth disks around -1 +- 4e-139 i nearly touched; their boxes overlapped and
    # held both roots ('lost track of an isolated root' when the ball was refined)
    c0, c1, c2 = coeffs = _eps_quadratic(exponent)
    with precision(8192):                                   # the quadratic formula, as the reference
        w = acb(c1 * c1 - 4 * c2 * c0).sqrt()
        ref = [(-c1 + w) / (2 * c2), (-c1 - w) / (2 * c2)]
    assert all(abs(z.imag) > 0 for z in ref)
    for prec in (64, 128, 256):
        _assert_isolating(isolate_coeffs(coeffs, prec), fmpz_poly(list(coeffs)), ref)


def test_isolation_matches_complex_roots_on_random_polynomials():
    rng = random.Random(2)
    for _ in range(60):
        c = [rng.randint(-10 ** 6, 10 ** 6) * 2 ** rng.choice((0, 150, 400)) for _ in range(rng.choice((3, 5, 7)))]
        f = fmpz_poly(c)
        if c[-1] == 0 or c[0] == 0 or f.gcd(f.derivative()).degree() > 0:
            continue
        balls = isolate(f, 64)
        _assert_isolating(balls, f)
        real = [z for z in balls if z.imag.is_exact() and z.imag == 0]
        assert len(real) == sturm_real_root_count(tuple(c))
        assert all(u.real < v.real for u, v in zip(real, real[1:]))


def test_refine_real_root_reaches_the_precision_inside_the_isolating_interval():
    coeffs = (1, 0, -2)                                      # x^2 - 2, highest degree first
    with precision(64):
        start = arb("1.4142135623730950488", "1e-18")
        iso = arb(1.4, 0.1)
    for prec in (200, 5000, 40000):
        got = refine_real_root(coeffs, start, iso, prec)
        assert got.rel_accuracy_bits() >= prec - 2 and iso.contains(got)
        with precision(prec + 64):
            assert got.overlaps(arb(2).sqrt()) and (got * got - 2).contains(0)
    assert ctx.prec == 53


def test_refine_real_root_refuses_an_interval_that_is_not_the_roots():
    with precision(64):
        assert refine_real_root((1, 0, -2), arb("1.41421356237", "1e-11"), arb(1.0, 0.3), 400) is None


def _solves(eps, qs, bs):
    from p3p_classify.engine.solve import solve
    from p3p_classify.io.report import result_to_dict
    for q in qs:
        for b in bs:
            result_to_dict(solve(eps, q, eps, 1, b), 30)


def test_tiny_p_and_r_with_a_equal_to_one_are_solved():
    # p = r = 1e-150 (or 1e-300), a = 1: 432 of 1680 grid points failed with 'lost track of an isolated root'
    from p3p_classify.engine.solve import solve
    res = solve("1e-150", "-1.9", "1e-150", 1, "0.3", verify=True)
    assert res.n_complex == 4 and res.solutions[0].digits(12) == ("1", "3.46410161514")
    _solves("1e-150", [Fraction(k, 10) for k in (-19, -17, -3, 9)], [Fraction(k, 10) for k in (4, 7, 28)])
    _solves("1e-300", [Fraction(-17, 10), Fraction(11, 10)], [Fraction(7, 10), Fraction(25, 10)])


@pytest.mark.slow
def test_tiny_p_and_r_grid():
    qs, bs = [Fraction(k, 10) for k in range(-19, 20)], [Fraction(k, 10) for k in range(1, 40)]
    for eps in ("1e-150", "1e-300"):
        _solves(eps, qs, bs)


def test_refinement_converges_quadratically_with_huge_coefficients():
    # 10^150 y^2 - y - 12 10^150 (y of p = r = 1e-150): f' was rounded to flint's default 53 bits, so
    # each Newton step gained only ~56 bits and 20,000 digits ran for minutes (12 GB)
    coeffs = (10 ** 150, -1, -12 * 10 ** 150)
    with precision(64):
        start = arb("3.464101615137754587", "1e-17")
        iso = arb(3.4, 0.2)
    got = refine_real_root(coeffs, start, iso, 70000)
    assert got is not None and got.rel_accuracy_bits() >= 70000 - 2
    with precision(70100):
        exact = (1 + (1 + 48 * arb(10) ** 300).sqrt()) / (2 * arb(10) ** 150)
    assert got.overlaps(exact)


def test_ball_polynomials_are_exact_whatever_the_working_precision():
    # coefficients far wider than the working precision: f and f' must still be exact (a rounded
    # f' slows Newton's iteration to linear convergence), and the precision is restored
    from flint import ctx
    from p3p_classify.exact.isolation import exact_ball_polynomials
    coeffs = (3 ** 400 + 1, -(7 ** 150), 5, -(2 ** 900 + 1), 11)
    old = ctx.prec
    ctx.prec = 53
    try:
        f, df = exact_ball_polynomials(coeffs)
        assert ctx.prec == 53
    finally:
        ctx.prec = old
    n = len(coeffs) - 1
    assert all(f[k].is_exact() and f[k].unique_fmpz() == coeffs[n - k] for k in range(n + 1))
    assert all(df[k].is_exact() and df[k].unique_fmpz() == (k + 1) * coeffs[n - 1 - k] for k in range(n))
