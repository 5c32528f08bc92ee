"""The exact kernel of the proofs: ES, pseudo-division, factor certificates and stratum elimination.

Everything here is exact arithmetic in Z[p, q, r, a, b, x, y] (python-flint ``fmpz_mpoly``,
the ring :data:`p3p_classify.table.text.FLINT_RING`); nothing is evaluated numerically.
The table's polynomials come from :func:`p3p_classify.table.text.flint_namespace` (:func:`F`),
and the table itself is read from :mod:`p3p_classify.table.decomposition` at call time, so a
test that mutates the table is seen by every proof.  sympy is used only for Groebner bases of
small ideals (:func:`ideal_contains`, :func:`groebner`) and, in check_gram, for a 3x3 determinant;
nothing in the solver imports it.

* :func:`prem` pseudo-divides; :func:`divides` decides exact divisibility;
* :func:`uncertified` and :func:`essential` use factorisation over Z to decide whether a
  polynomial is known to be nonzero on a stratum (each factor divides a declared nonzero);
* :class:`Stratum` solves a stratum's zero conditions for one parameter at a time and reduces
  polynomials modulo them.

>>> prem(F("p1"), F("L"), "y") == (1 - GEN["a"]) * F("R")
True
"""
from __future__ import annotations

import sympy as sp
from flint.utils.flint_exceptions import DomainError

from p3p_classify.errors import InternalError
from p3p_classify.table import decomposition as table
from p3p_classify.table.decomposition import FREE, PARAMETERS, UNKNOWNS
from p3p_classify.table.text import FLINT_RING, flint_namespace

__all__ = ["F", "GEN", "ZERO", "es", "condition", "row", "rows", "coeffs", "from_coeffs", "deg", "prem", "divides",
           "uncertified", "essential", "Stratum", "to_sympy", "groebner", "ideal_contains", "short", "xline", "FREE",
           "SYMS", "ELIMINATE"]

VARS = PARAMETERS + UNKNOWNS
GEN = dict(zip(VARS, FLINT_RING.gens()))
IX = {v: i for i, v in enumerate(VARS)}
ZERO = FLINT_RING.from_dict({})
ELIMINATE = ("a", "b", "r", "p", "q")   # parameters a stratum equation may be solved for
SYMS = sp.symbols(VARS)


def F(name: str):
    """A POLYNOMIALS entry (or a variable) as an fmpz_mpoly, evaluated from the table's current text."""
    return flint_namespace()[name]


def es() -> tuple:
    """(p1, p2): ES written out here on purpose, independently of the table's text (check_es compares them)."""
    p, q, r, a, b, x, y = (GEN[v] for v in VARS)
    return ((1 - a) * y**2 - a * x**2 - p * y + a * r * x * y + 1,
            (1 - b) * x**2 - b * y**2 - q * x + b * r * x * y + 1)


def rows() -> tuple:
    """The table's rows as they are now (tests replace ``decomposition.TABLE``)."""
    return table.TABLE


def row(name: str):
    """The row called ``name``, or None if the table has none."""
    return next((ts for ts in table.TABLE if ts.name == name), None)


def condition(name: str):
    """A parameter condition of the table (a variable or a POLYNOMIALS entry) as an fmpz_mpoly.

    Raises InternalError for a name the table does not define (check_case_split reports such names).
    """
    if name in GEN:
        return GEN[name]
    ns = flint_namespace()
    if name not in ns:
        raise InternalError(f"condition {name!r} is not defined in POLYNOMIALS")
    return ns[name]


def coeffs(f, v: str) -> list:
    """Coefficients of f as a polynomial in v (index = degree), each free of v."""
    i = IX[v]
    groups: dict[int, dict] = {}
    for mono, c in f.to_dict().items():
        m = list(mono)
        d, m[i] = m[i], 0
        groups.setdefault(d, {})[tuple(m)] = c
    if not groups:
        return []
    return [FLINT_RING.from_dict(groups[d]) if d in groups else ZERO for d in range(max(groups) + 1)]


def from_coeffs(cs: list, v: str):
    """sum cs[i] v^i."""
    t = GEN[v]
    return sum((c * t**i for i, c in enumerate(cs) if c != 0), ZERO)


def deg(f, v: str) -> int:
    """Degree of f in v (-1 for the zero polynomial)."""
    return -1 if f == 0 else f.degrees()[IX[v]]


def prem(f, g, v: str):
    """Pseudo-remainder of f by g in v: lc_v(g)^k f = A g + prem(f, g), deg_v prem < deg_v g."""
    fc, gc = coeffs(f, v), coeffs(g, v)
    dg, lc = len(gc) - 1, gc[-1]
    while fc and len(fc) - 1 >= dg:
        t, s = fc[-1], len(fc) - 1 - dg
        fc = [lc * c for c in fc]
        for j in range(dg + 1):
            fc[s + j] -= t * gc[j]
        while fc and fc[-1] == 0:
            fc.pop()
    return from_coeffs(fc, v)


def divides(d, f) -> bool:
    """d | f exactly in Z[...] (hence in Q[...]: d is made primitive first)."""
    if d == 0:
        return f == 0
    try:
        _ = f / d.primitive()[1]
    except DomainError:
        return False
    return True


def uncertified(h, nonzero: list):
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


def essential(z, nonzero):
    """The product of the distinct irreducible factors of z not known to be nonzero (None if there are none).

    On the stratum z = 0 holds exactly when this product vanishes.
    """
    if z.is_constant():
        return None if z != 0 else z
    prod = None
    for fac, _ in z.factor()[1]:
        if uncertified(fac, nonzero) is not None:
            prod = fac if prod is None else prod * fac
    return prod


class Stratum:
    """Zero conditions solved one variable at a time (a triangular set in the parameters).

    Each elimination z(v) = c*v + c0 has an initial c that is nonzero on the stratum (proven from the
    nonzero list reduced by the earlier eliminations).  The conditions that cannot be solved so remain in
    ``left``; with one left, it is used only by exact division, so it needs no initial (its factors known
    to be nonzero are dropped first).  reduce(F) = c1^k1 ... F modulo the eliminations: at every stratum
    point it is a nonzero multiple of F.  ``empty`` is True only when the stratum is proven to have no
    point.  If two or more conditions remain, ``split_on`` is an initial that may vanish (the caller
    splits on it) or None (the method does not apply).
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
                zr = essential(zr, nonzero)
                if zr is None:                    # z cannot vanish on the stratum: no stratum points
                    self.empty = True
                    return
                for v in ELIMINATE:
                    if deg(zr, v) == 1 and uncertified(coeffs(zr, v)[1], nonzero) is None:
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
            z = essential(self.reduce(z), nonzero)
            if z is None:
                self.empty = True
                return
            self.left.append(z)
        if len(self.left) > 1:   # split on an initial that is not itself one of the remaining conditions
            for z in self.left:
                for v in ELIMINATE:
                    if deg(z, v) == 1:
                        phi = uncertified(coeffs(z, v)[1], nonzero)
                        if phi is not None and not any(divides(w, phi) for w in self.left):
                            self.split_on = phi
                            return

    def reduce(self, f):
        """f modulo the eliminations (a nonzero multiple of f at every stratum point)."""
        for z, v in self.elims:
            if deg(f, v) > 0:
                f = prem(f, z, v)
        return f

    def reduce_coefficients(self, f):
        """reduce(f), then drop the (x, y)-terms whose coefficient the remaining condition divides."""
        f = self.reduce(f)
        if len(self.left) != 1:
            return f
        ix, iy = IX["x"], IX["y"]
        groups: dict = {}
        for mono, c in f.to_dict().items():
            groups.setdefault((mono[ix], mono[iy]), {})[mono] = c
        out = ZERO
        for terms in groups.values():
            part = FLINT_RING.from_dict(terms)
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

    def nonzero_here(self, f) -> bool:
        """f is proven nonzero at every point of the stratum."""
        return uncertified(self.reduce(f), self.nonzero) is None


def to_sympy(f) -> sp.Expr:
    """An fmpz_mpoly of the ring as a sympy expression (term by term, no parsing)."""
    return sp.Add(*[int(c) * sp.Mul(*[s**e for s, e in zip(SYMS, mono)]) for mono, c in f.to_dict().items()])


def groebner(polys, *gens):
    """Lex Groebner basis (sympy) of fmpz_mpolys in the sympy symbols ``gens``."""
    return sp.groebner([to_sympy(g) for g in polys], *gens, order="lex")


def ideal_contains(gens, targets, nonzero) -> bool:
    """Each target lies in (gens) : (prod nonzero)^oo (sympy Groebner basis; used on tiny ideals only)."""
    p, q, r, a, b, x, y = SYMS
    t = sp.Symbol("t_sat")
    ideal = [to_sympy(g) for g in gens]
    if nonzero:
        ideal.append(1 - t * sp.Mul(*[to_sympy(n) for n in nonzero]))
    G = sp.groebner(ideal, t, x, y, a, b, r, q, p, order="grevlex")
    return all(G.contains(sp.expand(to_sympy(c))) for c in targets)


def short(f, n: int = 60) -> str:
    """A polynomial as text, cut to about n characters."""
    t = str(f)
    return t if len(t) <= n else t[:n] + f"... ({len(f)} terms)"


def xline():
    """r x - p: the line x = p/r on which K = 0 makes L vanish."""
    return GEN["r"] * GEN["x"] - GEN["p"]
