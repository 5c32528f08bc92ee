"""Every erratum computation, registered in the order of docs/errata.md.

Importing this module imports each section (formulas, sets, conditions, coverage, table1), which
registers its computations in :data:`p3p_classify.errata.registry.ERRATA`.

>>> list(ERRATA)[:3]
['law_of_cosines', 'a0', 'a1']
>>> run("linear_combination").verdict
True
"""
from __future__ import annotations

# the sections, one import each, in the order of docs/errata.md: importing one registers its errata
from p3p_classify.errata import formulas  # noqa: F401  (1. problem statement, 2. main branch)
from p3p_classify.errata import sets  # noqa: F401  (3. degenerate sets)
from p3p_classify.errata import conditions  # noqa: F401  (4. T_i and I0..I8)
from p3p_classify.errata import coverage  # noqa: F401  (5. exclusivity and coverage)
from p3p_classify.errata import table1  # noqa: F401  (6. Table 1 and physical maxima)
from p3p_classify.errata.registry import ERRATA, Erratum, run

__all__ = ["ERRATA", "Erratum", "run", "run_all"]


def run_all() -> list[Erratum]:
    """Run every erratum computation, in order."""
    return [run(name) for name in ERRATA]
