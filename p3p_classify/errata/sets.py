"""Errata of the degenerate sets TS3..TS11 as printed: constants, y-equations, layout, missing equations.

Section 3 of docs/errata.md.
"""
from __future__ import annotations

import sympy as sp

from p3p_classify.errata.algebra import (P1, P2, T, a, b, divisible, fmt_point, p, q, r, reduce_chain, row,
                                         solve_at, solve_linear, x, y, zero)
from p3p_classify.errata.registry import erratum
from p3p_classify.errata.seed import S

@erratum("ts3_constant", "TS3's b-equation",
         "(-4p^2 + 4pqr + r^2p^2 + r^2q^2 - r^3pq - 4q^2) b + r^2 p^2 + 4p^2 - 4pqr",
         "... b + r^2 q^2 + 4p^2 - 4pqr = D b + (q r - 2 p)^2 with D = (r^2-4)(p^2 - pqr + q^2)")
def _ts3_constant(rep):
    D = T("D")
    rep.check("the printed coefficient of a and b is D = (r^2 - 4)(p^2 - p q r + q^2)",
              zero(sp.Poly(S("TS3_a"), a).coeff_monomial(a) - D))
    rep.check("printed a-equation = table TS3a = D a + (p r - 2 q)^2", zero(S("TS3_a") - T("TS3a")))
    corrected = S("TS3_b") - r**2 * p**2 + r**2 * q**2
    rep.check("printed b-equation with r^2 p^2 -> r^2 q^2 = table TS3b = D b + (q r - 2 p)^2",
              zero(corrected - T("TS3b")) and not zero(S("TS3_b") - T("TS3b")))
    rep.check("printed x-equation = table TS3x", zero(S("TS3_x") - T("TS3x")))
    chain = [(T("TS3y"), y), (T("TS3x"), x)]
    for label, beq in (("as printed", S("TS3_b")), ("corrected", T("TS3b"))):
        subs = {a: solve_linear(S("TS3_a"), a), b: solve_linear(beq, b)}
        rems = [reduce_chain(P, chain, subs) for P in (P1, P2)]
        rep.show(f"prem(p1, p2 | TS3) with the b-equation {label}", rems)
        if label == "as printed":
            rep.check("as printed, prem(p2) is not zero: the set does not reduce ES", rems[0] == 0 and rems[1] != 0)
        else:
            rep.check("corrected, both pseudo-remainders are zero", rems == [0, 0])
    rep.summary = "constant r^2 p^2 must be r^2 q^2; with it TS3 reduces ES to zero"


@erratum("ts3_y_equation", "TS3's y-equation b4 y - b5",
         "b4 = r^2 p^2 (r q^2 + p^2 r - 4 p q)(p^2 - pqr + r^2 + q^2 - 4), b5 = r^2 q [...][...]",
         "modulo TS3's x-equation b4 y - b5 is p r^3 I6^2 G (p y - q x): the project uses p y - q x (initial p);"
         " the printed initial b4 contains G, which T3 does not exclude")
def _ts3_y(rep):
    yeq = S("b4") * y - S("b5")
    red = sp.factor(sp.prem(sp.expand(yeq), T("TS3x"), x))
    rep.show("prem_x(b4 y - b5, TS3x)", red)
    I6, G = T("I6"), T("G")
    rep.check("prem_x(b4 y - b5, TS3x) = p r^3 I6^2 G (p y - q x)",
              zero(red - p * r**3 * I6**2 * G * (p * y - q * x)))
    rep.check("b4 = r^2 p^2 I6 G", zero(S("b4") - r**2 * p**2 * I6 * G))
    rep.check("table TS3 y-polynomial is p y - q x", zero(T("TS3y") - (p * y - q * x)) and row("TS3").chain[1] == "TS3y")
    K_on_M = sp.factor(T("K").subs({a: solve_linear(T("TS3a"), a), b: solve_linear(T("TS3b"), b)}))
    rep.show("K on the TS3 stratum", K_on_M)
    rep.check("K = -p r^2 (2p - q r) G / D there: on the TS3 stratum G = 0 forces K = 0 (the table sends those"
              " points to TS8/TS11), so the table never needs b4's factor G",
              sp.cancel(K_on_M + p * r**2 * (2 * p - q * r) * G / T("D")) == 0)
    rep.summary = "the printed y-equation is right but its initial carries G; p y - q x is used"


@erratum("ts5_x_equation", "TS5's x-equation q x - 1",
         "TS5 = {q x - 1, p y - 1, (p^2+q^2) a - q^2, (p^2+q^2) b - p^2, r}",
         "sound, but on its stratum TS4's quadratic is p^2 G (q x - 1)/(p^2+q^2): at G = 0 (coplanar rays) the"
         " solution set is a line, not one point; the project keeps TS5 (R, L) with TS15 carved out")
def _ts5(rep):
    subs = {r: 0, a: solve_linear(S("TS5_a"), a), b: solve_linear(S("TS5_b"), b)}
    rems = [reduce_chain(P, [(S("TS5_y"), y), (S("TS5_x"), x)], subs) for P in (P1, P2)]
    rep.check("prem(ES | TS5) = 0 (the printed set is sound)", rems == [0, 0])
    f = sp.factor(S("TS4_x").subs(subs))
    rep.show("TS4's x-equation on the TS5 stratum", f)
    rep.check("it is p^2 (q x - 1) G / (p^2 + q^2) (G = p^2 + q^2 - 4 at r = 0)",
              zero(sp.together(f - p**2 * (q * x - 1) * (p**2 + q**2 - 4) / (p**2 + q**2))))
    pt = ("6/5", "8/5", "0", "16/25", "9/25")           # r = 0, p^2 + q^2 = 4: a 3-4-5 triangle, coplanar rays
    res = solve_at(pt)
    rep.show(f"solve {fmt_point(pt)}: sets, curves", (res.triangular_sets, res.curves))
    rep.check("at p = 6/5, q = 8/5 (G = 0) the solutions form the line 4x + 3y - 5 (TS15), which contains the"
              " seed's single point (5/8, 5/6)", res.infinite and res.curves == ["4*x + 3*y - 5"]
              and 4 * sp.Rational(5, 8) + 3 * sp.Rational(5, 6) - 5 == 0)
    R0 = sp.factor(sp.together(T("R").subs(subs).subs(q, 0)))
    rep.show("R on the TS5 stratum at q = 0 (there a = 0, b = 1)", R0)
    rep.check("at q = 0, R = 4 - p^2: a nonzero constant where G = p^2 - 4 != 0, so the seed's q x - 1 = -1 (no"
              " solution) is right there", zero(R0 - (4 - p**2)))
    res0 = solve_at(("1/2", "0", "0", "0", "1"))
    res2 = solve_at(("2", "0", "0", "0", "1"))
    rep.show("solve 1/2 0 0 0 1 / solve 2 0 0 0 1: solutions, curves",
             ((res0.n_complex, res0.curves), (res2.n_complex, res2.curves)))
    rep.check("e.g. solve 1/2 0 0 0 1 has no solution; but at q = 0, p = 2 (G = 0) R = 0 identically and"
              " solve 2 0 0 0 1 has the line y = 1", res0.n_complex == 0 and not res0.infinite
              and res2.infinite and res2.curves == ["y - 1"])
    rep.summary = "TS5 misses the curve of solutions at G = 0 (also at q = 0, p = +-2); elsewhere q = 0 is harmless"


@erratum("ts6_ts7_layout", "the blocks printed as TS6 and TS7",
         "after TS5: an unlabelled block {qx-1, py-1, (p^4-2p^2q^2+q^4)a - ..., ..., (p^2+q^2) r - 4pq}; then"
         " {(p^2 q - 2pr)x - p^2 + r^2, py - 1, (...)b + ...} labelled (TS6), and the same block again labelled (TS7)",
         "the unlabelled block is TS6 (= TS3's stratum on I6 = 0); the twice-printed block is TS7 (see ts7_is_ts10)")
def _ts6(rep):
    rep.remark("the blocks labelled (TS6) and (TS7) are the same text: SEED['TS7_*'] transcribes both")
    r6 = solve_linear(S("TS6_r"), r)
    subs = {r: r6, a: solve_linear(S("TS6_a"), a), b: solve_linear(S("TS6_b"), b)}
    rems = [reduce_chain(P, [(S("TS6_y"), y), (S("TS6_x"), x)], subs) for P in (P1, P2)]
    rep.check("the unlabelled block reduces ES to zero", rems == [0, 0])
    rep.check("its last equation is I6 = r p^2 - 4 p q + r q^2 = 0", zero(S("TS6_r") - T("I6")))
    m = {a: solve_linear(T("TS3a"), a).subs(r, r6), b: solve_linear(T("TS3b"), b).subs(r, r6)}
    rep.check("its a-, b-equations are TS3's (table TS3a, TS3b) at r = 4pq/(p^2+q^2)",
              sp.cancel(m[a] - subs[a]) == 0 and sp.cancel(m[b] - subs[b]) == 0)
    ts = row("TS6")
    rep.check("table TS6 = (q x - 1, p y - 1) on TS3a = TS3b = I6 = 0", ts.chain == ("TS6x", "TS6y")
              and set(ts.zero) == {"TS3a", "TS3b", "I6"})
    rep.summary = "the unlabelled block is TS6 (as in the table); the TS6 label sits on a copy of TS7"


@erratum("ts7_is_ts10", "TS7",
         "TS7 = {(p^2 q - 2pr) x - p^2 + r^2, p y - 1, (4r^2 + p^2q^2 + p^4 - ...) b + 2pr^3q - ...} (no a-equation)",
         "every printed polynomial of TS7 is minus TS10's; the missing a-equation is TS10's; so TS7 = TS10 and the"
         " table has no separate TS7 row (the seed's C7 is empty)")
def _ts7(rep):
    D7 = sp.Poly(S("TS7_b"), b).coeff_monomial(b)
    D10 = sp.Poly(S("TS10_b"), b).coeff_monomial(b)
    rep.check("coefficient of b in TS7 = minus that in TS10", zero(D7 + D10))
    rep.check("TS7's b-equation = - TS10's b-equation", zero(S("TS7_b") + S("TS10_b")))
    rep.check("TS7's x-equation = - TS10's x-equation; y-equations equal", zero(S("TS7_x") + S("TS10_x"))
              and zero(S("TS7_y") - S("TS10_y")))
    rems = [reduce_chain(P, [(S("TS7_y"), y), (S("TS7_x"), x)], {b: solve_linear(S("TS7_b"), b)}) for P in (P1, P2)]
    rep.show("prem(p1, p2 | TS7 as printed, a free)", rems)
    rep.check("prem(p1) = p^2 (TS10's a-equation): the missing equation is TS10's a-equation",
              zero(rems[0] - p**2 * S("TS10_a")))
    rep.check("prem(p2) = 0", rems[1] == 0)
    rep.check("the table has no row TS7", row("TS7") is None)
    rep.summary = "TS7 = TS10 once TS10's a-equation is added; no separate row"


@erratum("ts8_linear_coefficient", "TS8's x-equation and its missing a-equation",
         "TS8 = {A2 x^2 + A1 x + A0, (p^2 - pqr + r^2) y + pq x - 2r x - 2p + qr}, A1 = (-q^2 r^3 p b + ... + q^4 b"
         " + ...); no a-equation",
         "A1 = q (p^2 - pqr + r^2)^2 - b (2p - qr)(p^2 r - pqr^2 + 2pq + r^3 - 4r) (the printed 'q^4 b' is 'q r^4 b');"
         " the missing a-equation is K = 0; the table's R8 restricted to K = 0 is b r^4 (A2 x^2 + A1 x + A0) / e^2,"
         " e = p^2 - pqr + r^2")
def _ts8(rep):
    e = p**2 - p * q * r + r**2
    A1 = q * e**2 - b * (2 * p - q * r) * (p**2 * r - p * q * r**2 + 2 * p * q + r**3 - 4 * r)
    rep.show("printed A1 - recovered A1", sp.factor(S("TS8_x1") - A1))
    rep.check("printed A1 - recovered A1 = b q^4 - b q r^4 (one garbled monomial)",
              zero(S("TS8_x1") - A1 - (b * q**4 - b * q * r**4)))
    f8 = S("TS8_x2") * x**2 + A1 * x + S("TS8_x0")
    aK = solve_linear(T("K"), a)
    ratio = sp.factor(sp.cancel(T("R8").subs(a, aK) / f8))
    rep.show("table R8 at K = 0, divided by the seed's quadratic (A1 recovered)", ratio)
    rep.check("= b r^4 / (p^2 - p q r + r^2)^2, free of x", sp.cancel(ratio - b * r**4 / e**2) == 0)
    chain = [(S("TS8_y"), y), (f8, x)]
    rems = [reduce_chain(P, chain, {a: aK}) for P in (P1, P2)]
    rep.check("on K = 0, prem(p1, p2 | TS8) = 0", rems == [0, 0])
    free = [reduce_chain(P, chain) for P in (P1, P2)]
    rep.show("prem(p1 | TS8) with a free", free[0])
    rep.check("with a free, prem(p1) is a multiple of K: the missing a-equation is K = 0",
              divisible(free[0], T("K"), a) and free[0] != 0)
    bad = [reduce_chain(P, [(S("TS8_y"), y), (S("TS8_x2") * x**2 + S("TS8_x1") * x + S("TS8_x0"), x)], {a: aK})
           for P in (P1, P2)]
    rep.check("with A1 as printed, the set does not reduce ES on K = 0", bad != [0, 0])
    rep.check("table TS8 lives on K = 0", row("TS8").zero == ("K",))
    rep.summary = "A1 recovered (one monomial garbled); TS8's missing equation is K = 0"


@erratum("ts9_y_equation", "TS9",
         "TS9 = {(-1+a+b) x^2 + (-qa+q) x - 1 + a - b, (-1+a+b) y^2 - 1 - a + q x a + b, p, r}; T9 = I0 I1",
         "sound; both initials are a + b - 1 and at p = r = 0 I1 = a0 = (a+b-1)^2, so a + b = 1 is left out (TS13"
         " covers it); the table uses p2 (initial -b) as the y-equation")
def _ts9(rep):
    rems = [reduce_chain(P, [(S("TS9_y"), y), (S("TS9_x"), x)], {p: 0, r: 0}) for P in (P1, P2)]
    rep.check("prem(ES | TS9) = 0 at p = r = 0", rems == [0, 0])
    rep.check("the x-equation is -Q (table)", zero(S("TS9_x") + T("Q")))
    rep.check("a0 = (a + b - 1)^2 at p = r = 0", zero(T("a0").subs({p: 0, r: 0}) - (a + b - 1) ** 2))
    rep.check("table TS9 = (Q, p2) on p = r = 0, a + b != 1; TS13 on a + b = 1",
              row("TS9").chain == ("Q", "p2") and "ab1" in row("TS9").nonzero and "ab1" in row("TS13").zero)
    rep.summary = "TS9 is right where it applies; a + b = 1 needs TS13"


@erratum("ts10_stratum", "TS10",
         "TS10 = {(2pr - p^2 q) x - r^2 + p^2, p y - 1, (...) a + p^2 q^2 - 4rpq + 4r^2, (...) b + ...}; T10 = I0 I1",
         "sound; its stratum lies in K = a0 = 0, so T10 = I0 I1 (I1 = a0) vanishes on all of it; the table's TS10"
         " is (R8, L) on K = a0 = 0, whose linear R8 has the seed's root")
def _ts10(rep):
    subs = {a: solve_linear(S("TS10_a"), a), b: solve_linear(S("TS10_b"), b)}
    rems = [reduce_chain(P, [(S("TS10_y"), y), (S("TS10_x"), x)], subs) for P in (P1, P2)]
    rep.check("prem(ES | TS10) = 0", rems == [0, 0])
    rep.check("K = 0 and a0 = 0 on TS10's stratum", sp.cancel(T("K").subs(subs)) == 0
              and sp.cancel(T("a0").subs(subs)) == 0)
    R8 = sp.Poly(sp.numer(sp.together(T("R8").subs(subs))), x)
    rep.show("degree of R8 there", R8.degree())
    rep.check("there R8 is linear with the seed's root x = (p^2 - r^2)/(p^2 q - 2 p r)",
              R8.degree() == 1 and sp.cancel(-R8.all_coeffs()[1] / R8.all_coeffs()[0]
                                             - (p**2 - r**2) / (p**2 * q - 2 * p * r)) == 0)
    L = sp.numer(sp.together(T("L").subs(subs)))
    red = sp.factor(sp.prem(sp.expand(L), sp.expand(S("TS10_x")), x))
    rep.check("and L gives the seed's y = 1/p", divisible(red, p * y - 1, y))
    rep.check("table TS10 = (R8, L) on K = a0 = 0", row("TS10").chain == ("R8", "L") and set(row("TS10").zero) == {"K", "a0"})
    rep.summary = "TS10 is right but its T10 vanishes identically (I1 = a0 = 0 there)"


@erratum("ts11_y_equation", "TS11",
         "TS11 = {r x - p, r x - p, (...) a + ..., (...) a + ..., (...) b + ...} (no y-equation); T11 = I0 I1",
         "TS11 = {r x - p, p2} on all of K = 0 (b r != 0): on x = p/r, b p1 + (1-a) p2 vanishes, so p1 and p2 are"
         " proportional there; p2 has initial -b != 0, p1 has initial 1 - a and vanishes identically at a = 1,"
         " p = +-r (where K = 0 automatically)")
def _ts11(rep):
    Lline = sp.expand(T("L").subs(x, p / r))
    rep.show("r^2 L(p/r, y)", sp.factor(r**2 * Lline))
    rep.check("r^2 L(p/r, y) = -K: on K = 0 the whole line x = p/r solves L", zero(r**2 * Lline + T("K")))
    p2l = sp.Poly(sp.expand(P2.subs(x, p / r)), y)
    p1l = sp.Poly(sp.expand(P1.subs(x, p / r)), y)
    rep.check("p2(p/r, y) has initial -b", zero(p2l.coeff_monomial(y**2) + b))
    rep.check("p1(p/r, y) has initial 1 - a", zero(p1l.coeff_monomial(y**2) - (1 - a)))
    rep.check("at a = 1, K = b (p^2 - r^2): K = 0 means p = +-r", zero(T("K").subs(a, 1) - b * (p**2 - r**2)))
    rep.check("at a = 1, p = r (or p = -r), p1(p/r, y) vanishes identically",
              sp.expand(P1.subs(x, p / r).subs({a: 1, p: r})) == 0 and sp.expand(P1.subs(x, p / r).subs({a: 1, p: -r})) == 0)
    pt = ("1", "1/2", "1", "1", "1/2")
    res = solve_at(pt)
    on_line = [pt_ for pt_ in res.points if "TS11" in pt_.sets]
    rep.show(f"solve {fmt_point(pt)}: sets, points from TS11, physical", (res.triangular_sets, len(on_line), len(res.solutions)))
    rep.check("at a = 1, p = r = 1 the line x = 1 carries solutions (from p2), which a y-equation taken from p1 misses",
              len(on_line) >= 1)
    rep.check("table TS11 = (xline, p2) on K = 0 with b, r != 0", row("TS11").chain == ("xline", "p2")
              and row("TS11").zero == ("K",))
    rep.summary = "TS11's y-equation must be p2 (or p1 only where a != 1); it applies on all of K = 0"

