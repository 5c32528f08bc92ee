"""derive.kernel: ES, pseudo-division, factor certificates and stratum elimination."""
import pytest

from p3p_classify.derive import kernel as k
from p3p_classify.errors import InternalError

g = k.GEN


def test_es_is_written_out_and_equals_the_table():
    P1, P2 = k.es()
    assert P1 == k.F("p1") and P2 == k.F("p2")


def test_prem_identity():
    """lc^k f = A g + prem: prem_y(p2, L) = -b R exactly, and prem by a linear polynomial has lower degree."""
    assert k.prem(k.F("p2"), k.F("L"), "y") == -g["b"] * k.F("R")
    assert k.deg(k.prem(k.F("p1"), g["x"] * g["y"] - 1, "y"), "y") == 0


def test_divides_and_certificates():
    assert k.divides(k.F("K"), k.F("K") * k.F("a0")) and not k.divides(k.F("K"), k.F("a0"))
    assert k.uncertified(g["b"] * k.F("K") ** 2, [g["b"], k.F("K")]) is None
    assert k.uncertified(g["b"] * g["p"], [g["b"]]) == g["p"]


def test_stratum_empty_and_reduction():
    """r = 0, K = 0, p != 0, a + b != 1 is empty (K = (a+b-1) p^2 at r = 0); r = 0 reduces K to that."""
    assert k.Stratum([k.F("K"), g["r"]], [g["b"], g["p"], k.F("ab1")]).empty
    st = k.Stratum([g["r"]], [g["b"]])
    assert not st.empty and st.reduce(k.F("K")) == k.F("ab1") * g["p"] ** 2
    assert st.vanishes(g["r"] * g["x"]) is True and st.nonzero_here(g["b"] ** 3)


def test_condition_names():
    assert k.condition("b") == g["b"] and k.condition("am1") == g["a"] - 1
    with pytest.raises(InternalError, match="not defined"):
        k.condition("no_such_condition")


def test_to_sympy_is_exact():
    import sympy as sp
    p, q, r, a, b, x, y = k.SYMS
    assert sp.expand(k.to_sympy(k.F("p1")) - ((1 - a) * y**2 - a * x**2 - p * y + a * r * x * y + 1)) == 0
