"""Algebraic numbers: exact equality/order, refinement that never loses its root, the exact images."""
from __future__ import annotations

from flint import acb, arb, fmpq, fmpq_poly, fmpz_poly

from p3p_classify.exact.algebraic import (AlgebraicNumber, arb_interval, compare_real, factor_over_q, image, primitive,
                                          roots_of, same_root, select_root)
from p3p_classify.exact.precision import precision


def test_roots_of_are_sorted_exact_and_refinable():
    f = fmpz_poly([-2, 0, 0, 1]) * fmpz_poly([1, 0, 1]) * fmpz_poly([-3, 2])     # (x^3 - 2)(x^2 + 1)(2x - 3)
    roots = roots_of(f)
    assert [z.is_real for z in roots] == [True, True, False, False, False, False]
    assert roots[0].digits(20) == "1.2599210498948731648" and roots[1].rational == fmpq(3, 2)
    cube = roots[0]
    for prec in (200, 3000, 20000):
        b = cube.real_ball(prec)
        assert b.rel_accuracy_bits() >= prec - 40
        with precision(prec + 64):
            assert (b ** 3 - 2).contains(0)
    lo, hi = cube.isolating_interval()
    assert lo < hi and lo ** 3 < 2 < hi ** 3
    assert roots[2].complex_digits(5) in (("0", "1.0000"), ("0", "-1.0000"), ("0", "1.00000"), ("0", "-1.00000"))


def test_refining_a_conjugate_pair_keeps_each_root():
    # p = r = 1e-150, a = 1: the conjugate pair -1 +- 8.2e-151 i; refining lost the root before
    big = 10 ** 300
    f = fmpz_poly([15 * big - 5, 30 * big - 11, 15 * big - 5])
    u, v = roots_of(f)
    for prec in (128, 512, 2048):
        assert not u.ball(prec).overlaps(v.ball(prec))
    assert not same_root(u, v) and same_root(u, u)
    assert (u.ball(2048).imag > 0) != (v.ball(2048).imag > 0)


def test_equality_and_order_are_exact():
    f = fmpz_poly([-2, 0, 1])
    plus = AlgebraicNumber(f, acb(arb("1.225", "0.225")), 64)       # [1, 1.45] isolates +sqrt(2)
    minus = AlgebraicNumber(f, acb(arb("-0.15", "1.35")), 64)       # [-1.5, 1.2] isolates -sqrt(2)
    assert plus.ball().overlaps(minus.ball())
    assert not plus.equals(minus) and compare_real(minus, plus) == -1 and compare_real(plus, minus) == 1
    assert plus.equals(AlgebraicNumber(f, acb(arb("1.4", "0.1")), 64))
    assert compare_real(plus, AlgebraicNumber(f, acb(arb("1.4", "0.1")), 64)) == 0
    # sqrt(2) = 1.41421356237309504880168872420969807856967187... against rationals 10^-41 away
    above = roots_of(fmpz_poly([-14142135623730950488016887242096980785697, 10 ** 40]))[0]
    below = roots_of(fmpz_poly([-14142135623730950488016887242096980785696, 10 ** 40]))[0]
    assert compare_real(plus, above) == -1 and compare_real(plus, below) == 1 and compare_real(below, above) == -1


def test_image_and_select_root():
    s = roots_of(fmpz_poly([-2, 0, 1]))[1]
    assert image(fmpq_poly([1, 0, 1]), s).rational == 3                     # sqrt(2)^2 + 1
    t = image(fmpq_poly([0, 1, 1]), s)                                      # sqrt(2) + 2
    assert t.poly == fmpz_poly([2, -4, 1]) and t.digits(15) == "3.41421356237310"

    def enclosure(prec):
        with precision(prec):
            return acb(arb(3).sqrt())
    r = select_root([fmpz_poly([-2, 0, 1]), fmpz_poly([-3, 0, 1])], enclosure)
    assert r.poly == fmpz_poly([-3, 0, 1]) and r.sign() == 1


def test_primitive_factor_and_interval_helpers():
    assert primitive(fmpq_poly([fmpq(-1, 2), 0, fmpq(-3, 2)])) == fmpz_poly([1, 0, 3])
    assert [(f.degree(), m) for f, m in factor_over_q(fmpz_poly([-1, 0, 1]) ** 2)] == [(1, 2), (1, 2)]
    with precision(64):
        lo, hi = arb_interval(arb(1) / 3)
    assert lo < fmpq(1, 3) < hi and hi - lo < fmpq(1, 2 ** 60)


def test_digits_of_a_general_root_at_high_precision():
    s = roots_of(fmpz_poly([-2, 0, 0, 0, 0, 1]))[0]                        # 2^(1/5), exact route
    n = 12000
    text = s.digits(n)
    with precision(n * 4):
        ref = arb(2).root(5)
    assert text[:n - 2] == ref.str(n + 10, radius=False)[:n - 2]


def test_roots_of_spread_and_clustered_polynomials_match_complex_roots():
    """One ball per root, each overlapping exactly one of flint's roots, real exactly where flint's is real."""
    import random
    rng = random.Random(1)
    for _ in range(150):
        c = tuple(rng.randint(-10 ** 6, 10 ** 6) * 2 ** rng.choice((0, 150, 300)) for _ in range(rng.choice((3, 5, 9))))
        f = fmpz_poly(list(c))
        if c[-1] == 0 or c[0] == 0 or f.gcd(f.derivative()).degree() > 0:
            continue
        mine = [z.ball(64) for z in roots_of(f)]
        with precision(64):
            ref = [z for z, _ in f.complex_roots()]
        assert len(mine) == len(ref)
        for z in mine:
            hits = [w for w in ref if w.overlaps(z)]
            assert len(hits) == 1
            assert (hits[0].imag.is_exact() and hits[0].imag == 0) == (z.imag.is_exact() and z.imag == 0)
