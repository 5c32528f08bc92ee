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
