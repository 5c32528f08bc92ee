"""The seed's sets read as a classifier: literal and generous readings, and caches that follow the texts."""
from p3p_classify.errata.seed_cover import identically_vanishing_factors, seed_cover
from p3p_classify.table.decomposition import POLYNOMIALS


def test_generic_point_is_the_main_branch_in_both_readings():
    assert seed_cover(("1/2", "1/3", "1/5", "2", "3")) == seed_cover(("1/2", "1/3", "1/5", "2", "3"), "generous") == ["TS1"]


def test_generous_reading_drops_the_identically_vanishing_factors():
    """At b = 0, a = 1 (K = 0) only the generous reading lets the seed's TS8 apply (its T8 holds b K^2)."""
    point = ("1/2", "5/2", "1/3", "1", "0")
    assert seed_cover(point) == [] and seed_cover(point, "generous") == ["TS8"]


def test_vanishing_factors_follow_the_table(monkeypatch):
    """TS8 lives on the table's K = 0, where I2 = b K^2 vanishes; with another K it no longer does."""
    assert identically_vanishing_factors()["TS8"] == ["I2"]
    monkeypatch.setitem(POLYNOMIALS, "K", f"{POLYNOMIALS['K']} + q")
    assert identically_vanishing_factors()["TS8"] == []
