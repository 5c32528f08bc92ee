"""Table 1 bounds (``check_table1_bounds``): each finite row's bound is its maximum, exactly.

Two halves, both exact:

* not exceeded: on its stratum a row has at most deg_x(f) * deg_y(g) distinct complex solutions
  (degrees taken after reducing modulo the stratum), with f not identically 0 wherever the row
  applies; the table's bound must be at least that product;
* attained: :data:`WITNESSES` stores, for each finite row, an exact rational parameter point
  where the row applies (its conditions are evaluated exactly, ``unless`` rows included) and
  Zero(TS/T) has exactly ``bound`` distinct complex points, counted exactly
  (:func:`count_solutions`: factorisation of f over Q, then the y-equation at each factor).

So the bound is the maximum number of distinct complex solutions of the row, as Table 1 counts.
"""
from __future__ import annotations

from flint import fmpq, fmpq_mpoly_ctx, fmpq_poly

from p3p_classify.derive.completeness import stratum_of
from p3p_classify.derive.identities import check_common_factor_locus, check_k_line, check_r8
from p3p_classify.derive.kernel import FREE, F, coeffs, condition, ideal_contains, row, rows, uncertified
from p3p_classify.table.decomposition import PARAMETERS, UNKNOWNS

__all__ = ["WITNESSES", "bound_proof", "bounds_proof", "check_table1_bounds", "count_solutions", "applies_at"]

_Q = fmpq_mpoly_ctx.get(PARAMETERS + UNKNOWNS, "lex")

# row -> a parameter point (p, q, r, a, b) where the row applies and has exactly `bound` distinct complex
# solutions (found by an exact search, data/physical_maxima.json; re-verified exactly by bound_proof)
WITNESSES = {
    "TS1": ("16/15", "6/5", "6/5", "1", "1"), "TS2": ("7/4", "0", "7/3", "3", "12"),
    "TS3": ("4", "3", "3/2", "0", "1"), "TS6": ("3", "6", "8/5", "20/9", "5/9"),
    "TS19": ("4", "3", "2", "0", "1"), "TS12": ("0", "0", "-1", "1", "1"),
    "TS8": ("3", "14", "3", "1", "1"), "TS10": ("1", "1/2", "2", "49", "64"),
    "TS11": ("6", "0", "6", "1", "36"), "TS9": ("0", "1", "0", "22/5", "3"),
    "TS13": ("0", "9", "0", "2", "-1"), "TS4": ("25", "55", "0", "0", "1"),
    "TS5": ("1", "1", "0", "1/2", "1/2"), "TS14": ("0", "8/3", "25/8", "38", "0"),
    "TS16": ("8", "79", "6", "1", "0"),
}


def _at(f, point):
    """f with the parameters set to ``point``: {(i, j): coefficient of x^i y^j} (fmpq)."""
    g = _Q.from_dict({m: fmpq(c) for m, c in f.to_dict().items()}).subs(dict(zip(PARAMETERS, point)))
    return {m[5:]: c for m, c in g.to_dict().items()}


def _value(name: str, point) -> fmpq:
    return _at(condition(name), point).get((0, 0), fmpq(0))


def _holds(ts, point) -> bool:
    return all(_value(c, point) == 0 for c in ts.zero) and all(_value(c, point) != 0 for c in ts.nonzero)


def applies_at(ts, point) -> bool:
    """The row applies at the exact point: its stratum holds there and the stratum of no ``unless`` row does."""
    return _holds(ts, point) and not any(row(u) is not None and _holds(row(u), point) for u in ts.unless)


def count_solutions(ts, point) -> int | None:
    """Distinct complex points of Zero(TS/T) at an exact parameter point (None: f is 0 there, or y has degree > 2).

    f is factored over Q; at the roots of an irreducible factor h, the initial of g (its top y-coefficient at
    this point) is 0 at all of them (h divides it: none counts) or at none; g then has 1 root in y if linear,
    and 2 or 1 if quadratic, as h does not or does divide the discriminant.
    """
    fx, gy = ts.chain
    fd = _at(F(fx), point)
    f = fmpq_poly([fd.get((i, 0), 0) for i in range(max((i for i, _ in fd), default=-1) + 1)])
    if f == 0 or any(j for _, j in fd):
        return None
    by_y: dict[int, dict] = {}
    for (i, j), c in _at(F(gy), point).items():
        by_y.setdefault(j, {})[i] = c
    gc = [fmpq_poly([by_y.get(j, {}).get(i, 0) for i in range(max(by_y.get(j, {0: 0})) + 1)])
          for j in range(max(by_y, default=0) + 1)]
    d = len(gc) - 1
    if d > 2:
        return None
    total = 0
    for h, _ in f.factor()[1]:
        if h.degree() < 1 or gc[-1] % h == 0 or d == 0:
            continue
        roots_y = 1 if d == 1 or (gc[1] ** 2 - 4 * gc[2] * gc[0]) % h == 0 else 2
        total += h.degree() * roots_y
    return total


def _vanishes_on(c, st, zeros) -> bool:
    v = st.vanishes(c)
    if v is None:                                    # two stratum equations left: ideal membership (sympy)
        v = ideal_contains(zeros, [c], [])
    return bool(v)


def _degree_on(f, v, st, zeros) -> int:
    cs = coeffs(st.reduce(f), v)
    while cs and _vanishes_on(cs[-1], st, zeros):
        cs.pop()
    return len(cs) - 1


def _upper(ts, zeros, st):
    """(proven maximum dx * dy, why f is not 0) or (None, why no maximum is proven)."""
    fx, gy = ts.chain
    f = F(fx)
    dx, dy = _degree_on(f, "x", st, zeros), _degree_on(F(gy), "y", st, zeros)
    fr = st.reduce_coefficients(f)
    if any(uncertified(c, st.nonzero) is None for c in coeffs(fr, "x") if c != 0):
        why = "a coefficient of f is nonzero on the stratum"
    elif fx in ("R", "R8") and st.nonzero_here(F("K")) and check_k_line():
        why = "K != 0 and r^4 R(p/r) = K^2: R is not 0"
    elif fx in ("R", "R8") and "TS15" in ts.unless and check_r8() and check_common_factor_locus() \
            and (fx == "R" or "K" in ts.zero):
        why = "R = 0 identically is TS15's stratum, carved out" + (" (on K = 0, R8 = 0 forces R = 0)"
                                                                     if fx == "R8" else "")
    else:
        return None, f"no proof that {fx} is not identically 0 on the stratum"
    if dx < 0:
        return None, f"{fx} vanishes on the stratum"
    return dx * dy, f"deg_x {fx} <= {dx}, deg_y {gy} <= {dy}: at most {dx * dy}; {why}"


def bound_proof(ts) -> tuple[bool, list[str]]:
    """The row's Table 1 bound is its maximum: at most dx * dy <= bound solutions, and a witness with exactly bound."""
    if ts.bound is None:
        return (FREE in ts.chain), ["a curve (a free variable): no bound"]
    if FREE in ts.chain:
        return False, ["a free variable but a finite bound"]
    zeros, st = stratum_of(ts)
    if st.empty:
        return False, ["no stratum points, yet a bound"]
    most, why = _upper(ts, zeros, st)
    if most is None:
        return False, [why]
    if most > ts.bound:
        return False, [f"{why} > bound {ts.bound}: the bound is not proven"]
    if most < ts.bound:
        return False, [f"{why} < bound {ts.bound}: the bound is never attained"]
    point = WITNESSES.get(ts.name)
    if point is None:
        return False, [f"{why}; no witness point stored for {ts.name}: attainment of {ts.bound} is not shown"]
    pt = tuple(fmpq(*map(int, s.split("/"))) for s in point)
    where = f"(p, q, r, a, b) = ({', '.join(point)})"
    if not applies_at(ts, pt):
        return False, [f"{why}; {ts.name} does not apply at the witness {where}"]
    n = count_solutions(ts, pt)
    if n != ts.bound:
        return False, [f"{why}; the witness {where} has {n} solutions, not {ts.bound}"]
    return True, [f"{why}; exactly {n} at {where}: the bound {ts.bound} is the maximum"]


def bounds_proof() -> tuple[bool, list[str]]:
    """bound_proof for every row, one log line each."""
    proofs = [(ts.name, bound_proof(ts)) for ts in rows()]
    return (all(pr[0] for _, pr in proofs),
            [f"{'ok  ' if pr[0] else 'FAIL'} {nm}: {pr[1][0]}" for nm, pr in proofs])


def check_table1_bounds():
    """Every row's bound is proven: at most deg_x(f) deg_y(g) distinct solutions, with f not 0 on the stratum.

    And the bound is equal to that maximum and attained: a stored exact witness point where the row applies
    has exactly `bound` distinct complex solutions of Zero(TS/T), counted exactly (count_solutions).
    """
    return bounds_proof()[0]
