"""Exact inputs: everything the library accepts as a number becomes a flint ``fmpq``.

Accepted: ``int``, ``fractions.Fraction``, ``decimal.Decimal``, ``str`` (``"3"``,
``"-3/7"``, ``"0.125"``, ``"1e-3"``; decimals are read exactly, so ``"0.1"`` is 1/10),
Python ``float`` (read as the exact binary value it holds, so ``0.1`` is
3602879701896397/36028797018963968), numpy integers and floats (likewise, longdouble too), sympy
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
p3p_classify.errors.InputError: zero denominator in '1/0'
"""
from __future__ import annotations

import re
from decimal import Decimal, InvalidOperation
from fractions import Fraction
from numbers import Integral, Rational

from flint import fmpq, fmpz

from p3p_classify.errors import InputError

__all__ = ["InputError", "to_rational", "to_rationals"]


_FRACTION = re.compile(r"^\s*([+-]?[0-9]+)\s*/\s*([+-]?[0-9]+)\s*$", re.ASCII)
_DECIMAL = re.compile(r"^\s*[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE]([+-]?[0-9]+))?\s*$", re.ASCII)

# A decimal exponent beyond this is refused: "1e999999999" is 11 characters but a
# billion-digit integer (the text itself may be as long as you like).
MAX_EXPONENT = 100_000


def _from_fraction(value: Fraction) -> fmpq:
    return fmpq(value.numerator, value.denominator)


def _integer(text: str) -> int:
    # int(str) refuses more than 4300 digits (CVE-2020-10735); Decimal has no such limit
    return int(text) if len(text) < 4000 else int(Decimal(text))


def _from_text(text: str, what: str) -> fmpq:
    m = _FRACTION.match(text)
    if m:
        num, den = _integer(m.group(1)), _integer(m.group(2))
        if den == 0:
            raise InputError(f"zero denominator in {_show(text)}{what}")
        return fmpq(num, den)
    stripped = text.strip()
    if not stripped:
        raise InputError(f"empty string is not a number{what}")
    m = _DECIMAL.match(text)
    if not m:
        try:
            finite = Decimal(stripped).is_finite()
        except (InvalidOperation, ValueError):
            finite = True
        if not finite:
            raise InputError(f"not a finite number: {_show(text)}{what}")
        raise InputError(f"not a number: {_show(text)}{what}")
    if m.group(1) is not None and abs(_integer(m.group(1))) > MAX_EXPONENT:
        raise InputError(f"exponent too large (|e| > {MAX_EXPONENT}): {_show(text)}{what}")
    return _from_fraction(Fraction(Decimal(stripped)))


def _show(text: str, limit: int = 60) -> str:
    """repr of the text, shortened in the middle when long (error messages stay one line)."""
    if len(text) <= limit:
        return repr(text)
    return repr(text[:limit // 2] + "..." + text[-limit // 4:]) + f" ({len(text)} characters)"


def to_rational(value, name: str | None = None) -> fmpq:
    """Return ``value`` as an exact ``fmpq``; raise :class:`InputError` with a specific reason."""
    what = f" (for {name})" if name else ""
    if isinstance(value, bool) or type(value).__name__ in ("bool_", "bool"):     # numpy.bool_ too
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
        if abs(value.as_tuple().exponent) > MAX_EXPONENT:
            raise InputError(f"exponent too large (|e| > {MAX_EXPONENT}): {value!r}{what}")
        return _from_fraction(Fraction(value))
    if isinstance(value, float) or (type(value).__module__ == "numpy" and hasattr(value, "as_integer_ratio")):
        try:                         # float, numpy float16/32/64/longdouble: the exact binary value
            num, den = value.as_integer_ratio()
        except (OverflowError, ValueError):
            raise InputError(f"not a finite number: {value!r}{what}") from None
        return fmpq(int(num), int(den))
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
