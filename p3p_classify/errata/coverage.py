"""Errata of exclusivity and coverage: the components overlap on K = 0, and the strata of the added
sets TS12..TS19 have solutions that no seed set gives.

Section 5 of docs/errata.md.
"""
from __future__ import annotations

import sympy as sp

from p3p_classify.engine.classify import classify
from p3p_classify.errata.algebra import (P1, P2, T, a, b, fmt_point, p, q, r, rational, row, solve_at, solve_linear,
                                         x, y, zero)
from p3p_classify.errata.registry import erratum
from p3p_classify.errata.seed_cover import seed_cover
from p3p_classify.research.search import count_by_set
from p3p_classify.table.decomposition import ADDED

EXCLUSIVITY_WITNESS = ("1", "5/4", "1", "1", "7/9")   # realizable, K = 0 (data/physical_maxima.json, combinations)


@erratum("exclusivity", "the components are mutually incompatible",
         "'C_i and C_j (i != j) are mutually incompatible, so for given p, q, r, a, b only one component applies'",
         "false on K = 0 with b r != 0: the quadratic branch (TS8 or TS10) and the line x = p/r (TS11) apply"
         " together; the classifier reports [8, 10] (a0 != 0), [10] (a0 = 0: TS10 and TS11 are both C10) or [10, 15]"
         " (a curve); physical solutions can come from both.  Also TS16 + TS17/TS18 and TS3 + TS19 overlap")
def _exclusivity(rep):
    c = classify(1, 1, 2, 2, 1)
    rep.show("classify(1, 1, 2, 2, 1): K, components, sets", (c.values["K"], c.components, c.sets))
    rep.check("at p = q = 1, r = a = 2, b = 1 (K = 0) the classifier reports components [8, 10] (TS8, TS11)",
              c.values["K"] == 0 and c.components == [8, 10] and c.sets == ["TS8", "TS11"])
    ts8, ts11 = row("TS8"), row("TS11")
    rep.check("table: TS8's stratum (K = 0; b, r, a0 != 0) lies inside TS11's (K = 0; b, r != 0)",
              ts8.zero == ts11.zero and set(ts11.nonzero) <= set(ts8.nonzero))
    res = solve_at(EXCLUSIVITY_WITNESS)
    by = count_by_set(res)
    rep.show(f"solve {fmt_point(EXCLUSIVITY_WITNESS)}: components, physical by set, realizable",
             (res.components, by, res.realizable["realizable"]))
    rep.check("a realizable scene on K = 0 with 2 physical solutions from TS8 and 2 from TS11",
              res.realizable["realizable"] and by.get("TS8") == 2 and by.get("TS11") == 2 and len(res.solutions) == 4)
    # what the classifier reports on the rest of K = 0 (and on the other overlaps of the table)
    for pt, sets, comps, what in (
            (("3/2", 1, "1/2", "1/15", "49/60"), ["TS10", "TS11"], [10], "K = a0 = 0: two sets, one component C10"),
            ((-1, 1, 1, 1, 1), ["TS11", "TS15"], [10, 15], "R = 0 identically, r != 0: the line x = p/r and the curve"),
            ((1, 1, 0, "3/7", "4/7"), ["TS4"], [4], "K = 0 with r = 0: one set (TS4, TS5, TS9, TS13 or TS15)"),
            ((1, 2, 1, 1, 0), ["TS16", "TS17"], [14, 16], "b = 0, a = 1, q = 2, p = r: TS16 and the line x = 1")):
        c_ = classify(*pt)
        rep.show(f"classify{tuple(pt)}: sets, components", (c_.sets, c_.components))
        rep.check(f"{what}: the classifier reports {comps}", c_.sets == sets and c_.components == comps)
    c2 = classify(4, 3, "3/2", 0, 1)
    rep.show("classify(4, 3, 3/2, 0, 1) (p r = 2 q, a = 0, b = 1): sets", c2.sets)
    rep.check("the table's own TS3 and TS19 also overlap, on M and Z together (p r = 2 q, a = 0, b = 1; not realizable)",
              c2.sets == ["TS3", "TS19"])
    rep.summary = ("not exclusive on K = 0 with b r != 0: [8, 10], [10] or [10, 15] (and TS16 + TS17/TS18,"
                   " TS3 + TS19 overlap)")


def _added(rep, name, witness, generous_empty=True, curve=False):
    ts = row(name)
    rep.check(f"{name} is an added row of the table (component C{ts.component})", ts is not None and ts.provenance == ADDED)
    res = solve_at(witness)
    by = count_by_set(res)
    own = [pt for pt in res.points if name in pt.sets]
    rep.show(f"solve {fmt_point(witness)}: sets, solutions from {name}, physical by set, curves",
             (res.triangular_sets, len(own), by, res.curves))
    if curve:
        rep.check(f"{name} applies and ES has a curve of solutions there", name in res.triangular_sets and res.infinite)
    else:
        rep.check(f"{name} applies and contributes solutions ({len(own)}, {by.get(name, 0)} physical)",
                  name in res.triangular_sets and len(own) >= 1)
    lit, gen = seed_cover(witness, "literal"), seed_cover(witness, "generous")
    rep.show("seed sets that apply (T_i as printed)", lit or "none")
    rep.show("seed sets that apply (T_i without their identically vanishing factors)", gen or "none")
    rep.check("no seed set applies with the printed T_i", not lit)
    if generous_empty:
        rep.check("no seed set applies even with the identically vanishing factors dropped", not gen)
    return res, gen


@erratum("ts12_stratum", "the strata of a0 = a5 = 0",
         "TS2 needs I3 = a5 != 0 and TS3 covers a0 = a5 = 0 (its a-, b-equations); nothing else is printed",
         "a0 = a5 = 0 splits into M (TS3a = 0: TS3, TS6), Z (a = 0, b = 1: TS19), r = 0 & a + b = 1 (K = 0),"
         " and, where p r = 2 q, into p = q = 0 & a0 = 0 and r = +-2 & q = +-p & a0 = 0 (TS12); for |r| < 2"
         " TS12 is p = q = 0, a0 = 0")
def _ts12_stratum(rep):
    a5 = T("a5")
    c1, c0 = sp.Poly(a5, b).all_coeffs()
    rep.check("a5 is linear in b with coefficient 2q - p r", zero(c1 - (2 * q - p * r)))
    num = sp.factor(sp.numer(sp.together(T("a0").subs(b, -c0 / c1))))
    rep.show("numerator of a0 at b = b(a5 = 0)", num)
    rep.check("it is -a r^2 TS3a: components a = 0 (then b = 1: Z), r = 0 (then a + b = 1) and M",
              zero(num + a * r**2 * T("TS3a")))
    rep.check("on M, b(a5 = 0) agrees with TS3b", sp.cancel((-c0 / c1 - solve_linear(T("TS3b"), b))
                                                            .subs(a, solve_linear(T("TS3a"), a))) == 0)
    a5c = sp.factor(a5.subs(q, p * r / 2))
    rep.show("a5 at p r = 2 q", a5c)
    rep.check("at p r = 2 q, a5 = a p r (4 - r^2)/2 = a q (4 - r^2): a = 0, q = 0 (so p = 0 or r = 0) or r = +-2",
              zero(a5c - a * p * r * (4 - r**2) / 2))
    K_M = sp.factor(T("K").subs({a: solve_linear(T("TS3a"), a), b: solve_linear(T("TS3b"), b)}))
    rep.check("on M, K has the factor p: M-points with p = 0 have K = 0 (TS8/TS11), not TS12",
              sp.cancel(K_M.subs(p, 0)) == 0)
    rep.check("r = 0 with a + b = 1 has K = 0 (TS4, TS5)", zero(T("K").subs({r: 0, a: 1 - b})))
    rep.check("table TS12 = a0 = a5 = 0, b K != 0, unless TS3, TS6, TS19", set(row("TS12").zero) == {"a0", "a5"}
              and set(row("TS12").unless) == {"TS3", "TS6", "TS19"})
    rep.summary = "TS12 is p = q = 0 & a0 = 0 (plus r = +-2 & q = +-p & a0 = 0, not realizable)"


ADDED_WITNESSES = {
    "TS12": ("0", "0", "-1", "1", "1"),
    "TS13": ("0", "1/2", "0", "1/3", "2/3"),
    "TS14": ("1/2", "5/2", "1/3", "2", "0"),
    "TS15": ("-1", "1", "1", "1", "1"),
    "TS16": ("1/2", "5/2", "1/3", "1", "0"),
    "TS17": ("1", "2", "1", "1", "0"),
    "TS18": ("-1", "-2", "1", "1", "0"),
    "TS19": ("5/2", "1/2", "1/3", "0", "1"),
}


@erratum("added_ts12", "added set TS12 (p = q = 0, a0 = 0)",
         "(nothing: TS2 needs I3 = a5 != 0, TS3 and TS6 need I7 = p != 0, TS9 needs r = 0)",
         "TS12: the rest of a0 = a5 = 0 (see ts12_stratum), x from R (degree <= 2), y from Y1")
def _added12(rep):
    pt = ADDED_WITNESSES["TS12"]
    vals = {p: 0, q: 0, r: rational(pt[2]), a: rational(pt[3]), b: rational(pt[4])}
    rep.check("the witness has p = q = 0 and a0 = 0, a5 = 0", T("a0").subs(vals) == 0 and T("a5").subs(vals) == 0)
    rep.check("a5 vanishes identically at p = q = 0", zero(T("a5").subs({p: 0, q: 0})))
    _added(rep, "TS12", pt)
    rep.summary = "p = q = 0, a0 = 0 has solutions that no seed set gives"


@erratum("added_ts13", "added set TS13 (p = r = 0, a + b = 1)",
         "(nothing: TS9's initials a + b - 1 vanish and T9 contains I1 = a0 = (a+b-1)^2; TS4/TS5 need I7 = p != 0)",
         "TS13: x from Q (linear there), y from p2")
def _added13(rep):
    res, _ = _added(rep, "TS13", ADDED_WITNESSES["TS13"])
    rep.check("the witness has the physical solution x = 4", any(s.x.rational == 4 for s in res.solutions))
    rep.summary = "p = r = 0, a + b = 1 has solutions that no seed set gives"


@erratum("added_ts14", "added set TS14 (b = 0)",
         "(nothing: T1..T8 contain I2 = b0 = b K^2; TS9 needs p = r = 0; TS10/TS11 need their a-, b-equations)",
         "TS14: p2 = x^2 - q x + 1, y from p1 (quadratic, initial 1 - a)")
def _added14(rep):
    rep.check("at b = 0, p2 = x^2 - q x + 1", zero(P2.subs(b, 0) - (x**2 - q * x + 1)))
    _added(rep, "TS14", ADDED_WITNESSES["TS14"])
    rep.summary = "b = 0 (A = C) has solutions, some with x, y > 0, that no seed set gives"


@erratum("added_ts15", "added set TS15 (R identically 0: a curve)",
         "(nothing: every set is zero-dimensional and Table 1 bounds every component)",
         "TS15: where a0 = ... = a4 = 0 (forces K = 0 and G = 0) p1, p2 share a curve; y from L on it")
def _added15(rep):
    res, gen = _added(rep, "TS15", ADDED_WITNESSES["TS15"], generous_empty=False, curve=True)
    rep.check("the seed sets that apply even generously are zero-dimensional (TS10/TS11 here): they cannot give the curve",
              set(gen) <= {"TS8", "TS10", "TS11"})
    rep.summary = "curves of solutions occur (coplanar rays) and are outside the seed's decomposition"


@erratum("added_ts16", "added set TS16 (b = 0, a = 1)",
         "(nothing: as for TS14)",
         "TS16: p2 = x^2 - q x + 1, p1 = (r x - p) y + 1 - x^2 linear in y; TS14's initial 1 - a vanishes here")
def _added16(rep):
    rep.check("at b = 0, a = 1, p1 = (r x - p) y + 1 - x^2", zero(P1.subs({a: 1, b: 0}) - ((r * x - p) * y + 1 - x**2)))
    res, gen = _added(rep, "TS16", ADDED_WITNESSES["TS16"], generous_empty=False)
    rep.check("generously the seed's TS8 applies (K = 0 at a = 1, b = 0); its y-initial p^2 - pqr + r^2 is fine, but"
              " TS8's T8 needs I2 = b K^2 != 0, and the table's TS8 needs b != 0 (initial b (r x - p) of L)",
              set(gen) <= {"TS8"} and zero(T("K").subs({a: 1, b: 0})))
    rep.summary = "b = 0, a = 1 needs its own set"


@erratum("added_ts17", "added sets TS17, TS18 (b = 0, a = 1, q = +-2, p = +-r: a line)",
         "(nothing)", "TS17: the line x = 1 (q = 2, p = r); TS18: the line x = -1 (q = -2, p = -r)")
def _added17(rep):
    for name, (xv, qv, sgn) in (("TS17", (1, 2, 1)), ("TS18", (-1, -2, -1))):
        sub = {b: 0, a: 1, q: qv, p: sgn * r, x: xv}
        rep.check(f"{name}: p1 and p2 vanish on the whole line x = {xv}", zero(P1.subs(sub)) and zero(P2.subs(sub)))
        _added(rep, name, ADDED_WITNESSES[name], generous_empty=False, curve=True)
    rep.summary = "two lines of solutions outside the seed's decomposition (x = 1 physical for y > 0; x = -1 never)"


@erratum("added_ts19", "added set TS19 (a = 0, b = 1)",
         "(nothing: TS2 needs I3 = a5 != 0 but a5 = 0 here; TS3 needs p r = 2 q at a = 0)",
         "TS19: the component Z of a0 = a5 = 0; x from R (degree <= 2), y from Y1")
def _added19(rep):
    rep.check("a0 = a5 = 0 at a = 0, b = 1", zero(T("a0").subs({a: 0, b: 1})) and zero(T("a5").subs({a: 0, b: 1})))
    _added(rep, "TS19", ADDED_WITNESSES["TS19"])
    rep.summary = "a = 0, b = 1 (B = C) has solutions that no seed set gives"

