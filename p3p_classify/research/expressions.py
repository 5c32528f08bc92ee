"""Rational functions of one variable t and a safe parser for them (the family expressions).

Expressions use numbers (exact: ``0.1`` is 1/10), ``t``, ``+ - * /`` and integer powers (``**`` or
``^``), parsed by Python's ``ast`` and evaluated with exact ``fmpq_poly`` arithmetic; anything else is an
:class:`~p3p_classify.errors.InputError`.

>>> str(parse_expression("(t^2+1)/(2*t)"))
'(1/2*t^2 + 1/2)/(t)'
"""
from __future__ import annotations

import ast

from flint import fmpq, fmpq_poly

from p3p_classify.errors import InputError
from p3p_classify.exact.rationals import to_rational
from p3p_classify.table.decomposition import PARAMETERS

__all__ = ["RationalFunction", "parse_expression", "parse_family", "MAX_DEGREE"]

_T = fmpq_poly([0, 1])
MAX_DEGREE = 40          # of an expression's numerator or denominator in t


class RationalFunction:
    """num(t) / den(t) with fmpq_poly numerator and denominator (den monic, gcd 1)."""

    __slots__ = ("num", "den")

    def __init__(self, num, den=None):
        num = fmpq_poly(num)
        den = fmpq_poly([1]) if den is None else fmpq_poly(den)
        if den == 0:
            raise InputError("division by zero in a family expression")
        g = num.gcd(den) if num != 0 else den
        num, den = num / g if g != 0 else num, den / g if g != 0 else den
        # fmpq_poly division by a polynomial is exact here (g divides both)
        lc = den.leading_coefficient()
        self.num, self.den = fmpq_poly(num) / lc, fmpq_poly(den) / lc

    def __add__(self, o):
        o = _rf(o)
        return RationalFunction(self.num * o.den + o.num * self.den, self.den * o.den)

    __radd__ = __add__

    def __neg__(self):
        return RationalFunction(-self.num, self.den)

    def __sub__(self, o):
        return self + (-_rf(o))

    def __rsub__(self, o):
        return _rf(o) - self

    def __mul__(self, o):
        o = _rf(o)
        return RationalFunction(self.num * o.num, self.den * o.den)

    __rmul__ = __mul__

    def __truediv__(self, o):
        o = _rf(o)
        if o.num == 0:
            raise InputError("division by an expression that is identically zero")
        return RationalFunction(self.num * o.den, self.den * o.num)

    def __rtruediv__(self, o):
        return _rf(o) / self

    def __pow__(self, k: int):
        if k < 0:
            return RationalFunction(1) / (self ** -k)
        out = RationalFunction(1)
        for _ in range(k):
            out = out * self
        return out

    @property
    def is_constant(self) -> bool:
        return self.num.degree() <= 0 and self.den.degree() <= 0

    def __call__(self, t: fmpq):
        d = self.den(t)
        return None if d == 0 else self.num(t) / d

    def __str__(self) -> str:
        def show(f):
            return str(f).replace("x", "t")
        return show(self.num) if self.den == 1 else f"({show(self.num)})/({show(self.den)})"


def _rf(v) -> RationalFunction:
    return v if isinstance(v, RationalFunction) else RationalFunction(fmpq_poly([fmpq(v)]))


def _exponent(node, where: str) -> int:
    """An exponent: an integer constant, possibly negative (t^-1 is 1/t), of size at most MAX_DEGREE."""
    sign = 1
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        sign, node = (-1 if isinstance(node.op, ast.USub) else 1), node.operand
    if not (isinstance(node, ast.Constant) and type(node.value) is int):
        raise InputError(f"{where}: an exponent must be an integer constant (t^2, t^-1), got {ast.unparse(node)!r}")
    if node.value > MAX_DEGREE:
        raise InputError(f"{where}: exponent {sign * node.value} is too large (at most {MAX_DEGREE} in size)")
    return sign * node.value


def _evaluate(node, where: str):
    if isinstance(node, ast.Expression):
        return _evaluate(node.body, where)
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool):
        return RationalFunction(fmpq_poly([to_rational(repr(node.value) if isinstance(node.value, float)
                                                       else node.value, where)]))
    if isinstance(node, ast.Name) and node.id == "t":
        return RationalFunction(_T)
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        v = _evaluate(node.operand, where)
        return -v if isinstance(node.op, ast.USub) else v
    if isinstance(node, ast.BinOp):
        left = _evaluate(node.left, where)
        if isinstance(node.op, ast.Pow):
            out = left ** _exponent(node.right, where)
        else:
            right = _evaluate(node.right, where)
            ops = {ast.Add: lambda u, v: u + v, ast.Sub: lambda u, v: u - v, ast.Mult: lambda u, v: u * v,
                   ast.Div: lambda u, v: u / v}
            if type(node.op) not in ops:
                raise InputError(f"{where}: only + - * / ** are allowed")
            out = ops[type(node.op)](left, right)
        if max(out.num.degree(), out.den.degree()) > MAX_DEGREE:
            raise InputError(f"{where}: degree in t above {MAX_DEGREE}")
        return out
    raise InputError(f"{where}: only numbers, t, + - * / and integer powers are allowed")


def parse_expression(text: str, where: str = "expression") -> RationalFunction:
    """A rational function of t from text such as ``"(t^2+1)/(2*t)"`` (``^`` means power)."""
    text = text.strip()
    if not text:
        raise InputError(f"{where} is empty")
    try:
        tree = ast.parse(text.replace("^", "**"), mode="eval")
    except SyntaxError:
        raise InputError(f"{where}: cannot read {text!r} as an expression in t") from None
    return _evaluate(tree, where)


def parse_family(text: str, count: int = 5, names=PARAMETERS) -> list[RationalFunction]:
    """``count`` comma-separated rational expressions in t (default: p, q, r, a, b)."""
    parts = [s for s in text.split(",")]
    if len(parts) != count:
        raise InputError(f"expected {count} comma-separated expressions ({', '.join(names)}), got {len(parts)}")
    return [parse_expression(s, f"expression for {n}") for s, n in zip(parts, names)]
