"""Classification of a parameter point: components and triangular sets; the Table 1 bound."""
import pytest

from p3p_classify.engine.solve import solve


def test_k_zero_reports_two_components():
    res = solve(1, 1, 1, 1, 1, verify=True)
    assert res.components == [10] and res.triangular_sets == ["TS10", "TS11"]
    assert res.n_complex == 3


def test_table1_bound_exceeded_is_loud(monkeypatch):
    import dataclasses
    from p3p_classify.engine import classify
    monkeypatch.setitem(classify.TABLE_BY_NAME, "TS1", dataclasses.replace(classify.TABLE_BY_NAME["TS1"], bound=3))
    with pytest.warns(RuntimeWarning, match="TABLE 1 BOUND EXCEEDED"):
        res = solve("-1/3", "2/5", "-1/7", "6/5", "3/4")
    assert res.table1[0]["exceeded"] and any("EXCEEDED" in w for w in res.warnings)
