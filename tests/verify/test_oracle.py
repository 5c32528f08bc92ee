"""The independent route: solutions with multiplicities, and the engine checked against it."""
from __future__ import annotations

import pytest
from flint import fmpq, fmpq_mpoly_ctx

from p3p_classify.errors import InternalError
from p3p_classify.verify.oracle import OracleMismatch, check_against_oracle, oracle_solutions

_XY = fmpq_mpoly_ctx.get(("x", "y"), "lex")


def test_two_circles_meet_in_two_points_and_a_tangency_counts_twice():
    x, y = _XY.gens()
    sols = oracle_solutions(x * x + y * y - 1, (x - 1) ** 2 + y * y - 1)     # (1/2, +-sqrt(3)/2)
    assert len(sols) == 2 and all(m == 1 for _, _, m in sols)
    assert all(u.rational == fmpq(1, 2) and v.poly.degree() == 2 for u, v, _ in sols)
    tangent = oracle_solutions(x * x + y * y - 1, (x - 2) ** 2 + y * y - 1)  # touch at (1, 0)
    assert [(u.rational, v.rational, m) for u, v, m in tangent] == [(1, 0, 2)]
    assert oracle_solutions(x * y - x, x * y - x + 0 * y) is None            # a common curve


def test_the_engine_is_checked_and_a_mismatch_is_an_internal_error():
    from p3p_classify.engine.solve import solve
    res = solve("1558/7029", "19506/10153", "7814/14157", "17555016908/15000696323", "777528675/15000696323")
    check_against_oracle(res)
    res.points = res.points[:-1]
    with pytest.raises(OracleMismatch) as info:
        check_against_oracle(res)
    assert isinstance(info.value, InternalError) and "oracle solutions" in str(info.value)
