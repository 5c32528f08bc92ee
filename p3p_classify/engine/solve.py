"""One generic solver that walks the table: classify, solve each applying set, merge, certify.

>>> res = solve(0, "1/2", 0, "1/3", "2/3")
>>> res.components, res.n_complex, [pt.multiplicity for pt in res.points]
([12], 2, [1, 1])
>>> res.solutions[0].digits(10)
('4', '2.549509757')
"""
from __future__ import annotations

import warnings as _warnings
from functools import cmp_to_key

from flint import acb, arb, fmpq, fmpq_mpoly_ctx, fmpq_poly

from p3p_classify.engine.classify import TABLE_BY_NAME, Classification, ConditionValues, classify_point
from p3p_classify.engine.fast_path import MAIN_BRANCH, certified_main_branch
from p3p_classify.engine.multiplicity import intersection_multiplicities, isolated_multiplicities
from p3p_classify.engine.physical import curve_is_physical, is_physical, line_is_physical, realizability, table1_check
from p3p_classify.engine.points import CertifiedPoint, Curve, Point, QuadraticPoint
from p3p_classify.engine.specialise import (conic_integers, equivalent_y_equation, es_mpolys, in_y_at, is_es_resultant,
                                            univariate_at, univariate_multiple_at)
from p3p_classify.errors import InputError, InternalError
from p3p_classify.exact.algebraic import compare_real, eval_q, factor_over_q, primitive, roots_of_irreducible, select_root
from p3p_classify.exact.decimal import ball_to_decimal
from p3p_classify.exact.precision import accuracy_bits, check_precision, next_precision, precision, working_precision
from p3p_classify.exact.bivariate import in_y, inverse_mod
from p3p_classify.exact.rationals import rational_sqrt, to_rationals
from p3p_classify.table.decomposition import FREE, PARAMETERS, TriangularSet
from p3p_classify.table.formulas import v_in_y, v_value
from p3p_classify.table.polynomials import XY as _XY, condition_value, es_polynomials

__all__ = ["Solution", "SolveResult", "solve", "solve_point", "es_polynomials", "CertifiedPoint", "Curve"]

#: a solution of ES (the exact point class)
Solution = Point

#: the names of the two routes (``SolveResult.route``)
FAST_ROUTE, EXACT_ROUTE = "fast path", "exact"


class SolveResult:
    """Everything :func:`solve` finds at one parameter point.

    * ``points``: every distinct isolated complex solution (on the certified fast path the
      non-real ones are computed exactly only when ``points`` is first read); ``real_solutions``;
      ``solutions``: the isolated physical ones (x, y, v > 0), in exact order by x then y;
    * ``infinite`` and ``curves``: the curves of solutions (:class:`Curve`: equation text and
      ``physical``, whether the curve has physical points), empty when there are none;
    * ``realizable``: the realizability record (:func:`p3p_classify.engine.physical.realizability`:
      ``realizable``, ``angle_conditions``, ``has_physical_solution``, ``failed``);
    * ``table1`` (each set's count against its Table 1 bound), ``warnings``, ``route`` (which
      route answered: ``"fast path"`` or ``"exact"``), and the classification's ``components``,
      ``triangular_sets`` and ``vanishing``.
    """

    # defaults read from the class until set on the instance (fewer stores per result)
    verification = None                     # the report of solve(..., verify="msolve")
    _solutions = None
    _real_found = None                      # the real ones among _points, once found
    _sorted = False                         # real_points are in ascending x with distinct x

    def __init__(self, params: tuple, classification: Classification, points=None, infinite: bool = False,
                 real_points=None, n_complex=None, complete=None, route: str = EXACT_ROUTE):
        self.params = params
        self.classification = classification
        self._points = points               # every distinct complex solution, or None (lazy)
        self._real = real_points            # the real ones, when known without the others
        self._n_complex = n_complex
        self._complete = complete           # callable: the non-real solutions, exactly
        self.infinite = infinite
        self.curves: list[Curve] = []       # irreducible common factors of p1, p2
        self.realizable: dict = {}
        self.table1: list = []
        self.warnings: list = []
        self.route = route

    @property
    def points(self) -> list:
        """Every distinct isolated complex solution (exact :class:`Point` objects)."""
        if self._points is None:
            extra = self._complete() if self._complete is not None else []
            self._points = list(self._real) + extra
        return self._points

    @points.setter
    def points(self, value):
        self._points, self._real, self._solutions, self._real_found = list(value), None, None, None

    @property
    def components(self):
        """The components (C1, C2, ...) of the applying sets."""
        return self.classification.components

    @property
    def triangular_sets(self):
        """The names of the applying sets."""
        return self.classification.sets

    @property
    def vanishing(self):
        """The conditions that vanish at these parameters (seed names I0..I8 first)."""
        return self.classification.vanishing

    @property
    def n_complex(self) -> int:
        """The number of distinct isolated complex solutions."""
        if self._points is None and self._n_complex is not None:
            return self._n_complex
        return len(self.points)

    def _real_list(self) -> list:
        """The real isolated solutions: the kept list itself (callers copy it before handing it out)."""
        if self._real is not None:
            return self._real
        found = self._real_found
        if found is None:
            found = self._real_found = [pt for pt in self.points if pt.is_real]
        return found

    @property
    def real_solutions(self):
        """The real isolated solutions."""
        return list(self._real_list())

    @property
    def n_real(self) -> int:
        """The number of distinct real isolated solutions."""
        return len(self._real_list())

    @property
    def solutions(self):
        """Isolated physical solutions: real, x > 0, y > 0, v = x^2 + y^2 - r x y > 0; sorted by x then y."""
        return list(self._solution_list())

    def _solution_list(self) -> list:
        """:attr:`solutions`, the kept list itself (computed once)."""
        if self._solutions is None:
            if self._real is not None and self._sorted:
                # certified fast path: real roots come with disjoint enclosures in ascending x
                self._solutions = [pt for pt in self._real if pt.physical]
            else:
                r = self.params[2]
                real = self._real_list()
                found = [pt for pt in real if is_physical(pt, r)]
                if len(found) > 1:
                    found.sort(key=_sort_key)
                self._solutions = found
        return self._solutions

    @property
    def has_physical_solution(self) -> bool:
        """An isolated physical solution exists, or a curve of solutions has a physical point."""
        if self._solution_list():
            return True
        for c in self.curves:
            if c.physical:
                return True
        return False

    def distances(self, pt: Point, digits: int = 30):
        """(X/c', Y/c', Z/c') as decimal strings with ``digits`` correct significant digits:
        Z/c' = 1/sqrt(v), X = x Z, Y = y Z.  Needs a real solution with v = x^2 + y^2 - r x y > 0
        (decided exactly; InputError, a ValueError, otherwise).  X or Y is exactly 0 where x or y is.
        """
        if not pt.is_real:
            raise InputError("distances of a non-real solution")
        r = self.params[2]
        if pt.sign(v_in_y(r)) <= 0:
            raise InputError("v = x^2 + y^2 - r x y <= 0 at this solution: X, Y, Z are not real")
        need = accuracy_bits(digits)
        zero = [pt.x.sign() == 0, pt.sign([fmpq_poly([0]), fmpq_poly([1])]) == 0, False]
        what = f"{digits} digits of the distances X, Y, Z"
        prec = check_precision(working_precision(digits), what)
        while True:
            xb, yb = pt.balls(prec)
            with precision(prec + 16):
                xr, yr = xb.real, yb.real
                z = 1 / v_value(xr, yr, arb(r)).sqrt()
                vals = (xr * z, yr * z, z)
            if all(zr or (v.is_finite() and v.rel_accuracy_bits() > need) for v, zr in zip(vals, zero)):
                return tuple("0" if zr else ball_to_decimal(v, digits) for v, zr in zip(vals, zero))
            # grow by the worst shortfall (doubling while a ball is not even finite); no cap unless one is set
            have = None if not all(zr or v.is_finite() for v, zr in zip(vals, zero)) else \
                min(v.rel_accuracy_bits() for v, zr in zip(vals, zero) if not zr)
            prec = next_precision(prec, what, have, need + 1)

    def __repr__(self) -> str:
        return (f"SolveResult(params={self.params}, components={self.components}, sets={self.triangular_sets}, "
                f"n_complex={self.n_complex}, n_real={self.n_real}, infinite={self.infinite})")


def _compare_points(u: Point, v: Point) -> int:
    """Exact order of two real solutions: by x, then y (certified comparisons, no midpoints)."""
    return compare_real(u.x, v.x) or compare_real(u.y, v.y)


_sort_key = cmp_to_key(_compare_points)


class _QuadraticFibre:
    """The solutions above the roots of one irreducible phi of a set whose y-polynomial is quadratic:
    c2 y^2 + c1 y + c0 over Q(x) = Q[x]/phi (what does not depend on the root is computed once).
    ``x0``: the root when phi is linear (then the c_i are their values there)."""

    def __init__(self, phi: fmpq_poly, coeffs, x0=None):
        self.phi = phi
        self._double = None
        self._psi_factors = None
        if x0 is not None:          # phi = x - x0 up to a constant: the remainders are the values at x0
            v0, v1, v2 = coeffs[0](x0), coeffs[1](x0), coeffs[2](x0)
            self.c0, self.c1, self.c2 = fmpq_poly([v0]), fmpq_poly([v1]), fmpq_poly([v2])
            disc = v1 * v1 - 4 * v2 * v0
            self.disc = fmpq_poly([disc])
            if disc == 0:
                self._double = fmpq_poly([-v1 / (2 * v2)])
            return
        c0, c1, c2 = (c % phi for c in coeffs)
        self.c0, self.c1, self.c2 = c0, c1, c2
        self.disc = (c1 * c1 - 4 * c2 * c0) % phi
        if self.disc == 0:
            self._double = (-c1 * inverse_mod(2 * c2, phi)) % phi

    def roots(self, x, sets) -> list[Point]:
        phi = self.phi
        if self._double is not None:
            return [Point(x, phi, y_of_x=self._double, sets=sets)]
        if phi.degree() == 1:
            got = self._rational_x(x, sets)
            if got is not None:
                return got
        if self._psi_factors is None:
            # y is a root of psi(y) = Res_x(phi(x), c2 y^2 + c1 y + c0); pick each candidate's root, certified
            self._psi_factors = [f for f, _ in factor_over_q(_resultant_x(phi, (self.c0, self.c1, self.c2)))]
        c1, c2, disc = self.c1, self.c2, self.disc

        def candidate(sign):
            def enclosure(prec):
                with precision(prec):
                    xb = x.ball(prec)
                    d = eval_q(disc, xb)
                    s = d.sqrt() if not d.real < 0 else (-d).sqrt() * acb(0, 1)
                    return (-eval_q(c1, xb) + sign * s) / (2 * eval_q(c2, xb))
            return enclosure

        return [Point(x, phi, quadratic=(c2, c1, self.c0), y=select_root(self._psi_factors, candidate(sign)), sets=sets)
                for sign in (1, -1)]

    def _rational_x(self, x, sets) -> list[Point] | None:
        """x rational (phi linear): psi is c2 y^2 + c1 y + c0 over Q, up to a constant.  Both y rational (the
        discriminant, nonzero here, a rational square): y = h(x) with h constant.  Otherwise psi is irreducible
        over Q and its two roots are told apart exactly: the +sqrt(disc) candidate is the larger real root when
        c2 > 0 (the smaller when c2 < 0: a :class:`~p3p_classify.engine.points.QuadraticPoint`, whose y is isolated
        only when asked for), or the non-real root whose imaginary part has the sign of c2 (read off an isolating
        ball; None where the ball does not show it)."""
        c2, c1, phi = self.c2[0], self.c1[0], self.phi
        disc = self.disc[0]
        root = rational_sqrt(disc)
        if root is not None:            # 2 c2 y + c1 = +-sqrt(disc): the + one first
            return [Point(x, phi, y_of_x=fmpq_poly([(s - c1) / (2 * c2)]), sets=sets) for s in (root, -root)]
        psi = primitive(fmpq_poly([self.c0[0], c1, c2]))
        self._psi_factors = [psi]
        quadratic = (self.c2, self.c1, self.c0)
        if disc > 0:                # real: y is psi's larger root (c2 > 0) or smaller one, isolated when asked for
            return [QuadraticPoint(x, phi, quadratic, psi, upper, sets=sets) for upper in (c2 > 0, not c2 > 0)]
        low, high = roots_of_irreducible(psi)
        up = [z for z in (low, high) if z.current_ball().imag > 0]
        if len(up) != 1:
            return None
        plus = up[0] if c2 > 0 else (low if up[0] is high else high)
        minus = high if plus is low else low
        return [Point(x, phi, quadratic=quadratic, y=y, sets=sets) for y in (plus, minus)]


_XY_RES = fmpq_mpoly_ctx.get(("x", "Y"), "lex")


def _resultant_x(phi: fmpq_poly, coeffs) -> fmpq_poly:
    """Res_x(phi(x), c2 Y^2 + c1 Y + c0) up to a nonzero constant factor (c_i reduced mod phi).

    Only its roots matter (y is a root).  With phi of degree 1 or 2 it is the norm from Q(x) = Q[x]/phi of the
    quadratic, written out: G(x0, Y) for phi = x - x0; g0^2 - s g0 g1 + t g1^2 for phi = x^2 + s x + t and
    G = g1(Y) x + g0(Y).  Otherwise flint's bivariate resultant.
    """
    deg = phi.degree()
    if deg == 1:
        return fmpq_poly([c[0] for c in coeffs])
    if deg == 2:
        lc = phi[2]
        s, t = phi[1] / lc, phi[0] / lc
        g0, g1 = fmpq_poly([c[0] for c in coeffs]), fmpq_poly([c[1] for c in coeffs])
        return g0 * g0 - s * g0 * g1 + t * g1 * g1
    zero = fmpq(0)
    rows = {}
    for j, c in enumerate(coeffs):
        for i, v in enumerate(c.coeffs()):
            if v != zero:
                rows[(i, j)] = v
    g = _XY_RES.from_dict(rows)
    res = _XY_RES.from_dict({(i, 0): v for i, v in enumerate(phi.coeffs()) if v != zero}).resultant(g, "x")
    dense = [zero] * (res.degrees()[1] + 1)
    for (_, j), v in res.to_dict().items():
        dense[j] = v
    return fmpq_poly(dense)


def _solve_set(ts: TriangularSet, params, values=None, found=None) -> tuple[list[Point], bool]:
    """Zero(TS/T) for one set at one point: (isolated points, whether the set is a curve).

    ``values``: the classifier's :class:`ConditionValues` at ``params``, if at hand.  ``found``: a dict that
    receives ``"resultant"``: the factorisation of the set's f when f is Res_y(p1, p2) (for the multiplicities).
    """
    fx, gy = ts.chain
    if fx == FREE:
        return [], True
    f = univariate_multiple_at(fx, params, values)          # (only its roots and factors matter)
    deg = f.degree()
    if deg <= 0:
        return [], deg < 0                  # f = 0 (degree -1): a curve; a nonzero constant: no point
    factors = [(primitive(f), 1)] if deg == 1 else factor_over_q(f)     # a line is irreducible
    if found is not None and is_es_resultant(fx):
        found["resultant"] = factors
    if gy != FREE and equivalent_y_equation(fx, gy) is not None:
        cheaper = _cheaper_y(ts, params, values, factors)
        if cheaper is not None:
            return cheaper, False
    points = []
    curve = False
    g = in_y_at(gy, params) if gy != FREE else None
    for factor, _ in factors:
        if g is None:
            curve = True
            continue
        x0 = fmpq(-factor[0], factor[1]) if factor.degree() == 1 else None      # x rational: its value
        phi = fmpq_poly(factor)
        d = len(g) - 1          # y-degree of the set's polynomial on this stratum (x0: x rational, values)
        init = g[d](x0) if x0 is not None else g[d] % phi
        if init == 0:
            if d == 0:
                curve = True   # g vanishes on the whole vertical line
            continue           # the initial vanishes: these roots belong to other sets
        if d == 0:
            continue
        if d > 2:
            raise InternalError(f"{ts.name}: y-degree {d} is not supported")
        if d == 1:
            if x0 is not None:              # x rational: y = -g0(x) / g1(x), a constant mod phi
                h = fmpq_poly([-g[0](x0) / init])
            else:
                h = (-g[0] * inverse_mod(init, phi)) % phi
            points.extend(Point(x, phi, y_of_x=h, sets=[ts.name]) for x in roots_of_irreducible(factor, x0))
        else:
            quadratic = _QuadraticFibre(phi, g, x0)
            for x in roots_of_irreducible(factor, x0):
                points.extend(quadratic.roots(x, [ts.name]))
    return points, curve


def _cheaper_y(ts: TriangularSet, params, values, factors) -> list[Point] | None:
    """The points of a set whose large y-equation g = g1 y + g0 has a cheaper equivalent h
    (:func:`~p3p_classify.engine.specialise.equivalent_y_equation`): where the named g1 is nonzero
    and h1 is nonzero modulo every factor of f, y = -h0 / h1 is the y of g; otherwise None (use g)."""
    fx, gy = ts.chain
    eq = equivalent_y_equation(fx, gy)
    if eq is None:
        return None
    init, name = eq
    if (values.integer(init) if values is not None else condition_value(init, params)) == 0:
        return None
    h = in_y_at(name, params)
    if len(h) != 2:
        return None
    phis = [fmpq_poly(factor) for factor, _ in factors]
    inits = [h[1] % phi for phi in phis]
    if any(c == 0 for c in inits):
        return None
    points = []
    for (factor, _), phi, c in zip(factors, phis, inits):
        x0 = None
        if phi.degree() == 1:               # x rational: y = -h0(x) / h1(x), a constant (c is h1 mod phi)
            x0 = -phi[0] / phi[1]
            y = fmpq_poly([-h[0](x0) / c[0]])
        else:
            y = (-h[0] * inverse_mod(c, phi)) % phi
        points.extend(Point(x, phi, y_of_x=y, sets=[ts.name]) for x in roots_of_irreducible(factor, x0))
    return points


def _merge(groups: list[list[Point]]) -> list[Point]:
    """The distinct points of the sets' lists (``groups``: one list per set).  One set's points are distinct
    (distinct irreducible factors of its f, so distinct x; distinct y above each x), so a point is only
    compared with the points of earlier sets."""
    out: list[Point] = []
    for pts in groups:
        earlier = len(out)
        for pt in pts:
            for i in range(earlier):
                seen = out[i]
                if seen.same_as(pt):
                    seen.sets.extend(s for s in pt.sets if s not in seen.sets)
                    break
            else:
                out.append(pt)
    return out


#: the sets [f(x), FREE] (each root of f a vertical line of solutions)
_LINE_SETS = frozenset(n for n, ts in TABLE_BY_NAME.items() if ts.chain[1] == FREE and ts.chain[0] != FREE)

#: (numerator, denominator) of -c -> (the Curve x - c, its warning) (whether a vertical line has a physical point
#: depends on c only: x = c > 0, then y > 0 large makes v > 0); immutable, shared
_VERTICAL: dict = {}


def _fixed_root(name: str):
    """(n, d), d > 0, with -c = n / d for a line set whose f = f1 x + f0 is free of the parameters (c = -f0 / f1
    then fixed: read once, exactly); None otherwise (f is specialised at each point)."""
    from p3p_classify.table.text import flint_namespace
    P = flint_namespace()[name]
    if any(P.degrees()[:len(PARAMETERS)]) or P.degrees()[len(PARAMETERS)] != 1:
        return None
    f = univariate_at(name, tuple(fmpq(0) for _ in PARAMETERS))
    m = f[0] / f[1]
    return int(m.p), int(m.q)


#: line set -> (its f's name, -c as (n, d) when f is free of the parameters, else None)
_LINE_ROOTS = {n: (TABLE_BY_NAME[n].chain[0], _fixed_root(TABLE_BY_NAME[n].chain[0])) for n in sorted(_LINE_SETS)}


def _vertical_curve(params: tuple, cls: Classification, values) -> SolveResult | None:
    """The result where an applying set [f(x), FREE] with f linear makes the line x = c a curve of
    solutions and there is no isolated solution; None otherwise (the general route decides).

    Decided exactly, without a gcd or a set walk: x - c divides the conic A x^2 + B x y + C y^2 + D x
    + E y + F exactly when C = 0, E = -c B and F = -c (D + c A), with cofactor A x + B y + (D + c A).
    Then p1 = (x - c) H1, p2 = (x - c) H2 and the isolated solutions are the points of H1 = H2 = 0 off
    the line: none when the lines H1, H2 are parallel and distinct, or cross on x = c.  (Equal lines
    would make p1, p2 proportional: left to the general route, as is an isolated point, whose sets
    the walk names.)  The gcd of p1, p2 is then x - c (monic, as flint's gcd and factorisation give it).

    All in integers: with m = -c = n / d (d > 0) and each conic's coefficients times a positive integer
    (:func:`~p3p_classify.engine.specialise.conic_integers`; every test is homogeneous in each conic's
    coefficients), the tests read d E = n B, d^2 F = n g and so on, g = d D - n A being d times the
    cofactor's constant D - m A.
    """
    for name in cls.sets:
        if name in _LINE_SETS:
            break
    else:
        return None
    fname, m = _LINE_ROOTS[name]
    if m is None:
        f = univariate_multiple_at(fname, params, values)
        if f.degree() != 1:
            return None
        q = fmpq(f[0]) / fmpq(f[1])
        m = (int(q.p), int(q.q))
    n, d = m
    lines = []
    for conic in ("p1", "p2"):
        A, B, C, D, E, F = conic_integers(conic, params)
        g = d * D - n * A
        if C or d * E != n * B or d * d * F != n * g:
            return None
        lines.append((A, B, g))
    (a1, b1, g1), (a2, b2, g2) = lines
    det = a1 * b2 - a2 * b1
    if not det:
        if a1 * g2 == a2 * g1 and b1 * g2 == b2 * g1:
            return None
    elif b1 * g2 - b2 * g1 + n * det:
        return None
    got = _VERTICAL.get(m)
    if got is None:
        if len(_VERTICAL) >= 256:
            _VERTICAL.clear()
        line = _XY.from_dict({(1, 0): 1, (0, 0): fmpq(n, d)} if n else {(1, 0): 1})      # x + n/d = x - c
        curve = Curve(line, line_is_physical(d, 0, n, params[2]))
        got = _VERTICAL[m] = (curve, _curve_warning([curve]))
    curve, message = got
    result = SolveResult(params, cls, [], True)
    result._solutions = []                  # no isolated solution
    result.curves = [curve]
    result.warnings.append(message)
    return result


def _curve_warning(curves) -> str:
    """The warning of a result with curves of solutions."""
    return "infinitely many solutions: p1 and p2 share the curve(s) " + ", ".join(curves)


def _solve_exact(params: tuple, cls: Classification, rows=None) -> SolveResult:
    """The general route: every applying set, exact factorisation, exact multiplicities.  ``rows``: the
    classification's :attr:`~p3p_classify.engine.classify.Classification.triangular_sets`, if at hand."""
    values = cls.values if isinstance(cls.values, ConditionValues) else None
    if not _LINE_SETS.isdisjoint(cls.sets):
        quick = _vertical_curve(params, cls, values)
        if quick is not None:
            return quick
    collected, infinite = [], False
    found: dict = {}
    for ts in rows if rows is not None else cls.triangular_sets:
        pts, curve = _solve_set(ts, params, values, found)
        collected.append(pts)
        infinite |= curve
    points = collected[0] if len(collected) == 1 else _merge(collected)     # (one set's points are distinct)
    result = SolveResult(params, cls, points, infinite)
    if infinite:
        P1, P2 = es_mpolys(params)
        factors = [f for f, _ in P1.gcd(P2).factor()[1]]
        result.curves = [Curve(f, curve_is_physical(f, params[2])) for f in factors]
        if points:
            curve_polys = [in_y(f) for f in factors]
            result.points = [pt for pt in points if not any(pt.vanishes(c) for c in curve_polys)]
        isolated_multiplicities(params, result.points)
        result.warnings.append(_curve_warning(result.curves))
    else:
        intersection_multiplicities(params, result.points, found.get("resultant"), values)
    return result


def _solve_fast(params: tuple, cls: Classification) -> SolveResult | None:
    """The certified fast path (:mod:`p3p_classify.engine.fast_path`), or None where it does not certify."""
    real = certified_main_branch(params, cls.values)
    if real is None:
        return None
    row = TABLE_BY_NAME[MAIN_BRANCH]

    def nonreal():
        exact = [pt for pt in _solve_set(row, params)[0] if not pt.is_real]
        if len(exact) != 4 - len(real):
            raise InternalError(f"fast path and exact route disagree on the real roots at {params}")
        for pt in exact:
            pt.multiplicity = 1
        return exact

    result = SolveResult(params, cls, None, False, real_points=real, n_complex=4, complete=nonreal,
                         route=FAST_ROUTE)
    result._sorted = True
    return result


def solve_point(params: tuple, verify: bool | str = False, fast_path: bool = True) -> SolveResult:
    """:func:`solve` for parameters already read as a tuple of fmpq.

    ``fast_path=False`` always takes the exact route (factorisation over Q), for comparisons;
    ``result.route`` says which route answered.
    """
    cls = classify_point(params)
    sets = cls.sets
    if not sets:
        raise InternalError(f"no triangular set applies at {params}: the table is incomplete")
    rows = cls.triangular_sets
    values = cls.values       # (the classifier's ConditionValues)
    result = _solve_fast(params, cls) if fast_path and len(sets) == 1 and sets[0] == MAIN_BRANCH else None
    if result is None:
        result = _solve_exact(params, cls, rows)
    result.realizable = realizability(params, values, has_physical_solution=result.has_physical_solution)

    def count(ts):
        pts = result._points
        if pts is None:
            if len(sets) == 1:
                return result.n_complex      # every solution belongs to the only set
            pts = result.points
        return sum(1 for pt in pts if ts.name in pt.sets) if pts else 0
    result.table1, messages = table1_check(rows, count, params)
    for msg in messages:
        result.warnings.append(msg)
        _warnings.warn(msg, RuntimeWarning, stacklevel=2)
    if verify == "msolve":      # msolve's report (counts, boxes, time) is kept on the result
        from p3p_classify.verify.msolve import verify_with_msolve
        result.verification = verify_with_msolve(result)
    elif verify:
        from p3p_classify.verify.oracle import check_against_oracle
        check_against_oracle(result)
    return result


def solve(p, q, r, a, b, verify: bool | str = False) -> SolveResult:
    """Classify and solve the P3P system ES exactly at rational parameters.

    Values may be int, Fraction, str ("-3/7", "0.125"), float (read as its exact binary
    value), sympy Rational or flint fmpq.  ``verify=True`` also runs the independent
    route (:mod:`p3p_classify.verify.oracle`) and raises on any disagreement; ``verify="msolve"``
    checks against msolve instead (optional extra ``msolve``) and keeps its report in
    ``result.verification`` (:func:`p3p_classify.verify.msolve.verify_with_msolve`).
    """
    return solve_point(to_rationals((p, q, r, a, b), PARAMETERS), verify=verify)
