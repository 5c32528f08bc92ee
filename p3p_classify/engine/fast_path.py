"""The certified fast path for the main branch, its equations read from the table.

The main branch is the table's row ``TS1`` = [f(x), g(x, y)] (:data:`MAIN_BRANCH`).  Where it is
the only applying set, every solution of ES is a root x of f with the y that g gives.  The fast
path certifies the real roots of f with balls instead of factorising, and falls back (returns
None) whenever anything is undecided; the generic solver then answers by the exact route.

What it reads from the table's row, once per row object (:func:`main_branch`):

* f's coefficients: each must be one of the table's named conditions (TS1: R's a0..a4), so the
  classifier's exact values serve at no cost; f must be Res_y(p1, p2), checked exactly, because
  the multiplicity argument below needs it;
* g must be linear in y.  When its y-coefficient g1 is a named condition free of x (TS1: Y1 =
  b0 y + S Q with b0 = b K^2; b0 != 0 is then checked exactly per instance), the fast path takes
  for y the table polynomial h = h1 y + h0 that
  :func:`~p3p_classify.engine.specialise.equivalent_y_equation` finds (the fewest terms such that
  h1 g - g1 h is a multiple of f, checked exactly by division): at a root x0 of f with g1 != 0 and
  h1(x0) != 0, g(x0, y) = 0 exactly when h(x0, y) = 0.  On the present table h is
  L = b p1 + (1 - a) p2 (5 small coefficients instead of Y1's 279 terms).  Otherwise h = g.
  h1(x0) != 0 is certified by a ball at each root.

Why the answer is complete and exact: if f has degree 4 and is squarefree (nonzero
discriminant, decided exactly by :func:`~p3p_classify.exact.quartic.certified_real_roots`), ES
has exactly 4 distinct solutions, each simple: p2 has the constant y^2-coefficient -b != 0, so
the order of a root x0 of f = Res_y(p1, p2) is the sum of the intersection multiplicities over
the solutions with x = x0, and here each such fibre holds exactly one solution.  Physical signs
come from balls that exclude 0 (:func:`~p3p_classify.engine.physical.ball_physical`).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from math import gcd

from flint import acb, arb, arb_poly, ctx, fmpz_poly

from p3p_classify.engine.classify import TABLE_BY_NAME, condition_evaluator
from p3p_classify.engine.physical import BALL_ZERO, ball_physical
from p3p_classify.engine.points import CertifiedPoint
from p3p_classify.engine.specialise import equivalent_y_equation
from p3p_classify.exact.isolation import BallPolynomial
from p3p_classify.exact.quartic import CertifiedRoot, real_roots_of
from p3p_classify.table.decomposition import CONDITIONS, FREE, TriangularSet
from p3p_classify.table.polynomials import coefficient_function
from p3p_classify.table.text import FLINT_RING, flint_namespace

__all__ = ["MAIN_BRANCH", "MainBranch", "main_branch", "certified_main_branch", "FAST_PREC"]

#: the table row the fast path solves
MAIN_BRANCH = "TS1"

#: working precision (bits) of the certification
FAST_PREC = 160
_CERTIFIED_BITS = FAST_PREC - 16     # the relative accuracy of a certified enclosure (interval Newton's margin)

_X, _Y = 5, 6          # positions of x and y in the exponent tuples of FLINT_RING


@dataclass(frozen=True)
class MainBranch:
    """The main branch's equations as the fast path uses them (see the module docstring)."""

    row: TriangularSet
    quartic: tuple          # condition names of f's coefficients, x^4 first
    y_init: str | None      # condition name of g's y-coefficient g1 (None: g1 depends on x, h = g)
    y_equation: str         # the table polynomial h (linear in y) that gives y
    padded: tuple           # (i, k): coefficient i needs den^k to bring the quartic's integers to one degree
    pick_quartic: object = field(repr=False, default=None)  # (ints, den) -> the quartic's integers, one degree
    init_index: int | None = field(repr=False, default=None)  # position of y_init in the classifier's tuple
    y_coefficients: object = field(repr=False, default=None)  # compiled coefficients of h0, then h1
    y_split: int = 0                                     # how many of them belong to h0


def _part(P, var: int, k: int):
    """The coefficient of var^k in P, as a polynomial of FLINT_RING."""
    return FLINT_RING.from_dict({e[:var] + (0,) + e[var + 1:]: c for e, c in P.to_dict().items() if e[var] == k})


def _degree(P, var: int) -> int:
    return P.degrees()[var]


def _condition_named(P, ns) -> str | None:
    return next((n for n in CONDITIONS if ns[n] == P), None)


_LAST: list = [None, None]      # row, its reading


def main_branch(row: TriangularSet | None = None) -> MainBranch | None:
    """The fast path's reading of the main branch ``row`` (default: the table's ``TS1``), or None
    when the row is not of the shape the fast path certifies.  Read again whenever the row changes
    (the named polynomials are compiled once per name, as everywhere in the engine)."""
    row = TABLE_BY_NAME[MAIN_BRANCH] if row is None else row
    if _LAST[0] is not row:
        _LAST[:] = [row, _read(row)]
    return _LAST[1]


def _read(row: TriangularSet) -> MainBranch | None:
    f_name, g_name = row.chain
    if FREE in row.chain:
        return None
    ns = flint_namespace()
    f, g = ns[f_name], ns[g_name]
    if _degree(f, _Y) != 0 or _degree(f, _X) != 4 or f != ns["p1"].resultant(ns["p2"], "y"):
        return None
    quartic = tuple(_condition_named(_part(f, _X, k), ns) for k in (4, 3, 2, 1, 0))
    if None in quartic or _degree(g, _Y) != 1:
        return None
    g1 = _part(g, _Y, 1)
    y_init = _condition_named(g1, ns) if _degree(g1, _X) == 0 else None
    # g1 != 0 at the roots: a named condition is checked exactly per instance, and y may then come from a
    # cheaper equivalent y-equation of the table (the engine's one search for it); otherwise y comes from g
    # itself, whose h1 = g1 is certified nonzero at each root by its ball
    equivalent = equivalent_y_equation(f_name, g_name) if y_init is not None else None
    best = g_name if equivalent is None else equivalent[1]
    ev = condition_evaluator()
    deg = [int(ev.degrees[ev.index[n]]) for n in quartic]
    y_coefficients, widths = coefficient_function(best)
    padded = tuple((i, max(deg) - d) for i, d in enumerate(deg) if d < max(deg))
    return MainBranch(row, quartic, y_init, best, padded, _quartic_picker([ev.index[n] for n in quartic], padded),
                      None if y_init is None else ev.index[y_init], y_coefficients, widths[0])


def _quartic_picker(indices: list, padded: tuple):
    """``(ints, den) -> [den^k0 ints[i0], ...]``: f's coefficients from the classifier's tuple brought to
    one degree, as one compiled expression (this runs once per instance)."""
    pad = dict(padded)
    terms = [f"ints[{i}]" + "*den" * pad.get(k, 0) for k, i in enumerate(indices)]
    return eval(f"lambda ints, den: [{', '.join(terms)}]")  # noqa: S307 - our own expression


def certified_main_branch(params: tuple, values) -> list[CertifiedPoint] | None:
    """The real solutions of the main branch at ``params``, certified, in ascending x -- or None.

    ``values``: the classifier's exact condition values at ``params``
    (:class:`~p3p_classify.engine.classify.ConditionValues`); the caller has checked that the
    main branch is the only applying set.  None means "not certified here" (a multiple root,
    a sign a ball does not decide, ...): the exact route must answer.  Each point knows whether
    it is physical (``pt.physical``); the non-real solutions (4 minus the real ones, all simple)
    are left to the caller.
    """
    mb = main_branch()
    if mb is None or (mb.init_index is not None and values.ints[mb.init_index] == 0):
        return None
    # f's coefficients from the classifier: den^deg(c) * c, brought to one power of den
    den = values.den
    coeffs = mb.pick_quartic(values.ints, den)
    if isinstance(den, int):
        g = gcd(*coeffs)
        coeffs = tuple([c // g for c in coeffs]) if g > 1 else tuple(coeffs)
    else:       # huge heights come as flint integers (fast gcd and division), the quartic wants ints
        g = fmpz_poly(coeffs).content()
        coeffs = tuple([int(c // g) for c in coeffs])
    if coeffs[0] == 0:
        return None
    points = []
    old = ctx.prec
    ctx.prec = FAST_PREC
    try:
        quartic = BallPolynomial(coeffs, FAST_PREC)     # (certified_real_roots, at the precision set here)
        roots = real_roots_of(coeffs, quartic)
        if roots is None:
            return None
        # h = h1(x) y + h0(x): y = -h0(x) / h1(x) (exact fmpq coefficients, constant first)
        h = mb.y_coefficients(*params)
        h0, h1 = h[:mb.y_split], h[mb.y_split:]
        b0, b1 = arb_poly(list(h0)), arb_poly(list(h1))       # ball polynomials at FAST_PREC
        rb = arb(params[2])
        for enclosure, interval in roots:
            d = b1(enclosure)
            if d.contains(BALL_ZERO):
                return None         # h1(x0) != 0 not certified: let the exact route decide
            y = -b0(enclosure) / d
            physical = ball_physical(enclosure, y, rb)
            if physical is None:
                return None         # a sign is undecided at this precision
            pt = CertifiedPoint(CertifiedRoot(coeffs, enclosure, interval, _CERTIFIED_BITS, quartic.lead),
                                h0, h1, acb(y), _CERTIFIED_BITS, (mb.row.name,))
            pt.physical = physical
            points.append(pt)
    finally:
        ctx.prec = old
    for pt in points:
        pt.siblings = points
    return points
