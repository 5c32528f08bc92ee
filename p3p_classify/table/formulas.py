"""The scalar P3P formulas used outside the table, each written once.

With x = X/Z, y = Y/Z (X = |OA|, Y = |OB|, Z = |OC|) and c' = |AB|:

* ``v = x^2 + y^2 - r x y = c'^2 / Z^2`` (:func:`v_value`; :func:`v_in_y` is the same
  polynomial in the ``in_y`` form of :mod:`p3p_classify.exact.bivariate`);
* p1 and p2 are linear in a and b, so a point (x, y) with v != 0 solves ES exactly for
  ``a = (y^2 - p y + 1) / v`` and ``b = (x^2 - q x + 1) / v`` (:func:`sides_through`);
* from a scene: ``p, q, r = 2 cos`` of the angles BOC, AOC, AOB (:func:`cosine_parameters`)
  and ``a = |BC|^2 / |AB|^2``, ``b = |AC|^2 / |AB|^2`` (:func:`side_parameters`).

Every function works on any numbers that support ``+ - * /`` (fmpq, arb, flint
polynomials, Fractions, ...).

>>> from flint import fmpq
>>> v_value(fmpq(1), fmpq(2), fmpq(1, 2))
4
>>> sides_through(fmpq(1), fmpq(1), fmpq(1), fmpq(1), fmpq(1))
(1, 1)
"""
from __future__ import annotations

from flint import fmpq_poly

from p3p_classify.exact import linalg as la

__all__ = ["v_value", "v_in_y", "sides_through", "cosine_parameters", "side_parameters"]


def v_value(x, y, r):
    """v = x^2 + y^2 - r x y (= c'^2 / Z^2 at a solution; > 0 at a physical one)."""
    return x * x + y * y - r * x * y


def v_in_y(r) -> list:
    """v = x^2 + y^2 - r x y as coefficients in Q[x] of y^0, y^1, y^2 (the ``in_y`` form)."""
    return [fmpq_poly([0, 0, 1]), fmpq_poly([0, -r]), fmpq_poly([1])]


def sides_through(x, y, p, q, r) -> tuple:
    """(a, b) such that (x, y) solves ES at (p, q, r, a, b); needs v(x, y) != 0."""
    v = v_value(x, y, r)
    return (y * y - p * y + 1) / v, (x * x - q * x + 1) / v


def cosine_parameters(uA, uB, uC) -> tuple:
    """(p, q, r) = 2 (u_B . u_C, u_A . u_C, u_A . u_B) for unit bearings u_A, u_B, u_C."""
    return 2 * la.dot(uB, uC), 2 * la.dot(uA, uC), 2 * la.dot(uA, uB)


def side_parameters(A, B, C) -> tuple:
    """(a, b) = (|BC|^2, |AC|^2) / |AB|^2 for world points A, B, C."""
    c2 = la.norm2(la.sub(B, A))
    return la.norm2(la.sub(C, B)) / c2, la.norm2(la.sub(C, A)) / c2
