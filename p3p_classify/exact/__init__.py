"""Exact and certified numbers, knowing nothing of P3P.

Owns, bottom up: the one precision policy (``precision``: digits -> bits, working precision,
refinement steps, an optional cap), every number -> text conversion (``decimal``), certified
root isolation and refinement (``isolation``), algebraic numbers with isolating balls and their
exact comparisons (``algebraic``), the certified quartic of the main branch and its roots
(``quartic``); beside them reading input as rationals (``rationals``), polynomials in (x, y) as
lists over Q[x] (``bivariate``), small exact vector helpers (``linalg``) and the registry of per-point
memos that benchmarks clear between runs (``memo``).

May import: flint, the standard library and :mod:`p3p_classify.errors`; nothing else of the package.
"""
