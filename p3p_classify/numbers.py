"""Exact inputs: everything the library accepts as a number becomes a flint ``fmpq``.

Accepted: ``int``, ``fractions.Fraction``, ``decimal.Decimal``, ``str`` (``"3"``,
``"-3/7"``, ``"0.125"``, ``"1e-3"``; decimals are read exactly, so ``"0.1"`` is 1/10),
Python ``float`` (read as the exact binary value it holds, so ``0.1`` is
3602879701896397/36028797018963968), numpy integers and floats (likewise), sympy
``Rational`` and flint ``fmpz``/``fmpq``.

>>> to_rational("-3/7")
-3/7
>>> to_rational("0.1")
1/10
>>> to_rational(0.5)
1/2
>>> to_rational("1/0")
Traceback (most recent call last):
...
p3p_classify.numbers.InputError: zero denominator in '1/0'
"""
from __future__ import annotations

import math
import re
from decimal import Decimal, InvalidOperation
from fractions import Fraction
from numbers import Integral, Rational

from flint import fmpq, fmpz

__all__ = ["InputError", "to_rational", "to_rationals"]


class InputError(ValueError):
    """A value the library cannot read as an exact rational number (or bad shapes)."""


_FRACTION = re.compile(r"^\s*([+-]?\d+)\s*/\s*([+-]?\d+)\s*$")


def _from_fraction(value: Fraction) -> fmpq:
    return fmpq(value.numerator, value.denominator)


def _from_text(text: str, what: str) -> fmpq:
    m = _FRACTION.match(text)
    if m:
        num, den = int(m.group(1)), int(m.group(2))
        if den == 0:
            raise InputError(f"zero denominator in {text!r}{what}")
        return fmpq(num, den)
    stripped = text.strip()
    if not stripped:
        raise InputError(f"empty string is not a number{what}")
    try:
        dec = Decimal(stripped)
    except InvalidOperation:
        raise InputError(f"not a number: {text!r}{what}") from None
    if not dec.is_finite():
        raise InputError(f"not a finite number: {text!r}{what}")
    return _from_fraction(Fraction(dec))


def to_rational(value, name: str | None = None) -> fmpq:
    """Return ``value`` as an exact ``fmpq``; raise :class:`InputError` with a specific reason."""
    what = f" (for {name})" if name else ""
    if isinstance(value, bool):
        raise InputError(f"a boolean is not a number{what}: {value!r}")
    if isinstance(value, fmpq):
        return value
    if isinstance(value, (fmpz, int)):
        return fmpq(int(value))
    if isinstance(value, Fraction):
        return _from_fraction(value)
    if isinstance(value, str):
        return _from_text(value, what)
    if isinstance(value, Decimal):
        if not value.is_finite():
            raise InputError(f"not a finite number: {value!r}{what}")
        return _from_fraction(Fraction(value))
    if isinstance(value, float) or type(value).__name__ in ("float64", "float32", "float16"):
        f = float(value)
        if not math.isfinite(f):
            raise InputError(f"not a finite number: {f!r}{what}")
        return _from_fraction(Fraction(f))
    if isinstance(value, Integral):  # numpy integers
        return fmpq(int(value))
    if isinstance(value, Rational):  # numbers.Rational protocol
        den = int(value.denominator)
        if den == 0:
            raise InputError(f"zero denominator{what}")
        return fmpq(int(value.numerator), den)
    # sympy Rational / Integer without importing sympy
    if getattr(value, "is_Rational", False):
        return fmpq(int(value.p), int(value.q))
    if getattr(value, "is_Number", False) or getattr(value, "is_number", False):
        raise InputError(f"not an exact rational (irrational or floating sympy number): {value!r}{what}")
    raise InputError(f"not a number: {value!r} of type {type(value).__name__}{what}")


def to_rationals(values, names) -> tuple[fmpq, ...]:
    """Convert a sequence of values, checking its length against ``names``."""
    values = list(values)
    if len(values) != len(names):
        raise InputError(f"expected {len(names)} values ({', '.join(names)}), got {len(values)}")
    return tuple(to_rational(v, n) for v, n in zip(values, names))


def json_number_to_rational(token: str) -> fmpq:
    """Read a JSON number exactly as its decimal text (so 0.1 is 1/10)."""
    return _from_text(token, "")
