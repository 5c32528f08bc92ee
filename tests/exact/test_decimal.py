"""Number -> text: the integer conversion agrees with Python's decimal module and is exact at 10^5 digits."""
from __future__ import annotations

import random
from decimal import Context, Decimal

from flint import arb, fmpq, fmpz

from p3p_classify.exact.decimal import (ball_to_decimal, digits_of_balls, format_decimal, rational_digits,
                                        rational_digits_by_integers)
from p3p_classify.exact.precision import precision


def _decimal_rational(q: fmpq, digits: int) -> str:
    """The reference: Python's decimal module (correctly rounded, half-even)."""
    value = Context(prec=digits).divide(Decimal(int(q.p)), Decimal(int(q.q)))
    return format(value, "f") if abs(value.adjusted()) < 25 else str(value)


def _decimal_ball(x: arb, digits: int) -> str:
    """The reference for a ball: its exact midpoint through decimal, padded to ``digits`` digits."""
    m, e = (int(v) for v in x.mid().man_exp())
    c = Context(prec=digits)
    value = c.divide(Decimal(m), Decimal(1 << -e)) if e < 0 else c.divide(Decimal(m << e), Decimal(1))
    sign, digs, exp = value.as_tuple()
    if len(digs) < digits and m != 0:
        value = Decimal((sign, digs + (0,) * (digits - len(digs)), exp - (digits - len(digs))))
    return format(value, "f") if abs(value.adjusted()) < 25 else str(value)


def test_agrees_with_the_decimal_module_on_random_values():
    rng = random.Random(3)
    for _ in range(3000):
        digits = rng.choice([1, 2, 3, 7, 15, 30, 31, 60])
        p = rng.randrange(-10 ** rng.choice([1, 5, 40]), 10 ** rng.choice([1, 5, 40])) or 1
        p *= rng.choice([1, 10 ** rng.randrange(40), 2 ** rng.randrange(120)])
        q = rng.randrange(1, 10 ** rng.choice([1, 3, 30])) * rng.choice([1, 10 ** rng.randrange(40), 5 ** rng.randrange(30)])
        if rng.random() < 0.2:          # values next to powers of ten (carries: 0.00999.. -> 0.0100)
            p, q = rng.choice([1, -1]) * 10 ** rng.randrange(60) - rng.choice([0, 1]), 10 ** rng.randrange(60)
        v = fmpq(p, q)
        assert rational_digits(v, digits) == _decimal_rational(v, digits), (p, q, digits)
        if v != 0:      # small values take the decimal module's route: check the integer route on them too
            assert rational_digits_by_integers(v, digits) == _decimal_rational(v, digits), (p, q, digits)
        with precision(rng.choice([20, 53, 200])):
            x = arb(p) / q * arb(2) ** rng.randrange(-300, 300)
        assert ball_to_decimal(x, digits) == _decimal_ball(x, digits), (str(x), digits)


def test_formats():
    assert format_decimal(False, "1", 0) == "1"
    assert format_decimal(True, "12345", -2) == "-123.45"
    assert format_decimal(False, "12345", -30) == "1.2345E-26"
    assert format_decimal(False, "100", 24) == "1.00E+26"
    assert rational_digits(fmpq(0), 5) == "0" and ball_to_decimal(arb(0), 5) == "0"
    assert rational_digits(fmpq(6), 30) == "6" and rational_digits(fmpq(1, 4), 30) == "0.25"
    assert ball_to_decimal(arb(37) / 4, 6) == "9.25000"          # a ball's midpoint is padded


def test_a_hundred_thousand_digits_of_sqrt2_are_correctly_rounded():
    n = 10 ** 5
    with precision(n * 4):
        text = ball_to_decimal(arb(2).sqrt(), n)
    assert text.startswith("1.41421356237309504880168872420969807856967187537694")
    digits = fmpz(text.replace(".", ""))
    scale = fmpz(10) ** (2 * (n - 1))
    floor = (2 * scale).isqrt()                  # floor(sqrt(2) 10^(n-1)), exactly
    half_up = (2 * floor + 1) ** 2 < 8 * scale   # the fraction is above 1/2
    assert digits == floor + (1 if half_up else 0)


def test_huge_rationals_are_rounded_exactly():
    big = fmpq(3 ** 20000 + 1, 7 ** 9000)
    assert rational_digits(big, 40) == _decimal_rational(big, 40)
    assert rational_digits(fmpq(1, 3), 10 ** 5) == "0." + "3" * 10 ** 5


def test_a_program_s_decimal_context_changes_no_digits():
    from decimal import ROUND_DOWN, Inexact, localcontext
    with localcontext() as c:
        c.prec, c.rounding, c.capitals, c.traps[Inexact] = 2, ROUND_DOWN, 0, True
        assert rational_digits(fmpq(10) ** 40 / 3, 30) == "3.33333333333333333333333333333E+39"
        assert rational_digits(fmpq(2, 3), 5) == "0.66667"


def test_digits_of_balls_refines_until_accurate():
    calls = []

    def ball_at(prec):
        calls.append(prec)
        with precision(prec):
            return arb(3).sqrt() - arb(1) if prec > 5000 else arb(3).sqrt().mid() + arb(0, 2.0 ** -100) - 1
    text = digits_of_balls(ball_at, 1500)
    assert text.startswith("0.7320508075688772935274463415058723669428")
    assert calls[0] >= 1500 * 3 and calls[-1] > 5000
