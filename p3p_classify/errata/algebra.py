"""The exact tools the errata computations share: ES written out independently, THE TABLE in sympy
(:func:`T`), the seed's nondegeneracy factors, pseudo-remainders by a chain, and solving a point.

ES is written out here, not read from the table, so that the table's p1, p2 can be checked against
it (erratum law_of_cosines).  Everything is exact (sympy over Q, the engine's exact solver).

>>> zero(T("b0") - b * T("K")**2)
True
>>> reduce_chain(P1, [(p * y - 1, y), (q * x - 1, x)], {r: 0, a: sp.Rational(9, 25), b: sp.Rational(16, 25),
...                                                     p: sp.Rational(8, 5), q: sp.Rational(6, 5)})
0
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from p3p_classify.engine.solve import solve
from p3p_classify.errata.seed import S
from p3p_classify.table.decomposition import PARAMETERS, TABLE, UNKNOWNS
from p3p_classify.table.text import sympy_namespace

__all__ = ["SYMS", "p", "q", "r", "a", "b", "x", "y", "P1", "P2", "T", "row", "seed_factor", "resultant", "zero",
           "reduce_chain", "solve_linear", "divisible", "rational", "solve_at", "fmt_point"]

p, q, r, a, b, x, y = SYMS = sp.symbols(PARAMETERS + UNKNOWNS)

# ES, written out here independently of the table (the table's p1, p2 are checked against it)
P1 = (1 - a) * y**2 - a * x**2 - p * y + a * r * x * y + 1
P2 = (1 - b) * x**2 - b * y**2 - q * x + b * r * x * y + 1


def T(name: str) -> sp.Expr:
    """A polynomial of THE TABLE (decomposition.POLYNOMIALS), as an expanded sympy expression.

    Read through :func:`p3p_classify.table.text.sympy_namespace`, whose cache follows the table's
    text: a test that changes the table sees the change here.
    """
    return sympy_namespace()[name]


def row(name: str):
    """The TABLE row called ``name`` (None if there is none)."""
    return next((ts for ts in TABLE if ts.name == name), None)


def seed_factor(name: str):
    """The seed's nondegeneracy factor I0..I8 as a sympy expression (None for I4 = b2, never printed).

    I1 = a0 is read with erratum a0 fixed and I6 with the project's reading (erratum i6_reading).
    """
    if name == "I4":
        return None
    return {"I0": lambda: S("I0"), "I1": lambda: T("a0"), "I2": lambda: S("b0"), "I3": lambda: S("a5"),
            "I5": lambda: r, "I6": lambda: T("I6"), "I7": lambda: p, "I8": lambda: S("I8")}[name]()


@lru_cache(maxsize=None)
def resultant() -> sp.Poly:
    """Res_y(p1, p2) as a polynomial in x, computed from ES (not from the table)."""
    return sp.Poly(sp.resultant(P1, P2, y), x)


def zero(e) -> bool:
    """Whether ``e`` expands to 0."""
    return sp.expand(e) == 0


def reduce_chain(P, chain, subs=None):
    """prem of P by the chain [(g, var), ...] (last variable first), after substituting ``subs``.

    Rational substitutions are cleared by taking numerators; the result is factored.
    """
    subs = subs or {}
    P = sp.numer(sp.together(sp.sympify(P).subs(subs)))
    for g, var in chain:
        g = sp.numer(sp.together(sp.sympify(g).subs(subs)))
        if sp.degree(g, var) > 0:
            P = sp.prem(sp.expand(P), sp.expand(g), var)
    return sp.factor(P)


def solve_linear(eq, var):
    """The solution of an equation linear in ``var``."""
    c1, c0 = sp.Poly(sp.expand(eq), var).all_coeffs()
    return sp.cancel(-c0 / c1)


def divisible(poly, fac, var) -> bool:
    """Whether the numerator of ``poly`` is divisible by ``fac`` as polynomials in ``var``."""
    return sp.rem(sp.expand(sp.numer(sp.together(poly))), sp.expand(fac), var) == 0


def rational(v) -> sp.Rational:
    """A parameter given as text or a number, as a sympy rational."""
    return sp.Rational(str(v))


def solve_at(params):
    """The engine's exact solution of ES at the parameter point ``params`` (text or numbers)."""
    return solve(*params)


def fmt_point(params) -> str:
    """A parameter point as the command line takes it: ``P Q R A B``."""
    return " ".join(str(v) for v in params)
