"""Dataset records: exact poses, float64 inputs as a peer receives them, relabelling, options, formats."""
import json

import numpy as np
import pytest
from flint import fmpq

from p3p_classify.errors import InputError
from p3p_classify.groundtruth.datasets import dataset, load_dataset, pose_distance, write_dataset
from p3p_classify.table.polynomials import condition_value
from tests.conftest import rational

KEYS = {"id", "scene_id", "kind", "world", "bearings", "image_points", "K", "poses", "true_index", "curve",
        "vanishing", "components", "truth", "rounding", "params", "labelling"}


def test_records_have_the_documented_keys(small):
    for rec in small:
        assert KEYS <= set(rec)
        assert len(rec["world"]) == len(rec["bearings"]) == 3 and all(len(p) == 3 for p in rec["world"])
    assert [r["id"] for r in small[:6]] == list(range(6))


def test_true_pose_is_the_exact_truth(small):
    for rec in small:
        if rec["curve"]:
            assert rec["true_index"] is None and rec["poses"] == []
            continue
        pose = rec["poses"][rec["true_index"]]
        assert pose["exact"] and pose["R"] == rec["truth"]["R"] and pose["t"] == rec["truth"]["t"]
        assert pose["depths"] == rec["truth"]["depths"]
    danger = [r for r in small if r["kind"] == "danger-cylinder"]
    assert all(r["poses"][r["true_index"]]["multiplicity"] == 2 for r in danger)


def test_float_inputs_are_the_exact_values_rounded_once(small):
    for rec in small:
        ex = rec["exact_input"]
        for key in ("world", "bearings"):
            assert rec[key] == [[int(rational(c).p) / int(rational(c).q) for c in row] for row in ex[key][:3]]
        for pix, u in zip(rec["image_points"], ex["bearings"]):
            u = [rational(c) for c in u]
            assert pix == [int((u[0] / u[2]).p) / int((u[0] / u[2]).q), int((u[1] / u[2]).p) / int((u[1] / u[2]).q)]
        # the true pose maps the exact world points onto their exact bearings
        R = [[rational(c) for c in row] for row in rec["truth"]["R"]]
        t = [rational(c) for c in rec["truth"]["t"]]
        for X, u, d in zip(ex["world"], ex["bearings"], rec["truth"]["depths"]):
            cam = [sum(R[i][j] * rational(X[j]) for j in range(3)) + t[i] for i in range(3)]
            assert cam == [rational(d) * rational(c) for c in u]
    assert small[0]["K"] == [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


def test_rounding_control(small):
    generic = [r for r in small if r["kind"] == "generic"]
    assert all(r["rounding"]["distance"] < 1e-12 for r in generic)
    assert all(r["rounding"]["max_angle_rad"] <= 1e-40 for r in generic)
    danger = [r for r in small if r["kind"] == "danger-cylinder"]
    # the double root splits or turns complex: the float input's nearest solution is far from the truth
    assert min(r["rounding"]["distance"] for r in danger) > 1e-12


def test_pose_distance_is_exact_at_tiny_distances():
    I = [[fmpq(1), 0, 0], [0, fmpq(1), 0], [0, 0, fmpq(1)]]
    t = [fmpq(0), fmpq(0), fmpq(5)]
    t2 = [fmpq(0), fmpq(0), fmpq(5) + fmpq(1, 10**20)]
    assert pose_distance(I, t2, I, t) == (0.0, pytest.approx(2e-21, rel=1e-12))


def test_relabel_all_gives_six_labellings_of_one_scene():
    recs = dataset(["r=0,a+b=1"], n=1, seed=5, relabel="all", rounding=False)
    assert len(recs) == 6 and {r["scene_id"] for r in recs} == {0} and [r["id"] for r in recs] == list(range(6))
    assert {tuple(r["labelling"]) for r in recs} == {(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)}
    assert len({json.dumps(r["truth"]["R"]) for r in recs}) == 1          # the pose does not depend on labels
    # r = 0 (A.B orthogonal) moves with the labels: p = 0 or q = 0 in other labellings
    where = {tuple(r["labelling"]): {"p", "q", "r"} & set(r["vanishing"]) for r in recs}
    assert where[(0, 1, 2)] == {"r"} and where[(1, 2, 0)] == {"q"} and where[(2, 0, 1)] == {"p"}
    for r in recs:
        params = tuple(rational(r["params"][k]) for k in "pqrab")
        assert all(condition_value(n, params) == 0 for n in r["vanishing"])


def test_options_fov_depth_range_offset():
    recs = dataset(["generic"], n=4, seed=2, fov_deg=60, depth_range=(20, 30), world_offset=1000, rounding=False)
    for r in recs:
        assert all(rational(d) >= 20 and rational(d) <= 30 for d in r["truth"]["depths"])
        assert all(b[2] >= np.cos(np.radians(30)) for b in r["bearings"])
        assert max(abs(c) for p in r["world"] for c in p) > 10          # the origin moved far away


def test_workers_give_the_same_records():
    # curve kinds too: their records carry curves, which must cross to the worker processes
    kinds = ["generic", "K=0", "circumcircle", "coplanar rays,K=0"]
    assert dataset(kinds, n=2, seed=4, rounding=False, workers=2) == \
        dataset(kinds, n=2, seed=4, rounding=False)


def test_bad_arguments():
    with pytest.raises(InputError, match="unknown kind"):
        dataset(["nope"], n=1)
    with pytest.raises(InputError, match="positive"):
        dataset(["generic"], n=0)
    with pytest.raises(InputError, match="relabel"):
        dataset(["generic"], n=1, relabel="some")


@pytest.mark.parametrize("suffix", [".jsonl", ".npz", ".parquet"])
def test_file_formats_round_trip(small, tmp_path, suffix):
    if suffix == ".parquet":
        pytest.importorskip("pyarrow")
    path = str(tmp_path / ("d" + suffix))
    write_dataset(small, path)
    back = load_dataset(path)
    assert len(back) == len(small)
    for a, b in zip(small, back):
        assert json.loads(json.dumps(a)) == json.loads(json.dumps(b))


def test_every_kind_builds_a_consistent_record():
    from p3p_classify.geometry.generator import KINDS
    recs = dataset(list(KINDS), n=1, seed=8)
    assert [r["kind"] for r in recs] == list(KINDS)
    for r in recs:
        assert r["curve"] == (r["true_index"] is None) == (r["poses"] == [])
        if r["kind"] == "circumcircle":
            assert r["curve"]
        if not r["curve"]:
            assert r["rounding"]["distance"] is not None


def test_binary_formats_go_to_streams_and_to_any_name(small, tmp_path):
    pytest.importorskip("pyarrow")
    import io
    for fmt in ("npz", "parquet"):
        buf = io.BytesIO()
        write_dataset(small[:3], buf, fmt)
        named = tmp_path / f"d.{fmt}.bin"             # fmt wins over the suffix; numpy adds no ".npz"
        write_dataset(small[:3], str(named), fmt)
        assert named.read_bytes()[:4] == buf.getvalue()[:4] and not (tmp_path / f"d.{fmt}.bin.npz").exists()
        back = load_dataset(str(named))                # read by its content, whatever its name
        assert [r["id"] for r in back] == [r["id"] for r in small[:3]]


def test_files_that_are_not_datasets_are_refused_in_words(tmp_path):
    cases = {
        "generate.jsonl": json.dumps({"id": 0, "kind": "generic", "world": [["1", "0", "0"]] * 3,
                                      "bearings": [["1", "0", "0"]] * 3}) + "\n",
        "other.jsonl": '{"x": 1}\n',
        "list.jsonl": "[1, 2]\n",
    }
    for name, text in cases.items():
        (tmp_path / name).write_text(text)
    with pytest.raises(InputError, match="generate` output"):
        load_dataset(str(tmp_path / "generate.jsonl"))
    with pytest.raises(InputError, match="no 'id'"):
        load_dataset(str(tmp_path / "other.jsonl"))
    with pytest.raises(InputError, match="not a dataset record"):
        load_dataset(str(tmp_path / "list.jsonl"))
    (tmp_path / "junk.npz").write_bytes(b"PK\x03\x04" + bytes(60))
    with pytest.raises(InputError, match="not an .npz dataset"):
        load_dataset(str(tmp_path / "junk.npz"))
    (tmp_path / "junk.bin").write_bytes(bytes(range(128, 256)))
    with pytest.raises(InputError, match="not a dataset"):
        load_dataset(str(tmp_path / "junk.bin"))
    with pytest.raises(FileNotFoundError):
        load_dataset(str(tmp_path / "missing.parquet"))


def test_fov_of_90_or_less_has_no_right_angle_kind():
    from p3p_classify.geometry.generator import RIGHT_ANGLES
    # an explicit kind with a right angle is refused before any work, in words
    with pytest.raises(InputError, match=r"right angle \(AOB and BOC\).*above 90"):
        dataset(["p=r=0"], n=1, fov_deg=90)
    # a mix leaves those kinds out and says so; every record fits the field of view
    with pytest.warns(UserWarning, match="leaves out r=0,a"):
        recs = dataset(["mix"], n=30, seed=3, fov_deg=80, rounding=False)
    assert len(recs) == 30 and not {r["kind"] for r in recs} & set(RIGHT_ANGLES)
    assert all(b[2] >= np.cos(np.radians(40)) for r in recs for b in r["bearings"])
    # the right-angle kinds do exist with a wider field of view (the claim is about 90 degrees only)
    recs = dataset(["p=r=0"], n=2, seed=1, fov_deg=120, rounding=False)
    assert all({"p", "r"} <= set(r["vanishing"]) for r in recs)


def test_mix_draws_again_when_a_kind_finds_no_scene(monkeypatch):
    import p3p_classify.groundtruth.datasets as ds
    real = ds.scene_records

    def picky(kind, rng, **options):          # one kind never fits: the mix must go on without it
        if kind == "K=0":
            raise ds.SceneNotPlaced("no K=0 scene within the field of view")
        return real(kind, rng, **options)
    monkeypatch.setattr(ds, "scene_records", picky)
    with pytest.warns(UserWarning, match=r"K=0 \(\d+ draws?\) found no scene"):
        recs = dataset(["mix"], n=40, seed=5, rounding=False)
    assert len(recs) == 40 and "K=0" not in {r["kind"] for r in recs}
