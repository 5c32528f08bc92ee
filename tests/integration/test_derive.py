"""derive --check, the whole proof through the command line, and sampling evidence on strata no sampler covers.

The per-module tests (and the mutations derive must refuse) are in tests/derive/.
"""
import re

import pytest

from tests.conftest import run_cli

from p3p_classify.derive.registry import IDENTITIES
from p3p_classify.table.decomposition import TABLE

SUMMARY = re.compile(r"derive --check: (\d+)/(\d+) checks passed "
                     r"\((\d+) identities, (\d+) sets sound, (\d+) sets complete\) in [\d.]+ s")


def test_derive_check_command():
    """The full `p3p-classify derive --check` (every identity, every set) passes: one summary line, exit 0."""
    out = run_cli("derive", "--check", timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    m = SUMMARY.fullmatch(out.stdout.strip())
    assert m, out.stdout
    assert m[1] == m[2] and int(m[3]) == len(IDENTITIES) and int(m[4]) == int(m[5]) == len(TABLE), out.stdout


def test_curve_components_are_lines():
    """The common factor at a TS15 point with r != 0 is the line b r^2 y + H; e.g. x - y - 1 at (-1, 1, 1, 1, 1)."""
    from p3p_classify.engine.solve import solve
    assert solve(-1, 1, 1, 1, 1).curves == ["x - y - 1"]


# ---- sampling on the strata that strata.SAMPLERS has no sampler for (evidence, not proof) ----------

# triangular set -> the strata.PARAMETRISATIONS entries that make up its stratum (TS12: a0 = a5 = 0 with
# p r = 2 q, i.e. p = q = 0 or r = +-2, q = +-p; TS15: R = 0 identically, which forces coplanar rays)
UNSAMPLED = {"TS12": ("p=q=0,a0=0 (TS12)", "r=2,q=p,a0=0 (TS12)", "r=-2,q=-p,a0=0 (TS12)"),
             "TS15": ("coplanar rays,R=0 (TS15)",)}


def _draw(rng, strata):
    """A point of one of ``strata`` (chosen at random): small rational free coordinates, redrawn where undefined."""
    from p3p_classify.research.strata import PARAMETRISATIONS, small_rational
    while True:
        build = PARAMETRISATIONS[rng.choice(strata)]
        point = build(*(small_rational(rng, -3, 3, 7) for _ in range(build.__code__.co_argcount)))
        if point is not None:
            return point


@pytest.mark.parametrize("name", sorted(UNSAMPLED))
def test_unsampled_strata_match_the_oracle(name):
    """200 exact points on which `name` applies: the engine agrees with the independent route (verify=True)."""
    import random

    from p3p_classify.engine.solve import solve_point
    from p3p_classify.research.strata import SAMPLERS
    assert not set(UNSAMPLED[name]) & set(SAMPLERS)       # else the catalogue's sampling covers it already
    rng = random.Random(2026)
    hits = tries = 0
    while hits < 200:
        tries += 1
        assert tries < 1000
        res = solve_point(_draw(rng, UNSAMPLED[name]), verify=True)   # raises on any disagreement with the oracle
        assert res.triangular_sets
        hits += name in res.triangular_sets
