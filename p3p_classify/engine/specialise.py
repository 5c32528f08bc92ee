"""Table polynomials at one parameter point, in the ``in_y`` form (coefficients in Q[x] of y^0, y^1, ...).

The engine's hot path specialises a few table polynomials per point.  Each larger one is compiled
once into straight-line integer code (Horner's scheme in the parameters): with a common denominator ``den``
of p, q, r, a, b and P = den p, ..., the coefficients of y^j, brought to one degree D_j in the
parameters, are ``den^D_j`` times integers, and the row is ``fmpq_poly(integers, den^D_j)`` --
exact, and several times faster than evaluating each coefficient's fmpq_mpoly (Y1 has 279
terms).  At large heights the same code runs on flint integers, as the classifier's does
(:class:`p3p_classify.table.polynomials.IntegerEvaluator`).  Small ones (:data:`FMPQ_UP_TO`) go
through their compiled fmpq coefficient function.

>>> from p3p_classify.table.polynomials import point
>>> in_y_at("p2", point(0, 1, 0, 0, 0))          # b = 0: p2 = x^2 - q x + 1, free of y
[x^2 + (-1)*x + 1]
>>> in_y_at("p1", point(1, 2, 3, "1/2", 5))
[(-1/2)*x^2 + 1, 3/2*x + (-1), 1/2]
"""
from __future__ import annotations

import re
from math import lcm as _lcm
from operator import itemgetter

from flint import fmpq_poly, fmpz_poly

from p3p_classify.exact.memo import last_point_memo, on_clear
from p3p_classify.table.polynomials import FLINT_FROM_BITS, XY, coefficient_function, compiled

__all__ = ["in_y_at", "univariate_at", "univariate_multiple_at", "named_coefficients", "conic_at", "is_es_resultant",
           "es_in_y", "es_mpolys", "as_mpoly", "equivalent_y_equation", "integer_rows", "parameter_integers",
           "coefficients_at", "conic_integers"]

#: polynomials with more terms than this are "large" (see :func:`equivalent_y_equation`)
COMPILED_UP_TO = 50

_VARS = ("P", "Q", "R", "A", "B", "d")


def _horner(terms: dict) -> str:
    """Python code for sum c * V0^e0 ... V5^e5 over ``terms`` {exponents: int c}, by Horner's scheme in the
    order of variables (chosen per sub-sum) that needs the fewest products and sums; a power V^k (k >= 2) is
    written as the name ``Vk`` (computed once by :func:`_power_lines`), factors 1 and -1 are left out."""
    return _cheapest(frozenset(terms.items()), tuple(range(len(_VARS))), {})[1]


def _cheapest(items: frozenset, remaining: tuple, memo: dict) -> tuple[int, str]:
    """(operations, code) of the cheapest Horner scheme of the sum ``items`` in the variables ``remaining``."""
    key = (items, remaining)
    got = memo.get(key)
    if got is not None:
        return got
    live = [k for k in remaining if any(e[k] for e, _ in items)]
    if not live:
        got = memo[key] = (0, str(sum(c for _, c in items)))
        return got
    best = None
    for var in live:
        groups: dict = {}
        for e, c in items:
            groups.setdefault(e[var], []).append((e, c))
        ks = sorted(groups, reverse=True)
        rest = tuple(k for k in remaining if k != var)
        v = _VARS[var]
        cost, acc = _cheapest(frozenset(groups[ks[0]]), rest, memo)
        for prev, k in zip(ks, ks[1:]):
            c, code = _cheapest(frozenset(groups[k]), rest, memo)
            acc, extra = _times(acc, v, prev - k)
            acc = f"{acc} + {code}"
            cost += c + extra + 1
        acc, extra = _times(acc, v, ks[-1])
        cost += extra
        if best is None or cost < best[0]:
            best = (cost, acc)
    memo[key] = best
    return best


def _times(code: str, v: str, k: int) -> tuple[str, int]:
    """(code for ``code`` * v^k, the products it adds): none for k = 0 or a factor 1 or -1."""
    if k == 0:
        return code, 0
    pw = v if k == 1 else f"{v}{k}"
    if code == "1":
        return pw, 0
    if code == "-1":
        return f"-{pw}", 0
    return f"({code})*{pw}", 1


_POWER = re.compile(r"\b([PQRABd])(\d+)\b")


def _power_lines(code: str) -> list[str]:
    """The statements computing the powers V2 .. Vk that :func:`_horner` named in ``code`` (one product each)."""
    powers: dict = {}
    for v, k in _POWER.findall(code):
        powers[v] = max(powers.get(v, 0), int(k))
    lines = []
    for v, top in powers.items():
        lines.extend(f"{v}{k} = {v if k == 2 else f'{v}{k - 1}'}*{v}" for k in range(2, top + 1))
    return lines


def integer_rows(name: str, zero: tuple = ()):
    """``(f, degrees)``: ``f(P, Q, R, A, B, d)`` is, for each y^j, the integers ``d^degrees[j]`` times the
    coefficients (x^0 first) of the named polynomial at p = P/d, ..., b = B/d.  ``zero``: positions of the
    parameters known to be 0 (their monomials are left out: a stratum's own, shorter code)."""
    P = compiled(name)
    rows: dict = {}
    for i, j, c in P.terms:
        terms = {tuple(e): int(v) for e, v in c.to_dict().items() if not any(e[k] for k in zero)}
        if terms:
            rows.setdefault(j, {})[i] = terms
    codes, degrees = [], []
    for j in range(P.degree_y + 1):
        row = rows.get(j, {})
        D = max((sum(e) for c in row.values() for e in c), default=0)
        width = max(row, default=-1) + 1
        entries = []
        for i in range(width):
            c = row.get(i)
            entries.append(_horner({e + (D - sum(e),): v for e, v in c.items()}) if c else "0")
        codes.append("(" + "".join(e + ", " for e in entries) + ")")
        degrees.append(D)
    return _compiled(f"integer rows of {name}", "".join(c + ", " for c in codes)), tuple(degrees)


def _compiled(label: str, value: str):
    """``f(P, Q, R, A, B, d)`` returning the tuple ``(value)`` (the code of :func:`_horner`'s sums, items
    followed by commas), with the powers it names computed first (:func:`_power_lines`)."""
    body = "".join(f"    {line}\n" for line in _power_lines(value))
    source = f"def f({', '.join(_VARS)}):\n{body}    return ({value})\n"
    namespace: dict = {"__builtins__": {}}
    exec(compile(source, f"<{label}>", "exec"), namespace)  # noqa: S102 - our own code
    return namespace["f"]


_LAST_POINT: list = last_point_memo((None, None))        # [(params, (den, integers, zeros))]: the last point's, reused (one
                                          # reference, read and replaced at once: safe across threads)


def parameter_integers(params):
    """``(den, (P, Q, R, A, B), zero)``: a common denominator den > 0 of the parameters, the integers den p, ..,
    den b (flint integers from :data:`~p3p_classify.table.polynomials.FLINT_FROM_BITS` bits of denominators
    on, as the classifier's evaluator), and the positions of the zero ones (the last point's, reused)."""
    last = _LAST_POINT[0]
    if last[0] is params:
        return last[1]
    v0, v1, v2, v3, v4 = params
    d0, d1, d2, d3, d4 = int(v0.q), int(v1.q), int(v2.q), int(v3.q), int(v4.q)     # (Python ints: cheaper)
    if d0.bit_length() + d1.bit_length() + d2.bit_length() + d3.bit_length() + d4.bit_length() \
            >= FLINT_FROM_BITS:
        d0, d1, d2, d3, d4 = v0.q, v1.q, v2.q, v3.q, v4.q
        den = d0.lcm(d1).lcm(d2).lcm(d3).lcm(d4)
        ints = (v0.p * (den // d0), v1.p * (den // d1), v2.p * (den // d2), v3.p * (den // d3), v4.p * (den // d4))
    else:
        den = _lcm(d0, d1, d2, d3, d4)
        ints = (int(v0.p) * (den // d0), int(v1.p) * (den // d1), int(v2.p) * (den // d2), int(v3.p) * (den // d3),
                int(v4.p) * (den // d4))
    got = (den, ints, _ZERO_POSITIONS[bytes(map(bool, ints))] if 0 in ints else ())
    _LAST_POINT[0] = (params, got)
    return got


#: bytes(is each parameter nonzero) -> the positions of the zero ones
_ZERO_POSITIONS = {bytes(bits): tuple(k for k, v in enumerate(bits) if not v)
                   for bits in ((m >> 4 & 1, m >> 3 & 1, m >> 2 & 1, m >> 1 & 1, m & 1) for m in range(32))}


#: up to this many terms a polynomial is specialised by its compiled fmpq coefficient function
#: (:func:`p3p_classify.table.polynomials.coefficient_function`: no integer conversion, cheaper for
#: p1, p2, L, Q and the TS*x / TS*y lines); measured
FMPQ_UP_TO = 16


def _specialiser(name: str):
    P = compiled(name)
    if sum(len(c.to_dict()) for _, _, c in P.terms) <= FMPQ_UP_TO:
        f, widths = coefficient_function(name)
        cuts, start = [], 0
        for w in widths:
            cuts.append((start, start + w))
            start += w

        def at(params, exact=True):
            vals = coefficients_at(name, params)
            return [fmpq_poly(list(vals[i:j])) for i, j in cuts]
        return at
    compiled_for: dict = {}          # the parameters that are 0 -> integer_rows for them (at most 32)

    def at(params, exact=True):
        den, ints, zero = parameter_integers(params)
        got = compiled_for.get(zero)
        if got is None:
            got = compiled_for[zero] = integer_rows(name, zero)
        f, degrees = got
        if not exact:                   # each row times den^k > 0: the integers themselves
            return [fmpz_poly(list(r)) for r in f(*ints, den)]
        return [fmpq_poly(list(r), den ** k) if r else fmpq_poly([0]) for r, k in zip(f(*ints, den), degrees)]
    return at


_SPECIALISERS: dict = {}
_NAMED: dict = {}


def named_coefficients(name: str):
    """For a table polynomial whose every coefficient (of x^i y^j) is a named condition of the table (R: a0..a4),
    ``[(j, [condition of x^0 y^j, x^1 y^j, ...])...]`` (checked once, exactly); else None.  The classifier has
    already computed those values exactly (:class:`~p3p_classify.engine.classify.ConditionValues`)."""
    if name not in _NAMED:
        from p3p_classify.table.decomposition import CONDITIONS
        from p3p_classify.table.text import FLINT_RING, flint_namespace
        ns = flint_namespace()
        groups: dict = {}
        for e, c in ns[name].to_dict().items():
            groups.setdefault(e[5:], {})[e[:5] + (0, 0)] = c
        named = {}
        for ij, d in groups.items():
            c = FLINT_RING.from_dict(d)
            named[ij] = next((n for n in CONDITIONS if ns[n] == c), None)
        if None in named.values():
            _NAMED[name] = None
        else:
            top = max(j for _, j in named)
            _NAMED[name] = [(j, [named.get((i, j)) for i in range(1 + max((i for i, jj in named if jj == j), default=-1))])
                            for j in range(top + 1)]
    return _NAMED[name]


def in_y_at(name: str, params, values=None) -> list[fmpq_poly]:
    """The named table polynomial at ``params`` (a tuple of fmpq) as coefficients in Q[x] of y^0 .. y^d,
    d its y-degree there (no trailing zero rows: the zero polynomial is ``[0]``).  ``values``: the classifier's
    exact condition values at ``params``, if at hand (a polynomial of named coefficients is read from them)."""
    return _rows_at(name, params, values, True)


def _rows_at(name: str, params, values, exact: bool) -> list:
    """:func:`in_y_at`; with ``exact`` False each row may come as a positive integer multiple (fmpz_poly: the
    large polynomials' integer rows without their denominators den^k)."""
    named = named_coefficients(name) if values is not None else None
    if named is not None and not exact:
        rows = _named_multiple(name, named, values)
    elif named is not None:
        zero = fmpq_poly([0])
        rows = [values.polynomial(tuple(row)) if row else zero for _, row in named]
    else:
        at = _SPECIALISERS.get(name)
        if at is None:
            at = _SPECIALISERS[name] = _specialiser(name)
        rows = at(params, exact)
    while len(rows) > 1 and rows[-1] == 0:
        rows.pop()
    return rows


_NAMED_PLANS: dict = {}


def _named_multiple(name: str, named, values) -> list[fmpz_poly]:
    """The rows of a polynomial of named coefficients, each times den^D (D: the largest degree of its names in
    :meth:`~p3p_classify.engine.classify.ConditionValues.integer`), as integer polynomials."""
    plan = _NAMED_PLANS.get(name)
    if plan is None:
        plan = []
        for _, row in named:
            names = tuple(n for n in row if n is not None)
            top = max((values.degree(n) for n in names), default=0)
            plan.append((names, tuple(None if n is None else top - values.degree(n) for n in row)))
        _NAMED_PLANS[name] = plan
    den = values.den
    rows = []
    for names, shifts in plan:
        ints = iter(values.pick(names) if len(names) > 1 else [values.integer(n) for n in names])
        rows.append(fmpz_poly([0 if k is None else next(ints) * den ** k if k else next(ints) for k in shifts]))
    return rows


def univariate_at(name: str, params, values=None) -> fmpq_poly:
    """The named table polynomial at ``params`` as a polynomial in x; ValueError if y still occurs
    (``values`` as in :func:`in_y_at`)."""
    return _univariate(name, _rows_at(name, params, values, True))


def univariate_multiple_at(name: str, params, values=None):
    """:func:`univariate_at` up to a positive constant factor (fmpz_poly or fmpq_poly): the same degree, roots
    and irreducible factors, cheaper for a large polynomial (its integer row, without the denominator)."""
    return _univariate(name, _rows_at(name, params, values, False))


def _univariate(name: str, rows: list):
    if len(rows) > 1:
        raise ValueError(f"{name} depends on y at this point")
    return rows[0]


def es_in_y(params) -> tuple[list[fmpq_poly], list[fmpq_poly]]:
    """ES = (p1, p2) at ``params`` in the ``in_y`` form (:func:`p3p_classify.table.polynomials.es_polynomials`
    gives the same as fmpq_mpoly)."""
    return in_y_at("p1", params), in_y_at("p2", params)


# ---- a cheaper y-equation of the table for a set [f(x), g(x, y)] with g linear in y ----------------------

_EQUIVALENT: dict = {}


def equivalent_y_equation(f_name: str, g_name: str) -> tuple[str, str] | None:
    """``(g1, h)`` for a large y-equation g = g1 y + g0 whose y-coefficient g1 is a named condition free of x:
    h = h1 y + h0 is the table polynomial linear in y with the fewest terms such that h1 g - g1 h is a
    multiple of f (checked exactly, once).  At a root x0 of f with g1 != 0 and h1(x0) != 0, g(x0, y) = 0
    exactly when h(x0, y) = 0, so h gives the same y.  None when g is small or no such h is cheaper.

    (The fast path reads the main branch the same way; on the present table Y1 -> L for f = R.)
    """
    key = (f_name, g_name)
    if key not in _EQUIVALENT:
        _EQUIVALENT[key] = _find_equivalent(f_name, g_name)
    return _EQUIVALENT[key]


def _find_equivalent(f_name: str, g_name: str):
    from p3p_classify.table.decomposition import CONDITIONS, POLYNOMIALS
    from p3p_classify.table.text import FLINT_RING, flint_namespace
    x, y = 5, 6                     # positions of x and y in FLINT_RING's exponents
    ns = flint_namespace()
    f, g = ns[f_name], ns[g_name]
    if len(g.to_dict()) <= COMPILED_UP_TO or g.degrees()[y] != 1 or f.degrees()[y] != 0:
        return None

    def part(P, k):
        return FLINT_RING.from_dict({e[:y] + (0,) + e[y + 1:]: c for e, c in P.to_dict().items() if e[y] == k})
    g1 = part(g, 1)
    init = next((n for n in CONDITIONS if ns[n] == g1), None) if g1.degrees()[x] == 0 else None
    if init is None:
        return None
    best = None
    for name in POLYNOMIALS:
        h = ns[name]
        if h.degrees()[y] != 1 or len(h.to_dict()) >= len(ns[best or g_name].to_dict()):
            continue
        if divmod(part(h, 1) * g - g1 * h, f)[1] == 0:
            best = name
    return None if best is None else (init, best)


def as_mpoly(rows: list[fmpq_poly]):
    """A polynomial in the ``in_y`` form as an fmpq_mpoly over :data:`p3p_classify.table.polynomials.XY`."""
    return XY.from_dict({(i, j): c for j, row in enumerate(rows) for i, c in enumerate(row.coeffs()) if c != 0})


_CONIC_EXPONENTS = ((2, 0), (1, 1), (0, 2), (1, 0), (0, 1), (0, 0))


def es_mpolys(params):
    """ES = (p1, p2) at ``params`` as fmpq_mpoly in (x, y): :func:`~p3p_classify.table.polynomials.es_polynomials`,
    built from their conic coefficients (:func:`conic_at`; cheaper than evaluating each coefficient's fmpq_mpoly)."""
    return tuple(XY.from_dict({e: c for e, c in zip(_CONIC_EXPONENTS, conic_at(name, params)) if c != 0})
                 for name in ("p1", "p2"))


_CONICS: dict = {}


def conic_at(name: str, params) -> tuple:
    """(A, B, C, D, E, F) of a table polynomial of total degree <= 2 at ``params``:
    A x^2 + B x y + C y^2 + D x + E y + F (its compiled coefficient function; no polynomials built)."""
    got = _CONICS.get(name)
    if got is None:
        _, widths = coefficient_function(name)
        if any(w > 3 - j for j, w in enumerate(widths)) or len(widths) > 3:
            raise ValueError(f"{name} is not a conic")
        start = [sum(widths[:j]) for j in range(len(widths))]

        def index(i, j):
            return start[j] + i if j < len(widths) and i < widths[j] else None
        where = [index(i, j) for i, j in ((2, 0), (1, 1), (0, 2), (1, 0), (0, 1), (0, 0))]
        pad = sum(widths)       # a missing coefficient reads the 0 appended after the values (if any is missing)
        got = _CONICS[name] = (itemgetter(*(pad if k is None else k for k in where)), None in where)
    pick, padded = got
    return pick(coefficients_at(name, params) + (0,) if padded else coefficients_at(name, params))


_INTEGER_CONICS: dict = {}      # (name, the parameters that are 0) -> compiled code (per stratum: at most 64)


def _integer_conic(name: str, zero: tuple):
    """``f(P, Q, R, A, B, d)``: the conic coefficients (A, B, C, D, E, F) of the named polynomial at
    p = P/d, ..., b = B/d, each times d^D (D: the largest total degree of a coefficient in the parameters,
    every coefficient homogenised to it with d).  ``zero``: positions of the parameters known to be 0."""
    P = compiled(name)
    coeffs = {}
    for i, j, c in P.terms:
        if i + j > 2:
            raise ValueError(f"{name} is not a conic")
        terms = {tuple(e): int(v) for e, v in c.to_dict().items() if not any(e[k] for k in zero)}
        if terms:
            coeffs[(i, j)] = terms
    D = max((sum(e) for terms in coeffs.values() for e in terms), default=0)
    codes = [_horner({e + (D - sum(e),): v for e, v in coeffs[ij].items()}) if ij in coeffs else "0"
             for ij in _CONIC_EXPONENTS]
    return _compiled(f"integer conic of {name}", "".join(c + ", " for c in codes))


def conic_integers(name: str, params) -> tuple:
    """:func:`conic_at` times one positive integer (a power of the parameters' common denominator): the
    integers (A, B, C, D, E, F), Python ints at ordinary heights (no fmpq made).  Enough for every test that is
    homogeneous in the six coefficients (a zero test, a proportionality, a 2x2 determinant's sign)."""
    den, ints, zero = parameter_integers(params)
    f = _INTEGER_CONICS.get((name, zero))
    if f is None:
        f = _INTEGER_CONICS[(name, zero)] = _integer_conic(name, zero)
    return f(*ints, den)


_VALUES: dict = {}     # name -> [its coefficient function, (params, its values there): the last point's]
on_clear(lambda: [entry.__setitem__(1, (None, None)) for entry in _VALUES.values()])


def coefficients_at(name: str, params) -> tuple:
    """The values of the named polynomial's compiled coefficient function
    (:func:`~p3p_classify.table.polynomials.coefficient_function`) at ``params``; the last point's are reused
    (p1 and p2 are read as rows and as conics at one point).  The pair (params, values) is one reference, read
    and replaced at once."""
    got = _VALUES.get(name)
    if got is None:
        got = _VALUES[name] = [coefficient_function(name)[0], (None, None)]
    last = got[1]
    if last[0] is params:
        return last[1]
    vals = got[0](*params)
    got[1] = (params, vals)
    return vals


_RESULTANT: dict = {}


def is_es_resultant(name: str) -> bool:
    """Is the named table polynomial Res_y(p1, p2) (in the parameters and x; checked exactly, once)?  R is.

    Where p1 or p2 keeps a nonzero y^2 coefficient the resultant specialises to a nonzero constant times the
    resultant of the specialised p1, p2 (a Sylvester determinant of formal degrees 2, 2), so the factors of
    such a set's f and their multiplicities are those of Res_y(p1, p2) at the point.
    """
    if name not in _RESULTANT:
        from p3p_classify.table.text import flint_namespace
        ns = flint_namespace()
        _RESULTANT[name] = ns[name].degrees()[6] == 0 and ns[name] == ns["p1"].resultant(ns["p2"], "y")
    return _RESULTANT[name]
