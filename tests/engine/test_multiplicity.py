"""Multiplicities of the solutions: intersection multiplicity of ES, not of the resultant; next to a curve."""
import pytest
from flint import acb, arb, fmpq_poly

from p3p_classify.engine.solve import solve
from p3p_classify.engine.multiplicity import _which_factor
from p3p_classify.errors import PrecisionError
from p3p_classify.exact.precision import precision_cap


def test_issue_example_multiplicity_is_not_resultant_multiplicity():
    # p = r = 0, a = 1/3, b = 2/3, q = 1/2: Res_y has a double root x = 4, ES two simple solutions
    res = solve(0, "1/2", 0, "1/3", "2/3", verify=True)
    assert res.n_complex == 2
    assert [pt.multiplicity for pt in res.points] == [1, 1]
    assert all(pt.x.rational == 4 for pt in res.points)


def test_double_solution_has_multiplicity_two():
    # b = 0, x^2 - 2x + 1 = (x - 1)^2: every solution is a tangency
    res = solve(1, 2, 1, 3, 0, verify=True)
    assert sorted(pt.multiplicity for pt in res.points) == [2, 2]


def test_isolated_solution_next_to_a_curve_has_a_multiplicity():
    # p = q = r = -1, a = b = 1 (coplanar rays): the line x + y + 1 = 0 solves ES, and so does
    # the isolated physical point (1, 1); its multiplicity was left None (JSON null)
    from p3p_classify.io.report import result_to_dict
    res = solve(-1, -1, -1, 1, 1, verify=True)
    assert res.infinite and res.curves == ["x + y + 1"]
    d = result_to_dict(res)
    assert d["solutions"] == [{"x": "1", "y": "1", "multiplicity": 1}]
    assert [pt.multiplicity for pt in res.points] == [1]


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


def test_conic_jacobian_is_the_determinant_of_the_derivatives():
    # the closed form of det J for two conics against flint's derivatives of p1, p2 on every stratum
    import random

    from p3p_classify.engine.multiplicity import jacobian
    from p3p_classify.exact.bivariate import in_y
    from p3p_classify.research.strata import SAMPLERS
    from p3p_classify.table.polynomials import es_polynomials
    rng = random.Random(5)
    for sample in SAMPLERS.values():
        for _ in range(3):
            P1, P2 = es_polynomials(sample(rng))
            J = in_y(P1.derivative("x") * P2.derivative("y") - P1.derivative("y") * P2.derivative("x"))
            got = jacobian(in_y(P1), in_y(P2))
            assert got[:len(J)] == J and all(c == 0 for c in got[len(J):])


def test_multiplicities_from_the_unsheared_resultant_match_the_oracle():
    # double solutions (one singular point alone above its x) and points sharing their x (p = r = 0)
    import random

    from p3p_classify.research.strata import SAMPLERS
    from p3p_classify.verify.oracle import check_against_oracle
    from p3p_classify.engine.solve import solve_point
    rng = random.Random(11)
    seen = set()
    for name in ("double solution (det J = 0)", "p=r=0", "K=0", "b=0,a=1"):
        for _ in range(15):
            res = solve_point(SAMPLERS[name](rng), fast_path=False)
            check_against_oracle(res)
            seen.update(pt.multiplicity for pt in res.points)
    assert {1, 2} <= seen
