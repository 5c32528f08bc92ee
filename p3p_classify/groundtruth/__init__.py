"""Ground truth for float P3P solvers: exact datasets (:func:`dataset`) and their evaluation (:func:`evaluate`).

A tool beside the layers (like ``research``): it imports the layers (errors, exact, table,
geometry; the engine through geometry), and no layer below ``cli`` imports it (``cli`` offers its commands).

* :mod:`.datasets`: exact scenes of every generator kind with every exact pose, the float64
  inputs exactly as a peer receives them, and the rounding control;
* :mod:`.peers`: the built-in float solvers (OpenCV, PoseLib) and user callables;
* :mod:`.matcher`: the order-free, multiplicity-aware matching of returned poses to exact ones;
* :mod:`.evaluation`: per solver x kind (x stratum) metrics, returned as data;
* :mod:`.report`: the terminal table, Markdown, JSON and plots of an evaluation.
"""
from importlib import import_module

__all__ = ["dataset", "load_dataset", "write_dataset", "evaluate"]

# loaded on first use: the command line builds its parser from this package's constants, and
# the evaluation's numpy should not slow every command's start-up
_LAZY = {"dataset": "datasets", "load_dataset": "datasets", "write_dataset": "datasets", "evaluate": "evaluation"}


def __getattr__(name):
    if name in _LAZY:
        return getattr(import_module(f"p3p_classify.groundtruth.{_LAZY[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + __all__)
