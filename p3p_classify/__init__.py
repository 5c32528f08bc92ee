"""p3p_classify: exact, full-branch classification and solution of the P3P problem.

``solve`` and ``classify`` are imported at once (their names are also submodule names,
so they cannot be lazy); the geometry names load on first use, which keeps
``batch`` start-up light.

>>> from p3p_classify import solve, classify
>>> classify(0, "1/2", 0, "1/3", "2/3").components
[12]
>>> solve(0, "1/2", 0, "1/3", "2/3").solutions[0].digits(8)
('4', '2.5495098')
"""
from importlib import import_module

from .classify import classify
from .numbers import InputError
from .solve import solve

__all__ = ["solve", "classify", "scene", "solve_scene", "InputError", "GeometryError"]
__version__ = "0.1.0"

_WHERE = {"scene": "geometry", "solve_scene": "pose", "GeometryError": "geometry"}


def __getattr__(name):
    if name in _WHERE:
        return getattr(import_module(f".{_WHERE[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + __all__)
