"""Border polynomials of a parametrised system P1 = P2 = 0 (with the sign condition V > 0), in any
number of parameters: the one computation behind families (one parameter t) and slices (X, Y).

P1, P2, V are polynomials over Q in (parameters..., x, y).  With a rational shear u = x + s y such that
P1 has a y^2 coefficient c depending on the parameters only (not identically 0), E = Res_y(P1, P2),
E_red its squarefree part and ``A y + B = a2 P2 - b2 P1`` the first subresultant with gcd(E_red, A) = 1,
the borders of one projection are

* c (the shear's leading coefficient), lc_u(E) (a solution goes to infinity or the solution set
  becomes a curve), disc_u(E_red) (solutions meet, or two share a projection), Res_u(E_red, A)
  (two solutions over one projection);

and, for every projection, the eliminants of {P1, P2, x}, {P1, P2, y} and {P1, P2, V} (a solution
passes through x = 0, y = 0, v = 0).  Off the union the distinct complex, real and physical counts are
locally constant (see :mod:`p3p_classify.research.families` for the argument).
"""
from __future__ import annotations

from flint import fmpq_mpoly_ctx

from p3p_classify.research.numberfield import SHEARS

__all__ = ["border_groups", "parameter_context"]

PROJECTION = ("leading coefficient of the shear", "a solution goes to infinity or the solution set becomes a curve",
              "discriminant of the eliminant (solutions meet or share a projection)", "two solutions over one projection")


def parameter_context(names: tuple):
    """The polynomial ring of the parameters alone (where the border polynomials live)."""
    return fmpq_mpoly_ctx.get(tuple(names), "lex")


def _deg(mp, var: int) -> int:
    return max((e[var] for e in mp.to_dict()), default=-1)


def _coef(mp, var: int, k: int, ctx):
    """The coefficient of var^k, as an element of ``ctx`` (same variables)."""
    return ctx.from_dict({e[:var] + (0,) + e[var + 1:]: c for e, c in mp.to_dict().items() if e[var] == k})


def _lead(mp, var: int, ctx):
    return _coef(mp, var, _deg(mp, var), ctx)


def _params_only(mp, k: int) -> bool:
    return all(not any(e[k:]) for e in mp.to_dict())


def _project(mp, k: int, ctx):
    """An element free of every variable after the first k, moved into ``ctx`` (k variables)."""
    return ctx.from_dict({e[:k]: c for e, c in mp.to_dict().items()})


def _common_root(f, g, var: int, ctx, k: int, par) -> list:
    """Polynomials in the parameters whose zeros include every parameter point where f and g (free of
    the other unknown) gain a common root in ``var`` beyond the ones they share identically."""
    G = f.gcd(g)
    name = ctx.names()[var]
    if _deg(G, var) <= 0:
        res = f.resultant(g, name)
        return [_project(res, k, par)] if res != 0 else []
    k1, k2 = f / G, g / G
    out = [_project(lead, k, par) for lead in (_lead(G, var, ctx), _lead(k1, var, ctx), _lead(k2, var, ctx))
           if _params_only(lead, k)]
    if _deg(k1, var) > 0 and _deg(k2, var) > 0:
        res = k1.resultant(k2, name)
        if res != 0:
            out.append(_project(res, k, par))
    return out


def border_groups(P1, P2, V, names: tuple, projections: int = 2):
    """(groups, common, curve_everywhere): ``groups`` holds, for up to ``projections`` admissible shears,
    the list of (polynomial, reason) of that projection; ``common`` the projection-free borders (x = 0,
    y = 0, v = 0); ``curve_everywhere`` is True when P1 and P2 share a factor for all parameters."""
    k = len(names)
    base = fmpq_mpoly_ctx.get(tuple(names) + ("x", "y"), "lex")
    sheared = fmpq_mpoly_ctx.get(tuple(names) + ("u", "y"), "lex")
    elim = fmpq_mpoly_ctx.get(tuple(names) + ("u",), "lex")
    par = parameter_context(names)
    groups = []
    for s in SHEARS:
        gens = sheared.gens()
        u, yy = gens[k], gens[k + 1]
        subs = list(gens[:k]) + [u - s * yy, yy]
        S1, S2 = P1.compose(*subs, ctx=sheared), P2.compose(*subs, ctx=sheared)
        c = _coef(S1, k + 1, 2, sheared)
        if c == 0 or not _params_only(c, k) or _deg(S1, k + 1) != 2:
            continue
        E = S1.resultant(S2, "y")
        if E == 0:
            return [], [], True
        E = _project(E, k + 1, elim)
        Ered = elim.from_dict({(0,) * (k + 1): 1})
        for f, _ in E.factor_squarefree()[1]:
            if _deg(f, k) > 0:
                Ered = Ered * f
        a2, b2 = c, _coef(S2, k + 1, 2, sheared)
        A = _project(a2 * _coef(S2, k + 1, 1, sheared) - b2 * _coef(S1, k + 1, 1, sheared), k + 1, elim)
        if _deg(Ered.gcd(A), k) > 0:
            continue                      # some fibre may hold two solutions: another shear
        group = [(_project(c, k, par), PROJECTION[0]), (_project(_lead(E, k, elim), k, par), PROJECTION[1])]
        if _deg(Ered, k) > 1:
            group.append((_project(Ered.discriminant("u"), k, par), PROJECTION[2]))
        if _deg(Ered, k) > 0:
            group.append((_project(Ered.resultant(A, "u"), k, par), PROJECTION[3]))
        groups.append(group)
        if len(groups) == projections:
            break
    gens = base.gens()
    zero = base.from_dict({})
    x, y = gens[k], gens[k + 1]
    at_x0 = [P.compose(*gens[:k], zero, y) for P in (P1, P2)]
    at_y0 = [P.compose(*gens[:k], x, zero) for P in (P1, P2)]
    common = [(p, "a solution passes through x = 0") for p in _common_root(*at_x0, k + 1, base, k, par)]
    common += [(p, "a solution passes through y = 0") for p in _common_root(*at_y0, k, base, k, par)]
    common += [(p, "a solution passes through v = 0")
               for p in _common_root(P1.resultant(V, "y"), P2.resultant(V, "y"), k, base, k, par)]
    return groups, common, False
