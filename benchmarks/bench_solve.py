"""Speed of classify + solve on generic instances, side by side with fixed references.

    python3 benchmarks/bench_solve.py [--n 300] [--repeat 3] [--sympy 5] [--batch-lines 20000]

Every timed run starts on emptied per-point memos (:func:`p3p_classify.exact.memo.clear_point_memos`).
Instances are random rational scenes (exact: rational unit bearings and depths) from
:mod:`p3p_classify.geometry.generator` (kind ``generic``), so every instance has a rational true
solution and a quartic with a rational root.  Per instance and method the best of
``--repeat`` runs is kept (the methods are interleaved instance by instance, so load from
other processes hits them alike); the table shows the median and 90th percentile over the
instances.  Rows:

* engine: ``solve_point`` + ``result_to_dict(..., 30)`` -- classification, every solution
  certified, physical ones as 30-digit decimals: the batch command's work per line minus JSON;
* independent route (fixed, not a straw man): Res_y(p1, p2) with python-flint, factorisation
  over Q, the y-values by a gcd in Q[x]/f, certified signs of x and y; no decimal output;
* floor: one ``fmpz_poly.complex_roots`` of the main quartic (its coefficients precomputed);
* sympy: lex Groebner basis + CRootOf to 30 digits, on ``--sympy`` instances only;
* batch: ``p3p-classify batch`` throughput with ``--workers 1`` and ``--workers 2``
  (wall clock of the whole command, process start included).
"""
from __future__ import annotations

import argparse
import json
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

from flint import fmpq, fmpq_mpoly_ctx, fmpq_poly  # noqa: E402

from p3p_classify.exact.precision import precision  # noqa: E402
from p3p_classify.exact.bivariate import in_y  # noqa: E402
from p3p_classify.io.report import result_to_dict  # noqa: E402
from p3p_classify.engine.solve import solve_point  # noqa: E402
from p3p_classify.exact.memo import clear_point_memos  # noqa: E402


# ---- instances -------------------------------------------------------------------------------------

def instances(n: int, seed: int):
    """(p, q, r, a, b) as fmpq from random rational scenes."""
    from p3p_classify.geometry.generator import generate
    rng = random.Random(seed)
    out = []
    for _ in range(n):
        rec = generate("generic", rng)
        out.append(tuple(fmpq(rec["truth"]["params"][k]) for k in "pqrab"))
    return out, "p3p_classify.geometry.generator (kind generic)"


# ---- (a) the independent route ---------------------------------------------------------------------

_XY = fmpq_mpoly_ctx.get(("x", "y"), "lex")


def _in_y(P):
    """Coefficients in Q[x] of y^0, y^1, y^2 (padded: a vanishing top coefficient stays a 0 entry)."""
    return (in_y(P) + [fmpq_poly(0)] * 3)[:3]


def independent_route(params):
    """Signs (x > 0, y > 0) of every real solution: resultant, factor over Q, y by gcd mod f, certified."""
    p, q, r, a, b = params
    x, y = _XY.gens()
    P1 = (1 - a) * y**2 - a * x**2 - p * y + a * r * x * y + 1
    P2 = (1 - b) * x**2 - b * y**2 - q * x + b * r * x * y + 1
    R = _in_y(P1.resultant(P2, "y"))[0]
    A, B = _in_y(P1), _in_y(P2)
    out = []
    for f, _ in R.numer().factor()[1]:
        fq = fmpq_poly(f)
        # gcd of p1, p2 in (Q[x]/f)[y]: one Euclidean step leaves H1 y + H0
        H1 = (B[2] * A[1] - A[2] * B[1]) % fq
        H0 = (B[2] * A[0] - A[2] * B[0]) % fq
        g, s, _ = H1.xgcd(fq)
        if g.degree() != 0:
            raise ArithmeticError("non-generic fibre")
        h = (-H0 * s / g[0]) % fq
        hn, hd = h.numer(), h.denom()
        prec = 64
        while True:
            with precision(prec):
                roots = [z for z, _ in f.complex_roots()]
                signs = []
                for z in roots:
                    if not (z.imag.is_exact() and z.imag == 0):
                        continue
                    xb, yb = z.real, hn(z).real / hd
                    if xb.contains(0) or yb.contains(0):
                        signs = None
                        break
                    signs.append((xb > 0, yb > 0))
            if signs is not None:
                out.extend(signs)
                break
            prec *= 2
    return out


# ---- (c) sympy ---------------------------------------------------------------------------------------

def sympy_route(params, digits=30):
    """Every solution to ``digits`` digits: lex Groebner basis, CRootOf of its univariate element."""
    import sympy as sp
    xs, ys = sp.symbols("x y")
    p, q, r, a, b = (sp.Rational(int(v.p), int(v.q)) for v in params)
    P1 = (1 - a) * ys**2 - a * xs**2 - p * ys + a * r * xs * ys + 1
    P2 = (1 - b) * xs**2 - b * ys**2 - q * xs + b * r * xs * ys + 1
    G = sp.groebner([P1, P2], xs, ys, order="lex")
    uni = [g for g in G.exprs if not g.has(xs)][0]
    lin = [sp.Poly(g, xs) for g in G.exprs if g.has(xs) and sp.degree(g, xs) == 1][0]
    sols = []
    for root in sp.Poly(uni, ys).all_roots():          # CRootOf objects
        yv = root.evalf(digits)
        c1, c0 = (c.subs(ys, yv) for c in lin.all_coeffs())
        xv = sp.N(-c0 / c1, digits)
        if root.is_real and xv > 0 and yv > 0:
            sols.append((xv, yv))
    return sols


# ---- timing ------------------------------------------------------------------------------------------

def _time(fn, *args):
    """Wall time of fn(*args), on emptied per-point memos (:mod:`p3p_classify.exact.memo`): each repeat of an
    instance then costs what a new batch line costs, not a second look at a point already solved."""
    clear_point_memos()
    t = time.perf_counter()
    fn(*args)
    return time.perf_counter() - t


def engine(params):
    return result_to_dict(solve_point(params), 30)


def quartic_of(params):
    from p3p_classify.table.polynomials import compiled
    return compiled("R").specialise_univariate(params).numer()


def floor_route(f):
    return f.complex_roots()


def stats(ts):
    ts = sorted(ts)
    return statistics.median(ts), ts[min(len(ts) - 1, int(0.9 * len(ts)))]


def run_batch(lines, workers: int) -> float:
    with tempfile.TemporaryDirectory() as d:
        src = os.path.join(d, "in.jsonl")
        with open(src, "w") as fh:
            fh.write("\n".join(lines) + "\n")
        t = time.perf_counter()
        out = subprocess.run([sys.executable, "-m", "p3p_classify", "batch", src, "-o", os.devnull,
                              "--workers", str(workers)], cwd=ROOT, capture_output=True, text=True,
                             env={**os.environ, "PYTHONPATH": ROOT})
        dt = time.perf_counter() - t
        if out.returncode != 0:
            raise RuntimeError(out.stderr)
    return dt


def machine_parallelism(seconds: float = 1.0) -> float:
    """Throughput of two busy processes relative to one (what any 2-worker run can reach here)."""
    code = "import time\nt=time.perf_counter()\nn=0\nwhile time.perf_counter()-t<%f: n+=1\nprint(n)" % seconds
    one = int(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout)
    procs = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True) for _ in range(2)]
    two = sum(int(p.communicate()[0]) for p in procs)
    return two / one


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=300, help="generic instances")
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--repeat", type=int, default=3, help="runs per instance and method (best kept)")
    ap.add_argument("--sympy", type=int, default=5, help="instances for the sympy baseline (0: skip)")
    ap.add_argument("--batch-lines", type=int, default=20000, help="lines for the batch throughput (0: skip)")
    ns = ap.parse_args(argv)

    pts, source = instances(ns.n, ns.seed)
    quartics = [quartic_of(pt) for pt in pts]
    for pt, f in zip(pts[:10], quartics[:10]):       # warm up caches and imports
        engine(pt), independent_route(pt), floor_route(f)
    t_eng, t_ind, t_flo = [], [], []
    for pt, f in zip(pts, quartics):
        e = i = fl = float("inf")
        for _ in range(ns.repeat):
            e = min(e, _time(engine, pt))
            i = min(i, _time(independent_route, pt))
            fl = min(fl, _time(floor_route, f))
        t_eng.append(e)
        t_ind.append(i)
        t_flo.append(fl)
    fast = sum(1 for pt in pts if solve_point(pt).route == "fast path")

    rows = [("engine: classify + solve, 30 digits", *stats(t_eng)),
            ("(a) independent route (no digits)", *stats(t_ind)),
            ("(b) floor: one complex_roots of R", *stats(t_flo))]
    t_sym = []
    for pt in pts[:ns.sympy]:
        t_sym.append(_time(sympy_route, pt))
    if t_sym:
        rows.append((f"(c) sympy Groebner + CRootOf ({len(t_sym)} inst.)", *stats(t_sym)))

    print(f"instances: {len(pts)} generic random rational scenes from {source}; seed {ns.seed}; "
          f"best of {ns.repeat} per instance")
    print(f"engine answered {fast}/{len(pts)} on the certified fast path (others: exact route)")
    print(f"python {sys.version.split()[0]}, python-flint {__import__('flint').__version__}, "
          f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    print()
    print(f"{'method':46s} {'median':>12s} {'p90':>12s}")
    for name, med, p90 in rows:
        print(f"{name:46s} {med * 1e6:10.1f}us {p90 * 1e6:10.1f}us")
    em = stats(t_eng)[0]
    im = stats(t_ind)[0]
    fm = stats(t_flo)[0]
    print()
    per_inst = statistics.median(e / i for e, i in zip(t_eng, t_ind))
    print(f"engine / independent route : {em / im:6.3f}  (median of per-instance ratios {per_inst:.3f}; "
          f"target <= 0.5: {'met' if em / im <= 0.5 else 'MISSED'})")
    print(f"engine / floor             : {em / fm:6.3f}")
    if t_sym:
        sm = stats(t_sym)[0]
        print(f"sympy / engine             : {sm / em:8.0f}x  (target >= 5000x: {'met' if sm / em >= 5000 else 'MISSED'})")

    if ns.batch_lines:
        lines = [json.dumps({**{k: str(v) for k, v in zip("pqrab", pts[i % len(pts)])}, "id": i})
                 for i in range(ns.batch_lines)]
        best = {1: float("inf"), 2: float("inf")}
        start = float("inf")
        for _ in range(2):
            for w in (1, 2):
                best[w] = min(best[w], run_batch(lines, w))
            start = min(start, run_batch(lines[:1], 1))
        print()
        print(f"batch, {ns.batch_lines} lines (wall clock of the whole command, best of 2; start-up "
              f"alone {start:.2f} s):")
        for w in (1, 2):
            print(f"  --workers {w}: {best[w]:6.2f} s   {ns.batch_lines / best[w]:8.0f} lines/s   "
                  f"(after start-up: {ns.batch_lines / (best[w] - start):8.0f} lines/s)")
        sp_ = best[1] / best[2]
        print(f"  after start-up: workers 2 / workers 1 = {(best[1] - start) / (best[2] - start):.2f}")
        par = machine_parallelism()
        print(f"  throughput ratio workers 2 / workers 1: {sp_:.2f}  (target >= 1.7: "
              f"{'met' if sp_ >= 1.7 else 'MISSED'})")
        print(f"  reference: two busy processes on this machine right now reach {par:.2f}x one "
              f"(other load shares the cores); batch reaches {sp_ / par:.0%} of that")


if __name__ == "__main__":
    main()
