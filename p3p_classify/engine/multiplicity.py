"""Intersection multiplicities of p1 = p2 = 0 at isolated solutions, exactly.

First the unsheared resultant: where p1 or p2 has a nonzero constant y^2 coefficient (that is,
unless a = 1 and b = 0), rho(x) = Res_y(p1, p2) = c * prod (x - x_P)^(I_P) over the affine
solutions P, so the exponent m of the irreducible phi of x_P in rho is the sum of I_P over the
solutions above x_P.  The solutions above the conjugates of x_P are conjugate, so the same
number k lies above each root of phi (k = the solutions with x a root of phi, over deg phi), each
with I_P >= 1: k = 1 gives I_P = m, and k = m gives I_P = 1 for all k.  These tests are exact
(divisibility of polynomials over Q, counts).

The rest (1 < k < m, or a = 1 and b = 0): a solution is simple
(multiplicity 1) exactly when the Jacobian of ES does not vanish there.  Otherwise the
multiplicity is read off a sheared resultant: with u = x - t y and p1 monic in y after the
shear (its y^2 coefficient is a nonzero constant), Res_y(p1, p2)(u) = c * prod (u - u_P)^(I_P)
over the affine solutions P.  A shear t is accepted when the resultant has as many distinct
roots as ES has distinct solutions, so that no two solutions share u.
"""
from __future__ import annotations

from flint import fmpq_mpoly_ctx, fmpq_poly

from p3p_classify.engine.specialise import es_in_y
from p3p_classify.errors import InternalError
from p3p_classify.exact.algebraic import eval_q
from p3p_classify.exact.bivariate import in_y
from p3p_classify.exact.precision import BASE_PREC, next_precision, precision
from p3p_classify.table.polynomials import es_polynomials

__all__ = ["intersection_multiplicities", "isolated_multiplicities", "jacobian", "resultant_y"]

_UY = fmpq_mpoly_ctx.get(("u", "y"), "lex")


def _mul(A, B):
    out = [fmpq_poly([0])] * (len(A) + len(B) - 1)
    for i, a in enumerate(A):
        for j, b in enumerate(B):
            out[i + j] = out[i + j] + a * b
    return out


def jacobian(F1, F2) -> list[fmpq_poly]:
    """det of the Jacobian of (F1, F2) with respect to (x, y), for polynomials in the ``in_y`` form
    (coefficients in Q[x] of y^0, y^1, ...; see :mod:`p3p_classify.exact.bivariate`); the same form back."""
    def d_dx(F):
        return [c.derivative() for c in F]

    def d_dy(F):
        return [j * F[j] for j in range(1, len(F))] or [fmpq_poly([0])]
    A, B = _mul(d_dx(F1), d_dy(F2)), _mul(d_dy(F1), d_dx(F2))
    n = max(len(A), len(B))
    zero = fmpq_poly([0])
    return [(A[k] if k < len(A) else zero) - (B[k] if k < len(B) else zero) for k in range(n)]


def resultant_y(F, G) -> fmpq_poly:
    """Res_y(F, G) in Q[x] for F of y-degree 2 and G of y-degree at most 2 (``in_y`` forms), written out."""
    f0, f1, f2 = F
    if len(G) == 3:
        g0, g1, g2 = G
        return (f2 * g0 - f0 * g2) ** 2 - (f2 * g1 - f1 * g2) * (f1 * g0 - f0 * g1)
    if len(G) == 2:
        g0, g1 = G
        return f2 * g0 * g0 - f1 * g0 * g1 + f0 * g1 * g1
    return G[0] * G[0]


def _monic_in_y(F) -> bool:
    return len(F) == 3 and F[2].degree() == 0


def _from_resultant(F1, F2, points) -> list:
    """Set the multiplicities that the unsheared resultant decides (module docstring); the others' points back."""
    if _monic_in_y(F2):
        F1, F2 = F2, F1
    elif not _monic_in_y(F1):
        return list(points)
    _, sqf = resultant_y(F1, F2).factor_squarefree()
    phis = [pt.phi for pt in points]
    left = []
    for pt, phi in zip(points, phis):
        m = next((k for f, k in sqf if f % phi == 0), None)
        if m is None:           # no solution (a wrong table row); left to the general route, as before
            left.append(pt)
        else:
            k = sum(1 for other in phis if other == phi) // phi.degree()    # solutions above each root of phi
            if k == 1:
                pt.multiplicity = m
            elif k == m:
                pt.multiplicity = 1
            else:
                left.append(pt)
    return left


def _sheared(P, t):
    u, y = _UY.gens()
    return P.compose(u + t * y, y, ctx=_UY)


def intersection_multiplicities(params, points) -> None:
    """Set ``.multiplicity`` on every point (the list must hold all distinct complex solutions)."""
    if not points:
        return
    F1, F2 = es_in_y(params)
    left = _from_resultant(F1, F2, points)
    if not left:
        return
    J = jacobian(F1, F2)
    singular = [pt for pt in left if pt.vanishes(J)]
    for pt in left:
        pt.multiplicity = 1
    if not singular:
        return
    P1, P2 = es_polynomials(params)
    for t in (1, 2, -1, 3, -2, 5, 7, -3, 11, 13):
        S1, S2 = _sheared(P1, t), _sheared(P2, t)
        if S1.degrees()[1] < 2 or not _y2_constant(S1):
            S1, S2 = S2, S1
            if S1.degrees()[1] < 2 or not _y2_constant(S1):
                continue
        res = S1.resultant(S2, "y")
        rho = in_y(res)[0]   # res is free of y
        if rho == 0:
            continue
        _, sqf = rho.factor_squarefree()
        if sum(f.degree() for f, _ in sqf) != len(points):
            continue
        for pt in singular:
            pt.multiplicity = _which_factor(sqf, pt, t)
        return
    raise InternalError(f"no separating shear found among 10 at {params}")


def _y2_constant(S) -> bool:
    terms = {e: c for e, c in S.to_dict().items() if e[1] == 2}
    return len(terms) == 1 and (0, 2) in terms


def _which_factor(sqf, pt, t) -> int:
    prec = BASE_PREC
    while True:
        xb, yb = pt.balls(prec)
        with precision(prec):
            u = xb - t * yb
            hits = [m for f, m in sqf if eval_q(f, u).contains(0)]
        if len(hits) == 1:
            return hits[0]
        # distinct factors separate at some finite precision: no cap unless a caller set one
        prec = next_precision(prec, "separating the sheared resultant's factors at a singular solution")


# ---- isolated solutions next to a curve of solutions ------------------------------------------------
#
# Where p1 = g h1 and p2 = g h2 share the curve g, an isolated solution P has g(P) != 0, so g is
# a unit near P: I_P(p1, p2) = I_P(h1, h2) and det J(p1, p2)(P) = g(P)^2 det J(h1, h2)(P).  p1 and
# p2 always have total degree 2 (their x^2, y^2 coefficients -a, 1 - a cannot both vanish), so an
# isolated solution only exists when g is a line, h1 and h2 are two distinct lines, and P is
# their one transversal crossing: multiplicity 1, and det J(p1, p2)(P) != 0, which is checked.

def isolated_multiplicities(params, points) -> None:
    """Set ``.multiplicity`` (= 1, verified by the Jacobian) on isolated solutions next to a curve."""
    if not points:
        return
    J = jacobian(*es_in_y(params))
    for pt in points:
        if pt.vanishes(J):
            raise InternalError(f"singular isolated solution next to a curve at {params} (proved impossible)")
        pt.multiplicity = 1
