"""THE TABLE: the project's zero decomposition of the P3P system ES -- data, no logic.

ES = {p1, p2} in the unknowns x < y with parameters p, q, r, a, b::

    p1 = (1-a) y^2 - a x^2 - p y + a r x y + 1
    p2 = (1-b) x^2 - b y^2 - q x + b r x y + 1

``POLYNOMIALS`` names every polynomial the table uses; a definition may use the
names defined above it.  ``TABLE`` lists the triangular sets.  Each set is
``[f(x), g(x, y)]``: ``f`` is univariate in x (``FREE`` when x is free), ``g`` has
degree 1 or 2 in y (``FREE`` when y is free).  Zero(TS/T) is the set of (x, y) with
f(x) = 0, g(x, y) = 0 and init_y(g)(x) != 0; the parameter-only part of T is the
stratum's ``nonzero`` list.  A set applies at a parameter point when every
``zero`` condition vanishes, no ``nonzero`` condition vanishes and no set named in
``unless`` applies.

Every entry is re-derived or verified by :mod:`p3p_classify.derive` (the registry in :mod:`p3p_classify.derive.registry`)
(``p3p-classify derive --check``); docs/errata.md says where and why it differs
from the seed.
"""
from __future__ import annotations

from dataclasses import dataclass

__all__ = ["PARAMETERS", "UNKNOWNS", "POLYNOMIALS", "CONDITIONS", "TriangularSet", "TABLE", "FREE",
           "SEED", "CORRECTED", "ADDED"]

PARAMETERS = ("p", "q", "r", "a", "b")
UNKNOWNS = ("x", "y")
FREE = "FREE"

SEED = "seed as printed"
CORRECTED = "seed corrected"
ADDED = "added"

# name -> expression (Python syntax, integers only).  Order matters: later entries may use earlier names.
POLYNOMIALS: dict[str, str] = {
    "p1": "(1-a)*y**2 - a*x**2 - p*y + a*r*x*y + 1",
    "p2": "(1-b)*x**2 - b*y**2 - q*x + b*r*x*y + 1",
    # seed nondegeneracy polynomial (NOT the coplanarity condition; see G)
    "I0": "p**2 + q**2 + r**2 - p*q*r - 1",
    # Gram condition: 4*det(Gram of unit rays) = -G; G = 0 <=> the three rays are coplanar
    "G": "p**2 + q**2 + r**2 - p*q*r - 4",
    # coefficients of R = Res_y(p1, p2) = a0 x^4 + a1 x^3 + a2 x^2 + a3 x + a4
    "a0": "a**2 - a*b*r**2 + 2*a*b - 2*a + b**2 - 2*b + 1",
    "a1": "-2*a**2*q + a*b*p*r + a*b*q*r**2 - 2*a*b*q + 4*a*q - b**2*p*r + b*p*r + 2*b*q - 2*q",
    "a2": ("a**2*q**2 + 2*a**2 - a*b*p*q*r - a*b*r**2 - 2*a*q**2 - 4*a + b**2*p**2 + b**2*r**2"
           " - 2*b**2 - b*p**2 - b*p*q*r + q**2 + 2"),
    "a3": "-2*a**2*q + a*b*p*r + 2*a*b*q + 4*a*q - b**2*p*r + b*p**2*q + b*p*r - 2*b*q - 2*q",
    "a4": "a**2 - 2*a*b - 2*a + b**2 - b*p**2 + 2*b + 1",
    # the seed's cubic of TS2, proportional to R modulo a0
    "a5": "a*p*r + 2*q*a - r*p*b + 2*b*q - 2*q - a*r**2*q + p*r",
    "a6": "(-2*q**2 + r**2 - 4 + r**2*q**2 - p*q*r)*a + b*r**2 - p**2 - b*q**2 + b*p**2 + 2*q**2 + 4 - p*q*r - 4*b",
    "a7": "(6*q + p*r - 2*r**2*q)*a + p*r - 6*q - r*p*b + 2*b*q + q*p**2",
    "a8": "4 - 4*a - p**2 + a*r**2",
    # K = -r^2 Q(p/r); r^4 R(p/r) = K^2; b0 = b K^2
    "K": "a*p**2 - a*p*q*r + a*r**2 + b*p**2 - b*r**2 - p**2 + p*q*r - r**2",
    "b0": "b*K**2",
    "ab1": "a + b - 1",
    "am1": "a - 1",
    "I8": "(p**2 + q**2)*b - p**2",
    "qm2": "q - 2",
    "qp2": "q + 2",
    "pmr": "p - r",
    "ppr": "p + r",
    # the x-polynomials
    "R": "a0*x**4 + a1*x**3 + a2*x**2 + a3*x + a4",
    "cubic": "a5*x**3 + a6*x**2 + a7*x + a8",
    "Q": "(1-a-b)*x**2 + q*(a-1)*x + 1 - a + b",
    # r^4 R = (r x - p)^2 R8 + K (linear in x): on K = 0 the quartic carries the double factor (r x - p)^2
    "R8": ("r**2*a0*x**2"
           " - r*(-2*a**2*p + 2*a**2*q*r + a*b*p*r**2 - 4*a*b*p - a*b*q*r**3 + 2*a*b*q*r + 4*a*p - 4*a*q*r"
           " + b**2*p*r**2 - 2*b**2*p - b*p*r**2 + 4*b*p - 2*b*q*r - 2*p + 2*q*r)*x"
           " + 3*a**2*p**2 - 4*a**2*p*q*r + a**2*q**2*r**2 + 2*a**2*r**2 - a*b*p**2*r**2 + 6*a*b*p**2"
           " + a*b*p*q*r**3 - 4*a*b*p*q*r - a*b*r**4 - 6*a*p**2 + 8*a*p*q*r - 2*a*q**2*r**2 - 4*a*r**2"
           " - b**2*p**2*r**2 + 3*b**2*p**2 + b**2*r**4 - 2*b**2*r**2 + b*p**2*r**2 - 6*b*p**2"
           " - b*p*q*r**3 + 4*b*p*q*r + 3*p**2 - 4*p*q*r + q**2*r**2 + 2*r**2"),
    "xline": "r*x - p",
    "TS4x": "((p**2 + q**2)*b - p**2)*x**2 + (-4*b*q + p**2*q)*x + 4*b - p**2",
    # TS3 stratum (the component M of a0 = a5 = 0): D a + (p r - 2 q)^2 = 0, D b + (q r - 2 p)^2 = 0
    "D": "(r**2 - 4)*(p**2 - p*q*r + q**2)",
    "TS3a": "D*a + (p*r - 2*q)**2",
    "TS3b": "D*b + (q*r - 2*p)**2",
    "I6": "r*p**2 - 4*p*q + r*q**2",
    "TS3x": "(r**2*p**2 - 4*p*q*r + r**2*q**2)*x**2 + (4*p**2*q - p**2*r**2*q)*x - 4*p**2 + r**2*p**2",
    "TS3y": "p*y - q*x",
    "TS6x": "q*x - 1",
    "TS6y": "p*y - 1",
    "bm1": "b - 1",
    "xm1": "x - 1",
    "xp1": "x + 1",
    # the y-polynomials
    "L": "b*(r*x - p)*y + Q",  # = b*p1 + (1-a)*p2
    # Bezout cofactor: S*(r x - p) + r^4 R = K^2
    "S": ("-r**3*a0*x**3"
          " + r**2*(-a**2*p + 2*a**2*q*r - 2*a*b*p - a*b*q*r**3 + 2*a*b*q*r + 2*a*p - 4*a*q*r + b**2*p*r**2"
          " - b**2*p - b*p*r**2 + 2*b*p - 2*b*q*r - p + 2*q*r)*x**2"
          " - r*(a**2*p**2 - 2*a**2*p*q*r + a**2*q**2*r**2 + 2*a**2*r**2 + 2*a*b*p**2 - 2*a*b*p*q*r - a*b*r**4"
          " - 2*a*p**2 + 4*a*p*q*r - 2*a*q**2*r**2 - 4*a*r**2 + b**2*p**2 + b**2*r**4 - 2*b**2*r**2"
          " - 2*b*p**2 - b*p*q*r**3 + 2*b*p*q*r + p**2 - 2*p*q*r + q**2*r**2 + 2*r**2)*x"
          " - a**2*p**3 + 2*a**2*p**2*q*r - a**2*p*q**2*r**2 - 2*a**2*p*r**2 + 2*a**2*q*r**3 - 2*a*b*p**3"
          " + 2*a*b*p**2*q*r - 2*a*b*q*r**3 + 2*a*p**3 - 4*a*p**2*q*r + 2*a*p*q**2*r**2 + 4*a*p*r**2"
          " - 4*a*q*r**3 - b**2*p**3 + 2*b**2*p*r**2 + 2*b*p**3 - 2*b*p**2*q*r - b*p*r**4 + 2*b*q*r**3"
          " - p**3 + 2*p**2*q*r - p*q**2*r**2 - 2*p*r**2 + 2*q*r**3"),
    # the main branch's y-equation b0*y - b1 with b1 = -S*Q (= S*L + b*r^4*R*y)
    "Y1": "b0*y + S*Q",
    "TS4y": "p*y + q*x - 2",
}

# conditions are the parameter-only names used in strata
CONDITIONS = ("I0", "G", "a0", "a1", "a2", "a3", "a4", "a5", "K", "b0", "ab1", "am1", "I8", "I6", "D",
              "TS3a", "TS3b", "bm1", "qm2", "qp2", "pmr", "ppr", "b", "p", "q", "r", "a")


@dataclass(frozen=True)
class TriangularSet:
    """One row of the decomposition: Zero(TS/T) restricted to a parameter stratum."""

    name: str                      # TS1, TS2, ... (seed numbering kept where a seed set survives)
    component: int                 # C1..C10 as in the seed; added components from 11 on
    chain: tuple[str, str]         # (x-polynomial, y-polynomial) names in POLYNOMIALS, or FREE
    zero: tuple[str, ...] = ()     # stratum: conditions that vanish
    nonzero: tuple[str, ...] = ()  # stratum: conditions that do not vanish (parameter part of T)
    unless: tuple[str, ...] = ()   # names of sets whose stratum is carved out of this one
    bound: int | None = None       # Table 1 bound on distinct complex solutions (None: a curve)
    provenance: str = SEED
    note: str = ""


TABLE: tuple[TriangularSet, ...] = (
    # ---- b != 0, K != 0: y = b1(x)/b0 on all of it, x from R (R is not identically 0 there) ----
    TriangularSet("TS1", 1, ("R", "Y1"), nonzero=("b", "K", "a0"), bound=4, provenance=CORRECTED,
                  note="a0 printed with -b r^2 q instead of -a b r^2; a1's b^2 r p term has the wrong sign;"
                       " b1 garbled, re-derived as -S*Q with the Bezout cofactor S; I0 dropped from T1."),
    TriangularSet("TS2", 2, ("cubic", "Y1"), zero=("a0",), nonzero=("b", "K", "a5"), bound=3,
                  provenance=CORRECTED,
                  note="cubic as printed (R = (a1/a5)*cubic modulo a0); the unprinted b2*y - b3 is replaced"
                       " by the main branch's y-equation, valid on all of b*K != 0, so I4 = b2 becomes I2 = b0."),
    TriangularSet("TS3", 3, ("TS3x", "TS3y"), zero=("TS3a", "TS3b"), nonzero=("b", "K", "r", "p", "I6", "D"),
                  bound=2, provenance=CORRECTED,
                  note="b-equation constant r^2p^2 corrected to r^2q^2; b4*y - b5 reduces modulo the x-equation"
                       " to p*y - q*x, used here.  Stratum: the component M of a0 = a5 = 0."),
    TriangularSet("TS6", 6, ("TS6x", "TS6y"), zero=("TS3a", "TS3b", "I6"), nonzero=("b", "K", "r", "p", "q", "D"),
                  bound=1, provenance=SEED,
                  note="M restricted to I6 = 0, i.e. r = 4pq/(p^2+q^2); the seed's a-, b-equations agree there."),
    TriangularSet("TS19", 17, ("R", "Y1"), zero=("a", "bm1"), nonzero=("K",), bound=2, provenance=ADDED,
                  note="a = 0, b = 1: the second component Z of a0 = a5 = 0, which no seed set covers."),
    TriangularSet("TS12", 11, ("R", "Y1"), zero=("a0", "a5"), nonzero=("b", "K"), unless=("TS3", "TS6", "TS19"),
                  bound=2, provenance=ADDED,
                  note="what is left of a0 = a5 = 0 inside b*K != 0 once M (TS3, TS6) and Z (TS19) are taken out:"
                       " special parameters (r = 0 is impossible here, p*r + 2q - q r^2 = 0, ...); R has degree <= 2."),
    # ---- b != 0, K = 0, r != 0: the line x = p/r splits off, R = (r x - p)^2 R8 / r^4 ----
    TriangularSet("TS8", 8, ("R8", "L"), zero=("K",), nonzero=("b", "r", "a0"), bound=2, provenance=CORRECTED,
                  note="the seed prints no a-equation (it is K = 0) and a garbled x-coefficient;"
                       " solutions with x = p/r are excluded (init b(rx-p)) and come from TS11."),
    TriangularSet("TS10", 10, ("R8", "L"), zero=("K", "a0"), nonzero=("b", "r"), unless=("TS15",), bound=1,
                  provenance=CORRECTED,
                  note="R8 has leading coefficient r^2*a0, so on K = a0 = 0 it is linear."),
    TriangularSet("TS11", 10, ("xline", "p2"), zero=("K",), nonzero=("b", "r"), bound=2, provenance=CORRECTED,
                  note="the line x = p/r; y-equation (missing in the seed) restored as p2 (init -b);"
                       " applies on all of K = 0, not only on the seed's C10 stratum, so it meets C8."),
    # ---- b != 0, r = 0, K = 0 ----
    TriangularSet("TS9", 9, ("Q", "p2"), zero=("p", "r"), nonzero=("b", "ab1"), bound=4, provenance=CORRECTED,
                  note="y-equation replaced by p2, whose initial -b does not vanish where a + b = 1."),
    TriangularSet("TS13", 12, ("Q", "p2"), zero=("p", "r", "ab1"), nonzero=("b",), bound=2, provenance=ADDED,
                  note="p = r = 0, a + b = 1: the seed's TS9 has initial a + b - 1 = 0 here; Q is linear."),
    TriangularSet("TS4", 4, ("TS4x", "TS4y"), zero=("r", "ab1"), nonzero=("b", "p", "I8"), bound=2, provenance=SEED),
    TriangularSet("TS5", 5, ("R", "L"), zero=("r", "ab1", "I8"), nonzero=("b", "p"), unless=("TS15",), bound=1,
                  provenance=CORRECTED,
                  note="the seed's qx - 1 fails at q = 0 and at p^2 = 4b; the set uses R itself (degree <= 1)."),
    # ---- b = 0: p2 = x^2 - q x + 1 ----
    TriangularSet("TS14", 13, ("p2", "p1"), zero=("b",), nonzero=("am1",), bound=4, provenance=ADDED,
                  note="b = 0 (A = C): no seed set applies, since every seed T contains b0 = b K^2 or I1."),
    TriangularSet("TS16", 14, ("p2", "p1"), zero=("b", "am1"), bound=2, provenance=ADDED,
                  note="b = 0, a = 1: p1 = (r x - p) y + 1 - x^2; roots with r x = p are excluded."),
    # ---- curves of solutions ----
    TriangularSet("TS15", 15, (FREE, "L"), zero=("a0", "a1", "a2", "a3", "a4"), nonzero=("b",), bound=None,
                  provenance=ADDED,
                  note="R vanishes identically: p1 and p2 share a component (forces K = 0 and G = 0)."),
    TriangularSet("TS17", 16, ("xm1", FREE), zero=("b", "am1", "qm2", "pmr"), bound=None, provenance=ADDED,
                  note="b = 0, a = 1, q = 2, p = r: the whole line x = 1 solves ES."),
    TriangularSet("TS18", 16, ("xp1", FREE), zero=("b", "am1", "qp2", "ppr"), bound=None, provenance=ADDED,
                  note="b = 0, a = 1, q = -2, p = -r: the whole line x = -1 solves ES."),
)
