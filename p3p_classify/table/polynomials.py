"""Parametric polynomials of the table, compiled once for fast exact specialisation.

A :class:`ParametricPolynomial` is a polynomial in x, y whose coefficients are
integer polynomials in the parameters p, q, r, a, b.  Specialising it at a rational
parameter point gives exact ``fmpq`` coefficients (flint evaluates each coefficient).

>>> P = compiled("p2")
>>> P.specialise_univariate(point(0, 1, 0, 0, 0))   # b = 0: p2 = x^2 - q x + 1
x^2 + (-1)*x + 1
"""
from __future__ import annotations

from functools import lru_cache

from math import lcm as _lcm

from flint import fmpq, fmpq_mpoly_ctx, fmpq_poly

from p3p_classify.table.decomposition import FREE, PARAMETERS, POLYNOMIALS, UNKNOWNS
from p3p_classify.table.text import flint_namespace

__all__ = ["ParametricPolynomial", "compiled", "condition_value", "point", "XY", "full_polynomial", "es_polynomials",
           "IntegerEvaluator", "integer_evaluator", "coefficient_function"]

_PARAMS = fmpq_mpoly_ctx.get(PARAMETERS, "lex")
XY = fmpq_mpoly_ctx.get(UNKNOWNS, "lex")   # specialised bivariate polynomials live here


def point(p, q, r, a, b) -> tuple:
    """A parameter point as a tuple of fmpq (for doctests and tests)."""
    return tuple(fmpq(v) for v in (p, q, r, a, b))


def full_polynomial(name: str):
    """The named polynomial as an fmpz_mpoly in (p, q, r, a, b, x, y)."""
    return flint_namespace()[name]


class ParametricPolynomial:
    """``sum c_ij(p,q,r,a,b) x^i y^j`` with the c_ij precompiled for evaluation.

    ``terms`` lists ``(i, j, c_ij)`` with c_ij an fmpq_mpoly in (p, q, r, a, b).
    """

    def __init__(self, name: str):
        self.name = name
        grouped: dict[tuple[int, int], dict] = {}
        for exps, coeff in full_polynomial(name).to_dict().items():
            grouped.setdefault(exps[5:], {})[exps[:5]] = coeff
        self.terms = [(i, j, _PARAMS.from_dict(d)) for (i, j), d in sorted(grouped.items())]
        self.degree_x = max((i for i, _, _ in self.terms), default=0)
        self.degree_y = max((j for _, j, _ in self.terms), default=0)

    def coefficients(self, params) -> dict[tuple[int, int], fmpq]:
        """The nonzero coefficients ``{(i, j): c_ij(params)}`` at a parameter point."""
        out = {}
        for i, j, c in self.terms:
            v = c(*params)
            if v != 0:
                out[(i, j)] = v
        return out

    def specialise(self, params):
        """The polynomial in x, y (an fmpq_mpoly over :data:`XY`)."""
        return XY.from_dict(self.coefficients(params))

    def specialise_univariate(self, params) -> fmpq_poly:
        """The polynomial in x alone; raises if y still occurs."""
        coeffs = self.coefficients(params)
        if any(j for _, j in coeffs):
            raise ValueError(f"{self.name} depends on y at this point")
        dense = [fmpq(0)] * (max((i for i, _ in coeffs), default=-1) + 1)
        for (i, _), v in coeffs.items():
            dense[i] = v
        return fmpq_poly(dense)

    def specialise_in_y(self, params) -> list[fmpq_poly]:
        """Coefficients (in Q[x]) of y^0, y^1, ...: the polynomial as an element of Q[x][y]."""
        coeffs = self.coefficients(params)
        by_j: dict[int, list] = {}
        for (i, j), v in coeffs.items():
            row = by_j.setdefault(j, [])
            row.extend([fmpq(0)] * (i + 1 - len(row)))
            row[i] = v
        top = max(by_j, default=0)
        return [fmpq_poly(by_j.get(j, [])) for j in range(top + 1)]

    def value(self, params) -> fmpq:
        """Value of a parameter-only polynomial."""
        if self.degree_x or self.degree_y:
            raise ValueError(f"{self.name} is not a parameter-only polynomial")
        return self.terms[0][2](*params) if self.terms else fmpq(0)


@lru_cache(maxsize=None)
def compiled(name: str) -> ParametricPolynomial:
    """The named table polynomial as a (cached) :class:`ParametricPolynomial`."""
    if name == FREE:
        raise ValueError("FREE is not a polynomial")
    return ParametricPolynomial(name)


def condition_value(name: str, params) -> fmpq:
    """Exact value of a named parameter condition at ``params``."""
    if name in PARAMETERS:
        return params[PARAMETERS.index(name)]
    return compiled(name).value(params)


# ---- fast exact evaluation of the parameter conditions ---------------------------------------------
#
# The table's parameter polynomials are compiled once into straight-line Python code over
# integers: with a common denominator den of p, q, r, a, b and P = den * p etc., each name n
# of syntactic degree d evaluates to the integer den^d * n(p, q, r, a, b).  Its sign and
# zero-ness are those of n (den > 0), and n = value / den^d exactly.  Shared
# subexpressions are computed once.  The same compiled code serves every point.

class IntegerEvaluator:
    """Straight-line integer code for a list of parameter-only names of the table.

    ``evaluate(params)`` returns ``(den, values)`` with ``values[i] = den**degrees[i] * f_i(params)``.
    ``pad_to`` maps a name to a degree to homogenise it to; ``definitions`` maps further names
    (not in the table) to their polynomials in (p, q, r, a, b) (flint mpolys with integer
    coefficients; the first five exponents are read), which are compiled by expansion.
    """

    def __init__(self, names: tuple, pad_to: dict | None = None, definitions: dict | None = None):
        import ast
        self.names = tuple(names)
        pad_to = dict(pad_to or {})
        definitions = dict(definitions or {})
        lines: list[str] = []
        memo: dict[str, str] = {}
        degree_of: dict[str, int] = {}
        var_of: dict[str, str] = {}
        dpowers: set[int] = set()

        def temp(code: str) -> str:
            if code not in memo:
                memo[code] = f"t{len(memo)}"
                lines.append(f"    {memo[code]} = {code}")
            return memo[code]

        def dpow(k: int) -> str:
            dpowers.add(k)
            return f"d{k}" if k > 1 else "den"

        def pad(code: str, k: int) -> str:
            return code if k == 0 else temp(f"{code}*{dpow(k)}")

        def gen(node) -> tuple[str, int]:
            if isinstance(node, ast.Expression):
                return gen(node.body)
            if isinstance(node, ast.Constant) and isinstance(node.value, int):
                return str(node.value), 0
            if isinstance(node, ast.Name):
                if node.id in PARAMETERS:
                    return f"V{PARAMETERS.index(node.id)}", 1
                define(node.id)
                return var_of[node.id], degree_of[node.id]
            if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
                c, d = gen(node.operand)
                return (temp(f"-{c}") if isinstance(node.op, ast.USub) else c), d
            if isinstance(node, ast.BinOp):
                if isinstance(node.op, ast.Pow):
                    c, d = gen(node.left)
                    n = node.right.value
                    if not isinstance(n, int) or n < 0:
                        raise ValueError("only non-negative integer powers")
                    out = c
                    for _ in range(n - 1):
                        out = temp(f"{out}*{c}")
                    return (out if n else "1"), d * n
                (lc, ld), (rc, rd) = gen(node.left), gen(node.right)
                if isinstance(node.op, ast.Mult):
                    if lc == "1":
                        return rc, rd
                    return temp(f"{lc}*{rc}"), ld + rd
                if isinstance(node.op, (ast.Add, ast.Sub)):
                    d = max(ld, rd)
                    sym = "+" if isinstance(node.op, ast.Add) else "-"
                    return temp(f"{pad(lc, d - ld)} {sym} {pad(rc, d - rd)}"), d
            raise ValueError(f"unsupported expression node {ast.dump(node)}")

        names6 = ("V0", "V1", "V2", "V3", "V4", "den")

        def power(v: str, k: int) -> str:
            if k == 1:
                return v
            if v == "den":
                return dpow(k)
            return temp(f"{power(v, k - 1)}*{v}")

        def times(c: str, factor: str) -> str:
            if c == "1":
                return factor
            if c == "-1":
                return temp(f"-{factor}")
            return temp(f"{c}*{factor}")

        def horner(terms: dict, free: tuple) -> str:
            """Code for sum c * prod vars^e over homogenised exponent 6-tuples (multivariate Horner)."""
            if not free or all(all(e[i] == 0 for i in free) for e in terms):
                return str(sum(terms.values()))
            v = max(free, key=lambda i: sum(1 for e in terms if e[i]))     # most used variable first
            rest = tuple(i for i in free if i != v)
            groups: dict[int, dict] = {}
            for e, c in terms.items():
                groups.setdefault(e[v], {})[e] = c
            exps = sorted(groups, reverse=True)
            acc = horner(groups[exps[0]], rest)
            for hi, lo in zip(exps, exps[1:]):
                part = horner(groups[lo], rest)
                acc = temp(f"{times(acc, power(names6[v], hi - lo))} + {part}")
            return times(acc, power(names6[v], exps[-1])) if exps[-1] else acc

        def expanded(name: str) -> bool:
            tree = ast.parse(POLYNOMIALS[name], mode="eval")
            pure = all(n.id in PARAMETERS for n in ast.walk(tree) if isinstance(n, ast.Name))
            return pure and "(" not in POLYNOMIALS[name]

        def define(name: str):
            if name in var_of:
                return
            if name in PARAMETERS:
                var_of[name], degree_of[name] = f"V{PARAMETERS.index(name)}", 1
                return
            if name in definitions or expanded(name):
                poly = definitions[name] if name in definitions else full_polynomial(name)
                deg = max(sum(e[:5]) for e in poly.to_dict())
                terms = {tuple(e[:5]) + (deg - sum(e[:5]),): int(c) for e, c in poly.to_dict().items()}
                var_of[name], degree_of[name] = horner(terms, tuple(range(6))), deg
                return
            c, d = gen(ast.parse(POLYNOMIALS[name], mode="eval"))
            var_of[name], degree_of[name] = c, d

        for name in self.names:
            define(name)
        outs = []
        for name in self.names:
            d = degree_of[name]
            target = pad_to.get(name, d)
            if target < d:
                raise ValueError(f"{name} has degree {d} > {target}")
            outs.append(pad(var_of[name], target - d))
            degree_of[name] = target
        self.degrees = tuple(degree_of[n] for n in self.names)
        head = ["def _evaluate(V0, V1, V2, V3, V4, den):"]
        top = max(dpowers, default=1)
        for k in range(2, top + 1):
            head.append(f"    d{k} = d{k - 1}*den" if k > 2 else "    d2 = den*den")
        body = head + lines + [f"    return ({', '.join(outs)},)"]
        self.source = "\n".join(body)
        ns: dict = {}
        exec(compile(self.source, f"<compiled {len(self.names)} table conditions>", "exec"), ns)  # noqa: S102
        self._evaluate = ns["_evaluate"]
        self.index = {n: i for i, n in enumerate(self.names)}
        self.getters: dict = {}      # names -> itemgetter (see getter)

    def getter(self, names: tuple):
        """A cached ``operator.itemgetter`` picking the values of ``names`` (two or more) from ``evaluate``'s tuple."""
        got = self.getters.get(names)
        if got is None:
            from operator import itemgetter
            got = self.getters[names] = itemgetter(*(self.index[n] for n in names))
        return got

    def evaluate(self, params):
        """(den, integer values) at a point (p, q, r, a, b) of fmpq.

        Small heights run on Python ints (cheaper per operation); from :data:`FLINT_FROM_BITS` bits of
        denominators on, on flint integers (``fmpz``, asymptotically fast multiplication), and the
        values are then ``fmpz`` -- same arithmetic, comparisons and ``int()`` as Python ints.
        """
        v0, v1, v2, v3, v4 = params
        d0, d1, d2, d3, d4 = v0.q, v1.q, v2.q, v3.q, v4.q
        if d0.bit_length() + d1.bit_length() + d2.bit_length() + d3.bit_length() + d4.bit_length() \
                >= FLINT_FROM_BITS:
            den = d0.lcm(d1).lcm(d2).lcm(d3).lcm(d4)
            return den, self._evaluate(v0.p * (den // d0), v1.p * (den // d1), v2.p * (den // d2),
                                       v3.p * (den // d3), v4.p * (den // d4), den)
        d0, d1, d2, d3, d4 = int(d0), int(d1), int(d2), int(d3), int(d4)
        den = _lcm(d0, d1, d2, d3, d4)
        return den, self._evaluate(int(v0.p) * (den // d0), int(v1.p) * (den // d1), int(v2.p) * (den // d2),
                                   int(v3.p) * (den // d3), int(v4.p) * (den // d4), den)


#: total bits of the five denominators from which :meth:`IntegerEvaluator.evaluate` computes with
#: flint integers: measured crossover of the table's conditions (Python ints win below ~180 bits of
#: the common denominator, flint is 2.7x faster at 500 bits and 10x at 65000)
FLINT_FROM_BITS = 192


@lru_cache(maxsize=None)
def integer_evaluator(names: tuple, pad: tuple = ()) -> IntegerEvaluator:
    """A cached :class:`IntegerEvaluator` (``pad``: pairs (name, degree) to homogenise to)."""
    return IntegerEvaluator(names, dict(pad))


def _monomial_code(coeff: int, exps) -> str:
    factors = [v if e == 1 else f"{v}**{e}" for v, e in zip(PARAMETERS, exps) if e]
    if not factors:
        return str(coeff)
    head = "" if coeff == 1 else "-" if coeff == -1 else f"{coeff}*"
    return head + "*".join(factors)


@lru_cache(maxsize=None)
def coefficient_function(name: str):
    """The coefficients of the named polynomial in Q[x][y] as one compiled function of the parameters.

    Returns ``(f, widths)``: ``f(p, q, r, a, b)`` is the flat tuple of the exact values (fmpq for
    fmpq arguments) of the coefficients of y^0 (as a polynomial in x: constant first, ``widths[0]``
    of them), then of y^1 (``widths[1]``), ...  Meant for small polynomials (the code is the
    expanded coefficients, evaluated term by term).

    >>> f, widths = coefficient_function("L")        # b (r x - p) y + (1 - a - b) x^2 + q (a - 1) x + 1 - a + b
    >>> widths, f(*point(1, 2, 3, "1/2", 5))
    ((3, 2), (11/2, -1, -9/2, -5, 15))
    """
    P = compiled(name)
    by_key = {(i, j): c for i, j, c in P.terms}
    widths = tuple(1 + max(i for i, jj, _ in P.terms if jj == j) if any(jj == j for _, jj, _ in P.terms) else 0
                   for j in range(P.degree_y + 1))
    codes = []
    for j, width in enumerate(widths):
        for i in range(width):
            c = by_key.get((i, j))
            monomials = [] if c is None else [_monomial_code(int(k), e) for e, k in c.to_dict().items()]
            # a positive monomial first: "1 - a + b" costs two operations, "-a + b + 1" three
            monomials.sort(key=lambda m: m.startswith("-"))
            codes.append(" + ".join(monomials).replace("+ -", "- ") or "0")
    source = f"lambda {', '.join(PARAMETERS)}: ({', '.join(codes)},)"
    f = eval(compile(source, f"<coefficients of {name}>", "eval"), {"__builtins__": {}})  # noqa: S307 - our own code
    return f, widths


def es_polynomials(params):
    """The system ES = (p1, p2) at one parameter point, as fmpq_mpoly in (x, y).

    >>> es_polynomials((0, 0, 0, 1, 1))[0]
    -x^2 + 1
    """
    return compiled("p1").specialise(params), compiled("p2").specialise(params)
