"""Classification: which triangular sets of the table apply at a parameter point.

Everything here is exact: each named condition is evaluated over Q and compared
with zero (by compiled straight-line integer code: with a common denominator ``den``
of the parameters, a condition of degree d is ``den^d`` times an integer, see
:class:`p3p_classify.table.polynomials.IntegerEvaluator`).  Which sets apply depends only on
which conditions vanish, so that decision is cached per zero pattern.

>>> c = classify(0, "1/2", 0, "1/3", "1/3")
>>> c.components, c.sets
([9], ['TS9'])
>>> c = classify(1, 1, 2, 2, 1)              # K = 0: the quadratic branch and the line x = p/r meet
>>> c.components, c.sets
([8, 10], ['TS8', 'TS11'])
>>> c.values["K"], c.values["a0"]
(0, -4)
"""
from __future__ import annotations

import ast
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import lru_cache

from flint import fmpq, fmpq_poly

from p3p_classify.engine.specialise import parameter_integers
from p3p_classify.errors import InternalError
from p3p_classify.table.decomposition import CONDITIONS, PARAMETERS, TABLE, TriangularSet
from p3p_classify.exact.rationals import to_rationals
from p3p_classify.table.polynomials import integer_evaluator

__all__ = ["Classification", "classify", "classify_point", "applying_sets", "ConditionValues", "condition_evaluator",
           "TABLE_BY_NAME", "SEED_CONDITIONS"]

#: the table's rows by name
TABLE_BY_NAME = {ts.name: ts for ts in TABLE}

#: the seed's nondegeneracy polynomials reported under the seed's names I0..I8 (table name in the value).
#: I4 = b2 is no condition of the table (TS2's b2 y - b3 was replaced, see docs/errata.md); I6 is one
#: (TS3 needs I6 != 0, TS6 is I6 = 0) and is reported under its table name "I6", after these.
SEED_CONDITIONS = {"I0": "I0", "I1": "a0", "I2": "b0", "I3": "a5", "I5": "r", "I7": "p", "I8": "I8"}


def condition_evaluator():
    """The compiled evaluator of every named condition of the table (built once)."""
    global _EVALUATOR
    if _EVALUATOR is None:
        _EVALUATOR = integer_evaluator(CONDITIONS)
    return _EVALUATOR


_EVALUATOR = None


class ConditionValues(Mapping):
    """Exact values of the named conditions at one point: ``values[name]`` is an fmpq.

    Holds the integers ``den^deg * value`` from the compiled evaluator (Python ints, or flint
    ``fmpz`` at huge heights: same arithmetic and comparisons); fmpq values are made on access.
    """

    __slots__ = ("den", "ints", "_ev")

    def __init__(self, den: int, ints: tuple, evaluator):
        self.den, self.ints, self._ev = den, ints, evaluator

    def integer(self, name: str) -> int:
        """``den^deg * value`` (same sign and zero-ness as the value)."""
        return self.ints[self._ev.index[name]]

    def pick(self, names: tuple) -> tuple:
        """:meth:`integer` of each of ``names`` (a tuple of two or more), at once."""
        got = self._ev.getters.get(names)
        return (got or self._ev.getter(names))(self.ints)

    def polynomial(self, names: tuple) -> fmpq_poly:
        """The polynomial whose coefficients (constant first) are the values of ``names`` (None: 0), exactly:
        one common denominator den^D, no fmpq per coefficient."""
        plan = self._ev.getters.get(("poly",) + names)
        if plan is None:
            ev = self._ev
            D = max((ev.degrees[ev.index[n]] for n in names if n is not None), default=0)
            plan = ev.getters[("poly",) + names] = (D, tuple((ev.index[n], D - ev.degrees[ev.index[n]])
                                                            if n is not None else None for n in names))
        D, where = plan
        den, ints = self.den, self.ints
        return fmpq_poly([0 if w is None else ints[w[0]] * den ** w[1] if w[1] else ints[w[0]] for w in where],
                         den ** D)

    def degree(self, name: str) -> int:
        """The power ``deg`` of ``den`` in :meth:`integer` for this name."""
        return int(self._ev.degrees[self._ev.index[name]])

    def __getitem__(self, name: str) -> fmpq:
        i = self._ev.index[name]
        return fmpq(self.ints[i], self.den ** self._ev.degrees[i])

    def __iter__(self):
        return iter(self._ev.names)

    def __len__(self) -> int:
        return len(self._ev.names)

    def __repr__(self) -> str:
        return "{" + ", ".join(f"{k!r}: {v}" for k, v in self.items()) + "}"


def _applies(zero) -> list[TriangularSet]:
    holds: dict[str, bool] = {}
    for ts in TABLE:  # `unless` names only rows defined in the table
        holds[ts.name] = all(c in zero for c in ts.zero) and not any(c in zero for c in ts.nonzero)
    return [ts for ts in TABLE if holds[ts.name] and not any(holds[u] for u in ts.unless)]


def applying_sets(values: Mapping) -> list[TriangularSet]:
    """The rows of the table whose stratum contains the point with these condition values."""
    return _applies({c for c in CONDITIONS if values[c] == 0})


@lru_cache(maxsize=4096)
def _decide(zero: frozenset) -> tuple:
    chosen = _applies(zero)
    seed_vanishing = [k for k, name in SEED_CONDITIONS.items() if name in zero]
    vanishing = seed_vanishing + [n for n in CONDITIONS if n in zero and n not in SEED_CONDITIONS.values()]
    reasons = {ts.name: "; ".join([f"{c} = 0" for c in ts.zero] + [f"{c} != 0" for c in ts.nonzero]
                                  + [f"not {u}" for u in ts.unless]) for ts in chosen}
    return (tuple(ts.name for ts in chosen), tuple(sorted({ts.component for ts in chosen})), tuple(vanishing),
            reasons)


@dataclass
class Classification:
    """Which sets of the table apply at one parameter point, and why.

    ``sets``/``components``: the applying rows and their components; ``vanishing``: the
    conditions that vanish (seed names I0..I8 first, see :data:`SEED_CONDITIONS`); ``reasons``:
    each set's stratum in words; ``values``: every named condition's exact value.
    """

    params: tuple                       # (p, q, r, a, b) as fmpq
    values: Mapping                     # every named condition -> exact value
    sets: list[str] = field(default_factory=list)
    components: list[int] = field(default_factory=list)
    vanishing: list[str] = field(default_factory=list)
    reasons: dict = field(default_factory=dict)

    @property
    def triangular_sets(self) -> list[TriangularSet]:
        """The applying rows of the table (:class:`TriangularSet` objects)."""
        return [TABLE_BY_NAME[n] for n in self.sets]


def _fold(node, known: dict):
    """``node`` (an expression of the evaluator's straight-line code) with the names of ``known`` replaced by
    their values (a constant or a name) and constants folded: x*0 = 0, x*1 = x, x + 0 = x, 0 - x = -x."""
    if isinstance(node, ast.Name):
        return known.get(node.id, node)
    if isinstance(node, ast.Constant):
        return node
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        v = _fold(node.operand, known)
        return ast.Constant(-v.value) if isinstance(v, ast.Constant) else ast.UnaryOp(ast.USub(), v)
    if not isinstance(node, ast.BinOp) or not isinstance(node.op, (ast.Mult, ast.Add, ast.Sub)):
        raise InternalError(f"unexpected code in the condition evaluator: {ast.unparse(node)}")
    left, right = _fold(node.left, known), _fold(node.right, known)
    lc = left.value if isinstance(left, ast.Constant) else None
    rc = right.value if isinstance(right, ast.Constant) else None
    if lc is not None and rc is not None:
        return ast.Constant(lc * rc if isinstance(node.op, ast.Mult) else lc + rc if isinstance(node.op, ast.Add)
                            else lc - rc)
    if isinstance(node.op, ast.Mult):
        if lc == 0 or rc == 0:
            return ast.Constant(0)
        if lc == 1 or rc == 1:
            return right if lc == 1 else left
    elif rc == 0:
        return left
    elif lc == 0:
        return right if isinstance(node.op, ast.Add) else ast.UnaryOp(ast.USub(), right)
    return ast.BinOp(left, node.op, right)


def _evaluator_for(zero: tuple):
    """The condition evaluator's integer code (``_evaluate(V0, .., V4, den)``) with the parameters at the
    positions ``zero`` known to be 0: their terms dropped by constant folding, dead lines removed (a stratum's
    own, shorter code; the same integers).  Compiled on each call: :func:`classify_point` keeps one per pattern."""
    ev = condition_evaluator()
    if not zero:
        return ev._evaluate
    fn = ast.parse(ev.source).body[0]
    known = {f"V{k}": ast.Constant(0) for k in zero}
    body = []
    for stmt in fn.body:
        if isinstance(stmt, ast.Assign):
            value = _fold(stmt.value, known)
            if isinstance(value, (ast.Constant, ast.Name)):
                known[stmt.targets[0].id] = value
            else:
                body.append(ast.Assign(stmt.targets, value))
        else:
            body.append(ast.Return(ast.Tuple([_fold(e, known) for e in stmt.value.elts], ast.Load())))
    used, kept = set(), []
    for stmt in reversed(body):             # dead lines out
        if isinstance(stmt, ast.Return) or stmt.targets[0].id in used:
            kept.append(stmt)
            used.update(n.id for n in ast.walk(stmt.value) if isinstance(n, ast.Name))
    fn.body = kept[::-1]
    module = ast.fix_missing_locations(ast.Module([fn], []))
    ns: dict = {}
    exec(compile(module, f"<table conditions, parameters {zero} zero>", "exec"), ns)  # noqa: S102 - our own code
    return ns["_evaluate"]


_DECIDED: dict = {}       # bytes(is each condition nonzero) -> _decide's answer (a few hundred patterns at most)
#: the key of a point where no condition vanishes (the generic one: a C-level ``0 in`` test finds it, no key to build)
_NONE_VANISH = bytes([1]) * len(CONDITIONS)
_EVALUATORS: dict = {}    # zero parameter positions -> _evaluator_for's code (32 at most)


def classify_point(params: tuple) -> Classification:
    """:func:`classify` for parameters already read as a tuple of fmpq."""
    ev = _EVALUATOR or condition_evaluator()
    den, V, zp = parameter_integers(params)
    fn = _EVALUATORS.get(zp)
    if fn is None:
        fn = _EVALUATORS[zp] = _evaluator_for(zp)
    ints = fn(*V, den)
    key = _NONE_VANISH if 0 not in ints else bytes(map(bool, ints))
    decided = _DECIDED.get(key)
    if decided is None:
        if len(_DECIDED) >= 4096:
            _DECIDED.clear()
        decided = _DECIDED[key] = _decide(frozenset(n for n, v in zip(ev.names, ints) if v == 0))
    sets, components, vanishing, reasons = decided
    return Classification(params, ConditionValues(den, ints, ev), list(sets), list(components), list(vanishing),
                          dict(reasons))


def classify(p, q, r, a, b) -> Classification:
    """Components and reasons for exact parameters (no solving; cheap)."""
    return classify_point(to_rationals((p, q, r, a, b), PARAMETERS))
