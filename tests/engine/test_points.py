"""Solution points: printed digits of irrational coordinates; y = h(x) digits through the shared precision policy."""
from decimal import Decimal, getcontext

import pytest
from flint import fmpq, fmpq_poly

from p3p_classify.engine.solve import solve
from p3p_classify.engine.points import Point, _lin_digits
from p3p_classify.errors import PrecisionError
from p3p_classify.exact.algebraic import roots_of
from p3p_classify.exact.precision import precision_cap


def test_irrational_digits_are_padded_to_the_requested_significant_digits():
    # y = 9.25 + O(1e-58) is irrational; its 144-bit ball has the midpoint 9.25 exactly, which
    # was printed as "9.25" (reads as the exact rational)
    params = (fmpq(-21, 2), fmpq(-2), fmpq(19, 3), fmpq(2939, 1369),
              fmpq(16 * 10 ** 60 + 1369, 1369 * 10 ** 60))
    res = solve(*params)
    pt = res.solutions[0]
    assert pt.y_rational() is None
    assert pt.digits(30)[1] == "9.25000000000000000000000000000"
    assert res.solutions[0].digits(5)[1] == "9.2500"


def _sqrt2_point(y_of_x):
    phi = fmpq_poly([-2, 0, 1])
    x = roots_of(phi)[1]                      # +sqrt(2)
    return Point(x, phi, y_of_x=y_of_x)


def test_y_of_x_digits_refine_without_a_cap():
    # y = x^3 - 3x = -sqrt(2) at x = sqrt(2): 300 digits (the old loop gave up at 2^14 bits)
    getcontext().prec = 320
    want = -Decimal(2).sqrt()
    _, ys = _sqrt2_point(fmpq_poly([0, -3, 0, 1]) % fmpq_poly([-2, 0, 1])).digits(300)
    assert abs(Decimal(ys) - want) < Decimal(10) ** -298


def test_y_of_x_digits_honour_a_set_cap():
    pt = _sqrt2_point(fmpq_poly([0, -1]))
    with precision_cap(200), pytest.raises(PrecisionError, match="digits of a solution"):
        _lin_digits(pt, 100)           # y alone (x's own digits raise first in pt.digits)


def test_curves_survive_pickling_for_worker_processes():
    # worker processes and dask pickle results; flint's mpoly objects do not pickle themselves
    import pickle

    from p3p_classify import solve
    res = solve(-1, 1, 1, 1, 1)
    back = pickle.loads(pickle.dumps(res.curves))
    assert back == res.curves and [c.physical for c in back] == [c.physical for c in res.curves]
    assert [c.polynomial for c in back] == [c.polynomial for c in res.curves]
