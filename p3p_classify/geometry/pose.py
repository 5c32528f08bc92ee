"""Solutions of ES -> camera poses, and fourth-point selection.

For a physical solution (x, y): Z = c'/sqrt(v) with v = x^2 + y^2 - r x y, X = x Z,
Y = y Z are the distances |OA|, |OB|, |OC|; the camera-frame points are
P_i = depth_i * u_i (u_i the unit bearings).  The rotation is the unique linear map
sending the world triangle frame [B-A, C-A, (B-A)x(C-A)] to the camera one (the two
triangles are congruent, so it is a rotation), and t = P_A - R A:
``x_cam = R X_world + t`` as in OpenCV and PoseLib.  All of it is exact rational
arithmetic when the depths and unit bearings are rational (scenes from
:mod:`p3p_classify.geometry.generator`), and certified ball arithmetic otherwise.

>>> from p3p_classify.geometry.scenes import scene
>>> s = scene([[0, 0, 4], [3, 0, 4], [0, 3, 4], [1, 2, 3]], [[0, 0, 1], [3, 0, 4], [0, 3, 4], [1, 2, 3]])
>>> res = solve_scene(s)                  # camera at the origin, R = I, t = 0
>>> [pose.depths[:3] for pose in res.poses]
[(4, 7/5, 5), (4, 5, 7/5), (4, 5, 5)]
>>> res.selected, res.poses[2].R == ((1, 0, 0), (0, 1, 0), (0, 0, 1)), res.poses[2].multiplicity
(2, True, 2)
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cmp_to_key

from flint import acb, arb, fmpq, fmpq_mat, fmpq_poly

from p3p_classify.errors import InternalError
from p3p_classify.exact import linalg as la
from p3p_classify.exact.algebraic import AlgebraicNumber, compare_real, factor_over_q, primitive, select_root
from p3p_classify.exact.decimal import ball_to_decimal, rational_digits
from p3p_classify.exact.precision import (BASE_PREC, accuracy_bits, bits_for_digits, check_precision, next_precision,
                                         precision, working_precision)
from p3p_classify.geometry.fourth_point import select
from p3p_classify.geometry.scenes import Scene, rational_sqrt
from p3p_classify.engine.solve import SolveResult, solve_point
from p3p_classify.table.formulas import v_value

__all__ = ["Pose", "SceneResult", "solve_scene", "poses_from", "rodrigues"]


def _decimal(value, digits: int) -> str:
    if isinstance(value, fmpq):
        return rational_digits(value, digits)
    if value.contains(0) and not value.rad() == 0:
        # only absolute accuracy (see _tight): the midpoint's digits would be noise
        return f"0E-{digits + 3}"
    return ball_to_decimal(value, digits)


def _tight(values, digits: int) -> bool:
    """Are all balls tight enough for ``digits`` correct significant digits (or exact)?"""
    need, tiny = accuracy_bits(digits), None
    for v in values:
        if isinstance(v, fmpq):
            continue
        if not v.is_finite():
            return False
        # the shared rule for printing a midpoint (accuracy_bits), or, for a value near 0, an absolute
        # radius below 10^-(digits+3) (what _decimal prints as 0E-(digits+3))
        if v.rel_accuracy_bits() < need:
            tiny = tiny if tiny is not None else arb(2) ** -bits_for_digits(digits + 3)
            if not v.rad() < tiny:
                return False
    return True


@dataclass
class Pose:
    """One camera pose explaining the scene: ``x_cam = R X_world + t``.

    Entries are fmpq when ``exact``, else certified arb balls at the precision used.
    """
    R: tuple
    t: tuple
    depths: tuple                 # |OA|, |OB|, |OC| (and |OD| if a fourth point was given)
    camera_points: tuple
    exact: bool
    solution: object              # the Point (x, y) of ES
    multiplicity: int | None = None

    def as_dict(self, digits: int = 30, rationals: bool = False) -> dict:
        """R, t, depths (A, B, C) as decimals of ``digits`` significant digits, multiplicity, exact.

        ``rationals``: exact entries as exact rationals "n/d" instead (``pose-batch --exact``, datasets).
        """
        def text(v):
            if isinstance(v, fmpq):
                return str(v) if rationals else rational_digits(v, digits)
            return _decimal(v, digits)
        return {"R": [[text(v) for v in row] for row in self.R],
                "t": [text(v) for v in self.t],
                "depths": [text(v) for v in self.depths[:3]],
                "multiplicity": self.multiplicity, "exact": self.exact}

    def numpy(self):
        """(R, t) as float64 numpy arrays (3x3 and 3,)."""
        import numpy as np
        return (np.array([[float(v) if isinstance(v, fmpq) else float(v.mid()) for v in row] for row in self.R]),
                np.array([float(v) if isinstance(v, fmpq) else float(v.mid()) for v in self.t]))

    def to_opencv(self):
        """(rvec, tvec) as OpenCV uses them: Rodrigues vector and translation, float64 (3, 1)."""
        R, t = self.numpy()
        return rodrigues(R).reshape(3, 1), t.reshape(3, 1)

    def to_poselib(self):
        """PoseLib-style (R, t); a ``poselib.CameraPose`` if poselib is installed."""
        R, t = self.numpy()
        try:
            import poselib
        except ImportError:
            return R, t
        pose = poselib.CameraPose()
        pose.R, pose.t = R, t
        return pose


def rodrigues(R):
    """Rotation matrix -> rotation vector (axis * angle), as cv2.Rodrigues, in float64.

    The angle is atan2(|w|/2, (tr R - 1)/2) with w the skew part (well conditioned at every
    angle); near pi the axis comes from the symmetric part, (R + R^T)/2 = cos I + (1 - cos) n n^T.
    """
    import numpy as np
    R = np.asarray(R, dtype=float)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    sin, cos = np.linalg.norm(w) / 2, (np.trace(R) - 1) / 2
    angle = math.atan2(sin, cos)
    if sin < 1e-300:
        if cos > 0:
            return np.zeros(3)                       # the identity
    elif cos > -0.9:
        return w * (angle / (2 * sin))
    B = ((R + R.T) / 2 - cos * np.eye(3)) / (1 - cos)  # n n^T
    k = int(np.argmax(np.diag(B)))
    axis = B[:, k] / math.sqrt(B[k, k])
    if np.dot(axis, w) < 0:
        axis = -axis
    return axis / np.linalg.norm(axis) * angle


_UNSET = object()        # not computed yet (None is a value: no rational camera points)


class _Frame:
    """What every pose of one scene shares, computed once per scene (and per precision for balls).

    The inverse of the world triangle frame [B-A, C-A, (B-A)x(C-A)] (exact), the scaled unit
    bearings of :meth:`Scene.scaled_units` and sqrt(N) when rational, and, per working precision,
    the unit bearings and the frame's entries as balls: the very balls the pose's products would
    convert them to (an fmpq times an arb is rounded to the working precision first), so a pose
    computed through a frame is bit for bit the pose computed without one.
    """

    __slots__ = ("scene", "Mw", "c2", "_AD", "_scaled", "_root_N", "_balls")

    def __init__(self, s: Scene):
        self.scene = s
        A, B, C = s.world[:3]
        eb, ec = la.sub(B, A), la.sub(C, A)
        n = la.cross(eb, ec)
        self.c2 = la.norm2(eb)          # c'^2 = |AB|^2 (Scene.c2)
        # an exact rational matrix in flint: one C call instead of dozens of fmpq operations
        self.Mw = fmpq_mat(3, 3, [eb[0], ec[0], n[0], eb[1], ec[1], n[1], eb[2], ec[2], n[2]]).inv()
        self._AD = self._scaled = self._root_N = _UNSET
        self._balls = {}

    def AD(self):
        """The columns A (and D - A): R A gives t = P_A - R A, R (D - A) gives R D + t = R (D - A) + P_A."""
        if self._AD is _UNSET:
            s = self.scene
            A = s.world[0]
            cols = (A, la.sub(s.world[3], A)) if s.has_fourth_point else (A,)
            self._AD = fmpq_mat(3, len(cols), [c[i] for i in range(3) for c in cols])
        return self._AD

    def scaled_units(self):
        if self._scaled is _UNSET:
            self._scaled = self.scene.scaled_units()
        return self._scaled

    def root_N(self):
        """sqrt(N) (N of :meth:`scaled_units`) when rational, else None."""
        if self._root_N is _UNSET:
            self._root_N = rational_sqrt(self.scaled_units()[1])
        return self._root_N

    def balls(self, prec: int):
        """(unit bearings A, B, C, Mw, A, D) with every entry an arb at ``prec`` (call within precision(prec))."""
        got = self._balls.get(prec)
        if got is None:
            s = self.scene
            vec = lambda v: (arb(v[0]), arb(v[1]), arb(v[2]))               # noqa: E731 - an arb stays itself
            units = tuple(vec(s.unit_bearing(i, prec)) for i in range(3))
            e = self.Mw.entries()
            got = (units, (vec(e[0:3]), vec(e[3:6]), vec(e[6:9])), vec(s.world[0]),
                   vec(s.world[3]) if s.has_fourth_point else None)
            self._balls[prec] = got
        return got


def _exact_points(s: Scene, pt, frame: _Frame | None = None):
    """(P, ws): the camera points P_A, P_B, P_C as fmpq vectors when they are rational, else None.

    With u_i = u'_i / sqrt(N) (:meth:`Scene.scaled_units`; N = 1 for rational unit bearings)
    P = Z' (x u'_A, y u'_B, u'_C) with Z' = Z / sqrt(N), Z'^2 = c'^2 / (N v): rational when x, y
    and Z' are.  So poses are exact for rational depths, and also for bearings such as
    (1, 0, 1), (0, 1, 1), (1, 1, 4) with irrational depths but rational camera points.
    ws = (Z' x, Z' y, Z') are the scales of the scaled units: P_i = ws_i u'_i.
    """
    x = pt.x.rational
    if x is None:           # before y: y's exact form (an image in Q(x)) costs more than the whole pose
        return None
    y_rational = getattr(pt, "y_rational", None)    # a CertifiedPoint: no AlgebraicNumber needed
    y = y_rational() if y_rational is not None else pt.y.rational
    if y is None:
        return None
    scaled = frame.scaled_units() if frame is not None else s.scaled_units()
    if scaled is None:
        return None
    units, N = scaled
    z = rational_sqrt((frame.c2 if frame is not None else s.c2) / (N * v_value(x, y, s.params[2])))
    if z is None:
        return None
    ws = (z * x, z * y, z)
    return tuple(la.scale(w, u) for w, u in zip(ws, units)), ws


def _pose_at(s: Scene, pt, prec: int, points=_UNSET, frame: _Frame | None = None) -> Pose:
    """The pose of the solution pt: exact if its camera points are rational, else balls at ``prec``.

    ``points``: what :func:`_exact_points` returned (None too), when known; ``frame``: the scene's shared
    quantities (:class:`_Frame`), when known.
    """
    frame = frame if frame is not None else _Frame(s)
    points = _exact_points(s, pt, frame) if points is _UNSET else points
    if points is not None:
        return _exact_pose(s, pt, prec, frame, *points)
    return _ball_pose(s, pt, _ball_depths(s, pt, prec, frame.c2), prec, frame)


def _camera_frame(P):
    """The camera triangle frame [P_B - P_A, P_C - P_A, their cross], its 9 entries row by row.

    The operations, in their order, of ``la.columns(cb, cc, la.cross(cb, cc))`` with
    ``cb, cc = la.sub(P_B, P_A), la.sub(P_C, P_A)`` (so balls are bit for bit theirs).
    """
    (a0, a1, a2), (b0, b1, b2), (c0, c1, c2) = P
    u0, u1, u2 = b0 - a0, b1 - a1, b2 - a2
    v0, v1, v2 = c0 - a0, c1 - a1, c2 - a2
    return u0, v0, u1 * v2 - u2 * v1, u1, v1, u2 * v0 - u0 * v2, u2, v2, u0 * v1 - u1 * v0


def _ball_frame_pose(P, Mw, A, D=None):
    """R = (camera frame) Mw, t = P_A - R A (and R D + t when D is given), for balls.

    Straight-line arithmetic: the operations, and their order, of ``la.matmul(frame, Mw)``,
    ``la.sub(P_A, la.matvec(R, A))`` and ``la.add(la.matvec(R, D), t)``, so the balls are bit for
    bit those of the generic helpers (printed digits are a ball's midpoint), without their
    per-entry overhead: this runs for every irrational pose of every line of a batch.
    """
    u0, v0, n0, u1, v1, n1, u2, v2, n2 = _camera_frame(P)
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = Mw
    r00, r01, r02 = u0 * m00 + v0 * m10 + n0 * m20, u0 * m01 + v0 * m11 + n0 * m21, u0 * m02 + v0 * m12 + n0 * m22
    r10, r11, r12 = u1 * m00 + v1 * m10 + n1 * m20, u1 * m01 + v1 * m11 + n1 * m21, u1 * m02 + v1 * m12 + n1 * m22
    r20, r21, r22 = u2 * m00 + v2 * m10 + n2 * m20, u2 * m01 + v2 * m11 + n2 * m21, u2 * m02 + v2 * m12 + n2 * m22
    (a0, a1, a2), (x, y, z) = P[0], A
    t = (a0 - (r00 * x + r01 * y + r02 * z), a1 - (r10 * x + r11 * y + r12 * z), a2 - (r20 * x + r21 * y + r22 * z))
    R = ((r00, r01, r02), (r10, r11, r12), (r20, r21, r22))
    if D is None:
        return R, t, None
    x, y, z = D
    return R, t, (r00 * x + r01 * y + r02 * z + t[0], r10 * x + r11 * y + r12 * z + t[1],
                  r20 * x + r21 * y + r22 * z + t[2])


def _exact_pose(s: Scene, pt, prec: int, frame: _Frame, P, ws) -> Pose:
    """The pose of rational camera points P = ws_i u'_i: R and t rational (depths too when sqrt N is)."""
    # exact, so any order of operations gives the same R, t: flint's matrix products (C calls)
    Rm = fmpq_mat(3, 3, list(_camera_frame(P))) * frame.Mw
    e, x = Rm.entries(), (Rm * frame.AD()).entries()
    a0, a1, a2 = P[0]
    R = (tuple(e[0:3]), tuple(e[3:6]), tuple(e[6:9]))
    k = len(x) // 3                      # 1 column (R A), or 2 (R A, R (D - A))
    t = (a0 - x[0], a1 - x[k], a2 - x[2 * k])
    PD = (x[1] + a0, x[3] + a1, x[5] + a2) if k == 2 else None
    root = frame.root_N()
    with precision(prec):
        if root is not None:            # |P_i| = |ws_i| sqrt(N), since |u'_i|^2 = N
            depths = tuple(abs(w) * root for w in ws)
        else:
            depths = tuple(_norm(v) for v in P)
        cams = tuple(P)
        if PD is not None:
            cams += (PD,)
            depths += (_norm(PD),)
    return Pose(R, t, depths, cams, True, pt, pt.multiplicity)


def _ball_pose(s: Scene, pt, depths, prec: int, frame: _Frame) -> Pose:
    """The pose from ball depths: P_i = depth_i u_i, every entry a ball at ``prec``."""
    with precision(prec):
        units, Mw, A, D = frame.balls(prec)
        P = tuple((d * u0, d * u1, d * u2) for d, (u0, u1, u2) in zip(depths, units))
        R, t, PD = _ball_frame_pose(P, Mw, A, D)
        depths = tuple(depths)
        if PD is not None:
            P += (PD,)
            depths += (_norm(PD),)
    return Pose(R, t, depths, P, False, pt, pt.multiplicity)


def _norm(v):
    n2 = la.norm2(v)
    if isinstance(n2, fmpq):
        root = rational_sqrt(n2)
        if root is not None:
            return root
        n2 = arb(n2)
    return n2.nonnegative_part().sqrt()


def _ball_depths(s: Scene, pt, prec: int, c2=None):
    xb, yb = pt.balls(prec)
    with precision(prec):
        x, y, r = xb.real, yb.real, arb(s.params[2])
        z = (arb(s.c2 if c2 is None else c2) / v_value(x, y, r)).sqrt()
        return (x * z, y * z, z)


def poses_from(s: Scene, result: SolveResult, digits: int = 30) -> list[Pose]:
    """A pose for every physical solution, sorted by |OA|, then |OB| (then |OC|), tight to ``digits``.

    The order is decided exactly (:func:`_compare_poses`): poses with equal |OA| are ordered
    by |OB| even when |OA| is irrational.
    """
    out = []
    frame = _Frame(s) if result.solutions else None
    for pt in result.solutions:
        points = _exact_points(s, pt, frame)
        prec = check_precision(working_precision(digits, margin=64), f"a pose with {digits} correct digits")
        while True:
            pose = _pose_at(s, pt, prec, points, frame)
            # an exact pose has rational R and t; its depths are balls when sqrt(N) is irrational
            values = pose.depths if pose.exact else [v for row in pose.R for v in row] + list(pose.t) + list(pose.depths)
            if _tight(values, digits):
                break
            prec = next_precision(prec, f"a pose with {digits} correct digits")
        out.append(pose)
    out.sort(key=cmp_to_key(lambda u, v: _compare_poses(s, u, v)))
    return out


# ---- exact order of poses ---------------------------------------------------------------------------

_XYT = None


def _xyt():
    global _XYT
    if _XYT is None:
        from flint import fmpq_mpoly_ctx
        _XYT = fmpq_mpoly_ctx.get(("x", "y", "T"), "lex")
    return _XYT


def _squared_depth(s: Scene, pose: Pose, k: int) -> AlgebraicNumber:
    """|OA|^2, |OB|^2 or |OC|^2 (k = 0, 1, 2) of a pose as an exact algebraic number.

    depth_k^2 = c'^2 w_k^2 / v with w = (x, y, 1) and v = x^2 + y^2 - r x y.  Rational when x
    and y are; otherwise T = depth_k^2 is a root of Res_x(phi(x), Res_y(T v - c'^2 w_k^2, G))
    (G: y - h(x), or the quadratic of y over Q(x)), and the root is picked by its ball.
    """
    pt, c2, r = pose.solution, s.c2, s.params[2]
    d = pose.depths[k]
    if isinstance(d, fmpq):
        return _rational_number(d * d)
    x, y = pt.x.rational, pt.y.rational if pt.x.rational is not None else None
    if x is not None and y is not None:
        return _rational_number(c2 * (x, y, 1)[k] ** 2 / v_value(x, y, r))
    ctx_ = _xyt()
    X, Y, T = ctx_.gens()
    lift = lambda poly: sum((c * X ** i for i, c in enumerate(poly.coeffs()) if c != 0), ctx_.from_dict({}))  # noqa: E731
    F = T * (X * X + Y * Y - r * X * Y) - c2 * (X, Y, ctx_.from_dict({(0, 0, 0): 1}))[k] ** 2
    if pt.y_of_x is not None:
        G = Y - lift(pt.y_of_x)
    else:
        c2q, c1q, c0q = pt.quadratic                   # c2q y^2 + c1q y + c0q
        G = lift(c2q) * Y * Y + lift(c1q) * Y + lift(c0q)
    res = F.resultant(G, "y").resultant(lift(pt.phi), "x")
    dense = [fmpq(0)] * (res.degrees()[2] + 1)
    for (_, _, j), v in res.to_dict().items():
        dense[j] = v
    poly = fmpq_poly(dense)
    if poly == 0:
        raise InternalError("could not eliminate a squared depth (the resultant vanished)")

    def enclosure(prec):
        with precision(prec):
            db = _ball_depths(s, pt, prec)[k]
            return acb(db * db)
    return select_root([f for f, _ in factor_over_q(poly)], enclosure)


def _rational_number(v: fmpq) -> AlgebraicNumber:
    return AlgebraicNumber(primitive(fmpq_poly([-v, 1])), acb(v), BASE_PREC)


def _compare_poses(s: Scene, u: Pose, v: Pose) -> int:
    """Exact order of two poses by |OA|, then |OB|, then |OC| (distinct poses differ in some depth).

    Disjoint balls decide at once; otherwise the squared depths are compared as exact
    algebraic numbers (equal depths are proven equal, never assumed from overlapping balls).
    """
    for k in range(3):
        a, b = u.depths[k], v.depths[k]
        if isinstance(a, fmpq) and isinstance(b, fmpq):
            c = (a > b) - (a < b)
        else:
            a, b = (arb(w) if isinstance(w, fmpq) else w for w in (a, b))
            if a < b:
                return -1
            if a > b:
                return 1
            c = compare_real(_squared_depth(s, u, k), _squared_depth(s, v, k))
        if c:
            return c
    return 0


@dataclass
class SceneResult:
    """What :func:`solve_scene` returns: the engine's result plus poses and the fourth-point choice."""
    scene: Scene
    result: SolveResult
    poses: list
    selected: int | None = None
    selection: dict = field(default_factory=dict)

    @property
    def infinite(self) -> bool:
        return self.result.infinite

    @property
    def flags(self) -> list:
        return self.scene.flags + self.result.warnings


def solve_scene(s: Scene, digits: int = 30, verify: bool = False) -> SceneResult:
    """Solve a scene: all physical poses, and the pose D confirms when a fourth point is given.

    A curve of solutions (camera on the circumcircle cylinder with coplanar rays)
    gives ``infinite`` True and no pose list.
    """
    if not isinstance(digits, int) or digits < 1:
        raise ValueError(f"digits must be a positive integer, got {digits!r}")
    result = solve_point(s.params, verify=verify)
    if result.infinite:
        return SceneResult(s, result, [], None, {"reason": "not isolated: " + "; ".join(result.curves)})
    poses = poses_from(s, result, digits)
    out = SceneResult(s, result, poses)
    if s.has_fourth_point and poses:
        out.selected, out.selection = select(s, poses, _pose_at)
    return out
