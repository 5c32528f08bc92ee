"""Every erratum of docs/errata.md is a computation in p3p_classify.errata.computations; each must be CONFIRMED.

The computations read THE TABLE (decomposition.POLYNOMIALS / TABLE), so they fail if the
table drifts away from what docs/errata.md says (see the drift tests at the end).
"""
import pytest

from p3p_classify.errata import computations as errata
from p3p_classify.table.decomposition import TABLE


@pytest.mark.parametrize("name", list(errata.ERRATA))
def test_erratum_confirmed(name):
    rep = errata.run(name)
    failed = [label for label, ok in rep.checks if not ok]
    assert rep.verdict, f"{name}: failed checks {failed}\n{rep.text()}"


def test_every_added_set_has_an_erratum():
    added = {ts.name for ts in TABLE if ts.provenance == errata.ADDED}
    covered = {"TS12", "TS13", "TS14", "TS15", "TS16", "TS17", "TS18", "TS19"}
    assert added == covered
    assert all(f"added_{n.lower()}" in errata.ERRATA for n in covered - {"TS18"})


# ---- data/physical_maxima.json --------------------------------------------------------------------

@pytest.fixture(scope="module")
def maxima():
    return errata.load_physical_maxima()


def test_physical_maxima_file_is_complete(maxima):
    assert maxima["points_evaluated"] >= 50_000 and maxima["seed"] == 2026
    assert set(maxima["sets"]) == {ts.name for ts in TABLE}
    for name, s in maxima["sets"].items():
        assert s["points"] >= 1000, name          # thousands of points on every set's stratum
        bound = s["table_bound"]
        if bound is not None:
            assert 0 <= s["max_physical"] <= bound and s["max_complex"] == bound, name
    for src in maxima["sources"].values():
        assert src["errors"] == 0 and src["evaluated"] >= 1000


def test_physical_maxima_witnesses_reproduce(maxima):
    """Re-solve every stored witness: it must give exactly the stored count for its set."""
    assert errata.check_witnesses(maxima) == []


def test_combination_witnesses(maxima):
    """Several sets at one point: K = 0 gives TS8 and TS11 together, with up to 4 physical solutions."""
    combos = maxima["combinations"]
    assert combos["TS8+TS11"]["max_total_physical_realizable"] == 4
    assert combos["TS10+TS11"]["max_total_physical_realizable"] == 3
    assert combos["TS8+TS11"]["witness_realizable"]["by_set"] == {"TS8": 2, "TS11": 2}


# ---- the computations can fail ------------------------------------------------------------------

@pytest.fixture
def drifted(monkeypatch):
    def drift(name, text):
        monkeypatch.setitem(errata.POLYNOMIALS, name, text)
        monkeypatch.setattr(errata, "_TABLE_NS", None)
    yield drift
    errata._TABLE_NS = None


def test_ts3_constant_fails_if_table_keeps_the_seed_constant(drifted):
    drifted("TS3b", "D*b + r**2*p**2 + 4*p**2 - 4*p*q*r")
    assert not errata.run("ts3_constant").verdict


def test_a0_fails_if_table_takes_the_printed_a0(drifted):
    drifted("a0", "-2*b + b**2 + a**2 + 1 - b*r**2*q + 2*b*a - 2*a")
    assert not errata.run("a0").verdict


def test_i6_fails_with_the_printed_reading(drifted):
    drifted("I6", "r*p - 4*p*q + r*q**2")
    assert not errata.run("i6_reading").verdict


def test_claims_are_no_stronger_than_their_computations():
    """Claims the review tightened: each is backed by a check of exactly that strength."""
    def labels(name):
        rep = errata.run(name)
        assert rep.verdict, rep.text()
        return [label for label, _ in rep.checks]
    # TS5 at q = 0 is harmless only where G != 0; at q = 0, p = +-2 there is a curve
    ts5 = labels("ts5_x_equation")
    assert any("G = p^2 - 4 != 0" in lb for lb in ts5) and any("line y = 1" in lb for lb in ts5)
    # on K = 0 the classifier reports [8, 10], [10] or [10, 15], not always [8, 10]
    exc = labels("exclusivity")
    assert any("reports [10]" in lb for lb in exc) and any("reports [10, 15]" in lb for lb in exc)
    # TS12's r = +-2 part: y = +-x for every p, a, b (saturation to the unit ideal), not only generically
    assert sum("it is (1)" in lb for lb in labels("physical_ts12")) == 2
