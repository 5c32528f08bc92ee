from fractions import Fraction

import pytest

from p3p_classify.numbers import InputError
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
