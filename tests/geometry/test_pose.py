"""Poses from a scene: float input against the exact truth, OpenCV/Rodrigues converters, ordering and printing of ball poses."""
import random

import numpy as np
import pytest
from flint import fmpq

from p3p_classify.geometry.generator import generate
from p3p_classify.geometry.scenes import scene
from p3p_classify.geometry.pose import solve_scene
from tests.conftest import as_float, rational, record_truth


def test_float_numpy_input_matches_truth():
    rec = generate("generic", random.Random(11))
    world = np.array([[as_float(c) for c in P] for P in rec["world"]])
    bear = np.array([[as_float(c) for c in u] for u in rec["bearings"]])
    s = scene(world, bear)
    assert not s.exact and s.rationalised["max_angle_rad"] <= fmpq(1, 10**30)
    res = solve_scene(s, digits=20)
    R, t = record_truth(rec)
    Rf = np.array([[float(v) for v in row] for row in R])
    assert any(np.abs(pose.numpy()[0] - Rf).max() < 1e-12 for pose in res.poses)
    assert res.selected is not None and res.selection["method"] == "residual"
    Rs, ts = res.poses[res.selected].numpy()
    assert np.abs(Rs - Rf).max() < 1e-12


def test_pose_converters_match_rotation():
    rec = generate("generic", random.Random(5))
    res = solve_scene(scene(rec["world"], rec["bearings"]))
    pose = res.poses[rec["truth"]["true_index"]]
    R, t = pose.numpy()
    rvec, tvec = pose.to_opencv()
    angle = np.linalg.norm(rvec)
    k = (rvec / angle).ravel()
    Kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    assert np.allclose(np.eye(3) + np.sin(angle) * Kx + (1 - np.cos(angle)) * Kx @ Kx, R, atol=1e-12)
    assert np.allclose(tvec.ravel(), t)


def test_equal_irrational_depths_are_ordered_by_the_next_depth():
    # mirror-symmetric scene: poses (X, Y, Z) and (X, Z, Y) share an irrational |OA|; ball noise used to order them
    from p3p_classify.geometry.scenes import unit_from_stereo
    uB, uC = unit_from_stereo(fmpq(1, 5), fmpq(1, 6)), unit_from_stereo(fmpq(1, 5), fmpq(-1, 6))
    s = scene([[0, 0, 0], [1, 1, 0], [1, -1, 0]], [[0, 0, 1], uB, uC])
    res = solve_scene(s, digits=15)
    assert len(res.poses) == 2 and not any(p.exact for p in res.poses)
    (a, b) = (p.depths for p in res.poses)
    assert a[0].overlaps(b[0]) and a[1] < b[1]


def test_balls_around_zero_print_their_absolute_accuracy():
    from flint import arb
    from p3p_classify.geometry.pose import _decimal
    assert _decimal(arb(0, 1e-40), 30) == "0E-33" and _decimal(arb(0), 30) == "0"
    with pytest.raises(ValueError, match="digits"):
        solve_scene(scene([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 3, 4], [3, 0, 4]]), digits=0)


@pytest.mark.parametrize("angle", [np.pi, np.pi - 1e-7, np.pi - 1e-3, 2.7, 1.0, 1e-9, 0.0])
def test_rodrigues_at_every_angle(angle):
    # near pi the axis used to come out wrong for axes off the coordinate axes (0.6 error in R)
    from p3p_classify.geometry.pose import rodrigues
    rng = np.random.default_rng(1)
    for axis in [np.array([1.0, 1.0, 0.0]), np.array([1.0, -2.0, 3.0])] + list(rng.normal(size=(20, 3))):
        k = axis / np.linalg.norm(axis)
        Kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        R = np.eye(3) + np.sin(angle) * Kx + (1 - np.cos(angle)) * Kx @ Kx
        rvec = rodrigues(R)
        assert min(np.abs(rvec - angle * k).max(), np.abs(rvec + angle * k).max() if angle == np.pi else 1) < 1e-12


def test_tight_uses_the_shared_digit_rules():
    from flint import arb
    from p3p_classify.exact.precision import accuracy_bits, bits_for_digits
    from p3p_classify.geometry.pose import _tight
    need = accuracy_bits(10)
    assert _tight([arb(3, arb(3) * arb(2) ** -(need + 2))], 10)          # relative accuracy >= accuracy_bits
    assert not _tight([arb(3, arb(3) * arb(2) ** -(need - 2))], 10)
    tiny = arb(2) ** -bits_for_digits(13)
    assert _tight([arb(0, tiny / 2)], 10) and not _tight([arb(0, tiny * 2)], 10)   # near 0: absolute 10^-13
    assert not _tight([arb("inf")], 10) and _tight([fmpq(1, 3)], 10)


def _generic_route(s, pt, prec, depths=None):
    """R, t, R D + t of a solution by the generic linalg helpers (the route before the per-scene frame)."""
    from p3p_classify.exact import linalg as la
    from p3p_classify.exact.precision import precision
    with precision(prec):
        if depths is None:              # rational camera points: P_i = depth_i u_i with exact units
            P = None
        else:
            P = [la.scale(d, u) for d, u in zip(depths, (s.unit_bearing(i, prec) for i in range(3)))]
        return P, lambda P: _frame_route(la, s, P)


def _frame_route(la, s, P):
    A, B, C = s.world[:3]
    eb, ec = la.sub(B, A), la.sub(C, A)
    Mw = la.inverse(la.columns(eb, ec, la.cross(eb, ec)))
    cb, cc = la.sub(P[1], P[0]), la.sub(P[2], P[0])
    R = la.matmul(la.columns(cb, cc, la.cross(cb, cc)), Mw)
    t = la.sub(P[0], la.matvec(R, A))
    return R, t, la.add(la.matvec(R, s.world[3]), t)


def test_ball_poses_are_the_generic_routes_bit_for_bit():
    # the frame's balls and the straight-line R, t must be the very operations of the la helpers, in
    # their order: printed digits are a ball's midpoint, so any other rounding could change the output
    from p3p_classify.exact.precision import precision
    from p3p_classify.geometry.pose import _ball_depths, _pose_at
    same = lambda a, b: a.mid() == b.mid() and a.rad() == b.rad()        # noqa: E731
    rng = random.Random(3)
    scenes = [scene([[1, 0, 1], [0, 2, 2], [1, 1, 4], [2, 1, 3]], [[1, 0, 1], [0, 1, 1], [1, 1, 4], [2, 1, 3]])]
    while len(scenes) < 6:                     # unit bearings times 2 (exact units), and above |f|^2 = 2, 2, 18 (balls)
        rec = generate("generic", rng)
        scenes.append(scene(rec["world"], [[2 * rational(c) for c in row] for row in rec["bearings"]]))
    checked = 0
    for s in scenes:
        for pose in solve_scene(s).poses:
            if pose.exact:
                continue
            prec = 200
            got = _pose_at(s, pose.solution, prec)
            P, route = _generic_route(s, pose.solution, prec, _ball_depths(s, pose.solution, prec))
            with precision(prec):
                R, t, PD = route(P)
            assert all(same(a, b) for ra, rb in zip(got.R, R) for a, b in zip(ra, rb))
            assert all(same(a, b) for a, b in zip(got.t, t)) and all(same(a, b) for a, b in zip(got.camera_points[3], PD))
            checked += 1
    assert checked >= 4


def test_exact_poses_match_the_generic_route_and_are_rotations():
    from p3p_classify.exact import linalg as la
    from p3p_classify.geometry.pose import _exact_points
    rng, checked = random.Random(4), 0
    while checked < 3:
        rec = generate("generic", rng)
        s = scene(rec["world"], rec["bearings"])
        for pose in solve_scene(s).poses:
            if not pose.exact:
                continue
            P, _ = _exact_points(s, pose.solution)
            R, t, PD = _frame_route(la, s, P)
            assert pose.R == R and pose.t == t and pose.camera_points == (*P, PD)
            assert la.matmul(pose.R, la.transpose(pose.R)) == la.identity(fmpq(1))
            assert [d * d for d in pose.depths] == [la.norm2(v) for v in pose.camera_points]
            checked += 1


def test_exact_poses_through_scaled_units():
    # bearings of one square class: |f_i|^2 = 2, 2, 18 (sqrt N irrational), and the same scene with
    # bearings scaled by 1, 2, 7 (|f_A|^2 = 2 still) -- the identity pose is exact with depths a sqrt 2
    from p3p_classify.exact import linalg as la
    world = [[1, 0, 1], [0, 2, 2], [1, 1, 4], [2, 1, 3]]            # camera frame = world frame: R = I, t = 0
    for scale in ((1, 1, 1, 1), (1, 2, 7, 3)):
        bearings = [[k * c for c in f] for k, f in zip(scale, ([1, 0, 1], [0, 1, 1], [1, 1, 4], [2, 1, 3]))]
        s = scene(world, bearings)
        assert s.exact and s.scaled_units()[1] == 2
        res = solve_scene(s)
        truth = [p for p in res.poses if p.R == la.identity(fmpq(1))]
        assert len(truth) == 1 and truth[0].exact and truth[0].t == (0, 0, 0) and res.selected == res.poses.index(truth[0])
        for d, v in zip(truth[0].depths, truth[0].camera_points):
            assert not isinstance(d, fmpq) and (d * d).contains(la.norm2(v))     # |P_i| = |ws_i| sqrt 2: a ball
        assert truth[0].as_dict(20)["depths"][0] == "1.4142135623730950488"      # |OA| = sqrt 2
