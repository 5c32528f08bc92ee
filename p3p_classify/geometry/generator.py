"""Exact scene generator: fully rational P3P scenes with known ground truth.

Every scene is built in the camera frame from rational unit bearings (inverse
stereographic projection of rational points) and rational depths, then moved to the
world by a rational rotation (Cayley transform of a rational vector) and a rational
translation, so world points, bearings, the true pose and the true depths are all
exact rationals.  Kinds:

* ``generic``: random forward-facing bearings and depths;
* ``danger-cylinder``: the camera exactly on the cylinder through A, B, C
  perpendicular to their plane; the true solution is a double solution of ES.  The
  world triangle is inscribed in a circle with rational chords from the camera's
  foot, and the height h is chosen so that every |OA|, |OB|, |OC| is rational;
* ``circumcircle``: h = 0 in that construction, the camera on the circumcircle itself
  (coplanar rays and a curve of solutions, reported as not isolated);
* one kind per degenerate stratum of the table that a real scene can reach (see
  :data:`STRATA`): bearing constraints are built in (orthogonal or coplanar
  bearings from the columns of a rational rotation), and the remaining conditions
  on the depth ratios x = X/Z, y = Y/Z are solved exactly for rational roots;
  ``a0=0`` has its own construction (:func:`_a0`: the angle AOB equals the angle ACB);
* ``perturb=eps`` moves C along its ray by the factor 1 + eps, giving exact scenes at
  a chosen distance from any of these strata (near-degenerate families).

Candidates that are not fair samples of their kind are rejected (:func:`_faithful`): two
parallel bearings, an unintended curve of solutions or unintended coplanar rays, and for
``generic`` and ``danger-cylinder`` any vanishing condition of the table.

A record is ``{"kind", "world": 4 points, "bearings": 4 rational unit bearings,
"truth": {"R", "t", "depths", "params", "components", "infinite", "solutions", "true_index"}}``
with every number an exact rational string ("n/d"); ``solutions`` lists the physical
solutions in pose order (by |OA|, then |OB|, as ``pose-batch`` sorts them) and
``true_index`` points at the true one.  ``pose-batch`` reads these lines directly.
:func:`scenes` gives n of them, and with a ``mapper`` (``generate --scheduler``) solves them
elsewhere while the random draws stay in order here: the same records.

Strata without a fully rational real scene are listed in :data:`UNREACHABLE` with the
reason.

>>> import random
>>> sc = generate("generic", random.Random(0))
>>> sc["kind"], len(sc["world"]), sc["truth"]["true_index"] is not None
('generic', 4, True)
"""
from __future__ import annotations

import random as _random
from typing import NamedTuple

from flint import fmpq, fmpq_mpoly_ctx, fmpq_poly

from p3p_classify.exact import linalg as la
from p3p_classify.exact.decimal import ball_to_decimal
from p3p_classify.table.decomposition import CONDITIONS
from p3p_classify.geometry.scenes import (GeometryError, danger_cylinder_distance, near_unit, rational_sqrt, scene,
                                         unit_from_stereo)
from p3p_classify.exact.rationals import to_rational
from p3p_classify.errors import InternalError
from p3p_classify.table.polynomials import condition_value, full_polynomial
from p3p_classify.table.formulas import cosine_parameters, v_value
from p3p_classify.engine.points import exact_form

__all__ = ["generate", "scenes", "cayley", "KINDS", "CURVE_KINDS", "STRATA", "RIGHT_ANGLES", "UNREACHABLE",
           "GenerationFailed"]


class GenerationFailed(RuntimeError):
    """No scene of this kind was found within the attempt budget."""


def _rat(rng, lo, hi, den=12) -> fmpq:
    return fmpq(rng.randint(int(lo * den), int(hi * den)), den)


def cayley(w) -> tuple:
    """The rational rotation ((1-|w|^2) I + 2 w w^T + 2 [w]x) / (1 + |w|^2)."""
    a, b, c = w
    n = a * a + b * b + c * c
    skew = ((0, -c, b), (c, 0, -a), (-b, a, 0))
    return tuple(tuple(((1 - n) * (i == j) + 2 * w[i] * w[j] + 2 * skew[i][j]) / (1 + n) for j in range(3))
                 for i in range(3))


def _cos_sin(rng) -> tuple:
    s = _rat(rng, -3, 3, 7)
    return (1 - s * s) / (1 + s * s), 2 * s / (1 + s * s)


def _random_rotation(rng):
    return cayley(tuple(_rat(rng, -1, 1, 10) for _ in range(3)))


def _forward(rng):
    return unit_from_stereo(_rat(rng, -0.4, 0.4, 20), _rat(rng, -0.4, 0.4, 20))


# ---- bearing constructions (camera frame, before the final view rotation) -------------------------

def _b_random(rng):
    return [_forward(rng) for _ in range(3)]


def _frame(rng):
    return la.transpose(_random_rotation(rng))   # rows = orthonormal rational columns


def _in_plane(c2, c3, rng):
    co, si = _cos_sin(rng)
    return la.add(la.scale(co, c2), la.scale(si, c3))


def _b_r0(rng):          # u_A . u_B = 0
    c1, c2, c3 = _frame(rng)
    return [c1, _in_plane(c2, c3, rng), _forward(rng)]


def _b_pr0(rng):         # u_B orthogonal to u_A and u_C
    c1, c2, c3 = _frame(rng)
    return [_in_plane(c2, c3, rng), c1, _in_plane(c2, c3, rng)]


def _b_coplanar(rng):
    c1, c2, _ = _frame(rng)
    return [_in_plane(c1, c2, rng) for _ in range(3)]


# kind -> (bearing construction, conditions on the depth ratios that must vanish)
STRATA = {
    "K=0": (_b_random, ("K",)),
    "a0=0": (_b_random, ("a0",)),
    "K=0,a0=0": (_b_random, ("K", "a0")),
    "r=0,a+b=1": (_b_r0, ("ab1",)),
    "r=0,a+b=1,I8=0": (_b_r0, ("ab1", "I8")),
    "p=r=0": (_b_pr0, ()),
    "p=r=0,a+b=1": (_b_pr0, ("ab1",)),
    "coplanar rays": (_b_coplanar, ()),
    "coplanar rays,K=0": (_b_coplanar, ("K",)),
}

#: kind -> the angles its bearing construction makes right (90 degrees): no field of view of 90 degrees
#: or less holds two rational unit bearings at a right angle (each would lie exactly 45 degrees off the
#: axis, and cos 45 = sqrt(2)/2 is irrational)
RIGHT_ANGLES = {kind: {_b_r0: ("AOB",), _b_pr0: ("AOB", "BOC")}[build]
                for kind, (build, _) in STRATA.items() if build in (_b_r0, _b_pr0)}

UNREACHABLE = {
    "seed I0=0": "the Gram determinant of unit rays with I0 = 0 is 3/4, not a rational square, so no "
                 "rational unit bearings exist there (det of a rational matrix is rational)",
    "b=0 (TS14, TS16, TS17, TS18)": "b = |AC|^2/|AB|^2 = 0 means A = C: not a scene",
    "Z: a=0,b=1 (TS19)": "a = |BC|^2/|AB|^2 = 0 means B = C: not a scene",
    "M (TS3)": "a and b are then fixed by the bearings, so the depth ratios are the roots of TS3x: rational "
               "only on a further surface in the bearings; the exact search finds no rational unit bearings on it",
    "M,I6=0 (TS6)": "as for TS3, plus the bearing condition I6 = 0",
    "p=q=0": "like p=r=0, reachable by the same construction, but not a separate stratum of the table",
}

KINDS = ("generic", "danger-cylinder", "circumcircle") + tuple(STRATA)

# kinds whose scenes are a curve of solutions (no isolated true pose)
CURVE_KINDS = ("circumcircle", "coplanar rays,K=0")

_XY = fmpq_mpoly_ctx.get(("x", "y"), "lex")


def _depth_condition(name, p, q, r):
    """The condition ``name`` at a = (y^2+1-py)/v, b = (x^2+1-qx)/v, times v^deg: a polynomial in x, y."""
    x, y = _XY.gens()
    an, bn, v = y * y + 1 - p * y, x * x + 1 - q * x, v_value(x, y, r)
    terms = full_polynomial(name).to_dict()
    deg = max(e[3] + e[4] for e in terms)
    out = _XY.from_dict({})
    for e, c in terms.items():
        out += fmpq(c) * p ** e[0] * q ** e[1] * r ** e[2] * an ** e[3] * bn ** e[4] * v ** (deg - e[3] - e[4])
    return out


def _univariate(mpoly, var):
    dense = {}
    for exps, c in mpoly.to_dict().items():
        dense[exps[var]] = dense.get(exps[var], 0) + c
    return fmpq_poly([dense.get(i, 0) for i in range(max(dense, default=0) + 1)])


def _positive_rational_roots(poly: fmpq_poly):
    if poly == 0 or poly.degree() < 1:
        return []
    return sorted(v for v in {-f[0] / f[1] for f, _ in poly.factor()[1] if f.degree() == 1} if v > 0)


def _depth_ratios(conds, p, q, r, rng):
    """Rational x, y > 0 with all ``conds`` vanishing, or None."""
    polys = [_depth_condition(c, p, q, r) for c in conds]
    if not polys:
        return _rat(rng, 0.3, 3), _rat(rng, 0.3, 3)
    x, y = _XY.gens()
    if len(polys) == 1:
        # fix one ratio at random and solve for the other (the condition may not involve y at all)
        fixed = _rat(rng, 0.3, 3)
        ys = _positive_rational_roots(_univariate(polys[0].subs({"x": fixed}), 1))
        if ys:
            return fixed, rng.choice(ys)
        xs = _positive_rational_roots(_univariate(polys[0].subs({"y": fixed}), 0))
        return (rng.choice(xs), fixed) if xs else None
    res = polys[0].resultant(polys[1], "y")
    for x0 in (v for v in _positive_rational_roots(_univariate(res, 0)) if v > 0):
        g = _univariate(polys[0].subs({"x": x0}), 1).gcd(_univariate(polys[1].subs({"x": x0}), 1))
        if all(_univariate(pp.subs({"x": x0}), 1) == 0 for pp in polys[2:]) or len(polys) == 2:
            ys = [v for v in _positive_rational_roots(g) if v > 0]
            if ys:
                return x0, ys[0]
    return None


def _view_rotation(units):
    """A rational rotation taking (nearly) the mean bearing direction to the optical axis +z."""
    n = _approx_unit(la.add(la.add(units[0], units[1]), units[2]))
    w = la.sub(n, (0, 0, 1))
    if la.norm2(w) == 0:
        return la.identity(fmpq(1))
    # the Householder reflection H swaps n and e_z; composed with the x <-> y swap it is a rotation
    H = tuple(tuple((i == j) - 2 * w[i] * w[j] / la.norm2(w) for j in range(3)) for i in range(3))
    return la.matmul(((0, 1, 0), (1, 0, 0), (0, 0, 1)), H)


def _approx_unit(m):
    """A rational unit vector close to m/|m| (inverse stereographic projection)."""
    return near_unit(m, 3)[0]


class _Draft(NamedTuple):
    """One attempt after its last random draw: what :func:`_complete` needs (no generator state)."""
    kind: str
    units: list
    depths: list
    R: tuple
    t: tuple
    perturb: object
    extra: dict | None


def _finish(kind, units, depths, rng, perturb=None, extra=None):
    """Camera-frame bearings + depths -> the attempt's last random draws (D, the pose): a :class:`_Draft`."""
    V = _view_rotation(units[:3])
    units = [la.matvec(V, u) for u in units]
    if any(u[2] <= 0 for u in units):
        return None
    depths = list(depths)
    if perturb is not None:
        depths[2] = depths[2] * (1 + fmpq(perturb))
    if len(units) == 3:                                  # fourth point D, generic
        units.append(_forward(rng))
        depths.append(_rat(rng, 2, 8))
    R = _random_rotation(rng)
    t = tuple(_rat(rng, -2, 2, 8) for _ in range(3))
    return _Draft(kind, units, depths, R, t, perturb, extra)


def _complete(draft: _Draft):
    """A draft -> world scene with exact truth and all exact solutions, or None (not a fair sample).

    Uses no random numbers, so it may run anywhere, in any order (``scenes(..., mapper=...)``)."""
    kind, units, depths, R, t, perturb, extra = draft
    cam = [la.scale(d, u) for d, u in zip(depths, units)]
    Rt = la.transpose(R)
    world = [la.matvec(Rt, la.sub(P, t)) for P in cam]
    try:
        sc = scene(world, units)
    except GeometryError:
        return None
    if not _faithful(kind, sc):
        return None
    from p3p_classify.geometry.pose import solve_scene
    res = solve_scene(sc)
    if res.infinite and kind not in CURVE_KINDS:
        return None                          # fell onto a curve stratum: not a scene of this kind
    truth = None
    for i, pose in enumerate(res.poses):
        if pose.exact and pose.R == R and la.sub(pose.t, t) == (0, 0, 0):
            truth = i
    if not res.infinite and truth is None:
        raise InternalError(f"generated {kind} scene does not recover its true pose")
    truth_rec = {"R": [[str(c) for c in row] for row in R], "t": [str(c) for c in t],
                 "depths": [str(d) for d in depths[:3]],
                 "params": dict(zip("pqrab", (str(v) for v in sc.params))),
                 "components": res.result.components, "infinite": res.infinite,
                 "solutions": [_exact_solution(pose.solution) for pose in res.poses],   # in pose order
                 "true_index": truth}
    O = la.matvec(Rt, la.scale(-1, t))                  # camera centre in the world
    dist = danger_cylinder_distance(*world[:3], O)
    truth_rec["danger_cylinder_distance"] = ball_to_decimal(dist, 12)     # exactly "0" on the cylinder
    if perturb is not None:
        truth_rec["perturb"] = str(perturb)
        if kind in STRATA:   # how far the perturbed parameters are from the stratum
            truth_rec["stratum_values"] = {c: str(condition_value(c, sc.params)) for c in STRATA[kind][1]}
    if extra:
        truth_rec.update(extra)
    rec = {"kind": kind, "world": [[str(c) for c in P] for P in world],
           "bearings": [[str(c) for c in u] for u in units], "truth": truth_rec}
    return rec


def _faithful(kind, sc) -> bool:
    """Is the scene a fair sample of its kind, not of a deeper degenerate stratum by accident?

    No kind wants two bearings on one line (the camera on the line through two points);
    ``generic`` and ``danger-cylinder`` scenes satisfy no condition of the table, and only
    the coplanar kinds (and the circumcircle) have coplanar rays.
    """
    if any("parallel" in f for f in sc.flags):
        return False
    if kind in ("generic", "danger-cylinder"):
        return not any(condition_value(n, sc.params) == 0 for n in CONDITIONS)
    if kind in STRATA and "coplanar" not in kind:
        return condition_value("G", sc.params) != 0
    return True


def _exact_solution(pt) -> dict:
    """A rational coordinate as "n/d"; an irrational one as its polynomial and isolating interval."""
    form = lambda num: str(num.rational) if num.rational is not None else exact_form(num)  # noqa: E731
    return {"x": form(pt.x), "y": form(pt.y), "multiplicity": pt.multiplicity}


def _stratum(kind, rng, perturb):
    build, conds = STRATA[kind]
    units = build(rng)
    p, q, r = cosine_parameters(*units[:3])
    ratios = _depth_ratios(conds, p, q, r, rng)
    if ratios is None:
        return None
    z = _rat(rng, 2, 8)
    return _finish(kind, units, (ratios[0] * z, ratios[1] * z, z), rng, perturb)


def _a0(rng, perturb):
    """a0 = (a + b - 1)^2 - r^2 a b = 0: the angle AOB equals the angle ACB of the world triangle.

    In the camera frame A = X u_A, B = Y u_B with rational cos and sin of the angle AOB and |AB|
    rational; C is the camera centre O rotated about the line AB (Cayley rotation about B - A),
    so the triangle ABC is congruent to ABO and sees AB at the same angle.  The rotation
    parameter makes |OC| rational, so u_C is a rational unit vector.
    """
    c1, c2, _ = _frame(rng)
    co, si = _cos_sin(rng)
    si = abs(si)
    if co * si == 0:
        return None
    uA, uB = c1, la.add(la.scale(co, c1), la.scale(si, c2))
    Y, m = _rat(rng, 2, 8), _rat(rng, 0.2, 0.9, 20)
    X = Y * co + Y * si * (1 - m * m) / (2 * m)           # then |AB| = Y sin (1 + m^2) / (2 m)
    if X <= 0:
        return None
    c = Y * si * (1 + m * m) / (2 * m)
    n = _rat(rng, 0.2, 0.9, 20)
    w = la.scale((1 - n * n) / (2 * n * c), la.sub(la.scale(Y, uB), la.scale(X, uA)))   # |w| = (1 - n^2) / (2 n)
    PA = la.scale(X, uA)
    C = la.sub(PA, la.matvec(cayley(w), PA))               # O = 0 rotated about the line AB
    Z = rational_sqrt(la.norm2(C))
    if not Z:
        raise InternalError("a0 construction lost rationality")
    return _finish("a0=0", [uA, uB, la.scale(1 / Z, C)], (X, Y, Z), rng, perturb)


def _generic(rng, perturb):
    return _finish("generic", _b_random(rng), [_rat(rng, 2, 10) for _ in range(3)], rng, perturb)


def _cylinder_heights(limit: int = 24):
    """(lambda, [m, ...]) with 1 + lambda^2 and s(m)^2 + lambda^2 rational squares, s(m) = 2m/(1+m^2).

    lambda = h / (2 rho) is the camera height over the circle diameter; each m is the
    half-angle parameter of a circle point whose distance from the camera is rational.
    Found by exact search over small fractions (the conditions define elliptic curves, so
    a rational parametrisation is not available).
    """
    fracs = sorted({fmpq(i, j) for i in range(1, limit + 1) for j in range(1, limit + 1) if i < j})
    out = []
    for k in fracs[:200]:
        lam = (1 - k * k) / (2 * k)          # 1 + lam^2 = ((1 + k^2) / (2k))^2
        ms = [m for m in fracs if rational_sqrt((2 * m / (1 + m * m)) ** 2 + lam * lam) is not None]
        if len(ms) >= 2:                       # with the antipode: three orbits, no mirror symmetry
            out.append((lam, ms))
    return out


_HEIGHTS = None


def _cylinder(kind, rng, perturb, on_circle: bool):
    """Camera foot F = (rho, 0, 0) on the circle |X| = rho of z = 0; camera O = (rho, 0, h).

    The circle point at angle 2 delta is at chord 2 rho |sin delta| from F, rational with
    (cos, sin)(delta) rational; the antipode (-rho, 0) is at chord 2 rho.  h = 2 rho lambda
    from :func:`_cylinder_heights` makes |OP| rational for the antipode and for the points
    of the listed m (at +-2 delta).  ``on_circle`` takes h = 0: O on the circumcircle.
    """
    global _HEIGHTS
    rho = _rat(rng, 1, 4, 4)
    if on_circle:
        lam, ms = fmpq(0), [_rat(rng, 0.05, 0.95, 20) for _ in range(3)]
    else:
        if _HEIGHTS is None:
            _HEIGHTS = _cylinder_heights()
        lam, ms = rng.choice(_HEIGHTS)
    # one point per orbit {+2 delta, -2 delta}: a mirror-symmetric triangle would make the
    # true solution triple rather than double
    orbits = [[(-rho, fmpq(0), fmpq(0))]]
    for m in ms:
        co, si = (1 - m * m) / (1 + m * m), 2 * m / (1 + m * m)
        c2, s2 = co * co - si * si, 2 * co * si
        orbits.append([(rho * c2, rho * s2, fmpq(0)), (rho * c2, -rho * s2, fmpq(0))])
    orbits = [o for o in orbits if (rho, 0, 0) not in o]
    if len(orbits) < 3:
        return None
    pts = [rng.choice(o) for o in rng.sample(orbits, 3)]
    O = (rho, fmpq(0), 2 * rho * lam)
    rel = [la.sub(P, O) for P in pts]
    depths = [rational_sqrt(la.norm2(v)) for v in rel]
    if any(d is None for d in depths):
        raise InternalError("cylinder construction lost rationality")
    units = [la.scale(1 / d, v) for d, v in zip(depths, rel)]
    return _finish(kind, units, depths, rng, perturb, {"cylinder": {"radius": str(rho), "height": str(O[2])}})


def _danger(rng, perturb):
    return _cylinder("danger-cylinder", rng, perturb, on_circle=False)


def _check(kind: str, perturb):
    if perturb is not None:
        perturb = fmpq(perturb) if isinstance(perturb, (int, fmpq)) else to_rational(perturb, "perturb")
        if perturb <= -1:
            raise ValueError(f"perturb must be > -1 (C moves to depth (1 + perturb) |OC|), got {perturb}")
    if kind not in KINDS:
        raise ValueError(f"unknown kind {kind!r}; choose from {', '.join(KINDS)}"
                         + (f" ({kind}: {UNREACHABLE[kind]})" if kind in UNREACHABLE else ""))
    return perturb


def _draw(kind, rng, perturb):
    """One attempt's random draws: a :class:`_Draft`, or None (rejected before its last draw)."""
    if kind == "generic":
        return _generic(rng, perturb)
    if kind == "danger-cylinder":
        return _danger(rng, perturb)
    if kind == "circumcircle":
        return _cylinder("circumcircle", rng, perturb, on_circle=True)
    if kind == "a0=0":
        return _a0(rng, perturb)
    return _stratum(kind, rng, perturb)


def _complete_chunk(drafts) -> list:
    """Worker: the records (or None) of a chunk of drafts (None: an attempt rejected while drawing)."""
    return [None if d is None else _complete(d) for d in drafts]


def _stream(kind, rng, perturb, n, attempts, mapper, chunk):
    """``n`` records: the attempts are drawn here, in order, ``chunk`` at a time, completed by
    ``mapper(_complete_chunk, chunks)`` (an ordered map) and taken in order, so the records are the
    ones the one-by-one loop finds; attempts drawn ahead of the last record are simply dropped.
    ``attempts`` failures in a row end with :class:`GenerationFailed`."""
    if attempts < 1:
        raise GenerationFailed(f"no {kind} scene found in {attempts} attempts")
    failure = []

    def chunks():
        while True:
            block = []
            try:
                while len(block) < chunk:
                    block.append(_draw(kind, rng, perturb))
            except Exception as e:              # raised in its turn, after the attempts before it
                failure.append(e)
                if block:
                    yield block
                return
            yield block
    if n < 1:
        return
    done = misses = 0
    for recs in mapper(_complete_chunk, chunks()):
        for rec in recs:
            if rec is None:
                misses += 1
                if misses == attempts:
                    raise GenerationFailed(f"no {kind} scene found in {attempts} attempts")
                continue
            yield rec
            done, misses = done + 1, 0
            if done == n:
                return
    raise failure[0]


def generate(kind: str, rng: _random.Random | None = None, perturb=None, attempts: int = 2000) -> dict:
    """One exact scene of ``kind`` (see :data:`KINDS`) with its exact solutions and true pose index."""
    rng = rng or _random.Random()
    perturb = _check(kind, perturb)
    return next(_stream(kind, rng, perturb, 1, attempts, map, 1))


def scenes(kind: str, n: int, rng: _random.Random | None = None, perturb=None, attempts: int = 2000,
           mapper=None, chunk: int = 64):
    """``n`` scenes of ``kind``, lazily: the records of ``n`` calls of :func:`generate` with ``rng``.

    ``mapper``: an ordered ``map(fn, chunks)`` (``--scheduler``: :func:`p3p_classify.io.runner.scheduler_map`)
    that completes ``chunk`` attempts per call elsewhere (the exact solve); the random draws stay
    here, in order, so the records are the same bytes; ``rng`` is then drawn past the last record.
    """
    rng = rng or _random.Random()
    perturb = _check(kind, perturb)
    if mapper is None:
        for _ in range(n):
            yield generate(kind, rng, perturb, attempts)
        return
    yield from _stream(kind, rng, perturb, n, attempts, mapper, chunk)
