"""Poses from a scene: float input against the exact truth, OpenCV/Rodrigues converters, ordering and printing of ball poses."""
import random

import numpy as np
import pytest
from flint import fmpq

from p3p_classify.geometry.generator import generate
from p3p_classify.geometry.scenes import scene
from p3p_classify.geometry.pose import solve_scene
from tests.conftest import as_float, record_truth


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
