"""Multiplicity structure against the published statements, on exact scenes: multiplicity >= 2
exactly on the danger cylinder, a curve on the circumcircle, 3 on special generatrices."""
from __future__ import annotations

import pytest

from p3p_classify.errors import GeometryError
from p3p_classify.research.families import family
from p3p_classify.research.structure import camera_structure, point_structure

# a triangle inscribed in the unit circle (rational points), so the danger cylinder is x^2 + y^2 = 1
TRIANGLE = [(1, 0, 0), ("-3/5", "4/5", 0), ("-3/5", "-4/5", 0)]
ON = [("3/5", "4/5", 2), ("0", "1", "1/3"), ("-4/5", "3/5", 7), ("5/13", "-12/13", "1/2")]
OFF = [("1/2", "1/3", 1), ("0", "0", 1), ("2", "1", "1/2"), ("1/5", "0", 3)]


@pytest.mark.parametrize("camera", ON)
def test_on_the_danger_cylinder_the_true_solution_is_multiple(camera):
    s = camera_structure(TRIANGLE, camera)
    assert s["on_danger_cylinder"] and not s["on_circumcircle"]
    assert s["true_multiplicity"] >= 2 and max(s["multiplicities"]) >= 2


@pytest.mark.parametrize("camera", OFF)
def test_off_the_danger_cylinder_the_true_solution_is_simple(camera):
    s = camera_structure(TRIANGLE, camera)
    assert not s["on_danger_cylinder"] and s["true_multiplicity"] == 1


@pytest.mark.parametrize("camera", [("0", "1", "0"), ("3/5", "4/5", "0")])
def test_on_the_circumcircle_a_curve(camera):
    s = camera_structure(TRIANGLE, camera)
    assert s["on_circumcircle"] and s["curve"]


def test_triple_solution_on_a_special_generatrix():
    # camera on the circle x^2 + y^2 = 1 at height 1/2: along it the true solution stays double,
    # and becomes triple exactly at the critical values t = +-1/sqrt(3) (the generatrix at 60 degrees)
    fam = family(points=TRIANGLE, camera="(1-t^2)/(1+t^2),2*t/(1+t^2),1/2", lo=0, hi="3/4")
    triples = [c for c in fam.critical if c.multiplicities and max(c.multiplicities) == 3]
    assert [list(c.t.poly.coeffs()) for c in triples] == [[-1, 0, 3]]
    for iv in fam.intervals:
        assert iv.n_complex == 3            # on the cylinder: one double solution throughout


def test_parameter_point_structure():
    s = point_structure(("5/4", "5/4", "5/4", 1, 1))   # Fischler-Bolles: four simple positive solutions
    assert s["n_physical"] == 4 and [d["multiplicity"] for d in s["solutions"]] == [1, 1, 1, 1]


def test_bad_scene():
    with pytest.raises(GeometryError, match="coincides"):
        camera_structure(TRIANGLE, (1, 0, 0))
    with pytest.raises(GeometryError, match="collinear"):
        camera_structure([(0, 0, 0), (1, 0, 0), (2, 0, 0)], (0, 0, 1))


def test_structure_reads_numbers_of_every_kind():
    from decimal import Decimal
    from fractions import Fraction

    from flint import fmpq
    assert point_structure((Fraction(1, 2), "0.5", Decimal("0.5"), fmpq(1), 1.0)) == point_structure((
        "1/2", "1/2", "1/2", 1, 1))
    assert camera_structure(TRIANGLE, (0.5, Fraction(1, 3), Decimal(1))) == camera_structure(TRIANGLE, ("1/2", "1/3", "1"))
    assert camera_structure(TRIANGLE, (Decimal("0.6"), Fraction(4, 5), "2"))["on_danger_cylinder"] is True


@pytest.mark.parametrize("call, match", [
    (lambda: point_structure(("1/2", "x", 1, 1, 1)), "not a number"),
    (lambda: point_structure((1, 1, 1, 1)), "expected 5 values"),
    (lambda: camera_structure(TRIANGLE, (0, "zz", 1)), "not a number"),
    (lambda: camera_structure(TRIANGLE, 5), "is a point"),
    (lambda: camera_structure(TRIANGLE[:2], (0, 0, 1)), "three world points"),
])
def test_structure_bad_values_are_input_errors(call, match):
    from p3p_classify.errors import InputError
    with pytest.raises(InputError, match=match):
        call()


def test_point_structure_curves_have_the_engine_record_shape():
    from p3p_classify import solve
    from p3p_classify.io.report import result_to_dict
    s = point_structure(("6/5", "8/5", 0, "16/25", "9/25"))       # a 3-4-5 triangle seen from its own plane
    assert s["curves"] == [{"equation": "4*x + 3*y - 5", "physical": True}]
    assert s["curves"] == result_to_dict(solve("6/5", "8/5", 0, "16/25", "9/25"))["curves"]


# ---- curves outside the physical region (issue 11, review item 1) ---------------------------------------

def test_orthocentre_is_a_curve_outside_the_physical_region():
    # (-1/5, 0, 0), the orthocentre, in the plane and off the circumcircle: p1, p2 share 6 xi + 5 eta + 5,
    # which needs xi, eta < 0; the only physical solution is the true pose (1, 1), simple
    s = camera_structure(TRIANGLE, ("-1/5", 0, 0))
    assert not s["on_circumcircle"] and not s["on_danger_cylinder"] and s["coplanar_rays"]
    assert s["curve"] is False and s["n_physical"] == 1 and s["true_multiplicity"] == 1
    assert s["curves"] == [{"equation": "6*xi + 5*eta + 5", "physical": False}]
    assert s["n_real"] is None and s["n_complex"] is None        # the line's real points are infinitely many


def test_on_the_circumcircle_the_true_pose_is_on_the_curve():
    s = camera_structure(TRIANGLE, ("3/5", "4/5", 0))
    assert s["curve"] and s["n_physical"] is None and s["true_multiplicity"] is None
    assert [c["physical"] for c in s["curves"]] == [True]


def test_point_structure_curve_rule():
    s = point_structure((-1, -1, -1, 1, 1))
    assert (s["curve"], s["n_physical"], s["n_real"], s["n_complex"]) == (False, 1, None, None)
    assert s["curves"] == [{"equation": "x + y + 1", "physical": False}]


# ---- the structure command --------------------------------------------------------------------------

POINTS = "1,0,0;-3/5,4/5,0;-3/5,-4/5,0"


def test_cli_structure_of_a_scene():
    from tests.conftest import run_cli
    out = run_cli("structure", "--points", POINTS, "--camera", "3/5,4/5,2")
    assert out.returncode == 0, out.stderr
    lines = {line.split()[0]: line for line in out.stdout.splitlines()}
    assert lines["danger"].startswith("danger cylinder yes")
    assert lines["circumcircle"].startswith("circumcircle    no")
    assert lines["generatrix"].startswith("generatrix      no")
    assert "multiplicity 2 (double)" in lines["true"]
    assert "3 physical, 3 real, 3 complex" in lines["solutions"]
    out = run_cli("structure", "--points", POINTS, "--camera", "-1/5,0,0", "--json")
    assert out.returncode == 0, out.stderr
    import json
    assert json.loads(out.stdout) == json.loads(json.dumps(camera_structure(TRIANGLE, ("-1/5", 0, 0))))
    out = run_cli("structure", "--points", POINTS, "--camera", "-1/5,0,0")
    assert "1 physical; curve of solutions 6*xi + 5*eta + 5 = 0 outside the physical region" in out.stdout
    out = run_cli("structure", "--points", POINTS, "--camera", "0,1,0")
    assert "circumcircle    yes" in out.stdout and "on the curve of solutions" in out.stdout


def test_cli_structure_of_a_parameter_point():
    from tests.conftest import run_cli
    out = run_cli("structure", "--params", "5/4,5/4,5/4,1,1")
    assert out.returncode == 0, out.stderr
    assert out.stdout.count("multiplicity 1 (simple)") == 4 and "4 physical, 4 real, 4 complex" in out.stdout
    # a double physical solution (the golden set's "double" point): its camera is on the danger cylinder
    out = run_cli("structure", "--params", "-20/7,-54754/188603,6/5,1363/2471,105246440/66576859", "--json")
    import json
    d = json.loads(out.stdout)
    assert d == json.loads(json.dumps(point_structure(("-20/7", "-54754/188603", "6/5", "1363/2471",
                                                       "105246440/66576859"))))
    doubles = [s for s in d["solutions"] if s["multiplicity"] == 2]
    assert len(doubles) == 1
    out = run_cli("structure", "--params", "-20/7,-54754/188603,6/5,1363/2471,105246440/66576859")
    assert out.stdout.count("multiplicity 2 (double): the scene with this pose has its camera on the danger "
                            "cylinder") == len(doubles)


@pytest.mark.parametrize("args, words", [
    (("--params", "1,1,1,1,1", "--points", POINTS), "--points goes with --camera"),
    (("--camera", "0,0,1"), "--camera needs --points"),
    (("--camera", "1,0,0", "--points", POINTS), "coincides with a world point"),
    (("--camera", "0,1", "--points", POINTS), "three coordinates"),
    (("--params", "1,1,x,1,1"), "not a number"),
])
def test_cli_structure_errors(args, words):
    from tests.conftest import run_cli
    out = run_cli("structure", *args)
    assert out.returncode == 2 and out.stderr.startswith("error:") and words in out.stderr, out.stderr
