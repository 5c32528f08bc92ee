"""Errata of Table 1: its bounds count complex solutions; the physical maxima (proven here, or found by
the search in :mod:`p3p_classify.research.search`, stored in ``p3p_classify/data/physical_maxima.json``).

Section 6 of docs/errata.md.
"""
from __future__ import annotations

import sympy as sp

from p3p_classify.errata.algebra import P1, P2, T, a, b, fmt_point, p, q, r, row, solve_at, x, y, zero
from p3p_classify.errata.coverage import ADDED_WITNESSES
from p3p_classify.errata.registry import erratum
from p3p_classify.errata.seed import SEED_TABLE1
from p3p_classify.research.search import check_witnesses, count_by_set, load_physical_maxima
from p3p_classify.table.decomposition import ADDED, TABLE

@erratum("physical_ts4", "physical maximum of TS4 (r = 0, a + b = 1)", "Table 1: C4 has at most 2 solutions",
         "at most 2 complex, at most 1 physical (proof by Vieta's formulas, below)")
def _phys4(rep):
    f = sp.Poly(T("TS4x"), x)
    c2, c1, c0 = f.all_coeffs()
    Ssum, Pprod = sp.cancel(-c1 / c2), sp.cancel(c0 / c2)
    rep.show("x1 + x2, x1 x2", (sp.factor(Ssum), sp.factor(Pprod)))
    rep.check("x1 + x2 = q x1 x2 (S = q P)", sp.cancel(Ssum - q * Pprod) == 0)
    # y_i = (2 - q x_i)/p from TS4's y-equation: p^2 y1 y2 = 4 - 2 q S + q^2 P, with S = q P
    x1, x2, Sy, Pp = sp.symbols("x1 x2 S P")
    prod = sp.expand((2 - q * x1) * (2 - q * x2)).subs(x1 * x2, Pp)
    prod = sp.expand(prod.subs(x1, Sy - x2)).subs(Sy, q * Pp)
    rep.show("p^2 y1 y2 with S = q P", sp.expand(prod))
    rep.check("p^2 y1 y2 = 4 - q^2 P", zero(prod - (4 - q**2 * Pp)))
    disc = sp.expand((q * Pp) ** 2 - 4 * Pp)
    rep.check("discriminant (x1 - x2)^2 = S^2 - 4P = P (q^2 P - 4)", zero(disc - Pp * (q**2 * Pp - 4)))
    rep.say("  two distinct real x > 0 need P > 0 and P (q^2 P - 4) > 0, i.e. q^2 P > 4; then p^2 y1 y2 < 0,")
    rep.say("  so y1, y2 have opposite signs: at most one solution has x > 0 and y > 0.")
    rep.check("table TS4 chain is (TS4x, TS4y = p y + q x - 2)", row("TS4").chain == ("TS4x", "TS4y")
              and zero(T("TS4y") - (p * y + q * x - 2)))
    rep.summary = "TS4: physical maximum 1 (proven), Table 1 says 2"


@erratum("physical_ts3", "physical maximum of TS3", "Table 1: C3 has at most 2 solutions",
         "2, attained: x1 + x2 = q x1 x2 and y = q x / p, so both can be positive (p = q = 1, r = 1/4)")
def _phys3(rep):
    c2, c1, c0 = sp.Poly(T("TS3x"), x).all_coeffs()
    rep.check("x1 + x2 = q x1 x2", sp.cancel(-c1 / c2 - q * c0 / c2) == 0)
    pt = ("1", "1", "1/4", "4/9", "4/9")
    res = solve_at(pt)
    rep.show(f"solve {fmt_point(pt)}: sets, physical", (res.triangular_sets, [s.digits(6) for s in res.solutions]))
    rep.check("2 physical solutions from TS3 at a realizable scene", res.triangular_sets == ["TS3"]
              and len(res.solutions) == 2 and res.realizable["realizable"])
    rep.summary = "TS3: physical maximum 2 = Table 1 (attained)"


@erratum("physical_symmetry", "physical maxima of TS9, TS13 and TS12 (sign symmetry)",
         "Table 1: C9 has at most 4 solutions (TS13, TS12 are not in the seed)",
         "p = r = 0: ES is even in y, so TS9 has at most 2 and TS13 at most 1 physical solution;"
         " p = q = 0: ES is invariant under (x, y) -> (-x, -y), so TS12 (|r| < 2) has at most 1")
def _phys_sym(rep):
    e = {p: 0, r: 0}
    rep.check("p = r = 0: p1(x, -y) = p1(x, y) and p2(x, -y) = p2(x, y)",
              zero(P1.subs(e) - P1.subs(e).subs(y, -y)) and zero(P2.subs(e) - P2.subs(e).subs(y, -y)))
    rep.say("  so the solutions of TS9 (at most 4) and TS13 (at most 2) come in pairs (x, y), (x, -y) with y != 0")
    rep.say("  (y = 0 points are not physical): TS9 <= 2, TS13 <= 1 physical.")
    e = {p: 0, q: 0}
    sym = {x: -x, y: -y}
    rep.check("p = q = 0: p_i(-x, -y) = p_i(x, y)", zero(P1.subs(e) - P1.subs(e).subs(sym, simultaneous=True))
              and zero(P2.subs(e) - P2.subs(e).subs(sym, simultaneous=True)))
    rep.check("(0, 0) never solves ES (p1(0, 0) = 1)", P1.subs({x: 0, y: 0}) == 1)
    rep.say("  so TS12's solutions at p = q = 0 (at most 2) pair off as (x, y), (-x, -y): at most 1 physical.")
    for name, bound, wit in (("TS9", 2, ("0", "13/16", "0", "8", "46/7")), ("TS13", 1, ADDED_WITNESSES["TS13"]),
                             ("TS12", 1, ADDED_WITNESSES["TS12"])):
        res = solve_at(wit)
        k = count_by_set(res).get(name, 0)
        rep.show(f"solve {fmt_point(wit)}: physical from {name}", k)
        rep.check(f"{name}: {bound} physical attained", k == bound)
    rep.summary = "TS9: 2, TS13: 1, TS12 (|r| < 2): 1 -- proven and attained"


@erratum("physical_ts12", "physical maximum of TS12", "(TS12 is not in the seed)",
         "at most 1: on p = q = 0 by the (x, y) -> (-x, -y) symmetry (physical_symmetry); on the non-realizable"
         " part r = +-2, q = +-p every solution has y = +-x, so v = (x -+ y)^2 = 0 or y = -x: none is physical")
def _phys12(rep):
    # exact for every p, a, b (not only for generic values): the ideal (p1, p2, a0) at r = 2s, q = s p, saturated
    # by b K (y - s x), is the unit ideal -- so at every point of that stratum with b K != 0 (TS12 needs both),
    # every solution has y = s x.  (A lex basis over Q(p, m) would only show this for generic p, m.)
    t = sp.Symbol("t_sat")
    for s in (1, -1):
        sub = {r: 2 * s, q: s * p}
        f1, f2, a0_, K_ = (sp.expand(e.subs(sub)) for e in (P1, P2, T("a0"), T("K")))
        rep.check(f"a5 = 0 identically at r = {2 * s}, q = {s}p (TS12's part where p r = 2q, r = {2 * s})",
                  zero(T("a5").subs(sub)))
        G = sp.groebner([f1, f2, a0_, 1 - t * b * K_ * (y - s * x)], t, x, y, a, b, p, order="grevlex")
        rep.show(f"Groebner basis of (p1, p2, a0) : (b K (y - {s}x))^oo at r = {2 * s}, q = {s}p", G.exprs)
        rep.check(f"it is (1): every solution there with b K != 0 has y = {s}x", G.exprs == [1])
    rep.check("r = 2: v = x^2 + y^2 - 2xy = (x - y)^2 = 0 at y = x; r = -2: y = -x, so x, y > 0 is impossible",
              zero((x**2 + y**2 - 2 * x * y).subs(y, x)))
    res = solve_at(ADDED_WITNESSES["TS12"])
    rep.check("1 physical solution attained (p = q = 0, r = -1, a = b = 1)", count_by_set(res).get("TS12") == 1)
    rep.summary = "TS12: physical maximum 1 (proven, attained), Table-style bound 2"


@erratum("physical_nonreal", "physical solutions on b = 0 and a = 0",
         "(not in the seed)", "b = 0 and |q| < 2: x^2 - q x + 1 has no real root; a = 0 and |p| < 2:"
         " y^2 - p y + 1 has no real root; so TS14, TS16, TS17, TS18 (b = 0) and TS19 (a = 0) have no real"
         " solution at all for angle parameters |p|, |q| < 2 (and a = 0 or b = 0 is no real triangle anyway)")
def _phys_nonreal(rep):
    rep.check("b = 0: p2 = x^2 - q x + 1 with discriminant q^2 - 4", zero(P2.subs(b, 0) - (x**2 - q * x + 1))
              and zero(sp.discriminant(x**2 - q * x + 1, x) - (q**2 - 4)))
    rep.check("a = 0: p1 = y^2 - p y + 1 with discriminant p^2 - 4", zero(P1.subs(a, 0) - (y**2 - p * y + 1)))
    for name in ("TS14", "TS16", "TS17", "TS18"):
        rep.check(f"{name} lies on b = 0", "b" in row(name).zero)
    rep.check("TS19 lies on a = 0", "a" in row("TS19").zero)
    res = solve_at(("1/2", "3/2", "1/3", "2", "0"))
    rep.check("e.g. solve 1/2 3/2 1/3 2 0 (b = 0, |q| < 2): no real solution", res.n_real == 0)
    rep.summary = "0 physical solutions for |p|, |q| < 2; outside that range the search maxima apply"


def _data_or_none():
    try:
        return load_physical_maxima()
    except FileNotFoundError:
        return None


# physical maxima proven in the errata above (set -> (value, erratum, scope))
PROVEN = {"TS3": (2, "physical_ts3", "all"), "TS4": (1, "physical_ts4", "all"),
          "TS9": (2, "physical_symmetry", "all"), "TS13": (1, "physical_symmetry", "all"),
          "TS12": (1, "physical_ts12", "all"), "TS14": (0, "physical_nonreal", "|q| < 2"),
          "TS16": (0, "physical_nonreal", "|q| < 2"), "TS19": (0, "physical_nonreal", "|p| < 2")}


@erratum("table1", "Table 1 bounds against physical maxima (from data/physical_maxima.json)",
         "Table 1: maximum numbers of solutions C1..C10 = 4, 3, 2, 2, 1, 1, 1, 2, 4, 3",
         "the bounds count complex solutions of a set; the physical maximum (x, y > 0, v > 0) is lower for"
         " TS4, TS9, TS13, TS12 (proven) and 0 on b = 0 or a = 0 for |p|, |q| < 2; elsewhere it equals the bound (attained)")
def _table1(rep):
    data = _data_or_none()
    rep.check("data/physical_maxima.json exists", data is not None)
    if data is None:
        rep.summary = "run the search first"
        return
    rep.say(f"  search: {data['points_evaluated']} points, seed {data['seed']}, {data['command']}")
    rows = []
    rep.say(f"  {'set':5s} {'C':>3s} {'seed T1':>7s} {'bound':>5s} {'max complex':>11s} {'max phys':>8s}"
            f" {'realizable':>10s}  status")
    for ts in TABLE:
        s = data["sets"].get(ts.name, {})
        seed_b = SEED_TABLE1.get(ts.component) if ts.provenance != ADDED else None
        mp, mr, mc = s.get("max_physical", -1), s.get("max_physical_realizable", -1), s.get("max_complex", -1)
        proof = PROVEN.get(ts.name)
        if ts.bound is None:
            status = "curve: infinitely many solutions (see added_ts15, added_ts17)"
        elif proof and proof[2] == "all":
            status = f"= {proof[0]} proven ({proof[1]})"
        elif mp == ts.bound:
            status = "= bound (attained)"
        else:
            status = f">= {mp} (search lower bound)"
        if proof and proof[2] != "all":
            status += f"; = {proof[0]} for {proof[2]} ({proof[1]})"
        rep.say(f"  {ts.name:5s} {ts.component:3d} {str(seed_b):>7s} {str(ts.bound):>5s} {mc:11d} {mp:8d} {mr:10d}  {status}")
        rows.append((ts, mp, mc, proof))
    rep.say("  (max phys / realizable: -1 = no such point; a maximum equal to the bound is exact, since the bound")
    rep.say("   counts all distinct complex solutions of the set)")
    for ts, mp, mc, proof in rows:
        if ts.bound is not None:
            rep.check(f"{ts.name}: physical max found {mp} <= bound {ts.bound} and complex max found {mc} = bound",
                      0 <= mp <= ts.bound and mc == ts.bound)
        if proof and proof[2] == "all":
            rep.check(f"{ts.name}: search agrees with the proof ({proof[0]})", mp == proof[0])
    problems = check_witnesses(data)
    for pr_ in problems:
        rep.say("  " + pr_)
    rep.check("every stored witness re-solves to its stored count", not problems)
    rep.summary = "Table 1 is a bound on complex solutions; see the table above for physical maxima"

