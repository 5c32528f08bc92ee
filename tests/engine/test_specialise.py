"""The engine's specialisation of table polynomials against flint's evaluation of each coefficient."""
import random

from flint import fmpq

from p3p_classify.engine.classify import classify_point
from p3p_classify.engine.specialise import (conic_at, equivalent_y_equation, es_mpolys, in_y_at, is_es_resultant,
                                            named_coefficients)
from p3p_classify.research.strata import SAMPLERS
from p3p_classify.table.decomposition import FREE, TABLE
from p3p_classify.table.polynomials import compiled, es_polynomials

NAMES = sorted({n for ts in TABLE for n in ts.chain if n != FREE} | {"p1", "p2"})


def test_every_chain_polynomial_on_every_stratum():
    rng = random.Random(7)
    for sample in SAMPLERS.values():
        for _ in range(4):
            params = sample(rng)
            values = classify_point(params).values
            for name in NAMES:
                want = compiled(name).specialise_in_y(params)
                assert in_y_at(name, params) == want, name
                assert in_y_at(name, params, values) == want, name
            assert es_mpolys(params) == tuple(es_polynomials(params))


def test_large_heights_and_every_pattern_of_zero_parameters():
    # flint integers past FLINT_FROM_BITS, and the per-stratum code with each subset of p, q, r, a, b zero
    big = tuple(fmpq(3 ** 200 + k, 7 ** 90 + 2 * k) for k in range(5))
    for mask in range(32):
        params = tuple(fmpq(0) if mask >> k & 1 else big[k] for k in range(5))
        for name in NAMES:
            assert in_y_at(name, params) == compiled(name).specialise_in_y(params), (name, mask)


def test_conic_coefficients_and_the_readings_of_the_table():
    params = tuple(fmpq(v) for v in (1, 2, 3, fmpq(1, 2), 5))
    P1 = es_polynomials(params)[0]
    A, B, C, D, E, F = conic_at("p1", params)
    d = P1.to_dict()
    assert (A, B, C, D, E, F) == tuple(d.get(e, 0) for e in ((2, 0), (1, 1), (0, 2), (1, 0), (0, 1), (0, 0)))
    assert named_coefficients("R") == [(0, ["a4", "a3", "a2", "a1", "a0"])]
    assert named_coefficients("L") is None
    assert equivalent_y_equation("R", "Y1") == ("b0", "L")        # as the fast path reads TS1
    assert equivalent_y_equation("R", "L") is None                 # L is small already
    assert is_es_resultant("R") and not is_es_resultant("R8") and not is_es_resultant("cubic")


def test_rational_x_on_a_quadratic_fibre_tells_the_two_y_apart_as_the_certified_selection(monkeypatch):
    # x rational, y a root of c2 y^2 + c1 y + c0: the exact reading (isolation order, sign of c2, imaginary
    # part) gives the same points in the same order as selecting each +-sqrt candidate's root by balls
    import p3p_classify.engine.solve as S
    from p3p_classify.engine.specialise import univariate_at
    from p3p_classify.exact.algebraic import factor_over_q, roots_of_irreducible
    rng = random.Random(3)
    checked = {"real": 0, "complex": 0, "rational": 0}
    for name in ("K=0,a0=0", "coplanar rays,K=0", "K=0", "small integers", "b=0", "p=r=0", "p=r=0,a+b=1"):
        for _ in range(25):
            params = SAMPLERS[name](rng)
            for ts in classify_point(params).triangular_sets:
                fx, gy = ts.chain
                if FREE in ts.chain or len(in_y_at(gy, params)) != 3:
                    continue
                f = univariate_at(fx, params)
                if f.degree() <= 0:
                    continue
                for factor, _ in factor_over_q(f):
                    if factor.degree() != 1:
                        continue
                    phi = S.fmpq_poly(factor)
                    fibre = S._QuadraticFibre(phi, in_y_at(gy, params))
                    if fibre.c2 == 0 or fibre.disc == 0:
                        continue
                    x = roots_of_irreducible(factor)[0]
                    fast = fibre.roots(x, [ts.name])
                    with monkeypatch.context() as m:
                        m.setattr(S._QuadraticFibre, "_rational_x", lambda self, x, sets: None)
                        slow = S._QuadraticFibre(phi, in_y_at(gy, params)).roots(x, [ts.name])
                    assert len(fast) == len(slow) == 2
                    for a, b in zip(fast, slow):
                        assert a.y.equals(b.y) and a.same_as(b)
                    kind = "rational" if fast[0].y_of_x is not None else "real" if fast[0].y.is_real else "complex"
                    checked[kind] += 1
    assert all(checked.values()), checked


def test_integer_rows_are_the_polynomials_values():
    """The compiled Horner code of a large polynomial (some parameters known to be 0) gives d^D times its
    coefficients at p = P/d, ...: checked against the fmpq coefficient function at random points."""
    import random

    from flint import fmpq

    from p3p_classify.engine.specialise import integer_rows
    from p3p_classify.table.polynomials import coefficient_function
    rng = random.Random(5)
    for name in ("R8", "Y1", "S", "TS3a"):
        f_q, widths = coefficient_function(name)
        for zero in ((), (4,), (0, 2)):
            f, degrees = integer_rows(name, zero)
            for _ in range(5):
                d = rng.randint(1, 10 ** 6)
                ints = [0 if k in zero else rng.randint(-10 ** 9, 10 ** 9) for k in range(5)]
                want = f_q(*(fmpq(v, d) for v in ints))
                got, start = f(*ints, d), 0
                for j, w in enumerate(widths):
                    row = list(got[j]) + [0] * (w - len(got[j]))
                    assert [fmpq(v, d ** degrees[j]) for v in row[:w]] == list(want[start:start + w]), (name, zero)
                    start += w


def test_univariate_multiple_is_a_positive_multiple():
    """univariate_multiple_at is univariate_at times a positive constant, on the strata's points."""
    import random

    from flint import fmpq_poly

    from p3p_classify.engine.classify import classify_point
    from p3p_classify.engine.specialise import univariate_at, univariate_multiple_at
    from p3p_classify.research.strata import SAMPLERS
    rng = random.Random(3)
    for sample in SAMPLERS.values():
        drawn = sample(rng)
        params = drawn[0] if isinstance(drawn[0], tuple) else drawn
        values = classify_point(params).values
        for name in ("R", "R8", "S", "b0", "cubic", "xline", "TS3a"):
            f = univariate_at(name, params, values)
            g = fmpq_poly(univariate_multiple_at(name, params, values))
            if f == 0:
                assert g == 0
                continue
            ratio = g[g.degree()] / f[f.degree()]
            assert ratio > 0 and g == f * ratio, (name, params)
