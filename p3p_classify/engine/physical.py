"""Scene conditions: which realizability conditions hold for parameters (p, q, r, a, b).

Everything is decided exactly.  Angles: p = 2 cos(alpha) etc.  Sides: a = a'^2/c'^2,
b = b'^2/c'^2 (c' = 1).  The angle conditions (alpha + beta + gamma < 2 pi and the
pairwise triangle inequalities of the angles) hold for any three distinct rays and
are equivalent to the Gram determinant of the unit rays being positive; G = 0
(coplanar rays) is the boundary, where the camera lies in the plane of A, B, C.

>>> rep = realizability((1, 1, 1, 1, 1))
>>> rep["coplanar_rays"], rep["realizable"]
(False, True)
"""
from __future__ import annotations

from math import gcd as _gcd

from flint import fmpq

__all__ = ["realizability"]


_FAILED = ("angles_in_open_interval", "gram_determinant_nonnegative", "sides_positive",
           "triangle_inequalities", "seed_I0_nonzero")


def _scaled_integers(params):
    """(d, P, Q, R, A, B, G3, I03): d > 0 a common denominator, P = d p, ..., G3 = d^3 G, I03 = d^3 I0."""
    p, q, r, a, b = (fmpq(v) for v in params)
    d = 1
    for v in (p, q, r, a, b):
        den = int(v.q)
        d = d * den // _gcd(d, den)
    P, Q, R, A, B = (int(v * d) for v in (p, q, r, a, b))
    s = d * (P * P + Q * Q + R * R) - P * Q * R
    return d, P, Q, R, A, B, s - 4 * d ** 3, s - d ** 3


def realizability(params, values=None) -> dict:
    """Which scene conditions hold at ``params``, exactly.

    ``values`` may be the classifier's exact condition values (anything with ``den`` and
    ``integer(name)``, see :class:`p3p_classify.engine.classify.ConditionValues`): G and I0 are then
    reused instead of recomputed.  All tests run on integers scaled by powers of a common
    denominator d > 0, which keeps every sign.
    """
    if values is not None:
        d = values.den
        P, Q, R, A, B = (values.integer(n) for n in ("p", "q", "r", "a", "b"))
        G, I0 = values.integer("G"), values.integer("I0")
    else:
        d, P, Q, R, A, B, G, I0 = _scaled_integers(params)
    sides = A > 0 and B > 0
    cos_ok = -2 * d < P < 2 * d and -2 * d < Q < 2 * d and -2 * d < R < 2 * d     # |p|, |q|, |r| < 2
    gram_ok = G <= 0                                   # 4 det(Gram of the unit rays) = -G >= 0
    # triangle inequalities for sides sqrt(a), sqrt(b), 1 (c' = 1), squared (Heron):
    # 2(ab + a + b) - a^2 - b^2 - 1 > 0, here times d^2
    tri = sides and 2 * (A * B + (A + B) * d) - A * A - B * B - d * d > 0
    rep = {
        "angles_in_open_interval": cos_ok,
        "gram_determinant_nonnegative": gram_ok,     # always true for a scene
        "coplanar_rays": G == 0,                     # camera in the plane of A, B, C
        "sides_positive": sides,
        "triangle_inequalities": tri,
        "angle_conditions": cos_ok and gram_ok,
        "seed_I0_nonzero": I0 != 0,                  # the seed's (misnamed) condition
    }
    rep["realizable"] = cos_ok and gram_ok and tri
    rep["failed"] = [k for k in _FAILED if not rep[k]]
    return rep
