"""derive.identities: the identities hold for THE TABLE, and fail when a polynomial drifts."""
import pytest

from p3p_classify.derive import identities as ids
from p3p_classify.table.decomposition import POLYNOMIALS

FAST = [ids.check_es, ids.check_resultant, ids.check_quartic_irreducible, ids.check_linear_combination,
        ids.check_bezout, ids.check_main_branch_lemma, ids.check_k_line, ids.check_r8, ids.check_cubic,
        ids.check_b_zero, ids.check_gram, ids.check_curve_is_a_line]


@pytest.mark.parametrize("check", FAST, ids=lambda c: c.__name__)
def test_identity_holds(check):
    assert check()


def test_curve_locus_and_common_factor_locus():
    assert ids.check_curve_locus()
    ok, log = ids.common_factor_locus_proof()
    assert ok, log
    assert any("the stratum of TS15" in line for line in log)


@pytest.mark.parametrize("drop, says", [("TS15", "a0 = a1 = a2 = a3 = a4 = 0"), ("TS17", "x = 1 at b = 0"),
                                        ("TS18", "x = -1 at b = 0")])
def test_a_missing_curve_row_is_named(table, drop, says):
    """Dropping a curve row names the locus no row covers (it used to crash with StopIteration)."""
    table(drop=(drop,))
    ok, log = ids.common_factor_locus_proof()
    assert not ok
    assert any(line.startswith("FAIL") and says in line and "no row" in line for line in log), log


def test_a_drifted_polynomial_breaks_its_identity(monkeypatch):
    monkeypatch.setitem(POLYNOMIALS, "K", POLYNOMIALS["K"].replace("+ a*r**2", "+ 2*a*r**2"))
    assert not ids.check_k_line() and not ids.check_bezout()
