"""The fourth point D selects a pose: exact matches, ambiguity, residuals refined until they separate."""
import random

import pytest
from flint import fmpq

from p3p_classify.exact import linalg as la
from p3p_classify.geometry.generator import generate
from p3p_classify.geometry.scenes import scene
from p3p_classify.geometry.pose import solve_scene


def test_fourth_point_exact_ambiguity_is_reported():
    # poses 1 and 2 share the depths of A and B; D on the line AB cannot tell them apart
    s = scene([[0, 0, 4], [3, 0, 4], [0, 3, 4], [6, 0, 4]], [[0, 0, 1], [3, 0, 4], [0, 3, 4], [3, 0, 2]])
    res = solve_scene(s)
    assert res.selected is None and res.selection["ambiguous"]
    assert len(res.selection["exact_matches"]) == 2


def test_fourth_point_selects_exactly_when_it_matches():
    s = scene([[0, 0, 4], [3, 0, 4], [0, 3, 4], [1, 2, 3]], [[0, 0, 1], [3, 0, 4], [0, 3, 4], [1, 2, 3]])
    res = solve_scene(s)
    assert res.selected == 2 and res.selection == {"exact_matches": [2], "method": "exact", "ambiguous": False}


def test_fourth_point_with_bearings_in_one_square_class():
    # |f|^2 = 2, 2, 18: exact parameters, irrational depths, rational camera points (world = lambda_i f_i).
    # The pose is exact and D's match is found exactly (the residual route used to crash on a NaN ball)
    f = [[1, 0, 1], [0, 1, 1], [1, 1, 4], [1, 2, 3]]
    world = [[lam * c for c in v] for lam, v in zip((1, 2, 1, 1), f)]
    res = solve_scene(scene(world, f), digits=20)
    pose = res.poses[res.selected]
    assert res.selection["method"] == "exact" and pose.exact and pose.R == la.identity(fmpq(1)) and pose.t == (0, 0, 0)
    assert not isinstance(pose.depths[0], fmpq)          # |OA| = sqrt 2


def test_fourth_point_exact_test_on_an_algebraic_pose():
    # rational x = 1/4, y = 3/4 but Z = sqrt(13/40): both poses are balls; D = 2 B is matched exactly
    uA, uB, uC = (0, 0, 1), (fmpq(3, 5), 0, fmpq(4, 5)), (0, fmpq(3, 5), fmpq(4, 5))
    B = (fmpq(13, 40), 0, 0)
    world = [(0, 0, 0), B, (fmpq(77, 400), fmpq(69, 250), fmpq(639, 2000)), la.scale(2, B)]
    d = la.add(la.scale(fmpq(-1, 4), uA), la.scale(fmpq(3, 2), uB))
    res = solve_scene(scene(world, [uA, uB, uC, d]), digits=20)
    assert [p.exact for p in res.poses] == [False, False]
    assert res.selected == 0 and res.selection["method"] == "exact"


def test_residuals_refine_the_poses():
    # D's bearing within 1e-45 of the bisector of two poses' predictions: the residuals differ by
    # ~1e-45, far below the 10-digit pose balls; the poses must be recomputed to separate them
    from flint import arb
    from p3p_classify.exact.algebraic import arb_interval
    from p3p_classify.exact.precision import precision
    from p3p_classify.geometry.pose import _pose_at
    rec = generate("generic", random.Random(0))
    s = scene(rec["world"], rec["bearings"])
    res = solve_scene(s)
    true, other = rec["truth"]["true_index"], 1 - rec["truth"]["true_index"]
    assert len(res.poses) == 2 and res.poses[true].exact and not res.poses[other].exact
    with precision(600):
        p0 = [arb(c) for c in res.poses[true].camera_points[3]]
        p1 = _pose_at(s, res.poses[other].solution, 600).camera_points[3]
        n0, n1 = la.norm2(p0).sqrt(), la.norm2(p1).sqrt()
        mids = [sum(arb_interval(a / n0 + b / n1)) / 2 for a, b in zip(p0, p1)]
    d = [fmpq(int(c.p * 10**45 // c.q), 10**45) for c in mids]
    res = solve_scene(scene(rec["world"], rec["bearings"][:3] + [d]), digits=10)
    assert res.selection["method"] == "residual" and not res.selection["ambiguous"] and res.selected is not None


def test_equal_residuals_are_ambiguous():
    from p3p_classify.geometry.scenes import unit_from_stereo
    uB, uC = unit_from_stereo(fmpq(1, 5), fmpq(1, 6)), unit_from_stereo(fmpq(1, 5), fmpq(-1, 6))
    # mirror-symmetric scene, D on the mirror plane: both poses explain D equally well
    res = solve_scene(scene([[0, 0, 0], [1, 1, 0], [1, -1, 0], [5, 0, 1]], [[0, 0, 1], uB, uC, [1, 0, 7]]))
    assert res.selected is None and res.selection["ambiguous"] and "equally" in res.selection["reason"]


def test_a_pose_with_its_camera_at_D_does_not_explain_D():
    # the true pose (R = I, t = 0) has its centre at D = 0: atan2(0, 0) = 0 used to make it the best residual
    res = solve_scene(scene([[0, 0, 4], [3, 0, 4], [0, 3, 4], [0, 0, 0]], [[0, 0, 1], [3, 0, 4], [0, 3, 4], [1, 2, 3]]))
    assert res.selection["method"] == "residual" and res.selection["residuals_rad"][2].startswith("3.14159")
    assert res.selected != 2


def test_equal_residuals_stop_at_the_policy_separation_precision_or_a_set_cap():
    # not separating at SEPARATION_PREC is an answer (ambiguity); a caller's lower cap is a PrecisionError
    from p3p_classify.errors import PrecisionError
    from p3p_classify.exact.precision import SEPARATION_PREC, precision_cap
    from p3p_classify.geometry.fourth_point import MAX_PREC
    from p3p_classify.geometry.scenes import unit_from_stereo
    uB, uC = unit_from_stereo(fmpq(1, 5), fmpq(1, 6)), unit_from_stereo(fmpq(1, 5), fmpq(-1, 6))
    s = scene([[0, 0, 0], [1, 1, 0], [1, -1, 0], [5, 0, 1]], [[0, 0, 1], uB, uC, [1, 0, 7]])
    assert MAX_PREC == SEPARATION_PREC
    res = solve_scene(s)
    assert res.selected is None and f"2^-{SEPARATION_PREC}" in res.selection["reason"]
    with precision_cap(1024), pytest.raises(PrecisionError, match="fourth point's residuals"):
        solve_scene(s)
