"""Parameters -> components -> solutions: the classifier and the one generic solver.

Owns: which sets apply (``classify``), solving them (``solve``), solutions as exact objects
(``points``), intersection multiplicities (``multiplicity``) and the physical conditions
(``physical``).

May import: :mod:`p3p_classify.errors`, ``exact``, ``table`` and ``verify``.
"""
