"""Intersection multiplicities of p1 = p2 = 0 at isolated solutions, exactly.

A solution is simple (multiplicity 1) exactly when the Jacobian of ES does not
vanish there.  Otherwise the multiplicity is read off a sheared resultant: with
u = x - t y and p1 monic in y after the shear (its y^2 coefficient is a nonzero
constant), Res_y(p1, p2)(u) = c * prod (u - u_P)^(I_P) over the affine solutions P.
A shear t is accepted when the resultant has as many distinct roots as ES has
distinct solutions, so that no two solutions share u.
"""
from __future__ import annotations

from flint import fmpq_mpoly_ctx

from p3p_classify.errors import InternalError
from p3p_classify.exact.algebraic import eval_q
from p3p_classify.exact.precision import BASE_PREC, next_precision, precision
from p3p_classify.exact.bivariate import in_y
from p3p_classify.table.polynomials import es_polynomials

__all__ = ["intersection_multiplicities", "isolated_multiplicities", "jacobian"]

_UY = fmpq_mpoly_ctx.get(("u", "y"), "lex")


def jacobian(P1, P2):
    """det of the Jacobian of (P1, P2) with respect to (x, y), as a polynomial."""
    return P1.derivative("x") * P2.derivative("y") - P1.derivative("y") * P2.derivative("x")


def _sheared(P, t):
    u, y = _UY.gens()
    return P.compose(u + t * y, y, ctx=_UY)


def intersection_multiplicities(params, points) -> None:
    """Set ``.multiplicity`` on every point (the list must hold all distinct complex solutions)."""
    P1, P2 = es_polynomials(params)
    J = in_y(jacobian(P1, P2))
    singular = [pt for pt in points if pt.vanishes(J)]
    for pt in points:
        pt.multiplicity = 1
    if not singular:
        return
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
    P1, P2 = es_polynomials(params)
    J = in_y(jacobian(P1, P2))
    for pt in points:
        if pt.vanishes(J):
            raise InternalError(f"singular isolated solution next to a curve at {params} (proved impossible)")
        pt.multiplicity = 1
