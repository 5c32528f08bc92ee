"""Benchmark of ground truth: dataset build time (every pose and the rounding control) and evaluation overhead.

Usage: python3 benchmarks/bench_groundtruth.py [SCENES_PER_KIND] [WORKERS]   (defaults 50 and 2)

Prints the dataset time per scene and its extrapolation to 10,000 scenes, then the evaluation of the
three peers (OpenCV P3P, AP3P, PoseLib) with the peers' own time per scene and the evaluator's
overhead per scene (matching, validity, rounding-control bookkeeping), and the evaluation table.
"""
import resource
import sys
import time

from p3p_classify.geometry.generator import KINDS
from p3p_classify.groundtruth import dataset, evaluate


def _cpu() -> float:
    """CPU seconds of this process and of its finished workers."""
    own, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def main(per_kind: int = 50, workers: int = 2) -> None:
    t0, cpu0 = time.perf_counter(), _cpu()
    data = dataset(list(KINDS), n=per_kind, seed=1, workers=workers)
    build, cpu = time.perf_counter() - t0, _cpu() - cpu0
    scenes = len(data)
    print(f"dataset: {scenes} scenes ({len(KINDS)} kinds x {per_kind}) in {build:.1f} s with {workers} workers: "
          f"{1000 * build / scenes:.1f} ms per scene; 10,000 scenes would take {build / scenes * 10000:.0f} s")
    # on a shared machine the wall clock also counts other people's work: the CPU time is the cost itself
    print(f"dataset: {cpu:.1f} CPU s in all ({1000 * cpu / scenes:.1f} ms per scene): 10,000 scenes on 2 idle cores "
          f"would take {cpu / scenes * 10000 / 2:.0f} s")
    solvers = ["opencv-p3p", "opencv-ap3p", "poselib"]
    t0 = time.perf_counter()
    report = evaluate(data, solvers)
    total = time.perf_counter() - t0
    meta = report.meta
    print(f"evaluate: {scenes} scenes x {len(solvers)} solvers in {total:.1f} s; the peers' own time "
          f"{1e6 * meta['solver_time_per_scene_s']:.0f} us per scene, evaluator overhead "
          f"{1e6 * meta['overhead_per_scene_s']:.0f} us per scene "
          f"({meta['overhead_per_scene_s'] / meta['solver_time_per_scene_s']:.1f} x the peers' time)")
    print(report.table())


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
