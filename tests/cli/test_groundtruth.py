"""The `dataset` and `evaluate` subcommands, end to end."""
import json

from tests.conftest import run_cli


def test_dataset_then_evaluate_json(tmp_path):
    data = tmp_path / "d.jsonl"
    r = run_cli("dataset", "--kind", "generic", "--kind", "coplanar rays,K=0", "-n", "3", "--seed", "1",
                "--relabel", "random", "-o", data)
    assert r.returncode == 0, r.stderr
    assert "6 records from 6 scenes" in r.stderr
    lines = [json.loads(ln) for ln in data.read_text().splitlines()]
    assert {"id", "scene_id", "kind", "world", "bearings", "poses", "true_index", "curve"} <= set(lines[0])
    mod = tmp_path / "fake_solver.py"
    mod.write_text("def none(bearings, world):\n    return []\n")
    out = tmp_path / "r.json"
    r = run_cli("evaluate", data, "--solver", "poselib", "--solver", "fake_solver:none", "--json", "-o", out,
                env={**__import__("os").environ, "PYTHONPATH": f"{tmp_path}:{__import__('os').environ.get('PYTHONPATH', '')}"})
    assert r.returncode == 0, r.stderr
    rep = json.loads(out.read_text())
    rows = {(row["solver"], row["kind"]): row for row in rep["rows"]}
    assert set(rows) == {(s, k) for s in ("poselib", "fake_solver:none") for k in ("generic", "coplanar rays,K=0")}
    row = rows[("fake_solver:none", "generic")]
    assert row["found"] == {"1e-04": 0.0, "1e-06": 0.0, "1e-09": 0.0} and row["n"] == 3
    for key in ("recovered", "spurious", "nan", "invalid", "duplicates"):
        assert key in row


def test_evaluate_table_and_errors(tmp_path):
    data = tmp_path / "d.npz"
    assert run_cli("dataset", "-n", "2", "-o", data, "--no-rounding").returncode == 0
    r = run_cli("evaluate", data, "--solver", "opencv-p3p")
    assert r.returncode == 0 and "opencv-p3p" in r.stdout and "found 1e-06" in r.stdout
    r = run_cli("evaluate", data, "--solver", "nope")
    assert r.returncode == 2 and r.stderr.startswith("error: unknown solver")
    r = run_cli("dataset", "--kind", "nope")
    assert r.returncode == 2 and "'generic'" in r.stderr


def test_binary_dataset_on_standard_output(tmp_path):
    import subprocess
    import sys
    for fmt, magic in (("npz", b"PK\x03\x04"), ("parquet", b"PAR1")):
        r = subprocess.run([sys.executable, "-m", "p3p_classify", "dataset", "-n", "2", "--no-rounding",
                            "--format", fmt], capture_output=True, timeout=600)
        assert r.returncode == 0 and r.stdout[:4] == magic, r.stderr
        path = tmp_path / f"out-{fmt}"
        path.write_bytes(r.stdout)
        r = run_cli("evaluate", path, "--solver", "poselib")
        assert r.returncode == 0 and "poselib  generic  2" in r.stdout, r.stderr


def test_evaluate_on_a_generate_file_is_an_input_error(tmp_path):
    scenes = tmp_path / "scenes.jsonl"
    assert run_cli("generate", "-n", "2", "-o", scenes).returncode == 0
    r = run_cli("evaluate", scenes, "--solver", "poselib")
    assert r.returncode == 2 and "generate` output" in r.stderr and "internal" not in r.stderr
