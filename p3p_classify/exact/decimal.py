"""Every number -> text conversion of p3p_classify: balls and exact rationals as decimal strings.

Digits are produced with integer arithmetic on flint's ``fmpz`` (a product by a power of ten,
a shift or one exact division, one correctly rounded step, one radix conversion), so 10^5
digits take milliseconds; no ``Decimal`` of a huge midpoint is ever built.  The text is the
one Python's ``decimal`` module prints for the same correctly rounded value (round half to
even): plain notation unless the decimal exponent reaches 25 in size, then ``1.234E+30``.

>>> from flint import arb, fmpq
>>> ball_to_decimal(arb(37) / 4, 6), rational_digits(fmpq(1, 4), 30), rational_digits(fmpq(2, 3), 5)
('9.25000', '0.25', '0.66667')
>>> rational_digits(fmpq(10) ** 40, 3), rational_digits(fmpq(-1, 7) / 10 ** 30, 4)
('1.00E+40', '-1.429E-31')
"""
from __future__ import annotations

from decimal import MAX_EMAX, MIN_EMIN, ROUND_HALF_EVEN, Context, Decimal
from math import floor, log10

from flint import arb, fmpq, fmpz

from p3p_classify.exact.precision import accuracy_bits, check_precision, next_precision, working_precision

__all__ = ["ball_to_decimal", "rational_digits", "rational_digits_by_integers", "round_to_digits", "format_decimal",
           "digits_of_balls"]

_LOG10_2 = log10(2)
_LOG10_5 = log10(5)

#: operands up to about this many bits are rounded in Python ints (cheaper than flint's for small
#: numbers, and no conversion), larger ones in flint's fmpz (fast products and divisions)
_SMALL_BITS = 4096


def _log10(n) -> float:
    """log10 of a positive integer (int or fmpz; float, accurate to about 1e-12 relative, any size)."""
    k = n.bit_length()
    if k <= 60:
        return log10(int(n))
    return log10(int(n >> (k - 60))) + (k - 60) * _LOG10_2


def _divide_rounded(num, den, shift: int):
    """(round_half_even(num / (den * 2^shift)), exact?) for num >= 0, den > 0, shift >= 0 (one integer type)."""
    if shift:
        d = den << shift
        if den == 1:
            q = num >> shift
            r = num - (q << shift)
        else:
            q, r = divmod(num, d)
    else:
        q, r = divmod(num, den)
        d = den
    twice = r + r
    if twice > d or (twice == d and q & 1):
        q += 1
    return q, r == 0


def round_to_digits(num, den, digits: int, two_exp: int = 0):
    """The value v = num / den * 2^two_exp (num, den > 0 integers) rounded half-even to ``digits``
    significant digits: (N, E, exact) with 10^(digits-1) <= N < 10^digits, N * 10^E the rounded
    value, and exact telling whether it equals v.  N has the integer type of the computation
    (Python int for small operands, fmpz for large ones; both exact).

    >>> round_to_digits(2, 3, 4)
    (6667, -4, False)
    """
    if num.bit_length() + den.bit_length() + abs(two_exp) + 4 * digits <= _SMALL_BITS:
        num, den, ten = int(num), int(den), _INT_POWERS
        lg = log10(num) - log10(den)           # (math.log10 takes Python ints of any size)
    else:
        num, den, ten = fmpz(num), fmpz(den), _FMPZ_POWERS
        lg = _log10(num) - _log10(den)
    if two_exp > 0:
        num, shift = num << two_exp, 0
        lg += two_exp * _LOG10_2
    else:
        shift = -two_exp
        lg -= shift * _LOG10_2
    # first guess of the exponent (off by one at most); the loop corrects it
    E = floor(lg) - digits + 1
    low, high = ten[digits - 1], ten[digits]
    while True:
        N, exact = _divide_rounded(num * ten[-E], den, shift) if E <= 0 else _divide_rounded(num, den * ten[E], shift)
        if N >= high:
            E += 1
        elif N < low:
            E -= 1
        else:
            break
    if N == low:              # 10^(digits-1) may be v rounded up one exponent too coarse (0.00999.. -> 0.0100)
        E1 = E - 1
        finer, finer_exact = (_divide_rounded(num * ten[-E1], den, shift) if E1 <= 0
                              else _divide_rounded(num, den * ten[E1], shift))
        if finer < high:
            return finer, E1, finer_exact
    return N, E, exact


class _PowersOfTen(dict):
    """``powers[k]`` is 10^k (Python int or fmpz: ``kind``), remembered for k below ``keep``
    (every number printed needs two or three of them)."""

    def __init__(self, kind, keep: int):
        super().__init__()
        self.kind, self.keep = kind, keep

    def __missing__(self, k: int):
        p = self.kind(10) ** k
        if k < self.keep:
            self[k] = p
        return p


_CACHED_POWERS = 4096       # exponents kept (the digit counts and exponents of everyday output)
_FMPZ_POWERS = _PowersOfTen(fmpz, _CACHED_POWERS)
_INT_POWERS = _PowersOfTen(int, _CACHED_POWERS)     # (only small k come here: see _SMALL_BITS)


def format_decimal(negative: bool, coefficient: str, exponent: int) -> str:
    """The text of the decimal ``(-1)^negative * coefficient * 10^exponent`` as Python's ``decimal``
    prints it: ``format(d, "f")`` when the adjusted exponent is below 25 in size, else ``str(d)``.

    >>> format_decimal(True, "125", -2), format_decimal(False, "125", 30), format_decimal(False, "5", -40)
    ('-1.25', '1.25E+32', '5E-40')
    """
    sign = "-" if negative else ""
    adjusted = exponent + len(coefficient) - 1
    if abs(adjusted) >= 25 and not (exponent <= 0 and adjusted >= -6):
        rest = "." + coefficient[1:] if len(coefficient) > 1 else ""
        return f"{sign}{coefficient[0]}{rest}E{'+' if adjusted >= 0 else '-'}{abs(adjusted)}"
    if exponent >= 0:
        return sign + coefficient + "0" * exponent
    point = len(coefficient) + exponent
    if point > 0:
        return f"{sign}{coefficient[:point]}.{coefficient[point:]}"
    return f"{sign}0.{'0' * -point}{coefficient}"


def ball_to_decimal(x: arb, digits: int) -> str:
    """Decimal string of the midpoint of a (tight) real ball, ``digits`` significant digits.

    The midpoint m * 2^e is exact and is rounded correctly (half-even).  The string always
    shows ``digits`` significant digits: a midpoint that happens to be a short binary fraction
    (9.25) is padded (9.25000...), so that it does not read as an exact value (exact rationals
    are printed by :func:`rational_digits`).
    """
    m, e = x.mid().man_exp()
    if m == 0:
        return "0"
    if e < 0:
        # The usual ball: m odd, so m / 2^k = m 5^k / 10^k has as many significant digits as m 5^k (no
        # trailing zero).  When that is more than ``digits`` and the operands are small, one correctly
        # rounded division of the decimal module (in C) gives the text, with exactly ``digits`` digits
        # (no padding to do); the integer route below gives the same text, at more Python operations.
        k = -int(e)
        bits = m.bit_length()
        if bits + k + 4 * digits <= _SMALL_BITS and (bits - 1) * _LOG10_2 + k * _LOG10_5 > digits + 1:
            value = (_CONTEXTS.get(digits) or _decimal_context(digits)).divide(Decimal(int(m)), Decimal(1 << k))
            if -25 < value.adjusted() < 25:
                return format(value, "f")
    N, E, _ = round_to_digits(abs(m), 1, digits, int(e))
    return format_decimal(m < 0, str(N), E)


def rational_digits(q, digits: int) -> str:
    """An exact rational rounded (half-even) to ``digits`` significant digits, formatted as
    :func:`ball_to_decimal` formats; an exactly representable value is shown without padding
    (1/4 -> 0.25), as ``decimal`` shows an exact quotient of two integers.

    Small operands go through the ``decimal`` module itself (one correctly rounded division in C,
    the text this function is specified to print); large ones through :func:`round_to_digits`,
    whose cost stays near-linear where ``decimal``'s conversions of huge integers do not.
    """
    if type(q) is not fmpq:
        q = fmpq(q)
    p, d = int(q.p), int(q.q)
    if p == 0:
        return "0"
    if p.bit_length() + d.bit_length() + 4 * digits <= _SMALL_BITS:
        value = (_CONTEXTS.get(digits) or _decimal_context(digits)).divide(Decimal(p), Decimal(d))
        if -25 < value.adjusted() < 25:
            return format(value, "f")            # plain notation (independent of any decimal context)
        negative, coefficient, exponent = value.as_tuple()
        return format_decimal(bool(negative), "".join(map(str, coefficient)), exponent)
    return rational_digits_by_integers(q, digits)


def rational_digits_by_integers(q: fmpq, digits: int) -> str:
    """:func:`rational_digits` of a nonzero ``q`` by integer rounding (:func:`round_to_digits`), any size."""
    N, E, exact = round_to_digits(abs(q.p), q.q, digits)
    text = str(N)
    if exact and E < 0:               # an exact quotient keeps the exponent closest to 0
        strip = min(len(text) - len(text.rstrip("0")), -E)
        text, E = text[:len(text) - strip], E + strip
    return format_decimal(q < 0, text, E)


_CONTEXTS: dict = {}


def _decimal_context(digits: int) -> Context:
    """A ``decimal`` context rounding half-even to ``digits`` significant digits (made once per count)."""
    c = _CONTEXTS.get(digits)
    if c is None:
        # every field given: nothing is taken from decimal.DefaultContext, which a program may change
        c = _CONTEXTS[digits] = Context(prec=digits, rounding=ROUND_HALF_EVEN, Emin=MIN_EMIN, Emax=MAX_EMAX,
                                        capitals=1, clamp=0, flags=[], traps=[])
    return c


def digits_of_balls(ball_at, digits: int, start: int | None = None, what: str = "a decimal expansion",
                    first=None) -> str:
    """``digits`` correct digits of a real number given by balls ``ball_at(prec)`` that shrink to it.

    The precision starts at ``start`` (default :func:`~p3p_classify.exact.precision.working_precision`)
    and grows by the shortfall (:func:`~p3p_classify.exact.precision.next_precision`) until the ball
    has :func:`~p3p_classify.exact.precision.accuracy_bits` of relative accuracy.  ``first``, if
    given, is a ball of the number already at hand: printed at once when it is accurate enough (no
    precision asked for), else the loop's first ball when it starts at ``start`` (``ball_at(start)``).
    The number must not be 0 (a ball of 0 never gains relative accuracy); decide that exactly first.
    """
    need = accuracy_bits(digits)
    if first is not None and first.is_finite() and first.rel_accuracy_bits() >= need:
        return ball_to_decimal(first, digits)
    prec = working_precision(digits)
    if start is not None and start >= prec:
        prec = start
    else:
        first = None
    check_precision(prec, what)
    x = first if first is not None else ball_at(prec)
    while True:
        have = x.rel_accuracy_bits() if x.is_finite() else None
        if have is not None and have >= need:
            return ball_to_decimal(x, digits)
        prec = next_precision(prec, what, have, need)
        x = ball_at(prec)
