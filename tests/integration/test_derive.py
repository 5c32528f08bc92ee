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

def _ts12_point(rng):
    """a0 = a5 = 0 with p r = 2 q: p = q = 0 (any r), or r = 2s, q = s p; a0 = 0 via a = m^2 b."""
    from flint import fmpq
    from p3p_classify.research.strata import small_rational
    while True:
        m, kind = small_rational(rng, -3, 3, 5), rng.randrange(3)
        if kind == 0:
            p_, q_, r_ = fmpq(0), fmpq(0), small_rational(rng, -3, 3, 5)
        else:
            s = 1 if kind == 1 else -1
            p_ = small_rational(rng, -3, 3, 5)
            q_, r_ = s * p_, fmpq(2 * s)
        den = m * m + 1 - m * r_
        if den != 0:
            return p_, q_, r_, m * m / den, 1 / den


def _ts15_point(rng):
    """R = 0 identically: coplanar rays (G = 0), b (4 - r^2) = 4 - q^2, a (4 - r^2) = q^2 + r^2 - p q r."""
    from p3p_classify.research.strata import cos_pair
    while True:
        (cb, sb), (cg, sg) = cos_pair(rng), cos_pair(rng)
        q_, r_ = cb, cg
        p_ = (cb * cg - sb * sg) / 2 if rng.random() < 0.5 else (cb * cg + sb * sg) / 2
        if r_ * r_ != 4:
            return p_, q_, r_, (q_ * q_ + r_ * r_ - p_ * q_ * r_) / (4 - r_ * r_), (4 - q_ * q_) / (4 - r_ * r_)


@pytest.mark.parametrize("name, sampler", [("TS12", _ts12_point), ("TS15", _ts15_point)])
def test_unsampled_strata_match_the_oracle(name, sampler):
    """200 exact points on which `name` applies: the engine agrees with the independent route (verify=True)."""
    import random

    from p3p_classify.engine.solve import solve_point
    rng = random.Random(2026)
    hits = tries = 0
    while hits < 200:
        tries += 1
        assert tries < 1000
        res = solve_point(sampler(rng), verify=True)      # raises on any disagreement with the oracle
        assert res.triangular_sets
        hits += name in res.triangular_sets
