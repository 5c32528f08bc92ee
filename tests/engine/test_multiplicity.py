"""Multiplicities: the refinement that tells a singular solution's resultant factor apart."""
import pytest
from flint import acb, arb, fmpq_poly

from p3p_classify.engine.multiplicity import _which_factor
from p3p_classify.errors import PrecisionError
from p3p_classify.exact.precision import precision_cap


class _SlowBalls:
    """A stand-in solution (x, y) = (1, 0) whose balls are only 2^-(prec/4) tight."""

    def balls(self, prec):
        r = arb(0, arb(2) ** (-prec // 4))
        return acb(1 + r), acb(r)


def test_which_factor_refines_without_a_cap_and_honours_a_set_one():
    # factors x - 1 (multiplicity 2) and x - 1 - 2^-100 overlap until about 400 bits: past the
    # old 2^16-bit cap's spirit (an error at a fixed depth); now only a caller's cap stops it
    sqf = [(fmpq_poly([-1, 1]), 2), (fmpq_poly([-1, 1]) - fmpq_poly([1]) / 2 ** 100, 1)]
    assert _which_factor(sqf, _SlowBalls(), 0) == 2
    with precision_cap(256), pytest.raises(PrecisionError, match="sheared resultant"):
        _which_factor(sqf, _SlowBalls(), 0)
