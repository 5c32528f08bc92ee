"""The case split (``check_case_split``): at every parameter point some set applies, after all carve-outs.

:data:`CASE_TREE` splits the parameter space on the table's conditions; below each of its
leaves the proof refines automatically, splitting on every condition of a row that meets the
leaf only in part, until every row either holds on the whole piece or nowhere on it (each
decided by exact elimination, :class:`~p3p_classify.derive.kernel.Stratum`).  On each piece the
rows that apply are those that hold and none of whose ``unless`` rows holds -- the rule
:func:`p3p_classify.engine.classify.applying_sets` uses -- and their shares (see
:data:`~p3p_classify.derive.completeness.SHARE`) must together be every solution.  Each
``complete:TSn`` then proves its row gives every solution in its share.

The proof first checks that the table can be read that way: every condition a row names is in
``CONDITIONS`` (the classifier evaluates only those) and is a parameter-only polynomial, every
``unless`` names another row, and every chain entry is a polynomial of the table.
"""
from __future__ import annotations

from p3p_classify.errors import InternalError
from p3p_classify.derive.completeness import ALL, OFF_LINE, ON_LINE, SHARE
from p3p_classify.derive.identities import b0_lines, check_b_zero
from p3p_classify.derive.kernel import FREE, GEN, Stratum, condition, deg, rows
from p3p_classify.table import decomposition as table

__all__ = ["CASE_TREE", "EMPTY", "case_split_proof", "case_split_pieces", "check_case_split", "table_problems"]

EMPTY = "no parameter point"
# A node is (condition, subtree where it vanishes, subtree where it does not); a leaf is None (refined
# automatically) or EMPTY (the conditions contradict each other: proven by Stratum).
CASE_TREE = ("b",
             ("am1", None, None),
             ("K",
              ("r",
               ("p", ("ab1", None, None),
                     ("ab1", ("I8", None, None), EMPTY)),      # r = 0: K = (a + b - 1) p^2
               ("a0", None, None)),
              ("a0", ("a5", None, None), None)))

_MAX_DEPTH = 14
HOLDS, FAILS = True, False


def table_problems() -> list[str]:
    """What makes the table unreadable to the classifier, in words (empty when there is nothing)."""
    out, names = [], [ts.name for ts in rows()]
    polys = table.POLYNOMIALS
    for n in sorted({n for n in names if names.count(n) > 1}):
        out.append(f"two rows are called {n}")
    for c in table.CONDITIONS:
        if c not in table.PARAMETERS and c not in polys:
            out.append(f"CONDITIONS names {c}, which POLYNOMIALS does not define")
        elif c not in table.PARAMETERS and (deg(condition(c), "x") > 0 or deg(condition(c), "y") > 0):
            out.append(f"CONDITIONS names {c}, which depends on x or y: not a parameter condition")
    for ts in rows():
        for kind, conds in (("zero", ts.zero), ("nonzero", ts.nonzero)):
            for c in conds:
                if c not in table.CONDITIONS:
                    out.append(f"{ts.name}'s {kind} condition {c} is not in CONDITIONS: the classifier never "
                               f"evaluates it (it would read it as never 0)")
        for u in ts.unless:
            if u == ts.name or u not in names:
                out.append(f"{ts.name} is carved out by {u}, which is {'itself' if u == ts.name else 'no row'}")
        for f in ts.chain:
            if f != FREE and f not in polys:
                out.append(f"{ts.name}'s chain names {f}, which POLYNOMIALS does not define")
    return out


def _leaves(node, zeros=(), nonzero=()):
    if node is None or node == EMPTY:
        yield list(zeros), list(nonzero), node
        return
    cond, if_zero, if_nonzero = node
    yield from _leaves(if_zero, zeros + (cond,), nonzero)
    yield from _leaves(if_nonzero, zeros, nonzero + (cond,))


_STRATA: dict = {}


def _stratum(zeros, nonzero):
    """Stratum of named conditions, remembered for one run of the proof (the same piece recurs for every row)."""
    key = (frozenset(zeros), frozenset(nonzero))
    if key not in _STRATA:
        _STRATA[key] = Stratum([condition(c) for c in zeros], [condition(c) for c in nonzero])
    return _STRATA[key]


def _status(ts, zeros, nonzero, st):
    """HOLDS on the whole piece, FAILS on all of it, or the name of a condition to split on."""
    if any(c in nonzero for c in ts.zero) or any(c in zeros for c in ts.nonzero):
        return FAILS
    undecided = [c for c in ts.zero if c not in zeros and st.vanishes(condition(c)) is not True]
    undecided += [c for c in ts.nonzero if c not in nonzero and not st.nonzero_here(condition(c))]
    if not undecided:
        return HOLDS
    if _stratum(zeros + list(ts.zero), nonzero + list(ts.nonzero)).empty:
        return FAILS
    return undecided[0]


def _no_solution_on_line(zeros, nonzero, st) -> str | None:
    """Why no solution of ES has r x = p anywhere on the piece (None if that is not proven)."""
    g = GEN
    declared_zero = [condition(c) for c in zeros]
    declared_nonzero = [condition(c) for c in nonzero]

    def is_zero(f):
        return f in declared_zero or -f in declared_zero or st.vanishes(f) is True

    def is_nonzero(f):
        return f in declared_nonzero or -f in declared_nonzero or st.nonzero_here(f)

    if is_zero(g["r"]) and is_nonzero(g["p"]):
        return "r = 0, p != 0: no solution has r x = p"
    if is_zero(g["b"]) and is_zero(g["a"] - 1) and check_b_zero():
        ok, Jp, Jm = b0_lines()       # at b = 0, a = 1 such a solution lies on the line x = 1 or x = -1
        if ok and all(Stratum(declared_zero + [j for j in J if deg(j, "x") <= 0], declared_nonzero).empty
                      for J in (Jp, Jm)):
            return "b = 0, a = 1 off the lines x = +-1 (b0_lines): no solution has r x = p"
    return None


def _settle(zeros, nonzero, log, used, depth=0, pieces=None) -> bool:
    """Refine the piece until every row is decided on it; then check that the applying rows cover it."""
    where = ", ".join([f"{c} = 0" for c in zeros] + [f"{c} != 0" for c in nonzero]) or "everywhere"
    st = _stratum(zeros, nonzero)
    if st.empty:
        return True
    holds = []
    for ts in rows():
        s = _status(ts, zeros, nonzero, st)
        if s is FAILS:
            continue
        if s is not HOLDS:
            if depth >= _MAX_DEPTH:
                log.append(f"FAIL {where}: gave up (too many splits), {ts.name} still undecided on {s}")
                return False
            return (_settle(zeros + [s], nonzero, log, used, depth + 1, pieces)
                    & _settle(zeros, nonzero + [s], log, used, depth + 1, pieces))
        holds.append(ts)
    held = {ts.name for ts in holds}
    applying = [ts for ts in holds if not any(u in held for u in ts.unless)]
    carved = [f"{ts.name} carved out by {', '.join(u for u in ts.unless if u in held)}"
              for ts in holds if ts not in applying]
    used.update(ts.name for ts in applying)
    shares = {SHARE.get(ts.name, ALL) for ts in applying}
    said = ", ".join(f"{ts.name} ({SHARE.get(ts.name, ALL)})" for ts in applying) or "no set"
    said += "".join(f"; {c}" for c in carved)
    if ALL in shares:
        good, why = True, ""
    elif OFF_LINE in shares and ON_LINE in shares:
        good, why = True, ""
    elif OFF_LINE in shares:
        why = _no_solution_on_line(zeros, nonzero, st)
        good = why is not None
        why = f" [{why}]" if good else " -- the solutions with r x = p are given by no set"
    else:
        good, why = False, (" -- no set applies after the carve-outs" if not applying
                            else " -- the solutions with r x != p are given by no set")
    log.append(f"{'ok  ' if good else 'FAIL'} {where}: {said}{why}")
    if pieces is not None:
        pieces.append((tuple(zeros), tuple(nonzero), tuple(ts.name for ts in applying)))
    return good


def case_split_proof(pieces: list | None = None) -> tuple[bool, list[str]]:
    """Walk CASE_TREE and refine each leaf: every piece is empty or covered by the sets that apply there.

    ``pieces``, if given, receives (zero conditions, nonzero conditions, applying rows) for every final piece
    not proven empty (the pieces partition the parameter space: each point lies on exactly one)."""
    problems = table_problems()
    if problems:
        return False, [f"FAIL {p}" for p in problems]
    log, ok, used = [], True, set()
    _STRATA.clear()
    for zeros, nonzero, leaf in _leaves(CASE_TREE):
        if leaf == EMPTY:
            empty = _stratum(zeros, nonzero).empty
            where = ", ".join([f"{c} = 0" for c in zeros] + [f"{c} != 0" for c in nonzero])
            log.append(f"{'ok  ' if empty else 'FAIL'} {where}: {EMPTY}")
            ok &= empty
            continue
        ok &= _settle(zeros, nonzero, log, used, pieces=pieces)
    _STRATA.clear()
    for ts in rows():
        if ts.name not in used:
            log.append(f"FAIL {ts.name} applies on no piece of the case split")
            ok = False
    return bool(ok), log


def case_split_pieces() -> list[tuple]:
    """The final pieces of the case split not proven empty: (zero conditions, nonzero conditions, applying
    rows), in the proof's order.  Raises InternalError when the case split itself does not hold."""
    pieces: list = []
    ok, log = case_split_proof(pieces)
    if not ok:
        raise InternalError("the case split does not hold: " + "; ".join(x for x in log if x.startswith("FAIL")))
    return pieces


def check_case_split():
    """Every parameter point is covered: the case tree over b, K, r, p, a + b - 1, I8, a0, a5 reaches every point,
    and below each leaf the proof splits on the rows' own conditions until each row holds on all of a piece or on
    none of it; on each piece the rows that apply (they hold, and no row in their `unless` list holds) have shares
    that together are all solutions.  The leaf r = 0, p != 0, a + b != 1 of K = 0 is empty (K = (a+b-1) p^2 at
    r = 0).  Every condition a row names must be in CONDITIONS and free of x, y; every `unless` must name a row.
    """
    return case_split_proof()[0]
