"""camera-map: every cell's count is the exact count at the exact camera position (compared with the
exact number-field route), the circumcircle and the danger cylinder are recognised exactly, bad input."""
from __future__ import annotations

import pytest
from flint import fmpq

from p3p_classify.errors import GeometryError, InputError
from p3p_classify.exact import linalg as la
from p3p_classify.research.camera_maps import _exact_count, camera_map
from tests.conftest import rational, run_cli

TRIANGLE = [(1, 0, 0), ("-3/5", "4/5", 0), ("-3/5", "-4/5", 0)]


def _exact(O):
    A, B, C = [tuple(rational(v) for v in P)
               for P in TRIANGLE]
    c2 = la.norm2(la.sub(B, A))
    a, b = la.norm2(la.sub(C, B)) / c2, la.norm2(la.sub(C, A)) / c2
    vA, vB, vC = la.sub(A, O), la.sub(B, O), la.sub(C, O)
    return _exact_count(a, b, la.norm2(vA), la.norm2(vB), la.norm2(vC), la.dot(vA, vB), la.dot(vB, vC),
                        la.dot(vA, vC))


@pytest.mark.parametrize("plane", ["z=1/2", "z=2", "0,0,1;1,0,1;0,1,1/2"])
def test_every_cell_agrees_with_the_exact_route(plane):
    m = camera_map(TRIANGLE, plane, (-2, 2), (-2, 2), 9)
    for u, v, O, n, status in m.rows:
        if status == "curve" or n is None:
            continue
        assert _exact(O)["n_physical"] == n, (u, v)


def test_circumcircle_and_danger_cylinder_recognised():
    # the unit circle is the circumcircle; (0, +-1), (+-1, 0) are on it; (1, 0, 0) is A itself
    flat = {(r[0], r[1]): r for r in camera_map(TRIANGLE, "z=0", (-1, 1), (-1, 1), 3).rows}
    assert flat[(fmpq(0), fmpq(1))][4] == "curve" and flat[(fmpq(0), fmpq(1))][3] is None
    assert flat[(fmpq(1), fmpq(0))][4] == "border"           # the camera on the world point A
    high = {(r[0], r[1]): r for r in camera_map(TRIANGLE, "z=1/2", (-1, 1), (-1, 1), 3).rows}
    cell = high[(fmpq(0), fmpq(1))]
    assert cell[4] == "border" and cell[3] == _exact(cell[2])["n_physical"]   # exact count on the cylinder
    assert high[(fmpq(0), fmpq(0))][4] == "certified"


def test_triangle_plane():
    m = camera_map(TRIANGLE, "triangle", (-1, 1), (-1, 1), 5)
    assert all(O[2] == 0 for _, _, O, _, _ in m.rows)


@pytest.mark.parametrize("args, error, words", [
    (([(0, 0, 0), (1, 1, 1), (2, 2, 2)], "z=1", (0, 1), (0, 1), 3), GeometryError, "collinear"),
    ((TRIANGLE, "0,0,1;1,0,0;2,0,0", (0, 1), (0, 1), 3), InputError, "parallel"),
    ((TRIANGLE, "z=1", (1, 1), (0, 1), 3), InputError, "no camera position"),
    ((TRIANGLE, "z=1", (0, 1), (0, 1), 100000), InputError, "cells"),
    ((TRIANGLE, "x+y", (0, 1), (0, 1), 3), InputError, "--plane"),
])
def test_bad_input(args, error, words):
    with pytest.raises(error, match=words):
        camera_map(*args)


def test_cli_csv(tmp_path):
    out = tmp_path / "m.csv"
    res = run_cli("camera-map", "--points", "1,0,0;-3/5,4/5,0;-3/5,-4/5,0", "--plane", "z=1", "--range",
                  "-1", "1", "-1", "1", "--n", "4", "-o", out, "--workers", "2")
    assert res.returncode == 0, res.stderr
    lines = out.read_text().splitlines()
    assert lines[0] == "u,v,X,Y,Z,n_physical,status" and len(lines) == 17
    assert all(line.split(",")[6] in ("certified", "border", "curve") for line in lines[1:])
    res = run_cli("camera-map", "--points", "1,0,0;-3/5,4/5,0;-3/5,-4/5,0", "--plane", "z=1", "--range",
                  "-1", "1", "-1", "1", "--n", "4", "-o", "/nonexistent/m.csv")
    assert res.returncode == 2 and "does not exist" in res.stderr


# ---- numbers of every kind; the caller's matplotlib backend ------------------------------------------

def test_camera_map_reads_numbers_of_every_kind_exactly():
    from decimal import Decimal
    from fractions import Fraction
    import numpy as np
    text = camera_map(TRIANGLE, "z=1", ("-2", "2"), ("-2", "2"), 4)
    mixed = camera_map([(1, 0, 0), (-0.6 + 0, Decimal("0.8"), 0), (Fraction(-3, 5), "-4/5", fmpq(0))],
                       ((0, 0, "1"), (1.0, 0, 0), (0, Fraction(1), 0)), (-2, 2.0), (Decimal(-2), "2"), np.int64(4))
    # -0.6 as a double is not -3/5: the second point moves, so only compare the grid and the statuses' kinds
    assert mixed.u_values == text.u_values and mixed.v_values == text.v_values
    exact = camera_map([(1, 0, 0), (Fraction(-3, 5), Decimal("0.8"), 0), ("-3/5", "-4/5", fmpq(0))],
                       ((0, 0, "1"), (1.0, 0, 0), (0, Fraction(1), 0)), (-2, 2.0), (Decimal(-2), "2"), 4)
    assert exact.rows == text.rows


@pytest.mark.parametrize("args, match", [
    ((TRIANGLE, "z=1", ("a", 1), (0, 1), 3), "not a number"),
    ((TRIANGLE, ((0, 0, 1), (1, 0, 0)), (0, 1), (0, 1), 3), "three 3-vectors"),
    ((TRIANGLE, "z=1", (0, 1), (0, 1), "3"), "must be an integer"),
    (([(1, 0, 0), (0, 1, 0)], "z=1", (0, 1), (0, 1), 3), "three world points"),
])
def test_camera_map_bad_values_are_input_errors(args, match):
    with pytest.raises(InputError, match=match):
        camera_map(*args)


def test_camera_map_plot_keeps_the_callers_backend():
    """A notebook's inline backend must survive CameraMap.plot: run under the svg backend and check it stays."""
    pytest.importorskip("matplotlib", reason="the plot extra (matplotlib) is not installed")
    import subprocess
    import sys
    code = ("import matplotlib; matplotlib.use('svg')\n"
            "from p3p_classify.research.camera_maps import camera_map\n"
            f"camera_map({TRIANGLE!r}, 'z=1', (-2, 2), (-2, 2), 3).plot()\n"
            "print(matplotlib.get_backend())\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "svg"


def test_camera_map_png_from_the_cli(tmp_path):
    pytest.importorskip("matplotlib", reason="the plot extra (matplotlib) is not installed")
    png = tmp_path / "m.png"
    r = run_cli("camera-map", "--points", "1,0,0;-3/5,4/5,0;-3/5,-4/5,0", "--plane", "z=1",
                "--range", "-2", "2", "-2", "2", "--n", "4", "--png", str(png), "-o", str(tmp_path / "m.csv"))
    assert r.returncode == 0, r.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# ---- a curve of solutions outside the physical region (issue 11, review item 1) -------------------------

def test_orthocentre_cell_keeps_its_exact_count():
    # (-1/5, 0, 0) is the orthocentre of TRIANGLE, in its plane and off the circumcircle: p1 and p2 share
    # 6 xi + 5 eta + 5 (no point with xi, eta > 0); the only physical solution is the true pose
    res = run_cli("camera-map", "--points", "1,0,0;-3/5,4/5,0;-3/5,-4/5,0", "--plane", "z=0", "--range",
                  "-1/5", "1/5", "0", "1", "--n", "2", "-o", "-")
    assert res.returncode == 0, res.stderr
    rows = res.stdout.splitlines()
    assert "-1/5,0,-1/5,0,0,1,border" in rows
    assert not any(r.endswith(",curve") for r in rows[1:])


def test_curve_status_only_where_a_curve_meets_the_physical_region():
    from p3p_classify.geometry.scenes import circumcircle
    from p3p_classify.research.camera_maps import count_cell, world_triangle
    from p3p_classify.research.structure import camera_structure
    pts = world_triangle(TRIANGLE)
    circle = circumcircle(*pts)
    for O in [(fmpq(-1, 5), fmpq(0), fmpq(0)), (fmpq(0), fmpq(1), fmpq(0)), (fmpq(3, 5), fmpq(4, 5), fmpq(0)),
              (fmpq(1, 3), fmpq(1, 7), fmpq(0))]:
        n, status = count_cell(pts, O, circle)
        s = camera_structure(pts, O)
        assert (status == "curve") == s["curve"] == any(c["physical"] for c in s["curves"])
        if status != "curve":
            assert n == s["n_physical"] is not None
    assert count_cell(pts, (fmpq(-1, 5), fmpq(0), fmpq(0)), circle) == (1, "border")
    assert count_cell(pts, (fmpq(0), fmpq(1), fmpq(0)), circle) == (None, "curve")     # on the circumcircle


def test_progress_counts_rows():
    res = run_cli("camera-map", "--points", "1,0,0;-3/5,4/5,0;-3/5,-4/5,0", "--plane", "z=1", "--range",
                  "-1", "1", "-1", "1", "--n", "3", "-o", "-", "--progress", "always")
    assert res.returncode == 0, res.stderr
    assert "3/3 rows" in res.stderr and "lines" not in res.stderr
