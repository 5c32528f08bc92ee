"""The one evaluator of the table's polynomial text.

``POLYNOMIALS`` holds integer polynomial expressions in Python syntax; an entry may use
the names defined above it.  :func:`evaluate` turns the whole table into polynomials over
any ring given its generators, and caches the result keyed by the table's current text
(tests mutate the table to show that the proofs notice).  The engine uses flint
(:func:`flint_namespace`); the derivation tools use sympy (:func:`sympy_namespace`, which
imports sympy only when called).

>>> str(flint_namespace()["pmr"])
'p - r'
"""
from __future__ import annotations

import ast

from flint import fmpz_mpoly_ctx

from p3p_classify.table.decomposition import PARAMETERS, POLYNOMIALS, UNKNOWNS

__all__ = ["evaluate", "flint_namespace", "sympy_namespace", "FLINT_RING"]

#: fmpz_mpoly ring in (p, q, r, a, b, x, y), lex: the table's polynomials as flint objects
FLINT_RING = fmpz_mpoly_ctx.get(PARAMETERS + UNKNOWNS, "lex")

_ALLOWED = (ast.Expression, ast.BinOp, ast.UnaryOp, ast.Name, ast.Load, ast.Constant, ast.Add, ast.Sub,
            ast.Mult, ast.Pow, ast.USub, ast.UAdd)
_CACHE: dict = {}


def _compile(text: str):
    """Compile one entry, refusing anything but +, -, *, ** of names and integers."""
    tree = ast.parse(text, mode="eval")
    for node in ast.walk(tree):
        if not isinstance(node, _ALLOWED) or (isinstance(node, ast.Constant) and type(node.value) is not int):
            raise ValueError(f"table text {text!r}: {type(node).__name__} is not allowed")
    return compile(tree, "<table>", "eval")


def evaluate(generators: dict, convert=None) -> dict:
    """Every POLYNOMIALS entry evaluated with ``generators`` (a name -> ring element map).

    ``convert`` is applied to each result (for example ``sympy.expand``).  The result is
    a new dict: the generators and every named polynomial.
    """
    ns = dict(generators)
    for name, text in POLYNOMIALS.items():
        value = eval(_compile(text), {"__builtins__": {}}, ns)  # noqa: S307 - checked by _compile
        ns[name] = convert(value) if convert else value
    return ns


def _cached(kind: str, build):
    key = (kind, tuple(POLYNOMIALS.items()))
    if key not in _CACHE:
        stale = [k for k in _CACHE if k[0] == kind]
        for k in stale:
            del _CACHE[k]
        _CACHE[key] = build()
    return _CACHE[key]


def flint_namespace() -> dict:
    """Every table polynomial (and p, q, r, a, b, x, y) as an fmpz_mpoly in :data:`FLINT_RING`."""
    return _cached("flint", lambda: evaluate(dict(zip(PARAMETERS + UNKNOWNS, FLINT_RING.gens()))))


def sympy_namespace() -> dict:
    """Every table polynomial (and the variables) as an expanded sympy expression."""
    def build():
        import sympy as sp      # the tools' dependency; the engine never calls this
        return evaluate(dict(zip(PARAMETERS + UNKNOWNS, sp.symbols(PARAMETERS + UNKNOWNS))), sp.expand)
    return _cached("sympy", build)
