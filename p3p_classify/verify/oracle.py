"""The independent route: resultant + factorisation over Q + certified roots, no table.

For two plane conics F, G over Q with no common factor: shear u = x - t y (t != 0)
until F is monic in y; then the roots of rho(u) = Res_y(F, G) are the u-coordinates of
the solutions with their intersection multiplicities.  On each irreducible factor
phi(u), the first subresultant h1(u) y + h0(u) gives y = -h0/h1 in Q[u]/phi; if h1
vanishes there, F and G are proportional on that fibre: one solution if the fibre's
quadratic has a double root (as at a common singular point), otherwise two
solutions share u and another shear is tried.  x = u + t y.
"""
from __future__ import annotations

from flint import fmpq_mpoly_ctx, fmpq_poly

from p3p_classify.errors import InternalError
from p3p_classify.exact.algebraic import factor_over_q, image, roots_of
from p3p_classify.exact.bivariate import in_y
from p3p_classify.table.polynomials import es_polynomials

__all__ = ["oracle_solutions", "check_against_oracle", "OracleMismatch"]

_UY = fmpq_mpoly_ctx.get(("u", "y"), "lex")


class OracleMismatch(InternalError):
    """The table-driven engine and the independent route disagree (a failed self-check)."""


def oracle_solutions(P1, P2):
    """All isolated solutions of P1 = P2 = 0 as (x, y, multiplicity), x, y AlgebraicNumbers.

    Returns None when P1 and P2 share a factor (a curve of solutions).
    """
    if P1.gcd(P2).total_degree() > 0:
        return None
    u, y = _UY.gens()
    for t in (1, 2, -1, 3, -2, 5, -3, 7, 11, -5):
        F, G = P1.compose(u + t * y, y, ctx=_UY), P2.compose(u + t * y, y, ctx=_UY)
        Fy, Gy = in_y(F), in_y(G)
        if len(Fy) != 3 or Fy[2].degree() != 0:
            F, G, Fy, Gy = G, F, Gy, Fy
            if len(Fy) != 3 or Fy[2].degree() != 0:
                continue
        rho = in_y(F.resultant(G, "y"))[0]   # free of y
        if rho == 0:
            return None
        # first subresultant: eliminate y^2 (F's y^2 coefficient is a constant)
        if len(Gy) == 3:
            H = [Gy[2] * Fy[k] - Fy[2] * Gy[k] for k in (0, 1)]
        else:
            H = (Gy + [fmpq_poly([0])])[:2]
        out, ok = [], True
        for phi, mult in factor_over_q(rho):
            phiq = fmpq_poly(phi)
            h1, h0 = H[1] % phiq, H[0] % phiq
            if h1 != 0:
                g, s, _ = h1.xgcd(phiq)
                yq = (-h0 * s / g[0]) % phiq
            else:
                # F and G are proportional on this fibre (e.g. a common singular point):
                # one solution iff F's fibre has a double root, otherwise shear again
                f0, f1, f2 = (c % phiq for c in Fy)
                if (f1 * f1 - 4 * f2 * f0) % phiq != 0:
                    ok = False
                    break
                yq = (-f1 / (2 * f2)) % phiq
            xq = (fmpq_poly([0, 1]) + t * yq) % phiq
            for u0 in roots_of(phi):
                out.append((image(xq, u0), image(yq, u0), mult))
        if ok:
            return out
    raise InternalError(f"none of the shears tried separates the solutions of {P1} = {P2} = 0")


def _isolated_next_to_curve(P1, P2):
    """Isolated solutions when P1 = g H1, P2 = g H2 share g: the crossing of the cofactor lines
    H1, H2 (both conics have total degree 2), unless it lies on g.  As (x, y, multiplicity)."""
    g = P1.gcd(P2)
    H1, H2 = P1 / g, P2 / g
    if H1.total_degree() != 1 or H2.total_degree() != 1:
        return []          # one cofactor is a constant: every common zero lies on g
    (a1, b1, c1), (a2, b2, c2) = (_line(H) for H in (H1, H2))
    det = a1 * b2 - a2 * b1
    if det == 0:
        return []          # parallel lines
    x0, y0 = (b1 * c2 - b2 * c1) / det, (a2 * c1 - a1 * c2) / det
    if g(x0, y0) == 0:
        return []
    return [(roots_of(fmpq_poly([-x0, 1]))[0], roots_of(fmpq_poly([-y0, 1]))[0], 1)]


def _line(H):
    """(a, b, c) with H = a x + b y + c."""
    d = H.to_dict()
    return d.get((1, 0), 0), d.get((0, 1), 0), d.get((0, 0), 0)


def _key(num):
    return (tuple(int(c) for c in num.poly.coeffs()),)


def check_against_oracle(result) -> None:
    """Raise :class:`OracleMismatch` unless the oracle finds the same solutions and multiplicities."""
    P1, P2 = es_polynomials(result.params)
    sols = oracle_solutions(P1, P2)
    if sols is None:
        if not result.infinite:
            raise OracleMismatch(f"oracle finds a curve of solutions at {result.params}, engine does not")
        sols = _isolated_next_to_curve(P1, P2)
    elif result.infinite:
        raise OracleMismatch(f"engine reports a curve at {result.params}, oracle does not")
    if len(sols) != len(result.points):
        raise OracleMismatch(f"{len(result.points)} engine solutions vs {len(sols)} oracle solutions at "
                             f"{result.params}")
    unmatched = list(result.points)
    for x, y, m in sols:
        for pt in unmatched:
            if pt.x.equals(x) and pt.y.equals(y):
                if pt.multiplicity != m:
                    raise OracleMismatch(f"multiplicity {pt.multiplicity} vs oracle {m} at {result.params}")
                unmatched.remove(pt)
                break
        else:
            raise OracleMismatch(f"oracle solution ({x!r}, {y!r}) missing from the engine at {result.params}")
