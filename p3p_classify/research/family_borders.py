"""The critical values of a family: its border polynomials in t (the complete list of
:mod:`p3p_classify.research.borders`, intersected over the admissible shears), their irreducible
factors with every reason, and their real roots in the range, in increasing order.
"""
from __future__ import annotations

from functools import cmp_to_key

from flint import fmpq_poly

from p3p_classify.exact.algebraic import compare_real, factor_over_q, roots_of
from p3p_classify.research.borders import border_groups
from p3p_classify.research.family_systems import FamilySystem, in_t

__all__ = ["family_borders", "border_factors", "critical_values"]


def family_borders(system: FamilySystem, notes: list) -> tuple[list, bool]:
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
        out.extend(_intersect_groups([[(in_t(p), r) for p, r in g] for g in groups]))
    out.extend((in_t(p), r) for p, r in common)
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


def border_factors(borders) -> dict:
    """The irreducible factors over Q of the border polynomials, each with every reason that produced
    it: {integer coefficients: (factor, [reasons])}, in order of first appearance."""
    factors: dict = {}
    for poly, reason in borders:
        if poly == 0 or poly.degree() <= 0:
            continue
        for f, _ in factor_over_q(poly):
            key = tuple(int(c) for c in f.coeffs())
            factors.setdefault(key, (f, []))
            if reason not in factors[key][1]:
                factors[key][1].append(reason)
    return factors


def critical_values(factors: dict, lo=None, hi=None) -> list:
    """[(real root z, reasons)] of the factors strictly inside (lo, hi) (AlgebraicNumber or None:
    unbounded), in increasing order (exact comparisons)."""
    roots = []
    for f, reasons in factors.values():
        for z in roots_of(f):
            if not z.is_real:
                continue
            if lo is not None and compare_real(z, lo) <= 0:
                continue
            if hi is not None and compare_real(z, hi) >= 0:
                continue
            roots.append((z, reasons))
    roots.sort(key=cmp_to_key(lambda u, v: compare_real(u[0], v[0])))
    return roots
