"""Border curves of a slice are complete (between two grid points with different counts a border curve
crosses the segment, decided exactly) and the partition's cells have constant counts."""
from __future__ import annotations

import pytest
from flint import fmpq

from p3p_classify.engine.solve import solve_point
from p3p_classify.errors import InputError
from p3p_classify.research.maps import count_map
from p3p_classify.research.slices import (_real_roots_between, _univariate, camera_slice, parameter_slice, partition,
                                          plot_borders)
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
    from p3p_classify.research.family_counts import rational_number
    from p3p_classify.exact.algebraic import arb_interval, compare_real
    for c in cells[::5]:
        xs, ys = (rational(v) for v in c["sample"])
        # the border roots in b at a = xs that bracket the sample: count at three other points between them
        roots = sorted((z for f, _ in s.borders if _univariate(f, 1, xs).degree() > 0
                        for z in _real_roots_between(_univariate(f, 1, xs), fmpq(1, 2), fmpq(1))),
                       key=lambda z: float(z))
        Ys = rational_number(ys)
        below = max([arb_interval(z.real_ball(200))[1] for z in roots if compare_real(z, Ys) < 0] + [fmpq(1, 2)])
        above = min([arb_interval(z.real_ball(200))[0] for z in roots if compare_real(z, Ys) > 0] + [fmpq(1)])
        for k in (1, 2, 3):
            y = below + (above - below) * fmpq(k, 4)
            res = solve_point((fmpq(1, 2), fmpq(1, 3), fmpq(1, 5), xs, y))
            assert len(res.solutions) == c["n_physical"], (str(xs), str(y))


# ---- numbers of every kind the library reads --------------------------------------------------------

TRIANGLE = [(1, 0, 0), ("-3/5", "4/5", 0), ("-3/5", "-4/5", 0)]


def test_camera_slice_reads_text_planes_and_text_coordinates():
    from fractions import Fraction
    by_text = camera_slice(TRIANGLE, "z=1/2")
    by_vectors = camera_slice([(1, 0, 0), (Fraction(-3, 5), "0.8", 0), ("-3/5", "-4/5", "0")],
                              (("0", 0, "1/2"), (1, 0, 0), (0, 1.0, 0)))
    assert [str(f) for f, _ in by_text.borders] == [str(f) for f, _ in by_vectors.borders]


@pytest.mark.parametrize("points, plane, match", [
    (TRIANGLE, ((0, 0, 1), (1, 0, 0)), "three 3-vectors"),
    (TRIANGLE, ((0, 0, 1), (1, 0, 0), (2, 0, 0)), "parallel"),
    ([(1, 0, 0), (0, "1/0", 0), (0, 0, 1)], "z=1", "zero denominator"),
])
def test_camera_slice_bad_values_are_input_errors(points, plane, match):
    with pytest.raises(InputError, match=match):
        camera_slice(points, plane)


def test_parameter_slice_names_missing_fixed_values():
    with pytest.raises(InputError, match="fixed values for r"):
        parameter_slice({"p": "1/2", "q": "1/3"}, "a", "b")


def test_plot_borders_reads_text_ranges():
    pytest.importorskip("matplotlib", reason="the plot extra (matplotlib) is not installed")
    from matplotlib.figure import Figure
    ax = Figure().subplots()
    plot_borders(parameter_slice(FIXED, "a", "b"), ax, ("1/4", "2"), (fmpq(1, 4), 2.0), resolution=60)
    assert ax.collections, "no border curve drawn in (1/4, 2)^2"
    with pytest.raises(InputError, match="not a number"):
        plot_borders(parameter_slice(FIXED, "a", "b"), ax, ("x", "2"), ("1/4", "2"))


def test_lower_cells_lie_on_their_curves_and_count_like_the_engine():
    """Each arc's sample point is exactly on the curves it names (its Y is a root of f(x_sample, Y)); where
    that Y is rational the number-field count agrees with the engine's at the same exact point; and the
    counts on some arc differ from both neighbouring open cells (the border is where the count changes)."""
    from flint import fmpq_poly

    from p3p_classify.research.slice_cells import lower_cells
    s = parameter_slice(FIXED, "a", "b")
    out = lower_cells(s, ("1/2", 1), ("1/2", 1), fibres=False)
    borders = {str(f): f for f, _ in s.borders}
    assert out["arcs"] and out["critical_x"]
    rational_seen = algebraic_seen = 0
    for arc in out["arcs"]:
        xs = rational(arc["x_sample"])
        m = fmpq_poly(arc["y_sample"]["polynomial"])
        lo, hi = (rational(v) for v in arc["y_sample"]["interval"])
        assert m.degree() >= 1 and fmpq(1, 2) < hi and lo < 1
        for name in arc["curves"]:
            assert _univariate(borders[name], 1, xs) % m == 0, arc
        if m.degree() == 1:
            rational_seen += 1
            y = -m[0] / m[1]
            res = solve_point(tuple({"p": rational("1/2"), "q": rational("1/3"), "r": rational("1/5"),
                                     "a": xs, "b": y}[k] for k in "pqrab"))
            if not res.infinite:
                assert (arc["n_physical"], arc["n_real"]) == (len(res.solutions), res.n_real), arc
        else:
            algebraic_seen += 1
    assert rational_seen and algebraic_seen
    # the discriminant curve crosses this rectangle: on its arc two solutions meet (multiplicity 2), so
    # fewer distinct real solutions than in the open cells beside it
    cells = partition(s, ("1/2", 1), ("1/2", 1))
    by_x = {}
    for c in cells:
        by_x.setdefault(c["x_sample"], []).append(c["n_real"])
    double = [arc for arc in out["arcs"] if 2 in (arc["multiplicities"] or ())]
    assert double and all(arc["n_real"] < max(by_x[arc["x_sample"]]) for arc in double)


def test_lower_cells_need_a_parameter_slice():
    from p3p_classify.research.slice_cells import lower_cells
    s = parameter_slice(FIXED, "a", "b")
    with pytest.raises(InputError):
        lower_cells(s, (1, "1/2"), ("1/2", 1))


def test_fibres_over_critical_values_are_exact():
    """Over each critical value: the 0-D cells name the curves through them -- where two curves meet, their
    resultant in Y vanishes at the critical X (checked exactly: its minimal polynomial divides it) -- and
    at a rational critical X the vertical segments' counts are the engine's at the same exact point."""
    from flint import fmpq_poly

    from p3p_classify.research.slice_cells import lower_cells
    from p3p_classify.research.slices import _in_x
    s = parameter_slice(FIXED, "a", "b")
    out = lower_cells(s, ("1/2", "3/5"), ("1/2", 1))
    borders = {str(f): f for f, _ in s.borders}
    assert out["fibres"] and len(out["fibres"]) == len(out["critical_x"])
    crossings = rational_segments = 0
    for fibre in out["fibres"]:
        m = fmpq_poly(fibre["x"]["polynomial"])
        assert fibre["points"] and len(fibre["segments"]) == len(fibre["points"]) + 1
        for pt in fibre["points"]:
            assert pt["curves"], pt
            lo, hi = (rational(v) for v in pt["y"]["interval"])
            assert fmpq(1, 2) < lo <= hi < 1
            for i, f in enumerate(pt["curves"]):
                for g in pt["curves"][i + 1:]:
                    crossings += 1
                    assert _in_x(borders[f].resultant(borders[g], "Y")) % m == 0
        ends = [pt["y"]["interval"] for pt in fibre["points"]]
        for seg, left, right in zip(fibre["segments"][1:-1], ends, ends[1:]):
            assert rational(left[1]) < rational(seg["y_sample"]) < rational(right[0])
        if m.degree() == 1:
            x = -m[0] / m[1]
            for seg in fibre["segments"]:
                rational_segments += 1
                res = solve_point((rational("1/2"), rational("1/3"), rational("1/5"), x, rational(seg["y_sample"])))
                if not res.infinite:
                    assert (seg["n_physical"], seg["n_real"]) == (len(res.solutions), res.n_real), seg
    assert crossings and rational_segments
