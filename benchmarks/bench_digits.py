"""Cost of many digits and of huge inputs, each against a plain flint reference.

    python3 benchmarks/bench_digits.py [--repeat 3] [--max-digits 100000] [--max-bits 8192]

Prints figures only (this machine is shared: take the best of ``--repeat`` runs); asserts nothing.

1. Digits.  A generic instance's physical solution (the certified fast path) to N significant
   digits, N = 10^3, 10^4, 10^5: ``x.digits(N)`` and ``point.digits(N)`` (x and y) on a freshly
   solved instance (the solve itself not timed), against a plain flint Newton refinement of the same root (midpoints only,
   precision doubling from the same 144-bit start to the bits N digits need, no certification,
   no decimal output).  The ratio is ours / plain.
2. Height.  Instances through a known rational solution whose numbers all have B bits,
   B = 64 .. 8192: ``solve_point`` alone, ``solve_point`` + the batch line's report
   (``result_to_dict(..., 30)``, which decides rationality), and the exact layer's share
   (certified real roots of the quartic + their rationality), against one certified isolation
   of the quartic (``fmpz_poly.complex_roots``); with the exponent k of a fitted cost ~ B^k.
"""
from __future__ import annotations

import argparse
import math
import os
import random
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

from flint import arb, arb_poly, fmpq  # noqa: E402

from p3p_classify.engine.solve import solve, solve_point  # noqa: E402
from p3p_classify.exact.memo import clear_point_memos  # noqa: E402
from p3p_classify.exact.precision import bits_for_digits, precision, working_precision  # noqa: E402
from p3p_classify.exact.quartic import CertifiedRoot, certified_real_roots  # noqa: E402
from p3p_classify.io.report import result_to_dict  # noqa: E402

GENERIC = ("1/3", "2/5", "-1/7", "6/5", "3/4")


def best(fn, repeat: int, setup=None) -> float:
    """The fastest of ``repeat`` runs of ``fn()`` (or ``fn(setup())``, setup not timed), in seconds, each on
    emptied per-point memos (:mod:`p3p_classify.exact.memo`), as in the other benchmarks."""
    times = []
    for _ in range(repeat):
        clear_point_memos()         # (before the setup: a line's own solve may leave memos its digits use)
        arg = setup() if setup is not None else None
        t = time.perf_counter()
        fn() if setup is None else fn(arg)
        times.append(time.perf_counter() - t)
    return min(times)


def plain_newton(coeffs: tuple, start: arb, bits: int) -> arb:
    """The reference: Newton's iteration on midpoints with doubling precision up to ``bits`` (no certification)."""
    f = arb_poly([arb(c) for c in reversed(coeffs)])
    df = f.derivative()
    m, p = start.mid(), 144
    while p < bits:
        p = min(2 * p, bits)
        with precision(p):
            m = (m - f(m) / df(m)).mid()
    return m


def digits_row(n: int, repeat: int):
    """(plain Newton, x.digits(n), point.digits(n)) in seconds."""
    pt = solve(*GENERIC).solutions[0]
    coeffs, start = pt.x.coeffs, pt.x.current_ball().real

    def fresh():
        return solve(*GENERIC).solutions[0]         # a point never refined (the solve is not timed)
    return (best(lambda: plain_newton(coeffs, start, working_precision(n)), repeat),
            best(lambda point: point.x.digits(n), repeat, fresh),
            best(lambda point: point.digits(n), repeat, fresh))


def digits_table(repeat: int, max_digits: int) -> None:
    print("1. digits of a generic solution", GENERIC, "(certified fast path), best of", repeat)
    print(f"   {'N':>7} {'plain Newton':>13} {'x.digits':>10} {'ratio':>6} {'(x, y)':>10} {'ratio':>6}")
    n = 1000
    while n <= max_digits:
        t_plain, t_x, t_xy = digits_row(n, repeat)
        print(f"   {n:>7} {t_plain * 1e3:>10.2f} ms {t_x * 1e3:>7.2f} ms {t_x / t_plain:>6.2f} "
              f"{t_xy * 1e3:>7.2f} ms {t_xy / t_plain:>6.2f}")
        n *= 10
    print(f"   ({bits_for_digits(10 ** 5)} bits for 10^5 digits; x.digits and (x, y) start from a freshly solved"
          " point: rationality, refinement, certification and the decimal text)")


def known_solution_instance(bits: int, rng: random.Random):
    """(p, q, r, a, b) with a rational solution (x, y) > 0, every number with a ``bits``-bit denominator."""
    def rational(lo, hi):
        d = rng.randrange(2 ** (bits - 1), 2 ** bits)
        return fmpq(rng.randrange(lo * d // 10, hi * d // 10), d)
    p, q, r = rational(-15, 15), rational(-15, 15), rational(-15, 15)
    x, y = rational(2, 30), rational(2, 30)
    v = x * x + y * y - x * y * r
    return p, q, r, (y * y + 1 - y * p) / v, (x * x + 1 - x * q) / v


def quartic_of(params):
    """The main-branch quartic R(x) at ``params`` as a primitive integer polynomial."""
    from p3p_classify.exact.algebraic import primitive
    from p3p_classify.table.polynomials import compiled
    return primitive(compiled("R").specialise_univariate(params))


def exact_layer(f) -> list:
    """The exact layer's share of a solve: certified real roots of the quartic and their rationality."""
    coeffs = tuple(int(c) for c in reversed(f.coeffs()))
    roots = certified_real_roots(coeffs)
    return [CertifiedRoot(coeffs, enclosure, interval, 144).rational for enclosure, interval in roots or ()]


def fitted_exponent(xs, ys) -> float:
    """k of the least-squares fit log y = k log x + c."""
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def height_row(params, repeat: int):
    """(solve_point, + report, exact layer, one isolation) in seconds, and the quartic's coefficient bits."""
    f = quartic_of(params)
    t_solve = best(lambda: solve_point(params), repeat)
    t_report = best(lambda: result_to_dict(solve_point(params), 30), repeat)
    t_exact = best(lambda: exact_layer(f), repeat)
    with precision(160):
        t_iso = best(lambda: f.complex_roots(), repeat)
    return t_solve, t_report, t_exact, t_iso, f.height_bits()


def height_table(repeat: int, max_bits: int) -> None:
    print("\n2. height: instances through a known rational solution, best of", repeat)
    print(f"   {'bits':>5} {'coeff bits':>10} {'solve_point':>12} {'+ report':>10} {'exact layer':>12} "
          f"{'isolation':>10} {'solve/isol':>10}")
    rng = random.Random(1)
    rows = []
    bits = 64
    while bits <= max_bits:
        t_solve, t_report, t_exact, t_iso, height = height_row(known_solution_instance(bits, rng), repeat)
        rows.append((bits, t_solve, t_report, t_exact, t_iso))
        print(f"   {bits:>5} {height:>10} {t_solve * 1e3:>9.2f} ms {t_report * 1e3:>7.2f} ms "
              f"{t_exact * 1e3:>9.2f} ms {t_iso * 1e3:>7.2f} ms {t_solve / t_iso:>10.1f}")
        bits *= 2
    xs = [r[0] for r in rows]
    print("   fitted growth exponent k (cost ~ bits^k): "
          + ", ".join(f"{name} {fitted_exponent(xs, [r[i] for r in rows]):.2f}"
                      for i, name in ((1, "solve_point"), (2, "+ report"), (3, "exact layer"), (4, "isolation"))))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--max-digits", type=int, default=10 ** 5)
    ap.add_argument("--max-bits", type=int, default=8192)
    ns = ap.parse_args(argv)
    digits_table(ns.repeat, ns.max_digits)
    height_table(ns.repeat, ns.max_bits)
    return 0


if __name__ == "__main__":
    sys.exit(main())
