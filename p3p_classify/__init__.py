"""p3p_classify: exact, full-branch classification and solution of the P3P problem.

The public API: :func:`solve` and :func:`classify` (parameters p, q, r, a, b as exact
rationals), :func:`scene` and :func:`solve_scene` (world points and bearings -> poses),
their result types and the errors.  The layers, from the bottom up (each imports only
the ones before it): ``errors`` -> ``exact`` -> ``table`` -> ``verify`` -> ``engine`` ->
``geometry`` -> ``io`` -> ``cli``; the tools ``derive``, ``errata`` and ``research`` sit
beside them and are imported by nothing in the layers.

The geometry names load on first use, which keeps ``batch`` start-up light.

>>> from p3p_classify import solve, classify
>>> classify(0, "1/2", 0, "1/3", "2/3").components
[12]
>>> solve(0, "1/2", 0, "1/3", "2/3").solutions[0].digits(8)
('4', '2.5495098')
"""
from importlib import import_module

from p3p_classify.engine.classify import Classification, classify
from p3p_classify.engine.solve import SolveResult, solve
from p3p_classify.errors import GeometryError, InputError, InternalError, P3PError, PrecisionError

__all__ = ["solve", "classify", "scene", "solve_scene", "SolveResult", "Classification", "Scene", "SceneResult",
           "Pose", "P3PError", "InputError", "GeometryError", "PrecisionError", "InternalError"]
__version__ = "0.1.0"

_LAZY = {"scene": "p3p_classify.geometry.scenes", "Scene": "p3p_classify.geometry.scenes",
         "solve_scene": "p3p_classify.geometry.pose", "SceneResult": "p3p_classify.geometry.pose",
         "Pose": "p3p_classify.geometry.pose"}


def __getattr__(name):
    if name in _LAZY:
        return getattr(import_module(_LAZY[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + __all__)
