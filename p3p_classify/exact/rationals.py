"""Exact inputs: everything the library accepts as a number becomes a flint ``fmpq``.

Accepted: ``int``, ``fractions.Fraction``, ``decimal.Decimal``, ``str`` (``"3"``,
``"-3/7"``, ``"0.125"``, ``"1e-3"``; decimals are read exactly, so ``"0.1"`` is 1/10),
Python ``float`` (read as the exact binary value it holds, so ``0.1`` is
3602879701896397/36028797018963968), numpy integers and floats (likewise, longdouble too), sympy
``Rational`` and flint ``fmpz``/``fmpq``.

Limits (each refused at once with a specific :class:`InputError`): a numerator or denominator,
as written, of more than :data:`MAX_DIGITS` (1000 by default) decimal digits -- so ``"1e-999"`` is
read and ``"1e-1000"`` is not; text with a digit separator (``"1_000"``) or non-ASCII digits; NaN
and infinities.  Parsing is linear in the length of the text.

The digit limit protects a service from a line whose solve would take minutes (a point near a
degenerate one with 3000-digit parameters, such as p, q, r = 1e-3000, 2e-3000, 3e-3000, took 32 s;
generic 3000-digit points take milliseconds).  It is a setting, as CPython's own limit on the digits
of an int is: :func:`set_max_input_digits` in a program, or the environment variable
``P3P_CLASSIFY_MAX_INPUT_DIGITS`` for the command line and its worker processes (set it on dask workers
too), read when the package is imported.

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

import os
import re
import warnings
from decimal import Decimal, InvalidOperation
from fractions import Fraction
from numbers import Integral, Rational

from flint import fmpq, fmpz

from p3p_classify.errors import InputError

__all__ = ["InputError", "to_rational", "to_rationals", "rational_sqrt", "set_max_input_digits", "MAX_DIGITS",
           "ENVIRONMENT_VARIABLE"]


_FRACTION = re.compile(r"([+-]?[0-9]+)\s*/\s*([+-]?[0-9]+)", re.ASCII)
_DECIMAL = re.compile(r"([+-]?)([0-9]*)(?:\.([0-9]*))?(?:[eE]([+-]?[0-9]+))?", re.ASCII)

#: the environment variable that sets :data:`MAX_DIGITS` when the package is imported
ENVIRONMENT_VARIABLE = "P3P_CLASSIFY_MAX_INPUT_DIGITS"
DEFAULT_MAX_DIGITS = 1000
MIN_MAX_DIGITS = 100


def set_max_input_digits(digits: int) -> None:
    """Set the size limit of one input number: its numerator and its denominator, as written (before
    reduction), have at most ``digits`` decimal digits (default 1000: 1e-999 is read, 1e-1000 refused; at
    least 100).

    >>> set_max_input_digits(3000); to_rational("1e-2999") == fmpq(1, 10 ** 2999)
    True
    >>> set_max_input_digits(DEFAULT_MAX_DIGITS)
    """
    global MAX_DIGITS, MAX_TEXT, SMALL_HEIGHT, _BOUND, _LIMIT
    if isinstance(digits, bool) or not isinstance(digits, int) or digits < MIN_MAX_DIGITS:
        raise InputError(f"the input digit limit must be an integer of at least {MIN_MAX_DIGITS} (the fast lanes "
                         f"read numbers of up to 100 digits directly), got {digits!r}")
    MAX_DIGITS = digits
    # text longer than this (after stripping spaces) cannot be a number within the limit: refused before any
    # parsing, so a megabyte of digits costs nothing
    MAX_TEXT = 2 * digits + 32
    # an fmpq of at most this height (bits) is within the limit (2^SMALL_HEIGHT <= 10^digits): callers that
    # hold fmpq already may skip the check
    SMALL_HEIGHT = (10 ** digits).bit_length() - 1
    _BOUND = fmpz(10) ** digits     # |numerator| < _BOUND and denominator < _BOUND
    _LIMIT = f"the limit is {digits} digits in the numerator and in the denominator"


def _limit_from_environment() -> int:
    text = os.environ.get(ENVIRONMENT_VARIABLE, "").strip()
    if not text:
        return DEFAULT_MAX_DIGITS
    if not (text.isascii() and text.isdigit()) or int(text) < MIN_MAX_DIGITS:
        warnings.warn(f"{ENVIRONMENT_VARIABLE}={text!r} is not an integer of at least {MIN_MAX_DIGITS}: the input "
                      f"digit limit stays "
                      f"{DEFAULT_MAX_DIGITS}", RuntimeWarning, stacklevel=2)
        return DEFAULT_MAX_DIGITS
    return int(text)


MAX_DIGITS = MAX_TEXT = SMALL_HEIGHT = 0
set_max_input_digits(_limit_from_environment())


def _digit_count(n: fmpz) -> str:
    """Decimal digits of |n| for a message: exact when cheap, else a lower bound (no quadratic str())."""
    bits = abs(n).bit_length() if isinstance(n, int) else int(abs(n).bit_length())
    if bits < 12000:
        return str(len(str(abs(int(n)))))
    return f"more than {int((bits - 1) * 0.30102999566398)}"


def _check_size(num, den, shown, what: str) -> None:
    """Refuse a value whose numerator or denominator has more than MAX_DIGITS digits (O(1) comparisons).
    ``shown``: how the message names the value (a callable gives it only when needed)."""
    num, den = fmpz(num), fmpz(den)
    for part, n in (("numerator", num), ("denominator", den)):
        if abs(n) >= _BOUND:
            shown = shown() if callable(shown) else shown
            raise InputError(f"too many digits: the {part} of {shown} has {_digit_count(n)} digits; {_LIMIT}{what}")


def _written_size(shown, what: str, mantissa_digits: int, exponent: int) -> None:
    """Refuse mantissa * 10^exponent when its numerator or denominator as written is beyond the limit,
    before building it (1e999999999 is 11 characters but a billion-digit integer).  ``shown``: the
    value's text for a message (a callable gives it only when needed)."""
    if not mantissa_digits:
        return                                           # zero
    if abs(exponent) <= MAX_DIGITS and mantissa_digits + max(exponent, 0) <= MAX_DIGITS \
            and max(-exponent, 0) < MAX_DIGITS:
        return                                           # the common case: within every limit
    shown = shown() if callable(shown) else shown
    if abs(exponent) > MAX_DIGITS:
        raise InputError(f"exponent too large: {shown} (|exponent| > {MAX_DIGITS}); {_LIMIT}{what}")
    for part, digits in (("numerator", mantissa_digits + max(exponent, 0)), ("denominator", 1 + max(-exponent, 0))):
        if digits > MAX_DIGITS:
            raise InputError(f"too many digits: the {part} of {shown} has {digits} digits; {_LIMIT}{what}")


def _from_text(text: str, what: str) -> fmpq:
    """Parse a number's text in linear time (after a length check that refuses oversize text at once)."""
    stripped = text.strip()
    if not stripped:
        raise InputError(f"empty string is not a number{what}")
    if len(stripped) > MAX_TEXT:
        raise InputError(f"too many digits: {_show(stripped)} is longer than any number within the limit; {_LIMIT}{what}")
    m = _FRACTION.fullmatch(stripped)
    if m:
        num, den = int(m.group(1)), int(m.group(2))
        if den == 0:
            raise InputError(f"zero denominator in {_show(text)}{what}")
        if len(stripped) > MAX_DIGITS:       # shorter text cannot hold a part of more than MAX_DIGITS digits
            _check_size(num, abs(den), lambda: _show(stripped), what)
        return fmpq(num, den)
    m = _DECIMAL.fullmatch(stripped)
    if not m or not (m.group(2) or m.group(3)):
        try:
            finite = Decimal(stripped).is_finite()
        except (InvalidOperation, ValueError):
            finite = True
        if not finite:
            raise InputError(f"not a finite number: {_show(text)}{what}")
        raise InputError(f"not a number: {_show(text)}{what}")
    sign, whole, frac, exp_text = m.group(1), m.group(2), m.group(3) or "", m.group(4)
    mantissa = (whole + frac).lstrip("0")
    exponent = (int(exp_text) if exp_text is not None else 0) - len(frac)     # value = mantissa * 10^exponent
    _written_size(lambda: _show(stripped), what, len(mantissa), exponent)
    if not mantissa:
        return fmpq(0)
    num = int(sign + mantissa)
    return fmpq(num * 10 ** exponent) if exponent >= 0 else fmpq(num, 10 ** -exponent)


def _show(text: str, limit: int = 60) -> str:
    """repr of the text, shortened in the middle when long (error messages stay one line)."""
    if len(text) <= limit:
        return repr(text)
    return repr(text[:limit // 2] + "..." + text[-limit // 4:]) + f" ({len(text)} characters)"


def _checked(num, den, value, what: str) -> fmpq:
    _check_size(num, den, f"this {type(value).__name__}", what)
    return fmpq(num, den)


def to_rational(value, name: str | None = None) -> fmpq:
    """Return ``value`` as an exact ``fmpq``; raise :class:`InputError` with a specific reason."""
    what = f" (for {name})" if name else ""
    if type(value) is str:           # the common case first (a str is never a boolean)
        return _from_text(value, what)
    if isinstance(value, bool) or type(value).__name__ in ("bool_", "bool"):     # numpy.bool_ too
        raise InputError(f"a boolean is not a number{what}: {value!r}")
    if isinstance(value, fmpq):
        return _checked(value.p, value.q, value, what)
    if isinstance(value, (fmpz, int)):
        return _checked(value, 1, value, what)
    if isinstance(value, Fraction):
        return _checked(value.numerator, value.denominator, value, what)
    if isinstance(value, str):
        return _from_text(value, what)
    if isinstance(value, Decimal):
        if not value.is_finite():
            raise InputError(f"not a finite number: {value!r}{what}")
        sign, digits, exponent = value.as_tuple()
        mantissa = "".join(map(str, digits)).lstrip("0")
        _written_size(_show(str(value)), what, len(mantissa), exponent)
        num = int(("-" if sign else "") + (mantissa or "0"))
        return fmpq(num * 10 ** exponent) if exponent >= 0 else fmpq(num, 10 ** -exponent)
    if isinstance(value, float) or (type(value).__module__ == "numpy" and hasattr(value, "as_integer_ratio")):
        try:                         # float, numpy float16/32/64/longdouble: the exact binary value
            num, den = value.as_integer_ratio()
        except (OverflowError, ValueError):
            raise InputError(f"not a finite number: {value!r}{what}") from None
        return _checked(int(num), int(den), value, what)      # numpy.longdouble can exceed the limit
    if isinstance(value, Integral):  # numpy integers
        return _checked(int(value), 1, value, what)
    if isinstance(value, Rational):  # numbers.Rational protocol
        den = int(value.denominator)
        if den == 0:
            raise InputError(f"zero denominator{what}")
        return _checked(int(value.numerator), den, value, what)
    # sympy Rational / Integer without importing sympy
    if getattr(value, "is_Rational", False):
        return _checked(int(value.p), int(value.q), value, what)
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


def rational_sqrt(value: fmpq):
    """The exact rational square root of ``value`` >= 0, or None if it is not a rational square.

    >>> rational_sqrt(fmpq(9, 4)), rational_sqrt(fmpq(2))
    (3/2, None)
    """
    if type(value) is not fmpq:
        value = fmpq(value)
    if value < 0:
        return None
    num, den = value.p, value.q
    if num.is_square() and den.is_square():
        return fmpq(num.isqrt(), den.isqrt())
    return None
