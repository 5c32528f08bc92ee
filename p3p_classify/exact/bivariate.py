"""Polynomials in (x, y) over Q as lists of coefficients in Q[x] of y^0, y^1, ... ("in_y" form).

>>> from flint import fmpq_mpoly_ctx
>>> R = fmpq_mpoly_ctx.get(("x", "y"), "lex")
>>> x, y = R.gens()
>>> in_y(x * y**2 + 3 * x - 1)
[3*x + (-1), 0, x]
"""
from __future__ import annotations

from flint import acb, fmpq, fmpq_poly

from p3p_classify.exact.algebraic import eval_q

__all__ = ["in_y", "evaluate_in_y", "inverse_mod"]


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
    """E(x, y) at balls ``xb``, ``yb`` (Horner in y; run at the caller's working precision)."""
    total = acb(0)
    for coeff in reversed(E):
        total = total * yb + eval_q(coeff, xb)
    return total


def inverse_mod(c: fmpq_poly, phi: fmpq_poly) -> fmpq_poly:
    """The inverse of c modulo phi (in Q[x]/phi); ZeroDivisionError if c and phi share a factor."""
    g, s, _ = c.xgcd(phi)
    if g.degree() != 0:
        raise ZeroDivisionError("not invertible modulo phi")
    return s / g[0]
