"""Curves of solutions in the research tools: which curve meets the physical region, and the
isolated solutions beside it, decided exactly (over Q or a real number field K = Q(t0)).

The rule (docs/research.md section 4), in one place for ``family``, ``camera-map`` and ``structure``:

* ``n_physical`` is an integer -- the isolated physical solutions -- unless some curve of solutions
  has a physical point (x > 0, y > 0, v > 0); then it is None (infinitely many) and ``curve`` is True;
* ``curves`` lists every curve of solutions (``{"equation", "physical"}``); a curve with no physical
  point leaves the physical count finite ("curve of solutions outside the physical region");
* ``n_real`` and ``n_complex`` are None whenever there is a curve at all: a curve of solutions is a
  line with coefficients in the real field K, so it always has infinitely many real points;
* ``multiplicities`` are those of the isolated solutions.

The curve itself: with a shear u = x + s y that makes P1 monic in y (as in
:func:`~p3p_classify.research.numberfield.count_solutions`), Res_y(P1, P2) = 0 means P1, P2 share a
factor; it is the primitive part G of the first subresultant A(u) y + B(u) over K[u], a line (the table
proves the common factor of p1, p2 is a line; the camera system is p1, p2 after a linear change of
unknowns).  Then P1 = G L1, P2 = G L2 with lines L1, L2, the solution set is the line G plus L1 cap L2,
and the point L1 cap L2 (when the lines cross off G) is an isolated solution of multiplicity 1 (G is a
unit near it, and two crossing lines meet simply).  Whether G has a physical point is the rational
argument of :func:`p3p_classify.engine.physical.curve_is_physical`, run with exact signs in K.

>>> from p3p_classify.research.numberfield import TXY, NumberField
>>> t, x, y = TXY.gens()
>>> P1, P2 = -x**2 - x*y + y + 1, -y**2 - x*y + x + 1          # p1, p2 at p = q = r = -1, a = b = 1
>>> c = solution_counts(NumberField.rational(0), P1, P2, x*x + y*y + x*y)
>>> c["curve"], c["curves"], c["n_physical"], c["n_real"]
(False, [{'equation': 'x + y + 1', 'physical': False}], 1, None)
"""
from __future__ import annotations

from flint import fmpq, fmpq_poly

from p3p_classify.errors import InternalError
from p3p_classify.research.numberfield import (SHEARS, _divmod, _gcd, _shear, _trim, _y_coefficients,
                                               count_solutions)

__all__ = ["solution_counts", "engine_counts", "common_line", "describe_counts"]


def solution_counts(K, P1, P2, V, names=("x", "y")) -> dict:
    """:func:`~p3p_classify.research.numberfield.count_solutions` with the curve rule of this module.

    ``names``: the unknowns' names in the curves' equations (the camera system's are xi, eta).
    """
    counts = dict(count_solutions(K, P1, P2, V))
    counts["curves"] = []
    if not counts["curve"]:
        return counts
    line, L1, L2 = common_line(K, P1, P2)
    physical_curve = _line_is_physical(K, line, V)
    isolated = _crossing(K, L1, L2, line)
    physical = [pt for pt in isolated if _point_is_physical(K, pt, V)]
    counts.update({"curve": physical_curve,
                   "curves": [{"equation": _equation(K, line, names), "physical": physical_curve}],
                   "n_complex": None, "n_real": None, "n_physical": None if physical_curve else len(physical),
                   "multiplicities": [1] * len(isolated), "physical_multiplicities": [1] * len(physical)})
    return counts


def engine_counts(res) -> dict:
    """The same record from an engine :class:`~p3p_classify.engine.solve.SolveResult` (rational parameters)."""
    curves = [c.to_dict() for c in res.curves] if res.infinite else []
    physical_curve = any(c["physical"] for c in curves)
    sols = res.solutions
    return {"curve": physical_curve, "curves": curves,
            "n_physical": None if physical_curve else len(sols),
            "n_real": None if curves else res.n_real, "n_complex": None if curves else res.n_complex,
            "multiplicities": sorted(pt.multiplicity for pt in res.points),
            "physical_multiplicities": sorted(pt.multiplicity for pt in sols)}


def describe_counts(d: dict) -> str:
    """The counts in words: "3 physical, 4 real, 4 complex"; "a curve of solutions" (one with physical
    points: infinitely many physical); or "1 physical; curve of solutions outside the physical region"."""
    if d.get("curve"):
        return "a curve of solutions"
    if d.get("curves"):
        eqs = ", ".join(f"{c['equation']} = 0" for c in d["curves"])
        return f"{d['n_physical']} physical; curve of solutions {eqs} outside the physical region"
    return f"{d['n_physical']} physical, {d['n_real']} real, {d['n_complex']} complex"


# ---- the common line over K ------------------------------------------------------------------------

def _coeff(f: list, k: int) -> fmpq_poly:
    return f[k] if k < len(f) else fmpq_poly([0])


def common_line(K, P1, P2):
    """(G, L1, L2): P1 = G L1 and P2 = G L2 up to units, each line as (alpha, beta, gamma) in K
    (alpha x + beta y + gamma).  Only for P1, P2 sharing a factor (Res_y identically 0)."""
    zero = fmpq_poly([0])
    for s in SHEARS:
        c1 = _y_coefficients(K, _shear(P1, s))
        if 2 not in c1 or len(c1[2]) != 1 or any(k > 2 for k in c1):
            continue
        c2 = _y_coefficients(K, _shear(P2, s))
        a2, b2 = c1[2][0], (c2.get(2) or [zero])[0]
        a1, a0 = c1.get(1, []), c1.get(0, [])
        b1, b0 = c2.get(1, []), c2.get(0, [])
        # a2 S2 - b2 S1 = A(u) y + B(u): its primitive part over K[u] is the common factor
        A = _trim([K.reduce(a2 * _coeff(b1, i) - b2 * _coeff(a1, i)) for i in range(max(len(a1), len(b1)))])
        B = _trim([K.reduce(a2 * _coeff(b0, i) - b2 * _coeff(a0, i)) for i in range(max(len(a0), len(b0)))])
        if not A:
            raise InternalError("p1 and p2 are proportional or share no line: the table proves they share lines only")
        h = _gcd(K, A, B) if B else A
        A, B = _divmod(K, A, h)[0], _divmod(K, B, h)[0] if B else []
        if len(A) != 1 or len(B) > 2:
            raise InternalError("the common factor of p1 and p2 is not a line: the table proves it is")
        inv = K.inverse(A[0])
        g0, g1 = K.reduce(_coeff(B, 0) * inv), K.reduce(_coeff(B, 1) * inv)     # G = y + g1 u + g0
        lines = []
        for lead, lin, const in ((a2, a1, a0), (b2, b1, b0)):
            # S = (y + g1 u + g0)(lead y + c(u)) with c = lin - lead (g1 u + g0); check c (g1 u + g0) = const
            c = [K.reduce(_coeff(lin, 0) - lead * g0), K.reduce(_coeff(lin, 1) - lead * g1)]
            rest = [K.reduce(_coeff(const, 0) - c[0] * g0), K.reduce(_coeff(const, 1) - c[0] * g1 - c[1] * g0),
                    K.reduce(_coeff(const, 2) - c[1] * g1)]
            if any(r != 0 for r in rest):
                raise InternalError("the common line does not divide the system")
            lines.append((c[1], lead, c[0]))          # in (u, y): c1 u + lead y + c0
        G = (g1, fmpq_poly([1]), g0)
        return tuple(_to_xy(K, line, s) for line in [G] + lines)
    raise InternalError("no admissible shear for a curve of solutions")


def _to_xy(K, line, s):
    """alpha u + beta y + gamma with u = x + s y, in (x, y)."""
    al, be, ga = line
    return al, K.reduce(be + s * al), ga


def _value(K, line, x, y):
    al, be, ga = line
    return K.reduce(al * x + be * y + ga)


def _crossing(K, L1, L2, G) -> list:
    """[(x, y)]: the point L1 cap L2 in K^2 when the lines cross off G, else []."""
    (a1, b1, c1), (a2, b2, c2) = L1, L2
    det = K.reduce(a1 * b2 - a2 * b1)
    if det == 0:
        return []                           # parallel (the same line would be a second common factor)
    inv = K.inverse(det)
    x = K.reduce((b1 * c2 - b2 * c1) * inv)
    y = K.reduce((a2 * c1 - a1 * c2) * inv)
    return [] if _value(K, G, x, y) == 0 else [(x, y)]


def _v_at(K, V, x, y) -> fmpq_poly:
    total = fmpq_poly([0])
    for (i, j, k), c in V.to_dict().items():
        total += fmpq_poly([0] * i + [c]) * x ** j * y ** k
    return K.reduce(total)


def _point_is_physical(K, pt, V) -> bool:
    x, y = pt
    return K.sign(x) > 0 and K.sign(y) > 0 and K.sign(_v_at(K, V, x, y)) > 0


def _line_is_physical(K, line, V) -> bool:
    """Does the line have a point with x > 0, y > 0, V > 0?  The argument of
    :func:`p3p_classify.engine.physical.curve_is_physical`, with exact signs in K."""
    al, be, ga = line
    one, zero = fmpq_poly([1]), fmpq_poly([0])
    if be != 0:                             # x = t, y = -(al t + ga) / be
        ib = K.inverse(be)
        x0, dx, y0, dy = zero, one, K.reduce(-ga * ib), K.reduce(-al * ib)
    else:                                   # x = -ga / al, y = t
        x0, dx, y0, dy = K.reduce(-ga * K.inverse(al)), zero, zero, one
    lo = hi = None                          # the open interval of t with x(t) > 0, y(t) > 0
    for c0, c1 in ((x0, dx), (y0, dy)):
        if c1 == 0:
            if K.sign(c0) <= 0:
                return False
            continue
        end = K.reduce(-c0 * K.inverse(c1))
        if K.sign(c1) > 0:
            lo = end if lo is None or K.sign(end - lo) > 0 else lo
        else:
            hi = end if hi is None or K.sign(end - hi) < 0 else hi
    if lo is not None and hi is not None and K.sign(hi - lo) <= 0:
        return False
    # w(t) = V(x(t), y(t)), a quadratic over K: coefficients by evaluating at t = 0, 1, -1
    w0, wp, wm = (_v_at(K, V, K.reduce(x0 + k * dx), K.reduce(y0 + k * dy)) for k in (0, 1, -1))
    w = [w0, K.reduce((wp - wm) / 2), K.reduce((wp + wm) / 2 - w0)]

    def at(t):
        return K.reduce(w[0] + w[1] * t + w[2] * t * t)
    deg = max((i for i in range(3) if w[i] != 0), default=-1)
    if deg < 0:
        return False
    if deg == 2 and K.sign(w[2]) < 0:
        vertex = K.reduce(-w[1] * K.inverse(2 * w[2]))
        if (lo is None or K.sign(vertex - lo) > 0) and (hi is None or K.sign(hi - vertex) > 0):
            return K.sign(at(vertex)) > 0

    def limit_positive(end, direction):
        if end is not None:
            return K.sign(at(end)) > 0
        return K.sign(w[deg] * direction ** deg) > 0
    return limit_positive(lo, -1) or limit_positive(hi, 1)


def _equation(K, line, names) -> str:
    """The line's equation as text: exact integer coefficients over Q; over Q(t0) scaled so that the
    first nonzero coefficient is 1, the others to 12 digits."""
    terms = list(zip(line, (names[0], names[1], "")))
    lead = next(c for c, _ in terms if c != 0)
    inv = K.inverse(lead)
    scaled = [(K.reduce(c * inv), n) for c, n in terms]
    if all(c.degree() <= 0 for c, _ in scaled):
        from math import gcd, lcm
        vals = [fmpq(c[0]) if c.degree() == 0 else fmpq(0) for c, _ in scaled]
        den = lcm(*(int(v.q) for v in vals))
        ints = [int((v * den).p) for v in vals]
        g = gcd(*ints)
        return _join([(v // g, n) for v, (_, n) in zip(ints, scaled)], str)
    return _join([(c, n) for c, n in scaled], lambda c: K.ball(c, 64).real.str(12, radius=False)) + \
        "  (coefficients to 12 digits)"


def _join(terms, show) -> str:
    out = []
    for c, n in terms:
        if c == 0:
            continue
        text = show(c)
        neg = text.startswith("-")
        text = text.lstrip("-")
        body = (n if text == "1" and n else f"{text}*{n}" if n else text)
        out.append(("- " if neg else "+ ") + body)
    s = " ".join(out)
    return s[2:] if s.startswith("+ ") else "-" + s[2:]
