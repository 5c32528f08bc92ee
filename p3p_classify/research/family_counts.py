"""Exact counts along a family: at a rational t (the engine for parameter families, the number-field
route for cameras) and at an algebraic critical value over Q(t0); the simple rationals chosen between
consecutive critical values (see :mod:`p3p_classify.research.families`).
"""
from __future__ import annotations

from flint import acb, fmpq, fmpq_poly, fmpz_poly

from p3p_classify.exact.algebraic import AlgebraicNumber, roots_of
from p3p_classify.exact.precision import BASE_PREC, next_precision
from p3p_classify.research.family_systems import FamilySystem, camera_components, components_at
from p3p_classify.research.curves import engine_counts, solution_counts
from p3p_classify.research.numberfield import NumberField

__all__ = ["simplest_between", "short_isolating_interval", "rational_number", "sample_between", "counts_at_rational",
           "counts_at_critical"]


def simplest_between(lo: fmpq, hi: fmpq) -> fmpq:
    """A rational of small denominator strictly between lo < hi (Stern-Brocot descent)."""
    from math import floor
    lo, hi = fmpq(lo), fmpq(hi)
    if not lo < hi:
        raise ValueError("need lo < hi")
    if lo < 0 < hi:
        return fmpq(0)
    if hi <= 0:
        return -simplest_between(-hi, -lo)
    n = floor(lo)
    if n + 1 < hi:
        return fmpq(n + 1)
    if lo == n:
        return fmpq(n) + fmpq(1, floor(1 / (hi - n)) + 1)
    return fmpq(n) + 1 / simplest_between(1 / (hi - n), 1 / (lo - n))


def _gap_rational(left: AlgebraicNumber, right: AlgebraicNumber) -> fmpq:
    prec = BASE_PREC
    while True:
        a, b = left.real_ball(prec), right.real_ball(prec)
        if a < b:
            from p3p_classify.exact.algebraic import arb_interval
            return simplest_between(arb_interval(a)[1], arb_interval(b)[0])
        prec = next_precision(prec, "separating two consecutive critical values")


def short_isolating_interval(z: AlgebraicNumber) -> tuple:
    """Rational (lo, hi) around the real algebraic z with small denominators that holds no other root
    of z's minimal polynomial (checked against every other root's ball); a point for a rational z."""
    if z.rational is not None:
        return z.rational, z.rational
    from p3p_classify.exact.algebraic import arb_interval
    others = [w for w in roots_of(z.poly) if not w.equals(z)]
    prec = 32
    while True:
        lo, hi = arb_interval(z.real_ball(max(prec, BASE_PREC)))
        width = max(hi - lo, fmpq(1, 2 ** prec))
        slo, shi = simplest_between(lo - width * 4, lo), simplest_between(hi, hi + width * 4)
        if all(_outside(w, slo, shi, max(prec, BASE_PREC)) for w in others):
            return slo, shi
        prec = next_precision(prec, "a short isolating interval of a critical value")


def _outside(w: AlgebraicNumber, lo: fmpq, hi: fmpq, prec: int) -> bool:
    """True when w's ball proves w is not a real number in [lo, hi]."""
    b = w.ball(prec)
    return not b.imag.contains(0) or b.real < lo or b.real > hi


def rational_number(v: fmpq) -> AlgebraicNumber:
    """The rational v as an exact AlgebraicNumber (root of q x - p)."""
    v = fmpq(v)
    return AlgebraicNumber(fmpz_poly([-int(v.p), int(v.q)]), acb(v), BASE_PREC)


def sample_between(left, right) -> fmpq:
    """A simple rational strictly inside the interval (left, right) (None: unbounded)."""
    from math import ceil, floor

    from p3p_classify.exact.algebraic import arb_interval
    if left is None and right is None:
        return fmpq(0)
    if left is None:
        return fmpq(floor(arb_interval(right.real_ball())[0]) - 1)
    if right is None:
        return fmpq(ceil(arb_interval(left.real_ball())[1]) + 1)
    return _gap_rational(left, right)


def _names(system: FamilySystem) -> tuple:
    """The unknowns' names in a curve's equation: the camera system's are the rescaled xi, eta."""
    return ("xi", "eta") if system.kind == "camera" else ("x", "y")


def counts_at_rational(system: FamilySystem, t: fmpq) -> dict:
    """Exact counts at a rational t (the engine for parameter families; the number-field route for cameras),
    with the curve rule of :mod:`p3p_classify.research.curves` (``curve``: a curve with physical points)."""
    if any(d(t) == 0 for d in system.denominators):
        return {"n_physical": None, "n_real": None, "n_complex": None, "curve": False, "defined": False}
    if system.kind == "parameters":
        from p3p_classify.engine.solve import solve_point
        point = tuple(f(t) for f in system.params)
        res = solve_point(point)
        return dict(engine_counts(res), components=list(res.components))
    if any(d(t) == 0 for d in system.distances):
        return {"n_physical": None, "n_real": None, "n_complex": None, "curve": False, "defined": False}
    counts = solution_counts(NumberField.rational(t), system.P1, system.P2, system.V, _names(system))
    counts["components"] = camera_components(system, t)
    return counts


def counts_at_critical(system: FamilySystem, z: AlgebraicNumber) -> dict:
    """Exact counts at a critical value z (rational: as :func:`counts_at_rational`; else over Q(z)).

    ``"defined"`` is False at a pole of the parametrisation or where the camera meets a world point.
    """
    if z.rational is not None:
        counts = counts_at_rational(system, z.rational)
        counts.setdefault("defined", True)
        return counts
    m = fmpq_poly(z.poly)
    if any(d % m == 0 for d in system.denominators) or (
            system.kind == "camera" and any(d % m == 0 for d in system.distances)):
        return {"defined": False}
    counts = solution_counts(NumberField(m, z), system.P1, system.P2, system.V, _names(system))
    if system.kind == "parameters":
        counts["components"] = components_at(system.params, m)
    counts["defined"] = True
    return counts
