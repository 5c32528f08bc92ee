"""Exact rational parameter points on each stratum of the table (for tests, errata and searches).

Two parts, one piece of logic each:

* :data:`PARAMETRISATIONS`: for each stratum a rational map from free coordinates onto it
  (``None`` where the map is undefined), e.g. ``"a0=0"`` takes (p, q, r, m) to the point with
  a = m^2 b and a + b - 1 = m r b.  Nothing is rounded: every point is exactly on its stratum.
* :data:`SAMPLERS`: for each stratum a function of a ``random.Random`` returning (p, q, r, a, b)
  as fmpq, drawing small rationals for the free coordinates of its parametrisation.

The physical-maximum search (:mod:`p3p_classify.research.search`) draws the free coordinates
from its own distributions (angles in (-2, 2), positive ratios) and maps them with the same
:data:`PARAMETRISATIONS`.

>>> import random
>>> from p3p_classify.engine.classify import classify_point
>>> classify_point(SAMPLERS["K=0"](random.Random(1))).values["K"]
0
>>> PARAMETRISATIONS["p=q=0,a0=0 (TS12)"](fmpq(-1), fmpq(-1))
(0, 0, -1, 1, 1)
"""
from __future__ import annotations

import random as _random

from flint import fmpq

from p3p_classify.table.formulas import sides_through, v_value

__all__ = ["SAMPLERS", "PARAMETRISATIONS", "small_rational", "cos_pair", "coplanar_angles", "on_a0", "on_k0",
           "on_k0_a0", "on_m", "on_r_vanishing", "through_point", "double_point"]

_ZERO, _ONE = fmpq(0), fmpq(1)


def small_rational(rng: _random.Random, lo: int = -9, hi: int = 9, den: int = 9) -> fmpq:
    """A rational in [lo, hi] with denominator at most ``den``."""
    return fmpq(rng.randint(lo * den, hi * den), rng.randint(1, den))


def _unit_circle(s):
    """(2 cos t, 2 sin t) for the rational point of the unit circle with stereographic parameter s."""
    return 2 * (1 - s * s) / (1 + s * s), 4 * s / (1 + s * s)


def cos_pair(rng: _random.Random):
    """(2 cos t, 2 sin t) rational, from a rational point on the unit circle."""
    return _unit_circle(small_rational(rng, -3, 3, 7))


def coplanar_angles(s1, s2):
    """(p, q, r) of three coplanar rays (G = 0): q = 2cos(beta), r = 2cos(gamma), p = 2cos(beta + gamma).

    beta and gamma are the angles with stereographic parameters s1, s2.
    """
    (cb, sb), (cg, sg) = _unit_circle(s1), _unit_circle(s2)
    return (cb * cg - sb * sg) / 2, cb, cg


# ---- rational parametrisations of the strata (None where the map is undefined) -----------------

def on_a0(p, q, r, m):
    """The point of a0 = (a + b - 1)^2 - a b r^2 = 0 with a = m^2 b and a + b - 1 = m r b."""
    d = m * m + 1 - m * r
    return None if d == 0 else (p, q, r, m * m / d, 1 / d)


def on_k0(p, q, r, b):
    """The point of K = 0 above (p, q, r, b) (K is linear in a with coefficient e = p^2 - pqr + r^2)."""
    e = p * p - p * q * r + r * r
    return None if e == 0 else (p, q, r, (e - b * (p * p - r * r)) / e, b)


def on_k0_a0(p, q, r):
    """The point of K = a0 = 0 above (p, q, r) (the stratum of the seed's TS10)."""
    c = p**4 - p**3 * q * r + p**2 * q**2 + p * q * r**3 - 4 * p * q * r - r**4 + 4 * r**2
    e = p * p - p * q * r + r * r
    return None if c == 0 else (p, q, r, (p * q - 2 * r) ** 2 / c, e * e / c)


def on_m(p, q, r):
    """The point of M (TS3a = TS3b = 0: D a + (p r - 2q)^2 = D b + (q r - 2p)^2 = 0) above (p, q, r)."""
    d = (r * r - 4) * (p * p - p * q * r + q * q)
    return None if d == 0 else (p, q, r, -(p * r - 2 * q) ** 2 / d, -(q * r - 2 * p) ** 2 / d)


def _on_m_i6(p, q):
    s = p * p + q * q
    return None if s == 0 else on_m(p, q, 4 * p * q / s)        # I6 = (p^2 + q^2) r - 4 p q = 0


def _on_r0_ab1_i8(p, q):
    s = p * p + q * q
    return None if s == 0 else (p, q, _ZERO, q * q / s, p * p / s)   # I8 = (p^2 + q^2) b - p^2 = 0


def _on_coplanar_k0(s1, s2, b):
    return on_k0(*coplanar_angles(s1, s2), b)


def on_r_vanishing(s1, s2):
    """The point of TS15's stratum (R = 0 identically: a0 = .. = a4 = 0) above coplanar rays (G = 0).

    (p, q, r) from :func:`coplanar_angles`; then b (4 - r^2) = 4 - q^2 and a (4 - r^2) = q^2 + r^2 - p q r.
    """
    p, q, r = coplanar_angles(s1, s2)
    d = 4 - r * r
    return None if d == 0 else (p, q, r, (q * q + r * r - p * q * r) / d, (4 - q * q) / d)


#: stratum name -> map from its free coordinates to (p, q, r, a, b).  Every sampled stratum of SAMPLERS is
#: here; TS12's strata and a = 1 with p = +-r are only drawn by the search (their own distributions), and
#: TS12's and TS15's by tests/integration/test_derive.py (small rationals, as SAMPLERS draws them)
PARAMETRISATIONS = {
    "generic": lambda p, q, r, a, b: (p, q, r, a, b),
    "a0=0": on_a0,
    "K=0": on_k0,
    "K=0,a0=0": on_k0_a0,
    "M (TS3)": on_m,
    "M,I6=0 (TS6)": _on_m_i6,
    "Z: a=0,b=1": lambda p, q, r: (p, q, r, _ZERO, _ONE),
    "r=0,a+b=1": lambda p, q, b: (p, q, _ZERO, 1 - b, b),
    "r=0,a+b=1,I8=0": _on_r0_ab1_i8,
    "p=r=0": lambda q, a, b: (_ZERO, q, _ZERO, a, b),
    "p=r=0,a+b=1": lambda q, b: (_ZERO, q, _ZERO, 1 - b, b),
    "p=q=0,a0=0 (TS12)": lambda r, m: on_a0(_ZERO, _ZERO, r, m),
    "r=2,q=p,a0=0 (TS12)": lambda p, m: on_a0(p, p, fmpq(2), m),
    "r=-2,q=-p,a0=0 (TS12)": lambda p, m: on_a0(p, -p, fmpq(-2), m),
    "a=1,p=r (K=0)": lambda r, q, b: (r, q, r, _ONE, b),
    "a=1,p=-r (K=0)": lambda r, q, b: (-r, q, r, _ONE, b),
    "b=0": lambda p, q, r, a: (p, q, r, a, _ZERO),
    "b=0,a=1": lambda p, q, r: (p, q, r, _ONE, _ZERO),
    "b=0,a=1,q=2,p=r": lambda r: (r, fmpq(2), r, _ONE, _ZERO),
    "b=0,a=1,q=-2,p=-r": lambda r: (-r, fmpq(-2), r, _ONE, _ZERO),
    "coplanar rays": lambda s1, s2, a, b: (*coplanar_angles(s1, s2), a, b),
    "coplanar rays,K=0": _on_coplanar_k0,
    "coplanar rays,R=0 (TS15)": on_r_vanishing,
    "seed I0=0": lambda a, b: (_ONE, _ZERO, _ZERO, a, b),          # I0 = p^2 - 1 at q = r = 0
}


# ---- samplers: small rational free coordinates through the parametrisations ---------------------

def _retrying(name, draw):
    """A sampler: free coordinates from ``draw(rng)`` through PARAMETRISATIONS[name], redrawn where undefined."""
    build = PARAMETRISATIONS[name]

    def sample(rng):
        while True:
            point = build(*draw(rng))
            if point is not None:
                return point
    return sample


def _smalls(n, order=None):
    """Draw n small rationals in [-3, 3] (denominators <= 5); return those at ``order`` (all, in turn, by default)."""
    def draw(rng):
        values = [small_rational(rng, -3, 3, 5) for _ in range(n)]
        return values if order is None else [values[i] for i in order]
    return draw


def _generic_coordinates(*indices):
    """Draw a generic point (five small rationals) and keep the coordinates at ``indices``."""
    def draw(rng):
        pt = [small_rational(rng) for _ in range(5)]
        return [pt[i] for i in indices]
    return draw


def _coplanar_draw(keep_a):
    def draw(rng):
        s1, s2 = small_rational(rng, -3, 3, 7), small_rational(rng, -3, 3, 7)
        a, b = small_rational(rng, 0, 4), small_rational(rng, 0, 4)
        return (s1, s2, a, b) if keep_a else (s1, s2, b)
    return draw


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


#: stratum name -> sampler(rng) -> (p, q, r, a, b) as fmpq
SAMPLERS = {
    "generic": _retrying("generic", _generic_coordinates(0, 1, 2, 3, 4)),
    "a0=0": _retrying("a0=0", _smalls(4, order=(2, 3, 1, 0))),        # drawn as m, r, p, q
    "K=0": _retrying("K=0", _smalls(4)),
    "K=0,a0=0": _retrying("K=0,a0=0", _smalls(3)),
    "M (TS3)": _retrying("M (TS3)", _smalls(3)),
    "M,I6=0 (TS6)": _retrying("M,I6=0 (TS6)", _smalls(3, order=(0, 1))),     # r is drawn, then set by I6 = 0
    "Z: a=0,b=1": _retrying("Z: a=0,b=1", _generic_coordinates(0, 1, 2)),
    "r=0,a+b=1": _retrying("r=0,a+b=1", _generic_coordinates(0, 1, 4)),
    "r=0,a+b=1,I8=0": _retrying("r=0,a+b=1,I8=0", _generic_coordinates(0, 1)),
    "p=r=0": _retrying("p=r=0", _generic_coordinates(1, 3, 4)),
    "p=r=0,a+b=1": _retrying("p=r=0,a+b=1", _generic_coordinates(1, 4)),
    "b=0": _retrying("b=0", _generic_coordinates(0, 1, 2, 3)),
    "b=0,a=1": _retrying("b=0,a=1", _generic_coordinates(0, 1, 2)),
    "b=0,a=1,q=2,p=r": _retrying("b=0,a=1,q=2,p=r", _generic_coordinates(2)),
    "b=0,a=1,q=-2,p=-r": _retrying("b=0,a=1,q=-2,p=-r", _generic_coordinates(2)),
    "coplanar rays": _retrying("coplanar rays", _coplanar_draw(keep_a=True)),
    "coplanar rays,K=0": _retrying("coplanar rays,K=0", _coplanar_draw(keep_a=False)),
    "seed I0=0": _retrying("seed I0=0", _generic_coordinates(3, 4)),
    "small integers": lambda rng: tuple(fmpq(rng.randint(-2, 2)) for _ in range(5)),
    "through a rational point": lambda rng: through_point(rng)[0],
    "double solution (det J = 0)": lambda rng: double_point(rng, positive=rng.random() < 0.5)[0],
}
