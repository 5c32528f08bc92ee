"""Solution points: printed digits of irrational coordinates."""
from flint import fmpq

from p3p_classify.engine.solve import solve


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
