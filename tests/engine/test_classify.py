"""Classification of a parameter point: components and triangular sets, the Table 1 bound, huge heights."""
import random

import pytest
from flint import fmpq

from p3p_classify.engine.classify import applying_sets, classify_point
from p3p_classify.engine.solve import FAST_ROUTE, solve, solve_point
from p3p_classify.table.decomposition import CONDITIONS
from p3p_classify.table.polynomials import condition_value


def test_k_zero_reports_two_components():
    res = solve(1, 1, 1, 1, 1, verify=True)
    assert res.components == [10] and res.triangular_sets == ["TS10", "TS11"]
    assert res.n_complex == 3


def test_table1_bound_exceeded_is_loud(monkeypatch):
    import dataclasses
    from p3p_classify.engine import classify
    monkeypatch.setitem(classify.TABLE_BY_NAME, "TS1", dataclasses.replace(classify.TABLE_BY_NAME["TS1"], bound=3))
    with pytest.warns(RuntimeWarning, match="TABLE 1 BOUND EXCEEDED"):
        res = solve("-1/3", "2/5", "-1/7", "6/5", "3/4")
    assert res.table1[0]["exceeded"] and any("EXCEEDED" in w for w in res.warnings)


def _rational(rng, bits, lo, hi):
    d = rng.randrange(2 ** (bits - 1), 2 ** bits)
    return fmpq(rng.randrange(lo * d // 10, hi * d // 10), d)


def test_zero_conditions_are_found_at_huge_heights():
    rng = random.Random(5)
    p = _rational(rng, 3000, -15, 15)
    params = (p, _rational(rng, 3000, -15, 15), p, _rational(rng, 3000, 1, 30), _rational(rng, 3000, 1, 30))
    cls = classify_point(params)
    exact = {c: condition_value(c, params) for c in CONDITIONS}
    assert exact["pmr"] == 0 and "pmr" in cls.vanishing
    assert cls.sets == [ts.name for ts in applying_sets(exact)]
    assert all(cls.values[c] == exact[c] for c in CONDITIONS)


def test_solution_through_a_known_rational_point_at_4096_bits():
    # the instance maker of benchmarks/bench_digits.py: a, b chosen so that (x, y) solves ES
    rng = random.Random(7)
    p, q, r = (_rational(rng, 4096, -15, 15) for _ in range(3))
    x, y = _rational(rng, 4096, 2, 30), _rational(rng, 4096, 2, 30)
    v = x * x + y * y - x * y * r
    params = (p, q, r, (y * y + 1 - y * p) / v, (x * x + 1 - x * q) / v)
    res = solve_point(params)
    assert res.route == FAST_ROUTE
    assert any(pt.x.rational == x and pt.y_rational() == y for pt in res.real_solutions)


def test_evaluator_specialised_per_zero_pattern_matches_the_general_code():
    # every pattern of zero parameters, at small and at huge heights (flint integers): the folded code gives
    # the general evaluator's integers, and classify_point the conditions' exact values
    from p3p_classify.engine.classify import _evaluator_for, condition_evaluator
    from p3p_classify.engine.specialise import parameter_integers
    ev = condition_evaluator()
    rng = random.Random(7)
    for mask in range(32):
        for bits in (4, 120):
            params = tuple(fmpq(0) if mask >> k & 1 else fmpq(rng.randint(-2 ** bits, 2 ** bits) or 1,
                                                               rng.randint(1, 2 ** bits)) for k in range(5))
            den, ints, zero = parameter_integers(params)
            assert zero == tuple(k for k in range(5) if mask >> k & 1)
            assert (den, _evaluator_for(zero)(*ints, den)) == ev.evaluate(params), (mask, bits)
            values = classify_point(params).values
            for name in CONDITIONS:
                assert values[name] == condition_value(name, params), (mask, name)
