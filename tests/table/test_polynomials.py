"""The compiled condition code (table.polynomials.IntegerEvaluator) on small and huge heights."""
import random

from flint import fmpq, fmpz

from p3p_classify.table import polynomials
from p3p_classify.table.decomposition import CONDITIONS
from p3p_classify.table.polynomials import condition_value, integer_evaluator


def _point(bits: int, seed: int) -> tuple:
    rng = random.Random(seed)
    return tuple(fmpq(rng.randrange(-2 ** (bits + 3), 2 ** (bits + 3)), rng.randrange(2 ** (bits - 1), 2 ** bits))
                 for _ in range(5))


def test_values_are_the_scaled_conditions_on_either_kind_of_integer():
    ev = integer_evaluator(CONDITIONS)
    for bits, kind in ((8, int), (300, fmpz)):
        params = _point(bits, bits)
        den, ints = ev.evaluate(params)
        assert all(type(v) is kind for v in ints), (bits, kind)
        for name, deg, v in zip(ev.names, ev.degrees, ints):
            assert fmpq(v, den ** deg) == condition_value(name, params), name


def test_python_and_flint_integers_give_the_same_values(monkeypatch):
    ev = integer_evaluator(CONDITIONS)
    params = _point(120, 3)
    monkeypatch.setattr(polynomials, "FLINT_FROM_BITS", 0)
    den_flint, flint_values = ev.evaluate(params)
    monkeypatch.setattr(polynomials, "FLINT_FROM_BITS", 10 ** 9)
    den_int, int_values = ev.evaluate(params)
    assert isinstance(den_flint, fmpz) and isinstance(den_int, int)
    assert den_flint == den_int and all(type(v) is int for v in int_values)
    assert tuple(int(v) for v in flint_values) == int_values
