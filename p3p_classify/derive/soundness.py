"""Soundness of each row (``sound:TSn``): every point of Zero(TS/T) solves ES on the row's stratum.

At every parameter point of the stratum, every (x, y) with f(x) = 0, g(x, y) = 0 and
init_y(g)(x) != 0 solves p1 = p2 = 0 (the initial is taken on the stratum, as the solver
does).  Three proof methods, all exact:

* chain: pseudo-divide p1, p2 by g (in y), then by f (in x), then reduce modulo the stratum
  (:class:`~p3p_classify.derive.kernel.Stratum`): the result is 0.  Every initial used is
  proven nonzero on the stratum from its nonzero list; where an initial may vanish, the
  stratum is split on it.
* Y1 lemma (main-branch rows, y-equation Y1 = b0 y + S Q): Y1 = S L + b r^4 R y,
  S (r x - p) + r^4 R = K^2, prem_y(p1, L) = (1-a) R, prem_y(p2, L) = -b R, with b0 = b K^2
  nonzero on the stratum.
* L lemma (rows with y-equation L): prem_y(p1, L) = (1-a) R, prem_y(p2, L) = -b R exactly,
  and R lies in the ideal of the x-polynomial and the stratum (R itself; r^4 R = (r x - p)^2 R8
  + K lin; or the coefficients a0..a4 of R are the stratum), with init_y(L) not identically 0.

The ``unless`` carve-outs are not used: soundness is proven on the larger stratum.
"""
from __future__ import annotations

from p3p_classify.derive.identities import prem_by_l_is_r
from p3p_classify.derive.kernel import (FREE, GEN, F, Stratum, coeffs, condition, deg, divides, es, from_coeffs,
                                        ideal_contains, prem, short, uncertified)
from p3p_classify.table.text import FLINT_RING

__all__ = ["soundness_proof", "soundness"]

_MAX_SPLITS = 6


def _prove_chain(zeros: list, nonzero: list, f, g, log: list, depth: int = 0):
    """True: proven; False: some pseudo-remainder is not 0 on the stratum; None: method does not apply."""
    st = Stratum(zeros, nonzero)
    pad = "  " * (depth + 1)
    if st.empty:
        log.append(f"{pad}no stratum points (a condition that must vanish cannot)")
        return True
    nz = st.nonzero

    def split(phi, why):
        if depth >= _MAX_SPLITS:
            log.append(f"{pad}gave up: too many case splits")
            return None
        log.append(f"{pad}split on {short(phi)} ({why}):")
        log.append(f"{pad}- case != 0:")
        first = _prove_chain(zeros, nonzero + [phi], f, g, log, depth + 1)
        if first is not True:
            return first
        log.append(f"{pad}- case = 0:")
        return _prove_chain(zeros + [phi], nonzero, f, g, log, depth + 1)

    if len(st.left) > 1:
        if st.split_on is None:
            log.append(f"{pad}gave up: {len(st.left)} stratum equations left, none solvable")
            return None
        return split(st.split_on, "initial of a stratum equation")
    fr = None if f is None else st.reduce_coefficients(f)
    if fr is not None and fr == 0:
        fr = None                                      # f vanishes on the stratum: x is free
    if fr is not None:
        if deg(fr, "x") <= 0:
            bad = uncertified(fr, nz)
            if bad is None:
                log.append(f"{pad}x-polynomial is a nonzero constant here: no solutions")
                return True
            return split(bad, "x-polynomial constant")
        bad = uncertified(coeffs(fr, "x")[-1], nz)
        if bad is not None:
            return split(bad, "leading coefficient of the x-polynomial")
    gr = None if g is None else st.reduce_coefficients(g)
    if gr is not None:
        if gr == 0:
            return None
        if deg(gr, "y") == 0:
            # no isolated points; a root x0 with g(x0) = 0 makes the whole line x = x0 a claimed curve:
            # each y-coefficient of p1, p2 must lie in (stratum, f, g)
            targets = [c for P in es() for c in coeffs(P, "y")]
            gens = list(zeros) + st.left + [gr] + ([fr] if fr is not None else [])
            ok = ideal_contains(gens, targets, nz)
            log.append(f"{pad}y-polynomial free of y here: p1, p2 lie in (stratum, f, g): {ok}")
            return ok
        init_x = [c for c in coeffs(coeffs(gr, "y")[-1], "x") if c != 0]
        if all(uncertified(c, nz) is not None for c in init_x):
            return split(uncertified(init_x[-1], nz), "init_y(g) may vanish identically in x")
    for i, P in enumerate(es(), 1):
        rho = P
        if gr is not None:
            rho = prem(rho, gr, "y")
        if fr is not None:
            rho = prem(rho, fr, "x")
        ok = st.vanishes(rho)
        if not ok:
            log.append(f"{pad}prem(p{i}) is not 0 on the stratum")
            return ok
    how = ", ".join(f"{v}" for _, v in st.elims) or "-"
    log.append(f"{pad}prem(p1) = prem(p2) = 0 (parameters eliminated: {how}"
               + (f"; exact division by {short(st.left[0])}" if st.left else "") + ")")
    return True


def _prove_y1_lemma(ts, zeros, nonzero, log) -> bool:
    st = Stratum(zeros, nonzero)
    if st.empty:
        log.append("  stratum empty")
        return True
    Y1, L, R, S, K = F("Y1"), F("L"), F("R"), F("S"), F("K")
    rr, bb = GEN["r"], GEN["b"]
    steps = {
        "Y1 = S L + b r^4 R y": Y1 == S * L + bb * rr**4 * R * GEN["y"],
        "S (r x - p) + r^4 R = K^2": S * (rr * GEN["x"] - GEN["p"]) + rr**4 * R == K**2,
        "L = b p1 + (1-a) p2": L == bb * es()[0] + (1 - GEN["a"]) * es()[1],
        "prem_y(p_i, L) = (1-a) R, -b R": prem_by_l_is_r(),
        "init_y(Y1) = b K^2, nonzero on the stratum": (coeffs(Y1, "y")[-1] == bb * K**2 and deg(Y1, "y") == 1
                                                        and st.nonzero_here(bb * K**2)),
    }
    fx = ts.chain[0]
    if fx == "cubic":   # on a0 = 0 with a5 != 0: a5 R = a1 cubic + a0 (...), so roots of the cubic are roots of R
        A = [F(f"a{i}") for i in range(1, 5)]
        C = [F(f"a{i}") for i in range(5, 9)]
        steps["cubic = a5 x^3 + a6 x^2 + a7 x + a8"] = F("cubic") == from_coeffs(C[::-1], "x")
        steps["a0 = 0 and a5 != 0 on the stratum"] = (st.vanishes(F("a0")) is True or "a0" in ts.zero) and \
            st.nonzero_here(F("a5"))
        steps["a_i a_{5+j} - a_j a_{5+i} divisible by a0"] = all(
            divides(F("a0"), A[i] * C[j] - A[j] * C[i]) for i in range(4) for j in range(i + 1, 4))
    elif fx != "R":
        steps["x-polynomial is R or the cubic"] = False
    for what, ok in steps.items():
        log.append(f"  {'ok  ' if ok else 'FAIL'} {what}")
    return all(steps.values())


def _prove_l_lemma(ts, zeros, nonzero, log) -> bool:
    st = Stratum(zeros, nonzero)
    if st.empty:
        log.append("  stratum empty")
        return True
    L, R = F("L"), F("R")
    steps = {"prem_y(p1, L) = (1-a) R, prem_y(p2, L) = -b R": prem_by_l_is_r()}
    fx = ts.chain[0]
    if fx == "R":
        steps["x-polynomial is R"] = True
    elif fx == "R8":
        K, rr = F("K"), GEN["r"]
        rem = rr**4 * R - (rr * GEN["x"] - GEN["p"]) ** 2 * F("R8")
        steps["r^4 R - (r x - p)^2 R8 divisible by K"] = divides(K, rem)
        steps["K = 0 on the stratum"] = "K" in ts.zero or st.vanishes(K) is True
        steps["r != 0 on the stratum"] = st.nonzero_here(rr)
    elif fx == FREE:   # R vanishes identically: each coefficient is a zero condition
        steps["each x-coefficient of R vanishes on the stratum"] = all(
            c in zeros or st.vanishes(c) is True for c in coeffs(R, "x"))
    else:
        steps["x-polynomial is R, R8 or free"] = False
    init_x = [c for c in coeffs(st.reduce(coeffs(L, "y")[-1]), "x") if c != 0]
    if any(uncertified(c, st.nonzero) is None for c in init_x):
        steps["init_y(L) not identically 0 on the stratum"] = True
    else:   # where every coefficient of init_y(L) vanishes: show there are no stratum points
        steps["no stratum point with init_y(L) = 0 identically (Groebner)"] = ideal_contains(
            list(zeros) + init_x, [FLINT_RING.from_dict({(0,) * 7: 1})], nonzero)
    for what, ok in steps.items():
        log.append(f"  {'ok  ' if ok else 'FAIL'} {what}")
    return all(steps.values())


def soundness_proof(ts) -> tuple[bool, list[str]]:
    """Prove that Zero(TS/T) solves ES at every point of the set's stratum; returns (ok, proof log).

    The pseudo-remainder chain is tried first.  Where it does not apply (two stratum equations that cannot
    be solved for a variable with a nonzero initial, e.g. K = a0 = 0), the row's family lemma is used: the
    Y1 lemma for y-equation Y1, the L lemma for y-equation L.
    """
    zeros = [condition(c) for c in ts.zero]
    nonzero = [condition(c) for c in ts.nonzero]
    fx, gy = ts.chain
    f = None if fx == FREE else F(fx)
    g = None if gy == FREE else F(gy)
    log: list[str] = []
    ok = _prove_chain(zeros, nonzero, f, g, log)
    if ok is not None:
        return ok, ["method: pseudo-remainder chain"] + log
    log = [ln.strip() for ln in log if "gave up" in ln][:1]
    log = [f"  (pseudo-remainder chain does not apply: {log[0]})"] if log else []
    if gy == "Y1":
        return _prove_y1_lemma(ts, zeros, nonzero, log), ["method: Y1 lemma"] + log
    if gy == "L":
        return _prove_l_lemma(ts, zeros, nonzero, log), ["method: L lemma"] + log
    return False, ["no proof method applies"]


def soundness(ts) -> bool:
    """prem(p_i, TS) vanishes on the stratum, or the row's family lemma holds (see soundness_proof)."""
    return soundness_proof(ts)[0]
