"""THE TABLE: the triangular sets of the decomposition (data) and everything that only reads it.

Owns: the sets, their conditions and provenance (``decomposition``, data, no logic), the one
evaluator of the table's polynomial text (``text``), the compiled parametric polynomials, ES and
the condition evaluators (``polynomials``), and the scalar P3P formulas used outside the table
(``formulas``: v, the sides through a point, the parameters of a scene, ES for a camera position).

May import: flint, :mod:`p3p_classify.errors` and :mod:`p3p_classify.exact`.
"""
