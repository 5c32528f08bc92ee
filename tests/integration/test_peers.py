"""Interop with float P3P solvers (the ``peers`` extra): OpenCV and PoseLib on exact scenes.

On well-conditioned scenes every valid pose a peer returns (positive depths, bearing
residual < 1e-9) must match one of ours to 1e-9, and ours must include the true pose.
"""
import random

import numpy as np
import pytest

from p3p_classify.geometry.generator import generate
from p3p_classify.geometry.scenes import scene
from p3p_classify.geometry.pose import solve_scene
from tests.conftest import as_float, record_truth_arrays

cv2 = pytest.importorskip("cv2", reason="the peers extra (opencv-python-headless) is not installed")
poselib = pytest.importorskip("poselib", reason="the peers extra (poselib) is not installed")

TOL = 1e-9
K = np.array([[800.0, 0, 320], [0, 800, 240], [0, 0, 1]])


def _scenes(n=60, seed=7):
    """Exact generic scenes, their float versions, our poses (float) and the true pose."""
    rng = random.Random(seed)
    out = []
    while len(out) < n:
        rec = generate("generic", rng)
        res = solve_scene(scene(rec["world"][:3], rec["bearings"][:3]))
        ours = [p.numpy() for p in res.poses]
        # well-conditioned: physical poses well separated (no near-double solution)
        if any(np.abs(a[1] - b[1]).max() < 1e-3 for i, a in enumerate(ours) for b in ours[i + 1:]):
            continue
        X = np.array([[as_float(c) for c in P] for P in rec["world"][:3]])
        x = np.array([[as_float(c) for c in u] for u in rec["bearings"][:3]])
        x /= np.linalg.norm(x, axis=1, keepdims=True)
        out.append((X, x, ours, res.poses[rec["truth"]["true_index"]].numpy()))
    return out


SCENES = _scenes()


def _valid(R, t, X, x) -> bool:
    cam = X @ R.T + t
    if np.any(np.einsum("ij,ij->i", cam, x) <= 0):
        return False
    # the angle via atan2(|c x u|, c.u): arccos loses half the digits near 0
    angle = np.arctan2(np.linalg.norm(np.cross(cam, x), axis=1), np.einsum("ij,ij->i", cam, x))
    return bool(np.all(angle < 1e-9))


def _matches(R, t, ours) -> bool:
    return any(np.abs(R - Ro).max() < TOL and np.abs(t - to).max() < TOL * max(1.0, np.abs(to).max())
               for Ro, to in ours)


def test_poselib_valid_poses_are_ours():
    checked = 0
    for X, x, ours, true in SCENES:
        assert _matches(*true, ours)
        for pose in poselib.p3p(list(x), list(X)):
            R, t = np.asarray(pose.R), np.asarray(pose.t)
            if _valid(R, t, X, x):
                checked += 1
                assert _matches(R, t, ours), "poselib returned a valid pose we do not have"
    assert checked >= len(SCENES)


@pytest.mark.parametrize("flag", ["SOLVEPNP_P3P", "SOLVEPNP_AP3P"])
def test_opencv_valid_poses_are_ours(flag):
    checked = 0
    for X, x, ours, _true in SCENES:
        pix = (x / x[:, 2:]) @ K.T
        n, rvecs, tvecs = cv2.solveP3P(X.reshape(3, 1, 3), np.ascontiguousarray(pix[:, :2]).reshape(3, 1, 2), K, None,
                                       flags=getattr(cv2, flag))
        for rvec, tvec in zip(rvecs, tvecs):
            R, _ = cv2.Rodrigues(rvec)
            t = tvec.ravel()
            if _valid(R, t, X, x):
                checked += 1
                assert _matches(R, t, ours), f"{flag} returned a valid pose we do not have"
    assert checked >= len(SCENES) // 2


def test_our_rvec_agrees_with_cv2_rodrigues():
    rec = generate("generic", random.Random(1))
    res = solve_scene(scene(rec["world"], rec["bearings"]))
    for pose in res.poses:
        rvec, _ = pose.to_opencv()
        R, _ = cv2.Rodrigues(rvec)
        assert np.abs(R - pose.numpy()[0]).max() < 1e-12


def test_to_poselib_gives_a_camera_pose():
    rec = generate("generic", random.Random(2))
    res = solve_scene(scene(rec["world"], rec["bearings"]))
    cp = res.poses[0].to_poselib()
    assert np.abs(np.asarray(cp.R) - res.poses[0].numpy()[0]).max() < 1e-12


def test_pixels_with_K_as_floats_match_opencv():
    """Float pixels + K (irrational cosines, rationalised with a certified bound) against cv2.solveP3P."""
    checked = 0
    for X, x, _, true in SCENES[:15]:
        pix = (x / x[:, 2:]) @ K.T
        res = solve_scene(scene(X, pixels=pix[:, :2], K=K), digits=20)
        assert res.scene.rationalised is not None and float(res.scene.rationalised["max_angle_rad"]) <= 1e-30
        ours = [p.numpy() for p in res.poses]
        assert _matches(*true, ours)
        n, rvecs, tvecs = cv2.solveP3P(X.reshape(3, 1, 3), np.ascontiguousarray(pix[:, :2]).reshape(3, 1, 2), K, None,
                                       flags=cv2.SOLVEPNP_P3P)
        for rvec, tvec in zip(rvecs, tvecs):
            R, _ = cv2.Rodrigues(rvec)
            if _valid(R, tvec.ravel(), X, x):
                checked += 1
                assert _matches(R, tvec.ravel(), ours)
    assert checked >= 7


def test_builtin_peers_through_evaluate():
    """The three built-in peers run through `evaluate`: every generic true pose found, AP3P blind on coplanar rays."""
    from p3p_classify.groundtruth import dataset, evaluate
    data = dataset(["generic", "coplanar rays"], n=8, seed=11, rounding=False)
    rows = {(r["solver"], r["kind"]): r for r in evaluate(data, ["opencv-p3p", "opencv-ap3p", "poselib"]).rows}
    for solver in ("opencv-p3p", "opencv-ap3p", "poselib"):
        assert rows[(solver, "generic")]["found"]["1e-06"] == 1.0
        assert rows[(solver, "generic")]["nan"] == 0
    # measured: AP3P returns no pose near the truth on coplanar rays (0 of 250 scenes)
    assert rows[("opencv-ap3p", "coplanar rays")]["found"]["1e-04"] == 0.0
    assert rows[("poselib", "coplanar rays")]["found"]["1e-06"] == 1.0


@pytest.mark.slow
def test_truth_rounded_is_found_on_every_kind():
    """Every kind x 30 scenes, relabelled at random: the exact truth rounded to float64 is found at 1e-9,
    recovered counts one pose of the exact list, and found + explained never exceeds 1 for the peers."""
    from p3p_classify.geometry.generator import KINDS
    from p3p_classify.groundtruth import dataset, evaluate
    data = dataset(list(KINDS), n=30, seed=21, relabel="random", workers=2)
    key = lambda bearings, world: np.asarray(bearings)[:3].tobytes() + np.asarray(world)[:3].tobytes()  # noqa: E731
    truth = {key(r["bearings"], r["world"]): r for r in data}    # bearings alone can repeat (danger cylinder)

    def rounded_truth(bearings, world):
        rec = truth[key(bearings, world)]
        return [] if rec["curve"] else [record_truth_arrays(rec)]
    rep = evaluate(data, [("truth", rounded_truth), "opencv-p3p", "opencv-ap3p", "poselib"])
    for row in rep.rows:
        if row["n"] == 0:
            continue
        if row["solver"] == "truth":
            assert row["found"]["1e-09"] == 1.0 and row["spurious"] == 0
        for tol, found in row["found"].items():
            assert found + row["explained"][tol] <= 1.0 + 1e-12
