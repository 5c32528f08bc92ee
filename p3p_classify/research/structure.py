"""Multiplicity structure of a scene or a parameter point, decided exactly.

For a parameter point the engine gives every solution with its multiplicity.  For a camera
at a rational position O over rational world points A, B, C the cosines are irrational in
general, so the solutions are counted on the rescaled system of :mod:`p3p_classify.research.families`
(rational coefficients; the true pose is (xi, eta) = (1, 1)), and the position is located
exactly: on the danger cylinder (squared distance to the axis equal to the circumradius
squared, in rationals), on the circumcircle (in the plane and on the circle: a curve of
solutions), and on a special generatrix (on the cylinder with a true solution of multiplicity 3).

>>> s = camera_structure([(1, 0, 0), ("-3/5", "4/5", 0), ("-3/5", "-4/5", 0)], ("3/5", "4/5", 2))
>>> s["on_danger_cylinder"], s["true_multiplicity"]
(True, 2)
"""
from __future__ import annotations

from p3p_classify.errors import GeometryError, InputError
from p3p_classify.exact import linalg as la
from p3p_classify.exact.rationals import to_rationals
from p3p_classify.table.decomposition import PARAMETERS

__all__ = ["point_structure", "camera_structure"]


def point_structure(params) -> dict:
    """Every solution at a rational parameter point with its multiplicity (the engine, exactly).

    The counts follow the curve rule of :mod:`p3p_classify.research.curves`: ``curve`` is True only
    when a curve of solutions has a physical point (``n_physical`` None); ``curves`` lists every
    curve; ``n_real``/``n_complex`` are None when there is a curve (its real points are infinitely
    many); ``solutions`` are the isolated physical ones, ``multiplicities`` those of every isolated one.
    """
    from p3p_classify.engine.solve import solve_point
    from p3p_classify.research.curves import engine_counts
    res = solve_point(to_rationals(params, PARAMETERS))
    counts = engine_counts(res)
    return {"components": list(res.components), "curve": counts["curve"], "curves": counts["curves"],
            "n_complex": counts["n_complex"], "n_real": counts["n_real"], "n_physical": counts["n_physical"],
            "solutions": [{"x": pt.digits(20)[0], "y": pt.digits(20)[1], "multiplicity": pt.multiplicity}
                          for pt in res.solutions],
            "multiplicities": counts["multiplicities"]}


def camera_structure(points, camera) -> dict:
    """Where the camera O is relative to the danger cylinder and circumcircle of A, B, C, and the
    multiplicities of the solutions (all exact).

    Counts as in :func:`point_structure` (the curve rule of :mod:`p3p_classify.research.curves`), in the
    rescaled unknowns xi, eta; ``true_multiplicity`` is that of the true pose (xi, eta) = (1, 1), None
    when it lies on a curve of solutions."""
    from flint import fmpq_poly

    from p3p_classify.geometry.scenes import circumcircle
    from p3p_classify.research.expressions import RationalFunction
    from p3p_classify.research.family_systems import camera_system
    from p3p_classify.research.curves import common_line, solution_counts
    from p3p_classify.research.numberfield import NumberField, multiplicity_at
    from p3p_classify.research.camera_maps import world_triangle
    A, B, C = world_triangle(points)
    try:
        O = to_rationals(camera, ("camera X", "camera Y", "camera Z"))
    except TypeError:                       # a bare number, not a point
        raise InputError(f"the camera is a point (X, Y, Z), got {camera!r}") from None
    if O in (A, B, C):
        raise GeometryError("the camera coincides with a world point")
    centre, rho2, n = circumcircle(A, B, C)
    w = la.sub(O, centre)
    height2 = la.dot(w, n) ** 2 / la.norm2(n)
    axis2 = la.norm2(w) - height2
    on_cylinder = axis2 == rho2
    in_plane = height2 == 0
    on_circle = on_cylinder and in_plane
    system = camera_system([A, B, C], [RationalFunction(fmpq_poly([c])) for c in O])
    K = NumberField.rational(0)
    counts = solution_counts(K, system.P1, system.P2, system.V, ("xi", "eta"))
    out = {"on_danger_cylinder": on_cylinder, "on_circumcircle": on_circle, "coplanar_rays": in_plane,
           "curve": counts["curve"], "curves": counts["curves"], "n_complex": counts["n_complex"],
           "n_real": counts["n_real"], "n_physical": counts["n_physical"], "multiplicities": counts["multiplicities"],
           "physical_multiplicities": counts["physical_multiplicities"]}
    if counts["curves"]:                    # the true pose is on the line, or it is the isolated (simple) point
        al, be, ga = common_line(K, system.P1, system.P2)[0]
        out["true_multiplicity"] = None if K.reduce(al + be + ga) == 0 else 1
    else:
        out["true_multiplicity"] = multiplicity_at(K, system.P1, system.P2, 1, 1)
    out["on_special_generatrix"] = bool(on_cylinder and not on_circle and (out["true_multiplicity"] or 0) >= 3)
    return out
