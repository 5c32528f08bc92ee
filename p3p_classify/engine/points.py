"""Solution points of ES at one parameter point, and exact tests on them.

A :class:`Point` is (x, y) with x an :class:`AlgebraicNumber` (root of the
irreducible ``phi``) and y given either as ``h(x)`` with ``h`` in Q[x] (``y_of_x``) or
as a root of the quadratic ``c2 y^2 + c1 y + c0`` over Q(x) (``quadratic``), with its
own isolating ball.  Polynomials in x, y are passed as lists of coefficients in
Q[x] of y^0, y^1, ... (``in_y`` form).
"""
from __future__ import annotations

from flint import acb, arb, fmpq, fmpq_poly

from p3p_classify.exact.algebraic import AlgebraicNumber, eval_q, image, primitive, roots_of_irreducible
from p3p_classify.exact.decimal import digits_of_balls, rational_digits
from p3p_classify.exact.precision import BASE_PREC, next_precision, precision
from p3p_classify.exact.bivariate import evaluate_in_y, inverse_mod
from p3p_classify.table.polynomials import XY

__all__ = ["Point", "CertifiedPoint", "QuadraticPoint", "Curve", "exact_form", "horner"]


def horner(coeffs, x):
    """sum coeffs[i] x^i (constant first) for any x that supports + and * (fmpq, arb, ...).

    A single coefficient is returned as it is.
    """
    terms = reversed(coeffs)
    acc = next(terms)
    for c in terms:
        acc = acc * x + c
    return acc


def exact_form(num) -> dict:
    """An algebraic number as JSON text: ``{"polynomial": [...], "interval": [lo, hi]}``.

    ``polynomial``: its minimal polynomial's integer coefficients, constant first, as strings;
    ``interval``: rationals (strings) isolating this root from the other real roots.
    """
    lo, hi = num.isolating_interval()
    return {"polynomial": [str(c) for c in num.poly.coeffs()], "interval": [str(lo), str(hi)]}


class Curve(str):
    """A curve of solutions: an irreducible common factor of p1 and p2 (always a line).

    The object is its equation's text (as flint prints it, "x - y - 1"), so it prints and
    compares as that text; ``polynomial`` is the fmpq_mpoly in x, y and ``physical`` says,
    decided exactly, whether the curve has a point with x > 0, y > 0, v > 0
    (:func:`p3p_classify.engine.physical.curve_is_physical`).
    """

    def __new__(cls, polynomial, physical: bool):
        obj = super().__new__(cls, str(polynomial))
        obj.polynomial, obj.physical = polynomial, bool(physical)
        return obj

    @property
    def equation(self) -> str:
        """The equation's text (the curve is the zero set of this polynomial in x, y)."""
        return str.__str__(self)

    def to_dict(self) -> dict:
        """``{"equation": text, "physical": bool}`` (the batch format's entry of ``curves``)."""
        return {"equation": self.equation, "physical": self.physical}

    def __repr__(self) -> str:
        return f"Curve({self.equation!r}, physical={self.physical})"

    def __reduce__(self):
        # flint's mpoly objects do not pickle; worker processes and dask send curves as
        # the polynomial's exact terms (fmpq coefficients pickle) and rebuild them over XY
        terms = {m: (int(c.p), int(c.q)) for m, c in self.polynomial.to_dict().items()}
        return _curve_from_terms, (terms, self.physical)


def _curve_from_terms(terms: dict, physical: bool) -> Curve:
    """The :class:`Curve` with these terms ``{(i, j): (numerator, denominator)}`` (unpickling)."""
    return Curve(XY.from_dict({m: fmpq(n, d) for m, (n, d) in terms.items()}), physical)


class Point:
    """An exact solution (x, y) of ES."""

    __slots__ = ("x", "_phi", "_y_of_x", "quadratic", "_y", "multiplicity", "sets")

    #: the physical verdict when known without a test (a certified point's, see :class:`CertifiedPoint`); None here
    physical = None

    def __init__(self, x: AlgebraicNumber, phi: fmpq_poly, y_of_x=None, quadratic=None, y=None, sets=()):
        self.x, self._phi = x, phi
        self._y_of_x = y_of_x         # h with y = h(x), reduced mod phi
        self.quadratic = quadratic    # (c2, c1, c0) mod phi, y a root of c2 y^2 + c1 y + c0
        self._y = y                   # AlgebraicNumber for y (computed lazily from y_of_x)
        self.multiplicity = None
        self.sets = list(sets)

    @property
    def phi(self) -> fmpq_poly:
        """The minimal polynomial of x (over Q)."""
        return self._phi

    @property
    def y_of_x(self):
        """h in Q[x] reduced mod phi with y = h(x), or None when y is a root of ``quadratic``."""
        return self._y_of_x

    # -- values -------------------------------------------------------------------------
    @property
    def y(self) -> AlgebraicNumber:
        """y as an exact algebraic number (from ``y_of_x`` when y lies in Q(x))."""
        if self._y is None:
            self._y = image(self.y_of_x, self.x)
        return self._y

    @property
    def is_real(self) -> bool:
        """Whether both coordinates are real (decided exactly)."""
        if not self.x.is_real:
            return False
        return True if self.y_of_x is not None else self.y.is_real

    def balls(self, prec: int = BASE_PREC):
        """Complex balls (x, y) at about ``prec`` bits."""
        xb = self.x.ball(prec)
        if self.y_of_x is not None:
            with precision(prec):
                return xb, eval_q(self.y_of_x, xb)
        return xb, self.y.ball(prec)

    def y_ball(self, prec: int = BASE_PREC) -> acb:
        """A ball around y at about ``prec`` bits (rigorous)."""
        return self.balls(prec)[1]

    # -- exact tests -------------------------------------------------------------------
    def _reduce(self, E: list[fmpq_poly]) -> list[fmpq_poly]:
        """E reduced modulo the point's triangular description: [e0] (y in Q(x)) or [e0, e1]."""
        phi = self.phi
        if self.y_of_x is not None:
            total = fmpq_poly([0])
            for coeff in reversed(E):
                total = (total * self.y_of_x + coeff) % phi
            return [total]
        c2, c1, c0 = self.quadratic
        inv = inverse_mod(c2, phi)
        m1, m0 = (-c1 * inv) % phi, (-c0 * inv) % phi   # y^2 = m1 y + m0
        e1, e0 = fmpq_poly([0]), fmpq_poly([0])
        for coeff in reversed(E):  # multiply (e1 y + e0) by y, reduce, add coeff
            e1, e0 = (e1 * m1 + e0) % phi, (e1 * m0 + coeff) % phi
        return [e0, e1]

    def vanishes(self, E: list[fmpq_poly]) -> bool:
        """Exactly: does E vanish here?  A ball that excludes 0 answers at once; else the exact test."""
        xb, yb = self.balls(BASE_PREC)
        with precision(BASE_PREC):
            if not evaluate_in_y(E, xb, yb).contains(0):
                return False
        return self.is_zero(E)

    def is_zero(self, E: list[fmpq_poly]) -> bool:
        """Exactly: does the polynomial E vanish at this point?"""
        red = self._reduce(E)
        if len(red) == 1 or red[1] == 0:
            return red[0] == 0
        e0, e1 = red
        phi = self.phi
        ystar = (-e0 * inverse_mod(e1, phi)) % phi     # E = 0 forces y = ystar(x)
        c2, c1, c0 = self.quadratic
        if (c2 * ystar * ystar + c1 * ystar + c0) % phi != 0:
            return False
        # ystar(x) is one of the two distinct roots of the quadratic: is it ours?
        prec = BASE_PREC
        while True:
            xb, yb = self.balls(prec)
            with precision(prec):
                sb = eval_q(ystar, xb)
                other = -eval_q(c1, xb) / eval_q(c2, xb) - yb
            mine, theirs = sb.overlaps(yb), sb.overlaps(other)
            if mine != theirs:
                return mine
            prec = next_precision(prec, "telling the two roots of a quadratic y apart")

    def sign(self, E: list[fmpq_poly]) -> int:
        """Exact sign of a real polynomial E at a real point: ball first, exact zero test if needed."""
        prec = BASE_PREC
        checked_zero = False
        while True:
            xb, yb = self.balls(prec)
            with precision(prec):
                v = evaluate_in_y(E, xb, yb).real
            if v > 0:
                return 1
            if v < 0:
                return -1
            if not checked_zero:
                if self.is_zero(E):
                    return 0
                checked_zero = True
            prec = next_precision(prec, "the sign of a polynomial at a solution")

    def same_as(self, other: "Point") -> bool:
        """Exactly: is ``other`` the same solution?"""
        if not self.x.equals(other.x):
            return False
        if self.y_of_x is not None and other.y_of_x is not None:
            return (self.y_of_x - other.y_of_x) % self.phi == 0
        return self.y.equals(other.y)

    def digits(self, n: int = 30) -> tuple[str, str]:
        """(x, y) as decimal strings with ``n`` correct significant digits (exact when rational)."""
        return self.x.digits(n), self.y.digits(n) if self.y_of_x is None else _lin_digits(self, n)

    def __repr__(self) -> str:
        if self.is_real:
            xs, ys = self.digits(12)
            return f"Point(x={xs}, y={ys}, multiplicity={self.multiplicity})"
        return f"Point(complex, x={self.x!r})"


class QuadraticPoint(Point):
    """A real solution with x rational and y a real root of the irreducible quadratic ``psi`` over Q
    (psi = e2 y^2 + e1 y + e0, e2 > 0, discriminant delta = e1^2 - 4 e2 e0 > 0): the larger root when ``upper``.

    y's balls come from the closed form (-e1 +- sqrt(delta)) / (2 e2), rigorous enclosures at any precision;
    the algebraic number y (a root isolation of psi) is made only when asked for (:attr:`y`: exact forms,
    comparisons with other points), so the physical test, the multiplicities and the decimals need no isolation.
    """

    __slots__ = ("_psi", "_upper")

    def __init__(self, x: AlgebraicNumber, phi: fmpq_poly, quadratic, psi, upper: bool, sets=()):
        super().__init__(x, phi, quadratic=quadratic, sets=sets)
        self._psi, self._upper = psi, upper

    @property
    def y(self) -> AlgebraicNumber:
        """y as an exact algebraic number (psi's roots isolated on first use; real, ascending)."""
        if self._y is None:
            low, high = roots_of_irreducible(self._psi)
            self._y = high if self._upper else low
        return self._y

    @property
    def is_real(self) -> bool:
        """Always True: x is rational and psi's discriminant is positive."""
        return True

    def y_ball(self, prec: int = BASE_PREC) -> acb:
        """y's ball from the closed form (the root of larger size first, the other as e0 / (e2 times it): no
        cancellation), or from y once that is made."""
        if self._y is not None:
            return self._y.ball(prec)
        e0, e1, e2 = (int(c) for c in self._psi.coeffs())
        with precision(prec):
            s = arb(e1 * e1 - 4 * e2 * e0).sqrt()
            big = -(e1 + s) if e1 >= 0 else s - e1          # -e1 -+ sqrt(delta), the one of larger size
            larger = big / (2 * e2)
            y = (2 * e0) / big if self._upper == (e1 >= 0) else larger
            return acb(y)

    def balls(self, prec: int = BASE_PREC):
        """Balls (x, y) at about ``prec`` bits."""
        return self.x.ball(prec), self.y_ball(prec)

    def same_as(self, other: "Point") -> bool:
        """Exactly: is ``other`` the same solution?  (Two such points above one x: the same root of one psi.)"""
        if isinstance(other, QuadraticPoint) and self._y is None and other._y is None and self._psi == other._psi:
            return self.x.equals(other.x) and self._upper == other._upper
        return super().same_as(other)

    def digits(self, n: int = 30) -> tuple[str, str]:
        """(x, y) as decimal strings with ``n`` correct significant digits (y irrational: psi is irreducible)."""
        if self._y is not None:
            return super().digits(n)
        return self.x.digits(n), digits_of_balls(lambda prec: self.y_ball(prec).real, n,
                                                 what=f"{n} digits of a solution's y")


def _lin_digits(point: Point, n: int) -> str:
    """Digits of y = h(x) straight from x's ball (no minimal polynomial needed)."""
    if point.x.rational is not None:
        return rational_digits(point.y_of_x(point.x.rational), n)
    h = point.y_of_x
    if h.degree() <= 0:                     # y rational although x is not
        return rational_digits(h[0] if h.degree() == 0 else 0, n)
    # y = 0 is decided exactly first (a ball of 0 never gets tight): h reduced mod phi, nonzero, is not a
    # multiple of x's minimal polynomial, so h(x) != 0 at once; else the exact test
    if h.degree() >= point.phi.degree() and point.is_zero([fmpq_poly([0]), fmpq_poly([1])]):
        return "0"
    return digits_of_balls(lambda prec: point.balls(prec)[1].real, n, what=f"{n} digits of a solution's y")


class CertifiedPoint(Point):
    """A real solution of the main branch found by the certified fast path (:mod:`p3p_classify.engine.fast_path`).

    x is a :class:`~p3p_classify.exact.quartic.CertifiedRoot` of the main quartic and
    y = -h0(x) / h1(x) exactly, from a y-equation ``h1(x) y + h0(x)`` of the table (``h0``,
    ``h1``: rational coefficients, constant first; h1(x) != 0 is certified by the fast path).
    Balls of y come from balls of x.  The exact forms (minimal polynomial phi of x, y = h(x)
    mod phi) are computed only when asked for.  ``physical`` is decided by the fast path from
    certified balls (:func:`p3p_classify.engine.physical.ball_physical`).
    """

    __slots__ = ("_h0", "_h1", "_yball", "_ykind", "physical", "siblings")

    def __init__(self, x, h0, h1, yball, prec: int, sets=("TS1",)):
        self.x, self._phi, self._y_of_x, self.quadratic, self._y = x, None, None, None, None
        self.sets = list(sets)
        self._h0, self._h1 = h0, h1
        self._yball = (prec, yball)
        self._ykind = None       # None: unknown, else ("rational", fmpq) or ("irrational",)
        self.multiplicity = 1
        self.physical = None
        self.siblings = None     # every real solution of the instance (set by the solver)

    def _eval_y(self, xb):
        return -horner(self._h0, xb) / horner(self._h1, xb)

    # -- exact forms, lazily --------------------------------------------------------------
    @property
    def phi(self) -> fmpq_poly:
        """The minimal polynomial of x (factorised from the quartic on first use)."""
        if self._phi is None:
            self._phi = fmpq_poly(self.x.poly)
        return self._phi

    @property
    def y_of_x(self):
        """h in Q[x] reduced mod phi with y = h(x) (computed on first use)."""
        if self._y_of_x is None:
            phi = self.phi
            num = -fmpq_poly(list(self._h0)) % phi
            self._y_of_x = (num * inverse_mod(fmpq_poly(list(self._h1)) % phi, phi)) % phi
        return self._y_of_x

    @property
    def y(self) -> AlgebraicNumber:
        """y as an exact algebraic number (a rational one without any factorisation)."""
        if self._y is None:
            rat = self.y_rational()
            if rat is not None:
                self._y = AlgebraicNumber(primitive(fmpq_poly([-rat, 1])), acb(rat), BASE_PREC)
            else:
                self._y = image(self.y_of_x, self.x)
        return self._y

    def y_rational(self):
        """y as an fmpq when rational, else None -- decided exactly.

        x rational: y = -Q(x)/(b (r x - p)) in Q.  x irrational: if y were a rational y*, then
        p1(., y*), p2(., y*) in Q[x] vanish at x, hence at its real conjugate x' != x (x has
        degree 2 then), so (x', y*) would be another real solution with the same y.  So y is
        irrational once its ball is disjoint from the y-balls of all other real solutions;
        otherwise the exact forms decide.
        """
        if self._ykind is None:
            xr = self.x.rational
            if xr is not None:
                self._ykind = ("rational", -horner(self._h0, xr) / horner(self._h1, xr))
            else:
                self._ykind = ("irrational",) if self._y_apart() else None
                if self._ykind is None:
                    h = self.y_of_x
                    self._ykind = ("rational", h[0]) if h.degree() <= 0 else ("irrational",)
        return self._ykind[1] if self._ykind[0] == "rational" else None

    def _y_apart(self) -> bool:
        """Is the y-ball disjoint from the y-balls of all other real solutions (see :meth:`y_rational`)?"""
        others = self.siblings
        if others is None:
            return False
        yb = self._yball[1]
        for o in others:
            if o is not self and yb.overlaps(o._yball[1]):
                return False
        return True

    # -- values -------------------------------------------------------------------------
    @property
    def is_real(self) -> bool:
        """Always True: the fast path certifies real roots only."""
        return True

    def balls(self, prec: int = BASE_PREC):
        """Balls (x, y) at ``prec`` bits or better, y refined from x when needed."""
        have, yb = self._yball
        if prec <= have:
            return self.x.ball(have), yb
        xb = self.x.ball(prec)
        with precision(prec + 16):
            yb = acb(self._eval_y(xb.real))
        self._yball = (prec, yb)
        return xb, yb

    def same_as(self, other: "Point") -> bool:
        """Exactly: is ``other`` the same solution?"""
        return self is other or super().same_as(other)

    def digits(self, n: int = 30) -> tuple[str, str]:
        """(x, y) as decimal strings with ``n`` correct significant digits (exact when rational)."""
        xs = self.x.digits(n)
        yr = self.y_rational()
        if yr is not None:
            return xs, rational_digits(yr, n)
        prec, yb = self._yball          # (the fast path's ball, printed at once when accurate enough)
        return xs, digits_of_balls(self._y_real_ball, n, start=prec, what=f"{n} digits of a solution", first=yb.real)

    def _y_real_ball(self, prec: int):
        return self.balls(prec)[1].real
