"""The scene generator: exact round trips through pose, strata hit or perturbed off, unreachable strata, Cayley rotations."""
import random

import pytest
from flint import fmpq

from p3p_classify.exact import linalg as la
from p3p_classify.table.decomposition import CONDITIONS
from p3p_classify.geometry.generator import CURVE_KINDS, KINDS, STRATA, UNREACHABLE, cayley, generate
from p3p_classify.geometry.scenes import scene
from p3p_classify.table.polynomials import condition_value
from p3p_classify.geometry.pose import solve_scene
from tests.conftest import record_truth, run_cli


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
        R, t = record_truth(rec)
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


def test_cayley_is_a_rotation():
    R = cayley((fmpq(1, 3), fmpq(-2, 5), fmpq(7, 4)))
    assert la.matmul(R, la.transpose(R)) == la.identity(fmpq(1)) and la.det(R) == 1


def test_perturb_must_keep_C_in_front():
    with pytest.raises(ValueError, match="perturb must be > -1"):
        generate("generic", random.Random(0), perturb=-1)
    out = run_cli("generate", "--perturb=-2")
    assert out.returncode == 2 and "perturb must be > -1" in out.stderr
    assert generate("generic", random.Random(0), perturb="1e-3")["truth"]["perturb"] == "1/1000"
