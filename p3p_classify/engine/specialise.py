"""Table polynomials at one parameter point, in the ``in_y`` form (coefficients in Q[x] of y^0, y^1, ...).

The engine's hot path specialises a few table polynomials per point.  Small ones (a few dozen
monomials in the parameters) go through their compiled coefficient function
(:func:`p3p_classify.table.polynomials.coefficient_function`: straight Python arithmetic on
fmpq), large ones through flint's evaluation of each coefficient; both are exact, the choice
(made once per name) is only about speed: measured, the compiled function wins up to about
50 monomials (p1, p2, L, Q, R, cubic, the TS*x/TS*y lines) and loses on R8 and Y1.

>>> from p3p_classify.table.polynomials import point
>>> in_y_at("p2", point(0, 1, 0, 0, 0))          # b = 0: p2 = x^2 - q x + 1, free of y
[x^2 + (-1)*x + 1]
"""
from __future__ import annotations

from flint import fmpq_poly

from p3p_classify.table.polynomials import coefficient_function, compiled

__all__ = ["in_y_at", "univariate_at", "es_in_y", "equivalent_y_equation"]

#: up to this many monomials (over all coefficients) a polynomial is specialised by its compiled function
COMPILED_UP_TO = 50

_SPECIALISERS: dict = {}


def _specialiser(name: str):
    P = compiled(name)
    if sum(len(c.to_dict()) for _, _, c in P.terms) > COMPILED_UP_TO:
        return P.specialise_in_y
    f, widths = coefficient_function(name)
    cuts = []
    start = 0
    for w in widths:
        cuts.append((start, start + w))
        start += w

    def at(params):
        vals = f(*params)
        return [fmpq_poly(list(vals[i:j])) for i, j in cuts]
    return at


def in_y_at(name: str, params) -> list[fmpq_poly]:
    """The named table polynomial at ``params`` as coefficients in Q[x] of y^0 .. y^d, d its y-degree there
    (no trailing zero rows: the zero polynomial is ``[0]``)."""
    at = _SPECIALISERS.get(name)
    if at is None:
        at = _SPECIALISERS[name] = _specialiser(name)
    rows = at(params)
    while len(rows) > 1 and rows[-1] == 0:
        rows.pop()
    return rows


def univariate_at(name: str, params) -> fmpq_poly:
    """The named table polynomial at ``params`` as a polynomial in x; ValueError if y still occurs."""
    rows = in_y_at(name, params)
    if len(rows) > 1:
        raise ValueError(f"{name} depends on y at this point")
    return rows[0]


def es_in_y(params) -> tuple[list[fmpq_poly], list[fmpq_poly]]:
    """ES = (p1, p2) at ``params`` in the ``in_y`` form (:func:`p3p_classify.table.polynomials.es_polynomials`
    gives the same as fmpq_mpoly)."""
    return in_y_at("p1", params), in_y_at("p2", params)


# ---- a cheaper y-equation of the table for a set [f(x), g(x, y)] with g linear in y ----------------------

_EQUIVALENT: dict = {}


def equivalent_y_equation(f_name: str, g_name: str) -> tuple[str, str] | None:
    """``(g1, h)`` for a large y-equation g = g1 y + g0 whose y-coefficient g1 is a named condition free of x:
    h = h1 y + h0 is the table polynomial linear in y with the fewest terms such that h1 g - g1 h is a
    multiple of f (checked exactly, once).  At a root x0 of f with g1 != 0 and h1(x0) != 0, g(x0, y) = 0
    exactly when h(x0, y) = 0, so h gives the same y.  None when g is small or no such h is cheaper.

    (The fast path reads the main branch the same way; on the present table Y1 -> L for f = R.)
    """
    key = (f_name, g_name)
    if key not in _EQUIVALENT:
        _EQUIVALENT[key] = _find_equivalent(f_name, g_name)
    return _EQUIVALENT[key]


def _find_equivalent(f_name: str, g_name: str):
    from p3p_classify.table.decomposition import CONDITIONS, POLYNOMIALS
    from p3p_classify.table.text import FLINT_RING, flint_namespace
    x, y = 5, 6                     # positions of x and y in FLINT_RING's exponents
    ns = flint_namespace()
    f, g = ns[f_name], ns[g_name]
    if len(g.to_dict()) <= COMPILED_UP_TO or g.degrees()[y] != 1 or f.degrees()[y] != 0:
        return None

    def part(P, k):
        return FLINT_RING.from_dict({e[:y] + (0,) + e[y + 1:]: c for e, c in P.to_dict().items() if e[y] == k})
    g1 = part(g, 1)
    init = next((n for n in CONDITIONS if ns[n] == g1), None) if g1.degrees()[x] == 0 else None
    if init is None:
        return None
    best = None
    for name in POLYNOMIALS:
        h = ns[name]
        if h.degrees()[y] != 1 or len(h.to_dict()) >= len(ns[best or g_name].to_dict()):
            continue
        if divmod(part(h, 1) * g - g1 * h, f)[1] == 0:
            best = name
    return None if best is None else (init, best)
