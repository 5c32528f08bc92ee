"""Exact classification along a one-parameter family, with borders proven complete.

A family is either five rational functions of t for (p, q, r, a, b), or a camera centre
O(t) (three rational functions) moving relative to fixed rational world points A, B, C.
Both are written as two polynomials P1, P2 in (t, x, y) over Q and a third, V, whose sign
is part of "physical" (x > 0, y > 0, V > 0):

* parameters: P1, P2 are p1, p2 of ES times the denominators, V = x^2 + y^2 - r x y;
* camera: with d_A = |O - A| etc. and x = xi d_A/d_C, y = eta d_B/d_C (a positive
  rescaling, so physical is unchanged), d_C^2 p1 and d_C^2 p2 have rational coefficients:
  the cosines enter only as 2 (B-O).(C-O) / (d_B d_C) * y = 2 (B-O).(C-O) eta / d_C^2, and so on.

**Why the borders are complete.**  With a rational shear u = x + s y chosen so that P1 has a
y^2 coefficient c(t) that is not identically zero, let E(u, t) = Res_y(P1, P2), E_red its
squarefree part over Q(t), and ``A(u, t) y + B(u, t) = a2 P2 - b2 P1`` the first subresultant,
with gcd(E_red, A) = 1 over Q(t).  On an open interval of t that contains no real root of

    c, lc_u(E), disc_u(E_red), Res_u(E_red, A), the denominators,
    the eliminants of {P1, P2, x}, {P1, P2, y}, {P1, P2, V}, and (parameter families) every
    condition of the table that is not identically zero on the family,

(1) E(., t) has constant degree and deg E_red distinct simple roots, which move analytically;
(2) each root carries exactly one solution, y = -B/A, so ES has a constant number of distinct
solutions, moving continuously; (3) a non-real solution cannot become real without meeting its
conjugate, which (1) excludes, so the real count is constant; (4) x, y and V of a real solution
change sign only through 0, which the eliminants exclude, so the physical count is constant;
(5) the zero pattern of the table's conditions, hence the applying components, is constant.
Every interval's count is then computed exactly at one rational sample.  At a critical value
t0 (an algebraic number) the counts are computed exactly over Q(t0) by
:mod:`p3p_classify.research.numberfield`.

>>> fam = family(params="t,t,t,1,1", lo=0, hi=2)       # a camera on the axis of an equilateral triangle
>>> [(c.t_digits(6), c.n_physical) for c in fam.critical]
[('1', 1)]
>>> [(iv.sample, iv.n_physical) for iv in fam.intervals]
[(1/2, 1), (3/2, 4)]
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cmp_to_key

from flint import acb, fmpq, fmpq_poly, fmpz_poly

from p3p_classify.errors import GeometryError, InputError
from p3p_classify.exact import linalg as la
from p3p_classify.exact.algebraic import BASE_PREC, AlgebraicNumber, compare_real, factor_over_q, roots_of
from p3p_classify.exact.rationals import to_rational
from p3p_classify.research.expressions import RationalFunction, parse_expression, parse_family
from p3p_classify.research.borders import border_groups
from p3p_classify.research.numberfield import TXY, NumberField, count_solutions
from p3p_classify.table.decomposition import CONDITIONS, PARAMETERS, TABLE

__all__ = ["RationalFunction", "parse_family", "family", "Family", "Critical", "Interval", "simplest_between"]



# ---- polynomials over Q[t] ---------------------------------------------------------------------------

def _lift(poly: fmpq_poly, ctx=TXY):
    """A univariate polynomial in t as an mpoly in ``ctx`` (t is its first variable)."""
    n = ctx.nvars()
    return ctx.from_dict({(i,) + (0,) * (n - 1): c for i, c in enumerate(poly.coeffs()) if c != 0})


def _in_t(mp) -> fmpq_poly:
    """An mpoly free of every variable but the first (t) as an fmpq_poly."""
    d = mp.to_dict()
    dense = [fmpq(0)] * (max((e[0] for e in d), default=-1) + 1)
    for e, c in d.items():
        if any(e[1:]):
            raise ValueError("polynomial depends on more than t")
        dense[e[0]] = c
    return fmpq_poly(dense)


# ---- the family ------------------------------------------------------------------------------------

@dataclass
class Critical:
    """A critical value: an exact real algebraic number with the counts there."""
    t: AlgebraicNumber
    reasons: list
    defined: bool = True
    n_physical: int | None = None
    n_real: int | None = None
    n_complex: int | None = None
    curve: bool = False
    components: list | None = None
    multiplicities: list | None = None

    def t_digits(self, n: int = 20) -> str:
        return self.t.digits(n)

    def to_dict(self, digits: int = 20) -> dict:
        lo, hi = short_isolating_interval(self.t)
        return {"t": self.t.digits(digits), "polynomial": [int(c) for c in self.t.poly.coeffs()],
                "interval": [str(lo), str(hi)], "reasons": self.reasons, "defined": self.defined,
                "n_physical": self.n_physical, "n_real": self.n_real, "n_complex": self.n_complex,
                "curve": self.curve, "components": self.components, "multiplicities": self.multiplicities}


@dataclass
class Interval:
    """An open interval between consecutive critical values (None: unbounded) with its constant counts."""
    lo: AlgebraicNumber | None
    hi: AlgebraicNumber | None
    sample: fmpq
    n_physical: int | None
    n_real: int | None
    n_complex: int | None
    curve: bool = False
    components: list | None = None

    def to_dict(self, digits: int = 20) -> dict:
        return {"lo": None if self.lo is None else self.lo.digits(digits),
                "hi": None if self.hi is None else self.hi.digits(digits), "sample": str(self.sample),
                "n_physical": self.n_physical, "n_real": self.n_real, "n_complex": self.n_complex,
                "curve": self.curve, "components": self.components}


@dataclass
class Family:
    """The result of :func:`family`: critical values and intervals in increasing order."""
    kind: str
    description: str
    border_polynomials: list
    critical: list = field(default_factory=list)
    intervals: list = field(default_factory=list)
    identically_zero: list = field(default_factory=list)
    proven: bool = True
    notes: list = field(default_factory=list)

    def to_dict(self, digits: int = 20) -> dict:
        return {"family": self.description, "kind": self.kind, "proven": self.proven, "notes": self.notes,
                "identically_zero": self.identically_zero,
                "critical": [c.to_dict(digits) for c in self.critical],
                "intervals": [i.to_dict(digits) for i in self.intervals]}

    def count_at(self, t) -> dict:
        """Counts at any t (rational), read from the critical values and intervals (no solving)."""
        t = to_rational(t, "t")
        T = _rational_number(t)
        for c in self.critical:
            if compare_real(c.t, T) == 0:
                return {"n_physical": c.n_physical, "n_real": c.n_real, "n_complex": c.n_complex}
        for iv in self.intervals:
            if (iv.lo is None or compare_real(iv.lo, T) < 0) and (iv.hi is None or compare_real(T, iv.hi) < 0):
                return {"n_physical": iv.n_physical, "n_real": iv.n_real, "n_complex": iv.n_complex}
        raise InputError(f"t = {t} is outside the family's range")


def short_isolating_interval(z: AlgebraicNumber) -> tuple:
    """Rational (lo, hi) around the real algebraic z with small denominators that holds no other root
    of z's minimal polynomial (checked against every other root's ball); a point for a rational z."""
    if z.rational is not None:
        return z.rational, z.rational
    from p3p_classify.exact.algebraic import arb_interval
    others = [w for w in roots_of(z.poly) if not w.equals(z)]
    prec = 32
    while True:
        lo, hi = arb_interval(z.real_ball(max(prec, BASE_PREC)))
        width = max(hi - lo, fmpq(1, 2 ** prec))
        slo, shi = simplest_between(lo - width * 4, lo), simplest_between(hi, hi + width * 4)
        if all(_outside(w, slo, shi, max(prec, BASE_PREC)) for w in others):
            return slo, shi
        prec *= 2


def _outside(w: AlgebraicNumber, lo: fmpq, hi: fmpq, prec: int) -> bool:
    """True when w's ball proves w is not a real number in [lo, hi]."""
    b = w.ball(prec)
    return not b.imag.contains(0) or b.real < lo or b.real > hi


def _rational_number(v: fmpq) -> AlgebraicNumber:
    v = fmpq(v)
    return AlgebraicNumber(fmpz_poly([-int(v.p), int(v.q)]), acb(v), BASE_PREC)


def _to_mpoly(rf_num: fmpq_poly):
    return _lift(rf_num)


class _System:
    """P1, P2, V in TXY (t, x, y) with denominators cleared, and how to evaluate at one t."""

    def __init__(self, kind, P1, P2, V, denominators, params=None, cosines_rational=True):
        self.kind, self.P1, self.P2, self.V = kind, P1, P2, V
        self.denominators = denominators
        self.params = params


def _parameter_system(fns) -> _System:
    t, x, y = TXY.gens()
    p, q, r, a, b = fns
    D = p.den * q.den * r.den * a.den * b.den       # a common denominator
    def m(f):
        return _lift(f.num * (D / f.den)) if f.num != 0 else TXY.from_dict({})
    P, Q, R, A, B, Dm = m(p), m(q), m(r), m(a), m(b), _lift(D)
    # D^2 p1 and D^2 p2 (each term has at most two parameters)
    P1 = (Dm * Dm - Dm * A) * y ** 2 - Dm * A * x ** 2 - Dm * P * y + A * R * x * y + Dm * Dm
    P2 = (Dm * Dm - Dm * B) * x ** 2 - Dm * B * y ** 2 - Dm * Q * x + B * R * x * y + Dm * Dm
    V = Dm * (Dm * x ** 2 + Dm * y ** 2 - R * x * y)      # D^2 v: the sign of v for every t
    return _System("parameters", P1, P2, V, [f.den for f in fns], params=fns)


def _camera_system(points, camera) -> _System:
    A, B, C = points
    if la.cross(la.sub(B, A), la.sub(C, A)) == (0, 0, 0):
        raise GeometryError("A, B and C are collinear (or coincide): no triangle")
    t, x, y = TXY.gens()
    O = camera
    D = O[0].den * O[1].den * O[2].den
    Om = [(_lift(c.num * (D / c.den))) for c in O]         # D * O as polynomials
    Dm = _lift(D)
    def rel(P):                                             # D * (P - O)
        return [Dm * c - o for c, o in zip(P, Om)]
    vA, vB, vC = rel(A), rel(B), rel(C)
    def dot(u, v):
        return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
    dA, dB, dC = dot(vA, vA), dot(vB, vB), dot(vC, vC)      # D^2 d^2
    gAB, gBC, gAC = dot(vA, vB), dot(vB, vC), dot(vA, vC)
    c2 = la.norm2(la.sub(B, A))
    a, b = la.norm2(la.sub(C, B)) / c2, la.norm2(la.sub(C, A)) / c2
    P1 = (1 - a) * dB * y ** 2 - a * dA * x ** 2 - 2 * gBC * y + 2 * a * gAB * x * y + dC
    P2 = (1 - b) * dA * x ** 2 - b * dB * y ** 2 - 2 * gAC * x + 2 * b * gAB * x * y + dC
    V = dA * x ** 2 + dB * y ** 2 - 2 * gAB * x * y
    sys_ = _System("camera", P1, P2, V, [c.den for c in O])
    sys_.distances = [_in_t(d) for d in (dA, dB, dC)]
    # coplanar rays: G = p^2 + q^2 + r^2 - p q r - 4 is rational in t; its numerator times dA dB dC
    G = 4 * gBC ** 2 * dA + 4 * gAC ** 2 * dB + 4 * gAB ** 2 * dC - 8 * gAB * gBC * gAC - 4 * dA * dB * dC
    sys_.coplanar = _in_t(G)
    sys_.products = tuple(_in_t(2 * g) for g in (gBC, gAC, gAB))      # 2 f_B.f_C, 2 f_A.f_C, 2 f_A.f_B
    sys_.norms = tuple(sys_.distances)
    sys_.sides = (a, b)
    return sys_


def _conjugate_product(terms: dict, norms) -> fmpq_poly:
    """The product of an element of Q[t](sqrt N_A, sqrt N_B, sqrt N_C) over its sign conjugates.

    ``terms`` maps (e_A, e_B, e_C) in {0,1}^3 to fmpq_poly coefficients of the radical products.  The
    product is in Q[t] and vanishes wherever the element does (one of its factors is the element).
    """
    current = dict(terms)
    for axis in range(3):
        def mul(u, v):
            out: dict = {}
            for eu, cu in u.items():
                for ev, cv in v.items():
                    e = tuple(x + y for x, y in zip(eu, ev))
                    c = cu * cv
                    e = list(e)
                    for k in range(3):          # sqrt(N_k)^2 = N_k
                        if e[k] == 2:
                            e[k] = 0
                            c = c * norms[k]
                    e = tuple(e)
                    out[e] = out.get(e, fmpq_poly([0])) + c
            return out
        X = {e: c for e, c in current.items() if e[axis] == 0}
        Y = {tuple(0 if k == axis else x for k, x in enumerate(e)): c for e, c in current.items() if e[axis] == 1}
        XX, YY = mul(X, X), mul(Y, Y)
        current = {e: XX.get(e, fmpq_poly([0])) - norms[axis] * YY.get(e, fmpq_poly([0]))
                   for e in set(XX) | set(YY)}
    return current.get((0, 0, 0), fmpq_poly([0]))


def _camera_condition_norms(system) -> dict:
    """name -> the conjugate product (in Q[t]) of each table condition along a camera family."""
    from p3p_classify.table.polynomials import full_polynomial
    P, Q, R = system.products
    NA, NB, NC = system.norms
    a, b = system.sides
    out = {}
    for name in _USED_CONDITIONS:
        poly = full_polynomial(name)
        d = max((sum(e[:3]) for e in poly.to_dict()), default=0)
        terms: dict = {}
        for exps, coeff in poly.to_dict().items():
            i, j, k, ea, eb = exps[:5]
            # p = P / sqrt(NB NC) etc.; times (NA NB NC)^d the powers of sqrt N are 2d - (j+k), ...
            powers = (2 * d - (j + k), 2 * d - (i + k), 2 * d - (i + j))
            c = fmpq_poly([fmpq(int(coeff)) * a ** ea * b ** eb]) * P ** i * Q ** j * R ** k
            for N, e in zip((NA, NB, NC), powers):
                c = c * N ** (e // 2)
            key = tuple(e % 2 for e in powers)
            terms[key] = terms.get(key, fmpq_poly([0])) + c
        out[name] = _conjugate_product({e: c for e, c in terms.items() if c != 0}, (NA, NB, NC))
    return out


def _camera_components(system, t: fmpq) -> list:
    """The applying components with the camera at O(t), t rational (exact, over the radicals of the norms)."""
    from p3p_classify.engine.classify import applying_sets
    from p3p_classify.geometry.scenes import exact_vanishing
    a, b = system.sides
    zero = set(exact_vanishing(tuple(c(t) for c in system.products), tuple(n(t) for n in system.norms), a, b,
                               names=_USED_CONDITIONS))
    values = dict.fromkeys(CONDITIONS, 1)
    values.update({n: 0 for n in zero})
    return sorted({ts.component for ts in applying_sets(values)})


# the conditions that some triangular set tests: only their zeros change the applying components
_USED_CONDITIONS = tuple(c for c in CONDITIONS if any(c in ts.zero or c in ts.nonzero for ts in TABLE))


def _condition_polynomials(fns):
    """Each condition of the table on the family: name -> numerator in t (fmpq_poly)."""
    from p3p_classify.table.polynomials import full_polynomial
    out = {}
    for name in _USED_CONDITIONS:
        poly = full_polynomial(name)
        total = RationalFunction(0)
        for exps, c in poly.to_dict().items():
            if any(exps[5:]):
                continue
            term = RationalFunction(fmpq_poly([fmpq(int(c))]))
            for f, e in zip(fns, exps[:5]):
                if e:
                    term = term * f ** e
            total = total + term
        out[name] = total.num
    return out


def _borders(system: _System, notes: list) -> tuple[list, bool]:
    """([(polynomial in t, reason)], proven): the borders of :mod:`p3p_classify.research.borders` in t.

    Each admissible projection's list is complete on its own, so their intersection is too (a t off it
    is off one of them, where the counts are locally constant): projection artefacts drop out.
    """
    out = [(d, "pole of the parametrisation") for d in system.denominators if d.degree() > 0]
    groups, common, curve = border_groups(system.P1, system.P2, system.V, ("t",))
    if curve:
        notes.append("the solution set is a curve for every t (P1 and P2 share a factor): "
                     "only the poles and the table's conditions are borders")
        return out, False
    if not groups:
        notes.append("no admissible shear: the counts between critical values are not proven constant")
    else:
        out.extend(_intersect_groups([[(_in_t(p), r) for p, r in g] for g in groups]))
    out.extend((_in_t(p), r) for p, r in common)
    return out, bool(groups)


def _factor_keys(group) -> dict:
    keyed: dict = {}
    for poly, reason in group:
        if poly == 0 or poly.degree() <= 0:
            continue
        for f, _ in factor_over_q(poly):
            key = tuple(int(c) for c in f.coeffs())
            keyed.setdefault(key, (fmpq_poly(f), []))
            if reason not in keyed[key][1]:
                keyed[key][1].append(reason)
    return keyed


def _intersect_groups(groups) -> list:
    """The irreducible factors common to every shear's border list, with their reasons (from the first)."""
    keyed = [_factor_keys(g) for g in groups]
    common = [k for k in keyed[0] if all(k in other for other in keyed[1:])]
    return [(keyed[0][k][0], reason) for k in common for reason in keyed[0][k][1]]


def simplest_between(lo: fmpq, hi: fmpq) -> fmpq:
    """A rational of small denominator strictly between lo < hi (Stern-Brocot descent)."""
    from math import floor
    lo, hi = fmpq(lo), fmpq(hi)
    if not lo < hi:
        raise ValueError("need lo < hi")
    if lo < 0 < hi:
        return fmpq(0)
    if hi <= 0:
        return -simplest_between(-hi, -lo)
    n = floor(lo)
    if n + 1 < hi:
        return fmpq(n + 1)
    if lo == n:
        return fmpq(n) + fmpq(1, floor(1 / (hi - n)) + 1)
    return fmpq(n) + 1 / simplest_between(1 / (hi - n), 1 / (lo - n))


def _gap_rational(left: AlgebraicNumber, right: AlgebraicNumber) -> fmpq:
    prec = BASE_PREC
    while True:
        a, b = left.real_ball(prec), right.real_ball(prec)
        if a < b:
            from p3p_classify.exact.algebraic import arb_interval
            return simplest_between(arb_interval(a)[1], arb_interval(b)[0])
        prec *= 2


def _expressions(items, names) -> list:
    """Expressions in t from a list: RationalFunction as is, text parsed, a number read exactly
    (:func:`to_rational`: a float is its binary value, not its shortest decimal)."""
    try:
        items = list(items)
    except TypeError:
        raise InputError(f"give {len(names)} expressions in t ({', '.join(names)}) as text or a list") from None
    if len(items) != len(names):
        raise InputError(f"expected {len(names)} expressions in t ({', '.join(names)}), got {len(items)}")
    out = []
    for f, n in zip(items, names):
        if isinstance(f, RationalFunction):
            out.append(f)
        elif isinstance(f, str):
            out.append(parse_expression(f, f"expression for {n}"))
        else:
            out.append(RationalFunction(fmpq_poly([to_rational(f, n)])))
    return out


def family(params: str | list | None = None, *, points=None, camera: str | list | None = None,
           lo=None, hi=None, progress=None) -> Family:
    """Classify a one-parameter family exactly (see the module docstring).

    ``params``: five rational expressions in t (text "e1,...,e5" or a list) for p, q, r, a, b;
    or ``points`` (A, B, C rational 3-vectors) with ``camera``: three expressions for O(t).
    ``lo``/``hi`` restrict t (rational; None: unbounded).  ``progress(done, total)`` is called
    while the critical values and intervals are solved.
    """
    notes: list = []
    if (params is None) == (camera is None):
        raise InputError("give either params (p, q, r, a, b in t) or points with a camera path")
    lo = None if lo is None else to_rational(lo, "range start")
    hi = None if hi is None else to_rational(hi, "range end")
    if lo is not None and hi is not None and not lo < hi:
        raise InputError(f"the range must have LO < HI, got {lo} >= {hi}")
    identically_zero: list = []
    if params is not None:
        fns = parse_family(params) if isinstance(params, str) else _expressions(params, PARAMETERS)
        if len(fns) != 5:
            raise InputError("a parameter family needs five expressions (p, q, r, a, b)")
        if all(f.is_constant for f in fns):
            raise InputError("the family is constant: no expression depends on t")
        system = _parameter_system(fns)
        description = "(p, q, r, a, b) = (" + ", ".join(str(f) for f in fns) + ")"
        conditions = _condition_polynomials(fns)
        identically_zero = [n for n, c in conditions.items() if c == 0]
        extra = [(c, f"condition {n} = 0 (the applying components change)") for n, c in conditions.items()
                 if c != 0 and c.degree() > 0]
    else:
        if points is None:
            raise InputError("a camera path needs the world points A, B, C")
        from p3p_classify.research.camera_maps import world_triangle
        pts = world_triangle(points)
        fns = parse_family(camera, 3, ("X", "Y", "Z")) if isinstance(camera, str) else _expressions(
            camera, ("camera X", "camera Y", "camera Z"))
        if all(f.is_constant for f in fns):
            raise InputError("the family is constant: the camera does not move")
        system = _camera_system(pts, fns)
        description = "camera O(t) = (" + ", ".join(str(f) for f in fns) + ") over A, B, C = " + \
            "; ".join(",".join(str(v) for v in P) for P in pts)
        extra = [(d, "the camera meets a world point") for d in system.distances]
        from p3p_classify.table.polynomials import full_polynomial
        for name, norm in _camera_condition_norms(system).items():
            if norm == 0 and all(not any(e[:3]) for e in full_polynomial(name).to_dict()):
                identically_zero.append(name)          # a condition on a, b alone: constant along the path
            elif norm == 0:
                notes.append(f"condition {name} (or one of its sign conjugates) vanishes for every t: "
                             "its zeros are not among the borders")
            elif norm.degree() > 0:
                extra.append((norm, f"condition {name} = 0 (the applying components change)"))
        if system.coplanar != 0:
            extra.append((system.coplanar, "the rays become coplanar (camera in the plane of A, B, C)"))
        else:
            identically_zero.append("G")
            notes.append("the camera stays in the plane of A, B, C: the rays are coplanar for every t")
    borders, proven = _borders(system, notes)
    borders += extra
    # irreducible factors, each with every reason that produced it
    factors: dict = {}
    for poly, reason in borders:
        if poly == 0 or poly.degree() <= 0:
            continue
        for f, _ in factor_over_q(poly):
            key = tuple(int(c) for c in f.coeffs())
            factors.setdefault(key, (f, []))
            if reason not in factors[key][1]:
                factors[key][1].append(reason)
    roots = []
    lo_n = None if lo is None else _rational_number(lo)
    hi_n = None if hi is None else _rational_number(hi)
    for f, reasons in factors.values():
        for z in roots_of(f):
            if not z.is_real:
                continue
            if lo_n is not None and compare_real(z, lo_n) <= 0:
                continue
            if hi_n is not None and compare_real(z, hi_n) >= 0:
                continue
            roots.append((z, reasons))
    roots.sort(key=cmp_to_key(lambda u, v: compare_real(u[0], v[0])))
    fam = Family(system.kind, description, [[int(c) for c in f.coeffs()] for f, _ in factors.values()],
                 identically_zero=identically_zero, proven=proven, notes=notes)
    total = 2 * len(roots) + 1
    done = 0
    for z, reasons in roots:
        fam.critical.append(_at_critical(system, z, reasons, identically_zero))
        done += 1
        if progress:
            progress(done, total)
    bounds = [None if lo is None else lo_n] + [z for z, _ in roots] + [None if hi is None else hi_n]
    for left, right in zip(bounds, bounds[1:]):
        sample = _sample(left, right)
        counts = _at_rational(system, sample)
        fam.intervals.append(Interval(left, right, sample, counts["n_physical"], counts["n_real"],
                                      counts["n_complex"], counts["curve"], counts.get("components")))
        done += 1
        if progress:
            progress(done, total)
    return fam


def _sample(left, right) -> fmpq:
    """A simple rational strictly inside the interval (left, right) (None: unbounded)."""
    from math import ceil, floor

    from p3p_classify.exact.algebraic import arb_interval
    if left is None and right is None:
        return fmpq(0)
    if left is None:
        return fmpq(floor(arb_interval(right.real_ball())[0]) - 1)
    if right is None:
        return fmpq(ceil(arb_interval(left.real_ball())[1]) + 1)
    return _gap_rational(left, right)


def _at_rational(system: _System, t: fmpq) -> dict:
    """Exact counts at a rational t (the engine for parameter families; the number-field route for cameras)."""
    if any(d(t) == 0 for d in system.denominators):
        return {"n_physical": None, "n_real": None, "n_complex": None, "curve": False, "defined": False}
    if system.kind == "parameters":
        from p3p_classify.engine.solve import solve_point
        point = tuple(f(t) for f in system.params)
        res = solve_point(point)
        return {"n_physical": None if res.infinite else len(res.solutions),
                "n_real": None if res.infinite else res.n_real,
                "n_complex": None if res.infinite else res.n_complex, "curve": bool(res.infinite),
                "components": list(res.components),
                "multiplicities": None if res.infinite else sorted(pt.multiplicity for pt in res.points)}
    if any(d(t) == 0 for d in system.distances):
        return {"n_physical": None, "n_real": None, "n_complex": None, "curve": False, "defined": False}
    counts = dict(count_solutions(NumberField.rational(t), system.P1, system.P2, system.V))
    counts["components"] = _camera_components(system, t)
    return counts


def _at_critical(system: _System, z: AlgebraicNumber, reasons, identically_zero) -> Critical:
    if z.rational is not None:
        counts = _at_rational(system, z.rational)
        defined = counts.get("defined", True)
    else:
        m = fmpq_poly(z.poly)
        if any(d % m == 0 for d in system.denominators) or (
                system.kind == "camera" and any(d % m == 0 for d in system.distances)):
            defined, counts = False, {}
        else:
            defined = True
            counts = dict(count_solutions(NumberField(m, z), system.P1, system.P2, system.V))
            if system.kind == "parameters":
                counts["components"] = _components_at(system.params, m)
    return Critical(z, list(reasons), defined, counts.get("n_physical"), counts.get("n_real"),
                    counts.get("n_complex"), bool(counts.get("curve")), counts.get("components"),
                    counts.get("multiplicities"))


def _components_at(fns, m: fmpq_poly) -> list:
    """The components at an irrational root of m: the table's zero pattern there, decided exactly."""
    from p3p_classify.engine.classify import applying_sets
    conds = _condition_polynomials(fns)
    values = dict.fromkeys(CONDITIONS, 1)          # conditions no set tests do not matter
    values.update({n: (0 if c % m == 0 else 1) for n, c in conds.items()})
    return sorted({ts.component for ts in applying_sets(values)})


def plot_family(fam: Family, ax=None):
    """Draw n_physical and n_real against t (matplotlib, the ``plot`` extra); returns the axes.

    Each open interval is a flat segment, each critical value a dot at its own count.
    """
    try:                                    # the backend is the caller's: inline in a notebook, Agg in the CLI
        import matplotlib.pyplot as plt
    except ImportError:
        raise ImportError("plotting needs matplotlib: pip install 'p3p_classify[plot]'") from None
    if ax is None:
        _, ax = plt.subplots(figsize=(8, 3.5))
    xs = [float(c.t) for c in fam.critical]
    span = (max(xs) - min(xs)) if len(xs) > 1 else 2.0
    left = xs[0] - 0.15 * span if xs else -1.0
    right = xs[-1] + 0.15 * span if xs else 1.0
    for key, colour in (("n_real", "tab:blue"), ("n_physical", "tab:red")):
        for iv in fam.intervals:
            lo = float(iv.lo) if iv.lo is not None else left
            hi = float(iv.hi) if iv.hi is not None else right
            v = getattr(iv, key)
            if v is not None:
                ax.plot([lo, hi], [v, v], color=colour, lw=2, label=key if iv is fam.intervals[0] else None)
        for c in fam.critical:
            v = getattr(c, key)
            if v is not None:
                ax.plot([float(c.t)], [v], "o", color=colour, ms=4)
    for x in xs:
        ax.axvline(x, color="grey", lw=0.5, ls=":")
    ax.set_xlabel("t")
    ax.set_ylabel("solutions")
    ax.set_title(fam.description, fontsize=8)
    ax.legend(loc="best", fontsize=8)
    return ax
