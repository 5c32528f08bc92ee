"""The one precision policy of p3p_classify: decimal digits -> bits, working precision, refinement steps.

Every refinement loop in the package asks this module how many bits to use:

* :func:`bits_for_digits` -- the bits that ``digits`` significant decimal digits carry
  (ceil(digits * log2 10), computed exactly with integers);
* :func:`accuracy_bits` -- the relative accuracy a ball needs before its midpoint is printed
  with ``digits`` digits (a few guard bits more);
* :func:`working_precision` -- where a computation aiming at ``digits`` digits starts;
* :func:`next_precision` -- the next precision of a loop that was not accurate enough: the
  missing bits plus a margin when the shortfall is known (no 2x overshoot), else twice the bits.

No loop has a built-in cap: every refinement in the package terminates on valid input.  A
service that must bound its work sets a cap with :func:`set_precision_cap` (or the
:func:`precision_cap` context manager); a loop that would pass it raises
:class:`~p3p_classify.errors.PrecisionError` with a message saying what needed the bits.

>>> bits_for_digits(30), accuracy_bits(30), working_precision(30)
(100, 108, 140)
>>> next_precision(140, "demo", have=90, need=108)
190
>>> with precision_cap(100):
...     next_precision(140, "demo")          # doctest: +ELLIPSIS
Traceback (most recent call last):
...
p3p_classify.errors.PrecisionError: demo needs more than 100 bits of working precision ...
"""
from __future__ import annotations

from contextlib import contextmanager
from functools import lru_cache

from flint import ctx

from p3p_classify.errors import PrecisionError

__all__ = ["BASE_PREC", "SEPARATION_PREC", "GUARD_BITS", "WORKING_MARGIN", "bits_for_digits",
           "accuracy_bits", "working_precision",
           "next_precision", "check_precision", "set_precision_cap", "get_precision_cap", "precision_cap",
           "precision"]

#: Precision of a first look at a number (isolating balls, signs of balls that exclude 0).
BASE_PREC = 64
#: Precision at which balls of measured data that still overlap are taken as not separable: an
#: answer (e.g. "the fourth point cannot disambiguate"), not an error.
SEPARATION_PREC = 4096
#: Relative accuracy, beyond the digits shown, that a ball needs before its midpoint is printed.
GUARD_BITS = 8
#: Extra working bits on top of the accuracy a result needs (rounding in the last operations).
WORKING_MARGIN = 32

# log2(10) = 3.32192809488736234787...; the numerator is rounded up, so bits_for_digits never undershoots
_LOG2_10_NUM, _LOG2_10_DEN = 332192809488736235, 10 ** 17

_cap: int | None = None


def bits_for_digits(digits: int) -> int:
    """The bits carried by ``digits`` decimal digits: the least b with 2^b >= 10^digits (for digits >= 0)."""
    return -(-int(digits) * _LOG2_10_NUM // _LOG2_10_DEN)


@lru_cache(maxsize=256)     # (asked for at every number printed, with a handful of digit counts)
def accuracy_bits(digits: int) -> int:
    """Relative accuracy (bits) a ball needs for its midpoint to be printed with ``digits`` correct digits."""
    return bits_for_digits(digits) + GUARD_BITS


@lru_cache(maxsize=256)
def working_precision(digits: int, margin: int = WORKING_MARGIN) -> int:
    """The precision at which a computation aiming at ``digits`` correct digits starts."""
    return accuracy_bits(digits) + margin


def next_precision(prec: int, what: str, have=None, need=None) -> int:
    """The next working precision of a refinement loop that was not accurate enough at ``prec``.

    With the accuracy reached (``have`` bits) and wanted (``need`` bits), the shortfall plus
    :data:`WORKING_MARGIN` bits are added, at least a quarter more each time (so a loop whose
    shortfall estimate is off still converges fast); without them the precision doubles.
    ``what`` names the computation in the :class:`~p3p_classify.errors.PrecisionError` raised
    when a cap (:func:`set_precision_cap`) is set and would be passed.
    """
    if have is not None and need is not None and have > 0:
        new = max(prec + int(need - have) + WORKING_MARGIN, prec + prec // 4)
    else:
        new = 2 * prec
    return check_precision(new, what)


def check_precision(prec: int, what: str) -> int:
    """``prec`` itself, or a :class:`~p3p_classify.errors.PrecisionError` if it passes the cap."""
    if _cap is not None and prec > _cap:
        raise PrecisionError(f"{what} needs more than {_cap} bits of working precision "
                             "(the precision cap set by set_precision_cap)")
    return prec


def set_precision_cap(bits: int | None) -> int | None:
    """Bound every refinement to ``bits`` of working precision (None: no bound, the default).

    Returns the previous cap.  Meant for services that must bound the time one request takes;
    a refinement that would need more raises :class:`~p3p_classify.errors.PrecisionError`.
    """
    global _cap
    if bits is not None and int(bits) < BASE_PREC:
        raise ValueError(f"a precision cap must be at least {BASE_PREC} bits")
    old, _cap = _cap, (None if bits is None else int(bits))
    return old


def get_precision_cap() -> int | None:
    """The current cap of :func:`set_precision_cap` (None: none)."""
    return _cap


@contextmanager
def precision_cap(bits: int | None):
    """Temporarily set the precision cap (see :func:`set_precision_cap`)."""
    old = set_precision_cap(bits)
    try:
        yield
    finally:
        set_precision_cap(old)


class precision:  # noqa: N801  (used as a function: ``with precision(bits):``)
    """Temporarily set flint's working precision (flint keeps it globally): ``with precision(bits): ...``.

    (A small class rather than a generator-based context manager: entered on every ball computation,
    and about 0.6 us cheaper a use.)
    """

    __slots__ = ("bits", "old")

    def __init__(self, bits: int):
        self.bits = bits

    def __enter__(self):
        self.old = ctx.prec
        ctx.prec = self.bits

    def __exit__(self, *exc):
        ctx.prec = self.old
