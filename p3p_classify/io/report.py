"""Results as plain JSON-ready dictionaries (the batch and --json format)."""
from __future__ import annotations


def _exact(num) -> dict:
    lo, hi = num.isolating_interval()
    return {"polynomial": [str(c) for c in num.poly.coeffs()], "interval": [str(lo), str(hi)]}


def result_to_dict(res, digits: int = 30, exact: bool = False) -> dict:
    sols = []
    for pt in res.solutions:
        xs, ys = pt.digits(digits)
        s = {"x": xs, "y": ys, "multiplicity": pt.multiplicity}
        if exact:
            s["exact"] = {"x": _exact(pt.x), "y": _exact(pt.y)}
        sols.append(s)
    return {
        "components": list(res.components),
        "triangular_sets": list(res.triangular_sets),
        "n_complex": res.n_complex,
        "n_real": res.n_real,
        "infinite": res.infinite,
        "curves": list(res.curves),
        "solutions": sols,
        "vanishing": list(res.vanishing),
        "realizable": res.realizable,
        "table1": res.table1,
        "warnings": list(res.warnings),
    }
