"""Benchmark of the research tools: ``camera-map`` grids and ``family`` on the examples of docs/research.md.

Usage: python3 benchmarks/bench_research.py [N_LARGE] [N_SMALL]   (defaults 400 and 100)

Runs the command line as a person would (``python3 -m p3p_classify camera-map ...``), so the times
include start-up and writing the CSV.  Prints, for each run, the wall time and the CPU time of the
command and its worker processes, and the load average before and after: on a shared machine the
wall clock also counts other people's work, the CPU time is the cost itself.  The issue's goal: a
400 x 400 map under 60 s on 2 cores (``--workers 2``).
"""
import os
import resource
import subprocess
import sys
import tempfile
import time

TRIANGLE = "1,0,0;-3/5,4/5,0;-3/5,-4/5,0"
FAMILIES = {                     # the family examples of docs/research.md (sections 1 and 2)
    "equilateral axis": ["--params", "t,t,t,1,1", "--range", "-1", "2"],
    "danger cylinder crossing": ["--camera", "t,0,1", "--points", TRIANGLE, "--range", "0", "2"],
    "special generatrix circle": ["--camera", "(1-t^2)/(1+t^2),2*t/(1+t^2),1/2", "--points", TRIANGLE,
                                  "--range", "0", "3/4"],
}


def _children_cpu() -> float:
    """CPU seconds (user + system) of the finished child processes and their waited-for workers."""
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return kids.ru_utime + kids.ru_stime


def _run(args: list) -> tuple[float, float]:
    """(wall s, CPU s) of ``python3 -m p3p_classify ARGS``; exits on a failed run."""
    env = dict(os.environ, PYTHONPATH=os.getcwd() + os.pathsep + os.environ.get("PYTHONPATH", ""))
    t0, cpu0 = time.perf_counter(), _children_cpu()
    r = subprocess.run([sys.executable, "-m", "p3p_classify", *args], capture_output=True, text=True, env=env)
    wall, cpu = time.perf_counter() - t0, _children_cpu() - cpu0
    if r.returncode != 0:
        sys.exit(f"failed: p3p-classify {' '.join(args)}\n{r.stderr}")
    return wall, cpu


def _load() -> str:
    return "load average " + ", ".join(f"{x:.2f}" for x in os.getloadavg()) + " (1, 5, 15 min)"


def main(n_large: int = 400, n_small: int = 100) -> None:
    print(f"machine: {os.cpu_count()} cores; {_load()}")
    with tempfile.TemporaryDirectory() as tmp:
        for n, workers in ((n_large, 2), (n_small, 1)):
            out = os.path.join(tmp, f"map{n}.csv")
            wall, cpu = _run(["camera-map", "--points", TRIANGLE, "--plane", "z=1/2", "--range", "-1", "1", "-1", "1",
                              "--n", str(n), "--workers", str(workers), "--progress", "never", "-o", out])
            cells = n * n
            print(f"camera-map {n} x {n} ({cells} cells), --workers {workers}: {wall:.1f} s wall, {cpu:.1f} s CPU "
                  f"({1000 * cpu / cells:.2f} ms CPU per cell); {_load()}")
            if n == 400 and workers == 2:
                print(f"  goal: under 60 s wall on 2 cores: {'met' if wall < 60 else 'NOT met'} here; "
                      f"on 2 idle cores about {cpu / 2:.0f} s (CPU / 2)")
    for name, args in FAMILIES.items():
        wall, cpu = _run(["family", *args, "--progress", "never"])
        print(f"family ({name}): {wall:.1f} s wall, {cpu:.1f} s CPU; {_load()}")


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
