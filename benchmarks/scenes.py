"""Random rational P3P scenes (local helper for the benchmark; exact, no rounding).

Unit bearings are rational points on the sphere (inverse stereographic projection of
random rationals), depths are random positive rationals, and the camera-frame points
are depth * bearing.  The parameters are then

    p = 2 <b_B, b_C>,  q = 2 <b_A, b_C>,  r = 2 <b_A, b_B>,
    a = |BC|^2 / |AB|^2,  b = |AC|^2 / |AB|^2,

and the true solution is x = X/Z = d_A/d_C, y = Y/Z = d_B/d_C (rational).
"""
from __future__ import annotations

import random
from fractions import Fraction as F


def rational_bearing(rng: random.Random, den: int = 12):
    """A rational unit vector with positive z (forward of the camera)."""
    while True:
        s = F(rng.randint(-den, den), den)
        t = F(rng.randint(-den, den), den)
        n = s * s + t * t
        if n < 1:
            d = 1 + n
            return (2 * s / d, 2 * t / d, (1 - n) / d)


def _dot(u, v):
    return sum(a * b for a, b in zip(u, v))


def _sub(u, v):
    return tuple(a - b for a, b in zip(u, v))


def random_scene(rng: random.Random):
    """(p, q, r, a, b) as Fractions and the true (x, y), for a non-degenerate random scene."""
    while True:
        bA, bB, bC = (rational_bearing(rng) for _ in range(3))
        if len({bA, bB, bC}) < 3:
            continue
        dA, dB, dC = (F(rng.randint(1, 40), rng.randint(1, 8)) for _ in range(3))
        A, B, C = (tuple(d * c for c in bv) for d, bv in ((dA, bA), (dB, bB), (dC, bC)))
        ab2 = _dot(_sub(A, B), _sub(A, B))
        if ab2 == 0:
            continue
        p, q, r = 2 * _dot(bB, bC), 2 * _dot(bA, bC), 2 * _dot(bA, bB)
        a = _dot(_sub(B, C), _sub(B, C)) / ab2
        b = _dot(_sub(A, C), _sub(A, C)) / ab2
        return (p, q, r, a, b), (dA / dC, dB / dC)


def scenes(n: int, seed: int = 1):
    rng = random.Random(seed)
    return [random_scene(rng) for _ in range(n)]
