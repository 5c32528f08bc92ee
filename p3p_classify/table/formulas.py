"""The scalar P3P formulas used outside the table, each written once.

With x = X/Z, y = Y/Z (X = |OA|, Y = |OB|, Z = |OC|) and c' = |AB|:

* ``v = x^2 + y^2 - r x y = c'^2 / Z^2`` (:func:`v_value`; :func:`v_in_y` is the same
  polynomial in the ``in_y`` form of :mod:`p3p_classify.exact.bivariate`);
* p1 and p2 are linear in a and b, so a point (x, y) with v != 0 solves ES exactly for
  ``a = (y^2 - p y + 1) / v`` and ``b = (x^2 - q x + 1) / v`` (:func:`sides_through`);
* from a scene: ``p, q, r = 2 cos`` of the angles BOC, AOC, AOB (:func:`cosine_parameters`)
  and ``a = |BC|^2 / |AB|^2``, ``b = |AC|^2 / |AB|^2`` (:func:`side_parameters`);
* ES, v and G for a camera at O given by the squared distances d_A = |A - O|^2 (etc.) and the
  products g_AB = (A - O).(B - O) (etc.), free of square roots (:func:`camera_es`,
  :func:`camera_coplanarity`).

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

__all__ = ["v_value", "v_in_y", "sides_through", "cosine_parameters", "side_parameters", "camera_es",
           "camera_es_in_eta", "camera_coplanarity"]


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


def camera_es(a, b, dA, dB, dC, gAB, gBC, gAC, xi, eta) -> tuple:
    """(d_C p1, d_C p2, d_C v) for a camera at O, in the rescaled unknowns xi = x |OC|/|OA|, eta = y |OC|/|OB|.

    ``dA, dB, dC`` are the squared distances |A - O|^2, ..., ``gAB, gBC, gAC`` the products
    (A - O).(B - O), ...; then p = 2 gBC / (|OB||OC|) etc., and the square roots cancel.  The
    rescaling is positive, so x > 0, y > 0, v > 0 exactly when xi > 0, eta > 0 and d_C v > 0.
    """
    (a2, a1, a0), (b2, b1, b0) = camera_es_in_eta(a, b, dA, dB, dC, gAB, gBC, gAC, xi)
    return (a2 * eta ** 2 + a1 * eta + a0, b2 * eta ** 2 + b1 * eta + b0,
            dA * xi ** 2 + dB * eta ** 2 - 2 * gAB * xi * eta)


def camera_es_in_eta(a, b, dA, dB, dC, gAB, gBC, gAC, xi) -> tuple:
    """The two polynomials of :func:`camera_es` as quadratics in eta: their coefficients of
    (eta^2, eta, 1), each a polynomial in ``xi``."""
    return (((1 - a) * dB, 2 * a * gAB * xi - 2 * gBC, dC - a * dA * xi ** 2),
            (-b * dB, 2 * b * gAB * xi, (1 - b) * dA * xi ** 2 - 2 * gAC * xi + dC))


def camera_coplanarity(dA, dB, dC, gAB, gBC, gAC):
    """d_A d_B d_C G, with G = p^2 + q^2 + r^2 - p q r - 4 (zero when the rays are coplanar), as in :func:`camera_es`."""
    return 4 * gBC ** 2 * dA + 4 * gAC ** 2 * dB + 4 * gAB ** 2 * dC - 8 * gAB * gBC * gAC - 4 * dA * dB * dC
