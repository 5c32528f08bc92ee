"""derive.bounds: every Table 1 bound is proven not exceeded and attained at an exact witness."""
import dataclasses

import pytest
from flint import fmpq

from p3p_classify.derive.bounds import WITNESSES, applies_at, bound_proof, bounds_proof, count_solutions
from tests.derive.conftest import ROW


def _point(*values):
    return tuple(fmpq(*map(int, str(v).split("/"))) for v in values)


def test_every_bound_is_an_equality():
    ok, log = bounds_proof()
    assert ok, log
    assert set(WITNESSES) == {n for n, ts in ROW.items() if ts.bound is not None}


@pytest.mark.parametrize("name", sorted(WITNESSES))
def test_witness_counts_are_exact(name):
    pt = _point(*WITNESSES[name])
    assert applies_at(ROW[name], pt) and count_solutions(ROW[name], pt) == ROW[name].bound


def test_count_solutions_by_hand():
    """Fischler-Bolles p = q = r = 5/4, a = b = 1 (K = 0): (1/4, 1), (4, 4) from TS8; (1, 1/4), (1, 1) on x = p/r
    from TS11; TS1's initial b K^2 vanishes there.  A double root of f counts once."""
    fb = _point("5/4", "5/4", "5/4", 1, 1)
    assert [count_solutions(ROW[n], fb) for n in ("TS8", "TS11", "TS1")] == [2, 2, 0]
    assert count_solutions(ROW["TS14"], _point(0, 2, 0, 2, 0)) == 2      # b = 0, q = 2: x = 1 (double), 2 y's


@pytest.mark.parametrize("name, bound", [("TS4", 1), ("TS13", 1), ("TS1", 3), ("TS10", 0),
                                         ("TS6", 2), ("TS10", 3), ("TS12", 4), ("TS9", 5)])
def test_a_wrong_table1_bound_is_caught(name, bound):
    ok, log = bound_proof(dataclasses.replace(ROW[name], bound=bound))
    assert not ok, log


def test_a_bound_needs_the_curve_carved_out():
    """Without `unless TS15`, TS5's R can vanish identically (G = 0): no finite bound is proven."""
    ok, log = bound_proof(dataclasses.replace(ROW["TS5"], unless=()))
    assert not ok, log


def test_a_witness_where_the_row_does_not_apply_is_refused(monkeypatch):
    monkeypatch.setitem(WITNESSES, "TS12", WITNESSES["TS19"])      # a = 0, b = 1: TS19 carves it out of TS12
    ok, log = bound_proof(ROW["TS12"])
    assert not ok and "does not apply at the witness" in log[0], log


def test_a_witness_below_the_bound_is_refused(monkeypatch):
    """At (-1, -1, 1, 3, 3) TS1 applies but R has repeated roots: 2 distinct solutions, no witness for 4."""
    assert count_solutions(ROW["TS1"], _point(-1, -1, 1, 3, 3)) == 2
    monkeypatch.setitem(WITNESSES, "TS1", ("-1", "-1", "1", "3", "3"))
    ok, log = bound_proof(ROW["TS1"])
    assert not ok and "has 2 solutions, not 4" in log[0], log
