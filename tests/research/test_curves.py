"""Curves of solutions in the research tools (research/curves.py): "curve" only when a curve meets the
physical region, else the isolated physical count.  Checked against the engine's exact curve
analysis (a separate piece of code, engine/physical.py) at rational parameters, and over real number
fields Q(t0) on camera paths whose critical value t0 is irrational."""
from __future__ import annotations

import random

import pytest
from flint import fmpq

from p3p_classify.engine.solve import solve_point
from p3p_classify.research.curves import engine_counts, solution_counts
from p3p_classify.research.families import family
from p3p_classify.research.numberfield import TXY, NumberField

TRIANGLE = [(1, 0, 0), ("-3/5", "4/5", 0), ("-3/5", "-4/5", 0)]


def _orthocentre_params(BC, AC, AB):
    """(p, q, r, a, b) of the camera at the orthocentre H of an integer-sided triangle, in its plane:
    angle BHC = 180 - A, so p = -2 cos A (rational by the law of cosines), and so on."""
    cA = fmpq(AC * AC + AB * AB - BC * BC, 2 * AC * AB)
    cB = fmpq(BC * BC + AB * AB - AC * AC, 2 * BC * AB)
    cC = fmpq(BC * BC + AC * AC - AB * AB, 2 * BC * AC)
    return (-2 * cA, -2 * cB, -2 * cC, fmpq(BC * BC, AB * AB), fmpq(AC * AC, AB * AB))


def _scene_params(kind, seed):
    from p3p_classify.geometry.generator import generate
    from p3p_classify.geometry.scenes import scene
    rec = generate(kind, random.Random(seed))
    return tuple(scene(rec["world"], rec["bearings"]).params)


POINTS = ([_orthocentre_params(*s) for s in [(4, 5, 6), (5, 5, 6), (7, 8, 9), (2, 3, 4), (3, 5, 7), (1, 1, 1)]]
          + [(fmpq(-1), fmpq(-1), fmpq(-1), fmpq(1), fmpq(1))]
          + [_scene_params(k, s) for k in ("circumcircle", "coplanar rays,K=0") for s in (1, 2, 3)])


@pytest.mark.parametrize("params", POINTS, ids=lambda P: ",".join(str(v) for v in P))
def test_number_field_curve_rule_agrees_with_the_engine(params):
    p, q, r, a, b = params
    t, x, y = TXY.gens()
    got = solution_counts(NumberField.rational(0), (1 - a) * y ** 2 - a * x ** 2 - p * y + a * r * x * y + 1,
                          (1 - b) * x ** 2 - b * y ** 2 - q * x + b * r * x * y + 1, x * x + y * y - r * x * y)
    res = solve_point(params)
    assert res.infinite and got["curves"]
    assert [c["physical"] for c in got["curves"]] == [c.physical for c in res.curves]
    assert got["curve"] == any(c.physical for c in res.curves)
    assert got["n_physical"] == (None if got["curve"] else len(res.solutions))
    assert got["multiplicities"] == sorted(pt.multiplicity for pt in res.points)
    assert got["n_real"] is None and got["n_complex"] is None
    assert got == {**engine_counts(res), "curves": got["curves"]}


def test_orthocentre_curves_lie_outside_the_physical_region():
    # the camera at the orthocentre of an acute triangle: the curve BC x + AC y + AB = 0 has no
    # physical point, and the true pose is the one isolated physical solution
    for sides in [(4, 5, 6), (5, 5, 6), (7, 8, 9)]:
        c = engine_counts(solve_point(_orthocentre_params(*sides)))
        assert c["curves"] == [{"equation": "{}*x + {}*y + {}".format(*sides), "physical": False}]
        assert (c["curve"], c["n_physical"]) == (False, 1)


def test_irrational_critical_value_with_a_curve_outside_the_physical_region():
    # O(t) = (t^2 - 2/5, 0, 0) is the orthocentre (-1/5, 0, 0) at t0 = 1/sqrt(5): counted over Q(sqrt 5)
    fam = family(points=TRIANGLE, camera="t^2-2/5,0,0", lo=0, hi=1)
    c = next(c for c in fam.critical if [int(v) for v in c.t.poly.coeffs()] == [-1, 0, 5])
    assert c.t.rational is None
    assert (c.curve, c.n_physical, c.n_real, c.n_complex) == (False, 1, None, None)
    assert c.curves == [{"equation": "6*xi + 5*eta + 5", "physical": False}]


def test_irrational_critical_value_on_the_circumcircle_is_a_physical_curve():
    # O(t) = (t, 1/2, 0) meets the circumcircle at t0 = sqrt(3)/2
    fam = family(points=TRIANGLE, camera="t,1/2,0", lo=0, hi=1)
    c = next(c for c in fam.critical if [int(v) for v in c.t.poly.coeffs()] == [-3, 0, 4])
    assert c.curve and c.n_physical is None
    assert [k["physical"] for k in c.curves] == [True]
