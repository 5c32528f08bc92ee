"""Re-derive and check the decomposition table from ES with sympy (build-and-check tool).

``p3p-classify derive --check`` runs :func:`run_checks` and exits 0 only if every
check passes.  Each check recomputes something from p1, p2 and compares it with
the table, or proves an identity the case split relies on.  sympy is imported here
only, never by :func:`p3p_classify.solve`.
"""
from __future__ import annotations

import time

import sympy as sp

from .decomposition import FREE, PARAMETERS, POLYNOMIALS, TABLE, UNKNOWNS

__all__ = ["run_checks", "table_polynomial", "soundness"]

SYMS = sp.symbols(PARAMETERS + UNKNOWNS)
p, q, r, a, b, x, y = SYMS
P1 = (1 - a) * y**2 - a * x**2 - p * y + a * r * x * y + 1
P2 = (1 - b) * x**2 - b * y**2 - q * x + b * r * x * y + 1


def _namespace():
    ns = dict(zip(PARAMETERS + UNKNOWNS, SYMS))
    for name, text in POLYNOMIALS.items():
        ns[name] = sp.expand(eval(text, {"__builtins__": {}}, ns))  # noqa: S307 - project data
    return ns


_NS = None


def table_polynomial(name: str) -> sp.Expr:
    global _NS
    if _NS is None:
        _NS = _namespace()
    return _NS[name]


T = table_polynomial


def _zero(expr) -> bool:
    return sp.expand(expr) == 0


# ---- identities the case split rests on ------------------------------------------------------------

def check_es():
    """The table's p1, p2 are ES."""
    return _zero(T("p1") - P1) and _zero(T("p2") - P2)


def check_resultant():
    """R = Res_y(p1, p2), coefficient by coefficient (a0..a4)."""
    return _zero(sp.resultant(P1, P2, y) - T("R"))


def check_quartic_irreducible():
    """R is irreducible over Q(p, q, r, a, b) (as a polynomial over Z[p,q,r,a,b])."""
    factors = sp.factor_list(T("R"))[1]
    return len(factors) == 1 and factors[0][1] == 1


def check_linear_combination():
    """L = b p1 + (1-a) p2 is linear in y with initial b (r x - p)."""
    return _zero(b * P1 + (1 - a) * P2 - T("L")) and sp.degree(T("L"), y) == 1


def check_bezout():
    """S (r x - p) + r^4 R = K^2 and Y1 = S L + b r^4 R y: Y1 lies in (p1, p2) and b0 = b K^2."""
    return (_zero(T("S") * (r * x - p) + r**4 * T("R") - T("K") ** 2)
            and _zero(T("Y1") - T("S") * T("L") - b * r**4 * T("R") * y)
            and sp.degree(T("Y1"), y) == 1 and _zero(sp.Poly(T("Y1"), y).coeffs()[0] - T("b0")))


def check_main_branch_lemma():
    """Res_y(L, p2) = -b R: so on Zero(R, Y1) with b K^2 != 0, S != 0 forces L = 0, then p2 = 0, then p1 = 0."""
    return _zero(sp.resultant(T("L"), P2, y) + b * T("R"))


def check_k_line():
    """r^2 Q(p/r) = -K and r^4 R(p/r) = K^2: x = p/r solves L exactly when K = 0."""
    return (_zero(sp.expand(r**2 * T("Q").subs(x, p / r)) + T("K"))
            and _zero(sp.expand(r**4 * T("R").subs(x, p / r)) - T("K") ** 2))


def check_r8():
    """r^4 R = (r x - p)^2 R8 + K * (linear in x), and lc(R8) = r^2 a0."""
    rem = sp.expand(r**4 * T("R") - (r * x - p) ** 2 * T("R8"))
    lin = sp.Poly(rem, x)
    return lin.degree() <= 1 and all(sp.rem(c, T("K"), a) == 0 for c in lin.all_coeffs())


def check_cubic():
    """On a0 = 0 the quartic is parallel to the seed cubic a5..a8: all 2x2 minors vanish modulo a0."""
    A = [T(f"a{i}") for i in range(1, 5)]
    S = [T(f"a{i}") for i in range(5, 9)]
    return all(sp.prem(sp.expand(A[i] * S[j] - A[j] * S[i]), T("a0"), a) == 0
               for i in range(4) for j in range(i + 1, 4))


def check_b_zero():
    """b = 0: p2 = x^2 - q x + 1, independent of y."""
    return _zero(P2.subs(b, 0) - (x**2 - q * x + 1))


def check_curve_locus():
    """R = 0 identically with b != 0 forces the rays to be coplanar (b^2 G lies in the ideal of a0..a4)."""
    G = sp.groebner([T(f"a{i}") for i in range(5)], a, b, p, q, r, order="lex")
    return G.contains(sp.expand(b**2 * T("G")))


def check_gram():
    """det(Gram of the unit rays) = (4 - p^2 - q^2 - r^2 + p q r)/4 = -G/4; I0 = G + 3 is something else."""
    Gm = sp.Matrix([[1, r / 2, q / 2], [r / 2, 1, p / 2], [q / 2, p / 2, 1]])
    return _zero(Gm.det() + T("G") / 4) and _zero(T("I0") - T("G") - 3)


# ---- every set is sound on its stratum ------------------------------------------------------------

def soundness(ts) -> bool:
    """prem(p_i, TS) vanishes on the stratum (membership in the saturated stratum ideal).

    Sets with the main branch's y-equation Y1 are sound by check_bezout + check_main_branch_lemma
    (their x-polynomial is R or, modulo a0, parallel to it: check_cubic); the rest by pseudo-division.
    """
    fx, gy = ts.chain
    if gy == "Y1":
        # b0 = b K^2 must not vanish on the stratum (b = 1 on TS19)
        return "K" in ts.nonzero and ("b" in ts.nonzero or "bm1" in ts.zero) and fx in ("R", "cubic")
    zeros = [T(c) if c not in PARAMETERS else SYMS[PARAMETERS.index(c)] for c in ts.zero]
    nonzeros = [T(c) if c not in PARAMETERS else SYMS[PARAMETERS.index(c)] for c in ts.nonzero]
    for P in (P1, P2):
        rem = P
        if gy != FREE:
            g = T(gy)
            if sp.degree(g, y) > 0:
                rem = sp.prem(rem, g, y)
        if fx != FREE:
            rem = sp.prem(sp.expand(rem), T(fx), x) if sp.degree(T(fx), x) > 0 else rem
        rem = sp.expand(rem)
        if rem == 0:
            continue
        coeffs = sp.Poly(rem, x, y).coeffs()
        subs = _linear_solution(zeros)
        if subs is not None:  # the stratum is a graph over the other parameters: substitute
            if all(sp.cancel(sp.sympify(c).subs(subs)) == 0 for c in coeffs):
                continue
            return False
        t = sp.Symbol("t_sat")
        ideal = zeros + [1 - t * sp.Mul(*nonzeros)] if nonzeros else zeros
        if not ideal:
            return False
        G = sp.groebner(ideal, t, a, b, r, q, p, order="grevlex")
        if not all(G.contains(sp.expand(c)) for c in coeffs):
            return False
    return True


def _linear_solution(zeros):
    """Solve the stratum equations for a and/or b when each is linear in one of them (else None)."""
    subs = {}
    for z in zeros:
        z = sp.expand(sp.sympify(z).subs(subs))
        for var in (a, b, r, p, q):
            if var not in subs and sp.degree(z, var) == 1:
                c1, c0 = sp.Poly(z, var).all_coeffs()
                if not c1.free_symbols & {var}:
                    subs[var] = sp.cancel(-c0 / c1)
                    break
        else:
            return None
    for k in list(subs):  # back-substitute so every value is in the free parameters
        subs[k] = sp.cancel(sp.sympify(subs[k]).subs(subs))
    return subs


IDENTITIES = [check_es, check_resultant, check_quartic_irreducible, check_linear_combination, check_bezout,
              check_main_branch_lemma,
              check_k_line, check_r8, check_cubic, check_b_zero, check_curve_locus, check_gram]


def run_checks(verbose: bool = False) -> tuple[bool, str]:
    t0 = time.time()
    failed = []
    for check in IDENTITIES:
        ok = check()
        if verbose:
            print(f"{'ok  ' if ok else 'FAIL'} {check.__name__}: {check.__doc__.strip().splitlines()[0]}")
        if not ok:
            failed.append(check.__name__)
    for ts in TABLE:
        ok = soundness(ts)
        if verbose:
            print(f"{'ok  ' if ok else 'FAIL'} sound {ts.name} (C{ts.component}, {ts.provenance})")
        if not ok:
            failed.append(f"sound:{ts.name}")
    n = len(IDENTITIES) + len(TABLE)
    summary = (f"derive --check: {n - len(failed)}/{n} checks passed "
               f"({len(IDENTITIES)} identities, {len(TABLE)} sets sound) in {time.time() - t0:.1f} s")
    if failed:
        summary += "; FAILED: " + ", ".join(failed)
    return not failed, summary
