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
from decimal import Decimal, localcontext
from fractions import Fraction
from functools import lru_cache

from flint import acb, arb, ctx, fmpq, fmpq_poly, fmpz_poly

__all__ = ["AlgebraicNumber", "roots_of", "primitive", "factor_over_q", "precision", "eval_q", "ball_to_decimal",
           "arb_interval"]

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
    with precision(prec):
        return tuple(r for r, _ in fmpz_poly(list(coeffs)).complex_roots())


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


def ball_to_decimal(x: arb, digits: int) -> str:
    """Decimal string of the midpoint of a (tight) real ball, ``digits`` significant digits."""
    lo, hi = arb_interval(x)
    mid = (lo + hi) / 2
    with localcontext() as c:
        c.prec = digits
        value = Decimal(int(mid.p)) / Decimal(int(mid.q))
    return format(value, "f") if abs(value.adjusted()) < 25 else str(value)


class AlgebraicNumber:
    """A root of the irreducible primitive polynomial ``poly``, isolated by ``ball``."""

    __slots__ = ("poly", "_ball", "_prec", "is_real", "rational")

    def __init__(self, poly: fmpz_poly, ball: acb, prec: int):
        self.poly = poly
        self._ball = ball
        self._prec = prec
        self.is_real = ball.imag.is_exact() and ball.imag == 0
        self.rational = fmpq(-poly[0], poly[1]) if poly.degree() == 1 else None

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
        """Decimal string with at least ``n`` correct significant digits (real part only if real)."""
        if self.rational is not None and self.rational == 0:
            return "0"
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
        return self.poly == other.poly and self.ball().overlaps(other.ball())

    def to_fraction(self) -> Fraction | None:
        return None if self.rational is None else Fraction(int(self.rational.p), int(self.rational.q))

    def __float__(self) -> float:
        return float(self.real_ball(64).mid())

    def __repr__(self) -> str:
        if self.rational is not None:
            return f"AlgebraicNumber({self.rational})"
        shown = self.digits(15) if self.is_real else "%s%+si" % self.complex_digits(8)
        return f"AlgebraicNumber(root of {self.poly} near {shown})"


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
    return select_root([f for f, _ in candidates], lambda prec: eval_q(h, base.ball(prec)))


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
