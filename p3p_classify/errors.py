"""The exceptions p3p_classify raises on purpose, under one base class.

Every error the library raises deliberately is a :class:`P3PError`; anything else that
escapes is a bug.  The command line maps them to exit codes and JSON lines carry their
message in ``"error"`` (see :data:`EXIT_CODES`).

* :class:`InputError` (also a ``ValueError``): a value that is not an exact number, a
  zero denominator, wrong shapes or keys, a value beyond a documented limit;
* :class:`GeometryError` (an ``InputError``): world points or bearings that are no P3P
  scene (coincident or collinear points, a zero bearing, ...);
* :class:`PrecisionError` (also an ``ArithmeticError``): a refinement would pass the
  precision cap the caller set (:func:`~p3p_classify.exact.precision.set_precision_cap`;
  there is none by default, so valid input never raises it);
* :class:`InternalError` (also a ``RuntimeError``): a self-check failed (two routes
  disagree, a root was lost).  This is a bug in p3p_classify: please report it.

>>> issubclass(GeometryError, InputError), issubclass(PrecisionError, P3PError)
(True, True)
"""
from __future__ import annotations

__all__ = ["P3PError", "InputError", "GeometryError", "PrecisionError", "InternalError", "EXIT_CODES", "exit_code",
           "describe", "elide", "MAX_MESSAGE"]


class P3PError(Exception):
    """Base class of every error p3p_classify raises on purpose."""


class InputError(P3PError, ValueError):
    """A value the library cannot read as an exact rational number, or input of the wrong shape."""


class GeometryError(InputError):
    """Input that is not a valid P3P scene (shapes, coincident/collinear points, ...)."""


class PrecisionError(P3PError, ArithmeticError):
    """A refinement would pass the caller's precision cap (``set_precision_cap``; none by default)."""


class InternalError(P3PError, RuntimeError):
    """A failed self-check inside p3p_classify (a bug: the input is not at fault)."""


#: Exit status of the command line for each error class (most specific first); anything that is
#: not a P3PError is a bug and exits 4 too.  Besides these: 1 is a failed check (``derive --check``)
#: or a file that cannot be read or written, 130 an interrupt (Ctrl-C), 141 a closed output pipe.
EXIT_CODES = ((GeometryError, 2), (InputError, 2), (PrecisionError, 3), (InternalError, 4), (P3PError, 4))


def exit_code(error: BaseException) -> int:
    """The command line's exit status for ``error``.

    >>> exit_code(InputError("bad")), exit_code(InternalError("bug"))
    (2, 4)
    """
    for cls, code in EXIT_CODES:
        if isinstance(error, cls):
            return code
    return 4


#: The longest message :func:`describe` returns (characters); longer ones are elided in the middle.
MAX_MESSAGE = 1000


def elide(text: str, limit: int = MAX_MESSAGE) -> str:
    """``text`` shortened in the middle to at most about ``limit`` characters, saying how much went.

    >>> elide("x" * 30, 20)
    'xxxxxxxx[... 14 characters elided ...]xxxxxxxx'
    """
    if len(text) <= limit:
        return text
    keep = max(limit // 2 - 2, 1)
    return f"{text[:keep]}[... {len(text) - 2 * keep} characters elided ...]{text[-keep:]}"


def describe(error: BaseException) -> str:
    """The one-line message the command line prints (after ``error: ``) and JSON lines carry in ``"error"``.

    Input and geometry errors are their message; a precision cap says so; anything else (an
    :class:`InternalError` or an exception p3p_classify does not raise on purpose) is marked as a bug.
    Messages are capped at :data:`MAX_MESSAGE` characters.

    >>> describe(InputError("zero denominator in '1/0'"))
    "zero denominator in '1/0'"
    >>> describe(PrecisionError("could not separate the roots at 2^-4096"))
    'precision limit reached: could not separate the roots at 2^-4096'
    >>> describe(ZeroDivisionError("division by zero"))
    'internal error (a bug, please report): ZeroDivisionError: division by zero'
    """
    text = " ".join(str(error).split()) or type(error).__name__      # one line
    if isinstance(error, InputError):
        return elide(text)
    if isinstance(error, PrecisionError):
        return elide(f"precision limit reached: {text}")
    if isinstance(error, InternalError):
        return elide(f"internal error (a bug, please report): {text}")
    return elide(f"internal error (a bug, please report): {type(error).__name__}: {text}")
