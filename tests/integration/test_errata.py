"""Every erratum of docs/errata.md is a computation in p3p_classify.errata; each must be CONFIRMED.

The computations read THE TABLE (decomposition.POLYNOMIALS / TABLE) and the seed's transcription
(errata.seed.SEED), so they fail if either drifts away from what docs/errata.md says (see the drift
tests at the end: each puts a false claim back and expects its check to fail).
"""
import pytest
import sympy as sp

from p3p_classify.errata import seed
from p3p_classify.errata.catalogue import ERRATA, run
from p3p_classify.research.search import check_witnesses, load_physical_maxima
from p3p_classify.table.decomposition import ADDED, POLYNOMIALS, TABLE
from p3p_classify.table.text import sympy_namespace


@pytest.mark.parametrize("name", list(ERRATA))
def test_erratum_confirmed(name):
    rep = run(name)
    failed = [label for label, ok in rep.checks if not ok]
    assert rep.verdict, f"{name}: failed checks {failed}\n{rep.text()}"


def test_every_added_set_has_an_erratum():
    added = {ts.name for ts in TABLE if ts.provenance == ADDED}
    covered = {"TS12", "TS13", "TS14", "TS15", "TS16", "TS17", "TS18", "TS19"}
    assert added == covered
    assert all(f"added_{n.lower()}" in ERRATA for n in covered - {"TS18"})


# ---- data/physical_maxima.json --------------------------------------------------------------------

@pytest.fixture(scope="module")
def maxima():
    return load_physical_maxima()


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
    assert check_witnesses(maxima) == []


def test_combination_witnesses(maxima):
    """Several sets at one point: K = 0 gives TS8 and TS11 together, with up to 4 physical solutions."""
    combos = maxima["combinations"]
    assert combos["TS8+TS11"]["max_total_physical_realizable"] == 4
    assert combos["TS10+TS11"]["max_total_physical_realizable"] == 3
    assert combos["TS8+TS11"]["witness_realizable"]["by_set"] == {"TS8": 2, "TS11": 2}


# ---- the computations can fail ------------------------------------------------------------------

@pytest.fixture
def drifted(monkeypatch):
    """drifted(name, text): THE TABLE's polynomial ``name`` becomes ``text`` for this test.

    The sympy view of the table (table.text.sympy_namespace) is keyed by the table's text, so the
    errata see the change with no cache to reset.
    """
    def drift(name, text):
        monkeypatch.setitem(POLYNOMIALS, name, text)
    return drift


@pytest.fixture
def misprinted(monkeypatch):
    """misprinted(name, text): the seed's transcription of ``name`` becomes ``text`` for this test."""
    def misprint(name, text):
        monkeypatch.setitem(seed.SEED, name, text)
        seed.S.cache_clear()
    yield misprint
    seed.S.cache_clear()


def failed_checks(name):
    return [label for label, ok in run(name).checks if not ok]


def test_ts3_constant_fails_if_table_keeps_the_seed_constant(drifted):
    drifted("TS3b", "D*b + r**2*p**2 + 4*p**2 - 4*p*q*r")
    assert not run("ts3_constant").verdict


def test_a0_fails_if_table_takes_the_printed_a0(drifted):
    drifted("a0", "-2*b + b**2 + a**2 + 1 - b*r**2*q + 2*b*a - 2*a")
    assert not run("a0").verdict


def test_i6_fails_with_the_printed_reading(drifted):
    drifted("I6", "r*p - 4*p*q + r*q**2")
    assert not run("i6_reading").verdict


def _cubic_coefficient(k):
    """The x^k coefficient of -S (the table's Bezout cofactor), as table text."""
    x = sp.Symbol("x")
    return str(sp.Poly(-sympy_namespace()["S"], x).coeff_monomial(x**k))


def test_b1_fails_if_the_seed_printed_the_right_x_coefficient(misprinted):
    misprinted("b1_x1", _cubic_coefficient(1))
    assert failed_checks("b1") == ["the printed x coefficient repeats itself: a block of 5 or more terms is printed 3 times",
                                   "the printed x coefficient is not that of -S"]


def test_b1_fails_if_the_printed_run_did_not_repeat(misprinted):
    misprinted("b1_x1", "r**3*q**2 + r**5*b**2 + r*p**2*b**2 - 4*a*r**3 - 2*a*r**3*q**2 + r**3*q**2*a**2")
    assert failed_checks("b1") == ["the printed x coefficient repeats itself: a block of 5 or more terms is printed 3 times"]


def test_b1_fails_if_the_cubic_had_no_constant_term(drifted):
    drifted("S", f"({POLYNOMIALS['S']}) + ({_cubic_coefficient(0)})")        # -S without its constant term
    assert "-S has a nonzero constant term, which the seed does not print" in failed_checks("b1")


def test_ts2_fails_if_b0_vanished_on_a0_zero(drifted):
    drifted("b0", "b*K**2*a0")
    assert failed_checks("ts2_y_equation") == [
        "b0 = b K^2 does not vanish identically on TS2's a0 = 0 (so Y1's initial can be required nonzero there)"]


def test_remarks_are_not_checks():
    """Statements read off the seed's layout are remarks: printed, never counted in the verdict."""
    for name in ("ts2_y_equation", "ts6_ts7_layout"):
        rep = run(name)
        remarks = [line for line in rep.lines if line.startswith("  remark: ")]
        assert len(remarks) == 1 and not any("remark" in label for label, _ in rep.checks), name


def test_claims_are_no_stronger_than_their_computations():
    """Claims the review tightened: each is backed by a check of exactly that strength."""
    def labels(name):
        rep = run(name)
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
