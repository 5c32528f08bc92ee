"""The one precision policy: digits -> bits, refinement steps, the optional cap."""
from __future__ import annotations

import pytest

from p3p_classify.errors import PrecisionError
from p3p_classify.exact.precision import (BASE_PREC, accuracy_bits, bits_for_digits, get_precision_cap,
                                          next_precision, precision_cap, set_precision_cap, working_precision)


def test_bits_for_digits_is_the_least_power_of_two_above_the_power_of_ten():
    for d in list(range(0, 1200)) + [10 ** 4, 10 ** 5, 123457, 10 ** 6]:
        b = bits_for_digits(d)
        assert 2 ** b >= 10 ** d and (b == 0 or 2 ** (b - 1) < 10 ** d), d


def test_accuracy_and_working_precision_add_guard_bits():
    assert accuracy_bits(30) > bits_for_digits(30)
    assert working_precision(30) > accuracy_bits(30)
    assert working_precision(30, margin=64) == accuracy_bits(30) + 64


def test_next_precision_adds_the_shortfall_or_doubles():
    assert next_precision(1000, "x") == 2000                      # nothing known: double
    step = next_precision(10 ** 6, "x", have=10 ** 6 - 50, need=10 ** 6)
    assert 10 ** 6 < step <= 10 ** 6 * 5 // 4                      # no 2x overshoot near the goal
    assert next_precision(200, "x", have=10, need=1000) >= 200 + 990
    assert next_precision(200, "x", have=-5, need=100) == 400      # a ball around 0: double


def test_no_cap_by_default_and_the_cap_raises_a_precision_error():
    assert get_precision_cap() is None
    assert next_precision(1 << 30, "huge") == 1 << 31
    with precision_cap(4096):
        assert next_precision(1000, "x") == 2000
        with pytest.raises(PrecisionError, match="the sign of something needs more than 4096 bits"):
            next_precision(4000, "the sign of something")
    assert get_precision_cap() is None
    with pytest.raises(ValueError):
        set_precision_cap(BASE_PREC - 1)


def test_a_capped_refinement_is_a_precision_error_not_a_traceback():
    from flint import fmpz_poly
    from p3p_classify.exact.algebraic import roots_of
    root = roots_of(fmpz_poly([-2, 0, 1]))[1]
    with precision_cap(2048):
        with pytest.raises(PrecisionError):
            root.digits(5000)
    assert root.digits(5000).startswith("1.41421356237309504880")
