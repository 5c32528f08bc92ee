"""The physical conditions, in one place: the per-solution test, curves of solutions,
realizability of the parameters and the Table 1 check.

Everything is decided exactly.

* A solution (x, y) is **physical** when it is real with x > 0, y > 0 and
  v = x^2 + y^2 - r x y > 0 (then X, Y, Z > 0 and Z = c'/sqrt(v)).  :func:`physical_verdict` is
  the one statement of that test; :func:`is_physical` runs it on exact values (balls first),
  :func:`ball_physical` on balls (None where a ball does not decide).
* A **curve** of solutions (a common factor of p1, p2; the table proves these are lines) is
  physical when it has a physical point (:func:`curve_is_physical`).
* **Scene conditions** (:func:`scene_conditions`): angles in (0, pi) (|p|, |q|, |r| < 2), the Gram
  determinant of the unit rays >= 0 (the angle conditions: three rays with these angles exist),
  sides positive (a, b > 0) and the triangle inequalities for sqrt(a), sqrt(b), 1.
* **Realizability** (:func:`realizability`): a real scene has at least one physical solution (its
  own pose), and rays with the right angles plus a physical solution give back a scene.  So the
  parameters are realizable exactly when the angle conditions hold and a physical solution
  (isolated, or a point of a curve) exists -- and the triangle inequalities hold: with the
  first two they can fail only as an equality, where A, B, C are collinear (possible on coplanar
  rays only), which is no P3P scene.  (Sides positive follows from the first two.)

>>> rep = realizability((1, 1, 1, 1, 1), has_physical_solution=True)
>>> rep["realizable"], rep["failed"]
(True, [])
>>> realizability((1, 1, 1, "1/2", "1/2"), has_physical_solution=False)["realizable"]
False
"""
from __future__ import annotations

from math import gcd as _gcd, lcm

from flint import arb, fmpq, fmpq_poly

from p3p_classify.errors import InternalError
from p3p_classify.exact.precision import BASE_PREC, precision
from p3p_classify.table.formulas import v_in_y, v_value

__all__ = ["SCENE_CONDITIONS", "scene_conditions", "realizability", "physical_verdict", "is_physical",
           "ball_physical", "curve_is_physical", "line_is_physical", "table1_check"]

#: the parameter conditions of a real scene, in the order they are reported
SCENE_CONDITIONS = ("angles_in_open_interval", "gram_determinant_nonnegative", "sides_positive",
                    "triangle_inequalities")


# ---- one solution ------------------------------------------------------------------------------

_COORDINATES = ("x", "y", "v")


def physical_verdict(positive) -> bool | None:
    """The physical test: x > 0, y > 0 and v > 0, from what is known of each, in that order.

    ``positive`` yields, for x, y and v, True (> 0), False (<= 0) or None (not decided); it may be
    a generator, consumed only while needed (an exact sign of v is dear).  The answer is None
    when an undecided condition matters.

    >>> physical_verdict((True, False, None)), physical_verdict((True, True, None)), physical_verdict((True,) * 3)
    (False, None, True)
    """
    for known in positive:
        if known is not True:
            return known
    return True


def is_physical(pt, r) -> bool:
    """Exactly: is the solution ``pt`` (a :class:`~p3p_classify.engine.points.Point`) physical at this r?

    A certified point that already knows its verdict (``pt.physical``) answers at once.
    """
    known = pt.physical
    if known is not None:
        return known
    if not pt.is_real:
        return False
    x = pt.x.rational
    if x is not None:
        h = pt.y_of_x
        if h is not None:                           # a rational solution: the values themselves (v only
            y = h(x)                                # matters once x, y > 0, as in ball_physical)
            xp, yp = x > 0, y > 0
            return physical_verdict((xp, yp, v_value(x, y, fmpq(r)) > 0 if xp and yp else None))
        if x <= 0:                                  # x rational and not positive: no balls needed
            return False
        with precision(BASE_PREC):                 # x exact, y's ball (rigorous) first
            known = ball_physical(arb(x), pt.y_ball(BASE_PREC).real, arb(r))
    else:
        xb, yb = pt.balls(BASE_PREC)               # balls first (rigorous), exact signs where they do not decide
        with precision(BASE_PREC):
            known = ball_physical(xb.real, yb.real, arb(r))
    if known is not None:
        return known
    signs = (lambda: pt.x.sign(), lambda: pt.sign([fmpq_poly([0]), fmpq_poly([1])]), lambda: pt.sign(v_in_y(r)))
    return physical_verdict(sign() > 0 for sign in signs)


def ball_physical(x: arb, y: arb, r: arb) -> bool | None:
    """The physical test on real balls x, y and a ball r (at the caller's precision): None where undecided.

    (:func:`physical_verdict` on the balls' signs; where x > 0 and y > 0 are certified its verdict is
    v's sign, read off directly -- the fast path's common case, without building the verdict's input.)
    """
    zero = BALL_ZERO        # (an arb: comparing with the int 0 converts it at every comparison)
    if x > zero and y > zero:     # v only matters now
        v = v_value(x, y, r)
        return True if v > zero else False if v <= zero else None
    return physical_verdict((True if x > zero else False if x <= zero else None,
                             True if y > zero else False if y <= zero else None))


#: the exact ball 0
BALL_ZERO = arb(0)


# ---- curves of solutions --------------------------------------------------------------------------

def curve_is_physical(curve, r) -> bool:
    """Exactly: does the curve ``curve`` = 0 (an fmpq_mpoly in x, y) have a point with x, y, v > 0?

    The common factor of p1 and p2 is always a line (two proportional conics would need equal
    constant terms 1 = 1 and then -a = 1 - b, 1 - a = -b at once; see derive's
    ``check_curve_is_a_line``), so a curve of higher degree is an internal error.  The line is
    decided by :func:`line_is_physical`.
    """
    if curve.total_degree() != 1:
        raise InternalError(f"a curve of solutions of degree {curve.total_degree()} ({curve}): the table "
                            "proves that p1 and p2 share lines only")
    coeffs = dict(zip(curve.monoms(), curve.coeffs()))
    zero = _ZERO
    al, be, ga = coeffs.get((1, 0), zero), coeffs.get((0, 1), zero), coeffs.get((0, 0), zero)
    m = lcm(int(al.q), int(be.q), int(ga.q))
    return line_is_physical(*(int(v.p) * (m // int(v.q)) for v in (al, be, ga)), r)


_ZERO = fmpq(0)


def line_is_physical(A: int, B: int, G: int, r) -> bool:
    """Exactly: does the line A x + B y + G = 0 (integers, A or B nonzero) have a point with x, y, v > 0?

    All in integers (r = rn / rd with rd > 0).  With B != 0 (made > 0): x = t, y = -(A t + G) / B, so
    x > 0 and y > 0 cut out an open interval of t with rational (or infinite) ends, and B^2 rd v = w(t) =
    w2 t^2 + w1 t + w0 with w2 = rd (A^2 + B^2) + rn A B, w1 = G (2 rd A + rn B), w0 = rd G^2.  With
    B = 0 (A > 0): x = -G / A, y = t > 0 and A^2 rd v = rd A^2 t^2 + rn A G t + rd G^2.  Whether w > 0
    somewhere on the interval: :func:`_positive_somewhere`.
    """
    r = fmpq(r)
    rn, rd = int(r.p), int(r.q)
    if B != 0:
        if B < 0:
            A, B, G = -A, -B, -G
        lo, hi = (0, 1), None                  # t > 0; y > 0 is A t + G < 0
        if A > 0:
            hi = (-G, A)
        elif A < 0:
            lo = _larger((0, 1), (G, -A))       # t > -G / A = G / (-A)
        elif G >= 0:
            return False
        if hi is not None and _compare(lo, hi) >= 0:
            return False
        w = (rd * G * G, G * (2 * rd * A + rn * B), rd * (A * A + B * B) + rn * A * B)
    else:
        if A < 0:
            A, G = -A, -G
        if G >= 0:                              # x = -G / A <= 0
            return False
        lo, hi = (0, 1), None
        w = (rd * G * G, rn * A * G, rd * A * A)
    return _positive_somewhere(w, lo, hi)


def _compare(u: tuple, v: tuple) -> int:
    """Sign of u - v for fractions (n, d), d > 0."""
    c = u[0] * v[1] - v[0] * u[1]
    return (c > 0) - (c < 0)


def _larger(u: tuple, v: tuple) -> tuple:
    return u if _compare(u, v) >= 0 else v


def _positive_somewhere(w: tuple, lo, hi) -> bool:
    """Is w(t) = w0 + w1 t + w2 t^2 > 0 for some t in the open interval (lo, hi)?  ``w`` = (w0, w1, w2),
    integers; the ends are fractions (n, d) with d > 0, or None (infinite).

    w > 0 somewhere exactly when its supremum there is > 0.  A concave w with its vertex -w1 / (2 w2)
    inside reaches the supremum there, w1^2 - 4 w0 w2 over -4 w2 > 0 (so: is w1^2 - 4 w0 w2 > 0); otherwise
    w is monotone or convex on the interval and the supremum is the larger of its limits at the two ends.
    """
    w0, w1, w2 = w
    deg = 2 if w2 != 0 else 1 if w1 != 0 else 0 if w0 != 0 else None
    if deg is None:
        return False
    if deg == 2 and w2 < 0:
        t = (w1, -2 * w2)                                 # -w1 / (2 w2), denominator > 0
        if (lo is None or _compare(lo, t) < 0) and (hi is None or _compare(t, hi) < 0):
            return w1 * w1 - 4 * w0 * w2 > 0

    def limit_positive(end, direction):     # direction +1: t -> +infinity, -1: t -> -infinity
        if end is not None:
            n, d = end                      # d^2 w(n / d)
            return w0 * d * d + w1 * n * d + w2 * n * n > 0
        return (w[deg] * direction ** deg) > 0
    return limit_positive(lo, -1) or limit_positive(hi, 1)


# ---- the parameters ---------------------------------------------------------------------------------

def _scaled_integers(params):
    """(d, P, Q, R, A, B, G3): d > 0 a common denominator, P = d p, ..., G3 = d^3 G."""
    p, q, r, a, b = (fmpq(v) for v in params)
    d = 1
    for v in (p, q, r, a, b):
        den = int(v.q)
        d = d * den // _gcd(d, den)
    P, Q, R, A, B = (int(v * d) for v in (p, q, r, a, b))
    return d, P, Q, R, A, B, d * (P * P + Q * Q + R * R) - P * Q * R - 4 * d ** 3


def scene_conditions(params, values=None) -> dict:
    """Which parameter conditions of a real scene hold at ``params``, exactly.

    Returns ``{name: bool}`` for every name of :data:`SCENE_CONDITIONS`, ``"angle_conditions"``
    (angles in (0, pi) and Gram determinant >= 0) and ``"failed"`` (the failed names, in that
    order).  ``values`` may be the classifier's exact condition values (anything with ``den``
    and ``pick(names)``, see :class:`p3p_classify.engine.classify.ConditionValues`): G is then
    reused instead of recomputed.  All tests run on integers scaled by powers of a common
    denominator d > 0, which keeps every sign.

    >>> scene_conditions((3, 0, 0, 1, 1))["failed"]
    ['angles_in_open_interval', 'gram_determinant_nonnegative']
    >>> scene_conditions((1, 1, 1, 1, 4))["failed"]          # sides 1, 2, 1: a flat triangle
    ['triangle_inequalities']
    """
    holds = _holds(params, values)
    rep = dict(zip(SCENE_CONDITIONS, holds))
    rep["angle_conditions"] = holds[0] and holds[1]
    rep["failed"] = [k for k, ok in zip(SCENE_CONDITIONS, holds) if not ok]
    return rep


_NAMES = ("p", "q", "r", "a", "b", "G")


def _holds(params, values) -> tuple:
    """The truth of each of :data:`SCENE_CONDITIONS`, in order (see :func:`scene_conditions`)."""
    if values is not None:
        d = values.den
        P, Q, R, A, B, G = values.pick(_NAMES)
    else:
        d, P, Q, R, A, B, G = _scaled_integers(params)
    sides = A > 0 and B > 0
    d2 = 2 * d
    # triangle inequalities for the sides sqrt(a), sqrt(b), 1 (c' = 1), squared (Heron):
    # 2(ab + a + b) - a^2 - b^2 - 1 > 0, here times d^2
    return (-d2 < P < d2 and -d2 < Q < d2 and -d2 < R < d2,     # |p|, |q|, |r| < 2
            G <= 0,                                            # 4 det(Gram of the unit rays) = -G >= 0
            sides,
            sides and 2 * (A * B + (A + B) * d) - A * A - B * B - d * d > 0)


def realizability(params, values=None, *, has_physical_solution: bool) -> dict:
    """Whether a real scene has these parameters (the ``realizable`` record of a result).

    ``has_physical_solution``: an isolated physical solution or a curve with a physical point
    exists.  Returns ``{"realizable", "angle_conditions", "has_physical_solution", "failed"}``:
    realizable = the angle conditions hold, a physical solution exists and no scene condition
    fails (see the module docstring); ``failed`` names the failed conditions of
    :data:`SCENE_CONDITIONS`.  ``values`` as in :func:`scene_conditions`.
    """
    holds = _holds(params, values)
    failed = [] if all(holds) else [k for k, ok in zip(SCENE_CONDITIONS, holds) if not ok]
    return {"realizable": bool(has_physical_solution) and not failed,
            "angle_conditions": holds[0] and holds[1],
            "has_physical_solution": bool(has_physical_solution),
            "failed": failed}


# ---- Table 1 ----------------------------------------------------------------------------------------

def table1_check(sets, count, params) -> tuple[list[dict], list[str]]:
    """Compare each applying set's solution count with its Table 1 bound.

    ``sets``: the applying :class:`~p3p_classify.table.decomposition.TriangularSet` rows;
    ``count(row)``: the number of distinct complex solutions the set gave.  Returns the rows
    ``{"set", "component", "count", "bound", "exceeded"}`` and a message for each exceeded bound.
    """
    rows, messages = [], []
    for ts in sets:
        n = count(ts)
        exceeded = ts.bound is not None and n > ts.bound
        rows.append({"set": ts.name, "component": ts.component, "count": n, "bound": ts.bound,
                     "exceeded": exceeded})
        if exceeded:
            messages.append(f"TABLE 1 BOUND EXCEEDED by {ts.name}: {n} > {ts.bound} at {params}")
    return rows, messages
