"""Intersection multiplicities of p1 = p2 = 0 at isolated solutions, exactly.

* The unsheared resultant: where p1 or p2 has a nonzero constant y^2 coefficient (that is, unless
  a = 1 and b = 0), rho(x) = Res_y(p1, p2) = c * prod (x - x_P)^(I_P) over the affine solutions P,
  so the exponent m of the irreducible phi of x_P in rho is the sum of I_P over the solutions
  above x_P.  The solutions above the conjugates of x_P are conjugate, so the same number k lies
  above each root of phi (k = the solutions with x a root of phi, over deg phi), each with
  I_P >= 1: k = 1 gives I_P = m, and k = m gives I_P = 1.  Exact: divisibility over Q, counts.
  A set whose f is Res_y(p1, p2) (R) hands over its factorisation, so nothing is factorised again.
  Since deg rho = the sum of I_P, each >= 1, rho of degree the number of distinct solutions makes every
  solution simple: then rho is not factorised at all (nor computed: its degree is read off the classifier's
  exact values of R's named coefficients).
* The Jacobian: a solution is simple (multiplicity 1) exactly when det J does not vanish there
  (at a rational solution, its exact value).  When every solution is rational this test comes first
  and the resultant only serves the singular ones.
* A sheared resultant for the singular solutions the first test leaves: with u = x - t y and p1
  monic in y after the shear (its y^2 coefficient is a nonzero constant), Res_y(p1, p2)(u) =
  c * prod (u - u_P)^(I_P) over the affine solutions P.  A shear t is accepted when the resultant
  has as many distinct roots as ES has distinct solutions, so that no two solutions share u.
"""
from __future__ import annotations

from functools import lru_cache

from flint import fmpq_mpoly_ctx, fmpq_poly

from p3p_classify.engine.specialise import conic_at, is_es_resultant, named_coefficients
from p3p_classify.errors import InternalError
from p3p_classify.exact.algebraic import eval_q
from p3p_classify.exact.bivariate import in_y
from p3p_classify.exact.precision import BASE_PREC, next_precision, precision
from p3p_classify.table.polynomials import es_polynomials

__all__ = ["intersection_multiplicities", "isolated_multiplicities", "jacobian", "resultant_y"]

_UY = fmpq_mpoly_ctx.get(("u", "y"), "lex")


def _conic(F) -> tuple:
    """(A, B, C, D, E) of F = A x^2 + B x y + C y^2 + D x + E y + const, from its ``in_y`` form."""
    if len(F) > 3 or any(c.degree() > 2 - j for j, c in enumerate(F)):
        raise InternalError(f"not a conic: {F}")
    row = list(F) + [fmpq_poly([0])] * (3 - len(F))
    return row[0][2], row[1][1], row[2][0], row[0][1], row[1][0]


def jacobian(F1, F2) -> list[fmpq_poly]:
    """det of the Jacobian of the conics (F1, F2) with respect to (x, y), both in the ``in_y`` form
    (coefficients in Q[x] of y^0, y^1, ...; see :mod:`p3p_classify.exact.bivariate`); the same form back.

    With F = A x^2 + B x y + C y^2 + D x + E y + const: F_x = 2A x + B y + D, F_y = B x + 2C y + E,
    and det J = F1_x F2_y - F1_y F2_x, expanded.
    """
    return _jacobian_rows(_conic(F1), _conic(F2))


def _jacobian_rows(K1, K2) -> list[fmpq_poly]:
    """:func:`jacobian` from the conic coefficients (A, B, C, D, E, ...) of the two conics."""
    A1, B1, C1, D1, E1 = K1[:5]
    A2, B2, C2, D2, E2 = K2[:5]
    return [fmpq_poly([D1 * E2 - E1 * D2, 2 * (A1 * E2 - A2 * E1) + D1 * B2 - B1 * D2, 2 * (A1 * B2 - A2 * B1)]),
            fmpq_poly([B1 * E2 - E1 * B2 + 2 * (C2 * D1 - C1 * D2), 4 * (A1 * C2 - A2 * C1)]),
            fmpq_poly([2 * (B1 * C2 - B2 * C1)])]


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


def _high_degree(K1, K2):
    """deg Res_y(p1, p2) when it is 4 or 3, else None, from the conic coefficients (A, B, C, D, E, F) of p1, p2
    (p1's C nonzero): the x^4 and x^3 coefficients of :func:`resultant_y` of their rows, written out.  With
    u = C1 A2 - A1 C2, w = C1 B2 - B1 C2, z = B1 A2 - A1 B2 (the top coefficients of f2 g0 - f0 g2, f2 g1 - f1 g2,
    f1 g0 - f0 g1) and u1, w0, z2 the next ones: x^4: u^2 - w z; x^3: 2 u u1 - (w z2 + w0 z)."""
    A1, B1, C1, D1, E1, _ = K1
    A2, B2, C2, D2, E2, _ = K2
    u, w, z = C1 * A2 - A1 * C2, C1 * B2 - B1 * C2, B1 * A2 - A1 * B2
    if u * u != w * z:
        return 4
    u1, w0, z2 = C1 * D2 - D1 * C2, C1 * E2 - E1 * C2, B1 * D2 + E1 * A2 - A1 * E2 - D1 * B2
    return 3 if 2 * u * u1 != w * z2 + w0 * z else None


def _rows(conic) -> list[fmpq_poly]:
    """The ``in_y`` form (three rows) of A x^2 + B x y + C y^2 + D x + E y + F from (A, B, C, D, E, F)."""
    A, B, C, D, E, F = conic
    return [fmpq_poly([F, D, A]), fmpq_poly([E, B]), fmpq_poly([C])]


@lru_cache(maxsize=None)
def _resultant_row():
    """The named coefficients of the table polynomial that is Res_y(p1, p2), constant first, or None."""
    from p3p_classify.table.decomposition import POLYNOMIALS
    rows = ((named_coefficients(n), n) for n in POLYNOMIALS)
    return next((named[0][1] for named, n in rows if named is not None and len(named) == 1 and is_es_resultant(n)),
                None)


def _resultant_degree(values):
    """deg Res_y(p1, p2) at the point (-1 for 0), read off the classifier's exact values of the named coefficients
    of the table polynomial that is Res_y(p1, p2) (R: a4 + a3 x + ... + a0 x^4); None without such a polynomial.
    Where p1 or p2 keeps a nonzero constant y^2 coefficient it specialises to a nonzero constant times the
    resultant of the specialised p1, p2 (:func:`~p3p_classify.engine.specialise.is_es_resultant`), so the
    degrees agree."""
    row = _resultant_row()
    if row is None:
        return None
    for i in range(len(row) - 1, -1, -1):
        if row[i] is not None and values.integer(row[i]) != 0:
            return i
    return -1


def _resultant_has_degree(n: int, K1, K2, factors, values) -> bool:
    """Is deg Res_y(p1, p2) = n, the number of distinct solutions (then every one is simple, :func:`_all_simple`)?
    Read from what is at hand: its factors, the classifier's values (:func:`_resultant_degree`), or for n >= 3 its
    two top coefficients (:func:`_high_degree`); False where none tells.  ``K1``, ``K2``: the conics of p1, p2,
    one with a nonzero constant y^2 coefficient (the unsheared resultant)."""
    if factors is not None:
        return sum(f.degree() * m for f, m in factors) == n
    degree = _resultant_degree(values) if values is not None else None
    if degree is None and n >= 3:
        degree = _high_degree(K1, K2) if K1[2] != 0 else _high_degree(K2, K1)
    return degree == n


def _from_resultant(points, which, K1, K2, factors=None) -> list:
    """Set the multiplicities of the points ``which`` that the unsheared resultant decides (module
    docstring; ``points``: every solution; ``K1``, ``K2``: the conics of p1, p2, one with a nonzero constant
    y^2 coefficient; its degree already tested, :func:`_resultant_has_degree`); the others back.  ``factors``:
    Res_y(p1, p2)'s irreducible factors with their multiplicities when already at hand (a set's f that is the
    resultant)."""
    if factors is not None:
        def exponent(phi):      # irreducible, primitive, positive leading coefficient, as phi: phi's own factor
            num = phi.numer()
            return next((m for f, m in factors if f == num), None)
    else:
        if K1[2] == 0:
            K1, K2 = K2, K1
        rho = resultant_y(_rows(K1), _rows(K2))
        if rho.degree() == len(points):
            return _all_simple(which)
        _, sqf = rho.factor_squarefree()

        def exponent(phi):
            return next((k for f, k in sqf if f % phi == 0), None)
    phis = [pt.phi for pt in points]
    seen: list = []             # (phi, m, k) per distinct phi (solutions above conjugate x share them)
    left = []
    for pt in which:
        phi = pt.phi
        for known, m, k in seen:    # noqa: B007  (m and k are read after the break)
            if known == phi:
                break
        else:
            m = exponent(phi)
            k = sum(1 for other in phis if other == phi) // phi.degree()    # solutions above each root of phi
            seen.append((phi, m, k))
        if m is None:           # no solution (a wrong table row); left to the general route, as before
            left.append(pt)
            continue
        if k == 1:
            pt.multiplicity = m
        elif k == m:
            pt.multiplicity = 1
        else:
            left.append(pt)
    return left


def _all_simple(which) -> list:
    """deg Res_y(p1, p2) = the sum of I_P over the affine solutions, each I_P >= 1: when it equals the number
    of distinct solutions, every one is simple (exact: a degree and a count, no factorisation)."""
    for pt in which:
        pt.multiplicity = 1
    return []


def _rational(pt):
    """(x, y) of a rational solution as fmpq, else None."""
    x = pt.x.rational
    return None if x is None or pt.y_of_x is None else (x, pt.y_of_x(x))


def _jacobian_at(conics, x, y):
    """det J of ES (two conics, ``conics`` = their :func:`conic_at` coefficients) at the rational point (x, y),
    exactly."""
    (A1, B1, C1, D1, E1, _), (A2, B2, C2, D2, E2, _) = conics
    return ((2 * A1 * x + B1 * y + D1) * (B2 * x + 2 * C2 * y + E2)
            - (B1 * x + 2 * C1 * y + E1) * (2 * A2 * x + B2 * y + D2))


def _sheared(P, t):
    u, y = _UY.gens()
    return P.compose(u + t * y, y, ctx=_UY)


def intersection_multiplicities(params, points, resultant_factors=None, values=None) -> None:
    """Set ``.multiplicity`` on every point (the list must hold all distinct complex solutions).

    First the unsheared resultant's degree, where it is at hand without any polynomial arithmetic (its factors,
    the classifier's values, its top coefficients): equal to the number of solutions, every one is simple.
    Otherwise, all solutions rational and the resultant not at hand: det J at each, exactly, and the resultant
    for the singular ones; else the resultant first (one factorisation, or none when its factors are at hand,
    decides most), det J for what it leaves.  Then the shears.
    ``resultant_factors``: the irreducible factors of Res_y(p1, p2) at ``params`` with their multiplicities,
    if known (``[(fmpz_poly, m), ...]``, as :func:`~p3p_classify.exact.algebraic.factor_over_q` gives them);
    ``values``: the classifier's exact condition values at ``params``, if at hand.
    """
    if not points:
        return
    K1, K2 = conic_at("p1", params), conic_at("p2", params)
    unsheared = K1[2] != 0 or K2[2] != 0        # p1 or p2 keeps a nonzero constant y^2 coefficient
    if unsheared and _resultant_has_degree(len(points), K1, K2, resultant_factors, values):
        _all_simple(points)
        return
    # the resultant's factors at hand (a set's f): it decides first, without any factorisation
    rational = [_rational(pt) for pt in points] if resultant_factors is None else None
    if rational is not None and None not in rational:
        singular = []
        for pt, (x, y) in zip(points, rational):
            pt.multiplicity = 1
            if _jacobian_at((K1, K2), x, y) == 0:
                singular.append(pt)
        if not singular:
            return
        left = _from_resultant(points, singular, K1, K2, resultant_factors) if unsheared else singular
    else:
        left = _from_resultant(points, points, K1, K2, resultant_factors) if unsheared else list(points)
        if left:
            J = _jacobian_rows(K1, K2)
            simple = [not pt.vanishes(J) for pt in left]
            for pt in left:
                pt.multiplicity = 1
            left = [pt for pt, s in zip(left, simple) if not s]
    if not left:
        return
    singular = left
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
    J = _jacobian_rows(conic_at("p1", params), conic_at("p2", params))
    for pt in points:
        if pt.vanishes(J):
            raise InternalError(f"singular isolated solution next to a curve at {params} (proved impossible)")
        pt.multiplicity = 1
