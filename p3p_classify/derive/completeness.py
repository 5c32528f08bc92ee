"""Completeness of each row on its share (``complete:TSn``).

Soundness says each set gives solutions of ES.  Completeness says the sets that apply at a
point give ALL of them.  It has two parts: :mod:`p3p_classify.derive.case_split` proves that at
every parameter point some rows apply whose shares together are all solutions; this module
proves, row by row, that at every point where the row applies every solution of ES in its
share lies in Zero(TS/T): its x-polynomial vanishes there, and its y-polynomial, with a
nonzero initial.  A share is "all", "r x != p" (the solutions off the line x = p/r) or
"r x = p" (those on it); :data:`SHARE` is derive's statement of each row's share.
"""
from __future__ import annotations

from p3p_classify.derive.identities import (check_b_zero, check_bezout, check_cubic, check_k_line,
                                            check_linear_combination, check_resultant, b0_lines)
from p3p_classify.derive.kernel import (ELIMINATE, FREE, GEN, ZERO, F, Stratum, coeffs, condition, deg, divides, es,
                                        prem, short, uncertified, xline)
from p3p_classify.derive.soundness import soundness

from flint.utils.flint_exceptions import DomainError

__all__ = ["ALL", "OFF_LINE", "ON_LINE", "SHARE", "completeness_proof", "stratum_of"]

ALL, OFF_LINE, ON_LINE = "all", "r x != p", "r x = p"
SHARE = {"TS8": OFF_LINE, "TS10": OFF_LINE, "TS15": OFF_LINE, "TS16": OFF_LINE,
         "TS11": ON_LINE, "TS17": ON_LINE, "TS18": ON_LINE}

_MEMBERS = {   # polynomials that lie in the ideal (p1, p2), with the check that proves it
    "p1": lambda: F("p1") == es()[0], "p2": lambda: F("p2") == es()[1], "R": check_resultant,
    "L": check_linear_combination, "Y1": check_bezout,
}


def _init_ok(init, st, share) -> tuple[bool, str]:
    """init (in x and the parameters) is nonzero at every solution of the share."""
    if deg(init, "x") <= 0:
        return uncertified(init, st.nonzero) is None, "a parameter-only initial, nonzero on the stratum"
    if share == OFF_LINE and divides(xline(), init):
        h = init / xline()
        return (deg(h, "x") <= 0 and uncertified(h, st.nonzero) is None,
                "initial h (r x - p) with h nonzero on the stratum: nonzero on the share r x != p")
    return False, f"initial {short(init)} may vanish at a solution"


def _multiple_of(E, f, st):
    """E = h f on the stratum (after reduction) with h free of x, y and nonzero there: h, or None."""
    Er = st.reduce_coefficients(E)
    fr = st.reduce_coefficients(f)
    if fr == 0:
        return None
    try:
        h = Er / fr.primitive()[1]
        if h * fr.primitive()[1] == Er and deg(h, "x") <= 0 and deg(h, "y") <= 0 \
                and uncertified(h, st.nonzero) is None:
            return h
    except DomainError:
        pass
    return ZERO + 1 if st.vanishes(Er - fr) is True else None


def _x_complete(ts, st, share) -> tuple[bool, str]:
    """Every solution's x0 (in the share) is a root of the row's x-polynomial."""
    fx = ts.chain[0]
    if fx == FREE:
        return True, "x is free"
    f = F(fx)
    if fx in _MEMBERS:
        ok = _MEMBERS[fx]() and deg(st.reduce_coefficients(f), "y") <= 0
        return ok, f"{fx} lies in (p1, p2) and is free of y on the stratum"
    if fx == "cubic":
        # a5 R = a1 cubic mod a0; a1 != 0 there, else a0 = a1 = 0 and a5 != 0 force every a_i = 0 (the minors),
        # so R = 0 identically and K = 0 (r^4 R(p/r) = K^2, homogenised) -- but K != 0 on the stratum
        ok = (check_cubic() and check_k_line() and "a0" in ts.zero and {"a5", "K"} <= set(ts.nonzero)
              and divides(F("a0"), F("a5") * F("R") - F("a1") * f))
        return ok, "a5 R = a1 cubic mod a0, a1 != 0 (else R = 0, K = 0): roots of R are roots of the cubic"
    if fx == "xline":
        return f == xline() and share == ON_LINE, "the share is the line r x = p itself"
    if fx in ("xm1", "xp1"):
        s = 1 if fx == "xm1" else -1
        return (f == GEN["x"] - s and share == ON_LINE and check_b_zero() and b0_lines()[0],
                "solutions with r x = p at b = 0, a = 1 have x = +-1 on exactly these strata (b0_lines)")
    if fx == "R8":
        ok = ("K" in ts.zero and st.nonzero_here(GEN["r"]) and share == OFF_LINE
              and divides(F("K"), GEN["r"] ** 4 * F("R") - xline() ** 2 * f))
        return ok, "r^4 R = (r x - p)^2 R8 on K = 0, r != 0 (check_r8): roots of R off x = p/r are roots of R8"
    for E, what in ((F("R"), "R"), (F("L"), "L")):            # R or L, reduced on the stratum, is h f (h != 0)
        if deg(st.reduce_coefficients(E), "y") <= 0 and _multiple_of(E, f, st) is not None and _MEMBERS[what]():
            return True, f"{what} (in (p1, p2)) is h {fx} on the stratum with h nonzero there"
    gy = ts.chain[1]
    if gy != FREE and deg(F(gy), "y") == 1 and _y_complete(ts, st, share, x_done=False)[0]:
        g = st.reduce_coefficients(F(gy))      # g is satisfied by every solution: eliminate y from p_i with it
        for P in es():
            E = prem(st.reduce_coefficients(P), g, "y")
            if _multiple_of(E, f, st) is not None:
                return True, f"prem_y(p_i, {gy}) is h {fx} on the stratum with h nonzero there"
    return False, f"no certificate that {fx} vanishes at every solution"


def _y_complete(ts, st, share, x_done=True) -> tuple[bool, str]:
    """Every solution's (x0, y0) (in the share) satisfies the y-polynomial, with a nonzero initial at x0."""
    gy = ts.chain[1]
    if gy == FREE:
        return True, "y is free"
    g = st.reduce_coefficients(F(gy))
    if deg(g, "y") < 1:
        return False, f"{gy} is free of y on the stratum"
    init = coeffs(g, "y")[-1]
    ok_init, why = _init_ok(init, st, share)
    if gy in _MEMBERS:
        return _MEMBERS[gy]() and ok_init, f"{gy} lies in (p1, p2); {why}"
    for m in ("L", "Y1"):                      # g is a nonzero multiple of an ideal member on the stratum
        if _MEMBERS[m]() and _multiple_of(F(m), F(gy), st) is not None:
            return ok_init, f"{m} (in (p1, p2)) is h {gy} on the stratum, h nonzero; {why}"
    # uniqueness: Y1 has the nonzero initial b K^2, so y0 is the only y with (x0, y) a solution; the row is sound,
    # so (x0, y1) with g(x0, y1) = 0 is a solution: y1 = y0
    if x_done and deg(g, "y") == 1 and ok_init and st.nonzero_here(F("b0")) and check_bezout() and soundness(ts):
        return True, f"{gy} is linear with {why}; Y1 (initial b K^2 != 0) fixes y from x; the row is sound"
    return False, f"no certificate that {gy} vanishes at every solution"


def _implied_nonzero(zeros: list, nonzero: list) -> list:
    """Coefficients c of zero conditions z = c v + z0 (linear in v) with z0 nonzero on the stratum: c != 0 there
    (c = 0 would make z = z0 != 0).  E.g. I6 = (p^2 + q^2) r - 4 p q with p q != 0 gives p^2 + q^2 != 0."""
    out = []
    for z in zeros:
        for v in ELIMINATE:
            if deg(z, v) == 1:
                c0, c1 = coeffs(z, v)
                if uncertified(c1, nonzero) is not None and uncertified(c0, nonzero) is None:
                    out.append(c1)
    return out


def stratum_of(ts):
    """(zero polynomials, Stratum) of a row's zero and nonzero lists (``unless`` is not used)."""
    zeros = [condition(c) for c in ts.zero]
    nonzero = [condition(c) for c in ts.nonzero]
    return zeros, Stratum(zeros, nonzero + _implied_nonzero(zeros, nonzero))


def completeness_proof(ts) -> tuple[bool, list[str]]:
    """Prove: at every point where the row applies, every solution of ES in its share lies in Zero(TS/T)."""
    share = SHARE.get(ts.name, ALL)
    log = [f"share: {'every solution' if share == ALL else 'the solutions with ' + share}"]
    _, st = stratum_of(ts)
    if st.empty:
        return True, log + ["no stratum points"]
    okx, whyx = _x_complete(ts, st, share)
    oky, whyy = _y_complete(ts, st, share)
    log += [f"{'ok  ' if okx else 'FAIL'} x: {whyx}", f"{'ok  ' if oky else 'FAIL'} y: {whyy}"]
    return okx and oky, log
