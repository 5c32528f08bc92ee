"""Exact border curves of a two-parameter slice, and a certified partition into cells of constant count.

A slice is a parameter map (two of p, q, r, a, b vary as X, Y; the others fixed) or a camera map
(the camera at origin + X e1 + Y e2 over A, B, C).  Its border curves are the two-variable
analogue of :mod:`p3p_classify.research.families`: with P1, P2 (denominators cleared) and V in
Q[X, Y][x, y] and a shear u = x + s y, the curves are the zero sets of the shear's y^2
coefficient, lc_u(E), disc_u(E_red), Res_u(E_red, A) (E = Res_y(P1, P2)), the eliminants of
{P1, P2, x}, {P1, P2, y}, {P1, P2, V}, and (parameter maps) the table's conditions; each is
an irreducible polynomial in X, Y over Q.  Off these curves the counts are locally constant
by the argument of the family module, applied along any path.

:func:`partition` decomposes the rectangle cylindrically: the critical X values are the real roots
of lc_Y, disc_Y and the pairwise Res_Y of the border polynomials (and the X-range ends).  Over
each open X-interval the curves' Y-roots are delineable (no two meet and none escapes: an
irreducible border polynomial has content 1 in Y, so it never vanishes identically over a
point), so each sector between consecutive curves is a connected open set that meets no
border: one exact count, computed at one rational sample point.

:func:`p3p_classify.research.slice_cells.lower_cells` gives the decomposition's other cells
(parameter slices): the arcs of the curves over the open X-intervals with algebraic sample points
and exact counts over Q(Y), and over each critical X value the 0-dimensional cells (exact, with the
curves through them) and the vertical segments between them with exact counts over Q(X).

>>> s = parameter_slice({"p": "1/2", "q": "1/3", "r": "1/5"}, "a", "b")
>>> len(s.borders) > 0
True
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cmp_to_key

from flint import fmpq, fmpq_mpoly_ctx, fmpq_poly

from p3p_classify.errors import InputError
from p3p_classify.exact import linalg as la
from p3p_classify.exact.algebraic import compare_real, factor_over_q, roots_of
from p3p_classify.exact.rationals import to_rational
from p3p_classify.research.borders import PROJECTION, border_groups
from p3p_classify.table.decomposition import CONDITIONS, PARAMETERS, TABLE

__all__ = ["Slice", "parameter_slice", "camera_slice", "partition", "XY"]

XY = fmpq_mpoly_ctx.get(("X", "Y"), "lex")
_XYxy = fmpq_mpoly_ctx.get(("X", "Y", "x", "y"), "lex")
_USED = tuple(c for c in CONDITIONS if any(c in ts.zero or c in ts.nonzero for ts in TABLE))
MAX_TERMS = 20000          # a border polynomial larger than this is reported but not factored


@dataclass
class Slice:
    """The slice's system and its exact border curves: ``borders`` = [(polynomial in XY, [reasons])]."""
    kind: str
    x_name: str
    y_name: str
    P1: object
    P2: object
    V: object
    extra: list
    borders: list = field(default_factory=list)
    notes: list = field(default_factory=list)

    artefacts: set = field(default_factory=set)

    def to_list(self) -> list[dict]:
        """Every border curve; ``projection_artefact``: only one of two projections sees it (the counts
        need not change across it; it stays in the partition, which uses the complete first list)."""
        return [{"polynomial": str(f), "reasons": reasons, "projection_artefact": str(f) in self.artefacts}
                for f, reasons in self.borders]


def _to_xy(mp):
    """An mpoly in (X, Y, ...) free of the other variables as an element of XY."""
    out = {}
    for e, c in mp.to_dict().items():
        if any(e[2:]):
            raise ValueError("depends on more than X, Y")
        out[e[:2]] = c
    return XY.from_dict(out)


def _deg(mp, var):
    return max((e[var] for e in mp.to_dict()), default=-1)


def _coef(mp, var, k, ctx):
    return ctx.from_dict({e[:var] + (0,) + e[var + 1:]: c for e, c in mp.to_dict().items() if e[var] == k})


def _compute_borders(sl: Slice) -> None:
    """The slice's border curves (:mod:`p3p_classify.research.borders` in X, Y), irreducible and monic.

    The first projection's curves are all kept (that list is complete).  A curve that the second
    projection does not see is marked as an artefact of the first: counts need not change across it,
    so it is not drawn, but it stays in the partition, whose proof needs a complete list.
    """
    groups, common, curve = border_groups(sl.P1, sl.P2, sl.V, ("X", "Y"))
    if curve:
        sl.notes.append("a curve of solutions everywhere on the slice")
    elif not groups:
        sl.notes.append("no admissible shear: the border curves may be incomplete")
    second = {str(_monic(f)) for poly, _ in (groups[1] if len(groups) > 1 else [])
              if poly != 0 and poly.total_degree() > 0 for f, _ in _factors(poly)}
    found = list(sl.extra) + (groups[0] if groups else []) + common
    merged: dict = {}
    for poly, reason in found:
        if poly == 0 or poly.total_degree() <= 0:
            continue
        for f, _ in _factors(poly):
            if f.total_degree() <= 0:
                continue
            f = _monic(f)
            key = str(f)
            merged.setdefault(key, (f, []))
            if reason not in merged[key][1]:
                merged[key][1].append(reason)
    sl.borders = list(merged.values())
    sl.artefacts = {key for key, (f, reasons) in merged.items()
                    if len(groups) > 1 and key not in second and set(reasons) <= set(PROJECTION)}


def _factors(poly):
    return poly.factor()[1] if len(poly.to_dict()) <= MAX_TERMS else [(poly, 1)]


def _monic(f):
    return f / f.leading_coefficient()


def parameter_slice(fixed: dict, x_name: str, y_name: str) -> Slice:
    """The border curves of a parameter map: ``fixed`` holds the three parameters off the axes."""
    if x_name not in PARAMETERS or y_name not in PARAMETERS or x_name == y_name:
        raise InputError("the axes must be two different parameters of p, q, r, a, b")
    missing = [k for k in PARAMETERS if k not in fixed and k not in (x_name, y_name)]
    if missing:
        raise InputError(f"the slice needs fixed values for {', '.join(missing)}")
    fixed_q = {k: to_rational(v, k) for k, v in fixed.items()}
    X, Y, x, y = _XYxy.gens()
    vals = {}
    for k in PARAMETERS:
        if k == x_name:
            vals[k] = X
        elif k == y_name:
            vals[k] = Y
        else:
            vals[k] = _XYxy.from_dict({(0, 0, 0, 0): fixed_q[k]}) if fixed_q[k] != 0 else _XYxy.from_dict({})
    p, q, r, a, b = (vals[k] for k in PARAMETERS)
    P1 = (1 - a) * y ** 2 - a * x ** 2 - p * y + a * r * x * y + 1
    P2 = (1 - b) * x ** 2 - b * y ** 2 - q * x + b * r * x * y + 1
    V = x * x + y * y - r * x * y
    extra = []
    from p3p_classify.table.polynomials import full_polynomial
    params_xy = [_to_xy(vals[k]) if vals[k] != 0 else XY.from_dict({}) for k in PARAMETERS]
    for name in _USED:
        poly = full_polynomial(name)
        total = XY.from_dict({})
        for exps, c in poly.to_dict().items():
            if any(exps[5:]):
                continue
            term = XY.from_dict({(0, 0): fmpq(int(c))})
            for f, e in zip(params_xy, exps[:5]):
                if e:
                    term = term * f ** e
            total = total + term
        if total != 0:
            extra.append((total, f"condition {name} = 0 (the applying components change)"))
    sl = Slice("parameters", x_name, y_name, P1, P2, V, extra)
    sl.fixed = fixed_q
    _compute_borders(sl)
    return sl


def camera_slice(points, plane) -> Slice:
    """The border curves of a camera map: the camera at origin + X e1 + Y e2 over A, B, C.

    ``points``: three world points; ``plane``: text for
    :func:`~p3p_classify.research.camera_maps.parse_plane` or (origin, e1, e2); numbers as
    :func:`~p3p_classify.exact.rationals.to_rational` reads them.
    """
    from p3p_classify.research.camera_maps import rational_plane, world_triangle
    from p3p_classify.table.formulas import camera_coplanarity, camera_es
    points = world_triangle(points)
    plane = rational_plane(plane, points)
    A, B, C = points
    origin, e1, e2 = plane
    X, Y, x, y = _XYxy.gens()
    O = [o + X * d1 + Y * d2 for o, d1, d2 in zip(origin, e1, e2)]
    def rel(P):
        return [c - o for c, o in zip(P, O)]
    vA, vB, vC = rel(A), rel(B), rel(C)
    def dot(u, v):
        return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
    dA, dB, dC = dot(vA, vA), dot(vB, vB), dot(vC, vC)
    gAB, gBC, gAC = dot(vA, vB), dot(vB, vC), dot(vA, vC)
    c2 = la.norm2(la.sub(B, A))
    a, b = la.norm2(la.sub(C, B)) / c2, la.norm2(la.sub(C, A)) / c2
    P1, P2, V = camera_es(a, b, dA, dB, dC, gAB, gBC, gAC, x, y)      # x, y: the rescaled xi, eta
    G = camera_coplanarity(dA, dB, dC, gAB, gBC, gAC)
    extra = [(_to_xy(G), "the rays become coplanar (camera in the plane of A, B, C)")] if G != 0 else []
    sl = Slice("camera", "u", "v", P1, P2, V, extra)
    sl.points, sl.plane = points, plane
    _compute_borders(sl)
    return sl


# ---- the certified partition --------------------------------------------------------------------------

def _univariate(f, var: int, value: fmpq) -> fmpq_poly:
    """f in XY with the other variable set to ``value``: a polynomial in variable ``var``."""
    coeffs: dict = {}
    for e, c in f.to_dict().items():
        other = e[1 - var]
        coeffs[e[var]] = coeffs.get(e[var], fmpq(0)) + c * value ** other
    dense = [fmpq(0)] * (max(coeffs, default=-1) + 1)
    for k, c in coeffs.items():
        dense[k] = c
    return fmpq_poly(dense)


def _in_x(f) -> fmpq_poly:
    d = f.to_dict()
    dense = [fmpq(0)] * (max((e[0] for e in d), default=-1) + 1)
    for e, c in d.items():
        dense[e[0]] = c
    return fmpq_poly(dense)


def _real_roots_between(poly: fmpq_poly, lo: fmpq, hi: fmpq) -> list:
    from p3p_classify.research.family_counts import rational_number
    L, H = rational_number(lo), rational_number(hi)
    out = []
    for f, _ in factor_over_q(poly):
        for z in roots_of(f):
            if z.is_real and compare_real(z, L) > 0 and compare_real(z, H) < 0:
                out.append(z)
    return sorted(out, key=cmp_to_key(compare_real))


def _ranges(x_range, y_range):
    x0, x1 = (to_rational(v, "x range") for v in x_range)
    y0, y1 = (to_rational(v, "y range") for v in y_range)
    if not (x0 < x1 and y0 < y1):
        raise InputError("the ranges must have LO < HI")
    return x0, x1, y0, y1


def _critical_x(sl: Slice, x0: fmpq, x1: fmpq) -> tuple[list, list]:
    """(the border polynomials of positive degree in Y, the distinct critical X values in (x0, x1) in
    increasing order): the real roots of lc_Y, disc_Y and pairwise Res_Y of the border polynomials."""
    polys = [f for f, _ in sl.borders]
    in_y = [f for f in polys if _deg(f, 1) > 0]
    projection = [f for f in polys if _deg(f, 1) <= 0]
    for f in in_y:
        projection.append(_coef(f, 1, _deg(f, 1), XY))
        if _deg(f, 1) > 1:
            projection.append(f.discriminant("Y"))
    for i, f in enumerate(in_y):
        for g in in_y[i + 1:]:
            projection.append(f.resultant(g, "Y"))
    critical = []
    for p in projection:
        if p != 0 and p.total_degree() > 0:
            critical.extend(_real_roots_between(_in_x(p), x0, x1))
    critical.sort(key=cmp_to_key(compare_real))
    distinct = []
    for z in critical:
        if not distinct or compare_real(distinct[-1], z) != 0:
            distinct.append(z)
    return in_y, distinct


def _sections(in_y, xs: fmpq, y0: fmpq, y1: fmpq) -> list:
    """The distinct Y-roots in (y0, y1) of the border curves over the rational X = xs, increasing, each as
    (root, [indices into in_y of the curves through it])."""
    found = []
    for i, f in enumerate(in_y):
        for z in _real_roots_between(_univariate(f, 1, xs), y0, y1):
            for entry in found:
                if compare_real(entry[0], z) == 0:
                    entry[1].append(i)
                    break
            else:
                found.append((z, [i]))
    return sorted(found, key=cmp_to_key(lambda u, v: compare_real(u[0], v[0])))


def partition(sl: Slice, x_range, y_range, progress=None) -> list[dict]:
    """The open sectors of a cylindrical decomposition of the rectangle by the border curves,
    each with a rational sample point and its exact counts (see the module docstring)."""
    from p3p_classify.research.family_counts import rational_number, sample_between
    x0, x1, y0, y1 = _ranges(x_range, y_range)
    in_y, distinct = _critical_x(sl, x0, x1)
    bounds = [rational_number(x0)] + distinct + [rational_number(x1)]
    cells = []
    for k, (left, right) in enumerate(zip(bounds, bounds[1:])):
        xs = sample_between(left, right)
        ys = [z for z, _ in _sections(in_y, xs, y0, y1)]
        ybounds = [rational_number(y0)] + ys + [rational_number(y1)]
        for below, above in zip(ybounds, ybounds[1:]):
            if compare_real(below, above) == 0:
                continue
            sample_y = sample_between(below, above)
            counts = _count_at(sl, xs, sample_y)
            cells.append({"x": [left.digits(12), right.digits(12)], "x_sample": str(xs),
                          "y_at_sample": [below.digits(12), above.digits(12)], "sample": [str(xs), str(sample_y)],
                          **counts})
        if progress:
            progress(k + 1, len(bounds) - 1)
    return cells


def _count_at(sl: Slice, xs: fmpq, ys: fmpq) -> dict:
    if sl.kind == "parameters":
        from p3p_classify.engine.solve import solve_point
        point = dict(sl.fixed, **{sl.x_name: xs, sl.y_name: ys})
        from p3p_classify.research.curves import engine_counts
        res = solve_point(tuple(point[k] for k in PARAMETERS))
        counts = engine_counts(res)     # "curve": a curve of solutions with physical points
        return {"n_physical": counts["n_physical"], "n_real": counts["n_real"], "curve": counts["curve"],
                "components": list(res.components)}
    from p3p_classify.geometry.scenes import circumcircle
    from p3p_classify.research.camera_maps import count_cell
    origin, e1, e2 = sl.plane
    O = tuple(o + xs * d1 + ys * d2 for o, d1, d2 in zip(origin, e1, e2))
    n, status = count_cell(sl.points, O, circumcircle(*sl.points))
    return {"n_physical": n, "status": status}


def plot_borders(sl: Slice, ax, x_range, y_range, resolution: int = 500) -> None:
    """Draw the exact border curves' zero sets on ``ax`` (floats for drawing only).

    ``x_range``/``y_range``: (lo, hi), numbers as :func:`~p3p_classify.exact.rationals.to_rational` reads them.
    """
    import numpy as np
    (x0, x1), (y0, y1) = ([to_rational(v, f"{axis} range") for v in rng]
                          for rng, axis in ((x_range, "x"), (y_range, "y")))
    if not (x0 < x1 and y0 < y1):
        raise InputError("the ranges must have LO < HI on both axes")
    xs = np.linspace(float(x0), float(x1), resolution)
    ys = np.linspace(float(y0), float(y1), resolution)
    GX, GY = np.meshgrid(xs, ys)
    for f, _ in sl.borders:
        if str(f) in sl.artefacts:
            continue
        Z = np.zeros_like(GX)
        for (i, j), c in f.to_dict().items():
            Z = Z + float(c) * GX ** int(i) * GY ** int(j)
        if np.nanmin(Z) < 0 < np.nanmax(Z):
            ax.contour(GX, GY, Z, levels=[0], colors="white", linewidths=0.6, alpha=0.8)
