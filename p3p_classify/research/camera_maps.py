"""Camera-position maps: the number of physical solutions for the camera at each point of a grid
on a plane, over fixed rational world points A, B, C.

The camera O of a cell is a rational point; the cosines of its rays are irrational in general,
so a cell is never solved from rounded cosines.  Instead, with d_A = |O - A| etc. and the
rescaled unknowns xi = x d_C/d_A, eta = y d_C/d_B (a positive rescaling, so "physical" is
unchanged), d_C^2 p1 and d_C^2 p2 have rational coefficients (see
:mod:`p3p_classify.research.families`), and so does the quartic Res_eta in xi.  Each cell:

* ``curve``: a curve of solutions has physical points (O exactly on the circumcircle of A, B, C, for
  one): the physical count is infinite and left empty;
* ``certified``: the quartic's real roots are certified simple by interval Newton
  (:func:`~p3p_classify.exact.quartic.certified_real_roots`), and the signs of xi, eta and
  v at each are certified by balls that exclude 0 -- the count holds for the exact position;
  failing that, the exact number-field route (:mod:`p3p_classify.research.numberfield`, here over Q)
  counts the distinct physical solutions exactly and the cell is ``certified`` too unless
* ``border``: the exact position lies on a border of the map: a multiple solution (the danger
  cylinder, decided exactly, is one), a curve of solutions with no physical point (the camera in the
  plane of A, B, C at its orthocentre, for one: the count is the isolated physical solutions, exact;
  :mod:`p3p_classify.research.curves`), or the camera on a world point (count left empty).

>>> m = camera_map([(1, 0, 0), ("-3/5", "4/5", 0), ("-3/5", "-4/5", 0)], "z=1", (-2, 2), (-2, 2), 5)
>>> [row[4] for row in m.rows][:3]
['certified', 'certified', 'certified']
"""
from __future__ import annotations

from dataclasses import dataclass, field
from math import gcd, lcm
from numbers import Integral

from flint import arb, fmpq, fmpq_poly

from p3p_classify.errors import GeometryError, InputError
from p3p_classify.exact import linalg as la
from p3p_classify.exact.precision import precision
from p3p_classify.exact.quartic import certified_real_roots
from p3p_classify.exact.rationals import to_rational
from p3p_classify.table.formulas import camera_es, camera_es_in_eta, side_parameters

__all__ = ["camera_map", "CameraMap", "parse_plane", "world_triangle", "rational_plane", "MAX_CELLS"]

MAX_CELLS = 1_000_000
PREC = 160


def world_triangle(points) -> list[tuple]:
    """The world points A, B, C as exact rational 3-vectors (anything :func:`to_rational` reads).

    Raises InputError for bad numbers or shapes, GeometryError when A, B, C span no triangle.

    >>> world_triangle([(1, 0, 0), ("-3/5", "4/5", 0), (-0.5, "-0.8", "0")])[2]
    (-1/2, -4/5, 0)
    """
    try:
        pts = [tuple(to_rational(c, "world coordinate") for c in P) for P in points]
    except TypeError:                       # not iterable: a number where a point belongs
        raise InputError("give three world points A, B, C with three coordinates each") from None
    if len(pts) != 3 or any(len(P) != 3 for P in pts):
        raise InputError("give three world points A, B, C with three coordinates each")
    if la.cross(la.sub(pts[1], pts[0]), la.sub(pts[2], pts[0])) == (0, 0, 0):
        raise GeometryError("A, B and C are collinear (or coincide): no triangle")
    return pts


def rational_plane(plane, points) -> tuple:
    """(origin, e1, e2) exactly: ``plane`` is text for :func:`parse_plane` or three 3-vectors of numbers."""
    if isinstance(plane, str):
        return parse_plane(plane, points)
    try:
        vecs = [tuple(to_rational(c, "plane") for c in vec) for vec in plane]
    except TypeError:
        vecs = []
    if len(vecs) != 3 or any(len(v) != 3 for v in vecs):
        raise InputError("the plane is text ('z=H', 'triangle', ...) or (origin, e1, e2), three 3-vectors")
    if la.cross(vecs[1], vecs[2]) == (0, 0, 0):
        raise InputError("the two plane directions are parallel (or zero): they span no plane")
    return tuple(vecs)


def parse_plane(text: str, points) -> tuple:
    """(origin, e1, e2) of the plane: ``z=H`` (u = X, v = Y), ``triangle`` (origin A, e1 = B - A,
    e2 = n x e1 with n the normal), or ``PX,PY,PZ;D1X,D1Y,D1Z;D2X,D2Y,D2Z``."""
    text = text.strip()
    A, B, C = points
    if text.replace(" ", "").lower().startswith("z="):
        h = to_rational(text.split("=", 1)[1], "plane height")
        return (fmpq(0), fmpq(0), h), (fmpq(1), fmpq(0), fmpq(0)), (fmpq(0), fmpq(1), fmpq(0))
    if text.lower() == "triangle":
        n = la.cross(la.sub(B, A), la.sub(C, A))
        e1 = la.sub(B, A)
        return A, e1, la.cross(n, e1)
    rows = text.split(";")
    if len(rows) != 3:
        raise InputError("--plane is 'z=H', 'triangle' or 'PX,PY,PZ;D1X,D1Y,D1Z;D2X,D2Y,D2Z'")
    vecs = []
    for row, what in zip(rows, ("plane point", "first direction", "second direction")):
        vals = row.split(",")
        if len(vals) != 3:
            raise InputError(f"the {what} needs three coordinates, got {row!r}")
        vecs.append(tuple(to_rational(v, what) for v in vals))
    P, D1, D2 = vecs
    if la.cross(D1, D2) == (0, 0, 0):
        raise InputError("the two plane directions are parallel (or zero): they span no plane")
    return P, D1, D2


@dataclass
class CameraMap:
    """rows: [u, v, (X, Y, Z), n_physical or None, status] per cell, v-major (row j, column i)."""
    points: list
    plane: tuple
    u_values: list
    v_values: list
    rows: list = field(default_factory=list)

    def to_csv(self) -> str:
        out = ["u,v,X,Y,Z,n_physical,status"]
        for u, v, O, n, status in self.rows:
            out.append(f"{u},{v},{O[0]},{O[1]},{O[2]},{'' if n is None else n},{status}")
        return "\n".join(out) + "\n"

    def counts(self):
        n = len(self.u_values)
        return [[r[3] for r in self.rows[j * n:(j + 1) * n]] for j in range(len(self.v_values))]

    def plot(self, ax=None):
        """The map with the triangle's projection and the trace of the danger cylinder (matplotlib)."""
        try:                                # the backend is the caller's: inline in a notebook, Agg in the CLI
            import matplotlib.pyplot as plt
            from matplotlib.colors import BoundaryNorm, ListedColormap
        except ImportError:
            raise ImportError("plotting needs matplotlib: pip install 'p3p_classify[plot]'") from None
        import numpy as np
        if ax is None:
            _, ax = plt.subplots(figsize=(6, 5))
        data = np.array([[-1 if c is None else c for c in row] for row in self.counts()], dtype=float)
        top = int(max(data.max(), 0))
        cmap = ListedColormap(["black"] + list(plt.get_cmap("viridis", top + 1).colors))
        norm = BoundaryNorm(np.arange(-1.5, top + 1.5), cmap.N)
        us, vs = [float(u) for u in self.u_values], [float(v) for v in self.v_values]
        img = ax.imshow(data, origin="lower", cmap=cmap, norm=norm, aspect="auto",
                        extent=(us[0], us[-1], vs[0], vs[-1]), interpolation="nearest")
        ax.figure.colorbar(img, ax=ax, ticks=range(-1, top + 1)).set_label("physical solutions (-1: curve/undefined)")
        origin, e1, e2 = self.plane
        tri = [_plane_coordinates(P, origin, e1, e2) for P in self.points]
        ax.plot([t[0] for t in tri + tri[:1]], [t[1] for t in tri + tri[:1]], "w-", lw=1, label="triangle (projected)")
        # the trace of the danger cylinder: zero set of (squared distance to the axis - radius^2), drawn
        from p3p_classify.geometry.scenes import circumcircle
        centre, rho2, nrm = circumcircle(*self.points)
        gu, gv = np.meshgrid(np.linspace(us[0], us[-1], 400), np.linspace(vs[0], vs[-1], 400))
        f = [[float(c) for c in vec] for vec in (origin, e1, e2, centre, nrm)]
        o, a1, a2, ce, nn = (np.array(x) for x in f)
        W = o[None, None, :] + gu[..., None] * a1 + gv[..., None] * a2 - ce
        along = W @ nn / np.linalg.norm(nn)
        F = (W * W).sum(-1) - along ** 2 - float(rho2)
        ax.contour(gu, gv, F, levels=[0], colors="red", linewidths=1)
        ax.plot([], [], "r-", label="danger cylinder")
        ax.set_xlabel("u")
        ax.set_ylabel("v")
        ax.legend(loc="upper right", fontsize=7)
        ax.set_title("exact physical solution counts by camera position", fontsize=9)
        return ax


def _plane_coordinates(P, origin, e1, e2):
    """(u, v) of the orthogonal projection of P onto the plane, as floats (for drawing only)."""
    w = la.sub(P, origin)
    g11, g12, g22 = la.dot(e1, e1), la.dot(e1, e2), la.dot(e2, e2)
    b1, b2 = la.dot(w, e1), la.dot(w, e2)
    det = g11 * g22 - g12 * g12
    return float((b1 * g22 - b2 * g12) / det), float((g11 * b2 - g12 * b1) / det)


def _cell_context(points):
    A, B, C = points
    return (A, B, C, *side_parameters(A, B, C))


def count_cell(points, O, circle) -> tuple:
    """(n_physical or None, status) for the camera exactly at the rational point O."""
    A, B, C, a, b = _cell_context(points)
    if O in (A, B, C):
        return None, "border"
    centre, rho2, n = circle
    w = la.sub(O, centre)
    height = la.dot(w, n)
    axis2 = la.norm2(w) - height * height / la.norm2(n)
    on_cylinder = axis2 == rho2
    vA, vB, vC = la.sub(A, O), la.sub(B, O), la.sub(C, O)
    dA, dB, dC = la.norm2(vA), la.norm2(vB), la.norm2(vC)
    gAB, gBC, gAC = la.dot(vA, vB), la.dot(vB, vC), la.dot(vA, vC)
    if not on_cylinder:
        fast = _fast_count(a, b, dA, dB, dC, gAB, gBC, gAC)
        if fast is not None:
            return fast, "certified"
    counts = _exact_count(a, b, dA, dB, dC, gAB, gBC, gAC)    # exact: a PrecisionError only past a caller's cap
    if counts["curve"]:                     # a curve of solutions with physical points
        return None, "curve"
    if counts["curves"]:                    # only outside the physical region: the count stays finite
        return counts["n_physical"], "border"
    multiple = any(m > 1 for m in counts["multiplicities"])
    return counts["n_physical"], "border" if (multiple or on_cylinder) else "certified"


def _coefficients(a, b, dA, dB, dC, gAB, gBC, gAC):
    """(alpha2, alpha1, alpha0), (beta2, beta1, beta0) in Q[xi]: the rescaled p1, p2 as quadratics in eta."""
    zero = fmpq_poly([0])
    return tuple(tuple(c + zero for c in p) for p in camera_es_in_eta(a, b, dA, dB, dC, gAB, gBC, gAC, fmpq_poly([0, 1])))


def _fast_count(a, b, dA, dB, dC, gAB, gBC, gAC):
    (a2, a1, a0), (b2, b1, b0) = _coefficients(a, b, dA, dB, dC, gAB, gBC, gAC)
    Bs = a2 * b0 - a0 * b2          # first subresultant: A eta + B
    As = a2 * b1 - a1 * b2
    R = Bs * Bs - As * (a1 * b0 - a0 * b1)
    if R.degree() != 4:
        return None
    den = 1
    for c in R.coeffs():
        den = lcm(den, int(c.q))
    ints = [int(c * den) for c in R.coeffs()]
    g = gcd(*ints)
    coeffs = tuple(c // g for c in reversed(ints))
    roots = certified_real_roots(coeffs, PREC)
    if roots is None:
        return None
    n = 0
    with precision(PREC):
        for enclosure, _ in roots:
            xi = enclosure
            den_b = _ball(As, xi)
            if den_b.contains(0):
                return None
            eta = -_ball(Bs, xi) / den_b
            v = dA * xi * xi + dB * eta * eta - 2 * gAB * xi * eta
            for val in (xi, eta, v):
                if val.contains(0):
                    return None
            if xi > 0 and eta > 0 and v > 0:
                n += 1
    return n


def _ball(poly: fmpq_poly, x: arb) -> arb:
    total = arb(0)
    for c in reversed(poly.coeffs()):
        total = total * x + arb(c)
    return total


def _exact_count(a, b, dA, dB, dC, gAB, gBC, gAC) -> dict:
    from p3p_classify.research.curves import solution_counts
    from p3p_classify.research.numberfield import TXY, NumberField
    _, x, y = TXY.gens()
    P1, P2, V = camera_es(a, b, dA, dB, dC, gAB, gBC, gAC, x, y)
    return solution_counts(NumberField.rational(0), P1, P2, V, ("xi", "eta"))


def _row(args):
    points, plane, us, v, circle = args
    origin, e1, e2 = plane
    out = []
    for u in us:
        O = tuple(o + u * d1 + v * d2 for o, d1, d2 in zip(origin, e1, e2))
        n, status = count_cell(points, O, circle)
        out.append((u, v, O, n, status))
    return out


def camera_map(points, plane, u_range, v_range, n: int, workers: int = 1, progress=None, mapper=None) -> CameraMap:
    """Exact physical counts for the camera on an n x n grid of the plane (see the module docstring).

    ``plane``: text for :func:`parse_plane` or (origin, e1, e2); ``u_range``/``v_range``: (lo, hi).
    ``mapper``: an ordered ``map(fn, rows)`` used instead of ``workers`` (``--scheduler``:
    :func:`p3p_classify.io.runner.scheduler_map`).
    """
    from p3p_classify.geometry.scenes import circumcircle
    from p3p_classify.research.maps import grid
    pts = world_triangle(points)
    if isinstance(n, bool) or not isinstance(n, Integral):
        raise InputError(f"the grid size n must be an integer, got {n!r}")
    n = int(n)
    if n < 2:
        raise InputError(f"a grid needs at least 2 points per side, got {n}")
    if n * n > MAX_CELLS:
        raise InputError(f"a {n} x {n} grid has {n * n} cells, more than {MAX_CELLS}; "
                         "split the range into several maps")
    pl = rational_plane(plane, pts)
    u0, u1 = (to_rational(v, "u range") for v in u_range)
    v0, v1 = (to_rational(v, "v range") for v in v_range)
    if not (u0 < u1 and v0 < v1):
        raise InputError("the ranges must have U0 < U1 and V0 < V1: the grid would contain no camera position")
    us, vs = grid(u0, u1, n), grid(v0, v1, n)
    circle = circumcircle(*pts)
    out = CameraMap(pts, pl, us, vs)
    tasks = [(pts, pl, us, v, circle) for v in vs]
    if workers > 1 or mapper is not None:
        from p3p_classify.io.runner import ordered_map
        for j, rows in enumerate(mapper(_row, tasks) if mapper else ordered_map(_row, tasks, workers=workers)):
            out.rows.extend(rows)
            if progress:
                progress(j + 1, n)
    else:
        for j, task in enumerate(tasks):
            out.rows.extend(_row(task))
            if progress:
                progress(j + 1, n)
    return out
