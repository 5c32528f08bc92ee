"""Solution points of ES at one parameter point, and exact tests on them.

A :class:`Point` is (x, y) with x an :class:`AlgebraicNumber` (root of the
irreducible ``phi``) and y given either as ``h(x)`` with ``h`` in Q[x] (``y_of_x``) or
as a root of the quadratic ``c2 y^2 + c1 y + c0`` over Q(x) (``quadratic``), with its
own isolating ball.  Polynomials in x, y are passed as lists of coefficients in
Q[x] of y^0, y^1, ... (``in_y`` form).
"""
from __future__ import annotations

from flint import acb, fmpq, fmpq_poly

from .algebraic import BASE_PREC, AlgebraicNumber, eval_q, image, precision

__all__ = ["Point", "in_y", "evaluate_in_y", "inverse_mod"]


def in_y(mpoly) -> list[fmpq_poly]:
    """An fmpq_mpoly in (x, y) as its coefficients in Q[x] of y^0, y^1, ..."""
    rows: dict[int, dict[int, fmpq]] = {}
    for (i, j), c in mpoly.to_dict().items():
        rows.setdefault(j, {})[i] = c
    top = max(rows, default=0)
    out = []
    for j in range(top + 1):
        d = rows.get(j, {})
        dense = [fmpq(0)] * (max(d, default=-1) + 1)
        for i, c in d.items():
            dense[i] = c
        out.append(fmpq_poly(dense))
    return out


def evaluate_in_y(E: list[fmpq_poly], xb, yb):
    total = acb(0)
    for coeff in reversed(E):
        total = total * yb + eval_q(coeff, xb)
    return total


def inverse_mod(c: fmpq_poly, phi: fmpq_poly) -> fmpq_poly:
    g, s, _ = c.xgcd(phi)
    if g.degree() != 0:
        raise ZeroDivisionError("not invertible modulo phi")
    return s / g[0]


class Point:
    """An exact solution (x, y) of ES."""

    __slots__ = ("x", "phi", "y_of_x", "quadratic", "_y", "multiplicity", "sets")

    def __init__(self, x: AlgebraicNumber, phi: fmpq_poly, y_of_x=None, quadratic=None, y=None, sets=()):
        self.x, self.phi = x, phi
        self.y_of_x = y_of_x          # h with y = h(x), reduced mod phi
        self.quadratic = quadratic    # (c2, c1, c0) mod phi, y a root of c2 y^2 + c1 y + c0
        self._y = y                   # AlgebraicNumber for y (computed lazily from y_of_x)
        self.multiplicity = None
        self.sets = list(sets)

    # -- values -------------------------------------------------------------------------
    @property
    def y(self) -> AlgebraicNumber:
        if self._y is None:
            self._y = image(self.y_of_x, self.x)
        return self._y

    @property
    def is_real(self) -> bool:
        if not self.x.is_real:
            return False
        return True if self.y_of_x is not None else self.y.is_real

    def balls(self, prec: int = BASE_PREC):
        xb = self.x.ball(prec)
        if self.y_of_x is not None:
            with precision(prec):
                return xb, eval_q(self.y_of_x, xb)
        return xb, self.y.ball(prec)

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
            prec *= 2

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
            prec *= 2

    def same_as(self, other: "Point") -> bool:
        if not self.x.equals(other.x):
            return False
        if self.y_of_x is not None and other.y_of_x is not None:
            return (self.y_of_x - other.y_of_x) % self.phi == 0
        return self.y.equals(other.y)

    def digits(self, n: int = 30) -> tuple[str, str]:
        return self.x.digits(n), self.y.digits(n) if self.y_of_x is None else _lin_digits(self, n)

    def __repr__(self) -> str:
        if self.is_real:
            xs, ys = self.digits(12)
            return f"Point(x={xs}, y={ys}, multiplicity={self.multiplicity})"
        return f"Point(complex, x={self.x!r})"


def _lin_digits(point: Point, n: int) -> str:
    """Digits of y = h(x) straight from x's ball (no minimal polynomial needed)."""
    from .algebraic import ball_to_decimal
    if point.x.rational is not None:
        v = point.y_of_x(point.x.rational)
        if v == 0:
            return "0"
    prec = int(n * 3.33) + 40
    while True:
        _, yb = point.balls(prec)
        yr = yb.real
        if yr.is_exact() and yr == 0:
            return point.y.digits(n)
        if yr.rel_accuracy_bits() > n * 3.33 + 8:
            return ball_to_decimal(yr, n)
        prec *= 2
        if prec > 1 << 14:   # y = 0 exactly with x irrational: defer to the exact number
            return point.y.digits(n)
