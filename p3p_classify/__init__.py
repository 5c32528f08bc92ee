"""p3p_classify: exact, full-branch classification and solution of the P3P problem.

>>> from p3p_classify import solve, classify
>>> classify(0, "1/2", 0, "1/3", "2/3").components
[12]
>>> solve(0, "1/2", 0, "1/3", "2/3").solutions[0].digits(8)
('4', '2.5495098')
"""
from .classify import classify
from .geometry import GeometryError, scene
from .numbers import InputError
from .pose import solve_scene
from .solve import solve

__all__ = ["solve", "classify", "scene", "solve_scene", "InputError", "GeometryError"]
__version__ = "0.1.0"
