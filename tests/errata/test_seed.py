"""The seed's transcription: every entry parses, and the T_i name only the seed's factors."""
import sympy as sp

from p3p_classify.errata.algebra import seed_factor
from p3p_classify.errata.seed import SEED, SEED_T, SEED_TABLE1, S


def test_every_transcribed_polynomial_parses():
    allowed = set(sp.symbols("p q r a b x y X Y Z A B C v"))
    for name in SEED:
        assert S(name).free_symbols <= allowed, name


def test_t_i_are_products_of_the_seed_factors():
    factors = {f for fs in SEED_T.values() for f in fs}
    assert factors <= {f"I{i}" for i in range(9)}
    assert [f for f in sorted(factors) if seed_factor(f) is None] == ["I4"]     # b2 is never printed


def test_table1_has_the_ten_components():
    assert sorted(SEED_TABLE1) == list(range(1, 11)) and sum(SEED_TABLE1.values()) == 23
