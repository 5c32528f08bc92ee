"""msolve per instance, side by side with the engine, the independent route, the floor and sympy.

    python3 benchmarks/bench_msolve.py [--n 300] [--repeat 3] [--sympy 3] [--seed 2026]

Needs the optional extra (``pip install 'p3p_classify[msolve]'``).  Instances, the engine, the
fixed independent route, the floor and sympy are those of ``bench_solve.py`` (imported, not
copied); per instance and method the best of ``--repeat`` runs is kept, the methods interleaved
instance by instance.  Rows:

* engine: ``solve_point`` + ``result_to_dict(..., 30)`` (the batch command's work per line);
* (a) :func:`p3p_classify.verify.oracle.oracle_solutions`: every complex solution exactly
  (shear, resultant, factorisation over Q), the route behind ``solve --verify``;
* (a') ``bench_solve.independent_route``: signs of the real solutions only;
* (b) the floor: one ``fmpz_poly.complex_roots`` of the main quartic;
* (c) sympy: lex Groebner basis + CRootOf to 30 digits (``--sympy`` instances);
* (d) msolve: one run (``-P 1``, real boxes of 128 bits, parsed exactly), wall clock of the
  process minus msolve's start-up, measured apart with a trivial system (x = y = 0) that goes
  through the same path (temporary file, process, parse), interleaved with the instance and
  best of ``--repeat`` like it; the same for the CPU time (user + sys) of the msolve process;
  also gross, and the whole ``verify_with_msolve`` (msolve + physical signs + the engine's
  solutions located in the boxes).
"""
from __future__ import annotations

import argparse
import os
import resource
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from bench_solve import (_time, engine, floor_route, independent_route, instances, quartic_of,  # noqa: E402
                         stats, sympy_route)

from p3p_classify.engine.solve import solve_point  # noqa: E402
from p3p_classify.table.polynomials import es_polynomials  # noqa: E402
from p3p_classify.verify import msolve as ms  # noqa: E402
from p3p_classify.verify.oracle import oracle_solutions  # noqa: E402

TRIVIAL = "x,y\n0\nx,\ny\n"      # one solution, (0, 0): what msolve costs before it solves anything


def oracle_route(params):
    return oracle_solutions(*es_polynomials(params))


def msolve_seconds(text: str, binary: str) -> tuple[float, float]:
    """(wall clock, CPU time user + sys) of one msolve process on ``text``: the wall clock as
    :func:`run_msolve` measures it, the CPU time from the rusage of the reaped child (less
    sensitive to other load on the machine)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    wall = ms.run_msolve(text, binary=binary).seconds
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=300, help="generic instances")
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--repeat", type=int, default=3, help="runs per instance and method (best kept)")
    ap.add_argument("--sympy", type=int, default=3, help="instances for the sympy baseline (0: skip)")
    ns = ap.parse_args(argv)
    try:
        binary = ms.find_msolve()
    except ms.MsolveUnavailable as e:
        print(f"bench_msolve: {e}", file=sys.stderr)
        return 2

    pts, source = instances(ns.n, ns.seed)
    quartics = [quartic_of(pt) for pt in pts]
    texts = [ms.es_input(pt) for pt in pts]
    for pt, f, text in zip(pts[:10], quartics[:10], texts[:10]):        # warm up caches and imports
        engine(pt), oracle_route(pt), independent_route(pt), floor_route(f), msolve_seconds(text, binary)
    cols = {k: [] for k in ("engine", "oracle", "indep", "floor", "msolve", "trivial", "msolve cpu", "trivial cpu",
                            "verify")}
    for pt, f, text in zip(pts, quartics, texts):
        best = dict.fromkeys(cols, float("inf"))
        for _ in range(ns.repeat):
            best["engine"] = min(best["engine"], _time(engine, pt))
            best["oracle"] = min(best["oracle"], _time(oracle_route, pt))
            best["indep"] = min(best["indep"], _time(independent_route, pt))
            best["floor"] = min(best["floor"], _time(floor_route, f))
            # msolve on the instance and on the trivial system, interleaved: the start-up is
            # measured under the same load as the instance it is subtracted from
            for key, src in (("msolve", text), ("trivial", TRIVIAL)):
                wall, cpu = msolve_seconds(src, binary)
                best[key], best[key + " cpu"] = min(best[key], wall), min(best[key + " cpu"], cpu)
        res = solve_point(pt)
        best["verify"] = _time(ms.verify_with_msolve, res, binary)
        for k, v in best.items():
            cols[k].append(v)
    net = [t - u for t, u in zip(cols["msolve"], cols["trivial"])]
    net_cpu = [t - u for t, u in zip(cols["msolve cpu"], cols["trivial cpu"])]
    t_sym = [_time(sympy_route, pt) for pt in pts[:ns.sympy]]

    rows = [("engine: classify + solve, 30 digits", *stats(cols["engine"])),
            ("(a) independent route: verify.oracle (exact)", *stats(cols["oracle"])),
            ("(a') independent route, signs (bench_solve)", *stats(cols["indep"])),
            ("(b) floor: one complex_roots of R", *stats(cols["floor"])),
            ("(d) msolve, net of process start-up", *stats(net)),
            ("    msolve CPU (user + sys), net of start-up", *stats(net_cpu)),
            ("    msolve, gross (one process)", *stats(cols["msolve"])),
            ("    msolve start-up alone (trivial system)", *stats(cols["trivial"])),
            ("    msolve start-up CPU (user + sys)", *stats(cols["trivial cpu"])),
            ("    verify_with_msolve (gross, once)", *stats(cols["verify"]))]
    if t_sym:
        rows.insert(4, (f"(c) sympy Groebner + CRootOf ({len(t_sym)} inst.)", *stats(t_sym)))

    print(f"instances: {len(pts)} generic random rational scenes from {source}; seed {ns.seed}; "
          f"best of {ns.repeat} per instance")
    print(f"msolve {ms.msolve_version(binary)} at {binary}; python {sys.version.split()[0]}, python-flint "
          f"{__import__('flint').__version__}, {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    print()
    print(f"{'method':46s} {'median':>12s} {'p90':>12s}")
    for name, med, p90 in rows:
        print(f"{name:46s} {med * 1e6:10.1f}us {p90 * 1e6:10.1f}us")
    em = stats(cols["engine"])[0]
    print()
    nm = stats(net)[0]
    print(f"msolve (net) / engine      : {nm / em:8.0f}x  (median of per-instance ratios "
          f"{statistics.median(n / e for n, e in zip(net, cols['engine'])):.0f}x; CPU: {stats(net_cpu)[0] / em:.0f}x)")
    print(f"msolve (net) / oracle      : {nm / stats(cols['oracle'])[0]:8.1f}x")
    if t_sym:
        print(f"sympy / msolve (net)       : {stats(t_sym)[0] / nm:8.0f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
