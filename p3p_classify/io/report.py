"""Results as plain JSON-ready dictionaries: this module defines the batch and ``--json`` format."""
from __future__ import annotations

from p3p_classify.engine.points import exact_form

__all__ = ["result_to_dict"]


def result_to_dict(res, digits: int = 30, exact: bool = False) -> dict:
    """The JSON record of a :class:`~p3p_classify.engine.solve.SolveResult` (one batch line's result).

    Keys, in this order:

    * ``components``: list of int -- the components (C1, C2, ...) of the applying sets;
    * ``triangular_sets``: list of str -- the applying sets of the table ("TS1", ...);
    * ``n_complex``: int -- distinct isolated complex solutions (a curve of solutions not counted);
    * ``n_real``: int -- distinct isolated real solutions;
    * ``infinite``: bool -- p1 and p2 share a curve of solutions;
    * ``curves``: list of objects, one per curve of solutions (empty unless ``infinite``):
      ``{"equation": str, "physical": bool}`` -- the curve's equation in x, y as text, and
      whether it has a physical point (x > 0, y > 0, v > 0), decided exactly;
    * ``solutions``: list of objects, the isolated physical solutions (x, y, v > 0), sorted by x
      then y: ``{"x": str, "y": str, "multiplicity": int}`` with x, y decimals of ``digits``
      correct significant digits (exact when rational); with ``exact`` also
      ``"exact": {"x": form, "y": form}``, form = ``{"polynomial": [str, ...], "interval": [lo, hi]}``
      (minimal polynomial, constant first; rational isolating interval);
    * ``vanishing``: list of str -- the conditions that vanish (the seed's I0..I8 first);
    * ``realizable``: object -- ``{"realizable": bool, "angle_conditions": bool,
      "has_physical_solution": bool, "failed": [str, ...]}``: realizable = a real scene has these
      parameters (the angle conditions hold, a physical solution -- isolated or on a curve --
      exists and no scene condition fails); ``angle_conditions``: angles in (0, pi) and Gram
      determinant >= 0; ``failed``: the failed scene conditions among
      ``angles_in_open_interval``, ``gram_determinant_nonnegative``, ``sides_positive``,
      ``triangle_inequalities`` (see :mod:`p3p_classify.engine.physical`);
    * ``table1``: list of objects ``{"set", "component", "count", "bound", "exceeded"}``, one per
      applying set: its number of distinct complex solutions against its Table 1 bound (bound
      null for a curve);
    * ``warnings``: list of str -- unusual configurations in words (a curve of solutions, an
      exceeded bound, ...).
    """
    sols = []
    for pt in res.solutions:
        xs, ys = pt.digits(digits)
        s = {"x": xs, "y": ys, "multiplicity": pt.multiplicity}
        if exact:
            s["exact"] = {"x": exact_form(pt.x), "y": exact_form(pt.y)}
        sols.append(s)
    return {
        "components": list(res.components),         # (copies: the record shares no list with the result)
        "triangular_sets": list(res.triangular_sets),
        "n_complex": res.n_complex,
        "n_real": res.n_real,
        "infinite": res.infinite,
        "curves": [c.to_dict() for c in res.curves],
        "solutions": sols,
        "vanishing": list(res.vanishing),
        "realizable": res.realizable,
        "table1": res.table1,
        "warnings": list(res.warnings),
    }
