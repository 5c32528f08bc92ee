"""Solution-count maps: every cell is an exact solve; curves are marked, not counted."""
import os

import pytest
from flint import fmpq

from tests.conftest import run_cli

from p3p_classify.engine.classify import classify
from p3p_classify.table.polynomials import es_polynomials
from p3p_classify.verify.oracle import oracle_solutions
from p3p_classify.research.maps import count_map, grid
from p3p_classify.exact.rationals import InputError


def test_cells_are_exact_solves():
    # counts checked against the independent route (the map itself runs solve), components against classify
    m = count_map({"p": "1/2", "q": "3/5", "r": "-1/3"}, ("a", "1/4", 2, 4), ("b", "1/3", 2, 3), count="real")
    assert m.x_values == grid("1/4", 2, 4) and m.y_values[0] == fmpq(1, 3)
    p, q, r = fmpq(1, 2), fmpq(3, 5), fmpq(-1, 3)
    for j, b in enumerate(m.y_values):
        for i, a in enumerate(m.x_values):
            sols = oracle_solutions(*es_polynomials((p, q, r, a, b)))
            assert m.counts[j][i] == sum(x.is_real and y.is_real for x, y, _ in sols)
            assert m.components[j][i] == tuple(classify(p, q, r, a, b).components)


def test_curve_cells_hold_none():
    # p = -1, q = r = 1, a = b = 1: p1 and p2 share x - y - 1
    m = count_map({"p": -1, "q": 1, "r": 1}, ("a", [fmpq(1, 2), 1]), ("b", [1, 2]))
    assert m.counts[0][1] is None and m.infinite == [(1, 1)]
    assert ",1,1,," in m.to_csv().replace("\n", ",")


def test_double_solutions_counted():
    # det J = 0 at a rational point: the K = 0 example of docs/geometry.md has a double solution
    m = count_map({"p": "32/25", "q": "8/5", "r": "8/5"}, ("a", [2]), ("b", [1, 2]), count="multiple")
    assert m.counts[0][0] == 1


@pytest.mark.parametrize("kwargs, message", [
    (dict(base={"p": 0, "q": 0}, x_axis=("a", 0, 1, 3), y_axis=("b", 0, 1, 3)), "missing"),
    (dict(base={"p": 0, "q": 0, "r": 0}, x_axis=("a", 0, 1, 3), y_axis=("a", 0, 1, 3)), "different"),
    (dict(base={"p": 0, "q": 0, "r": 0}, x_axis=("z", 0, 1, 3), y_axis=("b", 0, 1, 3)), "unknown parameter"),
    (dict(base={"p": 0, "q": 0, "r": 0}, x_axis=("a", 0, 1, 1), y_axis=("b", 0, 1, 3)), "at least 2"),
    (dict(base={"p": 0, "q": 0, "r": 0}, x_axis=("a", 0, 1, 3), y_axis=("b", 0, 1, 3), count="many"), "count"),
])
def test_bad_map_requests(kwargs, message):
    with pytest.raises(InputError, match=message):
        count_map(**kwargs)


def test_map_command_writes_csv_and_png(tmp_path):
    pytest.importorskip("matplotlib", reason="the plot extra (matplotlib) is not installed")
    csv, png = tmp_path / "m.csv", tmp_path / "m.png"
    out = run_cli("map", "--fixed", "p=1/2,q=1/2,r=1/2", "--x", "a", "1/10", "3", "6", "--y", "b", "1/10", "3", "5",
                  "-o", csv, "--png", png, timeout=300, env={"MPLBACKEND": "Agg", **os.environ})
    assert out.returncode == 0, out.stderr
    assert csv.read_text().count("\n") == 31 and png.stat().st_size > 1000
    assert "map: 30 cells" in out.stderr


def test_a_curve_outside_the_physical_region_keeps_the_physical_count():
    # at p = q = r = -1, a = b = 1 the solutions are the line x + y + 1 = 0 (no point with x, y > 0)
    # and the isolated physical solution (1, 1): one physical solution, infinitely many real ones
    from p3p_classify import solve
    res = solve(-1, -1, -1, 1, 1)
    assert res.infinite and not any(c.physical for c in res.curves) and len(res.solutions) == 1
    m = count_map({"r": -1, "a": 1, "b": 1}, ("p", -2, 0, 3), ("q", -2, 0, 3))
    assert m.infinite == [(-1, -1)] and m.counts[1][1] == 1
    assert count_map({"r": -1, "a": 1, "b": 1}, ("p", -2, 0, 3), ("q", -2, 0, 3), "real").counts[1][1] is None
