"""The lower-dimensional cells of a parameter slice's cylindrical decomposition (the open cells are
:func:`p3p_classify.research.slices.partition`'s): the arcs of the border curves over the open X-intervals,
and over each critical X value the 0-dimensional cells and the vertical segments between them.

Everything is exact: algebraic sample points (minimal polynomial and isolating interval), counts by
:func:`p3p_classify.research.numberfield.count_solutions` over Q(Y) or Q(alpha), roots over Q(alpha)
isolated by certified ball arithmetic with exact tests at the range ends.  See docs/research.md section 5
for what is proven on each kind of cell.
"""
from __future__ import annotations

from flint import fmpq, fmpq_poly

from p3p_classify.errors import InputError
from p3p_classify.exact.precision import next_precision
from p3p_classify.research.slices import Slice, _critical_x, _ranges, _sections

__all__ = ["lower_cells"]

def _algebraic(z) -> dict:
    """An exact real algebraic number as JSON: minimal polynomial (low degree first), isolating interval."""
    from p3p_classify.exact.algebraic import arb_interval
    lo, hi = arb_interval(z.real_ball())
    return {"digits": z.digits(12), "polynomial": [int(c) for c in z.poly.coeffs()],
            "interval": [str(lo), str(hi)]}


def lower_cells(sl: Slice, x_range, y_range, fibres: bool = True) -> dict:
    """The 1- and 0-dimensional cells of the cylindrical decomposition whose open 2-D cells
    :func:`partition` lists, for a parameter slice.

    * ``arcs``: over each open X-interval between consecutive critical X values, the arcs of the border
      curves (the sections), each with an algebraic sample point -- the interval's rational X sample and
      Y a real root of the curve there (minimal polynomial and isolating interval) -- the curves through
      it and the exact counts at that point (``count_solutions`` over Q(Y)).
    * ``critical_x``: the critical X values, exact algebraic numbers.
    * ``fibres`` (``fibres=True``): over each critical X value alpha, the 0-dimensional cells -- the real
      roots in the Y-range of the border curves over alpha, isolated over K = Q(alpha) (crossings,
      singular points, vertical tangents, points of vertical border lines), each with the curves
      through it, decided exactly -- and the vertical segments between them, each with a rational Y
      sample and its exact counts over K.  The 0-dimensional cells carry no counts (that would need the
      field Q(alpha, Y)).

    Every count is exact at its sample point.  That it holds on the whole cell is proven for the open
    2-D cells (the module docstring); for an arc or a segment it is the cell's count when the border set
    is stratified finely enough (see docs/research.md), which is not proven here.
    """
    from p3p_classify.research.family_counts import rational_number, sample_between
    from p3p_classify.research.numberfield import NumberField, count_solutions
    if sl.kind != "parameters":
        raise InputError("border arcs are computed for parameter slices only")
    x0, x1, y0, y1 = _ranges(x_range, y_range)
    in_y, distinct = _critical_x(sl, x0, x1)
    bounds = [rational_number(x0)] + distinct + [rational_number(x1)]
    arcs = []
    for left, right in zip(bounds, bounds[1:]):
        xs = sample_between(left, right)
        for z, through in _sections(in_y, xs, y0, y1):
            P1, P2, V = (_fixed(P, 0, xs) for P in (sl.P1, sl.P2, sl.V))
            counts = dict(count_solutions(NumberField(fmpq_poly(z.poly), z), P1, P2, V))
            counts.pop("physical_multiplicities", None)
            arcs.append({"x": [left.digits(12), right.digits(12)], "x_sample": str(xs), "y_sample": _algebraic(z),
                         "curves": [str(in_y[i]) for i in through], **counts})
    fibres = [_fibre(sl, in_y, z, y0, y1) for z in distinct] if fibres else None
    return {"critical_x": [_algebraic(z) for z in distinct], "arcs": arcs, "fibres": fibres}


def _fibre(sl: Slice, in_y, alpha, y0: fmpq, y1: fmpq) -> dict:
    """The cells over one critical X value alpha: the 0-dimensional points (the real roots in (y0, y1) of
    the border curves over alpha, found over K = Q(alpha): squarefree product, certified isolation) with
    the curves through each, and the vertical segments between them, each with a rational Y sample and
    its exact counts over K."""
    from p3p_classify.research import numberfield as nf
    K = nf.NumberField(fmpq_poly(alpha.poly), alpha)
    over = [(i, nf._in_u(K, f, 1)) for i, f in enumerate(in_y)]   # f in (X, Y), X the field's generator
    over = [(i, g) for i, g in over if len(g) > 1]
    F = [fmpq_poly([1])]          # the squarefree lcm of the curves over alpha (gcds of small degree only)
    for _, g in over:
        h = _squarefree(K, g)
        c = nf._gcd(K, F, h) if len(F) > 1 else [fmpq_poly([1])]
        F = nf._trim(nf._mul(K, F, nf._divmod(K, h, c)[0] if len(c) > 1 else h))
    roots = _real_roots_in(K, F, y0, y1) if len(F) > 1 else []
    points = []
    for lo, hi in roots:
        through = [str(in_y[i]) for i, g in over if _vanishes_in(K, g, lo, hi)]
        points.append({"y": {"interval": [str(lo), str(hi)], "digits": _digits(lo, hi)}, "curves": through})
    ends = [(y0, y0)] + roots + [(y1, y1)]
    segments = []
    for (_, below), (above, _) in zip(ends, ends[1:]):
        ys = (below + above) / 2
        P1, P2, V = (_fixed(P, 1, ys) for P in (sl.P1, sl.P2, sl.V))
        counts = dict(nf.count_solutions(K, P1, P2, V))
        counts.pop("physical_multiplicities", None)
        segments.append({"y": [str(below), str(above)], "y_sample": str(ys), **counts})
    return {"x": _algebraic(alpha), "points": points, "segments": segments}


def _digits(lo: fmpq, hi: fmpq) -> str:
    from flint import arb
    return (arb(lo) + (arb(hi) - arb(lo)) / 2).str(12, radius=False)


def _squarefree(K, F) -> list:
    from p3p_classify.research import numberfield as nf
    out = [fmpq_poly([1])]
    for h, _ in nf._yun(K, F):
        out = nf._trim(nf._mul(K, out, h))
    return out


def _real_roots_in(K, F, y0: fmpq, y1: fmpq) -> list:
    """The real roots of the squarefree F in K[Y] strictly inside (y0, y1), as disjoint rational
    intervals [lo, hi] in increasing order (certified: arb isolation, refined until each real root's
    interval excludes y0 and y1 or an exact evaluation shows the root is y0 or y1)."""
    from p3p_classify.exact.algebraic import arb_interval
    from p3p_classify.research import numberfield as nf
    at_end = [e for e in (y0, y1) if K.sign(_eval_rational(K, F, e)) == 0]
    roots, prec = nf._isolate(K, F)
    while True:
        decided, out = True, []
        for i in range(len(roots)):
            real = nf._is_real(i, roots, prec)
            if real is None:
                decided = False
                break
            if not real:
                continue
            lo, hi = arb_interval(roots[i].real)
            if any(lo <= e <= hi for e in at_end):
                continue            # the root is an end of the range, not inside it (F is squarefree)
            if (lo <= y0 <= hi) or (lo <= y1 <= hi):
                decided = False
                break
            if y0 < lo and hi < y1:
                out.append((lo, hi))
        if decided:
            return sorted(out)
        roots, prec = nf._isolate(K, F, next_precision(prec, "isolating the border roots over a critical value"),
                                  tol=True)


def _eval_rational(K, F, y: fmpq) -> fmpq_poly:
    total = fmpq_poly([0])
    for c in reversed(F):
        total = K.reduce(total * y + c)
    return total


def _vanishes_in(K, g, lo: fmpq, hi: fmpq) -> bool:
    """Exactly: does g vanish at the root of the squarefree border product F isolated in [lo, hi]?

    g's roots are roots of F, and F's isolating box over [lo, hi] holds only that one root of F; so g
    vanishes there iff some root of g's squarefree part is certified real with its interval inside
    [lo, hi].  Each real root's interval is refined until it lies inside [lo, hi] or misses it."""
    from p3p_classify.exact.algebraic import arb_interval
    from p3p_classify.research import numberfield as nf
    h = nf._trim(_squarefree(K, g))
    if len(h) <= 1:
        return False
    hr, prec = nf._isolate(K, h)
    while True:
        undecided = False
        for i in range(len(hr)):
            if not hr[i].imag.contains(0):
                continue
            a, b = arb_interval(hr[i].real)
            if b < lo or hi < a:
                continue
            real = nf._is_real(i, hr, prec)
            if real and lo <= a and b <= hi:
                return True
            undecided = True
        if not undecided:
            return False
        hr, prec = nf._isolate(K, h, next_precision(prec, "deciding which border curves meet at a point"), tol=True)


def _fixed(P, axis: int, value: fmpq):
    """P in (X, Y, x, y) with the axis ``axis`` (0: X, 1: Y) set to ``value``, as a polynomial in
    (t, x, y) of the number-field module, t the other axis."""
    from p3p_classify.research.numberfield import TXY
    out: dict = {}
    for exps, c in P.to_dict().items():
        key = (exps[1 - axis],) + exps[2:]
        out[key] = out.get(key, fmpq(0)) + c * value ** exps[axis]
    return TXY.from_dict({e: c for e, c in out.items() if c != 0})
