"""--scheduler on map, generate, evaluate and camera-map: the bytes (stdout and the progress on
stderr) of a local run, from one LocalCluster of 2 workers that every test here reaches by its address."""
import json
import logging
import random

import pytest

from tests.conftest import run_cli

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def cluster():
    """A LocalCluster of 2 single-threaded worker processes (started once) and a client of it."""
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=logging.ERROR)
    client = distributed.Client(cluster)
    yield cluster.scheduler_address, client
    client.close()
    cluster.close()


@pytest.fixture
def scheduler(cluster):
    return cluster[0]


def _ran_there(cluster, task: str) -> bool:
    """Did the cluster's scheduler see tasks of the function ``task`` (the chunks were sent there)?
    Dask names a task's prefix after its function, without the leading underscores."""
    return task.lstrip("_") in cluster[1].run_on_scheduler(lambda dask_scheduler: sorted(dask_scheduler.task_prefixes))


def _both(scheduler, *args):
    local, remote = run_cli(*args), run_cli(*args, "--scheduler", scheduler)
    assert local.returncode == 0 and remote.returncode == 0, remote.stderr
    return local, remote


# ---- generate: the random draws stay in the client, the exact solves go out -----------------------

def test_generate_on_a_cluster_writes_the_bytes_of_a_local_run(cluster, scheduler):
    # r=0,a+b=1,I8=0 rejects about 3 attempts in 4: 40 scenes take over 2 chunks of 64 attempts
    local, remote = _both(scheduler, "generate", "--kind", "r=0,a+b=1,I8=0", "-n", "40", "--seed", "7", "--points", "3")
    assert remote.stdout == local.stdout and remote.stderr == local.stderr
    assert [json.loads(ln)["id"] for ln in local.stdout.splitlines()] == list(range(40))
    assert _ran_there(cluster, "_complete_chunk")


def test_scenes_through_a_mapper_are_the_scenes_of_one_generate_call_after_another():
    from p3p_classify.geometry.generator import generate, scenes
    rng = random.Random(5)
    one_by_one = [generate("r=0,a+b=1,I8=0", rng) for _ in range(9)]
    chunked = list(scenes("r=0,a+b=1,I8=0", 9, random.Random(5), mapper=map, chunk=4))
    assert chunked == one_by_one


def test_a_mapper_gives_up_after_as_many_attempts_as_generate():
    from p3p_classify.geometry.generator import GenerationFailed, generate, scenes
    rng, found = random.Random(2), 0
    with pytest.raises(GenerationFailed):
        while True:                       # attempts=1: the first rejected attempt ends the run
            generate("r=0,a+b=1,I8=0", rng, attempts=1)
            found += 1
    streamed = scenes("r=0,a+b=1,I8=0", found + 5, random.Random(2), attempts=1, mapper=map, chunk=3)
    got = []
    with pytest.raises(GenerationFailed):
        for rec in streamed:
            got.append(rec)
    assert len(got) == found


# ---- map and camera-map: one task per row --------------------------------------------------------

@pytest.mark.parametrize("args", [
    ("map", "--fixed", "p=-1,q=-1,r=-1", "--x", "a", "0", "2", "9", "--y", "b", "0", "2", "9", "--count", "complex"),
    ("camera-map", "--points", "1,0,0;-3/5,4/5,0;-3/5,-4/5,0", "--plane", "z=1/2", "--range", "-1", "1", "-1", "1",
     "--n", "6"),
])
def test_a_grid_on_a_cluster_writes_the_bytes_and_the_progress_of_a_local_run(cluster, scheduler, args):
    local, remote = _both(scheduler, *args, "--progress", "always")
    assert remote.stdout == local.stdout and remote.stderr == local.stderr
    assert "9/9" in local.stderr or "6/6" in local.stderr
    assert _ran_there(cluster, "_row")


def test_map_partition_refuses_a_scheduler():
    out = run_cli("map", "--fixed", "p=-1,q=-1,r=-1", "--x", "a", "0", "2", "3", "--y", "b", "0", "2", "3",
                  "--partition", "--scheduler", "local:1")
    assert out.returncode == 2 and "--partition runs in this process" in out.stderr


# ---- evaluate: the same report but for the timings, measured on the workers ------------------------

def _untimed(text: str) -> dict:
    report = json.loads(text)
    for row in report["rows"] + report["strata_rows"]:
        assert row.pop("time_us")["median"] >= 0
    assert report["meta"].pop("solver_time_per_scene_s") > 0 and report["meta"].pop("overhead_per_scene_s") > 0
    return report


def test_evaluate_on_a_cluster_gives_the_report_of_a_local_run(cluster, scheduler, tmp_path):
    pytest.importorskip("poselib")
    pytest.importorskip("cv2")
    data = tmp_path / "d.jsonl"
    # 3 kinds x 8 scenes x 6 labellings: 144 records, more than one chunk of 128, strata to keep in order
    made = run_cli("dataset", "-n", "8", "--kind", "generic", "--kind", "coplanar rays,K=0", "--kind", "K=0",
                   "--relabel", "all", "--seed", "3", "--no-rounding", "-o", data)
    assert made.returncode == 0, made.stderr
    local, remote = _both(scheduler, "evaluate", data, "--solver", "poselib", "--solver", "opencv-p3p", "--json",
                          "--by-stratum", "--progress", "always")
    assert _untimed(remote.stdout) == _untimed(local.stdout)
    assert remote.stderr == local.stderr and "144/144" in local.stderr
    assert len(json.loads(local.stdout)["strata_rows"]) > len(json.loads(local.stdout)["rows"])
    assert _ran_there(cluster, "_score_chunk")
