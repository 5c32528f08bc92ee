"""The dask backend: a LocalCluster of 2 workers writes the same bytes as a local run."""
import json
import os
import random
from types import SimpleNamespace

import pytest

from tests.conftest import run_cli

pytest.importorskip("distributed")


def _line(line: str) -> dict:
    """A test line function that kills its worker process on the line "die"."""
    if line == "die":
        os._exit(7)
    return {"line": line, "error": None}


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    d = tmp_path_factory.mktemp("dask")
    rng = random.Random(11)
    with open(d / "batch.jsonl", "w") as fh:
        for i in range(1500):
            v = [f"{rng.randint(-97, 97)}/97" for _ in range(3)] + [f"{rng.randint(1, 290)}/97" for _ in range(2)]
            fh.write(json.dumps({**dict(zip("pqrab", v)), "id": i}) + "\n")
        fh.write("not json\n\n")
    (d / "scenes.jsonl").write_text(run_cli("generate", "-n", "30", "--seed", "4").stdout)
    return d


@pytest.mark.parametrize("command,name", [("batch", "batch.jsonl"), ("pose-batch", "scenes.jsonl")])
def test_a_local_cluster_writes_the_bytes_of_a_local_run(inputs, command, name):
    local = run_cli(command, inputs / name)
    cluster = run_cli(command, inputs / name, "--scheduler", "local:2", "--progress", "always")
    assert local.returncode == 0 and cluster.returncode == 0, cluster.stderr
    assert cluster.stdout == local.stdout and len(local.stdout.splitlines()) == len(open(inputs / name).readlines())
    assert "lines" in cluster.stderr.splitlines()[-1]


def test_a_chunk_whose_dask_worker_dies_gets_errors_and_the_run_goes_on(tmp_path):
    from p3p_classify.io.runner import DASK_CHUNK, run
    lines = [str(i) for i in range(3 * DASK_CHUNK)]
    lines[DASK_CHUNK + 1] = "die"
    (tmp_path / "in.txt").write_text("\n".join(lines) + "\n")
    ns = SimpleNamespace(input=str(tmp_path / "in.txt"), output=str(tmp_path / "out.jsonl"), progress="never",
                         scheduler="local:2")
    assert run(ns, _line, (), "demo") == 0
    rows = [json.loads(ln) for ln in open(ns.output)]
    dead = [i for i, r in enumerate(rows) if r["error"]]
    assert dead == list(range(DASK_CHUNK, 2 * DASK_CHUNK)) and "worker process died" in rows[DASK_CHUNK]["error"]
    assert [r["line"] for r in rows[:DASK_CHUNK] + rows[2 * DASK_CHUNK:]] == lines[:DASK_CHUNK] + lines[2 * DASK_CHUNK:]


def test_a_bad_scheduler_address_is_a_clear_error():
    out = run_cli("batch", "-", "--scheduler", "local:zero", stdin="")
    assert out.returncode == 2 and "local:K needs a number of workers" in out.stderr


def test_dataset_on_a_local_cluster_writes_the_bytes_of_a_local_run():
    args = ("dataset", "-n", "12", "--kind", "generic", "--seed", "2")
    local, cluster = run_cli(*args), run_cli(*args, "--scheduler", "local:2")
    assert local.returncode == 0 and cluster.returncode == 0, cluster.stderr
    assert cluster.stdout == local.stdout and len(local.stdout.splitlines()) >= 12
