"""generate and pose-batch on the command line: bad counts, help, broken pipes, full disks, new options."""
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
