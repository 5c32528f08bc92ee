"""Scale figures of the streaming runner and the engine, measured side by side in one run.

    python3 benchmarks/bench_scale.py [--batch 10000,100000] [--pose 1000,10000] [--workers 1,2]
                                      [--dask 2] [--strata 20] [--repeat 5] [--height 1] [--quick]
                                      [--batch-only]

(a size list of 0 skips that table: ``--batch 0 --pose 0 --height 0 --strata 20`` prints the strata only;
``--batch-only`` the batch table only, lane and general path)

Printed (nothing is asserted; speed is never a test):

* ``batch`` and ``pose-batch`` through the command line in a fresh process per run, for each input
  size and ``--workers``: CPU time per line (this process and its workers; the cost of starting
  and warming, measured on a 64-line run, is subtracted), lines per CPU-second, lines per second
  of wall clock, and the peak RSS of the main process -- the streaming runner keeps it flat, so the
  largest and the smallest input should differ by a few MB.  Each command runs twice per size, with
  its fast lane (:mod:`p3p_classify.io.lane`) and without (every line by the general path), with
  the ratio of their lines per CPU-second and whether their outputs are the same bytes;
* ``--scheduler local:K`` (dask LocalCluster) beside the local run: wall time and whether the bytes
  are the same;
* per stratum of :data:`p3p_classify.research.strata.SAMPLERS`: the engine (``solve_point``: classify,
  solve, curves, 30 digits) beside the independent route (:mod:`p3p_classify.verify.oracle`: resultant
  and factorisation over Q), the two interleaved per point in CPU time, each run on emptied per-point
  memos (:func:`p3p_classify.exact.memo.clear_point_memos`: a new batch line's cost), and their ratio
  (the aim: at most 0.5);
* the height exponent (how CPU time grows with the bit height of the parameters: the slope of
  log time over log height) and the cost of ``--digits`` 30 / 100 / 300 / 1000; ``bench_digits.py`` sets
  them beside their references (one certified isolation; a plain flint Newton refinement) up to 8192 bits
  and 10^5 digits.

Generic lines are the parameters of ``generate --kind generic`` scenes (a few hundred distinct
ones, cycled with distinct ids; the per-point memos of :mod:`p3p_classify.exact.memo` serve one line
 only, so cycling does not flatter the figures).
"""
from __future__ import annotations

import argparse
import filecmp
import json
import math
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, ROOT)

# imported once here, not inside the timed functions (an import statement costs about 0.5 us a call)
from p3p_classify.engine.solve import solve_point  # noqa: E402
from p3p_classify.exact.memo import clear_point_memos  # noqa: E402
from p3p_classify.io.report import result_to_dict  # noqa: E402
from p3p_classify.table.polynomials import es_polynomials  # noqa: E402
from p3p_classify.verify.oracle import _isolated_next_to_curve, oracle_solutions  # noqa: E402

MEASURE = r"""
import json, os, resource, sys, time
from p3p_classify.cli import app, geometry
from p3p_classify.cli.app import main
if os.environ.get("BENCH_GENERAL_PATH"):        # without the fast lanes: every line by solve_line / pose_line
    app.batch_line = app.solve_line
    geometry.pose_fast = geometry.pose_line
t = time.perf_counter()
code = main(sys.argv[1:])
wall = time.perf_counter() - t
me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
# the peak RSS of this process's own address space: Linux keeps ru_maxrss across exec, so it would also count
# the bench process the child was forked from; VmHWM belongs to the new address space
try:
    with open("/proc/self/status") as fh:
        rss_kb = next(int(line.split()[1]) for line in fh if line.startswith("VmHWM:"))
except (OSError, StopIteration):
    rss_kb = me.ru_maxrss
print(json.dumps({"code": code, "wall": wall, "rss_kb": rss_kb,
                  "cpu": me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime}), file=sys.stderr)
"""


def _cli(args, stdout=subprocess.DEVNULL, general: bool = False) -> dict:
    """Run the command line in a fresh process; its exit code, wall and CPU seconds, peak RSS (KB).
    ``general``: ``batch`` and ``pose-batch`` without their fast lanes (the general path for every line)."""
    env = {**os.environ, "PYTHONPATH": ROOT + os.pathsep + os.environ.get("PYTHONPATH", "")}
    env.pop("BENCH_GENERAL_PATH", None)
    if general:
        env["BENCH_GENERAL_PATH"] = "1"
    out = subprocess.run([sys.executable, "-c", MEASURE, *map(str, args)], stdout=stdout, stderr=subprocess.PIPE,
                         text=True, env=env, check=False)
    return json.loads(out.stderr.strip().splitlines()[-1])


def _scenes(n: int, seed: int) -> list[str]:
    from p3p_classify.geometry.generator import generate
    rng = random.Random(seed)
    return [json.dumps({"id": i, **generate("generic", rng)}) for i in range(n)]


def _cycled(lines: list[str], n: int, path: str) -> None:
    with open(path, "w") as fh:
        for i in range(n):
            obj = json.loads(lines[i % len(lines)])
            obj["id"] = i
            fh.write(json.dumps(obj) + "\n")


def batch_lines(scenes: list[str]) -> list[str]:
    """One batch line {p, q, r, a, b, id} per generic scene."""
    out = []
    for s in scenes:
        rec = json.loads(s)
        out.append(json.dumps({**{k: rec["truth"]["params"][k] for k in "pqrab"}, "id": rec["id"]}))
    return out


def runner_table(command: str, unique: list[str], sizes, workers, tmp: str) -> None:
    """CPU per line of ``command`` (start-up subtracted), and of the general path (no fast lane) in the
    same run, interleaved, with the lane's speed-up and whether the bytes are the same."""
    lanes = ("lane", "general")
    print(f"\n{command}: CPU per line with the start-up subtracted; RSS of the main process")
    print(f"{'lines':>9} {'workers':>7} {'path':>8} {'CPU us/line':>11} {'lines/CPU-s':>11} {'lines/s':>9} "
          f"{'peak RSS':>9}")
    small = os.path.join(tmp, f"{command}-64.jsonl")
    _cycled(unique, 64, small)
    for w in workers:
        base = {lane: _cli([command, small, "--workers", w, "-o", os.devnull], general=lane == "general")
                for lane in lanes}
        for n in sizes:
            path = os.path.join(tmp, f"{command}-{n}.jsonl")
            if not os.path.exists(path):
                _cycled(unique, n, path)
            cpu, outs = {}, {}
            for lane in lanes:
                outs[lane] = os.path.join(tmp, f"out-{lane}")
                m = _cli([command, path, "--workers", w, "-o", outs[lane]], general=lane == "general")
                assert m["code"] == 0, m
                cpu[lane] = max(m["cpu"] - base[lane]["cpu"], 1e-9) / (n - 64)
                wall = max(m["wall"] - base[lane]["wall"], 1e-9)
                print(f"{n:>9} {w:>7} {lane:>8} {cpu[lane] * 1e6:>11.0f} {1 / cpu[lane]:>11.0f} "
                      f"{(n - 64) / wall:>9.0f} {m['rss_kb'] / 1024:>7.1f}MB")
            if len(lanes) == 2:
                same = filecmp.cmp(outs["lane"], outs["general"], shallow=False)     # (in blocks: this process stays small)
                print(f"{'':>17} fast lane: {cpu['general'] / cpu['lane']:.2f}x the general path's lines per "
                      f"CPU-second; same bytes: {'yes' if same else 'NO'}")


def dask_table(command: str, unique: list[str], n: int, k: int, tmp: str) -> None:
    path = os.path.join(tmp, f"dask-{command}-{n}.jsonl")
    _cycled(unique, n, path)
    local_out, dask_out = os.path.join(tmp, "local.out"), os.path.join(tmp, "dask.out")
    local = _cli([command, path, "--workers", k, "-o", local_out])
    try:
        dask = _cli([command, path, "--scheduler", f"local:{k}", "-o", dask_out])
    except (ValueError, IndexError):
        print(f"\n{command} --scheduler local:{k}: did not run (is dask.distributed installed?)")
        return
    same = filecmp.cmp(local_out, dask_out, shallow=False)
    print(f"\n{command}, {n} lines: --workers {k} {local['wall']:.1f} s wall; --scheduler local:{k} "
          f"{dask['wall']:.1f} s wall (cluster start included); same bytes: {'yes' if same else 'NO'}")


def _best(fn, *args, repeat: int = 3) -> float:
    """The least CPU time of fn(*args) over ``repeat`` runs, each on emptied per-point memos."""
    best = math.inf
    for _ in range(repeat):
        clear_point_memos()
        t = time.process_time()
        fn(*args)
        best = min(best, time.process_time() - t)
    return best


def _best_pair(f, g, args, repeat: int = 5) -> tuple[float, float]:
    """The least CPU time of f(*args) and of g(*args) over ``repeat`` runs, the two interleaved (a shared
    machine slows both alike).  The per-point memos (:mod:`p3p_classify.exact.memo`: isolations, factors,
    the last point's integers) are emptied before every run of either, so that a point timed several
    times costs each time what a new batch line costs."""
    bf = bg = math.inf
    for _ in range(repeat):
        clear_point_memos()
        t = time.process_time()
        f(*args)
        u = time.process_time()
        clear_point_memos()
        v = time.process_time()
        g(*args)
        w = time.process_time()
        bf, bg = min(bf, u - t), min(bg, w - v)
    return bf, bg


def _independent(params):
    P1, P2 = es_polynomials(params)
    sols = oracle_solutions(P1, P2)
    return sols if sols is not None else _isolated_next_to_curve(P1, P2)


def _engine(params, digits: int = 30):
    """What a batch line costs the engine: classify, solve, certify, curves, and the decimals."""
    return result_to_dict(solve_point(params), digits)


def strata_table(per_stratum: int, seed: int, repeat: int = 5) -> None:
    from p3p_classify.research.strata import SAMPLERS
    print("\nper stratum: median over its points of the least CPU ms of the engine (classify + solve + curves + "
          f"30 digits) and of the independent route (verify.oracle: resultant, factorisation over Q, every solution "
          f"exact; no decimals), {repeat} runs each on emptied per-point memos, interleaved; ratio: "
          "median of the per-point ratios")
    print(f"{'stratum':32s} {'engine':>8} {'indep.':>8} {'ratio':>6}")
    rng = random.Random(seed)
    for name, sample in SAMPLERS.items():
        eng, ind, ratios = [], [], []
        for _ in range(per_stratum):
            params = sample(rng)
            _engine(params)                           # the stratum's rows compiled once, as in a batch
            _independent(params)
            e, i = _best_pair(_engine, _independent, (params,), repeat)
            eng.append(e)
            ind.append(i)
            ratios.append(e / i)
        e, i = statistics.median(eng), statistics.median(ind)
        print(f"{name:32s} {e * 1e3:>8.3f} {i * 1e3:>8.3f} {statistics.median(ratios):>6.2f}")


def height_and_digits(scenes: list[str], seed: int) -> None:
    from flint import fmpq
    rng = random.Random(seed)
    # the parameters of generic scenes: each has a physical solution, so its decimals are printed
    generic = [tuple(fmpq(json.loads(s)["truth"]["params"][k]) for k in "pqrab") for s in scenes[:20]]
    print("\nheight: median CPU ms of the engine (30 digits) on generic scenes' parameters moved by a rational "
          "of about H bits (H: the largest numerator or denominator, in bits)")
    xs, ys = [], []
    for bits in (8, 32, 128, 512):
        times, heights = [], []
        for _ in range(5):
            base = rng.choice(generic)
            # near a generic point, so still generic, with a height set by the perturbation
            params = tuple(v + fmpq(rng.randint(1, 2 ** bits), 2 ** (bits + 4) + rng.randint(1, 2 ** bits))
                           for v in base)
            heights.append(max(max(int(v.p).bit_length(), int(v.q).bit_length()) for v in params))
            _engine(params)
            times.append(_best(_engine, params))
        t, h = statistics.median(times), statistics.median(heights)
        xs.append(math.log(h))
        ys.append(math.log(t))
        print(f"  H = {h:>5.0f} bits  {t * 1e3:8.2f} ms")
    slope = (len(xs) * sum(x * y for x, y in zip(xs, ys)) - sum(xs) * sum(ys)) / \
            (len(xs) * sum(x * x for x in xs) - sum(xs) ** 2)
    print(f"  height exponent (time ~ H^e, least squares): e = {slope:.2f}")
    print("digits: median CPU ms of the engine on the parameters of generic scenes, per --digits")
    for digits in (30, 100, 300, 1000):
        t = statistics.median(_best(_engine, params, digits) for params in generic)
        print(f"  --digits {digits:>4}  {t * 1e3:8.2f} ms")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--batch", default="10000,100000", help="batch input sizes (lines)")
    ap.add_argument("--pose", default="1000,10000", help="pose-batch input sizes (lines)")
    ap.add_argument("--workers", default="1,2", help="--workers values")
    ap.add_argument("--dask", type=int, default=2, help="LocalCluster workers for the dask comparison (0: skip)")
    ap.add_argument("--strata", type=int, default=20, help="points per stratum (0: skip)")
    ap.add_argument("--repeat", type=int, default=5, help="runs per point in the strata table (the least counts)")
    ap.add_argument("--height", type=int, default=1, help="the height and digits figures (0: skip)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--quick", action="store_true", help="small sizes, to check that the script runs")
    ap.add_argument("--batch-only", action="store_true", help="only the batch table (lane and general path)")
    ns = ap.parse_args(argv)
    if ns.quick:
        ns.batch, ns.pose, ns.strata = "2000,8000", "300,1200", 5
    sizes = lambda text: [int(v) for v in text.split(",") if v and int(v) > 0]  # noqa: E731  (0: skip)
    workers = [int(v) for v in ns.workers.split(",")]
    print(f"bench_scale: {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f}; python {sys.version.split()[0]}")
    scenes = _scenes(300, ns.seed)
    with tempfile.TemporaryDirectory() as tmp:
        if sizes(ns.batch):
            runner_table("batch", batch_lines(scenes), sizes(ns.batch), workers, tmp)
        if ns.batch_only:
            return
        if sizes(ns.pose):
            runner_table("pose-batch", scenes, sizes(ns.pose), workers, tmp)
        if ns.dask and sizes(ns.batch):
            dask_table("batch", batch_lines(scenes), sizes(ns.batch)[0], ns.dask, tmp)
        if ns.dask and sizes(ns.pose):
            dask_table("pose-batch", scenes, sizes(ns.pose)[0], ns.dask, tmp)
    if ns.strata:
        strata_table(ns.strata, ns.seed, ns.repeat)
    if ns.height:
        height_and_digits(scenes, ns.seed)


if __name__ == "__main__":
    main()
