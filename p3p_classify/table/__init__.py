"""THE TABLE: the triangular sets of the decomposition (data) and everything that only reads it.

Owns: the sets, their conditions and provenance (``decomposition``, data, no logic) and the
compiled parametric polynomials, ES and the condition evaluators (``polynomials``).

May import: flint, :mod:`p3p_classify.errors` and :mod:`p3p_classify.exact`.
"""
