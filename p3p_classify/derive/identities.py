"""The identities the proofs rest on, each an exact computation in Z[p, q, r, a, b, x, y].

Each ``check_*`` returns True when its identity holds for the table's current polynomials:
ES itself, the resultant R and its coefficients, L = b p1 + (1-a) p2, the Bezout relation
behind the main branch's y-equation Y1, the line x = p/r on K = 0, R8, the seed cubic,
b = 0, the Gram condition, and the common-factor locus (the parameter points where p1, p2
share a factor: exactly the strata of the curve rows).  Soundness, completeness and the
Table 1 bounds cite them; docs/decomposition.md explains each.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from p3p_classify.derive.kernel import (FREE, GEN, SYMS, ZERO, F, coeffs, condition, deg, divides, es, groebner,
                                        prem, rows, to_sympy, xline)

__all__ = ["check_es", "check_resultant", "check_quartic_irreducible", "check_linear_combination", "check_bezout",
           "check_main_branch_lemma", "check_k_line", "check_r8", "check_cubic", "check_b_zero", "check_curve_locus",
           "check_gram", "check_common_factor_locus", "common_factor_locus_proof", "check_curve_is_a_line",
           "b0_lines", "prem_by_l_is_r", "at_x_equals_p_over_r"]

p, q, r, a, b, x, y = SYMS


def at_x_equals_p_over_r(f, k: int):
    """r^k f(p/r) for f of degree <= k in x (exact: the substitution, homogenised); None if f has higher degree."""
    cs = coeffs(f, "x")
    if len(cs) - 1 > k:
        return None
    return sum((c * GEN["p"]**i * GEN["r"]**(k - i) for i, c in enumerate(cs)), ZERO)


def check_es():
    """The table's p1, p2 are ES."""
    P1, P2 = es()
    return F("p1") == P1 and F("p2") == P2


def check_resultant():
    """R = Res_y(p1, p2), coefficient by coefficient (a0..a4)."""
    P1, P2 = es()
    return P1.resultant(P2, "y") == F("R")


def check_quartic_irreducible():
    """R is irreducible over Q(p, q, r, a, b) (as a polynomial over Z[p,q,r,a,b])."""
    content, factors = F("R").factor()
    return abs(int(content)) == 1 and len(factors) == 1 and factors[0][1] == 1 and deg(F("R"), "x") == 4


def check_linear_combination():
    """L = b p1 + (1-a) p2 is linear in y with initial b (r x - p)."""
    P1, P2 = es()
    L = F("L")
    return (L == GEN["b"] * P1 + (1 - GEN["a"]) * P2 and deg(L, "y") == 1
            and coeffs(L, "y")[1] == GEN["b"] * (GEN["r"] * GEN["x"] - GEN["p"]))


def check_bezout():
    """S (r x - p) + r^4 R = K^2 and Y1 = S L + b r^4 R y: Y1 lies in (p1, p2) and b0 = b K^2."""
    rr, bb = GEN["r"], GEN["b"]
    Y1 = F("Y1")
    return (F("S") * (rr * GEN["x"] - GEN["p"]) + rr**4 * F("R") == F("K") ** 2
            and Y1 == F("S") * F("L") + bb * rr**4 * F("R") * GEN["y"]
            and deg(Y1, "y") == 1 and coeffs(Y1, "y")[1] == F("b0") == bb * F("K") ** 2)


def check_main_branch_lemma():
    """Res_y(L, p2) = -b R: so on Zero(R, Y1) with b K^2 != 0, S != 0 forces L = 0, then p2 = 0, then p1 = 0."""
    return F("L").resultant(es()[1], "y") == -GEN["b"] * F("R")


def check_k_line():
    """r^2 Q(p/r) = -K and r^4 R(p/r) = K^2: x = p/r solves L exactly when K = 0."""
    return (at_x_equals_p_over_r(F("Q"), 2) == -F("K")
            and at_x_equals_p_over_r(F("R"), 4) == F("K") ** 2)


def check_r8():
    """r^4 R = (r x - p)^2 R8 + K * (linear in x), and lc(R8) = r^2 a0 (exact division by K, python-flint)."""
    rr, xx = GEN["r"], GEN["x"]
    rem = rr**4 * F("R") - (rr * xx - GEN["p"]) ** 2 * F("R8")
    if not divides(F("K"), rem):
        return False
    lin = rem / F("K").primitive()[1]
    return deg(lin, "x") <= 1 and deg(F("R8"), "x") == 2 and coeffs(F("R8"), "x")[-1] == rr**2 * F("a0")


def check_cubic():
    """On a0 = 0 the quartic is parallel to the seed cubic a5..a8: all 2x2 minors are divisible by a0."""
    A = [F(f"a{i}") for i in range(1, 5)]
    C = [F(f"a{i}") for i in range(5, 9)]
    return all(divides(F("a0"), A[i] * C[j] - A[j] * C[i]) for i in range(4) for j in range(i + 1, 4))


def check_b_zero():
    """b = 0: p2 = x^2 - q x + 1, independent of y."""
    return es()[1].subs({"b": 0}) == GEN["x"] ** 2 - GEN["q"] * GEN["x"] + 1


def check_curve_locus():
    """R = 0 identically with b != 0 forces the rays to be coplanar (b^2 G lies in the ideal of a0..a4)."""
    G = groebner([F(f"a{i}") for i in range(5)], a, b, p, q, r)
    return G.contains(sp.expand(b**2 * to_sympy(F("G"))))


def check_gram():
    """det(Gram of the unit rays) = (4 - p^2 - q^2 - r^2 + p q r)/4 = -G/4; I0 = G + 3 is something else."""
    Gm = sp.Matrix([[1, r / 2, q / 2], [r / 2, 1, p / 2], [q / 2, p / 2, 1]])
    return sp.expand(Gm.det() + to_sympy(F("G")) / 4) == 0 and F("I0") == F("G") + 3


def prem_by_l_is_r() -> bool:
    """prem_y(p1, L) = (1-a) R and prem_y(p2, L) = -b R, exactly."""
    P1, P2 = es()
    L, R = F("L"), F("R")
    return prem(P1, L, "y") == (1 - GEN["a"]) * R and prem(P2, L, "y") == -GEN["b"] * R


@lru_cache(maxsize=1)
def b0_lines():
    """b = 0: V(1 - a, a r x - p, 1 - a x^2, x^2 - q x + 1) = V(J+) u V(J-), J+- = (a - 1, x -+ 1, q -+ 2, p -+ r).

    The generators are the y-coefficients of p1 and p2 at b = 0.  Proof: I lies in J+ and in J- (substitution),
    and every product u v (u in J+, v in J-) lies in I (sympy Groebner basis).  Returns (ok, J+, J-).
    Computed once: it reads only ES (kernel.es), never the table.
    """
    g = GEN
    P1, P2 = es()
    ideal = coeffs(P1.subs({"b": 0}), "y") + [P2.subs({"b": 0})]
    J = {s: [g["a"] - 1, g["x"] - s, g["q"] - 2 * s, g["p"] - s * g["r"]] for s in (1, -1)}
    ok = all(sp.expand(to_sympy(c).subs({a: 1, x: s, q: 2 * s, p: s * r})) == 0 for s in (1, -1) for c in ideal)
    G = groebner(ideal, p, q, a, x, r)
    ok = ok and all(G.contains(sp.expand(to_sympy(u * v))) for u in J[1] for v in J[-1])
    return ok, J[1], J[-1]


def common_factor_locus_proof() -> tuple[bool, list[str]]:
    """Find every parameter point where p1, p2 share a factor and the row whose stratum it is (see the check)."""
    g, log = GEN, []
    P1, P2 = es()
    R, bb = F("R"), g["b"]
    steps = {
        "the y^2-coefficient of p2 is -b; R = Res_y(p1, p2)": coeffs(P2, "y")[2] == -bb and check_resultant(),
        "R(a=1) = -b Res_y(p1(a=1), p2(a=1))":
            R.subs({"a": 1}) == -bb * P1.subs({"a": 1}).resultant(P2.subs({"a": 1}), "y"),
        "R(a=1, p=r=0) = b^2 (1-x^2)^2": R.subs({"a": 1, "p": 0, "r": 0}) == bb**2 * (1 - g["x"] ** 2) ** 2,
    }
    lines_ok, Jp, Jm = b0_lines()
    steps["b = 0: the y-coefficients of p1 and p2 vanish exactly on the lines J+, J- (b0_lines)"] = lines_ok
    log += [f"{'ok  ' if ok else 'FAIL'} {what}" for what, ok in steps.items()]
    ok = all(steps.values())
    curve_rows = [ts for ts in rows() if FREE in ts.chain]
    found = set()
    R_coeffs = sorted(str(c) for c in coeffs(R, "x"))

    def x_free_matches(ts):
        return (ts.chain[0] == FREE and ts.nonzero == ("b",)
                and sorted(str(condition(c)) for c in ts.zero) == R_coeffs)

    def line_matches(ts, J):
        if ts.chain[0] == FREE or ts.chain[1] != FREE or ts.nonzero:
            return False
        mine = [condition(c) for c in ts.zero] + [F(ts.chain[0])]
        return groebner(mine, p, q, a, b, x, r).exprs == groebner([bb] + J, p, q, a, b, x, r).exprs

    loci = (("R vanishes identically: a0 = a1 = a2 = a3 = a4 = 0 with b != 0", x_free_matches),
            ("the line x = 1 at b = 0, a = 1, q = 2, p = r", lambda ts: line_matches(ts, Jp)),
            ("the line x = -1 at b = 0, a = 1, q = -2, p = -r", lambda ts: line_matches(ts, Jm)))
    for what, matches in loci:
        hits = [ts.name for ts in curve_rows if matches(ts)]
        found.update(hits)
        log.append(f"{'ok  ' if hits else 'FAIL'} p1, p2 share a factor where {what}: "
                   + (f"the stratum of {', '.join(hits)}" if hits else "no row of the table has that stratum"))
        ok &= bool(hits)
    for ts in curve_rows:
        if ts.name not in found:
            log.append(f"FAIL {ts.name} has a free variable, but its stratum is no common-factor locus")
            ok = False
    return bool(ok), log


def check_common_factor_locus():
    """p1, p2 share a factor exactly on TS15's stratum (b != 0, R = 0 identically) and on TS17's, TS18's (b = 0).

    b != 0: the y^2-coefficient of p2 is -b, so a common factor has positive degree in y; that happens exactly
    when the resultant in y of the specialised p1, p2 is 0.  R is that resultant times a nonzero factor at every
    such point: R(a=1) = -b Res_y(p1(a=1), p2(a=1)) (p1 of y-degree 1), R(a=1, p=r=0) = b^2 (1-x^2)^2 (y-degree 0),
    and elsewhere both y-degrees are 2.  So the locus is a0 = .. = a4 = 0, b != 0: TS15's zero/nonzero lists.
    b = 0: p2 = x^2 - q x + 1 is free of y, so a common factor is x - x0 with p2(x0) = 0 and p1(x0, y) = 0 for all y;
    by b0_lines that is x = 1 with a = 1, q = 2, p = r (TS17) or x = -1 with a = 1, q = -2, p = -r (TS18).
    Each locus must be the stratum of a row with a free variable, and each such row's stratum a locus; the proof
    log names a locus that no row covers.
    """
    return common_factor_locus_proof()[0]


def check_curve_is_a_line():
    """On K = 0: r^2 L + K = (r x - p)(b r^2 y + H), H linear in x; so at a TS15 point (r != 0) the curve is one line.

    A common factor of p1, p2 divides L = b p1 + (1-a) p2 and has positive degree in y (b != 0), so it is the line
    b r^2 y + H = 0.  TS15 gives it off x = p/r, TS11 gives its point on x = p/r.  (On TS15 with r = 0, a + b = 1
    makes L itself linear, and p != 0 there: sound:TS15.)
    """
    rr = GEN["r"]
    num = rr**2 * F("Q") + F("K")
    if not divides(xline(), num):
        return False
    H = num / xline()
    return deg(H, "x") == 1 and rr**2 * F("L") + F("K") == xline() * (GEN["b"] * rr**2 * GEN["y"] + H)
