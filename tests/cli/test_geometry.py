"""generate and pose-batch on the command line: round trips, bad lines, help, broken pipes, full disks, workers."""
import json
import os
import subprocess
import sys

import pytest

from p3p_classify.geometry.generator import KINDS
from tests.conftest import ROOT, run_cli


def test_generate_rejects_a_negative_count():
    r = run_cli("generate", "-n", "-5")
    assert r.returncode == 2 and "must be at least 1" in r.stderr and "Traceback" not in r.stderr


def test_generate_help_lists_kinds_one_per_line_quoted():
    out = run_cli("generate", "--help").stdout
    for kind in KINDS:
        assert f"  '{kind}'\n" in out
    assert "number of scenes" in out and "output file" in out and "random seed" in out


def test_generate_has_ids_and_a_singular_message():
    r = run_cli("generate", "-n", "1", "--seed", "3")
    assert json.loads(r.stdout)["id"] == 0 and r.stderr.strip() == "generate: 1 generic scene"


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
def test_generate_on_a_full_disk():
    r = run_cli("generate", "-n", "3", "-o", "/dev/full")
    assert r.returncode == 1 and r.stderr.startswith("error: No space left on device") and "Traceback" not in r.stderr


def test_generate_into_a_closed_pipe_is_quiet():
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen([sys.executable, "-m", "p3p_classify", "generate", "-n", "400", "--seed", "1"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    proc.stdout.readline()
    proc.stdout.close()                     # the reader goes away, as `| head -1` does
    err = proc.stderr.read().decode()
    proc.wait(timeout=120)
    assert "Traceback" not in err and "BrokenPipe" not in err


def test_pose_batch_exact_echo_and_binary(tmp_path):
    line = run_cli("generate", "-n", "1", "--seed", "2", "--points", "3").stdout
    src = tmp_path / "s.jsonl"
    src.write_text(line)
    out = json.loads(run_cli("pose-batch", src, "--exact", "--echo-input").stdout)
    rec = json.loads(line)
    assert out["id"] == 0 and out["world"] == rec["world"] and out["bearings"] == rec["bearings"]
    true = out["poses"][rec["truth"]["true_index"]]
    assert true["R"] == rec["truth"]["R"] and true["t"] == rec["truth"]["t"]
    # floats fed back as JSON numbers: --numbers binary reads 0.1 as the float64 0.1, not 1/10
    floats = {"world": [[0.1, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
              "bearings": [[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, 0.6, 0.8]]}
    src.write_text(json.dumps(floats) + "\n")
    dec = json.loads(run_cli("pose-batch", src, "--echo-input").stdout)
    binary = json.loads(run_cli("pose-batch", src, "--echo-input", "--numbers", "binary").stdout)
    assert dec["world"][0][0] == "1/10" and binary["world"][0][0] == "3602879701896397/36028797018963968"


def test_pose_batch_new_options_keep_specific_errors(tmp_path):
    src = tmp_path / "bad.jsonl"
    src.write_text('{"world": [[0,0,0],[1,0,0],[0,1,0]], "bearings": [[0,0,1],[1e400,0,1],[0,1,1]]}\n'
                   '{"world": [1,2,3], "bearings": [[0,0,1],[1,0,1],[0,1,1]]}\n')
    out = run_cli("pose-batch", src, "--numbers", "binary", "--echo-input").stdout
    binary = [json.loads(ln)["error"] for ln in out.splitlines()]
    assert binary[0] == "not a finite number: inf (for the JSON number 1e400 read as a float64)"
    assert binary[1].startswith("world[0]: expected 3 coordinates, got the number 1")
    echoed = [json.loads(ln)["error"] for ln in run_cli("pose-batch", src, "--echo-input").stdout.splitlines()]
    assert echoed[0] is None and echoed[1] == binary[1]


def test_generate_then_pose_batch_round_trip(tmp_path):
    scenes = tmp_path / "scenes.jsonl"
    out = run_cli("generate", "--kind", "danger-cylinder", "-n", "3", "--seed", "4", "-o", str(scenes))
    assert out.returncode == 0, out.stderr
    lines = scenes.read_text().splitlines()
    bad = ['not json', '[1, 2]', '{"world": [[0,0,0],[1,0,0],[0,1,0]], "bearings": [[0,0,1],[0,1,1],[NaN,0,1]]}',
           '{"bearings": []}', '{"world": [[0,0,0],[1,0,0],[0,1,0]], "bearings": [[0,0,1],[0,1,1],[1,0,1]], "poses": 1}']
    inp = "\n".join(lines[:1] + bad + lines[1:]) + "\n"
    out = run_cli("pose-batch", "-", "--digits", "25", stdin=inp)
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
    out = run_cli("generate", "--kind", "nonsense")
    assert out.returncode != 0 and "unknown kind" in out.stderr and "'coplanar rays,K=0'" in out.stderr


def test_pose_batch_rejects_bad_digits():
    out = run_cli("pose-batch", "-", "--digits", "0", stdin="")
    assert out.returncode == 2 and "at least 1" in out.stderr


def test_pose_batch_workers_keep_the_order(tmp_path):
    scenes = tmp_path / "scenes.jsonl"
    assert run_cli("generate", "--kind", "generic", "-n", "40", "--seed", "9", "-o", str(scenes)).returncode == 0
    lines = scenes.read_text().splitlines()
    inp = "\n".join(lines[:20] + ['{"world": 1}', "oops"] + lines[20:]) + "\n"
    one = run_cli("pose-batch", "-", "--digits", "12", stdin=inp)
    two = run_cli("pose-batch", "-", "--digits", "12", "--workers", "2", stdin=inp)
    assert one.returncode == two.returncode == 0 and one.stdout == two.stdout
    rows = [json.loads(x) for x in two.stdout.splitlines()]
    assert [r.get("kind") for r in rows] == ["generic"] * 20 + [None, None] + ["generic"] * 20
    assert "world: expected a list of rows, got 1" == rows[20]["error"] and "not JSON" in rows[21]["error"]
    assert all(r["selected"] == r["truth"]["true_index"] for r in rows if "truth" in r)
