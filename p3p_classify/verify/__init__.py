"""The independent route that checks the engine: resultant + factorisation over Q.

May import: :mod:`p3p_classify.exact` and :mod:`p3p_classify.table.polynomials` (ES) only,
never the engine it checks.
"""
