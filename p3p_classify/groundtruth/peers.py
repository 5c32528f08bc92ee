"""Float P3P solvers to evaluate: the built-in peers and user callables, behind one convention.

Every solver is turned into a :class:`Solver` whose ``solve(inputs)`` takes the float64 arrays of
one record (:func:`inputs_of`) and returns a list of (R, t) float arrays with
``x_cam = R X + t``.  Built in (the ``peers`` extra):

* ``opencv-p3p``, ``opencv-ap3p``: ``cv2.solveP3P`` on the record's ``image_points`` and ``K``
  (``SOLVEPNP_P3P`` / ``SOLVEPNP_AP3P``); rvecs become R by ``cv2.Rodrigues``;
* ``poselib``: ``poselib.p3p`` on the unit ``bearings`` and ``world`` points.

A user solver is ``module:function`` (or a Python callable) with PoseLib's convention:
``function(bearings, world)`` with two 3 x 3 float64 arrays (one row per point, A, B, C) returning
a list of (R, t).  With ``rvec=True`` it returns OpenCV's (rvec, tvec) instead.
"""
from __future__ import annotations

import importlib
import math
import os
import sys
from dataclasses import dataclass
from typing import Callable

import numpy as np

from p3p_classify.errors import InputError

__all__ = ["Solver", "BUILTIN", "get_solver", "inputs_of", "rotation_from_rvec"]


def rotation_from_rvec(rvec) -> np.ndarray:
    """Rodrigues vector (axis * angle) -> rotation matrix, as ``cv2.Rodrigues`` (no OpenCV needed)."""
    w = np.asarray(rvec, dtype=float).reshape(3)
    angle = float(np.linalg.norm(w))
    if not math.isfinite(angle):
        return np.full((3, 3), np.nan)
    if angle < 1e-300:
        return np.eye(3)
    k = w / angle
    Kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * Kx + (1 - math.cos(angle)) * (Kx @ Kx)


def inputs_of(record: dict) -> dict:
    """The float64 arrays a peer receives for one record (built once, outside the timed call)."""
    world = np.array(record["world"], dtype=np.float64)[:3]
    return {"world": world, "bearings": np.array(record["bearings"], dtype=np.float64)[:3],
            "image_points": np.ascontiguousarray(np.array(record["image_points"], dtype=np.float64)[:3]),
            "K": np.array(record["K"], dtype=np.float64), "world_cv": np.ascontiguousarray(world.reshape(3, 1, 3))}


@dataclass
class Solver:
    """A named float solver: ``call(inputs)`` runs the peer (timed), ``convert(raw)`` makes (R, t) pairs."""
    name: str
    call: Callable
    convert: Callable

    def solve(self, inputs: dict) -> list:
        return self.convert(self.call(inputs))


def _opencv(flag_name: str) -> Solver:
    try:
        import cv2
    except ImportError:
        raise InputError("opencv solvers need OpenCV: pip install 'p3p_classify[peers]'") from None
    flag = getattr(cv2, flag_name)

    def call(x):
        return cv2.solveP3P(x["world_cv"], x["image_points"].reshape(3, 1, 2), x["K"], None, flags=flag)

    def convert(raw):
        _, rvecs, tvecs = raw
        return [(cv2.Rodrigues(np.asarray(rv, dtype=float).reshape(3, 1))[0]
                 if np.all(np.isfinite(rv)) else np.full((3, 3), np.nan),
                 np.asarray(tv, dtype=float).reshape(3)) for rv, tv in zip(rvecs or (), tvecs or ())]
    return Solver("opencv-" + flag_name.rsplit("_", 1)[1].lower(), call, convert)


def _poselib() -> Solver:
    try:
        import poselib
    except ImportError:
        raise InputError("the poselib solver needs PoseLib: pip install 'p3p_classify[peers]'") from None

    def call(x):
        return poselib.p3p(list(x["bearings"]), list(x["world"]))

    def convert(raw):
        return [(np.asarray(p.R, dtype=float), np.asarray(p.t, dtype=float).reshape(3)) for p in raw]
    return Solver("poselib", call, convert)


BUILTIN = {"opencv-p3p": lambda: _opencv("SOLVEPNP_P3P"), "opencv-ap3p": lambda: _opencv("SOLVEPNP_AP3P"),
           "poselib": _poselib}


def _user(name: str, fn: Callable, rvec: bool) -> Solver:
    def call(x):
        return fn(x["bearings"].copy(), x["world"].copy())

    def convert(raw):
        out = []
        for pair in raw or ():
            first, second = pair
            R = rotation_from_rvec(first) if rvec else np.asarray(first, dtype=float).reshape(3, 3)
            out.append((R, np.asarray(second, dtype=float).reshape(3)))
        return out
    return Solver(name, call, convert)


def _import(module: str):
    """Import ``module``; one not on the path is looked for in the current directory too.

    ``python -m`` and tools such as uvicorn put the current directory on the path; an installed
    ``p3p-classify`` script does not, so ``--solver mysolver:solve`` beside ``mysolver.py`` would
    otherwise fail.
    """
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as e:
        here = os.getcwd()
        if e.name != module.partition(".")[0] or here in sys.path:
            raise
        sys.path.insert(0, here)
        return importlib.import_module(module)


def get_solver(spec, rvec: bool = False) -> Solver:
    """A :class:`Solver` from a built-in name, ``module:function``, a callable, or a (name, callable) pair."""
    if isinstance(spec, Solver):
        return spec
    if isinstance(spec, tuple):
        return _user(spec[0], spec[1], rvec)
    if callable(spec):
        return _user(getattr(spec, "__name__", "solver"), spec, rvec)
    if spec in BUILTIN:
        return BUILTIN[spec]()
    module, sep, attr = str(spec).partition(":")
    if not sep or not module or not attr:
        raise InputError(f"unknown solver {spec!r}: give one of {', '.join(BUILTIN)} or module:function")
    try:
        fn = getattr(_import(module), attr)
    except (ImportError, AttributeError) as e:
        raise InputError(f"cannot load solver {spec!r}: {e}") from None
    if not callable(fn):
        raise InputError(f"solver {spec!r} is not callable")
    return _user(spec, fn, rvec)
