"""Coverage of the table, sampled exactly on every stratum (evidence, not proof: see docs/decomposition.md).

For each point, built on its stratum from a rational parametrisation, every complex
solution found by the independent route (shear + resultant + factorisation over Q)
must be found by the table-driven engine with the same multiplicity, and vice versa;
at least one set must apply; no Table 1 bound may be exceeded.
"""
import random

import pytest

from p3p_classify.solve import solve_point
from p3p_classify.strata import SAMPLERS

N_DEFAULT = 200


def _run(name, n, seed):
    rng = random.Random(seed)
    for _ in range(n):
        pt = SAMPLERS[name](rng)
        res = solve_point(pt, verify=True)       # raises OracleMismatch on any disagreement
        assert res.triangular_sets, pt
        assert not any(row["exceeded"] for row in res.table1), (pt, res.table1)


@pytest.mark.parametrize("name", list(SAMPLERS))
def test_stratum_matches_oracle(name):
    _run(name, N_DEFAULT, seed=2026)


@pytest.mark.slow
@pytest.mark.parametrize("name", list(SAMPLERS))
def test_stratum_matches_oracle_long(name):
    _run(name, 5000, seed=7)


def test_samplers_land_on_their_strata():
    from p3p_classify.classify import classify_point
    rng = random.Random(3)
    expect = {"K=0": ("K",), "a0=0": ("a0",), "M (TS3)": ("TS3a", "TS3b"), "b=0": ("b",),
              "coplanar rays": ("G",), "K=0,a0=0": ("K", "a0")}
    for name, conds in expect.items():
        for _ in range(20):
            values = classify_point(SAMPLERS[name](rng)).values
            assert all(values[c] == 0 for c in conds), name
