"""Errata of the formulas: the problem statement (law of cosines, ES) and the main branch TS1 (the
quartic's coefficients a0..a8, b0, b1), the combination b p1 + (1-a) p2 and TS2's y-equation.

Sections 1 and 2 of docs/errata.md.
"""
from __future__ import annotations

import re

import sympy as sp

from p3p_classify.errata.algebra import P1, P2, T, a, b, p, q, r, resultant, row, x, y, zero
from p3p_classify.errata.registry import erratum
from p3p_classify.errata.seed import SEED, S


# ================================================================================================
# 1. The problem statement
# ================================================================================================
@erratum("law_of_cosines", "law of cosines and the v-system",
         "Y^2+Z^2-YZp-a'^2, X^2+Z^2-XZp-b'^2, X^2+Y^2-XYp-c'^2; then x^2+y^2-xvr-v = 0",
         "X^2+Z^2-XZq-b'^2 and X^2+Y^2-XYr-c'^2 (beta = angle AOC, gamma = angle AOB); x^2+y^2-xyr-v = 0")
def _law_of_cosines(rep):
    X, Y, Z, A, B, C, v = sp.symbols("X Y Z A B C v")
    # |X u_A - Z u_C|^2 = X^2 + Z^2 - 2 X Z (u_A . u_C) with u_A . u_C = cos(beta) = q/2, etc.
    dots = {"BC": p / 2, "AC": q / 2, "AB": r / 2}
    right = [Y**2 + Z**2 - 2 * Y * Z * dots["BC"] - A**2, X**2 + Z**2 - 2 * X * Z * dots["AC"] - B**2,
             X**2 + Y**2 - 2 * X * Y * dots["AB"] - C**2]
    printed = [S("loc1"), S("loc2"), S("loc3")]
    rep.say("|P - Q|^2 = |P|^2 + |Q|^2 - 2 |P||Q| cos(angle POQ), with 2cos(BOC) = p, 2cos(AOC) = q, 2cos(AOB) = r")
    for i, (pr_, ri) in enumerate(zip(printed, right), 1):
        rep.show(f"printed - right (equation {i})", sp.factor(pr_ - sp.expand(ri)))
    rep.check("the first equation is printed right", zero(printed[0] - right[0]))
    rep.check("the second and third are not (p printed for q and r)",
              not zero(printed[1] - right[1]) and not zero(printed[2] - right[2]))
    # substitute X = xZ, Y = yZ, c'^2 = v Z^2, a'^2 = a v Z^2, b'^2 = b v Z^2 and divide by Z^2
    sub = {X: x * Z, Y: y * Z, C: sp.sqrt(v) * Z, A: sp.sqrt(a * v) * Z, B: sp.sqrt(b * v) * Z}
    vs = [sp.expand(sp.expand(e.subs(sub)) / Z**2) for e in right]
    rep.show("v-system", vs)
    rep.check("third v-equation is x^2 + y^2 - x y r - v (seed prints 'xvr')",
              zero(vs[2] - (x**2 + y**2 - x * y * r - v)) and not zero(vs[2] - S("v3")))
    vv = sp.solve(vs[2], v)[0]
    es = [sp.expand(vs[0].subs(v, vv)), sp.expand(vs[1].subs(v, vv))]
    rep.check("eliminating v gives ES = {p1, p2} exactly", zero(es[0] - P1) and zero(es[1] - P2))
    rep.check("the table's p1, p2 are ES", zero(T("p1") - P1) and zero(T("p2") - P2))
    v_printed = sp.solve(S("v3"), v)[0]
    rep.show("with the printed 'xvr': v", v_printed)
    rep.check("with the printed 'xvr' the first equation does not become p1",
              not zero(sp.numer(sp.together(vs[0].subs(v, v_printed))) - P1 * (1 + r * x)))
    # v > 0 for |r| < 2: the quadratic form x^2 - r x y + y^2 has discriminant r^2 - 4
    disc = sp.discriminant(x**2 - r * x + 1, x)
    rep.show("discriminant of x^2 - r x y + y^2 (in x/y)", disc)
    rep.check("v = x^2 + y^2 - r x y > 0 for (x, y) != 0 exactly when r^2 < 4 (the seed's remark is right)",
              zero(disc - (r**2 - 4)))
    rep.summary = "the second and third laws of cosines print p for q and r; 'xvr' should be 'xyr'; ES itself is right"


# ================================================================================================
# 2. The main branch: coefficients of the quartic and the y-equation
# ================================================================================================
@erratum("a0", "leading coefficient a0 of the quartic",
         "a0 = -2b + b^2 + a^2 + 1 - b r^2 q + 2ba - 2a",
         "a0 = a^2 - a b r^2 + 2ab - 2a + b^2 - 2b + 1 = (a+b-1)^2 - a b r^2 (the term is -a b r^2, not -b r^2 q)")
def _a0(rep):
    R = resultant()
    rep.say("R = Res_y(p1, p2) = a0 x^4 + ... + a4, computed from ES")
    lc = sp.expand(R.all_coeffs()[0])
    rep.show("lc_x(R)", lc)
    rep.show("seed a0 - lc_x(R)", sp.factor(S("a0") - lc))
    rep.check("lc_x(R) = table a0", zero(lc - T("a0")))
    rep.check("table a0 = (a+b-1)^2 - a b r^2", zero(T("a0") - ((a + b - 1) ** 2 - a * b * r**2)))
    rep.check("seed a0 differs from lc_x(R) by exactly -b r^2 q + a b r^2", zero(S("a0") - lc - (-b * r**2 * q + a * b * r**2)))
    rep.check("the seed's own TS2 prints the right a0 (its third polynomial)", zero(S("TS2_a") - lc))
    rep.summary = "the printed a0 has -b r^2 q where -a b r^2 belongs; TS2's third polynomial shows the right a0"


@erratum("a1", "coefficient a1 of the quartic",
         "a1 = ... + b^2 r p (last term)", "a1 = ... - b^2 r p: the sign of the b^2 r p term is wrong")
def _a1(rep):
    c = sp.expand(resultant().all_coeffs()[1])
    rep.show("coefficient of x^3 in R", c)
    rep.show("seed a1 - coefficient", sp.factor(S("a1") - c))
    rep.check("coefficient of x^3 = table a1", zero(c - T("a1")))
    rep.check("seed a1 - coefficient = 2 b^2 p r (one sign flipped)", zero(S("a1") - c - 2 * b**2 * p * r))
    rep.summary = "a1's b^2 r p term has the wrong sign"


@erratum("a2_a8", "coefficients a2, a3, a4 and the cubic a5..a8",
         "a2, a3, a4, a5, a6, a7, a8 (as listed)", "as printed: correct (no erratum); a5..a8 checked modulo a0")
def _a2_a8(rep):
    co = [sp.expand(c) for c in resultant().all_coeffs()]
    for i in (2, 3, 4):
        rep.check(f"seed a{i} = coefficient of x^{4 - i} in R = table a{i}",
                  zero(S(f"a{i}") - co[i]) and zero(T(f"a{i}") - co[i]))
    for i in range(5, 9):
        rep.check(f"seed a{i} = table a{i}", zero(S(f"a{i}") - T(f"a{i}")))
    # on a0 = 0, (a1, a2, a3, a4) is parallel to (a5, a6, a7, a8): all 2x2 minors vanish modulo a0
    A = [T(f"a{i}") for i in range(1, 5)]
    C = [T(f"a{i}") for i in range(5, 9)]
    ok = all(sp.prem(sp.expand(A[i] * C[j] - A[j] * C[i]), T("a0"), a) == 0 for i in range(4) for j in range(i + 1, 4))
    rep.check("modulo a0, R is a multiple of the cubic a5 x^3 + a6 x^2 + a7 x + a8 (all 2x2 minors vanish)", ok)
    rep.summary = "no erratum: a2..a8 are printed right"


@erratum("b0", "initial b0 of the main branch's y-equation",
         "b0 = b (p^2 a - p^2 + b p^2 + p q r - q a r p + a r^2 - r^2 - b r^2)^2",
         "as printed: b0 = b K^2 with K the bracket (no erratum)")
def _b0(rep):
    K = T("K")
    rep.check("seed b0 = b K^2 with the table's K", zero(S("b0") - b * K**2) and zero(T("b0") - b * K**2))
    R = T("R")
    rep.check("r^4 R(p/r) = K^2: K = 0 exactly when x = p/r is a root of R",
              zero(sp.expand(r**4 * R.subs(x, p / r)) - K**2))
    rep.summary = "no erratum: b0 = b K^2"


@erratum("b1", "numerator b1 of the main branch's y-equation b0 y - b1",
         "b1 = [(1-a-b)x^2 + (qa-q)x + 1-a+b][(a^2r^3 + ... )x^3 + (p r^2 + ... + r^4 p b ... - r^4 p b)x^2 "
         "+ (garbled, repeating run of terms ...)] (constant term missing)",
         "b1 = -S Q with Q = (1-a-b)x^2 + q(a-1)x + 1-a+b and S the Bezout cofactor S (r x - p) + r^4 R = K^2;"
         " reduced modulo R: a0^2 b0 y + prem_x(S Q, R), degree 3 in x")
def _b1(rep):
    S_ = T("S")
    Q = T("Q")
    rep.check("the seed's first factor is Q", zero(S("b1_factor") - Q))
    mS = sp.Poly(-S_, x)
    rep.check("x^3 coefficient of the seed's cubic = that of -S (= r^3 a0)",
              zero(S("b1_x3") - mS.coeff_monomial(x**3)) and zero(S("b1_x3") - r**3 * T("a0")))
    d2 = sp.factor(mS.coeff_monomial(x**2) - S("b1_x2"))
    rep.show("x^2 coefficient: (-S) - seed", d2)
    rep.check("x^2 coefficient differs by one term: the printed '- r^4 p b' should be '- r^4 p b^2'",
              zero(d2 - (r**4 * p * b - r**4 * p * b**2)))
    # the x coefficient: the seed prints a run of terms that repeats and breaks off (SEED["b1_x1"])
    run = _printed_terms(SEED["b1_x1"])
    block = _longest_block_printed(run, times=3)
    rep.show("printed x coefficient: terms, distinct terms", (len(run), len(set(run))))
    rep.show("longest block of consecutive terms printed 3 times", " ".join(block))
    rep.check("the printed x coefficient repeats itself: a block of 5 or more terms is printed 3 times",
              len(block) >= 5)
    rep.check("the printed x coefficient is not that of -S", not zero(S("b1_x1") - mS.coeff_monomial(x)))
    rep.check("-S has a nonzero constant term, which the seed does not print", not zero(mS.coeff_monomial(1)))
    # the project's y-equation
    rep.check("Bezout: S (r x - p) + r^4 R = K^2", zero(S_ * (r * x - p) + r**4 * T("R") - T("K") ** 2))
    L = T("L")
    rep.check("Y1 = b0 y + S Q = S L + b r^4 R y, so Y1 lies in the ideal (p1, p2) (L = b p1 + (1-a) p2)",
              zero(T("Y1") - (T("b0") * y + S_ * Q)) and zero(T("Y1") - S_ * L - b * r**4 * T("R") * y))
    rep.check("Y1 is linear in y with initial b0 = b K^2", sp.degree(T("Y1"), y) == 1
              and zero(sp.Poly(T("Y1"), y).coeff_monomial(y) - T("b0")))
    R = sp.Poly(T("R"), x)
    SQ = sp.Poly(sp.expand(S_ * Q), x)
    rem = sp.prem(SQ, R)
    quo = sp.pquo(SQ, R)
    rep.show("degree in x of prem_x(S Q, R)", rem.degree())
    lhs = sp.expand(T("a0") ** 2 * T("Y1") - quo.as_expr() * T("R"))
    rep.check("a0^2 Y1 - pquo(S Q, R) R = a0^2 b0 y + prem_x(S Q, R): a y-equation of degree 3 in x in (p1, p2)",
              rem.degree() == 3 and zero(lhs - T("a0") ** 2 * T("b0") * y - rem.as_expr()))
    rep.summary = ("b1 is garbled (x^3 coefficient right, one x^2 term wrong, x term garbled, constant missing);"
                   " the project re-derives b1 = -S Q")


def _printed_terms(text: str) -> list[str]:
    """The terms of a transcribed sum, in printed order, as text (nothing is collected)."""
    return re.findall(r"[+-]?[^+-]+", text.replace(" ", ""))


def _longest_block_printed(terms: list, times: int) -> list:
    """The longest block of consecutive terms that occurs ``times`` times without overlapping."""
    def occurrences(block):
        count, i = 0, 0
        while i + len(block) <= len(terms):
            if terms[i:i + len(block)] == block:
                count, i = count + 1, i + len(block)
            else:
                i += 1
        return count
    blocks = (terms[s:s + k] for k in range(len(terms) // times, 0, -1) for s in range(len(terms) - k + 1))
    return next((blk for blk in blocks if occurrences(blk) >= times), [])


@erratum("linear_combination", "the combination b p1 + (1-a) p2",
         "(not printed; the seed's b1 carries its x-part as the first factor)",
         "b p1 + (1-a) p2 = b(r x - p) y + (1-a-b) x^2 + (q a - q) x + 1 - a + b, linear in y")
def _linear_combination(rep):
    Lc = sp.expand(b * P1 + (1 - a) * P2)
    rep.show("b p1 + (1-a) p2", sp.collect(Lc, y))
    rep.check("= b (r x - p) y + (1-a-b) x^2 + (q a - q) x + 1 - a + b",
              zero(Lc - (b * (r * x - p) * y + (1 - a - b) * x**2 + (q * a - q) * x + 1 - a + b)))
    rep.check("= the table's L = b (r x - p) y + Q", zero(Lc - T("L")))
    rep.check("Res_y(L, p2) = -b R (so on b != 0, (p1, p2) = (L, p2))",
              zero(sp.resultant(T("L"), P2, y) + b * T("R")))
    rep.summary = "linear in y with initial b (r x - p); confirmed"


@erratum("ts2_y_equation", "TS2's y-equation b2 y - b3 and I4 = b2",
         "TS2 = {a5 x^3 + a6 x^2 + a7 x + a8, b2 y - b3, a0}; I4 = b2 in T2..T6; b2, b3 are never printed",
         "the main branch's y-equation Y1 = b0 y + S Q holds on all of b K^2 != 0, so TS2 uses it and T2 needs b0, not b2")
def _ts2_y(rep):
    rep.remark("b2 and b3 are printed nowhere in the seed (so I4 = b2 is undefined)")
    rep.check("b0 = b K^2 does not vanish identically on TS2's a0 = 0 (so Y1's initial can be required nonzero there)",
              sp.rem(T("b0"), T("a0"), a) != 0)
    ts = row("TS2")
    rep.show("table TS2 chain", ts.chain)
    rep.check("table TS2 = (cubic, Y1) on a0 = 0 with b, K, a5 != 0",
              ts.chain == ("cubic", "Y1") and ts.zero == ("a0",) and set(ts.nonzero) == {"b", "K", "a5"})
    rep.check("the identity behind Y1 (Bezout) does not involve a0: it holds on a0 = 0 too",
              zero(T("S") * (r * x - p) + r**4 * T("R") - T("K") ** 2))
    rep.summary = "b2, b3 (and so I4) are undefined; TS2 uses Y1"


