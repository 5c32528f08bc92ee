"""The certified fast path (engine.fast_path) reads its equations from the table's TS1."""
import dataclasses

import pytest
from flint import fmpq

from p3p_classify.engine import classify
from p3p_classify.engine.fast_path import MAIN_BRANCH, main_branch
from p3p_classify.engine.solve import solve_point
from p3p_classify.table.polynomials import compiled, point

GENERIC = point("1558/7029", "19506/10153", "7814/14157", "17555016908/15000696323", "777528675/15000696323")


def _with_ts1(monkeypatch, chain):
    row = dataclasses.replace(classify.TABLE_BY_NAME[MAIN_BRANCH], chain=chain)
    monkeypatch.setitem(classify.TABLE_BY_NAME, MAIN_BRANCH, row)
    return row


def test_reading_of_the_present_table():
    mb = main_branch()
    assert mb.row is classify.TABLE_BY_NAME["TS1"]
    assert mb.row.chain == ("R", "Y1")
    assert mb.quartic == ("a0", "a1", "a2", "a3", "a4") and mb.y_init == "b0"
    assert mb.y_equation == "L"          # equivalent to Y1 modulo R, 12 terms instead of 279


def test_fast_path_solutions_satisfy_ts1_as_the_table_states_it():
    res = solve_point(GENERIC)
    assert res.route == "fast path" and len(res.real_solutions) == 2
    f, g = (compiled(n) for n in classify.TABLE_BY_NAME["TS1"].chain)
    for pt in res.real_solutions:
        assert pt.is_zero(g.specialise_in_y(GENERIC))
        assert pt.is_zero([f.specialise_univariate(GENERIC)])


def test_fast_path_follows_a_changed_y_equation(monkeypatch):
    # a wrong y-equation on purpose: TS1 = {R, p y + q x - 2}.  A fast path with its own copy of the
    # main branch's y would still return the true solutions; this one must return y = (2 - q x) / p.
    _with_ts1(monkeypatch, ("R", "TS4y"))
    assert main_branch().y_equation == "TS4y" and main_branch().y_init == "p"
    res = solve_point(GENERIC)
    assert res.route == "fast path"
    p, q = GENERIC[0], GENERIC[1]
    for pt in res.real_solutions:
        assert pt.is_zero(compiled("TS4y").specialise_in_y(GENERIC))
        if pt.x.rational is not None:
            assert pt.y_rational() == (2 - q * pt.x.rational) / p
    assert not any(pt.is_zero(compiled("p2").specialise_in_y(GENERIC)) for pt in res.real_solutions)


def test_fast_path_takes_an_equivalent_y_equation_of_the_table(monkeypatch):
    _with_ts1(monkeypatch, ("R", "L"))
    assert main_branch().y_equation == "L" and main_branch().y_init is None     # its initial b (r x - p)
    res = solve_point(GENERIC)
    assert res.route == "fast path"
    assert [pt.digits(20) for pt in res.solutions] == [pt.digits(20) for pt in solve_point(GENERIC, fast_path=False).solutions]


@pytest.mark.filterwarnings("ignore:TABLE 1 BOUND EXCEEDED")     # the changed table is wrong on purpose
@pytest.mark.parametrize("chain", [("R8", "Y1"), ("cubic", "Y1"), ("R", "p2")])
def test_no_fast_path_for_a_main_branch_it_cannot_certify(monkeypatch, chain):
    # not Res_y(p1, p2) of degree 4, or a y-equation of degree 2: the exact route answers
    _with_ts1(monkeypatch, chain)
    assert main_branch() is None
    assert solve_point(GENERIC).route == "exact"


def test_exact_route_on_request_and_same_record():
    from p3p_classify.io.report import result_to_dict
    fast, exact = solve_point(GENERIC), solve_point(GENERIC, fast_path=False)
    assert (fast.route, exact.route) == ("fast path", "exact")
    assert result_to_dict(fast, 40) == result_to_dict(exact, 40)
    for a, b in zip(fast.solutions, exact.solutions):       # the same exact numbers (intervals may differ)
        assert a.x.equals(b.x) and a.y.equals(b.y) and a.x.poly == b.x.poly and a.y.poly == b.y.poly
    assert fmpq(20, 19) in [pt.x.rational for pt in exact.solutions]


def test_the_cheaper_y_equation_comes_from_the_engines_one_search(monkeypatch):
    # the fast path asks specialise.equivalent_y_equation (no search of its own): told "no cheaper
    # equation", it takes TS1's own Y1, with the same answers
    from p3p_classify.engine import fast_path
    from p3p_classify.io.report import result_to_dict
    reference = result_to_dict(solve_point(GENERIC), 30)
    asked = []

    def none_cheaper(f_name, g_name):
        asked.append((f_name, g_name))
    monkeypatch.setattr(fast_path, "equivalent_y_equation", none_cheaper)
    monkeypatch.setattr(fast_path, "_LAST", [None, None])
    mb = main_branch()
    assert asked == [("R", "Y1")]
    assert mb.y_equation == "Y1" and mb.y_init == "b0"
    res = solve_point(GENERIC)
    assert res.route == "fast path" and result_to_dict(res, 30) == reference
