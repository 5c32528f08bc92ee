"""Order-free, multiplicity-aware matching of a solver's poses to the exact poses of a scene.

Distance of two poses: max(rotation angle in radians, |t - t'| / |t'|), with t' the exact
translation (:func:`distance`).  At a tolerance ``tol``, pairs (returned, exact) closer than
``tol`` are taken in increasing distance; an exact pose of multiplicity m absorbs up to m
returned poses (a double pose may rightly be returned twice), and a returned pose is matched once.
A returned pose within ``tol`` of an exact pose that is already full is a *duplicate*; one
within ``tol`` of none is *unmatched*.  So the result does not depend on the order of either list.

>>> import numpy as np
>>> I, t = np.eye(3), np.array([0.0, 0.0, 5.0])
>>> m = match([(I, t), (I, t), (I, t + 1)], [(I, t)], [1], 1e-6)
>>> m.matched, m.duplicates, m.unmatched
({0: 0}, [1], [2])
>>> match([(I, t), (I, t)], [(I, t)], [2], 1e-6).duplicates     # a double pose, hit twice
[]
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["distance", "distances", "match", "Matching"]

_SQRT8 = float(np.sqrt(8.0))


def distance(R, t, R_ref, t_ref) -> tuple[float, float]:
    """(rotation angle 2 asin(|R - R_ref|_F / sqrt 8), |t - t_ref| / |t_ref|) in float64."""
    rot = 2.0 * float(np.arcsin(min(1.0, float(np.linalg.norm(np.asarray(R) - R_ref)) / _SQRT8)))
    scale = float(np.linalg.norm(t_ref)) or 1.0
    return rot, float(np.linalg.norm(np.asarray(t) - t_ref)) / scale


def distances(returned, exact) -> np.ndarray:
    """The matrix of max(rotation, translation) distances, returned x exact (NaN poses give inf)."""
    out = np.full((len(returned), len(exact)), np.inf)
    for i, (R, t) in enumerate(returned):
        if not (np.all(np.isfinite(R)) and np.all(np.isfinite(t))):
            continue
        for j, (Re, te) in enumerate(exact):
            out[i, j] = max(distance(R, t, Re, te))
    return out


@dataclass
class Matching:
    """``matched``: returned index -> exact index; ``duplicates`` and ``unmatched``: returned indices."""
    matched: dict = field(default_factory=dict)
    duplicates: list = field(default_factory=list)
    unmatched: list = field(default_factory=list)

    def hits(self, j: int) -> int:
        """How many returned poses matched exact pose j."""
        return sum(1 for v in self.matched.values() if v == j)


def match(returned, exact, multiplicities, tol: float, dist: np.ndarray | None = None) -> Matching:
    """Match returned (R, t) poses to exact ones (see the module docstring); ``dist`` may be precomputed."""
    d = distances(returned, exact) if dist is None else dist
    capacity = [max(1, m or 1) for m in multiplicities]
    out = Matching()
    pairs = sorted((d[i, j], i, j) for i in range(d.shape[0]) for j in range(d.shape[1]) if d[i, j] <= tol)
    for _, i, j in pairs:
        if i not in out.matched and capacity[j] > 0:
            out.matched[i] = j
            capacity[j] -= 1
    for i in range(d.shape[0]):
        if i in out.matched:
            continue
        if d.shape[1] and np.min(d[i]) <= tol:
            out.duplicates.append(i)
        else:
            out.unmatched.append(i)
    return out
