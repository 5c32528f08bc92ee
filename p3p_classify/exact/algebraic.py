"""Exact algebraic numbers: a defining polynomial over Q plus an isolating ball.

An :class:`AlgebraicNumber` is a root of an irreducible, primitive integer
polynomial, singled out by a complex ball (flint ``acb``) that contains that root
and no other.  The ball comes from flint's certified root isolation
(``fmpz_poly.complex_roots``), and it can be refined to any precision.

>>> from flint import fmpz_poly
>>> s = roots_of(fmpz_poly([-2, 0, 1]))[1]        # sqrt(2)
>>> s.digits(30)
'1.41421356237309504880168872421'
>>> s.sign(), s.is_real, s.degree
(1, True, 2)
>>> roots_of(fmpz_poly([-6, 1]))[0].rational
6
"""
from __future__ import annotations

from contextlib import contextmanager
from decimal import Context, Decimal
from fractions import Fraction
from functools import lru_cache

import math as _math

from flint import acb, acb_poly, arb, arb_poly, ctx, fmpq, fmpq_poly, fmpz_poly

__all__ = ["AlgebraicNumber", "CertifiedRoot", "roots_of", "primitive", "factor_over_q", "precision", "eval_q",
           "ball_to_decimal", "rational_digits", "arb_interval", "certified_real_roots", "real_root_count",
           "same_root", "compare_real"]

BASE_PREC = 64


@contextmanager
def precision(bits: int):
    """Temporarily set flint's working precision (flint keeps it globally)."""
    old = ctx.prec
    ctx.prec = bits
    try:
        yield
    finally:
        ctx.prec = old


def primitive(poly) -> fmpz_poly:
    """The primitive integer polynomial with positive leading coefficient proportional to ``poly``."""
    if isinstance(poly, fmpq_poly):
        poly = poly.numer()
    c = poly.content()
    if c != 1 and c != 0:
        poly = fmpz_poly([k // c for k in poly.coeffs()])
    if poly.degree() >= 0 and poly.leading_coefficient() < 0:
        poly = -poly
    return poly


def factor_over_q(poly) -> list[tuple[fmpz_poly, int]]:
    """Irreducible factors over Q (primitive, positive leading coefficient) with multiplicities."""
    if isinstance(poly, fmpq_poly):
        poly = poly.numer()
    if poly.degree() <= 0:
        return []
    _, factors = poly.factor()
    return [(primitive(f), m) for f, m in factors]


@lru_cache(maxsize=4096)
def _isolate_coeffs(coeffs: tuple, prec: int) -> tuple:
    if len(coeffs) > 2 and (_log2_spread(coeffs) > SPREAD_BITS or _bits(coeffs) > HUGE_BITS):
        got = _isolate_spread(coeffs, prec)
        if got is not None:
            return got
    with precision(prec):
        return tuple(r for r, _ in fmpz_poly(list(coeffs)).complex_roots())


# ---- isolation when the roots differ wildly in size -------------------------------------------------
#
# flint's complex_roots starts its Weierstrass-Durand-Kerner iteration from points on one
# circle; when the roots' magnitudes span thousands of bits (huge or tiny parameters such as
# 10^200/7) it needs minutes to hours, and it restarts from scratch at every precision when
# roots cluster (huge coefficients).  There the roots are found by Aberth's iteration from
# starting points on the circles of the Newton polygon (as in MPSolve) and isolated
# rigorously: with W_k = f(z_k) / (lc prod_{j != k} (z_k - z_j)), every disk D(z_k, n |W_k|)
# holds a root and pairwise disjoint disks hold exactly one each (Gershgorin's theorem for
# diag(z) - 1 W^T, whose characteristic polynomial is f / lc).  Realness is decided exactly:
# the disks that meet the real axis hold real roots iff their number is the exact number of
# real roots (Sturm).  Anything that does not validate falls back to complex_roots.

SPREAD_BITS = 96       # roots whose magnitudes differ by more than 2^96 ...
HUGE_BITS = 400        # ... or coefficients this large (clustered roots are likely): Aberth first


def _bits(coeffs: tuple) -> int:
    return max(abs(int(c)).bit_length() for c in coeffs)


def _newton_polygon(coeffs: tuple) -> list[tuple[float, int]]:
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
    edges = _newton_polygon(coeffs)
    return max(e[0] for e in edges) - min(e[0] for e in edges)


@lru_cache(maxsize=1024)
def _real_root_count_exact(coeffs: tuple) -> int:
    """Number of distinct real roots of a squarefree integer polynomial (Sturm sequence over Q)."""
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
        coarse = _isolate_coeffs(coeffs, prec // 2)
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
                      for k, (lr, m) in enumerate(_newton_polygon(coeffs)) for t in range(m)]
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
    """Isolating balls from approximations ``zs`` (Gershgorin / Weierstrass disks), or None."""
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
    if len(real) != _real_root_count_exact(coeffs):
        return None                    # a disk near the axis may still hold a non-real root
    intervals = sorted((arb(zs[k].real, rad[k]) for k in real), key=lambda x: x.mid())
    if any(not u < v for u, v in zip(intervals, intervals[1:])):
        return None
    others = [acb(arb(zs[k].real, rad[k]), arb(zs[k].imag, rad[k])) for k in range(n) if k not in real]
    return tuple(acb(x) for x in intervals) + tuple(others)


def _isolate(poly: fmpz_poly, prec: int) -> tuple:
    """Isolating balls of the roots of a squarefree polynomial (cached: refinement recomputes them)."""
    return _isolate_coeffs(tuple(int(c) for c in poly.coeffs()), prec)


def eval_q(poly: fmpq_poly, z):
    """Evaluate a rational polynomial at a ball (fmpq_poly cannot take acb directly)."""
    return poly.numer()(z) / poly.denom()


def arb_interval(x: arb) -> tuple[fmpq, fmpq]:
    """The ball [mid - rad, mid + rad] as exact rational endpoints."""
    m, e = x.mid().man_exp()
    mid = fmpq(m) * (fmpq(2) ** e if e >= 0 else fmpq(1, 2 ** (-e)))
    rm, re = x.rad().man_exp()
    rad = fmpq(rm) * (fmpq(2) ** re if re >= 0 else fmpq(1, 2 ** (-re)))
    return mid - rad, mid + rad


@lru_cache(maxsize=64)
def _decimal_context(digits: int) -> Context:
    return Context(prec=digits)


def ball_to_decimal(x: arb, digits: int) -> str:
    """Decimal string of the midpoint of a (tight) real ball, ``digits`` significant digits.

    The midpoint m * 2^e is exact; one correctly rounded Decimal division gives the digits.
    The string always shows ``digits`` significant digits: a midpoint that happens to be a
    short binary fraction (9.25) is padded (9.25000...), so that it does not read as an exact
    value (exact rationals are printed by :func:`rational_digits`).
    """
    m, e = x.mid().man_exp()
    m, e = int(m), int(e)
    c = _decimal_context(digits)
    value = c.divide(Decimal(m), Decimal(1 << -e)) if e < 0 else c.divide(Decimal(m << e), _ONE)
    sign, digs, exp = value.as_tuple()
    if len(digs) < digits and m != 0:
        pad = digits - len(digs)
        value = Decimal((sign, digs + (0,) * pad, exp - pad))
    return _format_decimal(value)


_ONE = Decimal(1)


def _format_decimal(value: Decimal) -> str:
    return format(value, "f") if abs(value.adjusted()) < 25 else str(value)


def rational_digits(q, digits: int) -> str:
    """An exact rational rounded (half-even) to ``digits`` significant digits, formatted as
    :func:`ball_to_decimal` formats (plain notation unless the exponent is large)."""
    q = fmpq(q)
    return _format_decimal(_decimal_context(digits).divide(Decimal(int(q.p)), Decimal(int(q.q))))


class AlgebraicNumber:
    """A root of the irreducible primitive polynomial ``poly``, isolated by ``ball``."""

    __slots__ = ("_poly", "_ball", "_prec", "is_real", "_rational")

    def __init__(self, poly: fmpz_poly, ball: acb, prec: int):
        self._poly = poly
        self._ball = ball
        self._prec = prec
        self.is_real = ball.imag.is_exact() and ball.imag == 0
        self._rational = fmpq(-poly[0], poly[1]) if poly.degree() == 1 else None

    @property
    def poly(self) -> fmpz_poly:
        """The minimal polynomial: irreducible, primitive, positive leading coefficient."""
        return self._poly

    @property
    def rational(self):
        """The value as an fmpq if it is rational, else None (decided exactly)."""
        return self._rational

    @property
    def degree(self) -> int:
        return self.poly.degree()

    def ball(self, prec: int = BASE_PREC) -> acb:
        """An enclosure with about ``prec`` bits of accuracy (refined as needed)."""
        if self.rational is not None:
            with precision(prec):
                return acb(self.rational)
        if prec > self._prec:
            candidates = [z for z in _isolate(self.poly, prec) if z.overlaps(self._ball)]
            if len(candidates) != 1:  # cannot happen: both lists isolate the roots
                raise ArithmeticError("lost track of an isolated root while refining")
            self._ball, self._prec = candidates[0], prec
        return self._ball

    def real_ball(self, prec: int = BASE_PREC) -> arb:
        if not self.is_real:
            raise ValueError("not a real number")
        return self.ball(prec).real

    def sign(self) -> int:
        """Exact sign of a real algebraic number (the ball is refined until it excludes 0)."""
        if self.rational is not None:
            return (self.rational > 0) - (self.rational < 0)
        prec = BASE_PREC
        while True:  # terminates: an irreducible poly other than x has no root 0
            x = self.real_ball(prec)
            if x > 0:
                return 1
            if x < 0:
                return -1
            prec *= 2

    def isolating_interval(self, prec: int = BASE_PREC) -> tuple[fmpq, fmpq]:
        """Rational (lo, hi) containing this real root and no other root of ``poly``."""
        if self.rational is not None:
            return self.rational, self.rational
        return arb_interval(self.real_ball(prec))

    def digits(self, n: int = 30) -> str:
        """Decimal string with at least ``n`` correct significant digits (real part only if real).

        A rational value is rounded exactly (half-even) to ``n`` significant digits.
        """
        if self.rational is not None:
            return rational_digits(self.rational, n)
        if not self.is_real:
            raise ValueError("digits() of a non-real number; use complex_digits()")
        prec = int(n * 3.33) + 32
        while True:
            x = self.real_ball(prec)
            if x.rel_accuracy_bits() > n * 3.33 + 8:
                return ball_to_decimal(x, n)
            prec *= 2

    def complex_digits(self, n: int = 15) -> tuple[str, str]:
        prec = int(n * 3.33) + 32
        z = self.ball(prec)
        return ball_to_decimal(z.real, n), ball_to_decimal(z.imag, n)

    def equals(self, other: "AlgebraicNumber") -> bool:
        """Exactly: is this the same number as ``other``?  (See :func:`same_root`.)"""
        return same_root(self, other)

    def to_fraction(self) -> Fraction | None:
        return None if self.rational is None else Fraction(int(self.rational.p), int(self.rational.q))

    def __float__(self) -> float:
        return float(self.real_ball(64).mid())

    def __repr__(self) -> str:
        if self.rational is not None:
            return f"AlgebraicNumber({self.rational})"
        shown = self.digits(15) if self.is_real else "%s%+si" % self.complex_digits(8)
        return f"AlgebraicNumber(root of {self.poly} near {shown})"


def same_root(u: AlgebraicNumber, v: AlgebraicNumber) -> bool:
    """Exactly: are u and v the same algebraic number?

    Overlapping balls prove nothing (two balls isolating different roots can overlap), so
    each number is located in one canonical isolation of the common minimal polynomial:
    the ball of u meets exactly one of its pairwise disjoint isolating balls (refined until
    it does), and that one holds u.  Equal iff both land on the same ball.
    """
    if u is v:
        return True
    if u.poly != v.poly:
        return False                 # distinct minimal polynomials: distinct numbers
    if u.poly.degree() == 1:
        return True
    prec = BASE_PREC
    while True:
        A, B = u.ball(prec), v.ball(prec)
        if not A.overlaps(B):
            return False
        canon = _isolate(u.poly, prec)
        ia = [j for j, w in enumerate(canon) if w.overlaps(A)]
        ib = [j for j, w in enumerate(canon) if w.overlaps(B)]
        if len(ia) == 1 and len(ib) == 1:
            return ia[0] == ib[0]
        prec *= 2
        if prec > 1 << 18:
            raise ArithmeticError("could not decide equality of two algebraic numbers")


def compare_real(u: AlgebraicNumber, v: AlgebraicNumber) -> int:
    """Exact order (-1, 0, 1) of two real algebraic numbers: balls until disjoint, or proven equal."""
    ru, rv = u.rational, v.rational
    if ru is not None and rv is not None:
        return (ru > rv) - (ru < rv)
    if u is v:
        return 0
    equal_possible = ru is None and rv is None and u.poly == v.poly
    prec = BASE_PREC
    while True:
        A, B = u.real_ball(prec), v.real_ball(prec)
        if A < B:
            return -1
        if A > B:
            return 1
        if equal_possible:
            if same_root(u, v):
                return 0
            equal_possible = False       # distinct: refinement separates them
        prec *= 2
        if prec > 1 << 18:
            raise ArithmeticError("could not order two real algebraic numbers")


def roots_of(poly) -> list[AlgebraicNumber]:
    """All distinct complex roots of ``poly`` (any nonzero polynomial over Q), real ones first, ascending."""
    out = []
    for f, _ in factor_over_q(poly):
        out.extend(AlgebraicNumber(f, z, BASE_PREC) for z in _isolate(f, BASE_PREC))
    real = sorted((z for z in out if z.is_real), key=lambda z: z.real_ball().mid())
    return real + [z for z in out if not z.is_real]


_UX = None


def _ux_ctx():
    global _UX
    if _UX is None:
        from flint import fmpq_mpoly_ctx
        _UX = fmpq_mpoly_ctx.get(("u", "X"), "lex")
    return _UX


def _poly_in(ctx_, var_index: int, poly: fmpq_poly):
    exps = [0, 0]
    out = {}
    for i, c in enumerate(poly.coeffs()):
        if c != 0:
            exps[var_index] = i
            out[tuple(exps)] = c
    return ctx_.from_dict(out)


def image(h: fmpq_poly, base: AlgebraicNumber) -> AlgebraicNumber:
    """The algebraic number h(base), exactly: minimal polynomial via Res_u(phi(u), X - h(u)).

    >>> from flint import fmpz_poly, fmpq_poly
    >>> s = roots_of(fmpz_poly([-2, 0, 1]))[1]
    >>> image(fmpq_poly([1, 0, 1]), s).rational       # sqrt(2)^2 + 1
    3
    """
    if base.rational is not None:
        v = h(base.rational)
        return AlgebraicNumber(primitive(fmpq_poly([-v, 1])), acb(v), BASE_PREC)
    h = h % fmpq_poly(base.poly)
    if h.degree() <= 0:
        v = h[0] if h.degree() == 0 else fmpq(0)
        return AlgebraicNumber(primitive(fmpq_poly([-v, 1])), acb(v), BASE_PREC)
    c = _ux_ctx()
    phi = _poly_in(c, 0, fmpq_poly(base.poly))
    X = c.gens()[1]
    res = phi.resultant(X - _poly_in(c, 0, h), "u")
    dense = [fmpq(0)] * (res.degrees()[1] + 1)
    for (_, j), v in res.to_dict().items():
        dense[j] = v
    candidates = [(f, 0) for f, _ in factor_over_q(fmpq_poly(dense))]

    def enclosure(prec):
        xb = base.ball(prec)
        with precision(prec):        # evaluate at the working precision, not flint's default 53 bits
            return eval_q(h, xb)
    return select_root([f for f, _ in candidates], enclosure)


def select_root(polys, enclosure) -> AlgebraicNumber:
    """The unique root, among the roots of ``polys``, of a number whose balls ``enclosure(prec)`` shrink to it."""
    prec = BASE_PREC
    while True:
        z = enclosure(prec)
        hits = [(f, w) for f in polys for w in _isolate(f, prec) if w.overlaps(z)]
        if len(hits) == 1:
            f, w = hits[0]
            return AlgebraicNumber(f, w, prec)
        if not hits:
            raise ArithmeticError("enclosure meets no candidate root")
        prec *= 2
        if prec > 1 << 16:
            raise ArithmeticError("could not separate candidate roots")


# ---- certified real roots of an integer quartic (the main branch's fast path) ----------------------
#
# Floats only propose: Ferrari's formulas (repaired by Aberth's iteration when needed) give
# approximate roots, which are refined by Newton's method in ball arithmetic and then
# *certified* by the interval Newton test: N(I) = m - f(m)/f'(I) inside the interior of I
# proves that I holds exactly one root of f, and that it is simple.  The number of real roots
# is decided exactly: sign(disc) = (-1)^(number of conjugate pairs) for a squarefree real
# quartic, and for disc > 0 the classical P, D test (Rees 1922) tells four real roots from
# none.  Whenever anything cannot be certified the caller falls back to the exact route
# (factorisation over Q + ``complex_roots``).

def quartic_discriminant(a: int, b: int, c: int, d: int, e: int) -> int:
    """Discriminant of a x^4 + b x^3 + c x^2 + d x + e (exact integers), as (4 I^3 - J^2) / 27."""
    i = 12 * a * e - 3 * b * d + c * c
    j = 72 * a * c * e + 9 * b * c * d - 27 * a * d * d - 27 * e * b * b - 2 * c * c * c
    return (4 * i * i * i - j * j) // 27


def real_root_count(a: int, b: int, c: int, d: int, e: int):
    """Exact number of real roots of a squarefree quartic (a != 0); None if not squarefree or undecided."""
    disc = quartic_discriminant(a, b, c, d, e)
    if disc == 0:
        return None
    if disc < 0:
        return 2
    P = 8 * a * c - 3 * b * b
    D = 64 * a * a * a * e - 16 * a * a * c * c + 16 * a * b * b * c - 16 * a * a * b * d - 3 * b * b * b * b
    if P > 0 or D > 0:
        return 0
    if P < 0 and D < 0:
        return 4
    return None


def _ferrari(b: float, c: float, d: float, e: float) -> list[complex]:
    """Approximate roots of the monic quartic x^4 + b x^3 + c x^2 + d x + e (floats; uncertified)."""
    s = b / 4
    s2 = s * s
    P = c - 6 * s2
    Q = d - 2 * c * s + 8 * s2 * s
    R = e - d * s + c * s2 - 3 * s2 * s2
    # resolvent cubic m^3 + P m^2 + (P^2/4 - R) m - Q^2/8 = 0; any root m != 0 serves
    B = P * P / 4 - R
    p3 = B - P * P / 3
    q3 = 2 * P * P * P / 27 - P * B / 3 - Q * Q / 8
    w = complex(q3 * q3 / 4 + p3 * p3 * p3 / 27) ** 0.5
    h = -q3 / 2
    u = h + w if h * w.real >= 0 else h - w
    if u == 0:
        m = -P / 3
    else:
        S = u ** (1 / 3)
        m = S - p3 / (3 * S) - P / 3
        if abs(m) < 1e-8 * (abs(P) + abs(B) ** 0.5 + 1e-300):
            m = S * _CUBE_ROOTS[1] - p3 / (3 * S * _CUBE_ROOTS[1]) - P / 3
    if abs(m) < 1e-300:      # biquadratic: t^4 + P t^2 + R
        r = complex(P * P - 4 * R) ** 0.5
        t1, t2 = ((-P + r) / 2) ** 0.5, ((-P - r) / 2) ** 0.5
        out = (t1, -t1, t2, -t2)
    else:
        sq = (2 * m) ** 0.5
        half = P / 2 + m
        corr = Q / (2 * sq)
        d1 = (sq * sq - 4 * (half - corr)) ** 0.5   # t^2 + sq t + (P/2 + m - Q/(2 sq))
        d2 = (sq * sq - 4 * (half + corr)) ** 0.5   # t^2 - sq t + (P/2 + m + Q/(2 sq))
        out = ((-sq + d1) / 2, (-sq - d1) / 2, (sq + d2) / 2, (sq - d2) / 2)
    return [t - s for t in out]


_CUBE_ROOTS = (1, complex(-0.5, 3 ** 0.5 / 2), complex(-0.5, -(3 ** 0.5) / 2))


def _polish(fl: tuple, z, steps: int = 2):
    """Newton steps on the float quartic ``fl``; a float stays a float, a complex a complex."""
    a, b, c, d, e = fl
    for _ in range(steps):
        g = ((4 * a * z + 3 * b) * z + 2 * c) * z + d
        if g == 0:
            break
        z = z - ((((a * z + b) * z + c) * z + d) * z + e) / g
    return z


def _aberth(fl: tuple, zs: list, iterations: int = 60) -> list:
    """Aberth-Ehrlich iteration on all roots at once (floats; repairs poor or colliding seeds)."""
    a, b, c, d, e = fl
    # break the conjugate symmetry of the seeds (it would keep a pair off the real axis) and
    # separate coincident ones
    zs = [complex(z) * (1 + 1e-3 * (k + 1) * (1 + 2j)) + 1e-3 * (k + 1) * 1j for k, z in enumerate(zs)]
    for _ in range(iterations):
        moved = 0.0
        new = []
        for k, z in enumerate(zs):
            f = (((a * z + b) * z + c) * z + d) * z + e
            g = ((4 * a * z + 3 * b) * z + 2 * c) * z + d
            if f == 0:
                new.append(z)
                continue
            s = sum(1 / (z - w) for j, w in enumerate(zs) if j != k and z != w)
            if g == 0:
                step = 1e-3 * (1 + abs(z))
            else:
                ratio = f / g
                step = ratio / (1 - ratio * s)
            new.append(z - step)
            moved = max(moved, abs(step) / (1 + abs(z)))
        zs = new
        if moved < 1e-15:
            break
    return zs


class _Quartic:
    """Ball polynomial and derivative of an integer polynomial, at one precision."""

    __slots__ = ("prec", "lead", "f", "df", "margin")

    def __init__(self, coeffs: tuple, prec: int):
        cs = [arb(c) for c in reversed(coeffs)]
        self.prec = prec
        self.lead = cs[-1]
        self.f = arb_poly(cs)
        self.df = self.f.derivative()
        self.margin = arb(2) ** (16 - prec)


def _newton_certify(F: _Quartic, seed, min_steps: int = 1, max_steps: int = 12):
    """(enclosure, isolating interval) of a simple real root near ``seed``, or None (ctx.prec = F.prec).

    Newton steps on midpoints (one suffices from a float seed), then the interval Newton test
    on I = m +- delta with delta a few times the last step plus a relative margin
    2^(16 - prec); retried after further steps if it fails.  The isolating interval I holds
    exactly one root; the enclosure N(I) (inside I) has about prec - 16 bits of relative accuracy.
    """
    f, df = F.f, F.df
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
            delta = (abs(step).upper() * 4 + abs(m).upper() * F.margin).upper()
            interval = arb(m, delta)
            deriv = df(interval)
            if not deriv.contains(0):
                newton = m - fm / deriv
                if interval.contains_interior(newton):
                    return newton, interval
        m = (m - step).mid()
    return None


def certify_simple_real_root(coeffs: tuple, seed, prec: int):
    """(enclosure, isolating interval) of a simple real root of sum coeffs[i] x^(n-i) near ``seed``, or None."""
    old = ctx.prec
    ctx.prec = prec
    try:
        return _newton_certify(_Quartic(coeffs, prec), seed)
    finally:
        ctx.prec = old


def certified_real_roots(coeffs: tuple, prec: int = 160, with_poly: bool = False):
    """The real roots of the squarefree integer quartic sum coeffs[i] x^(4-i), certified, ascending.

    Returns a list of (enclosure, isolating interval) pairs -- each interval holds exactly
    one root, the enclosures are pairwise disjoint and their number is the exact number of
    real roots -- or None when the fast certification does not succeed (a multiple root,
    clustered roots, overflow, ...): the caller then uses the exact route.  With
    ``with_poly`` the ball polynomial (a ``_Quartic``) comes along: ``(roots, F)``.
    """
    old = ctx.prec
    ctx.prec = prec
    try:
        F = _Quartic(coeffs, prec)
        roots = _real_roots(coeffs, F)
    finally:
        ctx.prec = old
    return (roots, F) if with_poly else roots


def _real_roots(coeffs: tuple, F: "_Quartic"):
    a, b, c, d, e = coeffs
    if a == 0:
        return None
    want = real_root_count(a, b, c, d, e)
    if want is None:
        return None
    if want == 0:
        return []
    try:
        fl = (1.0, b / a, c / a, d / a, e / a)
        seeds = _real_seeds(*fl[1:])
    except (OverflowError, ZeroDivisionError, ValueError):
        return None
    out = None
    if seeds is not None and len(seeds) == want:
        out = _certify_seeds(F, fl, seeds, want)
    if out is not None:
        return out
    try:                     # complex Ferrari, then Aberth's iteration for poor seeds
        approx = _ferrari(*fl[1:])
    except (OverflowError, ZeroDivisionError, ValueError):
        return None
    out = _certify_seeds(F, fl, approx, want)
    if out is None:          # poor seeds (widely spread or clustered roots): repair them once
        try:
            approx = _aberth(fl, [_polish(fl, z) for z in approx])
        except (OverflowError, ZeroDivisionError, ValueError):
            return None
        out = _certify_seeds(F, fl, approx, want)
    return out


def _real_seeds(b: float, c: float, d: float, e: float):
    """Approximate real roots of x^4 + b x^3 + c x^2 + d x + e in real floats (uncertified), or None.

    Ferrari with a positive root m of the resolvent cubic: the depressed quartic splits into
    the real quadratics t^2 +- sqrt(2m) t + P/2 + m -+ Q / (2 sqrt(2m)).
    """
    s = b / 4
    s2 = s * s
    P = c - 6 * s2
    Q = d - 2 * c * s + 8 * s2 * s
    R = e - d * s + c * s2 - 3 * s2 * s2
    if Q == 0:
        return None
    # resolvent m^3 + P m^2 + (P^2/4 - R) m - Q^2/8: negative at 0, so it has a root m > 0
    B = P * P / 4 - R
    p3 = B - P * P / 3
    q3 = 2 * P * P * P / 27 - P * B / 3 - Q * Q / 8
    disc = q3 * q3 / 4 + p3 * p3 * p3 / 27
    if disc >= 0:
        w = disc ** 0.5
        m = _cbrt(-q3 / 2 + w) + _cbrt(-q3 / 2 - w) - P / 3
    else:                     # three real roots: the largest is positive
        rho = (-p3 / 3) ** 0.5
        cos3 = max(-1.0, min(1.0, -q3 / (2 * rho ** 3)))
        m = 2 * rho * _cos(_acos(cos3) / 3) - P / 3
    if not m > 0:
        return None
    sq = (2 * m) ** 0.5
    half = P / 2 + m
    corr = Q / (2 * sq)
    out = []
    for sg, c0 in ((1, half - corr), (-1, half + corr)):
        dd = sq * sq - 4 * c0                       # t^2 + sg sq t + c0
        if dd >= 0:
            r = dd ** 0.5
            out += [(-sg * sq + r) / 2 - s, (-sg * sq - r) / 2 - s]
    return out


from math import acos as _acos, cbrt as _cbrt, cos as _cos  # noqa: E402


def _realness(z: complex) -> float:
    return abs(z.imag) / (1 + abs(z.real))


def _certify_seeds(F: _Quartic, fl, approx, want):
    if want < len(approx):
        approx = sorted(approx, key=_realness)[:want]
    try:
        seeds = sorted([_polish(fl, z.real, 1) for z in approx])
    except (OverflowError, ZeroDivisionError):
        return None
    if any(s != s or abs(s) == float("inf") for s in seeds):
        return None
    out = []
    for s in seeds:
        got = _newton_certify(F, s)
        if got is None:
            return None
        if out and not out[-1][0] < got[0]:      # two seeds on the same root, or out of order
            return None
        out.append(got)
    return out


@lru_cache(maxsize=1024)
def _factors_of(coeffs: tuple) -> tuple:
    return tuple(f for f, _ in factor_over_q(fmpz_poly(list(reversed(coeffs)))))


class CertifiedRoot(AlgebraicNumber):
    """A simple real root of the squarefree integer polynomial ``coeffs`` (highest degree first).

    Certified by interval Newton (:func:`certified_real_roots`).  The minimal polynomial
    (factorisation over Q) is computed only when asked for; rationality is decided exactly
    and cheaply: a rational root u/v in lowest terms has v | lead, so lead * x must be an
    integer n, and then F(n / lead) = 0 is tested exactly.
    """

    __slots__ = ("_coeffs", "_interval", "_rational_known", "_lead")

    def __init__(self, coeffs: tuple, enclosure: arb, interval: arb, prec: int, lead: arb | None = None):
        self._coeffs = coeffs
        self._interval = interval
        self._ball = acb(enclosure)
        self._prec = prec
        self.is_real = True
        self._poly = None
        self._rational = None
        self._rational_known = False
        self._lead = lead           # coeffs[0] as a ball (exact), to save a conversion

    @property
    def poly(self) -> fmpz_poly:
        if self._poly is None:
            factors = _factors_of(self._coeffs)
            if len(factors) == 1:
                self._poly = factors[0]
            else:
                prec = self._prec
                while True:
                    x = self.ball(prec)
                    with precision(prec):
                        hits = [f for f in factors if f(x).contains(0)]
                    if len(hits) == 1:
                        self._poly = hits[0]
                        break
                    if not hits or prec > 1 << 16:
                        raise ArithmeticError("certified root matches no factor")
                    prec *= 2
            if self._poly.degree() == 1 and not self._rational_known:
                self._rational = fmpq(-self._poly[0], self._poly[1])
                self._rational_known = True
        return self._poly

    @property
    def rational(self):
        if not self._rational_known:
            self._rational = self._find_rational()
            self._rational_known = True
        return self._rational

    def _find_rational(self):
        lead = self._coeffs[0]
        prec = self._prec
        while True:
            old = ctx.prec
            ctx.prec = prec + 16
            try:
                la = self._lead if self._lead is not None else lead
                t = self._ball.real * la if prec <= self._prec else self.real_ball(prec) * la
                if not t.contains_integer():
                    return None                # lead * x is not an integer: x is irrational
                n = t.unique_fmpz()
                if n is not None:
                    ni = int(n)
                    total, lead_power = 0, 1   # lead^k * F(n / lead), exactly (homogeneous Horner)
                    for c in self._coeffs:
                        total = total * ni + c * lead_power
                        lead_power *= lead
                    if total != 0:
                        return None            # the only candidate is not a root: x is irrational
                    # n / lead is a root of F; it is x iff it lies in x's isolating interval
                    cb = arb(n) / la
                    if not cb.overlaps(self._interval):
                        return None
                    cand = fmpq(n, lead)
                    if self._interval.contains(cb):
                        return cand
                    lo, hi = arb_interval(self._interval)
                    return cand if lo <= cand <= hi else None
            finally:
                ctx.prec = old
            prec *= 2
            if prec > 1 << 16:
                raise ArithmeticError("could not decide rationality")

    def ball(self, prec: int = BASE_PREC) -> acb:
        if self._rational_known and self._rational is not None:
            with precision(prec):
                return acb(self._rational)
        if prec > self._prec:
            got = certify_simple_real_root(self._coeffs, self._ball.real.mid(), prec + 16)
            if got is None or not self._interval.contains(got[0]):
                # cannot happen for a simple root; use the exact isolation instead
                return AlgebraicNumber(self.poly, self._ball, self._prec).ball(prec)
            self._ball, self._prec = acb(got[0]), prec
        return self._ball

    def isolating_interval(self, prec: int = BASE_PREC) -> tuple[fmpq, fmpq]:
        if self.rational is not None:
            return self.rational, self.rational
        return arb_interval(self.real_ball(max(prec, self._prec)))
