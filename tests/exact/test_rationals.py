"""Exact input: the documented size limit (1000 digits in numerator and denominator, as written), the
accepted forms of text and number, and a specific error for everything else."""
import json
from decimal import Decimal
from fractions import Fraction

import pytest
from flint import fmpq

from p3p_classify.errors import InputError
from p3p_classify.exact.rationals import MAX_DIGITS, to_rational
from tests.conftest import run_cli


@pytest.mark.parametrize("text, value", [
    ("1e-999", fmpq(1, 10 ** 999)), ("9" * 1000, fmpq(10 ** 1000 - 1)), ("-" + "7" * 1000 + "/" + "3" * 1000,
                                                                            fmpq(-int("7" * 1000), int("3" * 1000))),
    ("0.5" + "0" * 990, fmpq(1, 2)), ("1.25e2", fmpq(125)), (".5", fmpq(1, 2)), ("5.", fmpq(5)), ("+3/-7", fmpq(-3, 7)),
    ("0e-999999", fmpq(0)), ("  -1/3 ", fmpq(-1, 3)), ("1E+3", fmpq(1000)),
    ("1" * 1000 + "/7", fmpq(int("1" * 1000), 7)), ("1e999", fmpq(10) ** 999), (" -.5e1 ", fmpq(-5)),
])
def test_within_the_limit_is_read_exactly(text, value):
    assert to_rational(text) == value


@pytest.mark.parametrize("bad, words", [
    ("1e-1000", "denominator of '1e-1000' has 1001 digits"),        # 10^1000
    ("1" * 1001, "numerator"), ("1/" + "1" * 1001, "denominator"),
    ("1e-100000", "exponent too large"),                               # ran past 600 s in solve
    ("1e100000000000000000000", "exponent too large"),
    ("1" * 10 ** 6, "longer than any number"),                         # parsed quadratically (26.6 s)
    (" " * 10 ** 6 + "1" * 10 ** 6, "longer than any number"),
    ("1" * 5000 + "/7", "longer than any number"),
])
def test_beyond_the_limit_is_refused_with_a_specific_error(bad, words):
    with pytest.raises(InputError, match=words.replace("(", r"\(").replace(")", r"\)")) as e:
        to_rational(bad, "p")
    assert len(str(e.value)) < 400 and str(MAX_DIGITS) in str(e.value)


def test_the_limit_holds_for_every_input_type():
    big = 10 ** MAX_DIGITS
    for value in (big, -big, Fraction(1, big), fmpq(1, big), Decimal("1e-1000"), Decimal(big)):
        with pytest.raises(InputError, match="too many digits|exponent too large"):
            to_rational(value, "p")
    for value in (big - 1, Fraction(1, big - 1), fmpq(big - 1, 7), 5e-324, 1.7976931348623157e308, Decimal("1e-999")):
        assert to_rational(value) == fmpq(*Fraction(value).as_integer_ratio()) if not isinstance(value, fmpq) else value


def test_cli_refuses_huge_exponents_at_once():
    out = run_cli("solve", "1e-100000", "2e-100000", "3e-100000", "6/5", "3/4", timeout=60)
    assert out.returncode == 2 and "exponent too large" in out.stderr and "Traceback" not in out.stderr
    out = run_cli("batch", "-", stdin='{"p": %s, "q": 1, "r": 1, "a": 1, "b": 1}\n' % ("1" * 10 ** 6), timeout=60)
    assert out.returncode == 0 and "too many digits" in out.stdout


@pytest.mark.parametrize("bad, words", [
    ("1e999999999", "exponent too large"),      # was a billion-digit integer (hang, memory)
    ("1e-999999999", "exponent too large"),
    ("1_000", "not a number"), ("\u0663", "not a number"), ("0x10", "not a number"),
    ("nan", "not a finite number"), ("-Infinity", "not a finite number"),
    ("abc", "not a number"), ("1/0", "zero denominator"), ("", "empty"),
    (True, "boolean"), (None, "not a number"), (1j, "not a number"), ([1], "not a number"),
])
def test_rejected_inputs_have_specific_messages(bad, words):
    # counted instead of timed: rejecting "1e999999999" must not build the billion-digit integer
    import tracemalloc
    tracemalloc.start()
    try:
        with pytest.raises(InputError, match=words):
            to_rational(bad, "p")
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 10 ** 6


def test_numpy_and_decimal_inputs():
    import numpy as np
    assert to_rational(np.longdouble(0.5)) == fmpq(1, 2)
    assert to_rational(np.float32(0.1)) == fmpq(13421773, 134217728)
    with pytest.raises(InputError, match="boolean"):
        to_rational(np.bool_(True))
    with pytest.raises(InputError, match="not a finite"):
        to_rational(np.float64("nan"))
    with pytest.raises(InputError, match="exponent too large"):
        to_rational(Decimal("1e999999999"))


def test_the_digit_limit_is_a_setting():
    from p3p_classify import set_max_input_digits
    from p3p_classify.exact import rationals
    big = "1" * 2500 + "/7"                  # 8192-bit inputs are about 2467 digits
    with pytest.raises(InputError, match="the limit is 1000 digits"):
        to_rational(big)
    try:
        set_max_input_digits(3000)
        assert to_rational(big) == fmpq(int("1" * 2500), 7)
        with pytest.raises(InputError, match="the limit is 3000 digits"):
            to_rational("1e-3000")
    finally:
        set_max_input_digits(rationals.DEFAULT_MAX_DIGITS)
    for bad in (0, 99, 1.5e3, True):
        with pytest.raises(InputError, match="at least 100"):
            set_max_input_digits(bad)
    assert rationals.MAX_DIGITS == 1000 == MAX_DIGITS


def test_the_command_line_reads_the_digit_limit_from_the_environment():
    import os
    import random
    rng = random.Random(4)
    params = [f"{rng.randrange(10 ** 2400)}/{rng.randrange(1, 10 ** 2400)}" for _ in range(3)] + \
             [f"{rng.randrange(10 ** 2400)}/{10 ** 2399}" for _ in range(2)]
    refused = run_cli("solve", *params, "--json")
    assert refused.returncode == 2 and "too many digits" in refused.stderr
    env = {**os.environ, "P3P_CLASSIFY_MAX_INPUT_DIGITS": "2500"}
    answered = run_cli("solve", *params, "--json", env=env)
    assert answered.returncode == 0, answered.stderr
    assert json.loads(answered.stdout)["n_complex"] == 4
    junk = run_cli("solve", "1", "1", "1", "1", "1", env={**os.environ, "P3P_CLASSIFY_MAX_INPUT_DIGITS": "many"})
    assert "is not an integer of at least 100" in junk.stderr
