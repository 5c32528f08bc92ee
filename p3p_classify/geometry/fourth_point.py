"""Fourth-point selection: which pose does D (world point + bearing) confirm?

1. **Exact test.**  A pose matches when its predicted camera point R D + t is a
   positive multiple of D's bearing d.  For an exact (rational) pose this is a
   rational identity.  For an algebraic pose, a ball that excludes the match refutes
   it at once; otherwise the match is decided exactly at the algebraic point (x, y):
   with Z^2 = c'^2/v, R D + t = Z L(x, y) + Z^2 Qv(x, y), so with U = L x d and
   W = Qv x d the match is U + Z W = 0, i.e. U x W = 0, v |U|^2 = c'^2 |W|^2 and
   U.W <= 0 (or U = W = 0), plus (R D + t).d > 0; each is an exact polynomial test.
   This needs rational unit bearings, or bearings whose norms share one square class
   (u_i = u'_i / sqrt(N) with u'_i rational): then Z' = Z / sqrt(N) takes the place of Z
   and the norm test reads N v |U|^2 = c'^2 |W|^2.
2. **Residuals.**  Without an exact match (measured data) the angle between R D + t
   and d is computed for every pose in certified ball arithmetic (the poses recomputed at
   each working precision); the smallest is selected once its ball separates from the others.  Two exact matches, or residuals
   that do not separate at 2^-MAX_PREC (the policy's SEPARATION_PREC), mean D cannot disambiguate:
   ``selected`` is None.  A precision cap below it (set_precision_cap) raises PrecisionError instead.
"""
from __future__ import annotations

from flint import arb, fmpq

from p3p_classify.exact import linalg as la
from p3p_classify.exact.decimal import ball_to_decimal
from p3p_classify.exact.precision import BASE_PREC, SEPARATION_PREC, next_precision, precision
from p3p_classify.geometry.scenes import Scene
from p3p_classify.exact.bivariate import in_y
from p3p_classify.table.polynomials import XY
from p3p_classify.table.formulas import v_value

__all__ = ["select", "MAX_PREC"]

MAX_PREC = SEPARATION_PREC   # kept under this name: callers and reports refer to it


def _exact_match_rational(pose, d) -> bool:
    pred = _prediction_cache(pose)
    return la.cross(pred, d) == (0, 0, 0) and la.dot(pred, d) > 0


def _prediction_cache(pose):
    return pose.camera_points[3]


def _exact_match_algebraic(pose, s: Scene, d, units, N) -> bool:
    x, y = XY.gens()
    uA, uB, uC = ([XY.from_dict({}) + c for c in u] for u in units)
    A, B, C, D = s.world
    eb, ec = la.sub(B, A), la.sub(C, A)
    w = la.matvec(la.inverse(la.columns(eb, ec, la.cross(eb, ec))), la.sub(D, A))
    cb = la.sub(la.scale(y, uB), la.scale(x, uA))     # (P_B - P_A) / Z
    cc = la.sub(uC, la.scale(x, uA))                  # (P_C - P_A) / Z
    L = la.add(la.add(la.scale(x, uA), la.scale(w[0], cb)), la.scale(w[1], cc))
    Qv = la.scale(w[2], la.cross(cb, cc))
    dd = tuple(XY.from_dict({}) + c for c in d)
    U, W = la.cross(L, dd), la.cross(Qv, dd)
    pt = pose.solution
    zero = lambda poly: pt.vanishes(in_y(poly))        # noqa: E731 - exact test at the point
    r = s.params[2]
    v = v_value(x, y, r)
    if all(zero(c) for c in W):
        ok = all(zero(c) for c in U)
    else:
        ok = (all(zero(c) for c in la.cross(U, W)) and zero(N * v * la.norm2(U) - s.c2 * la.norm2(W))
              and pt.sign(in_y(la.dot(U, W))) <= 0)
    return ok and _dot_sign(pose, d) > 0


def _dot_sign(pose, d) -> int:
    val = la.dot(_prediction_cache(pose), d)
    if isinstance(val, fmpq):
        return (val > 0) - (val < 0)
    if val > 0:
        return 1
    if val < 0:
        return -1
    return 0


def _may_match(pose, d) -> bool:
    """False when ball arithmetic already refutes the match."""
    c = la.cross(_prediction_cache(pose), d)
    return all(v.contains(0) for v in c)


def _prediction(s: Scene, pose, prec: int, pose_at):
    """R D + t of the pose, exact or as balls recomputed at ``prec`` bits by ``pose_at``."""
    if pose.exact or prec <= 128:
        return _prediction_cache(pose)
    return pose_at(s, pose.solution, prec).camera_points[3]


def _residual(pred, d, prec: int):
    """Certified angle (radians) between the prediction R D + t and d.

    A pose that puts its camera centre exactly at D sees D in no direction: residual pi.
    """
    with precision(prec):
        if all(isinstance(v, fmpq) and v == 0 for v in pred):
            return arb.pi()
        pred = tuple(arb(v) if isinstance(v, fmpq) else v for v in pred)
        db = tuple(arb(v) for v in d)
        c = la.cross(pred, db)
        # a ball of |c|^2 that reaches below 0 (residual near 0) would give a NaN root
        return arb.atan2(la.norm2(c).nonnegative_part().sqrt(), la.dot(pred, db))


def select(s: Scene, poses: list, pose_at) -> tuple[int | None, dict]:
    """(index of the pose D confirms or None, report).  See the module docstring.

    ``pose_at(scene, solution, prec)`` recomputes a pose at ``prec`` bits (passed in by
    :mod:`p3p_classify.geometry.pose`, which calls this: the pose layer sits above).
    """
    d = s.input_bearings[3]
    units = None
    matches = []
    for i, pose in enumerate(poses):
        if pose.exact:
            ok = _exact_match_rational(pose, d)
        elif not _may_match(pose, d):
            ok = False
        else:
            units = units or s.scaled_units() or ()
            ok = bool(units) and _exact_match_algebraic(pose, s, d, *units)
        if ok:
            matches.append(i)
    report = {"exact_matches": matches}
    if len(matches) == 1:
        report.update(method="exact", ambiguous=False)
        return matches[0], report
    if len(matches) > 1:
        report.update(method="exact", ambiguous=True,
                      reason=f"D is explained exactly by poses {matches}: it cannot disambiguate")
        return None, report
    prec = 2 * BASE_PREC
    while True:
        res = [_residual(_prediction(s, pose, prec, pose_at), d, prec) for pose in poses]
        order = sorted(range(len(res)), key=lambda i: res[i].mid())
        best = order[0]
        separated = all(res[best] < res[j] for j in order[1:])
        if separated or prec >= MAX_PREC:
            break
        prec = min(next_precision(prec, "separating the fourth point's residuals"), MAX_PREC)
    report.update(method="residual", residuals_rad=[ball_to_decimal(v, 6) for v in res])
    if not separated:
        report.update(ambiguous=True, reason=f"the smallest residuals do not separate at 2^-{MAX_PREC}: "
                                             "D explains two poses equally well")
        return None, report
    report["ambiguous"] = False
    return best, report
