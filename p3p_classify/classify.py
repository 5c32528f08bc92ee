"""Classification: which triangular sets of the table apply at a parameter point.

Everything here is exact: each named condition is evaluated over Q and compared
with zero.

>>> c = classify(0, "1/2", 0, "1/3", "1/3")
>>> c.components, c.sets
([9], ['TS9'])
>>> c = classify(1, 1, 2, 2, 1)              # K = 0: the quadratic branch and the line x = p/r meet
>>> c.components, c.sets
([8, 10], ['TS8', 'TS11'])
"""
from __future__ import annotations

from dataclasses import dataclass, field

from .decomposition import CONDITIONS, PARAMETERS, TABLE, TriangularSet
from .numbers import to_rationals
from .polynomials import condition_value

__all__ = ["Classification", "classify", "classify_point", "applying_sets"]

# the seed's nondegeneracy polynomials I0..I8 (I4 = b2 and I6 are not used by the table; see docs/errata.md)
SEED_CONDITIONS = {"I0": "I0", "I1": "a0", "I2": "b0", "I3": "a5", "I5": "r", "I7": "p", "I8": "I8"}


def applying_sets(values: dict) -> list[TriangularSet]:
    """The rows of the table whose stratum contains the point with these condition values."""
    holds: dict[str, bool] = {}
    for ts in TABLE:  # `unless` names only rows defined in the table; evaluate lazily
        holds[ts.name] = (all(values[c] == 0 for c in ts.zero)
                          and all(values[c] != 0 for c in ts.nonzero))
    return [ts for ts in TABLE if holds[ts.name] and not any(holds[u] for u in ts.unless)]


@dataclass
class Classification:
    params: tuple                       # (p, q, r, a, b) as fmpq
    values: dict                        # every named condition -> exact value
    sets: list[str] = field(default_factory=list)
    components: list[int] = field(default_factory=list)
    vanishing: list[str] = field(default_factory=list)
    reasons: dict = field(default_factory=dict)

    @property
    def triangular_sets(self) -> list[TriangularSet]:
        by_name = {ts.name: ts for ts in TABLE}
        return [by_name[n] for n in self.sets]


def classify_point(params: tuple) -> Classification:
    values = {name: condition_value(name, params) for name in CONDITIONS}
    chosen = applying_sets(values)
    seed_vanishing = [k for k, name in SEED_CONDITIONS.items() if values[name] == 0]
    vanishing = seed_vanishing + [n for n in CONDITIONS if values[n] == 0 and n not in SEED_CONDITIONS.values()]
    reasons = {ts.name: "; ".join([f"{c} = 0" for c in ts.zero] + [f"{c} != 0" for c in ts.nonzero]
                                  + [f"not {u}" for u in ts.unless]) for ts in chosen}
    return Classification(params, values, [ts.name for ts in chosen],
                          sorted({ts.component for ts in chosen}), vanishing, reasons)


def classify(p, q, r, a, b) -> Classification:
    """Components and reasons for exact parameters (no solving; cheap)."""
    return classify_point(to_rationals((p, q, r, a, b), PARAMETERS))
