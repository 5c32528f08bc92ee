"""Exact classification along a one-parameter family, with borders proven complete.

A family is either five rational functions of t for (p, q, r, a, b), or a camera centre
O(t) (three rational functions) moving relative to fixed rational world points A, B, C.
Both are written as two polynomials P1, P2 in (t, x, y) over Q and a third, V, whose sign
is part of "physical" (x > 0, y > 0, V > 0):

* parameters: P1, P2 are p1, p2 of ES times the denominators, V = x^2 + y^2 - r x y;
* camera: with d_A = |O - A| etc. and x = xi d_A/d_C, y = eta d_B/d_C (a positive
  rescaling, so physical is unchanged), d_C^2 p1 and d_C^2 p2 have rational coefficients:
  the cosines enter only as 2 (B-O).(C-O) / (d_B d_C) * y = 2 (B-O).(C-O) eta / d_C^2, and so on.

**Why the borders are complete.**  With a rational shear u = x + s y chosen so that P1 has a
y^2 coefficient c(t) that is not identically zero, let E(u, t) = Res_y(P1, P2), E_red its
squarefree part over Q(t), and ``A(u, t) y + B(u, t) = a2 P2 - b2 P1`` the first subresultant,
with gcd(E_red, A) = 1 over Q(t).  On an open interval of t that contains no real root of

    c, lc_u(E), disc_u(E_red), Res_u(E_red, A), the denominators,
    the eliminants of {P1, P2, x}, {P1, P2, y}, {P1, P2, V}, and (parameter families) every
    condition of the table that is not identically zero on the family,

(1) E(., t) has constant degree and deg E_red distinct simple roots, which move analytically;
(2) each root carries exactly one solution, y = -B/A, so ES has a constant number of distinct
solutions, moving continuously; (3) a non-real solution cannot become real without meeting its
conjugate, which (1) excludes, so the real count is constant; (4) x, y and V of a real solution
change sign only through 0, which the eliminants exclude, so the physical count is constant;
(5) the zero pattern of the table's conditions, hence the applying components, is constant.
Every interval's count is then computed exactly at one rational sample.  At a critical value
t0 (an algebraic number) the counts are computed exactly over Q(t0) by
:mod:`p3p_classify.research.numberfield`.

The work is split by job: :mod:`.family_systems` writes P1, P2, V and the table's conditions in t,
:mod:`.family_borders` finds the border polynomials and the critical values, :mod:`.family_counts`
counts at the samples and critical values; this module is the entry point (:func:`family`), the
result (:class:`Family`) and its drawing (:func:`plot_family`).

>>> fam = family(params="t,t,t,1,1", lo=0, hi=2)       # a camera on the axis of an equilateral triangle
>>> [(c.t_digits(6), c.n_physical) for c in fam.critical]
[('1', 1)]
>>> [(iv.sample, iv.n_physical) for iv in fam.intervals]
[(1/2, 1), (3/2, 4)]
"""
from __future__ import annotations

from dataclasses import dataclass, field

from flint import fmpq, fmpq_poly

from p3p_classify.errors import InputError
from p3p_classify.exact.algebraic import AlgebraicNumber, compare_real
from p3p_classify.exact.rationals import to_rational
from p3p_classify.research.expressions import RationalFunction, parse_expression, parse_family
from p3p_classify.research.family_borders import border_factors, critical_values, family_borders
from p3p_classify.research.family_counts import (counts_at_critical, counts_at_rational, rational_number,
                                                 sample_between, short_isolating_interval, simplest_between)
from p3p_classify.research.family_systems import (camera_condition_norms, camera_system, condition_polynomials,
                                                  parameter_system)
from p3p_classify.table.decomposition import PARAMETERS

__all__ = ["RationalFunction", "parse_family", "family", "Family", "Critical", "Interval", "simplest_between",
           "short_isolating_interval", "plot_family"]


# ---- the result ------------------------------------------------------------------------------------

@dataclass
class Critical:
    """A critical value: an exact real algebraic number with the counts there.

    ``curve``: a curve of solutions with physical points (then ``n_physical`` is None); ``curves``: every
    curve of solutions (``{"equation", "physical"}``), with ``n_real``/``n_complex`` None when there is one
    (:mod:`p3p_classify.research.curves`)."""
    t: AlgebraicNumber
    reasons: list
    defined: bool = True
    n_physical: int | None = None
    n_real: int | None = None
    n_complex: int | None = None
    curve: bool = False
    components: list | None = None
    multiplicities: list | None = None
    curves: list = field(default_factory=list)

    def t_digits(self, n: int = 20) -> str:
        return self.t.digits(n)

    def to_dict(self, digits: int = 20) -> dict:
        lo, hi = short_isolating_interval(self.t)
        return {"t": self.t.digits(digits), "polynomial": [int(c) for c in self.t.poly.coeffs()],
                "interval": [str(lo), str(hi)], "reasons": self.reasons, "defined": self.defined,
                "n_physical": self.n_physical, "n_real": self.n_real, "n_complex": self.n_complex,
                "curve": self.curve, "curves": self.curves, "components": self.components,
                "multiplicities": self.multiplicities}


@dataclass
class Interval:
    """An open interval between consecutive critical values (None: unbounded) with its constant counts
    (``curve``/``curves`` as for :class:`Critical`)."""
    lo: AlgebraicNumber | None
    hi: AlgebraicNumber | None
    sample: fmpq
    n_physical: int | None
    n_real: int | None
    n_complex: int | None
    curve: bool = False
    components: list | None = None
    curves: list = field(default_factory=list)

    def to_dict(self, digits: int = 20) -> dict:
        return {"lo": None if self.lo is None else self.lo.digits(digits),
                "hi": None if self.hi is None else self.hi.digits(digits), "sample": str(self.sample),
                "n_physical": self.n_physical, "n_real": self.n_real, "n_complex": self.n_complex,
                "curve": self.curve, "curves": self.curves, "components": self.components}


@dataclass
class Family:
    """The result of :func:`family`: critical values and intervals in increasing order."""
    kind: str
    description: str
    border_polynomials: list
    critical: list = field(default_factory=list)
    intervals: list = field(default_factory=list)
    identically_zero: list = field(default_factory=list)
    proven: bool = True
    notes: list = field(default_factory=list)

    def to_dict(self, digits: int = 20) -> dict:
        return {"family": self.description, "kind": self.kind, "proven": self.proven, "notes": self.notes,
                "identically_zero": self.identically_zero,
                "critical": [c.to_dict(digits) for c in self.critical],
                "intervals": [i.to_dict(digits) for i in self.intervals]}

    def count_at(self, t) -> dict:
        """Counts at any t (rational), read from the critical values and intervals (no solving)."""
        t = to_rational(t, "t")
        T = rational_number(t)
        for c in self.critical:
            if compare_real(c.t, T) == 0:
                return {"n_physical": c.n_physical, "n_real": c.n_real, "n_complex": c.n_complex}
        for iv in self.intervals:
            if (iv.lo is None or compare_real(iv.lo, T) < 0) and (iv.hi is None or compare_real(T, iv.hi) < 0):
                return {"n_physical": iv.n_physical, "n_real": iv.n_real, "n_complex": iv.n_complex}
        raise InputError(f"t = {t} is outside the family's range")


# ---- the entry point ------------------------------------------------------------------------------

def _expressions(items, names) -> list:
    """Expressions in t from a list: RationalFunction as is, text parsed, a number read exactly
    (:func:`to_rational`: a float is its binary value, not its shortest decimal)."""
    try:
        items = list(items)
    except TypeError:
        raise InputError(f"give {len(names)} expressions in t ({', '.join(names)}) as text or a list") from None
    if len(items) != len(names):
        raise InputError(f"expected {len(names)} expressions in t ({', '.join(names)}), got {len(items)}")
    out = []
    for f, n in zip(items, names):
        if isinstance(f, RationalFunction):
            out.append(f)
        elif isinstance(f, str):
            out.append(parse_expression(f, f"expression for {n}"))
        else:
            out.append(RationalFunction(fmpq_poly([to_rational(f, n)])))
    return out


def family(params: str | list | None = None, *, points=None, camera: str | list | None = None,
           lo=None, hi=None, progress=None) -> Family:
    """Classify a one-parameter family exactly (see the module docstring).

    ``params``: five rational expressions in t (text "e1,...,e5" or a list) for p, q, r, a, b;
    or ``points`` (A, B, C rational 3-vectors) with ``camera``: three expressions for O(t).
    ``lo``/``hi`` restrict t (rational; None: unbounded).  ``progress(done, total)`` is called
    while the critical values and intervals are solved.
    """
    notes: list = []
    if (params is None) == (camera is None):
        raise InputError("give either params (p, q, r, a, b in t) or points with a camera path")
    if params is not None and points is not None:
        raise InputError("points go with a camera path; a parameter family (params) has no world points")
    lo = None if lo is None else to_rational(lo, "range start")
    hi = None if hi is None else to_rational(hi, "range end")
    if lo is not None and hi is not None and not lo < hi:
        raise InputError(f"the range must have LO < HI, got {lo} >= {hi}")
    identically_zero: list = []
    if params is not None:
        fns = parse_family(params) if isinstance(params, str) else _expressions(params, PARAMETERS)
        if len(fns) != 5:
            raise InputError("a parameter family needs five expressions (p, q, r, a, b)")
        if all(f.is_constant for f in fns):
            raise InputError("the family is constant: no expression depends on t")
        system = parameter_system(fns)
        description = "(p, q, r, a, b) = (" + ", ".join(str(f) for f in fns) + ")"
        conditions = condition_polynomials(fns)
        identically_zero = [n for n, c in conditions.items() if c == 0]
        extra = [(c, f"condition {n} = 0 (the applying components change)") for n, c in conditions.items()
                 if c != 0 and c.degree() > 0]
    else:
        if points is None:
            raise InputError("a camera path needs the world points A, B, C")
        from p3p_classify.research.camera_maps import world_triangle
        pts = world_triangle(points)
        fns = parse_family(camera, 3, ("X", "Y", "Z")) if isinstance(camera, str) else _expressions(
            camera, ("camera X", "camera Y", "camera Z"))
        if all(f.is_constant for f in fns):
            raise InputError("the family is constant: the camera does not move")
        system = camera_system(pts, fns)
        description = "camera O(t) = (" + ", ".join(str(f) for f in fns) + ") over A, B, C = " + \
            "; ".join(",".join(str(v) for v in P) for P in pts)
        extra = [(d, "the camera meets a world point") for d in system.distances]
        from p3p_classify.table.polynomials import full_polynomial
        for name, norm in camera_condition_norms(system).items():
            if norm == 0 and all(not any(e[:3]) for e in full_polynomial(name).to_dict()):
                identically_zero.append(name)          # a condition on a, b alone: constant along the path
            elif norm == 0:
                notes.append(f"condition {name} (or one of its sign conjugates) vanishes for every t: "
                             "its zeros are not among the borders")
            elif norm.degree() > 0:
                extra.append((norm, f"condition {name} = 0 (the applying components change)"))
        if system.coplanar != 0:
            extra.append((system.coplanar, "the rays become coplanar (camera in the plane of A, B, C)"))
        else:
            identically_zero.append("G")
            notes.append("the camera stays in the plane of A, B, C: the rays are coplanar for every t")
    borders, proven = family_borders(system, notes)
    factors = border_factors(borders + extra)
    lo_n = None if lo is None else rational_number(lo)
    hi_n = None if hi is None else rational_number(hi)
    roots = critical_values(factors, lo_n, hi_n)
    fam = Family(system.kind, description, [[int(c) for c in f.coeffs()] for f, _ in factors.values()],
                 identically_zero=identically_zero, proven=proven, notes=notes)
    total = 2 * len(roots) + 1
    done = 0
    for z, reasons in roots:
        c = counts_at_critical(system, z)
        fam.critical.append(Critical(z, list(reasons), c["defined"], c.get("n_physical"), c.get("n_real"),
                                     c.get("n_complex"), bool(c.get("curve")), c.get("components"),
                                     c.get("multiplicities"), c.get("curves") or []))
        done += 1
        if progress:
            progress(done, total)
    bounds = [None if lo is None else lo_n] + [z for z, _ in roots] + [None if hi is None else hi_n]
    for left, right in zip(bounds, bounds[1:]):
        sample = sample_between(left, right)
        counts = counts_at_rational(system, sample)
        fam.intervals.append(Interval(left, right, sample, counts["n_physical"], counts["n_real"],
                                      counts["n_complex"], counts["curve"], counts.get("components"),
                                      counts.get("curves") or []))
        done += 1
        if progress:
            progress(done, total)
    return fam


def plot_family(fam: Family, ax=None):
    """Draw n_physical and n_real against t (matplotlib, the ``plot`` extra); returns the axes.

    Each open interval is a flat segment, each critical value a dot at its own count.
    """
    try:                                    # the backend is the caller's: inline in a notebook, Agg in the CLI
        import matplotlib.pyplot as plt
    except ImportError:
        raise ImportError("plotting needs matplotlib: pip install 'p3p_classify[plot]'") from None
    if ax is None:
        _, ax = plt.subplots(figsize=(8, 3.5))
    xs = [float(c.t) for c in fam.critical]
    span = (max(xs) - min(xs)) if len(xs) > 1 else 2.0
    left = xs[0] - 0.15 * span if xs else -1.0
    right = xs[-1] + 0.15 * span if xs else 1.0
    # n_real drawn wide and pale under n_physical, so that where the two counts are equal both show
    for key, colour, lw, ms in (("n_real", "tab:blue", 5, 7), ("n_physical", "tab:red", 2, 4)):
        for iv in fam.intervals:
            lo = float(iv.lo) if iv.lo is not None else left
            hi = float(iv.hi) if iv.hi is not None else right
            v = getattr(iv, key)
            if v is not None:
                ax.plot([lo, hi], [v, v], color=colour, lw=lw, alpha=0.45 if key == "n_real" else 1,
                        label=key if iv is fam.intervals[0] else None, solid_capstyle="butt")
        for c in fam.critical:
            v = getattr(c, key)
            if v is not None:
                ax.plot([float(c.t)], [v], "o", color=colour, ms=ms, alpha=0.45 if key == "n_real" else 1)
    from matplotlib.ticker import MaxNLocator
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))       # counts are integers
    for x in xs:
        ax.axvline(x, color="grey", lw=0.5, ls=":")
    ax.set_xlabel("t")
    ax.set_ylabel("solutions")
    ax.set_title(fam.description, fontsize=8)
    ax.legend(loc="best", fontsize=8)
    return ax
