"""evaluate() with fake solvers whose answers are known: the counts must come out exactly."""
import numpy as np
import pytest

from p3p_classify.errors import InputError
from p3p_classify.geometry.pose import rodrigues
from p3p_classify.groundtruth.evaluation import evaluate, tol_key
from p3p_classify.groundtruth.peers import rotation_from_rvec
from tests.conftest import as_float, record_truth_arrays


def _key(bearings, world):
    return np.asarray(bearings, dtype=float)[:3].tobytes() + np.asarray(world, dtype=float)[:3].tobytes()


def _lookup(data):
    """(bearings, world) bytes -> record, so a fake solver can answer from the exact truth.  Bearings alone
    are not enough: danger-cylinder scenes of different sizes can share their bearings."""
    return {_key(r["bearings"], r["world"]): r for r in data}


def _fake(data, answer):
    table = _lookup(data)

    def solver(bearings, world):
        return answer(table[_key(bearings, world)])
    return solver


def _rows(rep):
    return {r["kind"]: r for r in rep.rows}


def test_truth_rounded(small):
    rep = evaluate(small, [("truth", _fake(small, lambda r: [record_truth_arrays(r)] if not r["curve"] else []))])
    rows = _rows(rep)
    for kind in ("generic", "danger-cylinder", "a0=0"):
        row = rows[kind]
        assert row["found"] == {"1e-04": 1.0, "1e-06": 1.0, "1e-09": 1.0}
        assert row["spurious"] == row["nan"] == row["invalid"] == row["unmatched"] == row["duplicates"] == 0
        expected = np.mean([1 / len(r["poses"]) for r in small if r["kind"] == kind])
        assert row["recovered"] == pytest.approx(expected)
        assert row["explained"] == {"1e-04": 0.0, "1e-06": 0.0, "1e-09": 0.0}
    assert rows["circumcircle"]["n"] == 0 and rows["circumcircle"]["curve_n"] == 2
    assert rows["circumcircle"]["curve_valid"] == 0.0


def test_nothing(small):
    rows = _rows(evaluate(small, [lambda bearings, world: []]))
    g = rows["generic"]
    assert g["n"] == 6 and g["found"]["1e-06"] == 0.0 and g["recovered"] == 0.0 and g["spurious"] == 0
    assert g["rotation_error"] is None
    # danger-cylinder misses explained by the rounding control = scenes whose float input has no solution that close
    d = [r for r in small if r["kind"] == "danger-cylinder"]
    assert rows["danger-cylinder"]["explained"]["1e-06"] == np.mean([r["rounding"]["distance"] > 1e-6 for r in d])


def test_truth_plus_a_pose_behind_the_camera(small):
    def answer(rec):
        R, t = record_truth_arrays(rec)
        return [(R, t), (R, t - np.array([0, 0, 1e4]))]
    rows = _rows(evaluate([r for r in small if not r["curve"]], [("behind", _fake(small, answer))]))
    for row in rows.values():
        assert row["found"]["1e-09"] == 1.0 and row["invalid"] == 1.0 and row["spurious"] == 1.0
        assert row["nan"] == row["unmatched"] == row["duplicates"] == 0


def test_a_nan_pose(small):
    def answer(rec):
        R, t = record_truth_arrays(rec)
        return [(np.full((3, 3), np.nan), t), (R, t)]
    rows = _rows(evaluate([r for r in small if not r["curve"]], [("nan", _fake(small, answer))]))
    assert all(row["nan"] == 1.0 and row["spurious"] == 1.0 and row["found"]["1e-06"] == 1.0 for row in rows.values())


def test_a_valid_unmatched_pose(small):
    def answer(rec):
        R, t = record_truth_arrays(rec)
        return [(R, t * (1 + 1e-4))]          # explains the bearings to ~1e-4 rad, 1e-4 from the truth
    rows = _rows(evaluate([r for r in small if r["kind"] == "generic"], [("off", _fake(small, answer))],
                          tols=(1e-6,), residual_tol=1e-2))
    assert rows["generic"]["unmatched"] == 1.0 and rows["generic"]["invalid"] == 0 and rows["generic"]["found"]["1e-06"] == 0


def test_duplicates_respect_multiplicity(small):
    def answer(rec):
        pose = record_truth_arrays(rec)
        return [pose, pose]
    rows = _rows(evaluate([r for r in small if not r["curve"]], [("twice", _fake(small, answer))]))
    assert rows["generic"]["duplicates"] == 1.0          # a simple true pose returned twice
    assert rows["danger-cylinder"]["duplicates"] == 0.0  # the true pose is double: two hits are expected
    assert rows["danger-cylinder"]["spurious"] == 0.0


def test_every_exact_pose_and_the_rvec_convention(small):
    def answer(rec):
        return [(rodrigues(np.array([[as_float(c) for c in row] for row in p["R"]])), np.array([as_float(c) for c in p["t"]]))
                for p in rec["poses"]]
    rows = _rows(evaluate([r for r in small if not r["curve"]], [("all", _fake(small, answer))], rvec=True))
    assert all(row["recovered"] == 1.0 and row["found"]["1e-06"] == 1.0 and row["spurious"] == 0 for row in rows.values())
    assert np.allclose(rotation_from_rvec([0, 0, np.pi / 2]), [[0, -1, 0], [1, 0, 0], [0, 0, 1]])


def test_a_solver_that_raises_is_counted(small):
    def broken(bearings, world):
        raise RuntimeError("boom")
    rows = _rows(evaluate(small, [broken]))
    assert rows["generic"]["errors"] == 6 and rows["generic"]["found"]["1e-04"] == 0.0


def test_strata_rows_and_keys(small):
    rep = evaluate(small, [lambda b, w: []], tols=(1e-3, 5e-7))
    assert rep.tolerances == ["1e-03", "5e-07"] and tol_key(1.5e-6) == "1.5e-06"
    assert {r["stratum"] for r in rep.strata_rows if r["kind"] == "a0=0"} == {"a0"}
    assert "generic" in rep.table() and rep.markdown().startswith("| solver")
    assert "stratum" in rep.table(by_stratum=True).splitlines()[0] and "| a0 |" in rep.markdown(by_stratum=True)


def test_bad_solver_names():
    with pytest.raises(InputError, match="unknown solver"):
        evaluate([], ["nope"])
    with pytest.raises(InputError, match="cannot load"):
        evaluate([], ["no_such_module_xyz:f"])


def test_a_solver_module_in_the_current_directory_is_found(small, tmp_path, monkeypatch):
    # an installed p3p-classify script does not put the current directory on sys.path
    (tmp_path / "solver_beside_me.py").write_text("def solve(bearings, world):\n    return []\n")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr("sys.path", [p for p in __import__("sys").path if p not in ("", str(tmp_path))])
    rows = _rows(evaluate(small[:2], ["solver_beside_me:solve"]))
    assert rows["generic"]["found"]["1e-04"] == 0.0


def test_a_broken_solver_is_named_below_the_table(small):
    def broken(bearings, world):
        raise RuntimeError("boom")
    rep = evaluate(small[:6], [broken, lambda b, w: []])
    notes = [ln for ln in rep.table().splitlines() if "calls raised" in ln]
    assert notes == ["broken on generic: 6 of 6 calls raised an exception or returned something that is not a "
                     "list of (R, t); counted as returning no pose"]
    assert "- broken on generic: 6 of 6 calls raised" in rep.markdown()
