"""Geometry front end: exact round trips, poses, fourth point, bad input, rationalisation."""
import json
import random
import time

import numpy as np
import pytest
from flint import fmpq

from tests.conftest import run_cli

from p3p_classify.exact import linalg as la
from p3p_classify.table.decomposition import CONDITIONS
from p3p_classify.geometry.generator import CURVE_KINDS, KINDS, STRATA, UNREACHABLE, cayley, generate
from p3p_classify.geometry.scenes import GeometryError, scene
from p3p_classify.exact.rationals import InputError
from p3p_classify.table.polynomials import condition_value
from p3p_classify.geometry.pose import solve_scene


def _truth(rec):
    t = rec["truth"]
    return (tuple(tuple(fmpq(*map(int, c.split("/"))) if "/" in c else fmpq(int(c)) for c in row) for row in t["R"]),
            tuple(fmpq(*map(int, c.split("/"))) if "/" in c else fmpq(int(c)) for c in t["t"]))


@pytest.mark.parametrize("perturb", [None, fmpq(1, 10**6)], ids=["on", "near"])
@pytest.mark.parametrize("kind", KINDS)
def test_round_trip_exact(kind, perturb):
    """The true pose is among the poses, exactly; poses = physical solutions; D selects the truth."""
    for seed in range(30):
        rec = generate(kind, random.Random(seed), perturb=perturb)
        s = scene(rec["world"], rec["bearings"])
        assert s.exact and s.rationalised is None
        assert not any("parallel" in f for f in s.flags)
        vanishing = [n for n in CONDITIONS if condition_value(n, s.params) == 0]
        if kind in STRATA and perturb is None:
            assert set(STRATA[kind][1]) <= set(vanishing), (seed, vanishing)
        if kind in ("generic", "danger-cylinder"):
            assert vanishing == [], (seed, vanishing)
        if "coplanar" not in kind and kind != "circumcircle":
            assert "G" not in vanishing, seed
        res = solve_scene(s)
        R, t = _truth(rec)
        if res.infinite:
            assert kind in CURVE_KINDS and perturb is None and rec["truth"]["infinite"], seed
            assert res.poses == [] and res.result.curves and rec["truth"]["true_index"] is None
            continue
        assert len(res.poses) == len(res.result.solutions) == len(rec["truth"]["solutions"])
        hits = [i for i, pose in enumerate(res.poses) if pose.exact and pose.R == R and pose.t == t]
        assert hits == [rec["truth"]["true_index"]]
        assert res.selected == hits[0], res.selection
        assert la.matmul(R, la.transpose(R)) == la.identity(fmpq(1))


def test_danger_cylinder_true_solution_is_double():
    for seed in range(10):
        rec = generate("danger-cylinder", random.Random(seed))
        sols = rec["truth"]["solutions"]
        assert sols[rec["truth"]["true_index"]]["multiplicity"] == 2
        assert rec["truth"]["danger_cylinder_distance"] == "0"
    generic = generate("generic", random.Random(0))["truth"]
    assert generic["danger_cylinder_distance"] != "0"
    assert all(s["multiplicity"] == 1 for s in generic["solutions"])


def test_perturbed_family_moves_off_the_stratum():
    rec = generate("danger-cylinder", random.Random(3), perturb=fmpq(1, 10**6))
    assert rec["truth"]["perturb"] == "1/1000000"
    assert 0 < abs(float(rec["truth"]["danger_cylinder_distance"])) < 1e-4
    assert all(s["multiplicity"] == 1 for s in rec["truth"]["solutions"])
    on = generate("K=0", random.Random(3))
    off = generate("K=0", random.Random(3), perturb=fmpq(1, 1000))
    assert on["truth"]["components"] == [8, 10] and off["truth"]["components"] == [1]
    assert off["truth"]["stratum_values"]["K"] != "0"


def test_unreachable_strata_are_explained():
    assert "seed I0=0" in UNREACHABLE and "3/4" in UNREACHABLE["seed I0=0"]
    with pytest.raises(ValueError, match="Gram"):
        generate("seed I0=0")


def test_float_numpy_input_matches_truth():
    rec = generate("generic", random.Random(11))
    world = np.array([[float(fmpq(*map(int, c.split("/"))) if "/" in c else int(c)) for c in P] for P in rec["world"]])
    bear = np.array([[float(fmpq(*map(int, c.split("/"))) if "/" in c else int(c)) for c in u] for u in rec["bearings"]])
    s = scene(world, bear)
    assert not s.exact and s.rationalised["max_angle_rad"] <= fmpq(1, 10**30)
    res = solve_scene(s, digits=20)
    R, t = _truth(rec)
    Rf = np.array([[float(v) for v in row] for row in R])
    assert any(np.abs(pose.numpy()[0] - Rf).max() < 1e-12 for pose in res.poses)
    assert res.selected is not None and res.selection["method"] == "residual"
    Rs, ts = res.poses[res.selected].numpy()
    assert np.abs(Rs - Rf).max() < 1e-12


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


def test_rationalisation_reports_lost_degeneracy():
    # bearings (1,0,1), (0,1,2) have irrational cosines; the exact parameters lie on a0 = 0
    s = scene([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [1, 0, 1], [0, 1, 2]])
    assert s.rationalised["bearings"] == ["B", "C"]
    assert s.rationalised["strata_lost"] == ["a0"]
    assert any("DEGENERACY LOST" in f for f in s.flags)


def test_same_square_class_bearings_stay_exact():
    # |f|^2 = 2, 8, 18: all products are squares, so the cosines are rational
    s = scene([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[1, 1, 0], [2, 0, 2], [0, 3, 3]])
    assert s.exact and s.params[:3] == (fmpq(1), fmpq(1), fmpq(1))


def test_coplanar_rays_are_flagged_and_solved():
    rec = generate("coplanar rays", random.Random(2))
    s = scene(rec["world"], rec["bearings"])
    res = solve_scene(s)
    assert any("coplanar" in f for f in s.flags) and res.poses


@pytest.mark.parametrize("world, bearings, kw, message", [
    ([[0, 0, 0], [1, 1, 1], [2, 2, 2]], [[0, 0, 1], [0, 1, 1], [1, 0, 1]], {}, "collinear"),
    ([[0, 0, 0], [0, 0, 0], [2, 2, 2]], [[0, 0, 1], [0, 1, 1], [1, 0, 1]], {}, "coincide"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 0, 0]], [[0, 0, 1], [0, 1, 1], [1, 0, 1], [1, 1, 1]], {}, "B and D coincide"),
    ([[0, 0, 0], [1, 0, 0]], [[0, 0, 1], [0, 1, 1]], {}, "expected 3 or 4 rows"),
    ([[0, 0, 0], [1, 0, 0], [0, 1]], [[0, 0, 1], [0, 1, 1], [1, 0, 1]], {}, r"world\[2\]: expected 3 coordinates"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 1, 1]], {}, "bearings: expected 3 rows"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 1, 1], [float("nan"), 0, 1]], {}, "not a finite number"),
    ([[0, 0, 0], [1, 0, float("inf")], [0, 1, 0]], [[0, 0, 1], [0, 1, 1], [1, 0, 1]], {}, "not a finite number"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 0, 0], [1, 0, 1]], {}, "zero vector"),
    ([[0, 0, 0], [1, 0, "x"], [0, 1, 0]], [[0, 0, 1], [0, 1, 1], [1, 0, 1]], {}, "not a number"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], None, {"pixels": [[1, 2], [3, 4], [5, 6]]}, "need a camera matrix"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], None, {"pixels": [[1, 2], [3, 4], [5, 6]], "K": [[1, 0, 0], [0, 1, 0], [0, 0, 0]]},
     "singular"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], None, {}, "either bearings"),
    (5, [[0, 0, 1]], {}, "expected 3 or 4 rows of 3 coordinates, got the number 5"),
    ([0, 0, 0, 1, 0, 0, 0, 1, 0], [[0, 0, 1]], {}, "got 9 rows"),
    ("abc", [[0, 0, 1]], {}, "got the string 'abc'"),
    (np.arange(12), [[0, 0, 1]] * 4, {}, "got 12 rows"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.ones((3, 2)), {}, r"bearings\[0\]: expected 3 coordinates, got 2"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 1, 1], [1, 0, 1]], {"angle_tol": 0}, "angle_tol must lie"),
])
def test_bad_geometry_gets_a_specific_error(world, bearings, kw, message):
    with pytest.raises(InputError, match=message):
        scene(world, bearings, **kw)


def test_geometry_error_is_an_input_error():
    assert issubclass(GeometryError, InputError)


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


def test_cayley_is_a_rotation():
    R = cayley((fmpq(1, 3), fmpq(-2, 5), fmpq(7, 4)))
    assert la.matmul(R, la.transpose(R)) == la.identity(fmpq(1)) and la.det(R) == 1


def _run(*args, stdin=None):
    return run_cli(*args, stdin=stdin, timeout=300)


def test_generate_then_pose_batch_round_trip(tmp_path):
    scenes = tmp_path / "scenes.jsonl"
    out = _run("generate", "--kind", "danger-cylinder", "-n", "3", "--seed", "4", "-o", str(scenes))
    assert out.returncode == 0, out.stderr
    lines = scenes.read_text().splitlines()
    bad = ['not json', '[1, 2]', '{"world": [[0,0,0],[1,0,0],[0,1,0]], "bearings": [[0,0,1],[0,1,1],[NaN,0,1]]}',
           '{"bearings": []}', '{"world": [[0,0,0],[1,0,0],[0,1,0]], "bearings": [[0,0,1],[0,1,1],[1,0,1]], "poses": 1}']
    inp = "\n".join(lines[:1] + bad + lines[1:]) + "\n"
    out = _run("pose-batch", "-", "--digits", "25", stdin=inp)
    assert out.returncode == 0, out.stderr
    rows = [json.loads(x) for x in out.stdout.splitlines()]
    assert len(rows) == 8
    good = [rows[0]] + rows[6:]
    for row in good:
        assert row["error"] is None
        assert row["selected"] == row["truth"]["true_index"]
        assert len(row["poses"]) == len(row["truth"]["solutions"])
        depths = [p["depths"] for p in row["poses"]]
        assert depths == sorted(depths, key=lambda d: (float(d[0]), float(d[1])))
    assert "not JSON" in rows[1]["error"] and "not a JSON object" in rows[2]["error"]
    assert "not a finite number: NaN" in rows[3]["error"] and "missing key: world" in rows[4]["error"]
    assert "clash" in rows[5]["error"]
    assert "pose-batch: 8 lines, 3 solved, 5 with errors" in out.stderr


def test_generate_unknown_kind_fails_cleanly():
    out = _run("generate", "--kind", "nonsense")
    assert out.returncode != 0 and "unknown kind" in out.stderr and "'coplanar rays,K=0'" in out.stderr


def test_exact_vanishing_needs_no_factorisation():
    # |f_C|^2 = P Q with 90-bit primes P, Q: factoring it took ~10 s (pixels + K as floats: seconds per scene)
    u, v = 1110475872764779108271440706, 547118704554314227188261125
    t0 = time.perf_counter()
    s = scene([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 3, 4], [u, v, 0]])
    assert time.perf_counter() - t0 < 2
    assert "q" in s.rationalised["input_vanishing"] and "q" in s.rationalised["strata_lost"]


def test_exact_vanishing_uses_independent_radicals():
    # norms 2, 3, 8 (sqrt 8 = 2 sqrt 2): p = 2/sqrt(24) = r = 1/sqrt(6) exactly; p + r and q do not vanish
    from p3p_classify.geometry.scenes import exact_vanishing
    got = exact_vanishing((2, 1, 1), (fmpq(2), fmpq(3), fmpq(8)), fmpq(1), fmpq(1), names=("pmr", "ppr", "q"))
    assert got == ["pmr"]


def test_rationalising_a_tiny_coordinate():
    # the chord ball to the rationalised bearing straddles 0 (x ** 2 of such a ball is NaN in python-flint)
    s = scene([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 1, 1], [1, 0, fmpq(1, 10**400)]])
    assert s.rationalised["max_angle_rad"] <= fmpq(1, 10**30) and s.bearings[2] == (1, 0, 0)


def test_long_double_is_read_exactly():
    x = np.longdouble(1) / 3
    s = scene([[0, 0, 0], [1, 0, 0], [x, 1, 0]], [[0, 0, 1], [0, 3, 4], [3, 0, 4]])
    num, den = x.as_integer_ratio()
    assert s.world[2][0] == fmpq(num, den)


def test_equal_irrational_depths_are_ordered_by_the_next_depth():
    # mirror-symmetric scene: poses (X, Y, Z) and (X, Z, Y) share an irrational |OA|; ball noise used to order them
    from p3p_classify.geometry.scenes import unit_from_stereo
    uB, uC = unit_from_stereo(fmpq(1, 5), fmpq(1, 6)), unit_from_stereo(fmpq(1, 5), fmpq(-1, 6))
    s = scene([[0, 0, 0], [1, 1, 0], [1, -1, 0]], [[0, 0, 1], uB, uC])
    res = solve_scene(s, digits=15)
    assert len(res.poses) == 2 and not any(p.exact for p in res.poses)
    (a, b) = (p.depths for p in res.poses)
    assert a[0].overlaps(b[0]) and a[1] < b[1]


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


def test_balls_around_zero_print_their_absolute_accuracy():
    from flint import arb
    from p3p_classify.geometry.pose import _decimal
    assert _decimal(arb(0, 1e-40), 30) == "0E-33" and _decimal(arb(0), 30) == "0"
    with pytest.raises(ValueError, match="digits"):
        solve_scene(scene([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 3, 4], [3, 0, 4]]), digits=0)


def test_pose_batch_rejects_bad_digits():
    out = _run("pose-batch", "-", "--digits", "0", stdin="")
    assert out.returncode == 2 and "at least 1" in out.stderr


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


def test_perturb_must_keep_C_in_front():
    with pytest.raises(ValueError, match="perturb must be > -1"):
        generate("generic", random.Random(0), perturb=-1)
    out = _run("generate", "--perturb=-2")
    assert out.returncode == 2 and "perturb must be > -1" in out.stderr
    assert generate("generic", random.Random(0), perturb="1e-3")["truth"]["perturb"] == "1/1000"


def test_pose_batch_workers_keep_the_order(tmp_path):
    scenes = tmp_path / "scenes.jsonl"
    assert _run("generate", "--kind", "generic", "-n", "40", "--seed", "9", "-o", str(scenes)).returncode == 0
    lines = scenes.read_text().splitlines()
    inp = "\n".join(lines[:20] + ['{"world": 1}', "oops"] + lines[20:]) + "\n"
    one = _run("pose-batch", "-", "--digits", "12", stdin=inp)
    two = _run("pose-batch", "-", "--digits", "12", "--workers", "2", stdin=inp)
    assert one.returncode == two.returncode == 0 and one.stdout == two.stdout
    rows = [json.loads(x) for x in two.stdout.splitlines()]
    assert [r.get("kind") for r in rows] == ["generic"] * 20 + [None, None] + ["generic"] * 20
    assert "world: expected a list of rows, got 1" == rows[20]["error"] and "not JSON" in rows[21]["error"]
    assert all(r["selected"] == r["truth"]["true_index"] for r in rows if "truth" in r)


def test_a_pose_with_its_camera_at_D_does_not_explain_D():
    # the true pose (R = I, t = 0) has its centre at D = 0: atan2(0, 0) = 0 used to make it the best residual
    res = solve_scene(scene([[0, 0, 4], [3, 0, 4], [0, 3, 4], [0, 0, 0]], [[0, 0, 1], [3, 0, 4], [0, 3, 4], [1, 2, 3]]))
    assert res.selection["method"] == "residual" and res.selection["residuals_rad"][2].startswith("3.14159")
    assert res.selected != 2
