"""Families: the borders are complete (constant counts at several rationals of each interval, the
engine agrees at every rational critical value) and bad input gets specific errors."""
from __future__ import annotations

import json
import random
import re

import pytest
from flint import fmpq

from p3p_classify.engine.solve import solve_point
from p3p_classify.errors import GeometryError, InputError
from p3p_classify.research.families import family, simplest_between
from p3p_classify.research.numberfield import NumberField, count_solutions
from tests.conftest import run_cli


def _inner_rationals(fam, iv, k=3):
    """k distinct rationals inside the open interval (beside its sample)."""
    out = [iv.sample]
    lo = None if iv.lo is None else iv.lo.isolating_interval()[1]
    hi = None if iv.hi is None else iv.hi.isolating_interval()[0]
    for step in range(1, k):
        if lo is None and hi is None:
            out.append(fmpq(step * 7, 3))
        elif lo is None:
            out.append(hi - step * fmpq(5, 3))
        elif hi is None:
            out.append(lo + step * fmpq(5, 3))
        else:
            out.append(lo + (hi - lo) * fmpq(step, k + 1))
    return out


def _check_constant(fam, params):
    for iv in fam.intervals:
        for t in _inner_rationals(fam, iv):
            res = solve_point(tuple(f(t) for f in params))
            assert (len(res.solutions), res.n_real, res.n_complex) == (iv.n_physical, iv.n_real, iv.n_complex), \
                (str(t), iv.to_dict())
            assert list(res.components) == iv.components


FAMILIES = ["t,t,t,1,1", "t,1/2,1/3,1,1", "1/2,t,t,t,1/2", "t,1,t,1,(t^2+1)/2", "0,1/2,t,1/3,2/3"]


@pytest.mark.parametrize("text", FAMILIES)
def test_counts_constant_on_each_interval(text):
    from p3p_classify.research.families import parse_family
    fam = family(text, lo=-3, hi=3)
    assert fam.proven
    _check_constant(fam, parse_family(text))


@pytest.mark.parametrize("text", FAMILIES)
def test_critical_values_solved_exactly(text):
    from p3p_classify.research.families import parse_family
    params = parse_family(text)
    fam = family(text, lo=-3, hi=3)
    for c in fam.critical:
        if c.t.rational is not None and c.defined:
            res = solve_point(tuple(f(c.t.rational) for f in params))
            if res.infinite:
                # "curve" only for a curve with physical points; else the isolated physical count stays
                assert c.curve == any(k.physical for k in res.curves)
                assert c.n_physical == (None if c.curve else len(res.solutions))
                assert c.curves and c.n_real is None and c.n_complex is None
            else:
                assert (len(res.solutions), res.n_real, res.n_complex) == (c.n_physical, c.n_real, c.n_complex)
    # the intervals cover the range in increasing order, one critical value between neighbours
    assert len(fam.intervals) == len(fam.critical) + 1
    assert fam.intervals[0].lo.rational == -3 and fam.intervals[-1].hi.rational == 3


def test_fischler_bolles_four_solutions():
    fam = family("t,t,t,1,1", lo=1, hi=2)
    assert fam.count_at("5/4") == {"n_physical": 4, "n_real": 4, "n_complex": 4}


def test_irrational_critical_value_matches_a_rational_neighbourhood_of_the_number_field_route():
    # camera on the axis above an isosceles triangle: irrational critical values; their counts come
    # from Q(t0); a double solution there must show as fewer distinct solutions than on either side
    fam = family(points=[(1, 0, 0), ("-1/2", "3/4", 0), ("-1/2", "-3/4", 0)], camera="0,0,t", lo=0, hi=2)
    assert fam.proven and fam.critical
    for left, c, right in zip(fam.intervals, fam.critical, fam.intervals[1:]):
        assert c.t.rational is None or c.n_complex is not None
        if "discriminant of the eliminant (solutions meet or share a projection)" in c.reasons and c.n_complex is not None:
            assert c.n_complex <= max(left.n_complex, right.n_complex)


def test_number_field_route_agrees_with_engine_at_rationals():
    rng = random.Random(3)
    from p3p_classify.research.strata import SAMPLERS
    from p3p_classify.research.numberfield import TXY
    t, x, y = TXY.gens()
    for name, sample in SAMPLERS.items():
        for _ in range(4):
            p, q, r, a, b = P = sample(rng)
            res = solve_point(P)
            got = count_solutions(NumberField.rational(0), (1 - a) * y ** 2 - a * x ** 2 - p * y + a * r * x * y + 1,
                                  (1 - b) * x ** 2 - b * y ** 2 - q * x + b * r * x * y + 1, x * x + y * y - r * x * y)
            if res.infinite:
                assert got["curve"], name
                continue
            assert (got["n_complex"], got["n_real"], got["n_physical"]) == \
                (res.n_complex, res.n_real, len(res.solutions)), (name, P)
            assert got["multiplicities"] == sorted(pt.multiplicity for pt in res.points)


def test_simplest_between():
    assert simplest_between(fmpq(1, 3), fmpq(1, 2)) == fmpq(2, 5)
    assert simplest_between(fmpq(-7, 2), fmpq(-3, 1)) == fmpq(-10, 3) or \
        fmpq(-7, 2) < simplest_between(fmpq(-7, 2), fmpq(-3, 1)) < -3
    assert simplest_between(fmpq(-1), fmpq(1)) == 0


@pytest.mark.parametrize("kwargs, error, words", [
    ({"params": "1,1,1,1,1"}, InputError, "constant"),
    ({"params": "t,t,t,1"}, InputError, "expected 5"),
    ({"params": "t,t,t,1,s"}, InputError, "only numbers"),
    ({"params": "t,t,t,1,1/(t-t)"}, InputError, "zero"),
    ({"params": "t,t,t,1,1", "lo": 2, "hi": 1}, InputError, "LO < HI"),
    ({"points": [(0, 0, 0), (1, 1, 1), (2, 2, 2)], "camera": "t,0,1"}, GeometryError, "collinear"),
    ({"points": [(0, 0, 0), (1, 0, 0), (0, 1, 0)], "camera": "1,2,3"}, InputError, "does not move"),
])
def test_bad_input(kwargs, error, words):
    with pytest.raises(error, match=words):
        family(**kwargs)


def test_cli_json_shape():
    out = run_cli("family", "--params", "t,t,t,1,1", "--range", "1", "2", "--json")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert set(d) >= {"critical", "intervals"}
    assert d["intervals"][0]["lo"] == "1" and d["intervals"][-1]["hi"] == "2"
    assert {"t", "polynomial", "interval", "n_physical", "n_real", "components"} <= set(
        family("t,t,t,1,1").to_dict()["critical"][0])


def test_cli_errors_are_one_line():
    out = run_cli("family", "--params", "1,1,1,1,1")
    assert out.returncode == 2 and out.stderr.startswith("error:") and "Traceback" not in out.stderr
    out = run_cli("family", "--params", "t,t,t,1,1", "--png", "/nonexistent/dir/x.png")
    assert out.returncode == 2 and "does not exist" in out.stderr


CAMERA_PATHS = [("t,0,1", 0, 2), ("0,0,t", "1/10", 3), ("t,t/2,1/2", -2, 2)]


@pytest.mark.parametrize("path, lo, hi", CAMERA_PATHS)
def test_camera_family_constant_on_each_interval(path, lo, hi):
    # the physical count at three rationals of each interval, by the camera map's certified quartic
    # route (independent of the number-field route that the family uses), and the components
    from p3p_classify.geometry.scenes import circumcircle
    from p3p_classify.research.camera_maps import count_cell
    from p3p_classify.research.families import parse_family
    from p3p_classify.research.family_systems import camera_components, camera_system
    points = [(fmpq(1), fmpq(0), fmpq(0)), (fmpq(-3, 5), fmpq(4, 5), fmpq(0)), (fmpq(-3, 5), fmpq(-4, 5), fmpq(0))]
    fam = family(points=points, camera=path, lo=lo, hi=hi)
    assert fam.proven
    curve = parse_family(path, 3, "XYZ")
    system = camera_system(points, curve)
    for iv in fam.intervals:
        for t in _inner_rationals(fam, iv):
            O = tuple(c(t) for c in curve)
            n, status = count_cell(points, O, circumcircle(*points))
            if status == "certified":
                assert n == iv.n_physical, (path, str(t))
            assert camera_components(system, t) == iv.components, (path, str(t))


@pytest.mark.parametrize("text", FAMILIES + ["1/t,1,1,1,1", "(t-1)/(t+1),1/2,t,1,1"])
def test_counts_at_component_only_critical_values_match_the_neighbours(text):
    # where only a condition of the table vanishes, no count border does, so the counts are locally
    # constant there: the number-field route at an (often irrational) t0 must give the neighbours' counts
    fam = family(text, lo=-3, hi=3)
    checked = 0
    for left, c, right in zip(fam.intervals, fam.critical, fam.intervals[1:]):
        if c.defined and all(r.startswith("condition ") for r in c.reasons):
            for side in (left, right):
                assert (c.n_physical, c.n_real, c.n_complex) == (side.n_physical, side.n_real, side.n_complex), \
                    (text, c.t.digits(10))
            checked += 1
    assert checked or not fam.critical


@pytest.mark.parametrize("text", ["1/t,1,1,1,1", "(t-1)/(t+1),1/2,t,1,1", "t,t,t,1/(t-2),1", "t,1/2,1/3,1/t,1/t"])
def test_family_system_counts_agree_with_the_engine(text):
    # the family's own system (denominators cleared, some negative) counted by the number-field route
    # at rational t, against the engine at the same parameters
    from p3p_classify.research.families import parse_family
    from p3p_classify.research.family_systems import parameter_system
    fns = parse_family(text)
    system = parameter_system(fns)
    for t in (fmpq(-7, 2), fmpq(-3, 2), fmpq(-1, 3), fmpq(1, 3), fmpq(5, 4), fmpq(5, 2)):
        point = tuple(f(t) for f in fns)
        if any(v is None for v in point):
            continue
        res = solve_point(point)
        got = count_solutions(NumberField.rational(t), system.P1, system.P2, system.V)
        if res.infinite:
            assert got["curve"]
            continue
        assert (got["n_physical"], got["n_real"], got["n_complex"]) == \
            (len(res.solutions), res.n_real, res.n_complex), (text, str(t))


# ---- numbers of every kind the library reads; the caller's matplotlib backend ----------------------

def test_family_reads_numbers_of_every_kind_exactly():
    from decimal import Decimal
    from fractions import Fraction
    by_text = family("t,1/2,1/2,1,1")
    by_numbers = family(["t", Fraction(1, 2), Decimal("0.5"), fmpq(1), 1.0])
    assert by_numbers.to_dict() == by_text.to_dict()
    cam = family(points=[(1, 0, 0), ("-3/5", "4/5", 0), (Fraction(-3, 5), Decimal("-0.8"), 0.0)],
                 camera=["t", 0, fmpq(1)])
    assert cam.to_dict() == family(points=[(1, 0, 0), ("-3/5", "4/5", 0), ("-3/5", "-4/5", 0)],
                                   camera="t,0,1").to_dict()


def test_family_float_is_its_binary_value():
    fam = family(["t", 0.1, "1/2", 1, 1])
    assert "3602879701896397/36028797018963968" in fam.description   # 0.1 as a double, not 1/10


@pytest.mark.parametrize("kwargs, match", [
    ({"params": ["t", 1]}, "expected 5 expressions"),
    ({"params": ["t", 1, 1, 1, float("nan")]}, "not a finite number"),
    ({"params": ["t", 1, 1, True, 1]}, "boolean"),
    ({"points": [(1, 0, 0), (0, "x", 0), (0, 0, 1)], "camera": "t,0,1"}, "not a number"),
    ({"points": [(1, 0, 0), (0, 1, 0)], "camera": "t,0,1"}, "three world points"),
    ({"points": [(1, 0, 0), (0, 1, 0), (0, 0, 1)], "camera": ["t", 0]}, "expected 3 expressions"),
])
def test_family_bad_values_are_input_errors(kwargs, match):
    with pytest.raises(InputError, match=match):
        family(**kwargs)


def test_plot_family_keeps_the_callers_backend():
    """A notebook's inline backend must survive plot_family: run under the svg backend and check it stays."""
    pytest.importorskip("matplotlib", reason="the plot extra (matplotlib) is not installed")
    import subprocess
    import sys
    code = ("import matplotlib; matplotlib.use('svg')\n"
            "from p3p_classify.research.families import family, plot_family\n"
            "plot_family(family('t,1/2,1/2,1,1'))\n"
            "print(matplotlib.get_backend())\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "svg"


def test_family_png_from_the_cli(tmp_path):
    pytest.importorskip("matplotlib", reason="the plot extra (matplotlib) is not installed")
    png = tmp_path / "f.png"
    r = run_cli("family", "--params", "t,1/2,1/2,1,1", "--png", str(png))
    assert r.returncode == 0, r.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_equilateral_axis_is_t_in_minus_1_to_2():
    """The family (t, t, t, 1, 1) is the camera on the axis of an equilateral triangle, and the axis is
    t in (-1, 2): A, B, C = e1, e2, e3 (side sqrt 2), the camera at (s, s, s); s = 1/3 is the centre."""
    from p3p_classify.exact import linalg as la
    from p3p_classify.research.structure import camera_structure
    A, B, C = [tuple(fmpq(int(i == j)) for j in range(3)) for i in range(3)]

    def t_at(s):            # 2 cos(angle AOB) = 2 (OA . OB) / |OA|^2, rational since |OA| = |OB|
        O = (s, s, s)
        u, v = la.sub(A, O), la.sub(B, O)
        return 2 * la.dot(u, v) / la.dot(u, u)

    assert t_at(fmpq(1, 3)) == -1                       # the centre, in the plane: rays 120 degrees apart
    assert t_at(fmpq(1)) == 1 and la.norm2(la.sub(A, (1, 1, 1))) == la.norm2(la.sub(A, B))  # regular tetrahedron
    heights = [fmpq(1, 3) + fmpq(k, 7) for k in (1, 2, 3, 5, 9, 20, 100)]
    ts = [t_at(s) for s in heights]
    assert ts == sorted(ts) and -1 < ts[0] and ts[-1] < 2     # increasing from -1 towards 2 along the axis
    assert t_at(fmpq(10 ** 6)) > 2 - fmpq(1, 10 ** 11)
    fam = family("t,t,t,1,1", lo=-1, hi=2)
    for s, t in zip(heights, ts):                       # the camera route counts what the family says at t
        here = camera_structure([A, B, C], (s, s, s))
        assert fam.count_at(t)["n_physical"] == here["n_physical"], s
    assert {fam.count_at(t)["n_physical"] for t in ts} == {1, 4}     # both sides of the tetrahedron are seen


# ---- issue 11's review: curves outside the physical region, t^-1, --points with --params, progress ------

def test_parameter_family_curve_outside_the_physical_region_keeps_its_count():
    # at t = -1, (p, q, r, a, b) = (-1, -1, -1, 1, 1): a curve x + y + 1 = 0 with no physical point, and
    # one isolated physical solution (1, 1) -- what `solve -1 -1 -1 1 1` says
    fam = family("t,t,t,1,1", lo=-2, hi=0)
    c = next(c for c in fam.critical if c.t.rational == -1)
    assert (c.curve, c.n_physical, c.n_real, c.n_complex) == (False, 1, None, None)
    assert c.curves == [{"equation": "x + y + 1", "physical": False}]
    res = solve_point(tuple(fmpq(v) for v in (-1, -1, -1, 1, 1)))
    assert c.n_physical == len(res.solutions) and not any(k.physical for k in res.curves)
    out = run_cli("family", "--params", "t,t,t,1,1", "--range", "-2", "0")
    assert "t = -1  1 physical; curve of solutions x + y + 1 = 0 outside the physical region" in out.stdout
    d = json.loads(run_cli("family", "--params", "t,t,t,1,1", "--range", "-2", "0", "--json").stdout)
    crit = next(c for c in d["critical"] if c["t"] == "-1")
    assert crit["n_physical"] == 1 and crit["curve"] is False and crit["curves"][0]["physical"] is False


def test_camera_family_through_the_orthocentre():
    fam = family(points=[(1, 0, 0), ("-3/5", "4/5", 0), ("-3/5", "-4/5", 0)], camera="t,0,0", lo=-1, hi=1)
    c = next(c for c in fam.critical if c.t.rational == fmpq(-1, 5))
    assert (c.curve, c.n_physical) == (False, 1) and c.curves[0]["physical"] is False


def test_negative_exponents_are_read():
    a, b = family("t,t,t,1,t^-1", lo="1/2", hi=2), family("t,t,t,1,1/t", lo="1/2", hi=2)
    assert a.to_dict() == b.to_dict()
    out = run_cli("family", "--params", "t,t,t,1,t^-1", "--range", "1/2", "2")
    assert out.returncode == 0, out.stderr


@pytest.mark.parametrize("text, words", [("t^(1/2)", "an exponent must be an integer constant"),
                                         ("t^t", "an exponent must be an integer constant"),
                                         ("t^41", "exponent 41 is too large"),
                                         ("t^-41", "exponent -41 is too large")])
def test_refused_exponents_say_why(text, words):
    with pytest.raises(InputError, match=re.escape(words)):
        family(f"t,t,t,1,{text}")


def test_points_with_params_is_a_usage_error():
    out = run_cli("family", "--params", "t,t,t,1,1", "--points", "1,0,0;0,1,0;0,0,1")
    assert out.returncode == 2 and out.stderr.startswith("error: --points goes with --camera"), out.stderr
    with pytest.raises(InputError, match="points go with a camera path"):
        family("t,t,t,1,1", points=[(1, 0, 0), (0, 1, 0), (0, 0, 1)])


def test_progress_counts_values_of_t():
    out = run_cli("family", "--params", "t,t,t,1,1", "--range", "1", "2", "--progress", "always")
    assert out.returncode == 0, out.stderr
    assert re.search(r"\] (\d+)/\1 values of t", out.stderr) and "lines" not in out.stderr
