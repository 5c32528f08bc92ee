"""Re-derive and check the decomposition table from ES (build-and-check tool).

``p3p-classify derive --check`` runs :func:`run_checks` and exits 0 only if every
check passes; ``derive --list`` names the checks and ``derive --check --only NAME``
runs one.  Each check recomputes something from p1, p2 and compares it with the
table, or proves an identity the case split relies on.  All of it is exact polynomial
arithmetic in Z[p, q, r, a, b, x, y] with python-flint (fmpz_mpoly: products,
exact division, resultants, factorisation, and pseudo-division written out here);
sympy is used only for Groebner bases of small ideals (check_curve_locus and the
rare degenerate sub-cases of the soundness proofs) and for the Gram determinant.
sympy is imported here only, never by :func:`p3p_classify.engine.solve`.

Soundness of a set (``sound:TSn``) means: at every parameter point of its stratum,
every (x, y) with f(x) = 0, g(x, y) = 0 and init_y(g)(x) != 0 solves p1 = p2 = 0
(the initial is taken on the stratum, as the solver does).  See :func:`soundness`.

Completeness (``complete:TSn``, ``check_case_split``, ``check_common_factor_locus``) means: at every
parameter point, every solution of ES lies in a set that applies there.  ``check_case_split`` walks a case
tree over the table's conditions that reaches every point; ``complete:TSn`` proves that the row gives every
solution of its share ("all", or those off / on the line r x = p); ``check_common_factor_locus`` finds every
point where p1, p2 share a factor (TS15, TS17, TS18).  ``check_table1_bounds`` proves every row's bound.
See :func:`completeness_proof`, :func:`case_split_proof`, :func:`bound_proof` and docs/decomposition.md.
"""
from __future__ import annotations

import time

import flint
import sympy as sp
from flint.utils.flint_exceptions import DomainError

from p3p_classify.table.decomposition import FREE, PARAMETERS, POLYNOMIALS, TABLE, UNKNOWNS

__all__ = ["CHECKS", "run_checks", "table_polynomial", "flint_polynomial", "soundness", "soundness_proof",
           "completeness_proof", "case_split_proof", "bound_proof", "prem", "check_names"]

SYMS = sp.symbols(PARAMETERS + UNKNOWNS)
p, q, r, a, b, x, y = SYMS
_P1_TEXT = "(1 - a)*y**2 - a*x**2 - p*y + a*r*x*y + 1"   # ES itself, independent of the table
_P2_TEXT = "(1 - b)*x**2 - b*y**2 - q*x + b*r*x*y + 1"
P1 = sp.sympify(_P1_TEXT, locals=dict(zip(PARAMETERS + UNKNOWNS, SYMS)))
P2 = sp.sympify(_P2_TEXT, locals=dict(zip(PARAMETERS + UNKNOWNS, SYMS)))


def _namespace():
    ns = dict(zip(PARAMETERS + UNKNOWNS, SYMS))
    for name, text in POLYNOMIALS.items():
        ns[name] = sp.expand(eval(text, {"__builtins__": {}}, ns))  # noqa: S307 - project data
    return ns


_NS: dict = {}


def table_polynomial(name: str) -> sp.Expr:
    """A POLYNOMIALS entry as a sympy expression (re-evaluated whenever the table changes)."""
    key = tuple(POLYNOMIALS.items())
    if key not in _NS:
        _NS.clear()
        _NS[key] = _namespace()
    return _NS[key][name]


T = table_polynomial


def _zero(expr) -> bool:
    return sp.expand(expr) == 0


# ---- exact polynomial arithmetic with python-flint (fmpz_mpoly) -----------------------------------
#
# Everything below is exact arithmetic in Z[p, q, r, a, b, x, y]; nothing is evaluated numerically.

_VARS = PARAMETERS + UNKNOWNS
_CTX = flint.fmpz_mpoly_ctx.get(_VARS, "lex")
_GEN = dict(zip(_VARS, _CTX.gens()))
_IX = {v: i for i, v in enumerate(_VARS)}
_ELIMINATE = ("a", "b", "r", "p", "q")   # variables a stratum equation may be solved for
_ZERO = _CTX.from_dict({})
_FL_CACHE: dict = {}


def flint_polynomial(name: str):
    """A POLYNOMIALS entry (or a variable) as an fmpz_mpoly, evaluated from the table's text."""
    key = tuple(POLYNOMIALS.items())   # re-evaluated whenever the table changes (tests mutate it)
    ns = _FL_CACHE.get(key)
    if ns is None:
        ns = dict(_GEN)
        for nm, text in POLYNOMIALS.items():
            ns[nm] = eval(text, {"__builtins__": {}}, ns)  # noqa: S307 - project data
        _FL_CACHE.clear()
        _FL_CACHE[key] = ns
    return ns[name]


F = flint_polynomial


def _coeffs(f, v: str) -> list:
    """Coefficients of f as a polynomial in v (index = degree), each free of v."""
    i = _IX[v]
    groups: dict[int, dict] = {}
    for mono, c in f.to_dict().items():
        m = list(mono)
        d, m[i] = m[i], 0
        groups.setdefault(d, {})[tuple(m)] = c
    if not groups:
        return []
    return [_CTX.from_dict(groups[d]) if d in groups else _ZERO for d in range(max(groups) + 1)]


def _from_coeffs(cs: list, v: str):
    t = _GEN[v]
    return sum((c * t**i for i, c in enumerate(cs) if c != 0), _ZERO)


def _deg(f, v: str) -> int:
    return -1 if f == 0 else f.degrees()[_IX[v]]


def prem(f, g, v: str):
    """Pseudo-remainder of f by g in v: lc_v(g)^k f = A g + prem(f, g), deg_v prem < deg_v g."""
    fc, gc = _coeffs(f, v), _coeffs(g, v)
    dg, lc = len(gc) - 1, gc[-1]
    while fc and len(fc) - 1 >= dg:
        t, s = fc[-1], len(fc) - 1 - dg
        fc = [lc * c for c in fc]
        for j in range(dg + 1):
            fc[s + j] -= t * gc[j]
        while fc and fc[-1] == 0:
            fc.pop()
    return _from_coeffs(fc, v)


def divides(d, f) -> bool:
    """d | f exactly in Z[...] (hence in Q[...]: d is made primitive first)."""
    if d == 0:
        return f == 0
    try:
        _ = f / d.primitive()[1]
    except DomainError:
        return False
    return True


def _uncertified(h, nonzero: list):
    """None if h vanishes nowhere on the stratum, else an irreducible factor of h not known to be nonzero.

    h is known to be nonzero when each of its irreducible factors divides a polynomial that the stratum
    declares nonzero (a constant is nonzero).
    """
    if h == 0:
        return h
    for fac, _ in h.factor()[1]:
        if not fac.is_constant() and not any(n != 0 and divides(fac, n) for n in nonzero):
            return fac
    return None


def _essential(z, nonzero):
    """The product of the distinct irreducible factors of z not known to be nonzero (None if there are none).

    On the stratum z = 0 holds exactly when this product vanishes.
    """
    if z.is_constant():
        return None if z != 0 else z
    prod = None
    for fac, _ in z.factor()[1]:
        if _uncertified(fac, nonzero) is not None:
            prod = fac if prod is None else prod * fac
    return prod


class _Stratum:
    """Zero conditions solved one variable at a time (a triangular set in the parameters).

    Each elimination z(v) = c*v + c0 has an initial c that is nonzero on the stratum (proven from the
    nonzero list reduced by the earlier eliminations).  At most one zero condition may remain; it is used
    only by exact division, so it needs no initial (its factors known to be nonzero are dropped first).
    reduce(F) = c1^k1 ... F modulo the eliminations: at every stratum point it is a nonzero multiple of F.
    If two or more conditions remain, ``split_on`` is an initial that may vanish (the caller splits on it)
    or None (the method does not apply).
    """

    def __init__(self, zeros: list, nonzero: list):
        self.elims: list = []
        self.empty = False
        self.split_on = None
        self.left: list = []
        nonzero = list(nonzero)
        pending = list(zeros)
        progress = True
        while progress and pending:
            progress = False
            for z in pending:
                zr = self.reduce(z)
                if zr == 0:                       # implied by the eliminations
                    pending.remove(z)
                    progress = True
                    break
                zr = _essential(zr, nonzero)
                if zr is None:                    # z cannot vanish on the stratum: no stratum points
                    self.empty = True
                    return
                for v in _ELIMINATE:
                    if _deg(zr, v) == 1 and _uncertified(_coeffs(zr, v)[1], nonzero) is None:
                        self.elims.append((zr, v))
                        nonzero = [prem(n, zr, v) for n in nonzero]
                        pending.remove(z)
                        progress = True
                        break
                if progress:
                    break
        if any(n == 0 for n in nonzero):          # a nonzero condition vanishes on the whole stratum
            self.empty = True
            return
        self.nonzero = nonzero
        for z in pending:
            z = _essential(self.reduce(z), nonzero)
            if z is None:
                self.empty = True
                return
            self.left.append(z)
        if len(self.left) > 1:   # split on an initial that is not itself one of the remaining conditions
            for z in self.left:
                for v in _ELIMINATE:
                    if _deg(z, v) == 1:
                        phi = _uncertified(_coeffs(z, v)[1], nonzero)
                        if phi is not None and not any(divides(w, phi) for w in self.left):
                            self.split_on = phi
                            return

    def reduce(self, f):
        for z, v in self.elims:
            if _deg(f, v) > 0:
                f = prem(f, z, v)
        return f

    def reduce_coefficients(self, f):
        """reduce(f), then drop the (x, y)-terms whose coefficient the remaining condition divides."""
        f = self.reduce(f)
        if len(self.left) != 1:
            return f
        ix, iy = _IX["x"], _IX["y"]
        groups: dict = {}
        for mono, c in f.to_dict().items():
            groups.setdefault((mono[ix], mono[iy]), {})[mono] = c
        out = _ZERO
        for terms in groups.values():
            part = _CTX.from_dict(terms)
            if not divides(self.left[0], part):
                out += part
        return out

    def vanishes(self, f) -> bool | None:
        """f reduced to 0 (True), not to 0 (False), or undecidable here (None: two conditions left)."""
        f = self.reduce(f)
        if not self.left:
            return f == 0
        if len(self.left) == 1:
            return divides(self.left[0], f)
        return None


def _es():
    ns = dict(_GEN)
    return [eval(t, {"__builtins__": {}}, ns) for t in (_P1_TEXT, _P2_TEXT)]  # noqa: S307


def _condition(name: str):
    return _GEN[name] if name in _GEN else F(name)


def _to_sympy(f):
    return sp.sympify(str(f).replace("^", "**"), locals=dict(zip(PARAMETERS + UNKNOWNS, SYMS)))


# ---- identities the case split rests on ------------------------------------------------------------

def _at_x_equals_p_over_r(f, k: int):
    """r^k f(p/r) for f of degree <= k in x (exact: the substitution, homogenised)."""
    cs = _coeffs(f, "x")
    assert len(cs) - 1 <= k
    return sum((c * _GEN["p"]**i * _GEN["r"]**(k - i) for i, c in enumerate(cs)), _ZERO)


def check_es():
    """The table's p1, p2 are ES."""
    P1f, P2f = _es()
    return F("p1") == P1f and F("p2") == P2f


def check_resultant():
    """R = Res_y(p1, p2), coefficient by coefficient (a0..a4)."""
    P1f, P2f = _es()
    return P1f.resultant(P2f, "y") == F("R")


def check_quartic_irreducible():
    """R is irreducible over Q(p, q, r, a, b) (as a polynomial over Z[p,q,r,a,b])."""
    content, factors = F("R").factor()
    return abs(int(content)) == 1 and len(factors) == 1 and factors[0][1] == 1 and _deg(F("R"), "x") == 4


def check_linear_combination():
    """L = b p1 + (1-a) p2 is linear in y with initial b (r x - p)."""
    P1f, P2f = _es()
    L = F("L")
    return (L == _GEN["b"] * P1f + (1 - _GEN["a"]) * P2f and _deg(L, "y") == 1
            and _coeffs(L, "y")[1] == _GEN["b"] * (_GEN["r"] * _GEN["x"] - _GEN["p"]))


def check_bezout():
    """S (r x - p) + r^4 R = K^2 and Y1 = S L + b r^4 R y: Y1 lies in (p1, p2) and b0 = b K^2."""
    rr, bb = _GEN["r"], _GEN["b"]
    Y1 = F("Y1")
    return (F("S") * (rr * _GEN["x"] - _GEN["p"]) + rr**4 * F("R") == F("K") ** 2
            and Y1 == F("S") * F("L") + bb * rr**4 * F("R") * _GEN["y"]
            and _deg(Y1, "y") == 1 and _coeffs(Y1, "y")[1] == F("b0") == bb * F("K") ** 2)


def check_main_branch_lemma():
    """Res_y(L, p2) = -b R: so on Zero(R, Y1) with b K^2 != 0, S != 0 forces L = 0, then p2 = 0, then p1 = 0."""
    return F("L").resultant(_es()[1], "y") == -_GEN["b"] * F("R")


def check_k_line():
    """r^2 Q(p/r) = -K and r^4 R(p/r) = K^2: x = p/r solves L exactly when K = 0."""
    return (_at_x_equals_p_over_r(F("Q"), 2) == -F("K")
            and _at_x_equals_p_over_r(F("R"), 4) == F("K") ** 2)


def check_r8():
    """r^4 R = (r x - p)^2 R8 + K * (linear in x), and lc(R8) = r^2 a0 (exact division by K, python-flint)."""
    rr, xx = _GEN["r"], _GEN["x"]
    rem = rr**4 * F("R") - (rr * xx - _GEN["p"]) ** 2 * F("R8")
    if not divides(F("K"), rem):
        return False
    lin = rem / F("K").primitive()[1]
    return _deg(lin, "x") <= 1 and _deg(F("R8"), "x") == 2 and _coeffs(F("R8"), "x")[-1] == rr**2 * F("a0")


def check_cubic():
    """On a0 = 0 the quartic is parallel to the seed cubic a5..a8: all 2x2 minors are divisible by a0."""
    A = [F(f"a{i}") for i in range(1, 5)]
    C = [F(f"a{i}") for i in range(5, 9)]
    return all(divides(F("a0"), A[i] * C[j] - A[j] * C[i]) for i in range(4) for j in range(i + 1, 4))


def check_b_zero():
    """b = 0: p2 = x^2 - q x + 1, independent of y."""
    P2f = _es()[1]
    return P2f.subs({"b": 0}) == _GEN["x"] ** 2 - _GEN["q"] * _GEN["x"] + 1


def check_curve_locus():
    """R = 0 identically with b != 0 forces the rays to be coplanar (b^2 G lies in the ideal of a0..a4)."""
    G = sp.groebner([_to_sympy(F(f"a{i}")) for i in range(5)], a, b, p, q, r, order="lex")
    return G.contains(sp.expand(b**2 * _to_sympy(F("G"))))


def check_gram():
    """det(Gram of the unit rays) = (4 - p^2 - q^2 - r^2 + p q r)/4 = -G/4; I0 = G + 3 is something else."""
    Gm = sp.Matrix([[1, r / 2, q / 2], [r / 2, 1, p / 2], [q / 2, p / 2, 1]])
    return _zero(Gm.det() + _to_sympy(F("G")) / 4) and F("I0") == F("G") + 3


# ---- every set is sound on its stratum ------------------------------------------------------------
#
# Three proof methods, all exact:
#   chain      pseudo-divide p1, p2 by g (in y), then by f (in x), then reduce modulo the stratum (a triangular
#              set in the parameters, see _Stratum): the result is 0.  Every initial used is proven nonzero on
#              the stratum from its nonzero list; where an initial may vanish, the stratum is split on it.
#   Y1 lemma   (main-branch rows, y-equation Y1 = b0 y + S Q): Y1 = S L + b r^4 R y, S (r x - p) + r^4 R = K^2,
#              prem_y(p1, L) = (1-a) R, prem_y(p2, L) = -b R, with b0 = b K^2 nonzero on the stratum.
#   L lemma    (rows with y-equation L): prem_y(p1, L) = (1-a) R, prem_y(p2, L) = -b R exactly, and R lies in
#              the ideal of the x-polynomial and the stratum (R itself; r^4 R = (r x - p)^2 R8 + K lin; or the
#              coefficients a0..a4 of R are the stratum), with init_y(L) not identically 0 on the stratum.

def _ideal_contains(gens, targets, nonzero) -> bool:
    """Each target lies in (gens) : (prod nonzero)^oo (sympy Groebner basis; used on tiny ideals only)."""
    t = sp.Symbol("t_sat")
    ideal = [_to_sympy(g) for g in gens]
    if nonzero:
        ideal.append(1 - t * sp.Mul(*[_to_sympy(n) for n in nonzero]))
    G = sp.groebner(ideal, t, x, y, a, b, r, q, p, order="grevlex")
    return all(G.contains(sp.expand(_to_sympy(c))) for c in targets)


_MAX_SPLITS = 6


def _short(f, n: int = 60) -> str:
    t = str(f)
    return t if len(t) <= n else t[:n] + f"... ({len(f)} terms)"


def _prove_chain(zeros: list, nonzero: list, f, g, log: list, depth: int = 0):
    """True: proven; False: some pseudo-remainder is not 0 on the stratum; None: method does not apply."""
    st = _Stratum(zeros, nonzero)
    pad = "  " * (depth + 1)
    if st.empty:
        log.append(f"{pad}no stratum points (a condition that must vanish cannot)")
        return True
    nz = st.nonzero

    def split(phi, why):
        if depth >= _MAX_SPLITS:
            log.append(f"{pad}gave up: too many case splits")
            return None
        log.append(f"{pad}split on {_short(phi)} ({why}):")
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
        if _deg(fr, "x") <= 0:
            bad = _uncertified(fr, nz)
            if bad is None:
                log.append(f"{pad}x-polynomial is a nonzero constant here: no solutions")
                return True
            return split(bad, "x-polynomial constant")
        bad = _uncertified(_coeffs(fr, "x")[-1], nz)
        if bad is not None:
            return split(bad, "leading coefficient of the x-polynomial")
    gr = None if g is None else st.reduce_coefficients(g)
    if gr is not None:
        if gr == 0:
            return None
        if _deg(gr, "y") == 0:
            # no isolated points; a root x0 with g(x0) = 0 makes the whole line x = x0 a claimed curve:
            # each y-coefficient of p1, p2 must lie in (stratum, f, g)
            targets = [c for P in _es() for c in _coeffs(P, "y")]
            gens = list(zeros) + st.left + [gr] + ([fr] if fr is not None else [])
            ok = _ideal_contains(gens, targets, nz)
            log.append(f"{pad}y-polynomial free of y here: p1, p2 lie in (stratum, f, g): {ok}")
            return ok
        init_x = [c for c in _coeffs(_coeffs(gr, "y")[-1], "x") if c != 0]
        if all(_uncertified(c, nz) is not None for c in init_x):
            return split(_uncertified(init_x[-1], nz), "init_y(g) may vanish identically in x")
    for i, P in enumerate(_es(), 1):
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
               + (f"; exact division by {_short(st.left[0])}" if st.left else "") + ")")
    return True


def _prem_by_l_is_r() -> bool:
    """prem_y(p1, L) = (1-a) R and prem_y(p2, L) = -b R, exactly."""
    P1f, P2f = _es()
    L, R = F("L"), F("R")
    return prem(P1f, L, "y") == (1 - _GEN["a"]) * R and prem(P2f, L, "y") == -_GEN["b"] * R


def _prove_y1_lemma(ts, zeros, nonzero, log) -> bool:
    st = _Stratum(zeros, nonzero)
    if st.empty:
        log.append("  stratum empty")
        return True
    Y1, L, R, S, K = F("Y1"), F("L"), F("R"), F("S"), F("K")
    rr, bb = _GEN["r"], _GEN["b"]
    steps = {
        "Y1 = S L + b r^4 R y": Y1 == S * L + bb * rr**4 * R * _GEN["y"],
        "S (r x - p) + r^4 R = K^2": S * (rr * _GEN["x"] - _GEN["p"]) + rr**4 * R == K**2,
        "L = b p1 + (1-a) p2": L == bb * _es()[0] + (1 - _GEN["a"]) * _es()[1],
        "prem_y(p_i, L) = (1-a) R, -b R": _prem_by_l_is_r(),
        "init_y(Y1) = b K^2, nonzero on the stratum": (_coeffs(Y1, "y")[-1] == bb * K**2 and _deg(Y1, "y") == 1
                                                        and _uncertified(st.reduce(bb * K**2), st.nonzero) is None),
    }
    fx = ts.chain[0]
    if fx == "cubic":   # on a0 = 0 with a5 != 0: a5 R = a1 cubic + a0 (...), so roots of the cubic are roots of R
        A = [F(f"a{i}") for i in range(1, 5)]
        C = [F(f"a{i}") for i in range(5, 9)]
        steps["cubic = a5 x^3 + a6 x^2 + a7 x + a8"] = F("cubic") == _from_coeffs(C[::-1], "x")
        steps["a0 = 0 and a5 != 0 on the stratum"] = (st.vanishes(F("a0")) is True or "a0" in ts.zero) and \
            _uncertified(st.reduce(F("a5")), st.nonzero) is None
        steps["a_i a_{5+j} - a_j a_{5+i} divisible by a0"] = all(
            divides(F("a0"), A[i] * C[j] - A[j] * C[i]) for i in range(4) for j in range(i + 1, 4))
    elif fx != "R":
        steps["x-polynomial is R or the cubic"] = False
    for what, ok in steps.items():
        log.append(f"  {'ok  ' if ok else 'FAIL'} {what}")
    return all(steps.values())


def _prove_l_lemma(ts, zeros, nonzero, log) -> bool:
    st = _Stratum(zeros, nonzero)
    if st.empty:
        log.append("  stratum empty")
        return True
    L, R = F("L"), F("R")
    steps = {"prem_y(p1, L) = (1-a) R, prem_y(p2, L) = -b R": _prem_by_l_is_r()}
    fx = ts.chain[0]
    if fx == "R":
        steps["x-polynomial is R"] = True
    elif fx == "R8":
        K, rr = F("K"), _GEN["r"]
        rem = rr**4 * R - (rr * _GEN["x"] - _GEN["p"]) ** 2 * F("R8")
        steps["r^4 R - (r x - p)^2 R8 divisible by K"] = divides(K, rem)
        steps["K = 0 on the stratum"] = "K" in ts.zero or st.vanishes(K) is True
        steps["r != 0 on the stratum"] = _uncertified(st.reduce(rr), st.nonzero) is None
    elif fx == FREE:   # R vanishes identically: each coefficient is a zero condition
        steps["each x-coefficient of R vanishes on the stratum"] = all(
            c in zeros or st.vanishes(c) is True for c in _coeffs(R, "x"))
    else:
        steps["x-polynomial is R, R8 or free"] = False
    init_x = [c for c in _coeffs(st.reduce(_coeffs(L, "y")[-1]), "x") if c != 0]
    if any(_uncertified(c, st.nonzero) is None for c in init_x):
        steps["init_y(L) not identically 0 on the stratum"] = True
    else:   # where every coefficient of init_y(L) vanishes: show there are no stratum points
        steps["no stratum point with init_y(L) = 0 identically (Groebner)"] = _ideal_contains(
            list(zeros) + init_x, [_CTX.from_dict({(0,) * len(_VARS): 1})], nonzero)
    for what, ok in steps.items():
        log.append(f"  {'ok  ' if ok else 'FAIL'} {what}")
    return all(steps.values())


def soundness_proof(ts) -> tuple[bool, list[str]]:
    """Prove that Zero(TS/T) solves ES at every point of the set's stratum; returns (ok, proof log).

    The pseudo-remainder chain is tried first.  Where it does not apply (two stratum equations that cannot
    be solved for a variable with a nonzero initial, e.g. K = a0 = 0), the row's family lemma is used: the
    Y1 lemma for y-equation Y1, the L lemma for y-equation L.  The stratum's ``unless`` carve-outs are not
    used: soundness is proven on the larger stratum.
    """
    zeros = [_condition(c) for c in ts.zero]
    nonzero = [_condition(c) for c in ts.nonzero]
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


# ---- every parameter point: curves, the case split, completeness and the Table 1 bounds ------------
#
# Soundness (above) says each set gives solutions of ES.  Completeness says the sets that apply at a point
# give ALL of them.  It rests on three kinds of exact computation:
#   check_common_factor_locus  the parameter points where p1, p2 share a factor (a curve of solutions) are
#                              exactly TS15's stratum (b != 0) and TS17's, TS18's (b = 0);
#   check_case_split           a case tree over the table's conditions reaches every parameter point; at each
#                              leaf the rows that apply there (with their `unless` carve-outs) have shares that
#                              together are all solutions;
#   complete:TSn               every solution of ES in the row's share, at a point where the row applies, lies in
#                              Zero(TS/T): its x-polynomial vanishes there, and its y-polynomial, with a nonzero
#                              initial.
# A share is "all", "r x != p" (the solutions off the line x = p/r) or "r x = p" (those on it).

ALL, OFF_LINE, ON_LINE = "all", "r x != p", "r x = p"
SHARE = {"TS8": OFF_LINE, "TS10": OFF_LINE, "TS15": OFF_LINE, "TS16": OFF_LINE,
         "TS11": ON_LINE, "TS17": ON_LINE, "TS18": ON_LINE}


def _row(name: str):
    return next(ts for ts in TABLE if ts.name == name)


def _xline():
    return _GEN["r"] * _GEN["x"] - _GEN["p"]


def _sp_groebner(polys, *gens):
    return sp.groebner([_to_sympy(g) for g in polys], *gens, order="lex")


def _b0_lines():
    """b = 0: V(1 - a, a r x - p, 1 - a x^2, x^2 - q x + 1) = V(J+) u V(J-), J+- = (a - 1, x -+ 1, q -+ 2, p -+ r).

    The generators are the y-coefficients of p1 and p2 at b = 0.  Proof: I lies in J+ and in J- (substitution),
    and every product u v (u in J+, v in J-) lies in I (sympy Groebner basis).  Returns (ok, J+, J-).
    """
    g = _GEN
    P1f, P2f = _es()
    I = _coeffs(P1f.subs({"b": 0}), "y") + [P2f.subs({"b": 0})]
    J = {s: [g["a"] - 1, g["x"] - s, g["q"] - 2 * s, g["p"] - s * g["r"]] for s in (1, -1)}
    ok = all(sp.expand(_to_sympy(c).subs({a: 1, x: s, q: 2 * s, p: s * r})) == 0 for s in (1, -1) for c in I)
    G = _sp_groebner(I, p, q, a, x, r)
    ok = ok and all(G.contains(sp.expand(_to_sympy(u * v))) for u in J[1] for v in J[-1])
    return ok, J[1], J[-1]


def check_common_factor_locus():
    """p1, p2 share a factor exactly on TS15's stratum (b != 0, R = 0 identically) and on TS17's, TS18's (b = 0).

    b != 0: the y^2-coefficient of p2 is -b, so a common factor has positive degree in y; that happens exactly
    when the resultant in y of the specialised p1, p2 is 0.  R is that resultant times a nonzero factor at every
    such point: R(a=1) = -b Res_y(p1(a=1), p2(a=1)) (p1 of y-degree 1), R(a=1, p=r=0) = b^2 (1-x^2)^2 (y-degree 0),
    and elsewhere both y-degrees are 2.  So the locus is a0 = .. = a4 = 0, b != 0: TS15's zero/nonzero lists.
    b = 0: p2 = x^2 - q x + 1 is free of y, so a common factor is x - x0 with p2(x0) = 0 and p1(x0, y) = 0 for all y;
    by _b0_lines that is x = 1 with a = 1, q = 2, p = r (TS17) or x = -1 with a = 1, q = -2, p = -r (TS18).
    """
    g = _GEN
    P1f, P2f = _es()
    R, bb = F("R"), g["b"]
    ok = _coeffs(P2f, "y")[2] == -bb and check_resultant()
    ok = ok and R.subs({"a": 1}) == -bb * P1f.subs({"a": 1}).resultant(P2f.subs({"a": 1}), "y")
    ok = ok and R.subs({"a": 1, "p": 0, "r": 0}) == bb**2 * (1 - g["x"] ** 2) ** 2
    ts15 = _row("TS15")
    ok = ok and ts15.chain[0] == FREE and ts15.nonzero == ("b",) and \
        sorted(str(_condition(c)) for c in ts15.zero) == sorted(str(c) for c in _coeffs(R, "x"))
    lines_ok, Jp, Jm = _b0_lines()
    ok = ok and lines_ok
    for name, J in (("TS17", Jp), ("TS18", Jm)):
        ts = _row(name)
        if ts.chain[0] == FREE or ts.chain[1] != FREE or ts.nonzero:
            return False
        mine = [_condition(c) for c in ts.zero] + [F(ts.chain[0])]
        ok = ok and _sp_groebner(mine, p, q, a, b, x, r).exprs == _sp_groebner([bb] + J, p, q, a, b, x, r).exprs
    return bool(ok)


def check_curve_is_a_line():
    """On K = 0: r^2 L + K = (r x - p)(b r^2 y + H), H linear in x; so at a TS15 point (r != 0) the curve is one line.

    A common factor of p1, p2 divides L = b p1 + (1-a) p2 and has positive degree in y (b != 0), so it is the line
    b r^2 y + H = 0.  TS15 gives it off x = p/r, TS11 gives its point on x = p/r.  (On TS15 with r = 0, a + b = 1
    makes L itself linear, and p != 0 there: sound:TS15.)
    """
    rr = _GEN["r"]
    num = rr**2 * F("Q") + F("K")
    if not divides(_xline(), num):
        return False
    H = num / _xline()
    return _deg(H, "x") == 1 and rr**2 * F("L") + F("K") == _xline() * (_GEN["b"] * rr**2 * _GEN["y"] + H)


# -- the case tree.  A node is (condition, subtree where it vanishes, subtree where it does not); a leaf is a
#    list of entries "ROW" or "ROW|U1|U2" (ROW applies there unless one of its `unless` rows U does, which then
#    applies instead), or "?TS17|TS18" (rows that apply exactly where their share has solutions), or None
#    (no parameter point: the conditions contradict each other, proven by _Stratum).
CASE_TREE = ("b",
             ("am1", ["TS16", "?TS17|TS18"], ["TS14"]),
             ("K",
              ("r",
               ("p", ("ab1", ["TS13"], ["TS9"]),
                     ("ab1", ("I8", ["TS5|TS15"], ["TS4"]), None)),    # r = 0: K = (a + b - 1) p^2
               ("a0", ["TS10|TS15", "TS11"], ["TS8", "TS11"])),
              ("a0", ("a5", ["TS12|TS3|TS6|TS19"], ["TS2"]), ["TS1"])))


def _leaves(node, zeros=(), nonzero=()):
    if node is None or isinstance(node, list):
        yield list(zeros), list(nonzero), node
        return
    cond, if_zero, if_nonzero = node
    yield from _leaves(if_zero, zeros + (cond,), nonzero)
    yield from _leaves(if_nonzero, zeros, nonzero + (cond,))


def _applies_on_leaf(ts, zeros, nonzero) -> bool:
    """Every zero condition of ts vanishes and every nonzero condition is nonzero, at every point of the leaf."""
    st = _Stratum([_condition(c) for c in zeros], [_condition(c) for c in nonzero])
    return (all(c in zeros or st.vanishes(_condition(c)) is True for c in ts.zero)
            and all(c in nonzero or _uncertified(st.reduce(_condition(c)), st.nonzero) is None for c in ts.nonzero))


def case_split_proof() -> tuple[bool, list[str]]:
    """Walk CASE_TREE: every leaf is empty or covered, with shares that add up to all solutions."""
    log, ok = [], True
    names = {ts.name for ts in TABLE}
    used = set()
    for zeros, nonzero, leaf in _leaves(CASE_TREE):
        where = ", ".join([f"{c} = 0" for c in zeros] + [f"{c} != 0" for c in nonzero])
        if leaf is None:
            empty = _Stratum([_condition(c) for c in zeros], [_condition(c) for c in nonzero]).empty
            log.append(f"{'ok  ' if empty else 'FAIL'} {where}: no parameter point")
            ok &= empty
            continue
        shares, good = set(), True
        for entry in leaf:
            conditional = entry.startswith("?")
            main, *alts = entry.lstrip("?").split("|")
            rows = [main] + alts
            if not all(n in names for n in rows):
                good = False
                continue
            used.update(rows)
            if conditional:   # TS17/TS18: the solutions with r x = p at b = 0, a = 1 lie on their lines
                good &= rows == ["TS17", "TS18"] and "am1" in zeros and "b" in zeros and check_common_factor_locus()
                s = ON_LINE
            else:
                good &= _applies_on_leaf(_row(main), zeros, nonzero) and set(alts) == set(_row(main).unless)
                s = ALL if all(SHARE.get(n, ALL) == ALL for n in rows) else OFF_LINE
                if any(SHARE.get(n, ALL) == ON_LINE for n in rows):
                    s = ON_LINE if all(SHARE.get(n, ALL) == ON_LINE for n in rows) else None
            if s == OFF_LINE and "r" in zeros and "p" in nonzero:
                s = ALL                                   # r = 0, p != 0: no solution has r x = p
            shares.add(s)
        good &= ALL in shares or {OFF_LINE, ON_LINE} <= shares
        log.append(f"{'ok  ' if good else 'FAIL'} {where}: {', '.join(leaf)}")
        ok &= good
    missing = names - used
    if missing:
        log.append(f"FAIL rows reached by no leaf: {', '.join(sorted(missing))}")
    return ok and not missing, log


def check_case_split():
    """Every parameter point is covered: the case tree over b, K, r, p, a + b - 1, I8, a0, a5 reaches every point,
    and at each leaf the rows that apply (with their `unless` carve-outs) split the solutions into shares that
    together are all of them; the leaf r = 0, p != 0, a + b != 1 of K = 0 is empty (K = (a+b-1) p^2 at r = 0).
    """
    return case_split_proof()[0]


# -- completeness of each row on its share

_MEMBERS = {   # polynomials that lie in the ideal (p1, p2), with the check that proves it
    "p1": lambda: F("p1") == _es()[0], "p2": lambda: F("p2") == _es()[1], "R": check_resultant,
    "L": check_linear_combination, "Y1": check_bezout,
}


def _init_ok(init, st, share) -> tuple[bool, str]:
    """init (in x and the parameters) is nonzero at every solution of the share."""
    if _deg(init, "x") <= 0:
        return _uncertified(init, st.nonzero) is None, "a parameter-only initial, nonzero on the stratum"
    if share == OFF_LINE and divides(_xline(), init):
        h = init / _xline()
        return (_deg(h, "x") <= 0 and _uncertified(h, st.nonzero) is None,
                "initial h (r x - p) with h nonzero on the stratum: nonzero on the share r x != p")
    return False, f"initial {_short(init)} may vanish at a solution"


def _multiple_of(E, f, st):
    """E = h f on the stratum (after reduction) with h free of x, y and nonzero there: h, or None."""
    Er = st.reduce_coefficients(E)
    fr = st.reduce_coefficients(f)
    if fr == 0:
        return None
    try:
        h = Er / fr.primitive()[1]
        if h * fr.primitive()[1] == Er and h.degrees()[_IX["x"]] == 0 and h.degrees()[_IX["y"]] == 0 \
                and _uncertified(h, st.nonzero) is None:
            return h
    except DomainError:
        pass
    return _ZERO + 1 if st.vanishes(Er - fr) is True else None


def _x_complete(ts, st, share) -> tuple[bool, str]:
    """Every solution's x0 (in the share) is a root of the row's x-polynomial."""
    fx = ts.chain[0]
    if fx == FREE:
        return True, "x is free"
    f = F(fx)
    if fx in _MEMBERS:
        ok = _MEMBERS[fx]() and _deg(st.reduce_coefficients(f), "y") <= 0
        return ok, f"{fx} lies in (p1, p2) and is free of y on the stratum"
    if fx == "cubic":
        # a5 R = a1 cubic mod a0; a1 != 0 there, else a0 = a1 = 0 and a5 != 0 force every a_i = 0 (the minors),
        # so R = 0 identically and K = 0 (r^4 R(p/r) = K^2, homogenised) -- but K != 0 on the stratum
        ok = (check_cubic() and check_k_line() and "a0" in ts.zero and {"a5", "K"} <= set(ts.nonzero)
              and divides(F("a0"), F("a5") * F("R") - F("a1") * f))
        return ok, "a5 R = a1 cubic mod a0, a1 != 0 (else R = 0, K = 0): roots of R are roots of the cubic"
    if fx == "xline":
        return f == _xline() and share == ON_LINE, "the share is the line r x = p itself"
    if fx in ("xm1", "xp1"):
        s = 1 if fx == "xm1" else -1
        return (f == _GEN["x"] - s and share == ON_LINE and _b0_lines()[0],
                "solutions with r x = p at b = 0, a = 1 have x = +-1 on exactly these strata (_b0_lines)")
    if fx == "R8":
        ok = ("K" in ts.zero and _uncertified(st.reduce(_GEN["r"]), st.nonzero) is None and share == OFF_LINE
              and divides(F("K"), _GEN["r"] ** 4 * F("R") - _xline() ** 2 * f))
        return ok, "r^4 R = (r x - p)^2 R8 on K = 0, r != 0 (check_r8): roots of R off x = p/r are roots of R8"
    for E, what in ((F("R"), "R"), (F("L"), "L")):            # R or L, reduced on the stratum, is h f (h != 0)
        if _deg(st.reduce_coefficients(E), "y") <= 0 and _multiple_of(E, f, st) is not None and _MEMBERS[what]():
            return True, f"{what} (in (p1, p2)) is h {fx} on the stratum with h nonzero there"
    gy = ts.chain[1]
    if gy != FREE and _deg(F(gy), "y") == 1 and _y_complete(ts, st, share, x_done=False)[0]:
        g = st.reduce_coefficients(F(gy))      # g is satisfied by every solution: eliminate y from p2 with it
        for P in _es():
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
    if _deg(g, "y") < 1:
        return False, f"{gy} is free of y on the stratum"
    init = _coeffs(g, "y")[-1]
    ok_init, why = _init_ok(init, st, share)
    if gy in _MEMBERS:
        return _MEMBERS[gy]() and ok_init, f"{gy} lies in (p1, p2); {why}"
    for m in ("L", "Y1"):                      # g is a nonzero multiple of an ideal member on the stratum
        if _MEMBERS[m]() and _multiple_of(F(m), F(gy), st) is not None:
            return ok_init, f"{m} (in (p1, p2)) is h {gy} on the stratum, h nonzero; {why}"
    # uniqueness: Y1 has the nonzero initial b K^2, so y0 is the only y with (x0, y) a solution; the row is sound,
    # so (x0, y1) with g(x0, y1) = 0 is a solution: y1 = y0
    y1_init = _uncertified(st.reduce(F("b0")), st.nonzero) is None
    if x_done and _deg(g, "y") == 1 and ok_init and y1_init and check_bezout() and soundness(ts):
        return True, f"{gy} is linear with {why}; Y1 (initial b K^2 != 0) fixes y from x; the row is sound"
    return False, f"no certificate that {gy} vanishes at every solution"


def _implied_nonzero(zeros: list, nonzero: list) -> list:
    """Coefficients c of zero conditions z = c v + z0 (linear in v) with z0 nonzero on the stratum: c != 0 there
    (c = 0 would make z = z0 != 0).  E.g. I6 = (p^2 + q^2) r - 4 p q with p q != 0 gives p^2 + q^2 != 0."""
    out = []
    for z in zeros:
        for v in _ELIMINATE:
            if _deg(z, v) == 1:
                c0, c1 = _coeffs(z, v)
                if _uncertified(c1, nonzero) is not None and _uncertified(c0, nonzero) is None:
                    out.append(c1)
    return out


def _stratum_of(ts):
    zeros = [_condition(c) for c in ts.zero]
    nonzero = [_condition(c) for c in ts.nonzero]
    return zeros, _Stratum(zeros, nonzero + _implied_nonzero(zeros, nonzero))


def completeness_proof(ts) -> tuple[bool, list[str]]:
    """Prove: at every point where the row applies, every solution of ES in its share lies in Zero(TS/T)."""
    share = SHARE.get(ts.name, ALL)
    log = [f"share: {'every solution' if share == ALL else 'the solutions with ' + share}"]
    _, st = _stratum_of(ts)
    if st.empty:
        return True, log + ["no stratum points"]
    okx, whyx = _x_complete(ts, st, share)
    oky, whyy = _y_complete(ts, st, share)
    log += [f"{'ok  ' if okx else 'FAIL'} x: {whyx}", f"{'ok  ' if oky else 'FAIL'} y: {whyy}"]
    return okx and oky, log


# -- Table 1 bounds: distinct complex solutions <= deg_x(f) * deg_y(g) on the stratum, with f not 0 there

def _vanishes_on(c, st, zeros) -> bool:
    v = st.vanishes(c)
    if v is None:                                    # two stratum equations left: ideal membership (sympy)
        v = _ideal_contains(zeros, [c], [])
    return bool(v)


def _degree_on(f, v, st, zeros) -> int:
    cs = _coeffs(st.reduce(f), v)
    while cs and _vanishes_on(cs[-1], st, zeros):
        cs.pop()
    return len(cs) - 1


def bound_proof(ts) -> tuple[bool, list[str]]:
    """The row's Table 1 bound holds: f is not identically 0 where the row applies, and bound >= dx * dy."""
    if ts.bound is None:
        return (FREE in ts.chain), ["a curve (a free variable): no bound"]
    zeros, st = _stratum_of(ts)
    if st.empty:
        return True, ["no stratum points"]
    fx, gy = ts.chain
    if FREE in ts.chain:
        return False, ["a free variable but a finite bound"]
    f = F(fx)
    dx, dy = _degree_on(f, "x", st, zeros), _degree_on(F(gy), "y", st, zeros)
    fr = st.reduce_coefficients(f)
    if any(_uncertified(c, st.nonzero) is None for c in _coeffs(fr, "x") if c != 0):
        why = "a coefficient of f is nonzero on the stratum"
    elif fx in ("R", "R8") and _uncertified(st.reduce(F("K")), st.nonzero) is None and check_k_line():
        why = "K != 0 and r^4 R(p/r) = K^2: R is not 0"
    elif fx in ("R", "R8") and "TS15" in ts.unless and check_r8() and check_common_factor_locus() \
            and (fx == "R" or "K" in ts.zero):
        why = "R = 0 identically is TS15's stratum, carved out"
        if fx == "R8":
            why += " (on K = 0, R8 = 0 forces R = 0)"
    else:
        return False, [f"no proof that {fx} is not identically 0 on the stratum"]
    ok = dx >= 0 and ts.bound >= dx * dy
    return ok, [f"deg_x {fx} <= {dx}, deg_y {gy} <= {dy}: at most {dx * dy} <= bound {ts.bound}; {why}"]


def check_table1_bounds():
    """Every row's bound is proven: at most deg_x(f) deg_y(g) distinct solutions, with f not 0 on the stratum."""
    return all(bound_proof(ts)[0] for ts in TABLE)


# ---- the registry ---------------------------------------------------------------------------------

IDENTITIES = [check_es, check_resultant, check_quartic_irreducible, check_linear_combination, check_bezout,
              check_main_branch_lemma,
              check_k_line, check_r8, check_cubic, check_b_zero, check_curve_locus, check_gram,
              check_common_factor_locus, check_curve_is_a_line, check_case_split, check_table1_bounds]


def _where(ts) -> str:
    return " and ".join(filter(None, [" = ".join(ts.zero) + " = 0" if ts.zero else "",
                                      ", ".join(ts.nonzero) + " != 0" if ts.nonzero else ""])) or "everywhere"


def _sound_check(ts):
    def check():
        return soundness_proof(ts)[0]
    check.__name__ = f"sound:{ts.name}"
    check.__doc__ = (f"{ts.name} (C{ts.component}, {ts.provenance}): Zero({{{', '.join(ts.chain)}}}) solves"
                     f" p1 = p2 = 0 where {_where(ts)} (exact pseudo-remainders, or the row family's lemma).")
    check.row, check.proof = ts, soundness_proof
    return check


def _complete_check(ts):
    def check():
        return completeness_proof(ts)[0]
    check.__name__ = f"complete:{ts.name}"
    share = SHARE.get(ts.name, ALL)
    check.__doc__ = (f"{ts.name}: every solution of ES{'' if share == ALL else ' with ' + share} where {_where(ts)}"
                     f"{' (unless ' + ', '.join(ts.unless) + ')' if ts.unless else ''} lies in"
                     f" Zero({{{', '.join(ts.chain)}}}).")
    check.row, check.proof = ts, completeness_proof
    return check


CHECKS = {c.__name__: c for c in IDENTITIES}
CHECKS.update({f"sound:{ts.name}": _sound_check(ts) for ts in TABLE})
CHECKS.update({f"complete:{ts.name}": _complete_check(ts) for ts in TABLE})


def check_names() -> list[tuple[str, str]]:
    """(name, one-line description) of every check, in run order."""
    return [(n, c.__doc__.strip().splitlines()[0]) for n, c in CHECKS.items()]


def _resolve(only) -> list[str]:
    """Check names from ``only`` (exact names; 'TS8' or 'sound_TS8' for 'sound:TS8', 'complete_TS8' for
    'complete:TS8'; 'es' for 'check_es')."""
    if not only:
        return list(CHECKS)
    names, unknown = [], []
    for n in (s.strip() for s in only):
        for cand in (n, f"check_{n}", f"sound:{n}", n.replace("sound_", "sound:", 1),
                     n.replace("complete_", "complete:", 1)):
            if cand in CHECKS:
                names.append(cand)
                break
        else:
            if n:
                unknown.append(n)
    if unknown:
        raise KeyError("unknown check(s): " + ", ".join(unknown) + " (see p3p-classify derive --list)")
    return names


def run_checks(verbose: bool = False, only=None) -> tuple[bool, str]:
    """Run the checks (all, or the names in ``only``); returns (all passed, one-line summary).

    Raises KeyError for a name in ``only`` that is not a check.
    """
    names = _resolve(only)
    t0 = time.time()
    failed = []
    n_sets = sum(1 for nm in names if nm.startswith("sound:"))
    n_complete = sum(1 for nm in names if nm.startswith("complete:"))
    for name in names:
        check = CHECKS[name]
        t1 = time.time()
        if hasattr(check, "row"):
            ok, log = check.proof(check.row)
        elif check is check_case_split:
            ok, log = case_split_proof()
        elif check is check_table1_bounds:
            proofs = [(ts.name, bound_proof(ts)) for ts in TABLE]
            ok = all(pr[0] for _, pr in proofs)
            log = [f"{'ok  ' if pr[0] else 'FAIL'} {nm}: {pr[1][0]}" for nm, pr in proofs]
        else:
            ok, log = check(), []
        if verbose:
            print(f"{'ok  ' if ok else 'FAIL'} {name} [{time.time() - t1:.2f} s]: "
                  f"{check.__doc__.strip().splitlines()[0]}")
            for line in log:
                print("       " + line)
        if not ok:
            failed.append(name)
    n = len(names)
    summary = (f"derive --check: {n - len(failed)}/{n} checks passed "
               f"({n - n_sets - n_complete} identities, {n_sets} sets sound, {n_complete} sets complete)"
               f" in {time.time() - t0:.1f} s")
    if failed:
        summary += "; FAILED: " + ", ".join(failed)
    return not failed, summary
