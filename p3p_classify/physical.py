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

from flint import fmpq

__all__ = ["realizability"]


def realizability(params) -> dict:
    p, q, r, a, b = (fmpq(v) for v in params)
    gram4 = 4 - p * p - q * q - r * r + p * q * r   # 4 * det(Gram of the unit rays)
    i0 = p * p + q * q + r * r - p * q * r - 1
    # triangle inequalities for sides sqrt(a), sqrt(b), 1 (c' = 1): squared form, exact
    # (s1+s2+s3)(-s1+s2+s3)(s1-s2+s3)(s1+s2-s3) = 2(ab + a + b) - a^2 - b^2 - 1 > 0
    heron = 2 * (a * b + a + b) - a * a - b * b - 1
    cos_ok = all(-2 < v < 2 for v in (p, q, r))
    rep = {
        "angles_in_open_interval": cos_ok,              # |p|, |q|, |r| < 2
        "gram_determinant_nonnegative": gram4 >= 0,     # rays span at most R^3 (always true for a scene)
        "coplanar_rays": gram4 == 0,                    # camera in the plane of A, B, C
        "sides_positive": a > 0 and b > 0,
        "triangle_inequalities": a > 0 and b > 0 and heron > 0,
        "angle_conditions": cos_ok and gram4 >= 0,
        "seed_I0_nonzero": i0 != 0,                      # the seed's (misnamed) condition
    }
    rep["realizable"] = rep["angles_in_open_interval"] and rep["gram_determinant_nonnegative"] \
        and rep["triangle_inequalities"]
    rep["failed"] = [k for k in ("angles_in_open_interval", "gram_determinant_nonnegative", "sides_positive",
                                 "triangle_inequalities", "seed_I0_nonzero") if not rep[k]]
    return rep
