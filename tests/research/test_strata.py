"""strata: every parametrisation and every sampler lands exactly on its stratum.

The strata are stated here independently, as conditions on the classifier's exact values
(``classify_point(pt).values``): each must vanish at every point drawn.
"""
import random

import pytest
from flint import fmpq

from p3p_classify.engine.classify import classify_point
from p3p_classify.research.strata import PARAMETRISATIONS, SAMPLERS, coplanar_angles, cos_pair

# stratum -> the conditions (names of table.decomposition.CONDITIONS, or a function of the values) that vanish on it
VANISH = {
    "generic": [],
    "a0=0": ["a0"], "K=0": ["K"], "K=0,a0=0": ["K", "a0"],
    "M (TS3)": ["TS3a", "TS3b"], "M,I6=0 (TS6)": ["TS3a", "TS3b", "I6"],
    "Z: a=0,b=1": ["a", "bm1"],
    "r=0,a+b=1": ["r", "ab1"], "r=0,a+b=1,I8=0": ["r", "ab1", "I8"],
    "p=r=0": ["p", "r"], "p=r=0,a+b=1": ["p", "r", "ab1"],
    "p=q=0,a0=0 (TS12)": ["p", "q", "a0"],
    "r=2,q=p,a0=0 (TS12)": [lambda v: v["r"] - 2, lambda v: v["q"] - v["p"], "a0"],
    "r=-2,q=-p,a0=0 (TS12)": [lambda v: v["r"] + 2, lambda v: v["q"] + v["p"], "a0"],
    "a=1,p=r (K=0)": ["am1", "pmr", "K"], "a=1,p=-r (K=0)": ["am1", "ppr", "K"],
    "b=0": ["b"], "b=0,a=1": ["b", "am1"],
    "b=0,a=1,q=2,p=r": ["b", "am1", "qm2", "pmr"], "b=0,a=1,q=-2,p=-r": ["b", "am1", "qp2", "ppr"],
    "coplanar rays": ["G"], "coplanar rays,K=0": ["G", "K"],
    "coplanar rays,R=0 (TS15)": ["G", "a0", "a1", "a2", "a3", "a4"],
    "seed I0=0": ["I0"],
}
SPECIAL = {"small integers", "through a rational point", "double solution (det J = 0)"}   # not one stratum


def _vanishing(point, stratum):
    values = classify_point(point).values
    return [c if isinstance(c, str) else "a lambda" for c in VANISH[stratum]
            if (values[c] if isinstance(c, str) else c(values)) != 0]


def test_every_sampled_stratum_has_a_parametrisation():
    assert set(SAMPLERS) - SPECIAL <= set(PARAMETRISATIONS) == set(VANISH)


@pytest.mark.parametrize("name", sorted(set(SAMPLERS) - SPECIAL))
def test_sampler_lands_on_its_stratum(name):
    rng = random.Random(f"strata:{name}")
    for _ in range(8):
        point = SAMPLERS[name](rng)
        assert all(isinstance(v, fmpq) for v in point) and len(point) == 5
        assert _vanishing(point, name) == [], (name, point)


@pytest.mark.parametrize("name", sorted(PARAMETRISATIONS))
def test_parametrisation_lands_on_its_stratum_or_says_undefined(name):
    build = PARAMETRISATIONS[name]
    n_free = build.__code__.co_argcount
    rng = random.Random(f"params:{name}")
    built = 0
    for _ in range(12):
        point = build(*(fmpq(rng.randint(-40, 40), rng.randint(1, 9)) for _ in range(n_free)))
        if point is None:
            continue
        built += 1
        assert _vanishing(tuple(fmpq(v) for v in point), name) == [], (name, point)
    assert built >= 6, name


def test_undefined_points_are_none():
    assert PARAMETRISATIONS["a0=0"](fmpq(0), fmpq(0), fmpq(2), fmpq(1)) is None        # m^2 + 1 - m r = 0
    assert PARAMETRISATIONS["M,I6=0 (TS6)"](fmpq(0), fmpq(0)) is None                 # p^2 + q^2 = 0


def test_coplanar_angles_match_cos_pair():
    """coplanar_angles(s1, s2) is 2cos(beta + gamma) from the unit-circle points cos_pair draws."""
    rng1, rng2 = random.Random(3), random.Random(3)
    (cb, sb), (cg, sg) = cos_pair(rng1), cos_pair(rng1)
    s1, s2 = (fmpq(rng2.randint(-21, 21), rng2.randint(1, 7)) for _ in range(2))
    assert coplanar_angles(s1, s2) == ((cb * cg - sb * sg) / 2, cb, cg)
    assert cb * cb + sb * sb == 4
