"""Parametric polynomials of the table, compiled once for fast exact specialisation.

A :class:`ParametricPolynomial` is a polynomial in x, y whose coefficients are
integer polynomials in the parameters p, q, r, a, b.  Specialising it at a rational
parameter point gives exact ``fmpq`` coefficients (flint evaluates each coefficient).

>>> P = compiled("p2")
>>> P.specialise_univariate(point(0, 1, 0, 0, 0))   # b = 0: p2 = x^2 - q x + 1
x^2 + (-1)*x + 1
"""
from __future__ import annotations

from functools import lru_cache

from flint import fmpq, fmpq_mpoly_ctx, fmpq_poly, fmpz_mpoly_ctx

from .decomposition import FREE, PARAMETERS, POLYNOMIALS, UNKNOWNS

__all__ = ["ParametricPolynomial", "compiled", "condition_value", "point", "XY", "full_polynomial"]

_FULL = fmpz_mpoly_ctx.get(PARAMETERS + UNKNOWNS, "lex")
_PARAMS = fmpq_mpoly_ctx.get(PARAMETERS, "lex")
XY = fmpq_mpoly_ctx.get(UNKNOWNS, "lex")   # specialised bivariate polynomials live here


def point(p, q, r, a, b) -> tuple:
    """A parameter point as a tuple of fmpq (for doctests and tests)."""
    return tuple(fmpq(v) for v in (p, q, r, a, b))


@lru_cache(maxsize=None)
def _namespace() -> dict:
    ns = dict(zip(PARAMETERS + UNKNOWNS, _FULL.gens()))
    for name, text in POLYNOMIALS.items():
        ns[name] = eval(text, {"__builtins__": {}}, ns)  # noqa: S307 - table text is project data
    return ns


def full_polynomial(name: str):
    """The named polynomial as an fmpz_mpoly in (p, q, r, a, b, x, y)."""
    return _namespace()[name]


class ParametricPolynomial:
    """``sum c_ij(p,q,r,a,b) x^i y^j`` with the c_ij precompiled for evaluation."""

    def __init__(self, name: str):
        self.name = name
        grouped: dict[tuple[int, int], dict] = {}
        for exps, coeff in full_polynomial(name).to_dict().items():
            grouped.setdefault(exps[5:], {})[exps[:5]] = coeff
        self.terms = [(i, j, _PARAMS.from_dict(d)) for (i, j), d in sorted(grouped.items())]
        self.degree_x = max((i for i, _, _ in self.terms), default=0)
        self.degree_y = max((j for _, j, _ in self.terms), default=0)

    def coefficients(self, params) -> dict[tuple[int, int], fmpq]:
        out = {}
        for i, j, c in self.terms:
            v = c(*params)
            if v != 0:
                out[(i, j)] = v
        return out

    def specialise(self, params):
        """The polynomial in x, y (an fmpq_mpoly over :data:`XY`)."""
        return XY.from_dict(self.coefficients(params))

    def specialise_univariate(self, params) -> fmpq_poly:
        """The polynomial in x alone; raises if y still occurs."""
        coeffs = self.coefficients(params)
        if any(j for _, j in coeffs):
            raise ValueError(f"{self.name} depends on y at this point")
        dense = [fmpq(0)] * (max((i for i, _ in coeffs), default=-1) + 1)
        for (i, _), v in coeffs.items():
            dense[i] = v
        return fmpq_poly(dense)

    def specialise_in_y(self, params) -> list[fmpq_poly]:
        """Coefficients (in Q[x]) of y^0, y^1, ...: the polynomial as an element of Q[x][y]."""
        coeffs = self.coefficients(params)
        by_j: dict[int, list] = {}
        for (i, j), v in coeffs.items():
            row = by_j.setdefault(j, [])
            row.extend([fmpq(0)] * (i + 1 - len(row)))
            row[i] = v
        top = max(by_j, default=0)
        return [fmpq_poly(by_j.get(j, [])) for j in range(top + 1)]

    def value(self, params) -> fmpq:
        """Value of a parameter-only polynomial."""
        if self.degree_x or self.degree_y:
            raise ValueError(f"{self.name} is not a parameter-only polynomial")
        return self.terms[0][2](*params) if self.terms else fmpq(0)


@lru_cache(maxsize=None)
def compiled(name: str) -> ParametricPolynomial:
    if name == FREE:
        raise ValueError("FREE is not a polynomial")
    return ParametricPolynomial(name)


def condition_value(name: str, params) -> fmpq:
    """Exact value of a named parameter condition at ``params``."""
    if name in PARAMETERS:
        return params[PARAMETERS.index(name)]
    return compiled(name).value(params)
