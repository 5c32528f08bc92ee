"""Memos of per-point results, registered in one place so that they can be cleared together.

The engine remembers a few results per polynomial or per parameter point: the isolation of a
polynomial (refining a number isolates its polynomial again), its real-root count and its factors,
the last quartic's modular test (its real roots share it), the last point's integers and
coefficient values (the classifier, the fast path and the exact route all read them).  They make
repeated questions about one point cheap and say nothing about a new one.

:func:`clear_point_memos` empties them all.  The benchmarks call it before every timed run, so
that a point timed several times costs what a new batch line costs (each line is a new point);
a long-lived service may call it to release memory.  Caches that belong to a stratum or to the
table (compiled rows, decided zero patterns, the lines of solutions of the fixed-root sets) are not
point memos and stay.

>>> @point_memo(maxsize=8)
... def square(n):
...     return n * n
>>> square(3), square.cache_info().currsize
(9, 1)
>>> last = last_point_memo((None, None))
>>> last[0] = ("a point", "its value")
>>> clear_point_memos()
>>> square.cache_info().currsize, last[0]
(0, (None, None))
"""
from __future__ import annotations

from functools import lru_cache

__all__ = ["point_memo", "last_point_memo", "on_clear", "clear_point_memos"]

_CLEARERS: list = []


def point_memo(maxsize: int):
    """``functools.lru_cache(maxsize=maxsize)``, emptied by :func:`clear_point_memos`."""
    def wrap(fn):
        cached = lru_cache(maxsize=maxsize)(fn)
        _CLEARERS.append(cached.cache_clear)
        return cached
    return wrap


def last_point_memo(empty) -> list:
    """A one-entry memo ``[empty]`` (the last point's entry, read and replaced at once as one reference),
    set back to ``empty`` by :func:`clear_point_memos`."""
    box = [empty]
    _CLEARERS.append(lambda: box.__setitem__(0, empty))
    return box


def on_clear(clear) -> None:
    """Register ``clear()`` (it empties a memo of another shape) with :func:`clear_point_memos`."""
    _CLEARERS.append(clear)


def clear_point_memos() -> None:
    """Empty every registered per-point memo (see the module docstring)."""
    for clear in _CLEARERS:
        clear()
