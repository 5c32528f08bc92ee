"""Solution-count maps: exact counts over a rational grid of two parameters.

Every cell is one exact solve, so a map's boundaries are the true strata.  No
interpolation, no float decides a count.  ``count`` chooses what a cell holds:

* ``physical``: real solutions with x, y > 0 (the default);
* ``real``: distinct real solutions;
* ``complex``: distinct complex solutions;
* ``multiple``: solutions of multiplicity >= 2 (the danger cylinder shows up here).

A cell whose solutions form a curve is listed in ``infinite``; it holds None (infinitely many),
except for the physical count when no curve has a physical point: then the curve lies outside the
physical region and the cell holds the number of isolated physical solutions.

>>> m = count_map({"p": 0, "q": "1/2", "r": 0}, ("a", 0, 1, 3), ("b", "1/3", 1, 3))
>>> m.x_values, m.counts[0]
([0, 1/2, 1], [0, 0, 1])
"""
from __future__ import annotations

from dataclasses import dataclass, field

from flint import fmpq

from p3p_classify.table.decomposition import PARAMETERS
from p3p_classify.exact.rationals import InputError, to_rational

__all__ = ["CountMap", "count_map", "grid"]

COUNTS = ("physical", "real", "complex", "multiple")


def grid(lo, hi, n: int) -> list:
    """n equally spaced exact rationals from lo to hi (both included)."""
    lo, hi = to_rational(lo, "grid start"), to_rational(hi, "grid end")
    if n < 2:
        raise InputError(f"a grid needs at least 2 points, got {n}")
    return [lo + (hi - lo) * fmpq(i, n - 1) for i in range(n)]


@dataclass
class CountMap:
    """counts[j][i] is the count at (x_values[i], y_values[j]); components likewise."""
    x_name: str
    x_values: list
    y_name: str
    y_values: list
    count: str
    base: dict
    counts: list = field(default_factory=list)
    components: list = field(default_factory=list)
    infinite: list = field(default_factory=list)

    def to_csv(self) -> str:
        """One row per cell: x, y, count (empty when infinite), components."""
        rows = [f"{self.x_name},{self.y_name},{self.count},components"]
        for j, yv in enumerate(self.y_values):
            for i, xv in enumerate(self.x_values):
                c = self.counts[j][i]
                comps = " ".join(map(str, self.components[j][i]))
                rows.append(f"{xv},{yv},{'' if c is None else c},{comps}")
        return "\n".join(rows) + "\n"

    def plot(self, ax=None):
        """Draw the map with matplotlib (the ``plot`` extra); returns the axes."""
        try:
            import matplotlib.pyplot as plt
            from matplotlib.colors import BoundaryNorm, ListedColormap
        except ImportError:
            raise ImportError("plotting needs matplotlib: pip install 'p3p_classify[plot]'") from None
        import numpy as np
        if ax is None:
            _, ax = plt.subplots()
        data = np.array([[-1 if c is None else c for c in row] for row in self.counts], dtype=float)
        top = int(max(data.max(), 0))
        cmap = ListedColormap(["black"] + list(plt.get_cmap("viridis", top + 1).colors))
        norm = BoundaryNorm(np.arange(-1.5, top + 1.5), cmap.N)
        xs, ys = [float(v) for v in self.x_values], [float(v) for v in self.y_values]
        img = ax.imshow(data, origin="lower", cmap=cmap, norm=norm, aspect="auto",
                        extent=(xs[0], xs[-1], ys[0], ys[-1]), interpolation="nearest")
        bar = ax.figure.colorbar(img, ax=ax, ticks=range(-1, top + 1))
        bar.set_label(f"{self.count} solutions (-1: curve)")
        ax.set_xlabel(self.x_name)
        ax.set_ylabel(self.y_name)
        fixed = ", ".join(f"{k}={v}" for k, v in self.base.items())
        ax.set_title(f"exact {self.count} counts ({fixed})")
        return ax


def _cell(res, count: str):
    if res.infinite:
        # a curve of solutions: infinitely many real and complex ones; the physical count stays
        # finite (the isolated physical solutions) when no curve meets the physical region
        from p3p_classify.research.curves import engine_counts
        return engine_counts(res)["n_physical"] if count == "physical" else None
    if count == "physical":
        return len(res.solutions)
    if count == "real":
        return res.n_real
    if count == "complex":
        return res.n_complex
    return sum(1 for pt in res.points if (pt.multiplicity or 1) >= 2)


def _row(task):
    """One row of a map (a worker's chunk): (counts, components, the x values on a curve)."""
    fixed, xn, xv, yn, y, count = task
    from p3p_classify.engine.solve import solve_point
    row, comps, infinite = [], [], []
    for x in xv:
        point = dict(fixed, **{xn: x, yn: y})
        res = solve_point(tuple(point[k] for k in PARAMETERS))
        row.append(_cell(res, count))
        comps.append(tuple(res.components))
        if res.infinite:
            infinite.append(x)
    return row, comps, infinite


def count_map(base: dict, x_axis, y_axis, count: str = "physical", progress=None, mapper=None) -> CountMap:
    """Exact counts over a grid.  ``base`` fixes the three other parameters;
    ``x_axis`` / ``y_axis`` are (name, lo, hi, n) or (name, [values]).  ``progress(done, total)``
    is called after each row.  ``mapper``: an ordered ``map(fn, rows)`` that solves the rows
    elsewhere (``--scheduler``: :func:`p3p_classify.io.runner.scheduler_map`); the same map."""
    if count not in COUNTS:
        raise InputError(f"count must be one of {', '.join(COUNTS)}, got {count!r}")
    axes = []
    for axis in (x_axis, y_axis):
        name, *spec = axis
        if name not in PARAMETERS:
            raise InputError(f"unknown parameter {name!r}; choose from {', '.join(PARAMETERS)}")
        values = [to_rational(v, name) for v in spec[0]] if len(spec) == 1 else grid(*spec)
        axes.append((name, values))
    (xn, xv), (yn, yv) = axes
    if xn == yn:
        raise InputError("the two axes must vary different parameters")
    fixed = {k: to_rational(v, k) for k, v in base.items()}
    missing = [k for k in PARAMETERS if k not in fixed and k not in (xn, yn)]
    extra = [k for k in fixed if k not in PARAMETERS or k in (xn, yn)]
    if missing or extra:
        raise InputError(f"base must fix exactly the parameters not on an axis: missing {missing}, extra {extra}")
    out = CountMap(xn, xv, yn, yv, count, {k: str(v) for k, v in fixed.items()})
    tasks = ((fixed, xn, xv, yn, y, count) for y in yv)
    for (row, comps, infinite), y in zip((mapper or map)(_row, tasks), yv):     # the rows in order
        out.counts.append(row)
        out.components.append(comps)
        out.infinite.extend((x, y) for x in infinite)
        if progress:
            progress(len(out.counts), len(yv))
    return out
