"""numberfield: exact signs and solution counts over Q(t0), decided without a built-in precision cap."""
from math import isqrt

import pytest
from flint import fmpq, fmpq_poly, fmpz_poly

from p3p_classify.errors import PrecisionError
from p3p_classify.exact.algebraic import roots_of
from p3p_classify.exact.precision import precision_cap
from p3p_classify.research.numberfield import TXY, NumberField, count_solutions


def _sqrt2_field():
    return NumberField(fmpq_poly([-2, 0, 1]), roots_of(fmpz_poly([-2, 0, 1]))[1])


def _below_sqrt2(n):
    """floor(sqrt(2) 10^n) / 10^n: below sqrt(2) by less than 10^-n (exactly, by the integer square root)."""
    return fmpq(isqrt(2 * 10 ** (2 * n)), 10 ** n)


def test_signs_closer_than_two_to_the_fourteen_bits_are_decided():
    # sqrt(2) - q < 10^-5000 (~16600 bits): the old loop gave up at 2^14 bits with a PrecisionError
    K, n = _sqrt2_field(), 5000
    q = _below_sqrt2(n)
    assert K.sign(fmpq_poly([-q, 1])) == 1 and K.sign(fmpq_poly([-q - fmpq(1, 10 ** n), 1])) == -1
    assert K.sign(fmpq_poly([-2, 0, 1])) == 0 and K.sign(fmpq_poly([-3, 0, 1])) == -1   # t^2 = 2 exactly
    with precision_cap(4096), pytest.raises(PrecisionError, match="number-field element"):
        _sqrt2_field().sign(fmpq_poly([-q, 1]))


@pytest.mark.parametrize("n", [20, 60, 300])
def test_close_real_solutions_are_told_apart(n):
    # x = sqrt(2) and x = q within 10^-n: the mirror of a root's ball was taken at 53 bits, so it always met
    # the other root and "could not decide whether a root is real" came at the cap; at 10^-300 arb's roots()
    # cannot certify the cluster at any practical precision, and the roots of the norm over Q decide
    t, x, y = TXY.gens()
    q = _below_sqrt2(n)
    got = count_solutions(_sqrt2_field(), (x - t) * (x - q), y - x, x)
    assert (got["n_complex"], got["n_real"], got["n_physical"]) == (2, 2, 2)
    got = count_solutions(_sqrt2_field(), (x - t) * (x + q), y - x, x)          # one of them at x < 0
    assert (got["n_complex"], got["n_real"], got["n_physical"]) == (2, 2, 1)
    eps = fmpq(1, 10 ** n)                                                       # sqrt(2) +- i eps: no real one
    got = count_solutions(_sqrt2_field(), x * x - 2 * t * x + 2 + eps * eps, y - x, x)
    assert (got["n_complex"], got["n_real"]) == (2, 0)


def test_a_caller_cap_is_a_precision_error():
    t, x, y = TXY.gens()
    with precision_cap(64), pytest.raises(PrecisionError, match="number field"):
        count_solutions(_sqrt2_field(), (x - t) * (x - _below_sqrt2(20)), y - x, x)


def test_a_tight_cluster_over_q_is_separated():
    # x = 1 and x = 1 + 10^-300: arb's roots() gains ~32 bits of a cluster per doubling of its precision (it
    # stopped at the old cap); over Q the exact layer's isolation separates them
    t, x, y = TXY.gens()
    e = fmpq(1, 10 ** 300)
    got = count_solutions(NumberField.rational(0), (x - 1) * (x - 1 - e), y - x, x)
    assert (got["n_complex"], got["n_real"], got["n_physical"]) == (2, 2, 2)
    got = count_solutions(NumberField.rational(0), (x - 1) * (x - 1) + e * e, y - x, x)    # 1 +- i 10^-300
    assert (got["n_complex"], got["n_real"]) == (2, 0)
    got = count_solutions(NumberField.rational(0), (x - 1) * (x + 1 + e), y - x, x - 2 * y)   # V = -x at x = 1
    assert (got["n_real"], got["n_physical"]) == (2, 0)
