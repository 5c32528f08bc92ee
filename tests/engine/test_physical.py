"""The physical conditions (engine.physical): per-solution test, curves, realizability, Table 1."""
import random

import pytest
from flint import arb, fmpq, fmpq_mpoly_ctx

from p3p_classify.engine.classify import classify_point
from p3p_classify.engine.physical import (SCENE_CONDITIONS, ball_physical, curve_is_physical, is_physical,
                                          physical_verdict, realizability, scene_conditions)
from p3p_classify.engine.solve import solve, solve_point
from p3p_classify.errors import InternalError
from p3p_classify.io.report import result_to_dict
from p3p_classify.research.strata import SAMPLERS, small_rational

XY = fmpq_mpoly_ctx.get(("x", "y"), "lex")


# ---- issue 9, item 10: realizable means "a real scene has these parameters" -----------------------

def test_no_physical_solution_is_not_realizable():
    # solve 1 1 1 1/2 1/2 printed "0 physical" next to "realizable True"
    res = solve(1, 1, 1, "1/2", "1/2")
    assert res.solutions == [] and not res.infinite
    assert res.realizable == {"realizable": False, "angle_conditions": True, "has_physical_solution": False,
                              "failed": []}


def test_seed_i0_is_no_realizability_condition():
    # unit rays (1,0,0), (0,1,0), (0,1/2,sqrt3/2) at depths 1: p = 1, q = r = 0, I0 = 0 (a real scene);
    # the seed's I0 != 0 was listed among the failed conditions
    res = solve(1, 0, 0, "1/2", 1)
    assert "I0" in res.vanishing
    assert res.realizable["realizable"] and res.realizable["failed"] == []
    assert any(s.x.rational == 1 and s.y.rational == 1 for s in res.solutions)


def test_failed_names_scene_conditions_only():
    rep = realizability((3, 0, 0, 1, 1), has_physical_solution=True)
    assert rep == {"realizable": False, "angle_conditions": False, "has_physical_solution": True,
                   "failed": ["angles_in_open_interval", "gram_determinant_nonnegative"]}
    assert set(scene_conditions((3, 0, 0, 1, 1))["failed"]) <= set(SCENE_CONDITIONS)


def test_scene_conditions_agree_with_a_direct_reading_and_the_classifier_values():
    rng = random.Random(5)
    for name, sampler in SAMPLERS.items():
        for _ in range(40):
            pt = sampler(rng)
            p, q, r, a, b = pt
            direct = {"angles_in_open_interval": all(-2 < v < 2 for v in (p, q, r)),
                      "gram_determinant_nonnegative": 4 - p * p - q * q - r * r + p * q * r >= 0,
                      "sides_positive": a > 0 and b > 0,
                      "triangle_inequalities": a > 0 and b > 0 and 2 * (a * b + a + b) - a * a - b * b - 1 > 0}
            alone = scene_conditions(pt)
            assert scene_conditions(pt, classify_point(pt).values) == alone, name
            assert {k: alone[k] for k in direct} == direct, name
            assert alone["failed"] == [k for k in SCENE_CONDITIONS if not direct[k]], name


def test_realizable_exactly_when_conditions_hold_and_a_physical_solution_exists():
    rng = random.Random(8)
    seen = {True: 0, False: 0}
    for name, sampler in SAMPLERS.items():
        for _ in range(15):
            res = solve_point(sampler(rng))
            rep = res.realizable
            physical = bool(res.solutions) or any(c.physical for c in res.curves)
            assert rep["has_physical_solution"] == physical, name
            assert rep["realizable"] == (physical and not rep["failed"]), name
            seen[rep["realizable"]] += 1
    assert seen[True] and seen[False]


def test_a_real_scene_is_realizable():
    from p3p_classify.geometry.generator import generate
    rng = random.Random(4)
    for _ in range(20):
        t = generate("generic", rng)["truth"]
        res = solve(*(t["params"][k] for k in "pqrab"))
        assert res.realizable["realizable"], t["params"]


# ---- issue 9, item 11: curves say whether they meet the physical region ---------------------------

def test_circumcircle_curve_is_physical():
    # generate --kind circumcircle --seed 0: its curve is full of physical points but was printed
    # next to "0 physical"
    from p3p_classify.geometry.generator import generate
    t = generate("circumcircle", random.Random(0))["truth"]
    res = solve(*(t["params"][k] for k in "pqrab"))
    d = result_to_dict(res)
    assert d["curves"] == [{"equation": "357864*x - 313049*y + 132815", "physical": True}]
    assert d["solutions"] == [] and d["realizable"]["realizable"] and d["realizable"]["has_physical_solution"]


def test_curve_without_physical_points_next_to_an_isolated_physical_solution():
    # solve -1 -1 -1 1 1: the line x + y + 1 = 0 has no point with x, y > 0; (1, 1) is physical
    d = result_to_dict(solve(-1, -1, -1, 1, 1))
    assert d["curves"] == [{"equation": "x + y + 1", "physical": False}]
    assert [(s["x"], s["y"]) for s in d["solutions"]] == [("1", "1")]


def _line(al, be, ga):
    x, y = XY.gens()
    return al * x + be * y + ga


@pytest.mark.parametrize("coeffs, r, expect", [
    ((1, -1, -1), 0, True),            # y = x - 1
    ((1, 1, 1), 0, False),             # x + y = -1
    ((1, 1, -2), "5/2", True),         # x + y = 2 meets the cone 0 < y < x/2 (v > 0 outside [x/2, 2x])
    ((1, -1, 0), "5/2", False),        # the diagonal y = x: v = (2 - r) x^2 < 0
    ((1, -1, 0), 2, False),            # the diagonal at r = 2: v = 0
    ((1, -1, 0), "3/2", True),
    ((2, -1, 0), "5/2", False),        # y = 2x: on the boundary line of v < 0, v = 0
    ((1, 0, -1), 100, True),           # x = 1: v = 1 + y^2 - 100 y > 0 for small y
    ((0, 1, -1), 0, True),             # y = 1
    ((1, 0, 1), 0, False),             # x = -1
    ((5, -2, 0), "29/10", False),      # y = 5x/2: v = (1 + 25/4 - 29/4) x^2 = 0
    ((5, -2, 0), "14/5", True),        # y = 5x/2: v = x^2 / 4 > 0
])
def test_curve_is_physical_on_lines(coeffs, r, expect):
    assert curve_is_physical(_line(*(fmpq(c) for c in coeffs)), fmpq(r)) is expect


def _search_physical_point(al, be, ga, r):
    """An independent search by direction: the ray y = m x (x > 0, m > 0) meets the line where
    x = -ga / (al + be m), and v = x^2 (1 + m^2 - r m) there.  Dense rational slopes m."""
    if ga == 0:         # a line through O: one direction m0 = -al / be (none with x > 0 if be = 0)
        return be != 0 and -al / be > 0 and 1 + (al / be) ** 2 + r * al / be > 0
    ms = ([fmpq(k, 64) for k in range(1, 64 * 12)] + [fmpq(1, 10 ** k) for k in range(2, 12)]
          + [fmpq(10 ** k) for k in range(2, 12)])
    for m in ms:
        den = al + be * m
        if den != 0 and -ga / den > 0 and 1 + m * m - r * m > 0:
            return True
    return False


def test_curve_is_physical_matches_a_search_on_random_lines():
    # True must come with a physical point found by the search (an open piece of the line); False with none
    rng = random.Random(12)
    for _ in range(400):
        al, be, ga = (small_rational(rng, -4, 4, 3) for _ in range(3))
        if al == 0 and be == 0:
            continue
        r = small_rational(rng, -3, 3, 4)
        assert curve_is_physical(_line(al, be, ga), r) == _search_physical_point(al, be, ga, r), (al, be, ga, r)


def test_a_curve_of_degree_two_is_an_internal_error():
    x, y = XY.gens()
    with pytest.raises(InternalError, match="lines only"):
        curve_is_physical(x * x + y * y - 1, fmpq(0))


# ---- the per-solution test: one logic, exact and ball forms -------------------------------------

def test_physical_verdict_order_and_undecided():
    assert physical_verdict((False, None, None)) is False
    assert physical_verdict((True, None, False)) is None
    assert physical_verdict((True, True, True)) is True
    consumed = []

    def lazy():
        for k in (False, True, True):
            consumed.append(k)
            yield k
    assert physical_verdict(lazy()) is False and consumed == [False]


def test_ball_and_exact_forms_agree_on_every_stratum():
    rng = random.Random(3)
    checked = 0
    for name, sampler in SAMPLERS.items():
        for _ in range(10):
            res = solve_point(sampler(rng), fast_path=False)
            r = res.params[2]
            for pt in res.real_solutions:
                xb, yb = pt.balls(256)
                ball = ball_physical(xb.real, yb.real, arb(r))
                if ball is not None:
                    assert ball == is_physical(pt, r), name
                    checked += 1
    assert checked > 100


def test_curve_of_solutions_is_reported():
    res = solve(-1, 1, 1, 1, 1, verify=True)
    assert res.infinite and res.curves == ["x - y - 1"]
    assert res.curves[0].equation == "x - y - 1" and res.curves[0].physical      # (x, x - 1) for x > 1


def test_line_is_physical_on_vertical_lines_and_scaled_lines():
    from p3p_classify.engine.physical import line_is_physical
    for r in ("-3", "0", "1/2", "7"):
        assert line_is_physical(1, 0, -1, fmpq(r)) is True       # x = 1: y large gives v > 0
        assert line_is_physical(2, 0, 3, fmpq(r)) is False       # x = -3/2
        assert line_is_physical(1, 0, 0, fmpq(r)) is False       # x = 0
    rng = random.Random(3)
    for _ in range(200):
        al, be, ga = (rng.randint(-5, 5) for _ in range(3))
        if al == be == 0:
            continue
        r, k = fmpq(rng.randint(-9, 9), rng.randint(1, 4)), rng.choice((-3, -1, 2, 5))
        assert line_is_physical(al, be, ga, r) == line_is_physical(k * al, k * be, k * ga, r) \
            == _search_physical_point(fmpq(al), fmpq(be), fmpq(ga), r), (al, be, ga, r)
