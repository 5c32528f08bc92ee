"""Border curves of a slice are complete (between two grid points with different counts a border curve
crosses the segment, decided exactly) and the partition's cells have constant counts."""
from __future__ import annotations

from flint import fmpq

from p3p_classify.engine.solve import solve_point
from p3p_classify.research.maps import count_map
from p3p_classify.research.slices import _real_roots_between, _univariate, parameter_slice, partition
from tests.conftest import rational

FIXED = {"p": "1/2", "q": "1/3", "r": "1/5"}


def test_every_count_change_on_a_grid_crosses_a_border_curve():
    s = parameter_slice(FIXED, "a", "b")
    m = count_map(FIXED, ("a", "1/7", "13/7", 13), ("b", "1/9", "17/9", 13))
    for j, b in enumerate(m.y_values):
        for i in range(len(m.x_values) - 1):
            if m.counts[j][i] != m.counts[j][i + 1]:
                lo, hi = m.x_values[i], m.x_values[i + 1]
                crossed = any(_real_roots_between(_univariate(f, 0, b), lo, hi) for f, _ in s.borders
                              if _univariate(f, 0, b).degree() > 0)
                assert crossed, (str(lo), str(hi), str(b))


def test_partition_cells_have_constant_counts():
    s = parameter_slice(FIXED, "a", "b")
    cells = partition(s, ("1/2", 1), ("1/2", 1))
    assert cells
    from p3p_classify.research.families import _rational_number
    from p3p_classify.exact.algebraic import arb_interval, compare_real
    for c in cells[::5]:
        xs, ys = (rational(v) for v in c["sample"])
        # the border roots in b at a = xs that bracket the sample: count at three other points between them
        roots = sorted((z for f, _ in s.borders if _univariate(f, 1, xs).degree() > 0
                        for z in _real_roots_between(_univariate(f, 1, xs), fmpq(1, 2), fmpq(1))),
                       key=lambda z: float(z))
        Ys = _rational_number(ys)
        below = max([arb_interval(z.real_ball(200))[1] for z in roots if compare_real(z, Ys) < 0] + [fmpq(1, 2)])
        above = min([arb_interval(z.real_ball(200))[0] for z in roots if compare_real(z, Ys) > 0] + [fmpq(1)])
        for k in (1, 2, 3):
            y = below + (above - below) * fmpq(k, 4)
            res = solve_point((fmpq(1, 2), fmpq(1, 3), fmpq(1, 5), xs, y))
            assert len(res.solutions) == c["n_physical"], (str(xs), str(y))
