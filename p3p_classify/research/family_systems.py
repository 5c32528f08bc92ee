"""The equations of a one-parameter family over Q[t] (see :mod:`p3p_classify.research.families`):
P1, P2 and V in (t, x, y) with denominators cleared, for parameters rational in t or a camera O(t)
over fixed world points, and the table's conditions along the family (polynomials in t).
"""
from __future__ import annotations

from flint import fmpq, fmpq_poly

from p3p_classify.errors import GeometryError
from p3p_classify.exact import linalg as la
from p3p_classify.research.expressions import RationalFunction
from p3p_classify.research.numberfield import TXY
from p3p_classify.table.decomposition import CONDITIONS, TABLE
from p3p_classify.table.formulas import camera_coplanarity, camera_es, side_parameters

__all__ = ["FamilySystem", "parameter_system", "camera_system", "condition_polynomials", "camera_condition_norms",
           "camera_components", "components_at", "in_t", "USED_CONDITIONS"]


def _lift(poly: fmpq_poly, ctx=TXY):
    """A univariate polynomial in t as an mpoly in ``ctx`` (t is its first variable)."""
    n = ctx.nvars()
    return ctx.from_dict({(i,) + (0,) * (n - 1): c for i, c in enumerate(poly.coeffs()) if c != 0})


def in_t(mp) -> fmpq_poly:
    """An mpoly free of every variable but the first (t) as an fmpq_poly."""
    d = mp.to_dict()
    dense = [fmpq(0)] * (max((e[0] for e in d), default=-1) + 1)
    for e, c in d.items():
        if any(e[1:]):
            raise ValueError("polynomial depends on more than t")
        dense[e[0]] = c
    return fmpq_poly(dense)


class FamilySystem:
    """P1, P2, V in TXY (t, x, y) with denominators cleared, and how to evaluate at one t."""

    def __init__(self, kind, P1, P2, V, denominators, params=None, cosines_rational=True):
        self.kind, self.P1, self.P2, self.V = kind, P1, P2, V
        self.denominators = denominators
        self.params = params


def parameter_system(fns) -> FamilySystem:
    """P1, P2, V of a parameter family: ``fns`` are the five RationalFunctions for p, q, r, a, b."""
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
    return FamilySystem("parameters", P1, P2, V, [f.den for f in fns], params=fns)


def camera_system(points, camera) -> FamilySystem:
    """P1, P2, V of a camera path over rational world points A, B, C: ``camera`` holds the three
    RationalFunctions of O(t); the unknowns are the rescaled xi, eta (rational coefficients)."""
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
    a, b = side_parameters(A, B, C)
    P1, P2, V = camera_es(a, b, dA, dB, dC, gAB, gBC, gAC, x, y)
    sys_ = FamilySystem("camera", P1, P2, V, [c.den for c in O])
    sys_.distances = [in_t(d) for d in (dA, dB, dC)]
    # coplanar rays: G = p^2 + q^2 + r^2 - p q r - 4 is rational in t; its numerator times dA dB dC
    sys_.coplanar = in_t(camera_coplanarity(dA, dB, dC, gAB, gBC, gAC))
    sys_.products = tuple(in_t(2 * g) for g in (gBC, gAC, gAB))      # 2 f_B.f_C, 2 f_A.f_C, 2 f_A.f_B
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


def camera_condition_norms(system) -> dict:
    """name -> the conjugate product (in Q[t]) of each table condition along a camera family."""
    from p3p_classify.table.polynomials import full_polynomial
    P, Q, R = system.products
    NA, NB, NC = system.norms
    a, b = system.sides
    out = {}
    for name in USED_CONDITIONS:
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


def camera_components(system, t: fmpq) -> list:
    """The applying components with the camera at O(t), t rational (exact, over the radicals of the norms)."""
    from p3p_classify.engine.classify import applying_sets
    from p3p_classify.geometry.scenes import exact_vanishing
    a, b = system.sides
    zero = set(exact_vanishing(tuple(c(t) for c in system.products), tuple(n(t) for n in system.norms), a, b,
                               names=USED_CONDITIONS))
    values = dict.fromkeys(CONDITIONS, 1)
    values.update({n: 0 for n in zero})
    return sorted({ts.component for ts in applying_sets(values)})


# the conditions that some triangular set tests: only their zeros change the applying components
USED_CONDITIONS = tuple(c for c in CONDITIONS if any(c in ts.zero or c in ts.nonzero for ts in TABLE))


def condition_polynomials(fns):
    """Each condition of the table on the family: name -> numerator in t (fmpq_poly)."""
    from p3p_classify.table.polynomials import full_polynomial
    out = {}
    for name in USED_CONDITIONS:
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


def components_at(fns, m: fmpq_poly) -> list:
    """The components at an irrational root of m: the table's zero pattern there, decided exactly."""
    from p3p_classify.engine.classify import applying_sets
    conds = condition_polynomials(fns)
    values = dict.fromkeys(CONDITIONS, 1)          # conditions no set tests do not matter
    values.update({n: (0 if c % m == 0 else 1) for n, c in conds.items()})
    return sorted({ts.component for ts in applying_sets(values)})
