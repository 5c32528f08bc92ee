"""Exact rational parameter points on each stratum of the table (for tests and the generator).

Each sampler takes a ``random.Random`` and returns (p, q, r, a, b) as fmpq, built on
its stratum from a rational parametrisation, never by rounding.

>>> import random
>>> from p3p_classify.engine.classify import classify_point
>>> classify_point(SAMPLERS["K=0"](random.Random(1))).values["K"]
0
"""
from __future__ import annotations

import random as _random

from flint import fmpq

from p3p_classify.table.formulas import sides_through, v_value

__all__ = ["SAMPLERS", "small_rational", "cos_pair", "through_point", "double_point"]


def small_rational(rng: _random.Random, lo: int = -9, hi: int = 9, den: int = 9) -> fmpq:
    return fmpq(rng.randint(lo * den, hi * den), rng.randint(1, den))


def cos_pair(rng: _random.Random):
    """(2 cos t, 2 sin t) rational, from a rational point on the unit circle."""
    s = small_rational(rng, -3, 3, 7)
    return 2 * (1 - s * s) / (1 + s * s), 4 * s / (1 + s * s)


def _generic(rng):
    return tuple(small_rational(rng) for _ in range(5))


def _a0(rng):
    # (a + b - 1)^2 = a b r^2 with a = m^2 b, a + b - 1 = m r b
    while True:
        m, r, p, q = (small_rational(rng, -3, 3, 5) for _ in range(4))
        d = m * m + 1 - m * r
        if d != 0:
            b = 1 / d
            return p, q, r, m * m * b, b


def _k0(rng):
    while True:
        p, q, r, b = (small_rational(rng, -3, 3, 5) for _ in range(4))
        e = p * p - p * q * r + r * r
        if e != 0:
            return p, q, r, (e - b * (p * p - r * r)) / e, b


def _k0_a0(rng):
    while True:
        p, q, r = (small_rational(rng, -3, 3, 5) for _ in range(3))
        c = p**4 - p**3 * q * r + p**2 * q**2 + p * q * r**3 - 4 * p * q * r - r**4 + 4 * r**2
        if c != 0:
            e = p * p - p * q * r + r * r
            return p, q, r, (p * q - 2 * r) ** 2 / c, e * e / c


def _m(rng, i6=False):
    while True:
        p, q, r = (small_rational(rng, -3, 3, 5) for _ in range(3))
        if i6:
            if p * p + q * q == 0:
                continue
            r = 4 * p * q / (p * p + q * q)
        d = (r * r - 4) * (p * p - p * q * r + q * q)
        if d != 0:
            return p, q, r, -(p * r - 2 * q) ** 2 / d, -(q * r - 2 * p) ** 2 / d


def _coplanar(rng):
    (cb, sb), (cg, sg) = cos_pair(rng), cos_pair(rng)
    q, r = cb, cg
    p = (cb * cg - sb * sg) / 2          # 2 cos(beta + gamma)
    return p, q, r, small_rational(rng, 0, 4), small_rational(rng, 0, 4)


def _coplanar_k0(rng):
    p, q, r, _, b = _coplanar(rng)
    e = p * p - p * q * r + r * r
    if e == 0:
        return _coplanar_k0(rng)
    return p, q, r, (e - b * (p * p - r * r)) / e, b


def _with(overrides):
    def sample(rng):
        pt = list(_generic(rng))
        for idx, fn in overrides.items():
            pt[idx] = fn(rng, pt)
        return tuple(pt)
    return sample


def through_point(rng: _random.Random, x=None, y=None):
    """((p, q, r, a, b), (x, y)): random p, q, r and a rational point (x, y) on ES.

    p1 and p2 are linear in a and b: with v = x^2 + y^2 - r x y,
    a = (y^2 - p y + 1) / v and b = (x^2 - q x + 1) / v.
    """
    while True:
        x0 = x if x is not None else small_rational(rng, -6, 6, 7)
        y0 = y if y is not None else small_rational(rng, -6, 6, 7)
        p, q, r = (small_rational(rng, -3, 3, 7) for _ in range(3))
        if v_value(x0, y0, r) != 0:
            return (p, q, r, *sides_through(x0, y0, p, q, r)), (x0, y0)


def _jacobian_scaled(x, y, p, q, r):
    """v^2 det J(p1, p2) at (x, y), with a, b eliminated as in :func:`through_point` (bilinear in p, q)."""
    v = v_value(x, y, r)
    A, B = y * y - p * y + 1, x * x - q * x + 1            # a = A / v, b = B / v
    return (A * B * (r * y - 2 * x) * (r * x - 2 * y)
            - (2 * (v - A) * y - p * v + A * r * x) * (2 * (v - B) * x - q * v + B * r * y))


def double_point(rng: _random.Random, positive: bool = True):
    """((p, q, r, a, b), (x, y)): (x, y) is a solution of ES where det J = 0 (a double solution).

    For real scenes this is the camera on the danger cylinder.  Given x, y, r and p, the
    condition v^2 det J = alpha p q + beta p + gamma q + delta = 0 is linear in q.
    """
    lo = 0 if positive else -4
    while True:
        x, y = small_rational(rng, lo, 4, 6), small_rational(rng, lo, 4, 6)
        r, p = small_rational(rng, -2, 2, 7), small_rational(rng, -3, 3, 7)
        if x == 0 or y == 0 or v_value(x, y, r) == 0:
            continue
        def f(pp, qq, x=x, y=y, r=r):
            return _jacobian_scaled(x, y, pp, qq, r)
        delta = f(0, 0)
        beta, gamma = f(1, 0) - delta, f(0, 1) - delta
        alpha = f(1, 1) - beta - gamma - delta
        if alpha * p + gamma == 0:
            continue
        q = -(beta * p + delta) / (alpha * p + gamma)
        return (p, q, r, *sides_through(x, y, p, q, r)), (x, y)


SAMPLERS = {
    "generic": _generic,
    "a0=0": _a0,
    "K=0": _k0,
    "K=0,a0=0": _k0_a0,
    "M (TS3)": _m,
    "M,I6=0 (TS6)": lambda rng: _m(rng, i6=True),
    "Z: a=0,b=1": _with({3: lambda g, pt: fmpq(0), 4: lambda g, pt: fmpq(1)}),
    "r=0,a+b=1": _with({2: lambda g, pt: fmpq(0), 3: lambda g, pt: 1 - pt[4]}),
    "r=0,a+b=1,I8=0": _with({2: lambda g, pt: fmpq(0), 4: lambda g, pt: pt[0] ** 2 / (pt[0] ** 2 + pt[1] ** 2 or 1),
                             3: lambda g, pt: 1 - pt[0] ** 2 / (pt[0] ** 2 + pt[1] ** 2 or 1)}),
    "p=r=0": _with({0: lambda g, pt: fmpq(0), 2: lambda g, pt: fmpq(0)}),
    "p=r=0,a+b=1": _with({0: lambda g, pt: fmpq(0), 2: lambda g, pt: fmpq(0), 3: lambda g, pt: 1 - pt[4]}),
    "b=0": _with({4: lambda g, pt: fmpq(0)}),
    "b=0,a=1": _with({4: lambda g, pt: fmpq(0), 3: lambda g, pt: fmpq(1)}),
    "b=0,a=1,q=2,p=r": _with({4: lambda g, pt: fmpq(0), 3: lambda g, pt: fmpq(1), 1: lambda g, pt: fmpq(2),
                              0: lambda g, pt: pt[2]}),
    "b=0,a=1,q=-2,p=-r": _with({4: lambda g, pt: fmpq(0), 3: lambda g, pt: fmpq(1), 1: lambda g, pt: fmpq(-2),
                                0: lambda g, pt: -pt[2]}),
    "coplanar rays": _coplanar,
    "coplanar rays,K=0": _coplanar_k0,
    "seed I0=0": _with({2: lambda g, pt: fmpq(0), 1: lambda g, pt: fmpq(0),
                        0: lambda g, pt: fmpq(1)}),
    "small integers": lambda rng: tuple(fmpq(rng.randint(-2, 2)) for _ in range(5)),
    "through a rational point": lambda rng: through_point(rng)[0],
    "double solution (det J = 0)": lambda rng: double_point(rng, positive=rng.random() < 0.5)[0],
}
