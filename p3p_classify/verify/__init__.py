"""Independent checks of the engine: routes that share nothing with it.

Owns: the oracle (``oracle``: shear + resultant + factorisation over Q, run by ``verify=True``)
and the msolve adapter (``msolve``: msolve's Groebner basis and certified boxes, an optional
second solver).

May import: :mod:`p3p_classify.errors`, :mod:`p3p_classify.exact` and :mod:`p3p_classify.table`
(ES and the parameter names), never the engine it checks.
"""
