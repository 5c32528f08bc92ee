"""Exact algebraic numbers: a defining polynomial over Q plus an isolating ball.

An :class:`AlgebraicNumber` is a root of an irreducible, primitive integer polynomial,
singled out by a complex ball (flint ``acb``) that contains that root and no other.  The ball
comes from the certified isolation of :mod:`p3p_classify.exact.isolation` and can be refined
to any precision (real roots by certified Newton steps).  Equality and order are decided
exactly (:func:`same_root`, :func:`compare_real`), never from overlapping balls; numbers
become text through :mod:`p3p_classify.exact.decimal`.

>>> from flint import fmpz_poly
>>> s = roots_of(fmpz_poly([-2, 0, 1]))[1]        # sqrt(2)
>>> s.digits(30)
'1.41421356237309504880168872421'
>>> s.sign(), s.is_real, s.degree
(1, True, 2)
>>> roots_of(fmpz_poly([-6, 1]))[0].rational
6
>>> compare_real(s, roots_of(fmpz_poly([-3, 0, 2]))[1])      # sqrt(2) > sqrt(3/2)
1
"""
from __future__ import annotations

from fractions import Fraction

from flint import acb, arb, fmpq, fmpq_poly, fmpz_poly

from p3p_classify.errors import InternalError
from p3p_classify.exact.decimal import ball_to_decimal, digits_of_balls, rational_digits
from p3p_classify.exact.isolation import isolate, refine_real_root
from p3p_classify.exact.precision import (BASE_PREC, check_precision, next_precision, precision,
                                          working_precision)

__all__ = ["AlgebraicNumber", "roots_of", "roots_of_irreducible", "primitive", "factor_over_q", "eval_q", "arb_interval",
           "same_root", "compare_real", "image", "select_root"]


def primitive(poly) -> fmpz_poly:
    """The primitive integer polynomial with positive leading coefficient proportional to ``poly``."""
    if isinstance(poly, fmpq_poly):
        poly = poly.numer()
    c = poly.content()
    if c != 1 and c != 0:
        poly = poly // c            # exact: c divides every coefficient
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


class AlgebraicNumber:
    """A root of the irreducible primitive polynomial ``poly``, isolated by ``ball`` (found at ``prec`` bits)."""

    __slots__ = ("_poly", "_ball", "_isolating", "_prec", "is_real", "_rational")

    def __init__(self, poly: fmpz_poly, ball: acb, prec: int, rational=None):
        self._poly = poly
        self._ball = ball                # the tightest enclosure so far (it isolates the root too)
        if rational is None:
            self.is_real = ball.imag.is_exact() and ball.imag == 0
            self._rational = fmpq(-poly[0], poly[1]) if poly.degree() == 1 else None
        else:                            # ``rational``: the root of the linear poly, at hand
            self.is_real, self._rational = True, rational
        self._isolating = ball.real if self.is_real else None   # the first isolating interval, kept wide
        self._prec = prec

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
        """The degree of the minimal polynomial (1 exactly for a rational number)."""
        return self.poly.degree()

    def current_ball(self) -> acb:
        """The tightest isolating ball computed so far (no refinement)."""
        return self._ball

    def ball(self, prec: int = BASE_PREC) -> acb:
        """An isolating enclosure with about ``prec`` bits of accuracy (refined as needed)."""
        if self.rational is not None:
            with precision(prec):
                return acb(self.rational)
        if prec > self._prec:
            check_precision(prec, "refining an algebraic number")
            self._ball, self._prec = self._refined(prec), prec
        return self._ball

    def _refined(self, prec: int) -> acb:
        """A ball at ``prec`` bits around this root, inside or certified against the current one."""
        if self.is_real:             # certified Newton steps inside the isolating interval
            got = refine_real_root(tuple(int(c) for c in reversed(self.poly.coeffs())), self._ball.real,
                                   self._isolating, prec)
            if got is not None:
                return acb(got)
        # Re-isolate: the one new ball meeting the current one holds this root.  Balls of other
        # roots may meet it too while they are wide; they shrink away as the precision grows.
        p = prec
        while True:
            candidates = [z for z in isolate(self.poly, p) if z.overlaps(self._ball)]
            if len(candidates) == 1:
                return candidates[0]
            if not candidates:
                raise InternalError(f"lost track of an isolated root of {self.poly} while refining")
            p = next_precision(p, "refining an isolated root")

    def real_ball(self, prec: int = BASE_PREC):
        """:meth:`ball` of a real number, as a real ball (ValueError if the number is not real)."""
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
            prec = next_precision(prec, "the sign of an algebraic number")

    def isolating_interval(self, prec: int = BASE_PREC) -> tuple[fmpq, fmpq]:
        """Rational (lo, hi) containing this real root and no other root of ``poly``."""
        if self.rational is not None:
            return self.rational, self.rational
        return arb_interval(self.real_ball(prec))

    def digits(self, n: int = 30) -> str:
        """Decimal string with ``n`` correct significant digits (a real number only).

        A rational value is rounded exactly (half-even) to ``n`` significant digits; an
        irrational one is the midpoint of a ball with ``accuracy_bits(n)`` of relative accuracy.
        """
        if self.rational is not None:
            return rational_digits(self.rational, n)
        if not self.is_real:
            raise ValueError("digits() of a non-real number; use complex_digits()")
        return digits_of_balls(self.real_ball, n, what=f"{n} digits of an algebraic number", first=self._ball.real)

    def complex_digits(self, n: int = 15) -> tuple[str, str]:
        """Real and imaginary parts as decimal strings, ``n`` digits (approximate: for display)."""
        z = self.ball(working_precision(n))
        return ball_to_decimal(z.real, n), ball_to_decimal(z.imag, n)

    def equals(self, other: "AlgebraicNumber") -> bool:
        """Exactly: is this the same number as ``other``?  (See :func:`same_root`.)"""
        return same_root(self, other)

    def to_fraction(self) -> Fraction | None:
        """The value as a :class:`fractions.Fraction` if rational, else None."""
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
        canon = isolate(u.poly, prec)
        ia = [j for j, w in enumerate(canon) if w.overlaps(A)]
        ib = [j for j, w in enumerate(canon) if w.overlaps(B)]
        if len(ia) == 1 and len(ib) == 1:
            return ia[0] == ib[0]
        prec = next_precision(prec, "deciding equality of two algebraic numbers")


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
        prec = next_precision(prec, "ordering two real algebraic numbers")


def roots_of(poly) -> list[AlgebraicNumber]:
    """All distinct complex roots of ``poly`` (any nonzero polynomial over Q), real ones first, ascending."""
    out = []
    for f, _ in factor_over_q(poly):
        out.extend(_isolated_roots(f))
    real = sorted((z for z in out if z.is_real), key=lambda z: z.real_ball().mid())
    return real + [z for z in out if not z.is_real]


def roots_of_irreducible(f: fmpz_poly, value=None) -> list[AlgebraicNumber]:
    """:func:`roots_of` for a factor from :func:`factor_over_q` (irreducible, primitive, positive
    leading coefficient), without factorising it again: real roots first, ascending (the order of
    :func:`~p3p_classify.exact.isolation.isolate`).  A rational root gets its exact value as its ball
    (``value``: that root of a linear f, when at hand)."""
    if f.degree() == 1:
        v = fmpq(-f[0], f[1]) if value is None else value
        return [AlgebraicNumber(f, acb(v), BASE_PREC, v)]
    return _isolated_roots(f)


def _isolated_roots(f: fmpz_poly) -> list[AlgebraicNumber]:
    return [AlgebraicNumber(f, z, BASE_PREC) for z in isolate(f, BASE_PREC)]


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
        return AlgebraicNumber(primitive(fmpq_poly([-v, 1])), acb(v), BASE_PREC, v)
    h = h % fmpq_poly(base.poly)
    if h.degree() <= 0:
        v = h[0] if h.degree() == 0 else fmpq(0)
        return AlgebraicNumber(primitive(fmpq_poly([-v, 1])), acb(v), BASE_PREC, v)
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
    """The unique root, among the roots of ``polys``, of a number whose balls ``enclosure(prec)`` shrink to it.

    ``polys`` are distinct irreducible polynomials (no common root), so refinement separates the
    candidates; a number that is a root of none of them is a failed self-check (InternalError).
    """
    prec = BASE_PREC
    while True:
        z = enclosure(prec)
        hits = [(f, w) for f in polys for w in isolate(f, prec) if w.overlaps(z)]
        if len(hits) == 1:
            f, w = hits[0]
            return AlgebraicNumber(f, w, prec)
        if not hits:
            raise InternalError("an enclosure meets no candidate root")
        prec = next_precision(prec, "separating candidate roots")
