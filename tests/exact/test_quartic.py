"""The certified quartic: exact real-root counts, Ferrari seeds, CertifiedRoot digits and rationality."""
from __future__ import annotations

import random

import pytest
from flint import fmpq, fmpq_poly, fmpz, fmpz_poly

from p3p_classify.errors import PrecisionError
from p3p_classify.exact.algebraic import roots_of
from p3p_classify.exact.precision import precision_cap
from p3p_classify.exact.quartic import (CertifiedRoot, certified_real_roots, ferrari_roots, quartic_discriminant,
                                        real_root_count)


def _random_quartics(n, seed):
    rng = random.Random(seed)
    out = []
    while len(out) < n:
        if rng.random() < 0.5:
            f = fmpz_poly([rng.randint(1, 9)])
            for _ in range(4):
                f *= fmpz_poly([-rng.randint(-30, 30), rng.randint(1, 9)])
        else:
            f = fmpz_poly([rng.randint(-10 ** rng.randint(1, 25), 10 ** rng.randint(1, 25)) for _ in range(5)])
        if f.degree() == 4 and f.gcd(f.derivative()).degree() == 0:
            out.append(f)
    return out


def _mixed_quartics(n, seed):
    """Quartics with one rational root, four rational roots, or wide coefficients."""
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


@pytest.mark.parametrize("sample, n, seed, digits", [(_random_quartics, 300, 9, 60), (_mixed_quartics, 800, 4, 40)])
def test_counts_and_certified_roots_agree_with_the_exact_isolation(sample, n, seed, digits):
    certified = 0
    for f in sample(n, seed):
        coeffs = tuple(int(c) for c in reversed(f.coeffs()))
        exact = [z for z in roots_of(f) if z.is_real]
        assert quartic_discriminant(*coeffs) == int(f.discriminant())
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
            assert r.digits(digits) == z.digits(digits), coeffs
    assert certified >= 0.95 * n


def test_ferrari_seeds_are_close_to_the_roots():
    for roots in ([1, 2, 3, 4], [-5, 0.5, 0.25, 7], [1j, -1j, 2 + 1j, 2 - 1j], [3, -3, 1j, -1j]):
        c = [1, 0, 0, 0, 0]
        for r in roots:                   # multiply out prod (x - r), highest degree first
            c = [a - r * b for a, b in zip(c, [0] + c[:-1])]
        got = ferrari_roots(*(complex(v).real for v in c[1:]))
        for r in roots:
            assert min(abs(g - r) for g in got) < 1e-6, (roots, got)


def _exact_digits_check(coeffs, text):
    """The decimal text is within one unit of its last place of a root of sum coeffs[i] x^(4-i): exact sign change."""
    mantissa = text.replace(".", "").lstrip("-").lstrip("0")
    decimals = len(text.split(".")[1]) if "." in text else 0
    x = fmpq(fmpz(text.replace(".", "")), fmpz(10) ** decimals)
    ulp = fmpq(1, fmpz(10) ** decimals)
    f = fmpq_poly(list(reversed(coeffs)))
    assert f(x - ulp) * f(x + ulp) < 0
    return len(mantissa)


def _generic_instance():
    from p3p_classify.engine.solve import solve
    res = solve("1/3", "2/5", "-1/7", "6/5", "3/4")
    assert res._points is None and len(res.solutions) == 1        # the certified fast path answered
    return res


@pytest.mark.parametrize("n", [12000, 100000])
def test_thousands_of_digits_of_a_generic_solution(n):
    # above ~11,000 digits: 'could not reach the requested accuracy' (a 2^16-bit cap), 10^5 digits ran 9 minutes
    pt = _generic_instance().solutions[0]
    xs, ys = pt.digits(n)
    assert _exact_digits_check(pt.x.coeffs, xs) >= n - 1
    assert xs.startswith("0.538784905655969393") and ys.startswith("1.031200134762781676")
    assert len(ys.replace(".", "").lstrip("0")) == n


def test_y_digits_agree_with_the_independent_route():
    from p3p_classify.table.polynomials import es_polynomials
    from p3p_classify.verify.oracle import oracle_solutions
    res = _generic_instance()
    n = 12000
    xs, ys = res.solutions[0].digits(n)
    oracle = [(x, y) for x, y, _ in oracle_solutions(*es_polynomials(res.params)) if x.is_real and y.is_real]
    match = [(x, y) for x, y in oracle if x.real_ball(256).overlaps(res.solutions[0].x.real_ball(256))]
    assert len(match) == 1
    assert match[0][1].digits(n) == ys and match[0][0].digits(n) == xs


def test_a_precision_cap_gives_a_precision_error():
    pt = _generic_instance().solutions[0]
    with precision_cap(4096):
        with pytest.raises(PrecisionError, match="bits of working precision"):
            pt.digits(5000)
        assert pt.digits(1000)[0].startswith("0.5387849056")


def _known_solution_instance(bits, rng):
    """(p, q, r, a, b) with the rational solution (x, y), every number of about ``bits`` bits."""
    def rational(lo, hi):
        d = rng.randrange(2 ** (bits - 1), 2 ** bits)
        return fmpq(rng.randrange(lo * d // 10, hi * d // 10), d)
    p, q, r = rational(-15, 15), rational(-15, 15), rational(-15, 15)
    x, y = rational(2, 30), rational(2, 30)
    v = x * x + y * y - x * y * r
    return (p, q, r, (y * y + 1 - y * p) / v, (x * x + 1 - x * q) / v), (x, y)


@pytest.mark.parametrize("bits", [2048, 8192])
def test_rationality_is_decided_at_any_height(bits):
    # 2048- and 8192-bit inputs through known solutions: every line failed with 'could not decide
    # rationality' (the test stopped refining at 2^16 bits)
    from p3p_classify.engine.solve import solve_point
    from p3p_classify.io.report import result_to_dict
    rng = random.Random(bits)
    params, (x, y) = _known_solution_instance(bits, rng)
    res = solve_point(params)
    assert sum(1 for pt in res.solutions if pt.x.rational == x and pt.y.rational == y) == 1
    assert all(pt.x.rational is None for pt in res.solutions if pt.x.rational != x)
    out = result_to_dict(res, 30, exact=True)
    assert len(out["solutions"]) == len(res.solutions)


@pytest.mark.parametrize("seed", [1, 2])
def test_the_modular_witness_never_denies_a_rational_root(seed):
    """has_rational_root_mod_small_primes says False only where the factorisation over Q has no linear
    factor, and it does say False on many quartics without one (a test that can fail both ways)."""
    from p3p_classify.exact.quartic import has_rational_root_mod_small_primes
    denied = 0
    for f in _random_quartics(150, seed) + _mixed_quartics(60, seed):
        coeffs = tuple(int(c) for c in reversed(f.coeffs()))
        linear = any(g.degree() == 1 for g, _ in f.factor()[1])
        answer = has_rational_root_mod_small_primes(coeffs)
        if linear:
            assert answer, f
        denied += not answer
        # the same polynomial as a new tuple: the one-entry cache must not answer for another polynomial
        assert has_rational_root_mod_small_primes(tuple(list(coeffs))) is answer
    assert denied >= 40
