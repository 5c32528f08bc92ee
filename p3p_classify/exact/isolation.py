"""Certified root isolation and refinement of integer polynomials.

:func:`isolate` returns pairwise disjoint complex balls, one around each root of a
squarefree integer polynomial (real roots as balls with an exact zero imaginary part,
ascending, first).  flint's ``fmpz_poly.complex_roots`` answers first for ordinary
polynomials; when the roots' magnitudes span thousands of bits or the coefficients are huge
(parameters such as 10^200/7 or 1e-150), where flint's iteration needs minutes, the roots are
found by a validated Aberth iteration from the circles of the Newton polygon (as in MPSolve)
and flint answers only when that does not validate.

:func:`newton_certify` and :func:`refine_real_root` certify and refine one simple real root by
the interval Newton test (a precision-doubling Newton iteration, then one certified step), so
that 10^5 digits cost a few Newton steps at the final precision.

>>> from flint import fmpz_poly
>>> [str(z.real) for z in isolate(fmpz_poly([-2, 0, 1]), 64)]
['[-1.41421356237310 +/- 4.96e-15]', '[1.41421356237310 +/- 4.96e-15]']
>>> sturm_real_root_count((-2, 0, 1))
2
"""
from __future__ import annotations

import math as _math

from flint import acb, acb_poly, arb, arb_poly, ctx, fmpq_poly, fmpz_poly

from p3p_classify.exact.memo import point_memo
from p3p_classify.exact.precision import BASE_PREC, precision

__all__ = ["isolate", "isolate_coeffs", "sturm_real_root_count", "newton_polygon", "BallPolynomial",
           "newton_certify", "refine_real_root", "exact_ball_polynomials", "SPREAD_BITS", "HUGE_BITS"]

SPREAD_BITS = 96       # roots whose magnitudes differ by more than 2^96 ...
HUGE_BITS = 400        # ... or coefficients this large (clustered roots are likely): Aberth first


def isolate(poly: fmpz_poly, prec: int) -> tuple:
    """Pairwise disjoint isolating balls of the roots of a squarefree integer polynomial.

    Real roots come first, ascending, as balls with imaginary part exactly 0; each ball holds
    exactly one root.  ``prec`` is the working precision (the balls are about that accurate).
    Cached: refining a number recomputes the isolation of its polynomial.
    """
    return isolate_coeffs(tuple(int(c) for c in poly.coeffs()), prec)


@point_memo(maxsize=4096)
def isolate_coeffs(coeffs: tuple, prec: int) -> tuple:
    """:func:`isolate` of the polynomial with integer coefficients ``coeffs`` (constant first)."""
    if len(coeffs) > 2 and (_log2_spread(coeffs) > SPREAD_BITS or _bits(coeffs) > HUGE_BITS):
        got = _isolate_spread(coeffs, prec)
        if got is not None:
            return got
    with precision(prec):
        return tuple(r for r, _ in fmpz_poly(list(coeffs)).complex_roots())


# ---- isolation when the roots differ wildly in size -------------------------------------------------
#
# With W_k = f(z_k) / (lc prod_{j != k} (z_k - z_j)), every disk D(z_k, n |W_k|) holds a root and
# pairwise disjoint disks hold exactly one each (Gershgorin's theorem for diag(z) - 1 W^T, whose
# characteristic polynomial is f / lc).  The balls returned are the boxes around those disks,
# checked pairwise disjoint themselves (a box is larger than its disk: two disks that nearly touch,
# as around a conjugate pair -1 +- 1e-150 i at low precision, can have overlapping boxes).
# Realness is decided exactly: the disks that meet the real axis hold real roots iff their number
# is the exact number of real roots (Sturm).  Anything that does not validate falls back to flint.

def _bits(coeffs: tuple) -> int:
    return max(abs(int(c)).bit_length() for c in coeffs)


def newton_polygon(coeffs: tuple) -> list[tuple[float, int]]:
    """(log2 radius, number of roots) per edge of the upper hull of (i, log2 |c_i|), constant first."""
    pts = [(i, _log2(c)) for i, c in enumerate(coeffs) if c != 0]
    hull: list = []
    for pt in pts:
        while len(hull) >= 2:
            (i1, l1), (i2, l2) = hull[-2], hull[-1]
            if (l2 - l1) * (pt[0] - i1) <= (pt[1] - l1) * (i2 - i1):
                hull.pop()
            else:
                break
        hull.append(pt)
    return [((li - lj) / (j - i), j - i) for (i, li), (j, lj) in zip(hull, hull[1:])]


def _log2(c: int) -> float:
    c = abs(int(c))
    k = c.bit_length()
    return k - 53 + _math.log2(c >> (k - 53)) if k > 60 else _math.log2(c)


def _log2_spread(coeffs: tuple) -> float:
    if coeffs[0] == 0:
        return 0.0
    edges = newton_polygon(coeffs)
    return max(e[0] for e in edges) - min(e[0] for e in edges)


@point_memo(maxsize=1024)
def sturm_real_root_count(coeffs: tuple) -> int:
    """Number of distinct real roots of a squarefree integer polynomial (constant first), by Sturm over Q."""
    f = fmpq_poly(list(coeffs))
    seq = [f, f.derivative()]
    while seq[-1].degree() > 0:
        rem = -(seq[-2] % seq[-1])
        if rem == 0:
            break
        seq.append(rem)

    def changes(vals):
        vals = [v for v in vals if v != 0]
        return sum(1 for u, v in zip(vals, vals[1:]) if (u > 0) != (v > 0))
    at_plus = [p[p.degree()] for p in seq]
    at_minus = [p[p.degree()] * (-1) ** p.degree() for p in seq]
    return changes(at_minus) - changes(at_plus)


def _isolate_spread(coeffs: tuple, prec: int):
    """Isolating balls (real roots first, ascending) by Aberth's iteration + validation, or None."""
    zs = None
    if prec >= 2 * BASE_PREC:        # refining: start from the (cached) isolation at half the precision
        coarse = isolate_coeffs(coeffs, prec // 2)
        if len(coarse) == len(coeffs) - 1:
            zs = [z.mid() for z in coarse]
    wp = prec + 32
    for _ in range(9):
        with precision(wp):
            F = acb_poly([acb(c) for c in coeffs])
            if zs is None:
                zs = [(acb(arb(2) ** int(lr)) * acb(2.0 ** (lr - int(lr)))
                       * acb(_math.cos(2 * _math.pi * t / m + 0.4 + 0.7 * k),
                             _math.sin(2 * _math.pi * t / m + 0.4 + 0.7 * k))).mid()
                      for k, (lr, m) in enumerate(newton_polygon(coeffs)) for t in range(m)]
            got = _aberth_validate(F, coeffs, zs, wp)
        if isinstance(got, tuple):
            return got
        zs = got             # clustered roots need more bits: go on from the last approximations
        wp *= 2
    return None


def _aberth_validate(F, coeffs: tuple, zs: list, wp: int):
    """Aberth's iteration on acb midpoints, validated every few steps.

    Returns the isolating balls (a tuple) once :func:`_validate` succeeds, else the last
    finite approximations (a list): at this precision the roots could not be separated
    (clusters converge linearly at first and only to about wp - separation bits).
    """
    dF = F.derivative()
    tiny = arb(2) ** (8 - wp)
    for it in range(100 + wp // 2):
        moved = False
        new = []
        for k, z in enumerate(zs):
            fz = F(z)
            if fz == 0:
                new.append(z)
                continue
            ratio = fz / dF(z)
            s = acb(0)
            for j, w in enumerate(zs):
                if j != k:
                    s += 1 / (z - w)
            step = ratio / (1 - ratio * s)
            if not step.is_finite():
                return zs
            znew = (z - step).mid()
            if not abs(step).mid() <= abs(znew).mid() * tiny:
                moved = True
            new.append(znew)
        zs = new
        if not moved or it % 16 == 15:
            got = _validate(F, coeffs, zs)
            if got:
                return got
            if not moved:
                return zs
    return zs


def _validate(F, coeffs: tuple, zs):
    """Pairwise disjoint isolating balls from approximations ``zs`` (Gershgorin / Weierstrass disks), or None."""
    n = len(zs)
    lc = acb(coeffs[-1])
    rad = []
    for k, z in enumerate(zs):
        prod = lc
        for j, w in enumerate(zs):
            if j != k:
                prod *= z - w
        W = F(z) / prod
        if not W.is_finite():
            return None
        rad.append(arb((abs(W) * n).upper()))
    for i in range(n):
        for j in range(i + 1, n):
            if not abs(zs[i] - zs[j]) > rad[i] + rad[j]:
                return None
    real = [k for k in range(n) if not abs(zs[k].imag) > rad[k]]
    if len(real) != sturm_real_root_count(coeffs):
        return None                    # a disk near the axis may still hold a non-real root
    intervals = sorted((arb(zs[k].real, rad[k]) for k in real), key=lambda x: x.mid())
    if any(not u < v for u, v in zip(intervals, intervals[1:])):
        return None
    others = [acb(arb(zs[k].real, rad[k]), arb(zs[k].imag, rad[k])) for k in range(n) if k not in real]
    balls = tuple(acb(x) for x in intervals) + tuple(others)
    for i in range(len(balls)):         # the boxes, not only the disks, must be disjoint
        for j in range(i + 1, len(balls)):
            if balls[i].overlaps(balls[j]):
                return None
    return balls


# ---- one simple real root: interval Newton --------------------------------------------------------

def exact_ball_polynomials(coeffs: tuple):
    """(f, f') as ball polynomials with exact coefficients, f = sum coeffs[i] x^(n-i) (integers).

    The derivative is formed in integers: ``arb_poly.derivative`` rounds its coefficients to the
    working precision, and a rounded f' turns Newton's quadratic convergence into a linear one
    (about 53 bits a step at flint's default precision, for 500-bit coefficients).  Both are
    converted from flint integer polynomials at a precision that holds every coefficient exactly.
    """
    f = fmpz_poly(list(reversed(coeffs)))
    df = f.derivative()
    bits = max(f.height_bits(), df.height_bits())     # a b-bit integer is exact at b bits
    old = ctx.prec
    if bits <= old:
        return arb_poly(f), arb_poly(df)
    ctx.prec = bits                       # arb_poly(fmpz_poly) rounds to ctx.prec: make it exact
    try:
        return arb_poly(f), arb_poly(df)
    finally:
        ctx.prec = old


class BallPolynomial:
    """An integer polynomial as a ball polynomial with its derivative, for Newton steps at ``prec`` bits.

    ``coeffs`` are integers, highest degree first; ``lead`` is the leading coefficient as an
    exact ball; ``margin`` = 2^(16 - prec) is the relative width of a certified interval.
    """

    __slots__ = ("coeffs", "prec", "lead", "f", "df", "margin")

    def __init__(self, coeffs: tuple, prec: int):
        self.coeffs = coeffs
        self.prec = prec
        self.f, self.df = exact_ball_polynomials(coeffs)
        self.lead = self.f[len(coeffs) - 1]
        self.margin = _margin(prec)


_MARGINS: dict = {}


def _margin(prec: int) -> arb:
    """2^(16 - prec), exact (a power of two), made once per precision."""
    m = _MARGINS.get(prec)
    if m is None:
        m = _MARGINS[prec] = arb(2) ** (16 - prec)
    return m


def newton_certify(F: BallPolynomial, seed, min_steps: int = 1, max_steps: int = 12):
    """(enclosure, isolating interval) of a simple real root near ``seed``, or None (run at ctx.prec = F.prec).

    Newton steps on midpoints (one suffices from a float seed), then the interval Newton test
    on I = m +- delta with delta a few times the last step plus a relative margin
    2^(16 - prec): N(I) = m - f(m)/f'(I) inside the interior of I proves that I holds exactly
    one root, and that it is simple.  The enclosure N(I) (inside I) has about prec - 16 bits of
    relative accuracy.  Retried after further steps if the test fails.
    """
    f, df, margin = F.f, F.df, F.margin
    m = arb(seed)
    d = None
    for k in range(max_steps):
        fm = f(m)
        if k == 0 or k > min_steps:        # after the first step f'(m) hardly changes: reuse it
            d = df(m)
        step = fm / d
        if not step.is_finite():
            return None
        if k >= min_steps:
            interval = arb(m, (abs(step).upper() * 4 + abs(m).upper() * margin).upper())
            deriv = df(interval)
            if not deriv.contains(_ZERO):
                newton = m - fm / deriv
                if interval.contains_interior(newton):
                    return newton, interval
        m = (m - step).mid()
    return None


_ZERO = arb(0)


def refine_real_root(coeffs: tuple, enclosure: arb, isolating: arb, prec: int):
    """An enclosure with about ``prec`` bits of relative accuracy of the simple real root of
    sum coeffs[i] x^(n-i) that ``isolating`` isolates and ``enclosure`` (inside it) encloses; or None.

    Newton's iteration on midpoints doubles the correct bits at each step, from the accuracy
    ``enclosure`` already has; each step evaluates f at the new accuracy and f' (and the
    quotient) at the old one, which is all Newton's method needs.  One interval Newton step
    N(I) = m - f(m) / f'(I) at ``prec`` bits then certifies the result (N(I) inside I proves
    that I holds exactly one root), and I must lie inside ``isolating`` or contain ``enclosure``
    (so it is the same root).  The cost is about two evaluations of f at the final precision.
    """
    acc = enclosure.rel_accuracy_bits() if enclosure.is_finite() else 0
    acc = max(acc, 16)
    m = enclosure.mid()
    f, df = exact_ball_polynomials(coeffs)
    while True:
        new = min(2 * acc - 8, prec)
        with precision(new + 32):
            fm = f(m)
        with precision(acc + 32):
            d = df(m)
            step = fm / d
        if not step.is_finite() or d.contains(0):
            return None
        if new >= prec:
            break                        # fm, d at m: the certifying step below starts from here
        with precision(new + 32):
            m = (m - step).mid()
        acc = new
    # interval Newton on I = m +- delta, |m - root| being about |step|; f'(I) needs only the bits
    # that m still lacks (plus a margin), the quotient too
    with precision(prec + 32):
        delta = (abs(step).upper() * 4 + abs(m).upper() * arb(2) ** (16 - prec)).upper()
        interval = arb(m, delta)
    with precision(max(prec - acc, 0) + 64):
        deriv = df(interval)
        if deriv.contains(0):
            return None
        q = fm / deriv
    with precision(prec + 32):
        newton = m - q
    if not interval.contains_interior(newton):
        return None
    # I holds exactly one root: ours if I lies in the isolating interval or I holds the old enclosure
    if not (isolating.contains(interval) or interval.contains(enclosure)):
        return None
    return newton
