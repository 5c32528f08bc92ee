"""Errata of the nondegeneracy conditions: the T_i as products of I0..I8, the reading of I6, and I0
(which is not the coplanarity condition).

Section 4 of docs/errata.md.
"""
from __future__ import annotations

import random

import sympy as sp

from p3p_classify.errata.algebra import T, a, b, fmt_point, p, q, r, solve_at, x, zero
from p3p_classify.errata.registry import erratum
from p3p_classify.errata.seed import SEED_T, S
from p3p_classify.errata.seed_cover import identically_vanishing_factors, seed_cover
from p3p_classify.research.strata import SAMPLERS
from p3p_classify.table.decomposition import TABLE

@erratum("ti_inconsistent", "the T_i do not hold together",
         "T4 = I0I2I4I6I7I8, T5 = I0I2I4I6I7, T7 = T8 = I0I2I3, T10 = T11 = I0I1 (I1 = a0, I2 = b0 = b K^2)",
         "K vanishes on the whole stratum of TS4, TS5, TS7 (= TS10) and TS8 (K = 0), whose T_i contain I2 = b K^2;"
         " a0 vanishes on the whole stratum of TS10/TS11, whose T_i contain I1 = a0; read literally these sets are"
         " empty.  The table's nonzero lists are re-derived instead")
def _ti(rep):
    bad = identically_vanishing_factors()
    for name, fs in bad.items():
        rep.show(f"{name}: factors of T vanishing on its whole stratum", fs or "-")
    expected = {"TS4": ["I2"], "TS5": ["I2"], "TS7": ["I2"], "TS8": ["I2"], "TS10": ["I1"], "TS11": ["I1"]}
    rep.check("exactly: TS4, TS5, TS7, TS8 lose I2 (K = 0 on them); TS10, TS11 lose I1 (a0 = 0 on them);"
              " TS1, TS2, TS3, TS6, TS9 keep all", {k: v for k, v in bad.items() if v} == expected)
    rep.check("K = (a + b - 1) p^2 at r = 0, so K = 0 on TS4's and TS5's a + b = 1", zero(T("K").subs(r, 0) - (a + b - 1) * p**2))
    rep.check("I4 = b2 occurs in T2..T6 but b2 is never printed", all("I4" in SEED_T[f"TS{i}"] for i in range(2, 7)))
    # literal reading: which seed sets are ever non-empty?  sample every table stratum
    rng = random.Random(11)
    seen = set()
    for sampler in SAMPLERS.values():
        for _ in range(6):
            seen.update(seed_cover(tuple(str(v) for v in sampler(rng)), "literal"))
    rep.show("seed sets that apply somewhere (literal T_i, 6 points on each sampler stratum)",
             sorted(seen, key=lambda s: int(s[2:])))
    rep.check("literally only TS1, TS2, TS3, TS6, TS9 can ever apply", seen <= {"TS1", "TS2", "TS3", "TS6", "TS9"})
    rep.summary = "six of the eleven T_i vanish identically on their own sets"


@erratum("i6_reading", "I6", "I6 = r p - 4 p q + r q^2",
         "I6 = r p^2 - 4 p q + r q^2 (the table's reading): r I6 is the initial of TS3's x-equation, I6 divides b4,"
         " and TS6's last equation is I6 = 0; the printed form does none of this")
def _i6(rep):
    I6, I6p = T("I6"), S("I6")
    rep.check("table I6 = r p^2 - 4 p q + r q^2", zero(I6 - (r * p**2 - 4 * p * q + r * q**2)))
    lc = sp.Poly(S("TS3_x"), x).coeff_monomial(x**2)
    rep.show("initial of TS3's x-equation", sp.factor(lc))
    rep.check("initial of TS3's x-equation = I5 I6 = r (r p^2 - 4 p q + r q^2), so T3 = I0 I2 I4 I5 I6 I7 holds it",
              zero(lc - r * I6))
    rep.check("the printed reading does not divide it", sp.rem(sp.expand(lc), I6p, q) != 0)
    rep.check("b4 = r^2 p^2 I6 G (I6 divides b4; the printed reading does not)",
              zero(S("b4") - r**2 * p**2 * I6 * T("G")) and sp.rem(S("b4"), I6p, q) != 0)
    rep.check("TS6's last equation (p^2 + q^2) r - 4 p q is I6: TS3 (I6 != 0) and TS6 (I6 = 0) split on it",
              zero(S("TS6_r") - I6) and not zero(S("TS6_r") - I6p))
    rep.summary = "I6 = r p^2 - 4pq + r q^2 (a square lost in the print)"


@erratum("i0_coplanarity", "I0 and coplanarity",
         "I0 = p^2 + q^2 + r^2 - pqr - 1 != 0 means 'O, A, B, C not coplanar'; T1..T11 all contain I0",
         "the rays are coplanar exactly when G = p^2 + q^2 + r^2 - pqr - 4 = 0 (Gram determinant = -G/4);"
         " I0 = G + 3; at I0 = 0 the system is ordinary (it has realizable scenes); the table uses neither as a"
         " condition, and G = 0 is where curves of solutions occur")
def _i0(rep):
    Gm = sp.Matrix([[1, r / 2, q / 2], [r / 2, 1, p / 2], [q / 2, p / 2, 1]])
    det = sp.expand(Gm.det())
    rep.show("det Gram(u_A, u_B, u_C)", sp.factor(det))
    rep.check("det Gram = -G/4 = (4 - p^2 - q^2 - r^2 + pqr)/4", zero(det + T("G") / 4))
    rep.check("I0 = G + 3 (the printed I0 is the table's I0)", zero(T("I0") - T("G") - 3) and zero(S("I0") - T("I0")))
    # a real scene on I0 = 0: u_A = (1,0,0), u_B = (0,1,0), u_C = (0,1/2,sqrt3/2), X = Y = Z = 1
    uA, uB, uC = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, sp.Rational(1, 2), sp.sqrt(3) / 2])
    pp, qq, rr = 2 * uB.dot(uC), 2 * uA.dot(uC), 2 * uA.dot(uB)
    AB2, BC2, AC2 = (uA - uB).dot(uA - uB), (uB - uC).dot(uB - uC), (uA - uC).dot(uA - uC)
    pt = (pp, qq, rr, sp.nsimplify(BC2 / AB2), sp.nsimplify(AC2 / AB2))
    rep.show("scene: unit rays (1,0,0), (0,1,0), (0,1/2,sqrt3/2), depths 1, 1, 1 -> (p, q, r, a, b)", pt)
    rep.check("its I0 = 0 while its Gram determinant is 3/4 > 0 (not coplanar)",
              T("I0").subs(dict(zip((p, q, r), pt[:3]))) == 0 and det.subs(dict(zip((p, q, r), pt[:3]))) == sp.Rational(3, 4))
    res = solve_at(tuple(str(v) for v in pt))
    true_pose = [s for s in res.solutions if s.x.rational == 1 and s.digits(20)[1] == "1"]
    rep.show(f"solve {fmt_point(pt)}: components, physical solutions", (res.components, len(res.solutions)))
    rep.check("the solver finds its true pose x = y = 1 (the seed's I0 != 0 would reject this scene)",
              len(true_pose) == 1 and res.realizable["realizable"])
    res2 = solve_at(("-1", "1", "1", "1", "1"))
    at = {p: -1, q: 1, r: 1}
    rep.show("solve -1 1 1 1 1: I0, G, curves", (T("I0").subs(at), T("G").subs(at), res2.curves))
    rep.check("at p = -1, q = r = 1, a = b = 1 (I0 = 3 != 0, G = 0) ES has the curve x - y - 1: infinitely many"
              " solutions, physical for y > 0", res2.infinite and res2.curves == ["x - y - 1"])
    rep.check("the table uses I0 in no stratum", not any("I0" in ts.zero + ts.nonzero for ts in TABLE))
    rep.summary = "I0 is not the coplanarity condition (G is); I0 = 0 excludes real scenes; I0 is dropped"

