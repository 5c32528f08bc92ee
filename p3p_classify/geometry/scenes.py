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
from dataclasses import dataclass, field

from flint import arb, fmpq

from p3p_classify.exact import linalg as la
from p3p_classify.exact.precision import precision
from p3p_classify.table.decomposition import CONDITIONS
from p3p_classify.errors import GeometryError, InputError
from p3p_classify.exact import rationals
from p3p_classify.exact.rationals import rational_sqrt, to_rational
from p3p_classify.table.polynomials import condition_value, full_polynomial
from p3p_classify.table.formulas import side_parameters

__all__ = ["GeometryError", "Scene", "scene", "rational_sqrt", "unit_from_stereo", "DEFAULT_ANGLE_TOL",
           "exact_vanishing", "circumcircle", "danger_cylinder_distance", "near_unit"]

DEFAULT_ANGLE_TOL = fmpq(1, 10**30)   # radians, for rationalised bearings
NAMES = "ABCD"
_PAIRS = ((1, 2), (0, 2), (0, 1))       # the bearings of p, q, r: 2 cos BOC, 2 cos AOC, 2 cos AOB


def unit_from_stereo(s: fmpq, t: fmpq, pole: int = -1):
    """The rational unit vector with stereographic coordinates (s, t) from the pole (0, 0, pole)."""
    d = 1 + s * s + t * t
    return (2 * s / d, 2 * t / d, -pole * (1 - s * s - t * t) / d)


def _rows(value, what: str, width: int, counts) -> list[tuple]:
    """Validate a list / array of rows of ``width`` exact numbers, ``counts`` rows allowed."""
    expected = lambda: f"{what}: expected {' or '.join(map(str, counts))} rows of {width} coordinates"  # noqa: E731
    if isinstance(value, (str, bytes)) or getattr(value, "ndim", 1) == 0:
        raise GeometryError(f"{expected()}, got {_describe(value)}")
    try:
        value = list(value)
    except TypeError:
        raise GeometryError(f"{expected()}, got {_describe(value)}") from None
    if len(value) not in counts:
        raise GeometryError(f"{expected()}, got {len(value)} rows")
    rows = []
    for i, row in enumerate(value):
        if isinstance(row, (str, bytes)) or getattr(row, "ndim", 1) == 0:
            raise GeometryError(f"{what}[{i}]: expected {width} coordinates, got {_describe(row)}"
                                + (" (a flat list? give one row per point)" if not isinstance(row, (str, bytes)) else ""))
        try:
            rows.append(list(row))
        except TypeError:
            raise GeometryError(f"{what}[{i}]: expected {width} coordinates, got {_describe(row)}"
                                " (a flat list? give one row per point)") from None
    out = []
    for i, row in enumerate(rows):
        if len(row) != width:
            raise GeometryError(f"{what}[{i}]: expected {width} coordinates, got {len(row)}")
        # an fmpq well within to_rational's size limit is taken as it is (the batch's case: no check, no message)
        small = rationals.SMALL_HEIGHT       # (read now: the limit is a setting)
        out.append(tuple(v if type(v) is fmpq and v.height_bits() <= small else _number(v, f"{what}[{i}][{j}]")
                         for j, v in enumerate(row)))
    return out




def _number(value, where: str) -> fmpq:
    """An exact coordinate; numpy's long double too, read as the exact binary value it holds."""
    if type(value).__name__ in ("longdouble", "float128", "float96"):
        try:
            num, den = value.as_integer_ratio()
        except (OverflowError, ValueError):
            raise InputError(f"not a finite number: {value!r} (for {where})") from None
        return fmpq(num, den)
    return to_rational(value, where)


def _describe(value) -> str:
    if isinstance(value, (str, bytes)):
        return f"the string {value!r}"
    if getattr(value, "ndim", None) == 0 or isinstance(value, (int, float, fmpq)) or hasattr(value, "__float__"):
        return f"the number {value}"
    return f"a {type(value).__name__}"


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

    def scaled_units(self):
        """(units', N) with rational units'_i and unit bearings u_i = units'_i / sqrt(N) (A, B, C), or None.

        N = |f_A|^2; units'_i = f_i / sqrt(|f_i|^2 / N), rational when the squared norms lie in one
        square class (always when ``exact``; N is a square for rational unit bearings).
        """
        N = self.norms2[0]
        units = []
        for f, n in zip(self.bearings[:3], self.norms2[:3]):
            if n == N:                          # the root is 1 (every unit bearing)
                units.append(tuple(f))
                continue
            r = rational_sqrt(n / N)
            if r is None:
                return None
            units.append(tuple(c / r for c in f))
        return units, N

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
    bits = max(int(tol.q).bit_length() - int(tol.p).bit_length() + 1, 1) + 4    # 2^-bits < tol
    while True:
        prec = 2 * bits + 64
        with precision(prec):
            w, u = near_unit(f, bits // 2 + 2)
            # x * x, not x ** 2: python-flint's arb power is NaN on a ball that contains 0
            chord = arb(_upper(sum((arb(wc) - uc) * (arb(wc) - uc) for wc, uc in zip(w, u)))).sqrt()
            upper = _upper(2 * (chord / 2).asin())
        if upper <= tol:
            return w, upper
        bits += 16


def near_unit(f, den_bits: int):
    """(w, u): u = f/|f| in balls at the working precision, and w a rational unit vector near it.

    w is the inverse stereographic image of the best rational approximations (denominators
    <= 2^den_bits) of u's stereographic coordinates, projected from the pole farther from u.
    """
    fb = [arb(c) for c in f]
    n = sum(c * c for c in fb).sqrt()
    u = [c / n for c in fb]
    pole = -1 if u[2] >= 0 else 1
    den = 1 - pole * u[2]
    return unit_from_stereo(_near_rational(u[0] / den, den_bits), _near_rational(u[1] / den, den_bits), pole), u


def _near_rational(x: arb, den_bits: int) -> fmpq:
    from fractions import Fraction
    from p3p_classify.exact.algebraic import arb_interval
    lo, hi = arb_interval(x)
    mid = Fraction(int(((lo + hi) / 2).p), int(((lo + hi) / 2).q)).limit_denominator(2 ** den_bits)
    return fmpq(mid.numerator, mid.denominator)


def _compare_strata(info: dict, params, W) -> None:
    """Record which exact conditions of the input the rationalised parameters lose or gain."""
    a, b = side_parameters(*W[:3])
    info["input_vanishing"] = exact_vanishing(info.pop("_products"), info.pop("_norms"), a, b)
    rat = [n for n in CONDITIONS if condition_value(n, params) == 0]
    info["rationalised_vanishing"] = rat
    info["strata_lost"] = [n for n in info["input_vanishing"] if n not in rat]
    info["strata_gained"] = [n for n in rat if n not in info["input_vanishing"]]


def _upper(x: arb) -> fmpq:
    """An exact rational upper bound of the ball x."""
    from p3p_classify.exact.algebraic import arb_interval
    return arb_interval(x)[1]


def _radicals(norms2) -> dict:
    """sqrt(N_A^e0 N_B^e1 N_C^e2) for e in {0,1}^3 as (key, m): m * sqrt(prod of basis[key]).

    The basis is built greedily from the N_i: N_i joins it unless N_i times some product of
    earlier basis elements is a rational square (then sqrt N_i is a rational multiple of that
    product's root).  So no nonempty product of basis elements is a square, and the roots of
    the 2^k products are linearly independent over Q.  Only exact square tests (isqrt), no
    integer factorisation: float inputs have numerators of hundreds of bits.
    """
    basis, reps = [], []
    for n in norms2:
        rep = None
        for size in range(len(basis) + 1):
            for sub in itertools.combinations(range(len(basis)), size):
                prod = fmpq(1)
                for k in sub:
                    prod *= basis[k]
                root = rational_sqrt(n * prod)
                if root is not None:            # sqrt n = root / sqrt(prod) = (root / prod) sqrt(prod)
                    rep = (frozenset(sub), root / prod)
                    break
            if rep is not None:
                break
        if rep is None:
            basis.append(fmpq(n))
            rep = (frozenset((len(basis) - 1,)), fmpq(1))
        reps.append(rep)
    out = {}
    for e in itertools.product((0, 1), repeat=len(reps)):
        key, mult = frozenset(), fmpq(1)
        for use, (k, m) in zip(e, reps):
            if use:
                for i in key & k:               # sqrt(b) * sqrt(b) = b
                    mult *= basis[i]
                key, mult = key ^ k, mult * m
        out[e] = (key, mult)
    return out


def exact_vanishing(bearing_products, norms2, a, b, names=CONDITIONS) -> list[str]:
    """The table conditions that vanish at p = P/sqrt(N_B N_C), q = Q/sqrt(N_A N_C), r = R/sqrt(N_A N_B).

    ``bearing_products`` = (P, Q, R) = 2 (f_B.f_C, f_A.f_C, f_A.f_B) and ``norms2`` =
    (N_A, N_B, N_C), all rational: the parameters of rational bearings of any length.
    Exact: each condition becomes an element of Q(sqrt N_A, sqrt N_B, sqrt N_C), written on a
    basis of radicals that are linearly independent over Q (:func:`_radicals`), so it is zero
    exactly when its coefficient at every basis radical is zero.

    >>> # norms 2, 3, 8: p = 2/sqrt(24) and r = 1/sqrt(6) are equal, q = 0
    >>> exact_vanishing((2, 0, 1), (fmpq(2), fmpq(3), fmpq(8)), fmpq(1), fmpq(1), names=("p", "q", "pmr"))
    ['q', 'pmr']
    """
    NA, NB, NC = norms2
    P, Q, R = bearing_products
    scaled = (P / (NB * NC), Q / (NA * NC), R / (NA * NB))   # p = scaled_p * sqrt(NB) sqrt(NC), ...
    radicals = _radicals(norms2)
    out = []
    for name in names:
        if name in ("a", "b"):
            if (a if name == "a" else b) == 0:
                out.append(name)
            continue
        poly = full_polynomial(name)
        buckets: dict[frozenset, fmpq] = {}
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


def scene(world, bearings=None, *, pixels=None, K=None, angle_tol=DEFAULT_ANGLE_TOL, compare_strata: bool = True) -> Scene:
    """Validate a scene and compute its P3P parameters exactly (see the module docstring).

    ``world``: 3 or 4 points (rows), ``bearings``: as many 3-vectors (any positive
    length), or ``pixels`` (n x 2) with a camera matrix ``K`` (3 x 3).  Raises
    :class:`GeometryError` with a specific message on bad input.  ``compare_strata=False``
    skips the exact strata of rationalised input (``strata_lost`` is then None): a bulk
    caller that does not read them saves the exact evaluation of every condition.
    """
    tol = angle_tol if angle_tol is DEFAULT_ANGLE_TOL else to_rational(angle_tol, "angle_tol")
    if not 0 < tol < 1:
        raise GeometryError(f"angle_tol must lie strictly between 0 and 1 radian, got {tol}")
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
    N = [la.norm2(f) for f in F]
    dots = [la.dot(F[i], F[j]) for i, j in _PAIRS]
    for i, j, k in ((1, 0, 2), (2, 0, 1), (2, 1, 0)):
        # |f_i x f_j|^2 = N_i N_j - (f_i . f_j)^2: the bearings are parallel exactly when it is 0
        if dots[k] * dots[k] == N[i] * N[j]:
            side = "the same ray" if dots[k] > 0 else "opposite rays"
            flags.append(f"bearings of {NAMES[j]} and {NAMES[i]} are parallel ({side}): "
                         "the camera is on the line through them")
    used = list(F)
    roots = [rational_sqrt(N[i] * N[j]) for i, j in _PAIRS]
    rationalised = None
    if any(root is None for root in roots):
        bound, which = fmpq(0), []
        for i in range(3):
            if rational_sqrt(N[i]) is None:
                used[i], err = _rationalise(F[i], tol)
                N[i] = fmpq(1)
                bound = max(bound, err)
                which.append(NAMES[i])
        # after this every |f_i| of A, B, C is rational, so the cosines are rational
        products = tuple(2 * d for d in dots)
        rationalised = {"bearings": which, "max_angle_rad": bound,
                        "_products": products, "_norms": [la.norm2(f) for f in F[:3]],
                        "reason": "the cosines of the input bearings are irrational; these bearings were "
                                  "replaced by rational unit bearings within max_angle_rad, and the "
                                  "rationalised scene is solved exactly"}
        dots = [la.dot(used[i], used[j]) for i, j in _PAIRS]
        roots = [rational_sqrt(N[i] * N[j]) for i, j in _PAIRS]
    p, q, r = (2 * d / root for d, root in zip(dots, roots))
    params = (p, q, r, *side_parameters(*W[:3]))
    if rationalised is not None and not compare_strata:
        for key in ("_products", "_norms"):
            rationalised.pop(key)
        rationalised["strata_lost"] = None
    elif rationalised is not None:
        _compare_strata(rationalised, params, W)
        if rationalised["strata_lost"]:
            flags.append("DEGENERACY LOST BY RATIONALISATION: the input's exact parameters satisfy "
                         + ", ".join(f"{n} = 0" for n in rationalised["strata_lost"])
                         + " but the rationalised ones do not; give rational unit bearings for an exact answer")
    if 4 - p * p - q * q - r * r + p * q * r == 0:
        flags.append("coplanar rays: the camera lies in the plane of A, B, C")
    return Scene(W, used, F, params, N, rationalised is None, rationalised, flags)
