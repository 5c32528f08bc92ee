"""Research tools beside the layers: exact families, camera-position maps, slices, multiplicity
structure, the catalogue of strata, stratum samplers, solution-count maps and the physical-maximum search.

May import: any layer below ``cli``; no layer below ``cli`` imports this package (``cli`` offers its commands).

The main entry points: :func:`family` (exact classification along a one-parameter family),
:func:`camera_map` (exact counts for camera positions on a plane grid), :mod:`.catalogue`
(``catalogue.load()``), :func:`camera_structure` / :func:`point_structure` (multiplicities).
"""
from p3p_classify.research import catalogue
from p3p_classify.research.camera_maps import camera_map
from p3p_classify.research.families import family
from p3p_classify.research.structure import camera_structure, point_structure

__all__ = ["family", "camera_map", "catalogue", "camera_structure", "point_structure"]
