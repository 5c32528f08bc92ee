"""Scenes to P3P parameters: world points + bearings (or pixels + K) -> exact (p, q, r, a, b).

Conventions (OpenCV / PoseLib): a camera-frame point is ``x_cam = R X_world + t``; the
bearing of a world point is any positive multiple of its camera-frame point.  With
unit bearings u_A, u_B, u_C: p = 2 u_B.u_C, q = 2 u_A.u_C, r = 2 u_A.u_B,
a = |BC|^2/|AB|^2, b = |AC|^2/|AB|^2 (see ``../shared/REFERENCE.md``).

Exactness is never hidden:

* world points are always exact (floats are read as their binary value), so a, b are exact;
* a bearing f with rational coordinates has unit vector f/|f|.  The cosines
  f_i.f_j/(|f_i||f_j|) are rational exactly when every product |f_i|^2 |f_j|^2 is a
  rational square (unit rational bearings, or norms in one square class).  Then the
  parameters are exact (``scene.exact`` is True);
* otherwise each offending bearing is replaced by a *rational unit* bearing within a
  certified angle (inverse stereographic projection of a rounded stereographic
  point), and ``scene.rationalised`` reports the certified bound in radians.  The
  engine then solves the rationalised scene exactly; poses are exact for it.

>>> s = scene([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [3, 0, 4], [0, 3, 4]])
>>> s.params, s.exact
((32/25, 8/5, 8/5, 2, 1), True)
>>> t = scene([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [1, 0, 1], [0, 1, 2]])
>>> t.exact, t.rationalised["max_angle_rad"] <= DEFAULT_ANGLE_TOL
(False, True)
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

from flint import arb, fmpq, fmpz

from . import linalg as la
from .algebraic import precision
from .decomposition import CONDITIONS
from .numbers import InputError, to_rational
from .polynomials import condition_value, full_polynomial

__all__ = ["GeometryError", "Scene", "scene", "rational_sqrt", "unit_from_stereo", "DEFAULT_ANGLE_TOL",
           "exact_vanishing", "squarefree_part", "circumcircle", "danger_cylinder_distance"]

DEFAULT_ANGLE_TOL = fmpq(1, 10**30)   # radians, for rationalised bearings
NAMES = "ABCD"


class GeometryError(InputError):
    """Input that is not a valid P3P scene (shapes, coincident/collinear points, ...)."""


def rational_sqrt(value: fmpq):
    """The exact rational square root of ``value`` >= 0, or None if it is not a rational square.

    >>> rational_sqrt(fmpq(9, 4)), rational_sqrt(fmpq(2))
    (3/2, None)
    """
    value = fmpq(value)
    if value < 0:
        return None
    num, den = value.p, value.q
    rn, rd = num.isqrt(), den.isqrt()
    if rn * rn == num and rd * rd == den:
        return fmpq(rn, rd)
    return None


def unit_from_stereo(s: fmpq, t: fmpq, pole: int = -1):
    """The rational unit vector with stereographic coordinates (s, t) from the pole (0, 0, pole)."""
    d = 1 + s * s + t * t
    return (2 * s / d, 2 * t / d, -pole * (1 - s * s - t * t) / d)


def _rows(value, what: str, width: int, counts) -> list[tuple]:
    """Validate a list / array of rows of ``width`` exact numbers, ``counts`` rows allowed."""
    try:
        rows = [list(row) for row in value]
    except TypeError:
        raise GeometryError(f"{what}: expected a list of {width}-vectors, got {type(value).__name__}") from None
    if len(rows) not in counts:
        raise GeometryError(f"{what}: expected {' or '.join(map(str, counts))} rows, got {len(rows)}")
    out = []
    for i, row in enumerate(rows):
        if len(row) != width:
            raise GeometryError(f"{what}[{i}]: expected {width} coordinates, got {len(row)}")
        out.append(tuple(to_rational(v, f"{what}[{i}][{j}]") for j, v in enumerate(row)))
    return out


def _check_world(world):
    for i in range(len(world)):
        for j in range(i):
            if world[i] == world[j]:
                raise GeometryError(f"world points {NAMES[j]} and {NAMES[i]} coincide: {_fmt(world[i])}")
    A, B, C = world[:3]
    if la.cross(la.sub(B, A), la.sub(C, A)) == (0, 0, 0):
        raise GeometryError("world points A, B, C are collinear: no P3P problem (the triangle is degenerate)")


def _fmt(v) -> str:
    return "(" + ", ".join(str(c) for c in v) + ")"


def _bearings_from_pixels(pixels, K, n):
    pix = _rows(pixels, "pixels", 2, (n,))
    Km = _rows(K, "K", 3, (3,))
    try:
        Kinv = la.inverse(tuple(Km))
    except ZeroDivisionError:
        raise GeometryError("camera matrix K is singular") from None
    return [la.matvec(Kinv, (u, v, fmpq(1))) for u, v in pix]


@dataclass
class Scene:
    """A validated scene: exact world points and rational bearings, and its P3P parameters.

    ``bearings`` are the bearings the engine uses (rational; unit when ``rationalised``
    or when the input was unit), ``input_bearings`` what was given.  ``norms2`` are
    the squared norms of ``bearings``; :meth:`unit_bearing` is exact when |f_i| is rational and a
    certified ball otherwise.  ``exact`` is False when the bearings had to be rationalised.
    """
    world: list
    bearings: list
    input_bearings: list
    params: tuple
    norms2: list
    exact: bool
    rationalised: dict | None = None
    flags: list = field(default_factory=list)

    @property
    def has_fourth_point(self) -> bool:
        return len(self.world) == 4

    @property
    def c2(self) -> fmpq:
        """c'^2 = |AB|^2."""
        return la.norm2(la.sub(self.world[1], self.world[0]))

    def unit_bearing(self, i: int, prec: int):
        """Unit bearing i: exact tuple of fmpq when |f_i| is rational, else arb balls."""
        f, n2 = self.bearings[i], self.norms2[i]
        root = rational_sqrt(n2)
        if root is not None:
            return tuple(c / root for c in f)
        with precision(prec):
            inv = 1 / arb(n2).sqrt()
            return tuple(arb(c) * inv for c in f)


def _rationalise(f, tol: fmpq):
    """A rational unit vector within angle ``tol`` of f, and a certified bound on the angle.

    The stereographic coordinates of f/|f| are replaced by their best rational
    approximations (continued fractions, so denominators stay near sqrt(1/tol)); the
    angle to the result is then bounded in ball arithmetic, and tightened if needed.
    """
    bits = int(math.ceil(-math.log2(float(tol)))) + 4
    while True:
        prec = 2 * bits + 64
        with precision(prec):
            fb = [arb(c) for c in f]
            n = sum(c * c for c in fb).sqrt()
            u = [c / n for c in fb]
            pole = -1 if u[2] >= 0 else 1           # project from the pole farthest from u
            den = 1 - pole * u[2]
            st = [_near_rational(c / den, bits // 2 + 2) for c in (u[0], u[1])]
            w = unit_from_stereo(st[0], st[1], pole)
            chord = sum((arb(wc) - uc) ** 2 for wc, uc in zip(w, u)).sqrt()
            upper = _upper(2 * (chord / 2).asin())
        if upper <= tol:
            return w, upper
        bits += 16


def _near_rational(x: arb, den_bits: int) -> fmpq:
    from fractions import Fraction
    from .algebraic import arb_interval
    lo, hi = arb_interval(x)
    mid = Fraction(int(((lo + hi) / 2).p), int(((lo + hi) / 2).q)).limit_denominator(2 ** den_bits)
    return fmpq(mid.numerator, mid.denominator)


def _compare_strata(info: dict, params, W) -> None:
    """Record which exact conditions of the input the rationalised parameters lose or gain."""
    A, B, C = W[:3]
    c2 = la.norm2(la.sub(B, A))
    a, b = la.norm2(la.sub(C, B)) / c2, la.norm2(la.sub(C, A)) / c2
    info["input_vanishing"] = exact_vanishing(info.pop("_products"), info.pop("_norms"), a, b)
    rat = [n for n in CONDITIONS if condition_value(n, params) == 0]
    info["rationalised_vanishing"] = rat
    info["strata_lost"] = [n for n in info["input_vanishing"] if n not in rat]
    info["strata_gained"] = [n for n in rat if n not in info["input_vanishing"]]


def _upper(x: arb) -> fmpq:
    """An exact rational upper bound of the ball x."""
    from .algebraic import arb_interval
    return arb_interval(x)[1]


def squarefree_part(value: fmpq) -> tuple[int, fmpq]:
    """(s, m) with value = m^2 * s, s a squarefree integer (sign kept in s), m rational > 0.

    >>> squarefree_part(fmpq(8, 3))
    (6, 2/3)
    """
    value = fmpq(value)
    if value == 0:
        return 0, fmpq(0)
    n = value.p * value.q                       # value = n / q^2
    s, m = (-1 if n < 0 else 1), fmpz(1)
    for prime, e in abs(n).factor():
        m *= prime ** (e // 2)
        if e % 2:
            s *= prime
    return int(s), fmpq(m, value.q)


def exact_vanishing(bearing_products, norms2, a, b, names=CONDITIONS) -> list[str]:
    """The table conditions that vanish at p = P/sqrt(N_B N_C), q = Q/sqrt(N_A N_C), r = R/sqrt(N_A N_B).

    ``bearing_products`` = (P, Q, R) = 2 (f_B.f_C, f_A.f_C, f_A.f_B) and ``norms2`` =
    (N_A, N_B, N_C), all rational: the parameters of rational bearings of any length.
    Exact: each condition becomes an element of Q(sqrt N_A, sqrt N_B, sqrt N_C); square
    roots of distinct squarefree integers are linearly independent over Q, so it is zero
    exactly when its coefficient at every squarefree radical is zero.
    """
    NA, NB, NC = norms2
    P, Q, R = bearing_products
    scaled = (P / (NB * NC), Q / (NA * NC), R / (NA * NB))   # p = scaled_p * sqrt(NB) sqrt(NC), ...
    radicals = {}
    for e in itertools.product((0, 1), repeat=3):
        prod = NA ** e[0] * NB ** e[1] * NC ** e[2]
        radicals[e] = squarefree_part(prod)
    out = []
    for name in names:
        if name in ("a", "b"):
            if (a if name == "a" else b) == 0:
                out.append(name)
            continue
        poly = full_polynomial(name)
        buckets: dict[int, fmpq] = {}
        for exps, coeff in poly.to_dict().items():
            i, j, k, ea, eb = exps[:5]
            ealpha, ebeta, egamma = j + k, i + k, i + j        # powers of sqrt N_A, sqrt N_B, sqrt N_C
            term = fmpq(coeff) * scaled[0] ** i * scaled[1] ** j * scaled[2] ** k * a ** ea * b ** eb
            term *= NA ** (ealpha // 2) * NB ** (ebeta // 2) * NC ** (egamma // 2)
            sqf, mult = radicals[(ealpha % 2, ebeta % 2, egamma % 2)]
            buckets[sqf] = buckets.get(sqf, fmpq(0)) + term * mult
        if all(v == 0 for v in buckets.values()):
            out.append(name)
    return out


def circumcircle(A, B, C):
    """(centre, radius^2, normal) of the circle through A, B, C, exactly (rational in, rational out)."""
    n = la.cross(la.sub(B, A), la.sub(C, A))
    # the centre X solves (B-A).X = (|B|^2-|A|^2)/2, (C-A).X = (|C|^2-|A|^2)/2, n.X = n.A
    M = (la.sub(B, A), la.sub(C, A), n)
    rhs = ((la.norm2(B) - la.norm2(A)) / 2, (la.norm2(C) - la.norm2(A)) / 2, la.dot(n, A))
    centre = la.matvec(la.inverse(M), rhs)
    return centre, la.norm2(la.sub(A, centre)), n


def danger_cylinder_distance(A, B, C, O, prec: int = 128) -> arb:
    """Signed distance from O to the danger cylinder of A, B, C, as a certified ball.

    The cylinder has the circumcircle of A, B, C as its cross-section and its axis
    perpendicular to their plane.  The sign is + outside and - inside; 0 means on it, and then
    the true solution of ES is (at least) double.
    """
    centre, rho2, n = circumcircle(A, B, C)
    w = la.sub(O, centre)
    axis2 = la.norm2(w) - la.dot(w, n) ** 2 / la.norm2(n)      # squared distance to the axis
    if axis2 == rho2:                                           # exactly on the cylinder
        return arb(0)
    with precision(prec):
        return arb(axis2).sqrt() - arb(rho2).sqrt()


def scene(world, bearings=None, *, pixels=None, K=None, angle_tol=DEFAULT_ANGLE_TOL) -> Scene:
    """Validate a scene and compute its P3P parameters exactly (see the module docstring).

    ``world``: 3 or 4 points (rows), ``bearings``: as many 3-vectors (any positive
    length), or ``pixels`` (n x 2) with a camera matrix ``K`` (3 x 3).  Raises
    :class:`GeometryError` with a specific message on bad input.
    """
    W = _rows(world, "world", 3, (3, 4))
    _check_world(W)
    n = len(W)
    if (bearings is None) == (pixels is None):
        raise GeometryError("give either bearings, or pixels together with K")
    if pixels is not None:
        if K is None:
            raise GeometryError("pixels need a camera matrix K")
        F = _bearings_from_pixels(pixels, K, n)
    else:
        if K is not None:
            raise GeometryError("K is only used with pixels")
        F = _rows(bearings, "bearings", 3, (n,))
    for i, f in enumerate(F):
        if f == (0, 0, 0):
            raise GeometryError(f"bearing of {NAMES[i]} is the zero vector")
    flags = []
    for i in range(3):
        for j in range(i):
            if la.cross(F[i], F[j]) == (0, 0, 0):
                side = "the same ray" if la.dot(F[i], F[j]) > 0 else "opposite rays"
                flags.append(f"bearings of {NAMES[j]} and {NAMES[i]} are parallel ({side}): "
                             "the camera is on the line through them")
    used = list(F)
    N = [la.norm2(f) for f in F]
    products_square = all(rational_sqrt(N[i] * N[j]) is not None for i, j in ((0, 1), (0, 2), (1, 2)))
    rationalised = None
    if not products_square:
        bound, which = fmpq(0), []
        for i in range(3):
            if rational_sqrt(N[i]) is None:
                used[i], err = _rationalise(F[i], fmpq(angle_tol))
                N[i] = fmpq(1)
                bound = max(bound, err)
                which.append(NAMES[i])
        # after this every |f_i| of A, B, C is rational, so the cosines are rational
        products = tuple(2 * la.dot(F[i], F[j]) for i, j in ((1, 2), (0, 2), (0, 1)))
        rationalised = {"bearings": which, "max_angle_rad": bound,
                        "_products": products, "_norms": [la.norm2(f) for f in F[:3]],
                        "reason": "the cosines of the input bearings are irrational; these bearings were "
                                  "replaced by rational unit bearings within max_angle_rad, and the "
                                  "rationalised scene is solved exactly"}
    p, q, r = (2 * la.dot(used[i], used[j]) / rational_sqrt(N[i] * N[j]) for i, j in ((1, 2), (0, 2), (0, 1)))
    A, B, C = W[:3]
    c2 = la.norm2(la.sub(B, A))
    params = (p, q, r, la.norm2(la.sub(C, B)) / c2, la.norm2(la.sub(C, A)) / c2)
    if rationalised is not None:
        _compare_strata(rationalised, params, W)
        if rationalised["strata_lost"]:
            flags.append("DEGENERACY LOST BY RATIONALISATION: the input's exact parameters satisfy "
                         + ", ".join(f"{n} = 0" for n in rationalised["strata_lost"])
                         + " but the rationalised ones do not; give rational unit bearings for an exact answer")
    if 4 - p * p - q * q - r * r + p * q * r == 0:
        flags.append("coplanar rays: the camera lies in the plane of A, B, C")
    return Scene(W, used, F, params, N, rationalised is None, rationalised, flags)
