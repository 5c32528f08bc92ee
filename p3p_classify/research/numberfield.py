"""Exact solution counts of a bivariate system whose coefficients lie in a real number field.

The engine solves ES at rational parameters.  A family's critical values are algebraic
numbers t0, and a camera at a rational position has irrational cosines; in both cases the
system, written suitably, has coefficients in K = Q(t0) = Q[t]/(m) with m irreducible and
t0 one real root of m.  This module counts the distinct complex, real and physical
solutions of two polynomials P1, P2 in (t, u, y) over K, exactly:

* a shear u = x + s y (s rational) is chosen so that P1 keeps a constant y^2 coefficient
  (nonzero in K) and the first subresultant ``A(u) y + B(u) = a2 P2 - b2 P1`` has
  ``gcd(F, A) = 1`` with F the squarefree part of ``E = Res_y(P1, P2)`` in K[u]: then
  every root u* of E carries exactly one solution, y = -B(u*)/A(u*), and the order of u*
  in E is that solution's intersection multiplicity (P1 is monic in y up to a unit);
* the roots of F are isolated by certified ball arithmetic (F is squarefree over K, its
  coefficients are balls around exact numbers); a root is real when its ball meets the
  real axis and no other root's ball meets its mirror image (its conjugate is then itself);
* signs of x, y and v at a real solution come from balls; a ball that meets 0 is settled
  by an exact gcd in K[u] (does the numerator vanish at this root?).

No float decides anything: every decision is either an exact computation in K or a
ball that excludes a value.  Every refinement follows the one precision policy
(:mod:`p3p_classify.exact.precision`): no built-in cap, so valid input is always decided; a cap
the caller sets (``set_precision_cap``) raises :class:`~p3p_classify.errors.PrecisionError`.

>>> from flint import fmpq_mpoly_ctx, fmpq_poly
>>> K = NumberField(fmpq_poly([-2, 0, 1]), 1)           # Q(sqrt 2), the positive root
>>> t, x, y = TXY.gens()
>>> count_solutions(K, x * x - t * t, y - x, x)["n_real"]   # x = +-sqrt2, y = x
2
"""
from __future__ import annotations

from functools import lru_cache
from math import lcm

from flint import acb, acb_poly, arb, fmpq, fmpq_mpoly_ctx, fmpq_poly, fmpz_poly

from p3p_classify.errors import InternalError
from p3p_classify.exact.algebraic import AlgebraicNumber, eval_q, roots_of
from p3p_classify.exact.bivariate import inverse_mod
from p3p_classify.exact.isolation import isolate
from p3p_classify.exact.precision import BASE_PREC, check_precision, next_precision, precision

__all__ = ["NumberField", "count_solutions", "TXY", "TUY"]

TXY = fmpq_mpoly_ctx.get(("t", "x", "y"), "lex")
TUY = fmpq_mpoly_ctx.get(("t", "u", "y"), "lex")
_TU = fmpq_mpoly_ctx.get(("t", "u"), "lex")
SHEARS = (fmpq(1, 3), fmpq(-2, 5), fmpq(3, 7), fmpq(-5, 11), fmpq(7, 13), fmpq(2), fmpq(-3), fmpq(11, 17))
#: Precision of the first isolation of a polynomial's roots over K (then refined by the policy).
ISOLATION_PREC = 2 * BASE_PREC


class NumberField:
    """K = Q[t]/(m), m irreducible over Q, embedded in R by one real root t0 of m.

    ``root`` is an :class:`AlgebraicNumber` (a real root of m) or a rational (then m = t - root).
    """

    def __init__(self, m: fmpq_poly, root):
        if isinstance(root, AlgebraicNumber):
            self.root_number = root
            self._rational = root.rational
        else:
            self.root_number = None
            self._rational = fmpq(root)
            m = fmpq_poly([-self._rational, 1])
        self.m = fmpq_poly(m)

    @property
    def is_rational(self) -> bool:
        """K = Q (t0 rational, m = t - t0)."""
        return self._rational is not None

    @classmethod
    def rational(cls, value) -> "NumberField":
        """K = Q with t0 = value."""
        return cls(fmpq_poly([-fmpq(value), 1]), fmpq(value))

    def reduce(self, c: fmpq_poly) -> fmpq_poly:
        return c % self.m

    def inverse(self, c: fmpq_poly) -> fmpq_poly:
        if c == 0:
            raise ZeroDivisionError("inverse of 0 in a number field")
        return inverse_mod(c, self.m)

    def ball(self, c: fmpq_poly, prec: int) -> acb:
        """A ball around the real value c(t0)."""
        with precision(prec):
            if self._rational is not None:
                return acb(eval_q(c, acb(self._rational)).real)
            return acb(eval_q(c, self.root_number.ball(prec)).real)

    def sign(self, c: fmpq_poly) -> int:
        """Exact sign of c(t0): 0 exactly when m divides c, else balls until they exclude 0."""
        c = self.reduce(c)
        if c == 0:
            return 0
        prec = BASE_PREC
        while True:                    # c(t0) != 0 (m is irreducible and does not divide c): the balls exclude 0
            v = self.ball(c, prec).real
            if v > 0:
                return 1
            if v < 0:
                return -1
            prec = next_precision(prec, "the sign of a number-field element")


# ---- polynomials in u over K: lists of reduced fmpq_poly (in t), low degree first ------------------

def _trim(f: list) -> list:
    while f and f[-1] == 0:
        f.pop()
    return f


def _sub(K, f, g):
    n = max(len(f), len(g))
    z = fmpq_poly([0])
    return _trim([K.reduce((f[i] if i < len(f) else z) - (g[i] if i < len(g) else z)) for i in range(n)])


def _scale(K, c, f):
    return _trim([K.reduce(c * a) for a in f])


def _divmod(K, f, g):
    f, g = list(f), _trim(list(g))
    if not g:
        raise ZeroDivisionError("division by the zero polynomial")
    inv = K.inverse(g[-1])
    quotient = [fmpq_poly([0])] * max(len(f) - len(g) + 1, 0)
    while len(_trim(f)) >= len(g):
        shift = len(f) - len(g)
        c = K.reduce(f[-1] * inv)
        quotient[shift] = c
        f = _sub(K, f, [fmpq_poly([0])] * shift + _scale(K, c, g))
    return _trim(quotient), f


def _gcd(K, f, g):
    f, g = _trim(list(f)), _trim(list(g))
    while g:
        f, g = g, _divmod(K, f, g)[1]
    return _scale(K, K.inverse(f[-1]), f) if f else f


def _derivative(K, f):
    return _trim([K.reduce(i * f[i]) for i in range(1, len(f))])


def _yun(K, f):
    """Squarefree decomposition: [(g_i, i)] with f = lc * prod g_i^i, each g_i squarefree, coprime."""
    out, i = [], 1
    d = _derivative(K, f)
    a = _gcd(K, f, d)
    b = _divmod(K, f, a)[0]
    c = _divmod(K, d, a)[0]
    dd = _sub(K, c, _derivative(K, b))
    while len(b) > 1:
        a = _gcd(K, b, dd)
        if len(a) > 1:
            out.append((a, i))
        b = _divmod(K, b, a)[0]
        c = _divmod(K, dd, a)[0]
        dd = _sub(K, c, _derivative(K, b))
        i += 1
    return out


def _balls(K, f, prec):
    with precision(prec):
        return acb_poly([K.ball(c, prec) for c in f])


def _isolate(K, f, prec=ISOLATION_PREC, tol=False):
    """(isolating balls of the roots of the squarefree f in K[u], certified by arb; the precision used).

    Over Q the exact layer isolates; otherwise arb's ``roots()`` at ``prec`` (with ``tol`` refined to
    a radius of about 2^(-prec/2)) and, where it cannot certify, :func:`_isolate_by_norm`.
    """
    prec = check_precision(prec, "isolating the roots of a polynomial over a number field")
    if K.is_rational:                  # exact rational coefficients: the exact layer's isolation, which
        den = 1                        # also separates tight clusters (arb's roots() needs ~2^(k/32) bits at 2^-k)
        for c in f:
            den = lcm(den, int(c[0].q)) if c != 0 else den
        ints = fmpz_poly([int(c[0] * den) if c != 0 else 0 for c in f])
        return list(isolate(ints, prec)), prec
    for _ in range(3):                 # arb first, while it is cheap: it certifies ordinary roots at once
        try:
            with precision(prec):
                return _balls(K, f, prec).roots(tol=arb(2) ** (-(prec // 2)) if tol else None,
                                                maxprec=4 * prec), prec
        except ValueError:
            prec = next_precision(prec, "isolating the roots of a polynomial over a number field")
    return _isolate_by_norm(K, f, prec)      # e.g. a tight cluster: roots() gains only ~32 bits of it per doubling


def _isolate_by_norm(K, f, prec):
    """:func:`_isolate` through the norm N = Res_t(m, f) in Q[u]: its roots, isolated by the exact layer
    (tight clusters included), hold f's; balls of f(t0, z) that exclude 0 drop the others."""
    candidates = _norm_roots(tuple(K.m.coeffs()), tuple(tuple(c.coeffs()) for c in f))
    n = len(f) - 1
    while True:
        values = [_eval_ball(K, f, z.ball(prec), prec) for z in candidates]
        candidates = [z for z, v in zip(candidates, values) if v.real.contains(0) and v.imag.contains(0)]
        if len(candidates) < n:
            raise InternalError("lost a root of a polynomial over a number field among the roots of its norm")
        if len(candidates) == n:       # the n roots of f (f is squarefree: n distinct roots, all among N's)
            return [z.ball(prec) for z in candidates], prec
        prec = next_precision(prec, "isolating the roots of a polynomial over a number field")


@lru_cache(maxsize=256)
def _norm_roots(m: tuple, f: tuple) -> list:
    """The distinct roots (AlgebraicNumber) of Res_t(m(t), f(t, u)) in Q[u], the product of f's conjugates."""
    M = _TU.from_dict({(i, 0): c for i, c in enumerate(m) if c != 0})
    F = _TU.from_dict({(i, j): c for j, row in enumerate(f) for i, c in enumerate(row) if c != 0})
    N = M.resultant(F, "t")
    dense = [fmpq(0)] * (N.degrees()[1] + 1) if N != 0 else []
    for (_, j), c in N.to_dict().items():
        dense[j] = c
    return roots_of(fmpq_poly(dense))


def _is_real(i, roots, prec) -> bool | None:
    """Is root i real (True: its ball meets the real axis and no other root's ball meets its mirror
    image), not real (False: its ball misses the axis), or not yet known (None)?"""
    z = roots[i]
    if not z.imag.contains(0):
        return False
    with precision(prec):              # conjugate() rounds to flint's precision: at 53 bits the mirror of a
        mirror = z.conjugate()         # tight ball grew over a close real neighbour, and nothing was decided
    if all(not mirror.overlaps(w) for j, w in enumerate(roots) if j != i):
        return True
    return None


def _in_u(K, mp, var: int, drop: int | None = None) -> list:
    """The coefficients (in K) of powers of the variable ``var`` of an mpoly in (t, u, y) free of ``drop``."""
    rows: dict[int, dict[int, fmpq]] = {}
    for exps, c in mp.to_dict().items():
        rows.setdefault(exps[var], {})[exps[0]] = c
    out = []
    for k in range(max(rows, default=-1) + 1):
        d = rows.get(k, {})
        dense = [fmpq(0)] * (max(d, default=-1) + 1)
        for i, c in d.items():
            dense[i] = c
        out.append(K.reduce(fmpq_poly(dense)))
    return _trim(out)


def _eval_ball(K, f, z, prec):
    with precision(prec):
        total = acb(0)
        for c in reversed(f):
            total = total * z + K.ball(c, prec)
        return total


def _shear(P, s):
    t, u, y = TUY.gens()
    return P.compose(t, u - s * y, y, ctx=TUY)


def _y_coefficients(K, P):
    """P in (t, u, y) as {k: K[u] coefficient of y^k}."""
    rows: dict[int, dict] = {}
    for (i, j, k), c in P.to_dict().items():
        rows.setdefault(k, {}).setdefault(j, {})[i] = c
    out = {}
    for k, by_u in rows.items():
        coeffs = []
        for j in range(max(by_u) + 1):
            d = by_u.get(j, {})
            dense = [fmpq(0)] * (max(d, default=-1) + 1)
            for i, c in d.items():
                dense[i] = c
            coeffs.append(K.reduce(fmpq_poly(dense)))
        out[k] = _trim(coeffs)
    return out


def count_solutions(K: NumberField, P1, P2, V=None, positive=True) -> dict:
    """Distinct complex, real and physical solutions of P1 = P2 = 0 over K (polynomials in TXY).

    Physical: real with x > 0, y > 0 and V(x, y) > 0 (V omitted: no condition).  Returns
    ``{"curve": bool, "n_complex", "n_real", "n_physical", "multiplicities": [sorted, of every
    distinct solution], "physical_multiplicities": [...]}``; on a curve of solutions the counts
    are None.  P1 must have total degree 2 with a nonzero y^2 coefficient after some shear.
    """
    for s in SHEARS:
        S1, S2 = _shear(P1, s), _shear(P2, s)
        c1 = _y_coefficients(K, S1)
        if 2 not in c1 or len(c1[2]) != 1 or any(k > 2 for k in c1):
            continue                       # need a constant nonzero y^2 coefficient in K
        E = _in_u(K, S1.resultant(S2, "y"), 1)
        if not E:
            return {"curve": True, "n_complex": None, "n_real": None, "n_physical": None,
                    "multiplicities": None, "physical_multiplicities": None}
        c2 = _y_coefficients(K, S2)
        z = [fmpq_poly([0])]
        a2, b2 = c1[2][0], (c2.get(2) or z)[0]
        # a2 * S2 - b2 * S1 = A(u) y + B(u)
        A = _sub(K, _scale(K, a2, c2.get(1, [])), _scale(K, b2, c1.get(1, [])))
        B = _sub(K, _scale(K, a2, c2.get(0, [])), _scale(K, b2, c1.get(0, [])))
        parts = _yun(K, E) if len(E) > 1 else []
        F = [fmpq_poly([1])]
        for g, _ in parts:
            F = _trim(_mul(K, F, g))
        pieces = [(F, A, B)]
        G = _gcd(K, F, A) if len(F) > 1 else []
        if len(G) > 1:
            # at a root of G the subresultant vanishes: P2 is a multiple of P1 on the line u = u*, so the
            # fibre is the root set of the quadratic P1(u*, y); it is one point iff its discriminant vanishes
            p1y = [c1.get(k, []) for k in (0, 1)]
            disc = _sub(K, _mul(K, p1y[1] or z, p1y[1] or z), _scale(K, 4 * a2, p1y[0] or z))
            if _divmod(K, disc, G)[1]:
                continue                   # some fibre may hold two solutions: try another shear
            pieces = [(_divmod(K, F, G)[0], A, B), (G, [K.reduce(2 * a2)], p1y[1])]
        return _classify_roots(K, s, pieces, parts, V, positive)
    raise InternalError("no admissible shear found for a bivariate system over a number field")


def _mul(K, f, g):
    out = [fmpq_poly([0])] * (len(f) + len(g) - 1)
    for i, a in enumerate(f):
        for j, b in enumerate(g):
            out[i + j] = out[i + j] + a * b
    return [K.reduce(c) for c in out]


def _classify_roots(K, s, pieces, parts, V, positive):
    """Counts over the roots of E.  ``parts``: E's squarefree decomposition [(g, m)]; ``pieces``:
    [(F_i, A_i, B_i)] with F = prod F_i, the roots of F_i carrying y = -B_i/A_i and x = u - s y.
    Each root is isolated in g_m restricted to one piece, so it carries its multiplicity m."""
    out = {"curve": False, "n_complex": 0, "n_real": 0, "n_physical": 0, "multiplicities": [],
           "physical_multiplicities": []}
    for g, m in parts:
        for F, A, B in pieces:
            h = _gcd(K, g, F)
            if len(h) <= 1:
                continue
            roots, prec = _isolate(K, h)
            flags = [_is_real(i, roots, prec) for i in range(len(roots))]
            while None in flags:       # refine all balls together: one list, so indices keep their roots
                roots, prec = _isolate(K, h, next_precision(prec, "deciding whether a root is real"), tol=True)
                flags = [_is_real(i, roots, prec) for i in range(len(roots))]
            for i, flag in enumerate(flags):
                out["n_complex"] += 1
                out["multiplicities"].append(m)
                if flag:
                    out["n_real"] += 1
                    if _physical(K, s, h, roots[i], A, B, V, positive):
                        out["n_physical"] += 1
                        out["physical_multiplicities"].append(m)
    out["multiplicities"].sort()
    out["physical_multiplicities"].sort()
    return out


def _physical(K, s, F, z, A, B, V, positive) -> bool:
    """x > 0, y > 0, V > 0 at the real solution with u-root in ball z, decided exactly."""
    # y = -B/A, x = u - s y; signs of y and x are those of -B*A and (u A + s B) * A (A != 0 here)
    uA_sB = _sub(K, [fmpq_poly([0])] + A, _scale(K, fmpq_poly([-s]), B))
    tests = [_scale(K, fmpq_poly([-1]), _mul(K, B, A)), _mul(K, uA_sB, A)] if positive else []
    if V is not None:
        tests.append(_v_numerator(K, s, V, A, B))
    for f in tests:
        if _sign_at_root(K, F, z, f) <= 0:
            return False
    return True


def _v_numerator(K, s, V, A, B):
    """A^(2d) * V(u - s y, y) with y = -B/A: a polynomial in u (d = total degree of V, even powers keep the sign)."""
    out = [fmpq_poly([0])]
    degree = V.total_degree()
    for (i, j, k), c in V.to_dict().items():
        # term c t^i x^j y^k, x = (u A + s B)/A, y = -B/A
        num_x = _sub(K, [fmpq_poly([0])] + A, _scale(K, fmpq_poly([-s]), B))
        term = [K.reduce(fmpq_poly([0] * i + [c]))]
        for _ in range(j):
            term = _mul(K, term, num_x)
        for _ in range(k):
            term = _mul(K, term, _scale(K, fmpq_poly([-1]), B))
        for _ in range(2 * degree - j - k):
            term = _mul(K, term, A)
        n = max(len(out), len(term))
        z = fmpq_poly([0])
        out = [K.reduce((out[m] if m < len(out) else z) + (term[m] if m < len(term) else z)) for m in range(n)]
    return _trim(out)


def _sign_at_root(K, F, z, f) -> int:
    """Exact sign of f(u*) at the real root u* of F isolated by the ball z."""
    if not f:
        return 0
    prec = ISOLATION_PREC
    value = _eval_ball(K, f, z, prec).real
    if not value.contains(0):
        return 1 if value > 0 else -1
    g = _gcd(K, F, f)
    if len(g) > 1:
        # does u* belong to g?  g's roots are roots of F; match them to z.  Terminates: once the balls
        # are small, one root of F meets z, and either no root of g meets it or one meets it alone
        work = prec
        while True:
            groots, _ = _isolate(K, g, work, tol=True)
            froots, work = _isolate(K, F, work, tol=True)
            mine = [w for w in froots if w.overlaps(z)]
            if len(mine) == 1:
                hit = [w for w in groots if w.overlaps(mine[0])]
                others = [w for w in groots if any(w.overlaps(v) for v in froots if v is not mine[0])]
                if not hit:
                    break
                if len(hit) == 1 and not any(h is o for h in hit for o in others):
                    return 0
            work = next_precision(work, "deciding whether a root over a number field is a common root")
    # f(u*) != 0: refine the root until the value's ball excludes 0
    work = prec
    while True:
        work = next_precision(work, "the sign of a polynomial at a root over a number field")
        froots, work = _isolate(K, F, work, tol=True)
        mine = [w for w in froots if w.overlaps(z)]
        if len(mine) == 1:
            z = mine[0]
            with precision(work):
                z = acb(z.real)
            value = _eval_ball(K, f, z, work).real
            if not value.contains(0):
                return 1 if value > 0 else -1


def multiplicity_at(K: NumberField, P1, P2, x0, y0) -> int:
    """Intersection multiplicity of P1 = P2 = 0 at the rational point (x0, y0) (0 if it is no solution).

    With an admissible shear (see :func:`count_solutions`) the fibre over u0 = x0 + s y0 is the one
    point (x0, y0), so the multiplicity is the order of u0 as a root of E = Res_y.
    """
    x0, y0 = fmpq(x0), fmpq(y0)
    for s in SHEARS:
        S1, S2 = _shear(P1, s), _shear(P2, s)
        c1 = _y_coefficients(K, S1)
        if 2 not in c1 or len(c1[2]) != 1 or any(k > 2 for k in c1):
            continue
        E = _in_u(K, S1.resultant(S2, "y"), 1)
        if not E:
            raise InternalError("multiplicity on a curve of solutions")
        u0 = x0 + s * y0
        # the fibre over u0 must be one point: another solution with the same u would share the root
        c2 = _y_coefficients(K, S2)
        z = [fmpq_poly([0])]
        a2, b2 = c1[2][0], (c2.get(2) or z)[0]
        A = _sub(K, _scale(K, a2, c2.get(1, [])), _scale(K, b2, c1.get(1, [])))
        if not A or K.sign(sum((c * u0 ** i for i, c in enumerate(A)), fmpq_poly([0]))) == 0:
            continue
        order, f = 0, E
        line = [K.reduce(fmpq_poly([-u0])), fmpq_poly([1])]
        while True:
            quotient, rest = _divmod(K, f, line)
            if rest:
                return order
            order, f = order + 1, quotient
    raise InternalError("no admissible shear for a multiplicity")
