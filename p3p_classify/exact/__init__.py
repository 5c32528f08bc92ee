"""Exact and certified numbers, knowing nothing of P3P.

Owns: reading input as rationals (``rationals``), algebraic numbers with isolating
intervals (``algebraic``), polynomials in (x, y) as lists over Q[x] (``bivariate``) and small
exact vector helpers (``linalg``).

May import: flint, the standard library and :mod:`p3p_classify.errors`; nothing else of the package.
"""
