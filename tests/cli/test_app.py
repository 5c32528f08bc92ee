"""The command line's front end: help, arguments, exit codes, words, and no tracebacks."""
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from p3p_classify.cli.app import build_parser, main
from p3p_classify.errors import InternalError, PrecisionError
from tests.conftest import ROOT, run_cli

GENERIC = ("-1/3", "2/5", "-1/7", "6/5", "3/4")
TS13 = ("0", "1/2", "0", "1/3", "2/3")


def _subcommands():
    parser = build_parser()
    action = next(a for a in parser._actions if a.dest == "command")
    return sorted(action.choices)


def test_every_subcommand_has_help():
    assert set(_subcommands()) >= {"solve", "batch", "derive", "pose-batch", "generate", "map"}
    for cmd in [[]] + [[c] for c in _subcommands()]:
        out = run_cli(*cmd, "--help")
        assert out.returncode == 0 and out.stdout.startswith("usage: p3p-classify"), (cmd, out.stderr)
        assert "Traceback" not in out.stderr and out.stderr == ""
    solve_help = run_cli("solve", "--help").stdout
    assert "P Q R A B" in solve_help and "2 cos(angle BOC)" in solve_help and "--verify [ROUTE]" in solve_help


def test_version_and_python_dash_m():
    import p3p_classify
    out = run_cli("--version")
    assert out.returncode == 0 and out.stdout.strip() == f"p3p-classify {p3p_classify.__version__}"
    out = subprocess.run([sys.executable, "-m", "p3p_classify", "solve", *TS13, "--json"], capture_output=True,
                         text=True, cwd=ROOT, timeout=120)
    assert out.returncode == 0 and json.loads(out.stdout)["solutions"][0]["x"] == "4"


@pytest.mark.parametrize("args, words", [
    (["solve", "1", "1", "1"], "the following arguments are required: A, B"),
    (["solve"], "the following arguments are required: P, Q, R, A, B"),
    (["solve", "1", "-inf", "1", "1", "1"], "not a finite number: '-inf' (for q)"),
    (["solve", "1", "1", "-nan", "1", "1"], "not a finite number: '-nan' (for r)"),
    (["solve", "1", "1", "1", "-e5", "1"], "not a number: '-e5' (for a)"),
    (["solve", "1", "1", "1", "1", "1/0"], "zero denominator in '1/0' (for b)"),
    (["solve", "1", "1", "1", "1", "1", "--verify", "nope"], "unrecognized arguments: nope"),
    (["solve", "1", "1", "1", "1", "1", "--verify=nope"], "invalid choice: 'nope'"),
    (["batch", "-", "--workers", "0"], "must be at least 1, got 0"),
    (["batch", "-", "--workers", "-3"], "must be at least 1, got -3"),
    (["pose-batch", "-", "--workers", "-3"], "must be at least 1, got -3"),
    (["solve", *GENERIC, "--digits", "-5"], "must be at least 1, got -5"),
    (["derive", "--check", "--only", "nope"], "unknown check"),
])
def test_bad_arguments_get_exit_2_and_a_message(args, words):
    out = run_cli(*args, stdin="")
    assert out.returncode == 2, out
    assert words in out.stderr and "Traceback" not in out.stderr


def test_negative_values_and_dash_file_names_are_kept_as_typed(tmp_path):
    out = run_cli("solve", *GENERIC, "--json")
    assert out.returncode == 0 and json.loads(out.stdout)["components"] == [1]
    out = subprocess.run([sys.executable, "-m", "p3p_classify", "batch", "-", "-o", "-1.jsonl"], cwd=tmp_path,
                         input='{"p":0,"q":"1/2","r":0,"a":"1/3","b":"2/3"}\n', capture_output=True, text=True,
                         env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=120)
    assert out.returncode == 0, out.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["-1.jsonl"]        # was " -1.jsonl"
    out = run_cli("map", "--fixed", "r=1/2,a=1,b=1", "--x", "p", "-2", "-1", "2", "--y", "q", "-1/2", "1/2", "2")
    assert out.returncode == 0 and out.stdout.count("\n") >= 4, out.stderr


def test_verify_takes_an_optional_route_and_keeps_the_five_values():
    for args in (["--verify", *GENERIC], [*GENERIC, "--verify"], [*GENERIC, "--verify", "oracle"],
                 [*GENERIC, "--verify=oracle"]):
        out = run_cli("solve", *args)
        assert out.returncode == 0, (args, out.stderr)
        assert "verified        the independent route" in out.stdout, args
    assert "verified" not in run_cli("solve", *GENERIC).stdout


def test_exact_changes_the_text_output():
    plain, exact = run_cli("solve", *TS13).stdout, run_cli("solve", *TS13, "--exact").stdout
    assert "is the root of" not in plain
    assert "x is the root of t - 4 in [4, 4]" in exact and "y is the root of t^2 - 26/4" not in exact
    assert "y is the root of 4t^2 - 26 in" in exact or "y is the root of 2t^2 - 13 in" in exact


def test_text_output_in_words():
    out = run_cli("solve", *TS13).stdout
    assert "r = 0 (the seed's I5): r = 2 cos(angle AOB) is 0" in out
    assert "p = 0 (the seed's I7)" in out and "ab1 = 0: a + b - 1" in out and "pmr = 0: p - r" in out
    assert "rays            not coplanar" in out and "docs/glossary.md" in out
    curve = run_cli("solve", "-1", "-1", "-1", "1", "1").stdout
    assert "coplanar rays (G = 0)" in curve and "x + y + 1 = 0, a curve of solutions" in curve
    assert "1 complex, 1 real, 1 physical; and a curve of solutions" in curve
    unreal = run_cli("solve", *GENERIC[:4], "-3").stdout
    assert "no real scene has these parameters; it fails: the sides are positive (a > 0, b > 0)" in unreal


@pytest.mark.parametrize("error, code, words", [
    (PrecisionError("could not separate"), 3, "error: precision limit reached: could not separate"),
    (InternalError("routes disagree"), 4, "error: internal error (a bug, please report): routes disagree"),
    (ZeroDivisionError("boom"), 4, "error: internal error (a bug, please report): ZeroDivisionError: boom"),
    (KeyboardInterrupt(), 130, "interrupted"),
])
def test_error_classes_map_to_exit_codes(monkeypatch, capsys, error, code, words):
    import p3p_classify.engine.solve as engine

    def fail(*args, **kwargs):
        raise error
    monkeypatch.setattr(engine, "solve", fail)
    assert main(["solve", *GENERIC]) == code
    err = capsys.readouterr().err
    assert err.strip() == words


def _closed_pipe(args):
    """Run with stdout a pipe whose reader has gone (as `| head` does)."""
    r, w = os.pipe()
    os.close(r)
    proc = subprocess.run([sys.executable, "-m", "p3p_classify", *args], stdout=w, stderr=subprocess.PIPE,
                          stdin=subprocess.DEVNULL, text=True, timeout=300)
    os.close(w)
    return proc


@pytest.mark.parametrize("args", [["solve", *GENERIC, "--json"], ["solve", *GENERIC], ["derive", "--list"],
                                  ["--help"], ["generate", "-n", "3", "--seed", "1"]])
def test_a_closed_pipe_is_quiet(args):
    out = _closed_pipe(args)
    assert out.stderr == "", out.stderr
    assert out.returncode == (0 if args == ["--help"] else 141)     # argparse itself ignores a failed help write


def test_a_closed_pipe_is_quiet_in_batch(tmp_path):
    src = tmp_path / "in.jsonl"
    src.write_text('{"p":0,"q":"1/2","r":0,"a":"1/3","b":"2/3"}\n' * 300)
    for workers in ("1", "2"):
        out = _closed_pipe(["batch", str(src), "--workers", workers])
        assert out.returncode == 141 and "Traceback" not in out.stderr and "Exception" not in out.stderr


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
def test_a_full_disk_is_an_error_line(tmp_path):
    src = tmp_path / "in.jsonl"
    src.write_text('{"p":0,"q":"1/2","r":0,"a":"1/3","b":"2/3"}\n' * 3)
    for args in (["solve", *GENERIC], ["solve", *GENERIC, "--json"], ["batch", str(src)], ["derive", "--list"]):
        with open("/dev/full", "w") as full:
            out = subprocess.run([sys.executable, "-m", "p3p_classify", *args], stdout=full, stderr=subprocess.PIPE,
                                 text=True, timeout=300)
        assert out.returncode == 1, (args, out.stderr)
        assert out.stderr.strip() == "error: cannot write to standard output: No space left on device", out.stderr
    out = run_cli("batch", str(src), "-o", "/dev/full")          # the final flush fails
    assert out.returncode == 1 and "error: cannot write /dev/full: No space left on device" in out.stderr
    assert "Traceback" not in out.stderr


@pytest.mark.parametrize("workers", ["1", "2"])
def test_ctrl_c_stops_the_batch_quietly(tmp_path, workers):
    src = tmp_path / "in.jsonl"
    src.write_text("".join(json.dumps({k: f"{(7 * i + j) % 23 - 11}/{i % 7 + 1}" for j, k in enumerate("pqrab")})
                           + "\n" for i in range(40000)))
    proc = subprocess.Popen([sys.executable, "-m", "p3p_classify", "batch", str(src), "-o", str(tmp_path / "out.jsonl"),
                             "--workers", workers, "--progress", "always"], stderr=subprocess.PIPE,
                            start_new_session=True)
    seen = b""
    while b"lines" not in seen:           # the batch is running (past start-up)
        byte = proc.stderr.read(1)
        assert byte, "the batch ended before it could be interrupted"
        seen += byte
    time.sleep(0.3)
    os.killpg(proc.pid, signal.SIGINT)    # as Ctrl-C in a terminal: the whole process group
    err = (seen + proc.stderr.read()).decode()
    assert proc.wait(timeout=60) == 130
    assert "Traceback" not in err and "KeyboardInterrupt" not in err
    assert "interrupted after" in err and err.rstrip().endswith("interrupted")
    done = (tmp_path / "out.jsonl").read_text().splitlines()
    assert all(json.loads(line)["error"] is None or "error" in json.loads(line) for line in done)


def test_stdin_dash_is_read():
    out = run_cli("batch", "-", stdin='{"p":0,"q":"1/2","r":0,"a":"1/3","b":"2/3"}\n')
    assert out.returncode == 0 and json.loads(out.stdout)["solutions"][0]["x"] == "4"


def test_text_mode_reads_curves_and_realizability():
    """Curves are {"equation", "physical"}; realizable says what fails, or that nothing is physical."""
    from p3p_classify import solve
    from p3p_classify.cli.app import solve_text
    from p3p_classify.io.report import result_to_dict
    d = result_to_dict(solve(-1, -1, -1, 1, 1))
    shown = ["-1", "-1", "-1", "1", "1"]
    assert d["curves"] == [{"equation": "x + y + 1", "physical": False}]
    text = solve_text(d, shown)
    assert "x + y + 1 = 0, a curve of solutions: no physical point" in text
    assert "realizable      yes, some real scene has these parameters\n" in text
    bad = {**d, "realizable": {"realizable": False, "angle_conditions": True, "has_physical_solution": True,
                               "failed": ["triangle_inequalities", "some_new_condition"]}}
    assert "it fails: the sides sqrt(a), sqrt(b), 1 form a triangle; some_new_condition\n" in solve_text(bad, shown)
    none = {**d, "realizable": {"realizable": False, "angle_conditions": True, "has_physical_solution": False,
                                "failed": []}}
    assert "realizable      no real scene has these parameters; no physical solution\n" in solve_text(none, shown)
