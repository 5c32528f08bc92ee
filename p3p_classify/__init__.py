"""p3p_classify: exact, full-branch classification and solution of the P3P problem.

The public API: :func:`solve` and :func:`classify` (parameters p, q, r, a, b as exact
rationals), :func:`scene` and :func:`solve_scene` (world points and bearings -> poses),
their result types (:class:`SolveResult`, :class:`Classification`, :class:`Scene`,
:class:`SceneResult`, :class:`Pose`) and the errors (:class:`P3PError` and its subclasses
:class:`InputError`, :class:`GeometryError`, :class:`PrecisionError`, :class:`InternalError`).
The layers, from the bottom up (each imports only the ones before it): ``errors`` -> ``exact``
-> ``table`` -> ``verify`` -> ``engine`` -> ``geometry`` -> ``io`` -> ``cli``; the tools
``derive``, ``errata``, ``research`` and ``groundtruth`` sit beside them, between ``io`` and ``cli``:
no layer from ``errors`` to ``io`` imports them, and ``cli`` imports them for their commands.

Beside them, three entry points of the tools: :func:`dataset` and :func:`evaluate` (ground
truth for float solvers, :mod:`p3p_classify.groundtruth`) and :func:`catalogue` (the catalogue of
strata, :mod:`p3p_classify.research.catalogue`).  These and the geometry names load on first use,
which keeps ``batch`` start-up light.

>>> from p3p_classify import solve, classify
>>> classify(0, "1/2", 0, "1/3", "2/3").components
[12]
>>> res = solve(0, "1/2", 0, "1/3", "2/3")
>>> res.n_complex, res.n_real, len(res.solutions)
(2, 2, 1)
>>> res.solutions[0].digits(8)
('4', '2.5495098')
>>> from p3p_classify import scene, solve_scene
>>> s = scene([[0, 0, 4], [6, 0, 8], [0, 4, 3], [2, 2, 6]],     # A, B, C and a fourth point D
...           [[0, 0, 1], [3, 0, 4], [0, 4, 3], [1, 1, 3]])     # bearings (any positive length)
>>> s.params
(24/25, 6/5, 8/5, 77/52, 17/52)
>>> pose = solve_scene(s).poses[0]
>>> pose.t, pose.depths[:3]
((0, 0, 0), (4, 10, 5))
>>> from p3p_classify import InputError
>>> try:
...     solve(1, 1, 1, 1, "1/0")
... except InputError as e:
...     print(e)
zero denominator in '1/0' (for b)
"""
from importlib import import_module

from p3p_classify.engine.classify import Classification, classify
from p3p_classify.engine.solve import SolveResult, solve
from p3p_classify.errors import GeometryError, InputError, InternalError, P3PError, PrecisionError
from p3p_classify.exact.rationals import set_max_input_digits

__all__ = ["solve", "classify", "scene", "solve_scene", "SolveResult", "Classification", "Scene", "SceneResult",
           "Pose", "P3PError", "InputError", "GeometryError", "PrecisionError", "InternalError",
           "dataset", "evaluate", "catalogue", "set_max_input_digits"]
__version__ = "0.1.0"

_LAZY = {"scene": "p3p_classify.geometry.scenes", "Scene": "p3p_classify.geometry.scenes",
         "solve_scene": "p3p_classify.geometry.pose", "SceneResult": "p3p_classify.geometry.pose",
         "Pose": "p3p_classify.geometry.pose",
         "dataset": "p3p_classify.groundtruth.datasets", "evaluate": "p3p_classify.groundtruth.evaluation"}


def catalogue() -> list[dict]:
    """The catalogue of strata and their intersections (``data/catalogue.jsonl``), one dict a row.

    See :mod:`p3p_classify.research.catalogue` for the fields and how the file is made.

    >>> rows = catalogue()
    >>> any(row["stratum"] == "generic" for row in rows)
    True
    """
    return import_module("p3p_classify.research.catalogue").load()


def __getattr__(name):
    """The geometry names and the ground-truth entry points, imported on first use."""
    if name in _LAZY:
        return getattr(import_module(_LAZY[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    """Every name, the lazy ones included."""
    return sorted(set(globals()) | set(__all__))
