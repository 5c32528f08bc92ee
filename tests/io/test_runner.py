"""The streaming line runner: order, bounded reading, interruption, resume, dead workers, closed pipes."""
import itertools
import json
import os
import signal
import subprocess
import sys
import time
from types import SimpleNamespace

import pytest

from p3p_classify.io import runner
from p3p_classify.io.runner import CHUNK, ordered_map, run
from tests.conftest import ROOT, run_cli


def _echo_line(line: str, tag: str = "") -> dict:
    """A line function that answers a line with its text (and dies on a line saying so)."""
    if line == "die":
        os._exit(7)                   # the worker process ends, as a crash would end it
    return {"line": line + tag, "error": "odd" if line.endswith("1") else None}


def _ns(tmp_path, text: str, **options):
    src = tmp_path / "in.txt"
    src.write_text(text)
    settings = {"input": str(src), "output": str(tmp_path / "out.jsonl"), "workers": 1, "progress": "never"}
    return SimpleNamespace(**{**settings, **options})


def _rows(path):
    return [json.loads(ln) for ln in open(path, encoding="utf-8")]


@pytest.mark.parametrize("workers", [1, 2, 3])
def test_output_is_in_input_order_for_any_number_of_workers(tmp_path, capsys, workers):
    lines = [str(i) for i in range(5 * CHUNK + 7)]
    ns = _ns(tmp_path, "\n".join(lines) + "\n")
    ns.workers = workers
    assert run(ns, _echo_line, ("!",), "demo") == 0
    assert [r["line"] for r in _rows(ns.output)] == [ln + "!" for ln in lines]
    odd = sum(ln.endswith("1") for ln in lines)
    assert f"demo: {len(lines)} lines, {len(lines) - odd} solved, {odd} with errors" in capsys.readouterr().err


def test_the_input_is_read_lazily_with_a_bounded_number_of_chunks_in_flight():
    pulled = []

    def items():
        for i in itertools.count():
            pulled.append(i)
            yield i
    first = list(itertools.islice(ordered_map(abs, items(), workers=2), 5))
    assert first == [0, 1, 2, 3, 4]
    assert len(pulled) <= 5 + runner.WINDOW * 2 + 1          # an endless input still ends


def test_a_dead_worker_costs_only_its_own_chunk(tmp_path, capsys):
    lines = [str(i) for i in range(4 * CHUNK)]
    lines[CHUNK + 5] = "die"                                   # in the second chunk
    ns = _ns(tmp_path, "\n".join(lines) + "\n", workers=2)
    assert run(ns, _echo_line, (), "demo") == 0
    rows = _rows(ns.output)
    assert len(rows) == len(lines)
    dead = [i for i, r in enumerate(rows) if "worker process died" in (r["error"] or "")]
    assert dead == list(range(CHUNK, 2 * CHUNK))               # retried once, then one error per line
    assert rows[CHUNK]["error"].startswith("internal error")
    assert [r["line"] for i, r in enumerate(rows) if i not in dead] == [ln for i, ln in enumerate(lines) if i not in dead]
    assert f"({CHUNK} internal: a bug, please report)" in capsys.readouterr().err


def test_ordered_map_says_when_a_worker_died_twice():
    from p3p_classify.errors import InternalError
    with pytest.raises(InternalError, match="died twice"):
        list(ordered_map(_echo_line, ["a", "die", "b"], workers=2))


# ---- the command line: interruption, resume, closed pipes ---------------------------------------------

def _batch_input(path, n: int) -> None:
    """n generic batch lines (distinct rationals, every one solved)."""
    import random
    rng = random.Random(5)
    with open(path, "w") as fh:
        for i in range(n):
            v = [f"{rng.randint(-97, 97)}/97" for _ in range(3)] + [f"{rng.randint(1, 290)}/97" for _ in range(2)]
            fh.write(json.dumps({**dict(zip("pqrab", v)), "id": i}) + "\n")


@pytest.fixture(scope="module")
def batch_files(tmp_path_factory):
    """An input of 6000 lines and the output of an uninterrupted run."""
    d = tmp_path_factory.mktemp("resume")
    _batch_input(d / "in.jsonl", 6000)
    full = run_cli("batch", d / "in.jsonl", "-o", d / "full.jsonl")
    assert full.returncode == 0, full.stderr
    return d


def _interrupt(args, out, signum, env=None, then=None):
    """Start ``p3p-classify ARGS``, signal it once some lines are in ``out`` (and at once again with ``then``),
    return (status, stderr)."""
    proc = subprocess.Popen([sys.executable, "-m", "p3p_classify", *map(str, args)], stderr=subprocess.PIPE,
                            text=True, env=env)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        if os.path.exists(out) and os.path.getsize(out) > 0:
            break
        time.sleep(0.02)
    proc.send_signal(signum)
    if then is not None:
        proc.send_signal(then)
    _, err = proc.communicate(timeout=120)
    return proc.returncode, err


@pytest.mark.parametrize("signum,status,workers", [(signal.SIGINT, 130, 1), (signal.SIGTERM, 143, 2)])
def test_an_interrupted_batch_resumes_to_the_same_bytes(batch_files, tmp_path, signum, status, workers):
    d, out = batch_files, tmp_path / "out.jsonl"
    code, err = _interrupt(["batch", d / "in.jsonl", "-o", out, "--workers", workers], out, signum)
    assert code == status, err
    assert "Traceback" not in err and f"lines ({signal.Signals(signum).name}); rerun with --resume" in err
    written = out.read_bytes()
    done = int(err.split("interrupted after ")[1].split()[0])
    assert written.endswith(b"\n") and written.count(b"\n") == done < 6000      # only complete lines
    again = run_cli("batch", d / "in.jsonl", "-o", out, "--workers", workers, "--resume")
    assert again.returncode == 0, again.stderr
    assert f"({done} already in {out}, {6000 - done} new)" in again.stderr
    assert out.read_bytes() == (d / "full.jsonl").read_bytes()


@pytest.mark.parametrize("first,second", [(signal.SIGINT, signal.SIGINT), (signal.SIGINT, signal.SIGTERM),
                                          (signal.SIGTERM, signal.SIGINT)])
def test_a_second_signal_during_the_clean_up_stops_the_workers_without_a_hang(batch_files, tmp_path, first, second):
    # Ctrl-C pressed twice (or timeout's SIGTERM after it): one interrupts, the other only stops the workers;
    # the summary still counts the lines on disk and the run resumes to the same bytes.  (Two signals that
    # arrive together are handled in the order of their numbers, so either may be the interrupting one.)
    d, out = batch_files, tmp_path / "out.jsonl"
    code, err = _interrupt(["batch", d / "in.jsonl", "-o", out, "--workers", 2], out, first, then=second)
    assert code in (130, 143), err
    assert "Traceback" not in err and "Exception" not in err, err
    done = int(err.split("interrupted after ")[1].split()[0])
    assert out.read_bytes().count(b"\n") == done
    again = run_cli("batch", d / "in.jsonl", "-o", out, "--workers", 2, "--resume")
    assert again.returncode == 0 and out.read_bytes() == (d / "full.jsonl").read_bytes(), again.stderr


def test_resume_cuts_a_partial_last_line_and_refuses_another_run_s_output(batch_files, tmp_path):
    d, out = batch_files, tmp_path / "out.jsonl"
    head = b"".join(open(d / "full.jsonl", "rb").readlines()[:300])
    out.write_bytes(head[:-40])                                        # a killed run: line 300 is cut
    assert run_cli("batch", d / "in.jsonl", "-o", out, "--resume").returncode == 0
    assert out.read_bytes() == (d / "full.jsonl").read_bytes()
    out.write_bytes(head)
    other = run_cli("batch", d / "in.jsonl", "-o", out, "--resume", "--digits", "12")
    assert other.returncode == 2 and "not what this input and these options give" in other.stderr
    assert out.read_bytes() == head                                    # left as it is
    (tmp_path / "short.jsonl").write_text("\n".join(open(d / "in.jsonl").read().splitlines()[:10]) + "\n")
    short = run_cli("batch", tmp_path / "short.jsonl", "-o", out, "--resume")
    assert short.returncode == 2 and "has 300 lines but the input only 10" in short.stderr
    assert "needs the output file" in run_cli("batch", d / "in.jsonl", "--resume").stderr
    fresh = tmp_path / "fresh.jsonl"                                   # nothing there yet: a plain run
    assert run_cli("batch", tmp_path / "short.jsonl", "-o", fresh, "--resume").returncode == 0
    assert fresh.read_bytes() == b"".join(open(d / "full.jsonl", "rb").readlines()[:10])


def test_pose_batch_resumes_too(tmp_path):
    scenes = run_cli("generate", "-n", "40", "--seed", "3")
    (tmp_path / "in.jsonl").write_text(scenes.stdout)
    full = run_cli("pose-batch", tmp_path / "in.jsonl", "-o", tmp_path / "full.jsonl")
    assert full.returncode == 0, full.stderr
    out = tmp_path / "out.jsonl"
    out.write_bytes(b"".join(open(tmp_path / "full.jsonl", "rb").readlines()[:17]))
    assert run_cli("pose-batch", tmp_path / "in.jsonl", "-o", out, "--resume", "--workers", "2").returncode == 0
    assert out.read_bytes() == (tmp_path / "full.jsonl").read_bytes()


@pytest.mark.parametrize("workers", ["1", "2"])
def test_a_closed_pipe_ends_quietly(batch_files, workers):
    cmd = f"{sys.executable} -m p3p_classify batch {batch_files / 'in.jsonl'} --workers {workers} | head -n 2"
    out = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], capture_output=True, text=True, timeout=120,
                         cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert out.returncode == 141 and out.stderr == "" and len(out.stdout.splitlines()) == 2


def test_standard_input_is_streamed(batch_files):
    data = open(batch_files / "in.jsonl").read()
    out = run_cli("batch", "-", "--progress", "always", stdin=data)
    assert out.returncode == 0 and out.stdout == open(batch_files / "full.jsonl").read()
    assert "6000 lines" in out.stderr                   # the progress bar counts without a total
