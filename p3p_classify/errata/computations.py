"""Errata: every difference between the seed and the project, each an exact computation.

The seed (``/work/shared/seeds/000_a3e451edc5e0de71.txt``, an OCR'd Chinese summary of
Gao, Hou, Tang, Cheng, TPAMI 2003) is transcribed below (``SEED``) exactly as printed.
Each erratum is a function that recomputes, from the system ES and from THE TABLE
(:mod:`p3p_classify.table.decomposition`), what the seed prints and what is right, and
returns a verdict.  docs/errata.md cites them.

Usage::

    python3 -m p3p_classify.errata --list            # names and titles
    python3 -m p3p_classify.errata ts3_constant      # one computation, printed, with its verdict
    python3 -m p3p_classify.errata all               # everything (about 15 s)
    python3 -m p3p_classify.errata search -o data/physical_maxima.json   # physical-maximum search

A verdict is CONFIRMED when every check of the computation holds, i.e. the seed
differs from the project exactly as docs/errata.md says; the exit status is 1 otherwise.
This module uses sympy (build-and-check tool); :func:`p3p_classify.engine.solve` never imports it.

>>> run("linear_combination").verdict
True
"""
from __future__ import annotations

import json
import random
import sys
import time
from dataclasses import dataclass, field
from functools import lru_cache
from fractions import Fraction
from importlib import resources
from pathlib import Path

import sympy as sp

from p3p_classify.table.decomposition import ADDED, PARAMETERS, POLYNOMIALS, TABLE, UNKNOWNS

__all__ = ["SEED", "ERRATA", "Erratum", "run", "run_all", "seed_cover", "physical_search",
           "load_physical_maxima", "check_witnesses", "DATA_FILE"]

DATA_FILE = resources.files("p3p_classify.data") / "physical_maxima.json"

p, q, r, a, b, x, y = SYMS = sp.symbols(PARAMETERS + UNKNOWNS)
_LOCALS = dict(zip(PARAMETERS + UNKNOWNS, SYMS))

# ES, written out here independently of the table (the table's p1, p2 are checked against it)
P1 = (1 - a) * y**2 - a * x**2 - p * y + a * r * x * y + 1
P2 = (1 - b) * x**2 - b * y**2 - q * x + b * r * x * y + 1

# ------------------------------------------------------------------------------------------------
# The seed, transcribed as printed (OCR text; '^' -> '**', implicit products made explicit).
# Garbled or missing parts are marked; nothing here is used at run time.
# ------------------------------------------------------------------------------------------------
SEED: dict[str, str] = {
    # law of cosines, as printed (seed: "Y^2+Z^2-YZp-a'^2 = 0, X^2+Z^2-XZp-b'^2 = 0, X^2+Y^2-XYp-c'^2 = 0")
    "loc1": "Y**2 + Z**2 - Y*Z*p - A**2",
    "loc2": "X**2 + Z**2 - X*Z*p - B**2",
    "loc3": "X**2 + Y**2 - X*Y*p - C**2",
    # the v-system, as printed ("x^2 + y^2 - xvr - v = 0")
    "v3": "x**2 + y**2 - x*v*r - v",
    "I0": "p**2 + q**2 + r**2 - p*q*r - 1",
    # the coefficient list ("其中 a0 = ...")
    "a0": "-2*b + b**2 + a**2 + 1 - b*r**2*q + 2*b*a - 2*a",
    "a1": "-2*b*q*a - 2*a**2*q + b*r**2*q*a - 2*q + 2*b*q + 4*a*q + p*b*r + b*r*p*a + b**2*r*p",
    "a2": ("q**2 + b**2*r**2 - b*p**2 - q*p*b*r + b**2*p**2 - b*r**2*a + 2 - 2*b**2 - a*b*r*p*q + 2*a**2"
           " - 4*a - 2*q**2*a + q**2*a**2"),
    "a3": "-b**2*r*p + b*r*p*a - 2*a**2*q + q*p**2*b + 2*b*q*a + 4*a*q + p*b*r - 2*b*q - 2*q",
    "a4": "1 - 2*a + 2*b + b**2 - b*p**2 + a**2 - 2*b*a",
    "a5": "a*p*r + 2*q*a - r*p*b + 2*b*q - 2*q - a*r**2*q + p*r",
    "a6": "(-2*q**2 + r**2 - 4 + r**2*q**2 - p*q*r)*a + b*r**2 - p**2 - b*q**2 + b*p**2 + 2*q**2 + 4 - p*q*r - 4*b",
    "a7": "(6*q + p*r - 2*r**2*q)*a + p*r - 6*q - r*p*b + 2*b*q + q*p**2",
    "a8": "4 - 4*a - p**2 + a*r**2",
    "b0": "b*(p**2*a - p**2 + b*p**2 + p*q*r - q*a*r*p + a*r**2 - r**2 - b*r**2)**2",
    # b1 = [first factor][cubic]: the first factor, the x^3 and x^2 coefficients of the cubic as printed;
    # its x coefficient is a garbled, repeating run of terms and its constant term is missing.
    "b1_factor": "(1 - a - b)*x**2 + (q*a - q)*x + 1 - a + b",
    "b1_x3": "a**2*r**3 + 2*b*r**3*a - b*r**5*a - 2*a*r**3 + r**3 + b**2*r**3 - 2*r**3*b",
    "b1_x2": ("p*r**2 + p*a**2*r**2 - 2*b*r**3*q*a + 2*r**3*b*q - 2*r**3*q - 2*p*a*r**2 - 2*p*r**2*b + r**4*p*b"
              " + 4*a*r**3*q + b*q*a*r**5 - 2*r**3*a**2*q + 2*r**2*p*b*a + b**2*r**2*p - r**4*p*b"),
    # TS2's third polynomial
    "TS2_a": "a**2 + (-2 + 2*b - b*r**2)*a - 2*b + b**2 + 1",
    # TS3
    "TS3_x": "(r**2*p**2 - 4*p*q*r + r**2*q**2)*x**2 + (4*p**2*q - p**2*r**2*q)*x - 4*p**2 + r**2*p**2",
    "b4": "r**2*p**2*(r*q**2 + p**2*r - 4*p*q)*(p**2 - p*q*r + r**2 + q**2 - 4)",
    "b5": ("r**2*q*((r*p**2 + r*q**2 - r**2*p*q)*x + p*r**2 - 4*p)"
           "*((r*p**2 + r*q**2 - 4*p*q)*x + q**2*p - q*p**2*r + p**3)"),
    "TS3_a": "(-4*p**2 + 4*p*q*r + r**2*p**2 + r**2*q**2 - r**3*p*q - 4*q**2)*a + r**2*p**2 - 4*p*q*r + 4*q**2",
    "TS3_b": "(-4*p**2 + 4*p*q*r + r**2*p**2 + r**2*q**2 - r**3*p*q - 4*q**2)*b + r**2*p**2 + 4*p**2 - 4*p*q*r",
    # TS4
    "TS4_x": "(p**2*b + q**2*b - p**2)*x**2 + (-4*b*q + p**2*q)*x + 4*b - p**2",
    "TS4_y": "p*y + q*x - 2",
    # TS5
    "TS5_x": "q*x - 1", "TS5_y": "p*y - 1",
    "TS5_a": "(p**2 + q**2)*a - q**2", "TS5_b": "(p**2 + q**2)*b - p**2",
    # the unlabelled block printed after TS5 (it is TS6)
    "TS6_x": "q*x - 1", "TS6_y": "p*y - 1",
    "TS6_a": "(p**4 - 2*p**2*q**2 + q**4)*a - p**2*q**2 - q**4",
    "TS6_b": "(p**4 - 2*p**2*q**2 + q**4)*b - p**2*q**2 - p**4",
    "TS6_r": "(p**2 + q**2)*r - 4*p*q",
    # the block labelled (TS6) and the identical block labelled (TS7)
    "TS7_x": "(p**2*q - 2*p*r)*x - p**2 + r**2", "TS7_y": "p*y - 1",
    "TS7_b": ("(4*r**2 + p**2*q**2 + p**4 - r**4 - p**3*q*r + p*r**3*q - 4*q*p*r)*b"
              " + 2*p*r**3*q - 2*p**2*r**2 + 2*p**3*q*r - p**2*q**2*r**2 - p**4 - r**4"),
    # TS8 (no a-equation printed)
    "TS8_x2": ("2*p*r**3*q - 2*p**2*r**2 + 4*b*r**2 + p**2*q**2*b + p**4*b - r**4*b + 2*p**3*q*r"
               " - p**2*q**2*r**2 - p**4 - r**4 - p**3*q*r*b + r**3*p*b*q - 4*q*b*p*r"),
    "TS8_x1": ("-q**2*r**3*p*b + 2*p*q**2*b*r + 2*p**2*r**2*q + p**2*q**3*r**2 + r**4*q + q**4*b + p**4*q"
               " - 2*b*p*r**3 + 3*q*r**2*b*p**2 - 4*r**2*b*q + 8*r*p*b - 2*r*b*p**3 - 2*p**3*q**2*r"
               " - 4*b*p**2*q - 2*r**3*p*q**2"),
    "TS8_x0": ("-p**2*q**2*r**2 + 2*p*r**3*q + 2*p**3*q*r - p**4 - r**4 - 2*p**2*r**2 - 4*q*b*p*r"
               " + q**2*b*r**2 + 4*b*p**2"),
    "TS8_y": "(-q*p*r + p**2 + r**2)*y + p*q*x - 2*r*x - 2*p + q*r",
    # TS9
    "TS9_x": "(-1 + a + b)*x**2 + (-q*a + q)*x - 1 + a - b",
    "TS9_y": "(-1 + a + b)*y**2 - 1 - a + q*x*a + b",
    # TS10 (TS11 prints "rx - p" twice, the same a-equation twice and the same b-equation; no y-equation)
    "TS10_x": "(2*p*r - p**2*q)*x - r**2 + p**2", "TS10_y": "p*y - 1",
    "TS10_a": ("(-p*q*r**3 + r**4 + r*p**3*q - 4*r**2 - p**2*q**2 + 4*r*p*q - p**4)*a"
               " + p**2*q**2 - 4*r*p*q + 4*r**2"),
    "TS10_b": ("(-p*q*r**3 + r**4 + r*p**3*q - 4*r**2 - p**2*q**2 + 4*r*p*q - p**4)*b"
               " + p**4 + r**4 + 2*r**2*p**2 + p**2*r**2*q**2 - 2*r*p**3*q - 2*p*q*r**3"),
    "TS11_x": "r*x - p",
    # nondegeneracy factors as printed (I1 = a0, I2 = b0, I3 = a5, I4 = b2 (never printed), I5 = r, I7 = p)
    "I6": "r*p - 4*p*q + r*q**2",
    "I8": "(p**2 + q**2)*b - p**2",
}

# Table 1 of the seed ("表 1 各个分支的解的最大数目": maximum number of solutions of each component)
SEED_TABLE1 = {1: 4, 2: 3, 3: 2, 4: 2, 5: 1, 6: 1, 7: 1, 8: 2, 9: 4, 10: 3}

# The seed's T_i as printed (products of I0..I8)
SEED_T = {"TS1": ("I0", "I1", "I2"), "TS2": ("I0", "I2", "I3", "I4"), "TS3": ("I0", "I2", "I4", "I5", "I6", "I7"),
          "TS4": ("I0", "I2", "I4", "I6", "I7", "I8"), "TS5": ("I0", "I2", "I4", "I6", "I7"),
          "TS6": ("I0", "I2", "I4", "I5", "I7"), "TS7": ("I0", "I2", "I3"), "TS8": ("I0", "I2", "I3"),
          "TS9": ("I0", "I1"), "TS10": ("I0", "I1"), "TS11": ("I0", "I1")}


@lru_cache(maxsize=None)
def S(name: str) -> sp.Expr:
    """A seed polynomial (as printed), as a sympy expression."""
    extra = {k: sp.Symbol(k) for k in ("X", "Y", "Z", "A", "B", "C", "v")}
    return sp.expand(sp.sympify(SEED[name], locals={**_LOCALS, **extra}))


_TABLE_NS: dict | None = None


def T(name: str) -> sp.Expr:
    """A polynomial of THE TABLE (decomposition.POLYNOMIALS), as a sympy expression."""
    global _TABLE_NS
    if _TABLE_NS is None:
        ns = dict(_LOCALS)
        for key, text in POLYNOMIALS.items():
            ns[key] = sp.expand(eval(text, {"__builtins__": {}}, ns))  # noqa: S307 - project data
        _TABLE_NS = ns
    return _TABLE_NS[name]


def row(name: str):
    """The TABLE row called ``name`` (None if there is none)."""
    return next((ts for ts in TABLE if ts.name == name), None)


# seed nondegeneracy factors, with the project's reading of I6 (see erratum i6_reading); I4 = b2 is unknown
def seed_factor(name: str):
    if name == "I4":
        return None
    return {"I0": lambda: S("I0"), "I1": lambda: T("a0"), "I2": lambda: S("b0"), "I3": lambda: S("a5"),
            "I5": lambda: r, "I6": lambda: T("I6"), "I7": lambda: p, "I8": lambda: S("I8")}[name]()


# ------------------------------------------------------------------------------------------------
# Reports
# ------------------------------------------------------------------------------------------------
@dataclass
class Erratum:
    name: str
    title: str
    seed: str                      # what the seed prints (translated)
    right: str                     # what is right
    lines: list = field(default_factory=list)
    checks: list = field(default_factory=list)   # (label, bool)
    summary: str = ""

    @property
    def verdict(self) -> bool:
        return bool(self.checks) and all(ok for _, ok in self.checks)

    # helpers used by the computations
    def say(self, text: str = ""):
        self.lines.append(text)

    def show(self, label: str, value):
        self.lines.append(f"  {label} = {value}")

    def check(self, label: str, ok) -> bool:
        ok = bool(ok)
        self.checks.append((label, ok))
        self.lines.append(f"  [{'ok' if ok else 'FAIL'}] {label}")
        return ok

    def text(self) -> str:
        out = [f"== {self.name}: {self.title} ==", f"seed prints : {self.seed}", f"right       : {self.right}",
               "computation :"]
        out += self.lines
        n_ok = sum(ok for _, ok in self.checks)
        out.append(f"verdict     : {'CONFIRMED' if self.verdict else 'NOT CONFIRMED'} "
                   f"({n_ok}/{len(self.checks)} checks) -- {self.summary}")
        return "\n".join(out)


ERRATA: dict = {}


def erratum(name: str, title: str, seed: str, right: str):
    def register(fn):
        fn.meta = (name, title, seed, right)
        ERRATA[name] = fn
        return fn
    return register


def run(name: str) -> Erratum:
    """Run one erratum computation and return its report (``.verdict``, ``.text()``)."""
    fn = ERRATA[name]
    rep = Erratum(*fn.meta)
    fn(rep)
    return rep


def run_all() -> list[Erratum]:
    return [run(n) for n in ERRATA]


# ------------------------------------------------------------------------------------------------
# small exact tools
# ------------------------------------------------------------------------------------------------
def zero(e) -> bool:
    return sp.expand(e) == 0


def reduce_chain(P, chain, subs=None):
    """prem of P by the chain [(g, var), ...] (last variable first), after substituting ``subs``.

    Rational substitutions are cleared by taking numerators; the result is factored.
    """
    subs = subs or {}
    P = sp.numer(sp.together(sp.sympify(P).subs(subs)))
    for g, var in chain:
        g = sp.numer(sp.together(sp.sympify(g).subs(subs)))
        if sp.degree(g, var) > 0:
            P = sp.prem(sp.expand(P), sp.expand(g), var)
    return sp.factor(P)


def solve_linear(eq, var):
    """The solution of an equation linear in ``var``."""
    c1, c0 = sp.Poly(sp.expand(eq), var).all_coeffs()
    return sp.cancel(-c0 / c1)


def _fq(v):
    return sp.Rational(str(v))


def _solve(params):
    from p3p_classify.engine.solve import solve
    return solve(*params)


def _physical_by_set(res) -> dict:
    return {ts: sum(1 for pt in res.solutions if ts in pt.sets) for ts in res.triangular_sets}


def _fmt_point(params) -> str:
    return " ".join(str(v) for v in params)


# ------------------------------------------------------------------------------------------------
# The seed's own sets as a classifier ("seed cover"), for the added-set errata
# ------------------------------------------------------------------------------------------------
@lru_cache(maxsize=None)
def seed_strata() -> dict:
    """Each seed set's parameter equations (with their main variables) and the initial of its x-equation.

    As printed, with two repairs that make the sets usable at all: TS3's b-equation constant is
    corrected (erratum ts3_constant); TS7 gets TS10's a-equation and TS8 gets K = 0 (solved for a),
    the equations missing from the print (errata ts7_is_ts10, ts8_linear_coefficient).  Variables are
    ordered p < q < r < a < b < x < y as in a Wu-Ritt decomposition over Q(p, q, r, a, b).
    """
    ts10 = [(S("TS10_a"), a), (S("TS10_b"), b)]
    return {
        "TS1": ([], T("a0")), "TS2": ([(S("TS2_a"), a)], S("a5")),
        "TS3": ([(S("TS3_a"), a), (T("TS3b"), b)], r * T("I6")),
        "TS4": ([(r, r), (a + b - 1, b)], S("I8")),
        "TS5": ([(r, r), (S("TS5_a"), a), (S("TS5_b"), b)], q),
        "TS6": ([(S("TS6_r"), r), (S("TS6_a"), a), (S("TS6_b"), b)], q),
        "TS7": ([(S("TS10_a"), a), (S("TS7_b"), b)], p**2 * q - 2 * p * r),
        "TS8": ([(T("K"), a)], S("TS8_x2")),
        "TS9": ([(p, p), (r, r)], a + b - 1), "TS10": (ts10, 2 * p * r - p**2 * q), "TS11": (ts10, r),
    }


@lru_cache(maxsize=None)
def identically_vanishing_factors() -> dict:
    """For each seed set (missing equations restored), the factors of its T_i that vanish on its whole stratum."""
    out = {}
    for name, (eqs, _) in seed_strata().items():
        eqs = [e for e, _ in eqs]
        subs = _stratum_substitution(eqs)
        bad = []
        for f in SEED_T[name]:
            e = seed_factor(f)
            if e is None:
                continue
            if subs is None:       # TS2: a0 = 0, not linear; a0 is monic of degree 2 in a
                vanish = sp.rem(sp.expand(e), eqs[0], a) == 0
            else:
                vanish = sp.cancel(sp.sympify(e).subs(subs)) == 0
            if vanish:
                bad.append(f)
        out[name] = bad
    return out


def _stratum_substitution(eqs):
    subs = {}
    for eq in eqs:
        eq = sp.expand(sp.sympify(eq).subs(subs))
        for var in (a, b, r, p):
            if var not in subs and sp.degree(eq, var) == 1 and not (sp.Poly(eq, var).all_coeffs()[0].free_symbols
                                                                    & {var}):
                subs[var] = solve_linear(eq, var)
                break
        else:
            return None
    for k in list(subs):
        subs[k] = sp.cancel(sp.sympify(subs[k]).subs(subs))
    return subs


def seed_cover(params, mode: str = "literal") -> list[str]:
    """The seed sets that apply at ``params``, read as Wu-Ritt sets Zero(TS/T).

    A set applies when its parameter equations (:func:`seed_strata`) vanish, their initials and the
    initial of its x-equation do not, and no factor of its T_i does.  The seed's I1 = a0 is read with
    erratum a0 fixed and I4 = b2 (never printed) is taken as nonzero.  ``mode="literal"``: T_i as
    printed.  ``mode="generous"``: the factors of T_i that vanish on the set's whole stratum
    (:func:`identically_vanishing_factors`) dropped -- the most charitable reading.
    """
    vals = dict(zip((p, q, r, a, b), (_fq(v) for v in params)))
    drop = identically_vanishing_factors() if mode == "generous" else {}
    out = []
    for name, (eqs, xinit) in seed_strata().items():
        if any(sp.sympify(e).subs(vals) != 0 for e, _ in eqs):
            continue
        inits = [sp.Poly(e, v).LC() if sp.degree(e, v) > 0 else 1 for e, v in eqs] + [xinit]
        if any(sp.sympify(i).subs(vals) == 0 for i in inits):
            continue
        factors = [f for f in SEED_T[name] if f not in drop.get(name, [])]
        if any(seed_factor(f) is not None and sp.sympify(seed_factor(f)).subs(vals) == 0 for f in factors):
            continue
        out.append(name)
    return out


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
_RES = None


def resultant():
    """Res_y(p1, p2) as a polynomial in x (cached)."""
    global _RES
    if _RES is None:
        _RES = sp.Poly(sp.resultant(P1, P2, y), x)
    return _RES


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
        rep.check(f"seed a{i} = coefficient of x^{4 - i} in R = table a{i}", zero(S(f"a{i}") - co[i]) and zero(T(f"a{i}") - co[i]))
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
    rep.say("  the x coefficient is printed as a repeating run of terms and the constant term is missing")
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
    rep.check("'b2' and 'b3' occur nowhere in the seed's formulas", not any(k in SEED for k in ("b2", "b3")))
    ts = row("TS2")
    rep.show("table TS2 chain", ts.chain)
    rep.check("table TS2 = (cubic, Y1) on a0 = 0 with b, K, a5 != 0",
              ts.chain == ("cubic", "Y1") and ts.zero == ("a0",) and set(ts.nonzero) == {"b", "K", "a5"})
    rep.check("the identity behind Y1 (Bezout) does not involve a0: it holds on a0 = 0 too",
              zero(T("S") * (r * x - p) + r**4 * T("R") - T("K") ** 2))
    rep.summary = "b2, b3 (and so I4) are undefined; TS2 uses Y1"


# ================================================================================================
# 3. The degenerate sets
# ================================================================================================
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
    res = _solve(pt)
    rep.show(f"solve {_fmt_point(pt)}: sets, curves", (res.triangular_sets, res.curves))
    rep.check("at p = 6/5, q = 8/5 (G = 0) the solutions form the line 4x + 3y - 5 (TS15), which contains the"
              " seed's single point (5/8, 5/6)", res.infinite and res.curves == ["4*x + 3*y - 5"]
              and 4 * sp.Rational(5, 8) + 3 * sp.Rational(5, 6) - 5 == 0)
    R0 = sp.factor(sp.together(T("R").subs(subs).subs(q, 0)))
    rep.show("R on the TS5 stratum at q = 0 (there a = 0, b = 1)", R0)
    rep.check("at q = 0, R = 4 - p^2: a nonzero constant where G = p^2 - 4 != 0, so the seed's q x - 1 = -1 (no"
              " solution) is right there", zero(R0 - (4 - p**2)))
    res0 = _solve(("1/2", "0", "0", "0", "1"))
    res2 = _solve(("2", "0", "0", "0", "1"))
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
    rep.say("  the blocks labelled (TS6) and (TS7) are the same text: SEED['TS7_*'] transcribes both")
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
              _divisible(free[0], T("K"), a) and free[0] != 0)
    bad = [reduce_chain(P, [(S("TS8_y"), y), (S("TS8_x2") * x**2 + S("TS8_x1") * x + S("TS8_x0"), x)], {a: aK})
           for P in (P1, P2)]
    rep.check("with A1 as printed, the set does not reduce ES on K = 0", bad != [0, 0])
    rep.check("table TS8 lives on K = 0", row("TS8").zero == ("K",))
    rep.summary = "A1 recovered (one monomial garbled); TS8's missing equation is K = 0"


def _divisible(poly, fac, var) -> bool:
    return sp.rem(sp.expand(sp.numer(sp.together(poly))), sp.expand(fac), var) == 0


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
    rep.check("and L gives the seed's y = 1/p", _divisible(red, p * y - 1, y))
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
    res = _solve(pt)
    on_line = [pt_ for pt_ in res.points if "TS11" in pt_.sets]
    rep.show(f"solve {_fmt_point(pt)}: sets, points from TS11, physical", (res.triangular_sets, len(on_line), len(res.solutions)))
    rep.check("at a = 1, p = r = 1 the line x = 1 carries solutions (from p2), which a y-equation taken from p1 misses",
              len(on_line) >= 1)
    rep.check("table TS11 = (xline, p2) on K = 0 with b, r != 0", row("TS11").chain == ("xline", "p2")
              and row("TS11").zero == ("K",))
    rep.summary = "TS11's y-equation must be p2 (or p1 only where a != 1); it applies on all of K = 0"


# ================================================================================================
# 4. The nondegeneracy conditions T_i and I0..I8
# ================================================================================================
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
    from p3p_classify.research.strata import SAMPLERS
    rng = random.Random(11)
    seen = set()
    for sampler in SAMPLERS.values():
        for _ in range(6):
            seen.update(seed_cover(tuple(str(v) for v in sampler(rng)), "literal"))
    rep.show("seed sets that apply somewhere (literal T_i, 6 points on each sampler stratum)", sorted(seen, key=lambda s: int(s[2:])))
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
    res = _solve(tuple(str(v) for v in pt))
    true_pose = [s for s in res.solutions if s.x.rational == 1 and s.digits(20)[1] == "1"]
    rep.show(f"solve {_fmt_point(pt)}: components, physical solutions", (res.components, len(res.solutions)))
    rep.check("the solver finds its true pose x = y = 1 (the seed's I0 != 0 would reject this scene)",
              len(true_pose) == 1 and res.realizable["realizable"])
    res2 = _solve(("-1", "1", "1", "1", "1"))
    rep.show("solve -1 1 1 1 1: I0, G, curves", (T("I0").subs({p: -1, q: 1, r: 1}), T("G").subs({p: -1, q: 1, r: 1}), res2.curves))
    rep.check("at p = -1, q = r = 1, a = b = 1 (I0 = 3 != 0, G = 0) ES has the curve x - y - 1: infinitely many"
              " solutions, physical for y > 0", res2.infinite and res2.curves == ["x - y - 1"])
    rep.check("the table uses I0 in no stratum", not any("I0" in ts.zero + ts.nonzero for ts in TABLE))
    rep.summary = "I0 is not the coplanarity condition (G is); I0 = 0 excludes real scenes; I0 is dropped"


# ================================================================================================
# 5. Exclusivity and coverage
# ================================================================================================
EXCLUSIVITY_WITNESS = ("1", "5/4", "1", "1", "7/9")   # realizable, K = 0 (data/physical_maxima.json, combinations)


@erratum("exclusivity", "the components are mutually incompatible",
         "'C_i and C_j (i != j) are mutually incompatible, so for given p, q, r, a, b only one component applies'",
         "false on K = 0 with b r != 0: the quadratic branch (TS8 or TS10) and the line x = p/r (TS11) apply"
         " together; the classifier reports [8, 10] (a0 != 0), [10] (a0 = 0: TS10 and TS11 are both C10) or [10, 15]"
         " (a curve); physical solutions can come from both.  Also TS16 + TS17/TS18 and TS3 + TS19 overlap")
def _exclusivity(rep):
    from p3p_classify.engine.classify import classify
    c = classify(1, 1, 2, 2, 1)
    rep.show("classify(1, 1, 2, 2, 1): K, components, sets", (c.values["K"], c.components, c.sets))
    rep.check("at p = q = 1, r = a = 2, b = 1 (K = 0) the classifier reports components [8, 10] (TS8, TS11)",
              c.values["K"] == 0 and c.components == [8, 10] and c.sets == ["TS8", "TS11"])
    ts8, ts11 = row("TS8"), row("TS11")
    rep.check("table: TS8's stratum (K = 0; b, r, a0 != 0) lies inside TS11's (K = 0; b, r != 0)",
              ts8.zero == ts11.zero and set(ts11.nonzero) <= set(ts8.nonzero))
    res = _solve(EXCLUSIVITY_WITNESS)
    by = _physical_by_set(res)
    rep.show(f"solve {_fmt_point(EXCLUSIVITY_WITNESS)}: components, physical by set, realizable",
             (res.components, by, res.realizable["realizable"]))
    rep.check("a realizable scene on K = 0 with 2 physical solutions from TS8 and 2 from TS11",
              res.realizable["realizable"] and by.get("TS8") == 2 and by.get("TS11") == 2 and len(res.solutions) == 4)
    # what the classifier reports on the rest of K = 0 (and on the other overlaps of the table)
    for pt, sets, comps, what in (
            (("3/2", 1, "1/2", "1/15", "49/60"), ["TS10", "TS11"], [10], "K = a0 = 0: two sets, one component C10"),
            ((-1, 1, 1, 1, 1), ["TS11", "TS15"], [10, 15], "R = 0 identically, r != 0: the line x = p/r and the curve"),
            ((1, 1, 0, "3/7", "4/7"), ["TS4"], [4], "K = 0 with r = 0: one set (TS4, TS5, TS9, TS13 or TS15)"),
            ((1, 2, 1, 1, 0), ["TS16", "TS17"], [14, 16], "b = 0, a = 1, q = 2, p = r: TS16 and the line x = 1")):
        c_ = classify(*pt)
        rep.show(f"classify{tuple(pt)}: sets, components", (c_.sets, c_.components))
        rep.check(f"{what}: the classifier reports {comps}", c_.sets == sets and c_.components == comps)
    c2 = classify(4, 3, "3/2", 0, 1)
    rep.show("classify(4, 3, 3/2, 0, 1) (p r = 2 q, a = 0, b = 1): sets", c2.sets)
    rep.check("the table's own TS3 and TS19 also overlap, on M and Z together (p r = 2 q, a = 0, b = 1; not realizable)",
              c2.sets == ["TS3", "TS19"])
    rep.summary = ("not exclusive on K = 0 with b r != 0: [8, 10], [10] or [10, 15] (and TS16 + TS17/TS18,"
                   " TS3 + TS19 overlap)")


def _added(rep, name, witness, generous_empty=True, curve=False):
    ts = row(name)
    rep.check(f"{name} is an added row of the table (component C{ts.component})", ts is not None and ts.provenance == ADDED)
    res = _solve(witness)
    by = _physical_by_set(res)
    own = [pt for pt in res.points if name in pt.sets]
    rep.show(f"solve {_fmt_point(witness)}: sets, solutions from {name}, physical by set, curves",
             (res.triangular_sets, len(own), by, res.curves))
    if curve:
        rep.check(f"{name} applies and ES has a curve of solutions there", name in res.triangular_sets and res.infinite)
    else:
        rep.check(f"{name} applies and contributes solutions ({len(own)}, {by.get(name, 0)} physical)",
                  name in res.triangular_sets and len(own) >= 1)
    lit, gen = seed_cover(witness, "literal"), seed_cover(witness, "generous")
    rep.show("seed sets that apply (T_i as printed)", lit or "none")
    rep.show("seed sets that apply (T_i without their identically vanishing factors)", gen or "none")
    rep.check("no seed set applies with the printed T_i", not lit)
    if generous_empty:
        rep.check("no seed set applies even with the identically vanishing factors dropped", not gen)
    return res, gen


@erratum("ts12_stratum", "the strata of a0 = a5 = 0",
         "TS2 needs I3 = a5 != 0 and TS3 covers a0 = a5 = 0 (its a-, b-equations); nothing else is printed",
         "a0 = a5 = 0 splits into M (TS3a = 0: TS3, TS6), Z (a = 0, b = 1: TS19), r = 0 & a + b = 1 (K = 0),"
         " and, where p r = 2 q, into p = q = 0 & a0 = 0 and r = +-2 & q = +-p & a0 = 0 (TS12); for |r| < 2"
         " TS12 is p = q = 0, a0 = 0")
def _ts12_stratum(rep):
    a5 = T("a5")
    c1, c0 = sp.Poly(a5, b).all_coeffs()
    rep.check("a5 is linear in b with coefficient 2q - p r", zero(c1 - (2 * q - p * r)))
    num = sp.factor(sp.numer(sp.together(T("a0").subs(b, -c0 / c1))))
    rep.show("numerator of a0 at b = b(a5 = 0)", num)
    rep.check("it is -a r^2 TS3a: components a = 0 (then b = 1: Z), r = 0 (then a + b = 1) and M",
              zero(num + a * r**2 * T("TS3a")))
    rep.check("on M, b(a5 = 0) agrees with TS3b", sp.cancel((-c0 / c1 - solve_linear(T("TS3b"), b))
                                                            .subs(a, solve_linear(T("TS3a"), a))) == 0)
    a5c = sp.factor(a5.subs(q, p * r / 2))
    rep.show("a5 at p r = 2 q", a5c)
    rep.check("at p r = 2 q, a5 = a p r (4 - r^2)/2 = a q (4 - r^2): a = 0, q = 0 (so p = 0 or r = 0) or r = +-2",
              zero(a5c - a * p * r * (4 - r**2) / 2))
    K_M = sp.factor(T("K").subs({a: solve_linear(T("TS3a"), a), b: solve_linear(T("TS3b"), b)}))
    rep.check("on M, K has the factor p: M-points with p = 0 have K = 0 (TS8/TS11), not TS12",
              sp.cancel(K_M.subs(p, 0)) == 0)
    rep.check("r = 0 with a + b = 1 has K = 0 (TS4, TS5)", zero(T("K").subs({r: 0, a: 1 - b})))
    rep.check("table TS12 = a0 = a5 = 0, b K != 0, unless TS3, TS6, TS19", set(row("TS12").zero) == {"a0", "a5"}
              and set(row("TS12").unless) == {"TS3", "TS6", "TS19"})
    rep.summary = "TS12 is p = q = 0 & a0 = 0 (plus r = +-2 & q = +-p & a0 = 0, not realizable)"


ADDED_WITNESSES = {
    "TS12": ("0", "0", "-1", "1", "1"),
    "TS13": ("0", "1/2", "0", "1/3", "2/3"),
    "TS14": ("1/2", "5/2", "1/3", "2", "0"),
    "TS15": ("-1", "1", "1", "1", "1"),
    "TS16": ("1/2", "5/2", "1/3", "1", "0"),
    "TS17": ("1", "2", "1", "1", "0"),
    "TS18": ("-1", "-2", "1", "1", "0"),
    "TS19": ("5/2", "1/2", "1/3", "0", "1"),
}


@erratum("added_ts12", "added set TS12 (p = q = 0, a0 = 0)",
         "(nothing: TS2 needs I3 = a5 != 0, TS3 and TS6 need I7 = p != 0, TS9 needs r = 0)",
         "TS12: the rest of a0 = a5 = 0 (see ts12_stratum), x from R (degree <= 2), y from Y1")
def _added12(rep):
    pt = ADDED_WITNESSES["TS12"]
    vals = {p: 0, q: 0, r: _fq(pt[2]), a: _fq(pt[3]), b: _fq(pt[4])}
    rep.check("the witness has p = q = 0 and a0 = 0, a5 = 0", T("a0").subs(vals) == 0 and T("a5").subs(vals) == 0)
    rep.check("a5 vanishes identically at p = q = 0", zero(T("a5").subs({p: 0, q: 0})))
    _added(rep, "TS12", pt)
    rep.summary = "p = q = 0, a0 = 0 has solutions that no seed set gives"


@erratum("added_ts13", "added set TS13 (p = r = 0, a + b = 1)",
         "(nothing: TS9's initials a + b - 1 vanish and T9 contains I1 = a0 = (a+b-1)^2; TS4/TS5 need I7 = p != 0)",
         "TS13: x from Q (linear there), y from p2")
def _added13(rep):
    res, _ = _added(rep, "TS13", ADDED_WITNESSES["TS13"])
    rep.check("the witness has the physical solution x = 4", any(s.x.rational == 4 for s in res.solutions))
    rep.summary = "p = r = 0, a + b = 1 has solutions that no seed set gives"


@erratum("added_ts14", "added set TS14 (b = 0)",
         "(nothing: T1..T8 contain I2 = b0 = b K^2; TS9 needs p = r = 0; TS10/TS11 need their a-, b-equations)",
         "TS14: p2 = x^2 - q x + 1, y from p1 (quadratic, initial 1 - a)")
def _added14(rep):
    rep.check("at b = 0, p2 = x^2 - q x + 1", zero(P2.subs(b, 0) - (x**2 - q * x + 1)))
    _added(rep, "TS14", ADDED_WITNESSES["TS14"])
    rep.summary = "b = 0 (A = C) has solutions, some with x, y > 0, that no seed set gives"


@erratum("added_ts15", "added set TS15 (R identically 0: a curve)",
         "(nothing: every set is zero-dimensional and Table 1 bounds every component)",
         "TS15: where a0 = ... = a4 = 0 (forces K = 0 and G = 0) p1, p2 share a curve; y from L on it")
def _added15(rep):
    res, gen = _added(rep, "TS15", ADDED_WITNESSES["TS15"], generous_empty=False, curve=True)
    rep.check("the seed sets that apply even generously are zero-dimensional (TS10/TS11 here): they cannot give the curve",
              set(gen) <= {"TS8", "TS10", "TS11"})
    rep.summary = "curves of solutions occur (coplanar rays) and are outside the seed's decomposition"


@erratum("added_ts16", "added set TS16 (b = 0, a = 1)",
         "(nothing: as for TS14)",
         "TS16: p2 = x^2 - q x + 1, p1 = (r x - p) y + 1 - x^2 linear in y; TS14's initial 1 - a vanishes here")
def _added16(rep):
    rep.check("at b = 0, a = 1, p1 = (r x - p) y + 1 - x^2", zero(P1.subs({a: 1, b: 0}) - ((r * x - p) * y + 1 - x**2)))
    res, gen = _added(rep, "TS16", ADDED_WITNESSES["TS16"], generous_empty=False)
    rep.check("generously the seed's TS8 applies (K = 0 at a = 1, b = 0); its y-initial p^2 - pqr + r^2 is fine, but"
              " TS8's T8 needs I2 = b K^2 != 0, and the table's TS8 needs b != 0 (initial b (r x - p) of L)",
              set(gen) <= {"TS8"} and zero(T("K").subs({a: 1, b: 0})))
    rep.summary = "b = 0, a = 1 needs its own set"


@erratum("added_ts17", "added sets TS17, TS18 (b = 0, a = 1, q = +-2, p = +-r: a line)",
         "(nothing)", "TS17: the line x = 1 (q = 2, p = r); TS18: the line x = -1 (q = -2, p = -r)")
def _added17(rep):
    for name, (xv, qv, sgn) in (("TS17", (1, 2, 1)), ("TS18", (-1, -2, -1))):
        sub = {b: 0, a: 1, q: qv, p: sgn * r, x: xv}
        rep.check(f"{name}: p1 and p2 vanish on the whole line x = {xv}", zero(P1.subs(sub)) and zero(P2.subs(sub)))
        _added(rep, name, ADDED_WITNESSES[name], generous_empty=False, curve=True)
    rep.summary = "two lines of solutions outside the seed's decomposition (x = 1 physical for y > 0; x = -1 never)"


@erratum("added_ts19", "added set TS19 (a = 0, b = 1)",
         "(nothing: TS2 needs I3 = a5 != 0 but a5 = 0 here; TS3 needs p r = 2 q at a = 0)",
         "TS19: the component Z of a0 = a5 = 0; x from R (degree <= 2), y from Y1")
def _added19(rep):
    rep.check("a0 = a5 = 0 at a = 0, b = 1", zero(T("a0").subs({a: 0, b: 1})) and zero(T("a5").subs({a: 0, b: 1})))
    _added(rep, "TS19", ADDED_WITNESSES["TS19"])
    rep.summary = "a = 0, b = 1 (B = C) has solutions that no seed set gives"


# ================================================================================================
# 6. Table 1 and physical maxima
# ================================================================================================
@erratum("physical_ts4", "physical maximum of TS4 (r = 0, a + b = 1)", "Table 1: C4 has at most 2 solutions",
         "at most 2 complex, at most 1 physical (proof by Vieta's formulas, below)")
def _phys4(rep):
    f = sp.Poly(T("TS4x"), x)
    c2, c1, c0 = f.all_coeffs()
    Ssum, Pprod = sp.cancel(-c1 / c2), sp.cancel(c0 / c2)
    rep.show("x1 + x2, x1 x2", (sp.factor(Ssum), sp.factor(Pprod)))
    rep.check("x1 + x2 = q x1 x2 (S = q P)", sp.cancel(Ssum - q * Pprod) == 0)
    # y_i = (2 - q x_i)/p from TS4's y-equation: p^2 y1 y2 = 4 - 2 q S + q^2 P, with S = q P
    x1, x2, Sy, Pp = sp.symbols("x1 x2 S P")
    prod = sp.expand((2 - q * x1) * (2 - q * x2)).subs(x1 * x2, Pp)
    prod = sp.expand(prod.subs(x1, Sy - x2)).subs(Sy, q * Pp)
    rep.show("p^2 y1 y2 with S = q P", sp.expand(prod))
    rep.check("p^2 y1 y2 = 4 - q^2 P", zero(prod - (4 - q**2 * Pp)))
    disc = sp.expand((q * Pp) ** 2 - 4 * Pp)
    rep.check("discriminant (x1 - x2)^2 = S^2 - 4P = P (q^2 P - 4)", zero(disc - Pp * (q**2 * Pp - 4)))
    rep.say("  two distinct real x > 0 need P > 0 and P (q^2 P - 4) > 0, i.e. q^2 P > 4; then p^2 y1 y2 < 0,")
    rep.say("  so y1, y2 have opposite signs: at most one solution has x > 0 and y > 0.")
    rep.check("table TS4 chain is (TS4x, TS4y = p y + q x - 2)", row("TS4").chain == ("TS4x", "TS4y")
              and zero(T("TS4y") - (p * y + q * x - 2)))
    rep.summary = "TS4: physical maximum 1 (proven), Table 1 says 2"


@erratum("physical_ts3", "physical maximum of TS3", "Table 1: C3 has at most 2 solutions",
         "2, attained: x1 + x2 = q x1 x2 and y = q x / p, so both can be positive (p = q = 1, r = 1/4)")
def _phys3(rep):
    c2, c1, c0 = sp.Poly(T("TS3x"), x).all_coeffs()
    rep.check("x1 + x2 = q x1 x2", sp.cancel(-c1 / c2 - q * c0 / c2) == 0)
    pt = ("1", "1", "1/4", "4/9", "4/9")
    res = _solve(pt)
    rep.show(f"solve {_fmt_point(pt)}: sets, physical", (res.triangular_sets, [s.digits(6) for s in res.solutions]))
    rep.check("2 physical solutions from TS3 at a realizable scene", res.triangular_sets == ["TS3"]
              and len(res.solutions) == 2 and res.realizable["realizable"])
    rep.summary = "TS3: physical maximum 2 = Table 1 (attained)"


@erratum("physical_symmetry", "physical maxima of TS9, TS13 and TS12 (sign symmetry)",
         "Table 1: C9 has at most 4 solutions (TS13, TS12 are not in the seed)",
         "p = r = 0: ES is even in y, so TS9 has at most 2 and TS13 at most 1 physical solution;"
         " p = q = 0: ES is invariant under (x, y) -> (-x, -y), so TS12 (|r| < 2) has at most 1")
def _phys_sym(rep):
    e = {p: 0, r: 0}
    rep.check("p = r = 0: p1(x, -y) = p1(x, y) and p2(x, -y) = p2(x, y)",
              zero(P1.subs(e) - P1.subs(e).subs(y, -y)) and zero(P2.subs(e) - P2.subs(e).subs(y, -y)))
    rep.say("  so the solutions of TS9 (at most 4) and TS13 (at most 2) come in pairs (x, y), (x, -y) with y != 0")
    rep.say("  (y = 0 points are not physical): TS9 <= 2, TS13 <= 1 physical.")
    e = {p: 0, q: 0}
    sym = {x: -x, y: -y}
    rep.check("p = q = 0: p_i(-x, -y) = p_i(x, y)", zero(P1.subs(e) - P1.subs(e).subs(sym, simultaneous=True))
              and zero(P2.subs(e) - P2.subs(e).subs(sym, simultaneous=True)))
    rep.check("(0, 0) never solves ES (p1(0, 0) = 1)", P1.subs({x: 0, y: 0}) == 1)
    rep.say("  so TS12's solutions at p = q = 0 (at most 2) pair off as (x, y), (-x, -y): at most 1 physical.")
    for name, bound, wit in (("TS9", 2, ("0", "13/16", "0", "8", "46/7")), ("TS13", 1, ADDED_WITNESSES["TS13"]),
                             ("TS12", 1, ADDED_WITNESSES["TS12"])):
        res = _solve(wit)
        k = _physical_by_set(res).get(name, 0)
        rep.show(f"solve {_fmt_point(wit)}: physical from {name}", k)
        rep.check(f"{name}: {bound} physical attained", k == bound)
    rep.summary = "TS9: 2, TS13: 1, TS12 (|r| < 2): 1 -- proven and attained"


@erratum("physical_ts12", "physical maximum of TS12", "(TS12 is not in the seed)",
         "at most 1: on p = q = 0 by the (x, y) -> (-x, -y) symmetry (physical_symmetry); on the non-realizable"
         " part r = +-2, q = +-p every solution has y = +-x, so v = (x -+ y)^2 = 0 or y = -x: none is physical")
def _phys12(rep):
    # exact for every p, a, b (not only for generic values): the ideal (p1, p2, a0) at r = 2s, q = s p, saturated
    # by b K (y - s x), is the unit ideal -- so at every point of that stratum with b K != 0 (TS12 needs both),
    # every solution has y = s x.  (A lex basis over Q(p, m) would only show this for generic p, m.)
    t = sp.Symbol("t_sat")
    for s in (1, -1):
        sub = {r: 2 * s, q: s * p}
        f1, f2, a0_, K_ = (sp.expand(e.subs(sub)) for e in (P1, P2, T("a0"), T("K")))
        rep.check(f"a5 = 0 identically at r = {2 * s}, q = {s}p (TS12's part where p r = 2q, r = {2 * s})",
                  zero(T("a5").subs(sub)))
        G = sp.groebner([f1, f2, a0_, 1 - t * b * K_ * (y - s * x)], t, x, y, a, b, p, order="grevlex")
        rep.show(f"Groebner basis of (p1, p2, a0) : (b K (y - {s}x))^oo at r = {2 * s}, q = {s}p", G.exprs)
        rep.check(f"it is (1): every solution there with b K != 0 has y = {s}x", G.exprs == [1])
    rep.check("r = 2: v = x^2 + y^2 - 2xy = (x - y)^2 = 0 at y = x; r = -2: y = -x, so x, y > 0 is impossible",
              zero((x**2 + y**2 - 2 * x * y).subs(y, x)))
    res = _solve(ADDED_WITNESSES["TS12"])
    rep.check("1 physical solution attained (p = q = 0, r = -1, a = b = 1)", _physical_by_set(res).get("TS12") == 1)
    rep.summary = "TS12: physical maximum 1 (proven, attained), Table-style bound 2"


@erratum("physical_nonreal", "physical solutions on b = 0 and a = 0",
         "(not in the seed)", "b = 0 and |q| < 2: x^2 - q x + 1 has no real root; a = 0 and |p| < 2:"
         " y^2 - p y + 1 has no real root; so TS14, TS16, TS17, TS18 (b = 0) and TS19 (a = 0) have no real"
         " solution at all for angle parameters |p|, |q| < 2 (and a = 0 or b = 0 is no real triangle anyway)")
def _phys_nonreal(rep):
    rep.check("b = 0: p2 = x^2 - q x + 1 with discriminant q^2 - 4", zero(P2.subs(b, 0) - (x**2 - q * x + 1))
              and zero(sp.discriminant(x**2 - q * x + 1, x) - (q**2 - 4)))
    rep.check("a = 0: p1 = y^2 - p y + 1 with discriminant p^2 - 4", zero(P1.subs(a, 0) - (y**2 - p * y + 1)))
    for name in ("TS14", "TS16", "TS17", "TS18"):
        rep.check(f"{name} lies on b = 0", "b" in row(name).zero)
    rep.check("TS19 lies on a = 0", "a" in row("TS19").zero)
    res = _solve(("1/2", "3/2", "1/3", "2", "0"))
    rep.check("e.g. solve 1/2 3/2 1/3 2 0 (b = 0, |q| < 2): no real solution", res.n_real == 0)
    rep.summary = "0 physical solutions for |p|, |q| < 2; outside that range the search maxima apply"


def _data_or_none():
    try:
        return load_physical_maxima()
    except FileNotFoundError:
        return None


# physical maxima proven in the errata above (set -> (value, erratum, scope))
PROVEN = {"TS3": (2, "physical_ts3", "all"), "TS4": (1, "physical_ts4", "all"),
          "TS9": (2, "physical_symmetry", "all"), "TS13": (1, "physical_symmetry", "all"),
          "TS12": (1, "physical_ts12", "all"), "TS14": (0, "physical_nonreal", "|q| < 2"),
          "TS16": (0, "physical_nonreal", "|q| < 2"), "TS19": (0, "physical_nonreal", "|p| < 2")}


@erratum("table1", "Table 1 bounds against physical maxima (from data/physical_maxima.json)",
         "Table 1: maximum numbers of solutions C1..C10 = 4, 3, 2, 2, 1, 1, 1, 2, 4, 3",
         "the bounds count complex solutions of a set; the physical maximum (x, y > 0, v > 0) is lower for"
         " TS4, TS9, TS13, TS12 (proven) and 0 on b = 0 or a = 0 for |p|, |q| < 2; elsewhere it equals the bound (attained)")
def _table1(rep):
    data = _data_or_none()
    rep.check("data/physical_maxima.json exists", data is not None)
    if data is None:
        rep.summary = "run the search first"
        return
    rep.say(f"  search: {data['points_evaluated']} points, seed {data['seed']}, {data['command']}")
    rows = []
    rep.say(f"  {'set':5s} {'C':>3s} {'seed T1':>7s} {'bound':>5s} {'max complex':>11s} {'max phys':>8s}"
            f" {'realizable':>10s}  status")
    for ts in TABLE:
        s = data["sets"].get(ts.name, {})
        seed_b = SEED_TABLE1.get(ts.component) if ts.provenance != ADDED else None
        mp, mr, mc = s.get("max_physical", -1), s.get("max_physical_realizable", -1), s.get("max_complex", -1)
        proof = PROVEN.get(ts.name)
        if ts.bound is None:
            status = "curve: infinitely many solutions (see added_ts15, added_ts17)"
        elif proof and proof[2] == "all":
            status = f"= {proof[0]} proven ({proof[1]})"
        elif mp == ts.bound:
            status = "= bound (attained)"
        else:
            status = f">= {mp} (search lower bound)"
        if proof and proof[2] != "all":
            status += f"; = {proof[0]} for {proof[2]} ({proof[1]})"
        rep.say(f"  {ts.name:5s} {ts.component:3d} {str(seed_b):>7s} {str(ts.bound):>5s} {mc:11d} {mp:8d} {mr:10d}  {status}")
        rows.append((ts, mp, mc, proof))
    rep.say("  (max phys / realizable: -1 = no such point; a maximum equal to the bound is exact, since the bound")
    rep.say("   counts all distinct complex solutions of the set)")
    for ts, mp, mc, proof in rows:
        if ts.bound is not None:
            rep.check(f"{ts.name}: physical max found {mp} <= bound {ts.bound} and complex max found {mc} = bound",
                      0 <= mp <= ts.bound and mc == ts.bound)
        if proof and proof[2] == "all":
            rep.check(f"{ts.name}: search agrees with the proof ({proof[0]})", mp == proof[0])
    problems = check_witnesses(data)
    for pr_ in problems:
        rep.say("  " + pr_)
    rep.check("every stored witness re-solves to its stored count", not problems)
    rep.summary = "Table 1 is a bound on complex solutions; see the table above for physical maxima"


# ================================================================================================
# Physical-maximum search (offline; results in data/physical_maxima.json)
# ================================================================================================
def _flint():
    from flint import fmpq
    return fmpq


def _draw(kind, rng):
    fmpq = _flint()
    if kind == "c":            # |.| < 2: 2 cos of an angle in (0, pi)
        d = rng.randint(1, 24)
        return fmpq(rng.randint(-(2 * d - 1), 2 * d - 1), d)
    if kind == "pos":
        return fmpq(rng.randint(1, 48), rng.randint(1, 12))
    if kind == "unit":
        d = rng.randint(2, 24)
        return fmpq(rng.randint(1, d - 1), d)
    if kind == "big":          # |.| > 2
        return (2 + fmpq(rng.randint(1, 48), rng.randint(1, 12))) * rng.choice((-1, 1))
    return fmpq(rng.randint(-72, 72), rng.randint(1, 12))   # "any"


def _in_kind(kind, v) -> bool:
    return {"c": lambda: -2 < v < 2, "pos": lambda: v > 0, "unit": lambda: 0 < v < 1,
            "big": lambda: v > 2 or v < -2}.get(kind, lambda: True)()


def _coplanar_angles(s1, s2):
    c1, n1 = 2 * (1 - s1 * s1) / (1 + s1 * s1), 4 * s1 / (1 + s1 * s1)
    c2, n2 = 2 * (1 - s2 * s2) / (1 + s2 * s2), 4 * s2 / (1 + s2 * s2)
    return (c1 * c2 - n1 * n2) / 2, c1, c2          # p = 2cos(beta + gamma), q, r


def _k0_a(p_, q_, r_, b_):
    e = p_ * p_ - p_ * q_ * r_ + r_ * r_
    return None if e == 0 else (e - b_ * (p_ * p_ - r_ * r_)) / e


def _build(family, f):
    fmpq = _flint()
    z, one = fmpq(0), fmpq(1)
    if family == "generic":
        return tuple(f)
    if family == "a0=0":
        p_, q_, r_, m = f
        d = m * m + 1 - m * r_
        return None if d == 0 else (p_, q_, r_, m * m / d, 1 / d)
    if family == "K=0":
        p_, q_, r_, b_ = f
        a_ = _k0_a(p_, q_, r_, b_)
        return None if a_ is None else (p_, q_, r_, a_, b_)
    if family == "K=0,a0=0":
        p_, q_, r_ = f
        c = p_**4 - p_**3 * q_ * r_ + p_**2 * q_**2 + p_ * q_ * r_**3 - 4 * p_ * q_ * r_ - r_**4 + 4 * r_**2
        e = p_ * p_ - p_ * q_ * r_ + r_ * r_
        return None if c == 0 else (p_, q_, r_, (p_ * q_ - 2 * r_) ** 2 / c, e * e / c)
    if family in ("M (TS3)", "M,I6=0 (TS6)"):
        if family == "M (TS3)":
            p_, q_, r_ = f
        else:
            p_, q_ = f
            s = p_ * p_ + q_ * q_
            if s == 0:
                return None
            r_ = 4 * p_ * q_ / s
        D = (r_ * r_ - 4) * (p_ * p_ - p_ * q_ * r_ + q_ * q_)
        return None if D == 0 else (p_, q_, r_, -(p_ * r_ - 2 * q_) ** 2 / D, -(q_ * r_ - 2 * p_) ** 2 / D)
    if family.startswith("Z: a=0,b=1"):
        return (f[0], f[1], f[2], z, one)
    if family == "r=0,a+b=1":
        return (f[0], f[1], z, 1 - f[2], f[2])
    if family == "r=0,a+b=1,I8=0":
        s = f[0] ** 2 + f[1] ** 2
        return None if s == 0 else (f[0], f[1], z, f[1] ** 2 / s, f[0] ** 2 / s)
    if family == "p=r=0":
        return (z, f[0], z, f[1], f[2])
    if family == "p=r=0,a+b=1":
        return (z, f[0], z, 1 - f[1], f[1])
    if family.startswith("p=q=0,a0=0") or family.startswith("r=2,q=p,a0=0") or family.startswith("r=-2,q=-p"):
        if family.startswith("p=q=0"):
            p_, q_, r_, m = z, z, f[0], f[1]
        elif family.startswith("r=2"):
            p_, q_, r_, m = f[0], f[0], fmpq(2), f[1]
        else:
            p_, q_, r_, m = f[0], -f[0], fmpq(-2), f[1]
        d = m * m + 1 - m * r_
        return None if d == 0 else (p_, q_, r_, m * m / d, 1 / d)
    if family == "a=1,p=r (K=0)":
        return (f[0], f[1], f[0], one, f[2])
    if family == "a=1,p=-r (K=0)":
        return (-f[0], f[1], f[0], one, f[2])
    if family == "b=0 (|q|>2)":
        return (f[0], f[1], f[2], f[3], z)
    if family == "b=0,a=1 (|q|>2)":
        return (f[0], f[1], f[2], one, z)
    if family in ("coplanar rays", "coplanar rays,K=0"):
        p_, q_, r_ = _coplanar_angles(f[0], f[1])
        if family == "coplanar rays":
            return (p_, q_, r_, f[2], f[3])
        a_ = _k0_a(p_, q_, r_, f[2])
        return None if a_ is None else (p_, q_, r_, a_, f[2])
    raise KeyError(family)


# biased families: free coordinates (kinds) mapped onto a stratum; drawn toward realizable scenes
FAMILIES = {
    "generic": ("c", "c", "c", "pos", "pos"),
    "a0=0": ("c", "c", "c", "any"),
    "K=0": ("c", "c", "c", "pos"),
    "K=0,a0=0": ("c", "c", "c"),
    "M (TS3)": ("c", "c", "c"),
    "M,I6=0 (TS6)": ("c", "c"),
    "Z: a=0,b=1": ("c", "c", "c"),
    "Z: a=0,b=1 (|p|>2)": ("big", "any", "any"),
    "r=0,a+b=1": ("c", "c", "unit"),
    "r=0,a+b=1,I8=0": ("c", "c"),
    "p=r=0": ("c", "pos", "pos"),
    "p=r=0,a+b=1": ("c", "unit"),
    "p=q=0,a0=0 (TS12)": ("c", "any"),
    "r=2,q=p,a0=0 (TS12)": ("any", "any"),
    "r=-2,q=-p,a0=0 (TS12)": ("any", "any"),
    "a=1,p=r (K=0)": ("c", "c", "pos"),
    "a=1,p=-r (K=0)": ("c", "c", "pos"),
    "b=0 (|q|>2)": ("c", "big", "c", "pos"),
    "b=0,a=1 (|q|>2)": ("c", "big", "c"),
    "coplanar rays": ("any", "any", "pos", "pos"),
    "coplanar rays,K=0": ("any", "any", "pos"),
}


def _draw_free(family, rng):
    fmpq = _flint()
    kinds = FAMILIES[family]
    if family == "generic" and rng.random() < 0.4:    # near the symmetric configuration p = q = r, a = b = 1
        t = _draw("c", rng)
        jitter = [fmpq(rng.randint(-3, 3), rng.randint(8, 64)) for _ in range(5)]
        f = [t + jitter[0], t + jitter[1], t + jitter[2], 1 + jitter[3], 1 + jitter[4]]
        if all(_in_kind(k, v) for k, v in zip(kinds, f)):
            return tuple(f)
    return tuple(_draw(k, rng) for k in kinds)


def _perturb(family, f, rng):
    fmpq = _flint()
    kinds = FAMILIES[family]
    for _ in range(20):
        g = list(f)
        i = rng.randrange(len(g))
        step = g[i] + fmpq(rng.choice((-1, 1)) * rng.randint(1, 3), rng.randint(4, 96))
        simple = Fraction(int(step.p), int(step.q)).limit_denominator(720)   # keep witnesses short
        g[i] = fmpq(simple.numerator, simple.denominator)
        if _in_kind(kinds[i], g[i]):
            return tuple(g)
    return tuple(f)


def _height(wit) -> int:
    return sum(len(w) for w in wit["params"]) if wit else 1 << 30


class _Record:
    """Per-set maxima over the points seen (exact counts, witness parameters as strings)."""

    def __init__(self):
        self.sets: dict = {}
        self.joint: dict = {}      # "TS8+TS11" -> maxima of the total physical count
        self.evaluated = self.realizable = self.errors = 0

    def add(self, params, origin):
        from p3p_classify.engine.solve import solve_point
        try:
            res = solve_point(params)
        except Exception:      # noqa: BLE001 - an engine failure is recorded, never hidden
            self.errors += 1
            return None
        self.evaluated += 1
        real = bool(res.realizable.get("realizable"))
        self.realizable += real
        wit = {"params": [str(v) for v in params], "origin": origin}
        height = sum(len(w) for w in wit["params"])
        counts = {}
        for ts in res.triangular_sets:
            phys = sum(1 for pt in res.solutions if ts in pt.sets)
            cplx = sum(1 for pt in res.points if ts in pt.sets)
            counts[ts] = phys
            s = self.sets.setdefault(ts, {"points": 0, "realizable_points": 0, "max_physical": -1,
                                          "max_physical_realizable": -1, "max_complex": -1, "curve_points": 0})
            s["points"] += 1
            s["realizable_points"] += real
            s["curve_points"] += bool(res.infinite)
            for key, wkey, val, ok in (("max_physical", "witness", phys, True),
                                       ("max_physical_realizable", "witness_realizable", phys, real),
                                       ("max_complex", "witness_complex", cplx, True)):
                if ok and (val > s[key] or (val == s[key] and height < _height(s.get(wkey)))):
                    s[key], s[wkey] = val, wit      # keep the shortest witness among the maximal ones
        if len(counts) > 1:                     # several sets at once: total physical per combination
            combo = self.joint.setdefault("+".join(res.triangular_sets), {})
            tot = len(res.solutions)
            for key, ok in (("max_total_physical", True), ("max_total_physical_realizable", real)):
                wkey = "witness" + ("_realizable" if key.endswith("realizable") else "")
                if ok and (tot > combo.get(key, -1)
                           or (tot == combo.get(key) and height < _height(combo.get(wkey)))):
                    combo[key] = tot
                    combo[wkey] = dict(wit, by_set=counts)
        return res, counts, real


def _run_family(job):
    family, seed, n_random, n_climb = job
    from p3p_classify.engine.physical import scene_conditions
    rng = random.Random(f"{seed}:{family}")
    rec = _Record()
    best: dict = {}      # (set, realizable?) -> (count, free)
    for i in range(n_random):
        free = params = None
        for _ in range(20):                       # bias: retry a few times for a realizable scene
            free = _draw_free(family, rng)
            params = _build(family, free)
            if params is not None and not scene_conditions(params)["failed"]:
                break
        if params is None:
            continue
        out = rec.add(params, f"family {family!r}, seed {seed}, draw {i}")
        if out is None:
            continue
        res, counts, real = out
        targets = dict(counts)
        if len(counts) > 1:                       # also climb the total of a combination of sets
            targets["+".join(res.triangular_sets)] = len(res.solutions)
        for ts, k in targets.items():
            for flag in ((False, True) if real else (False,)):
                if k > best.get((ts, flag), (-1, None))[0]:
                    best[(ts, flag)] = (k, free)
    # climb: perturb the best point of each set, keep moves that do not lower its physical count
    for (ts, flag), (k, free) in sorted(best.items()):
        cur = (k, free)
        for j in range(n_climb):
            cand = _perturb(family, cur[1], rng)
            params = _build(family, cand)
            if params is None:
                continue
            if flag and scene_conditions(params)["failed"]:
                continue
            out = rec.add(params, f"family {family!r}, seed {seed}, climb {ts}{' realizable' if flag else ''} step {j}")
            if out is None:
                continue
            res, counts, _ = out
            if "+" in ts:
                got = len(res.solutions) if "+".join(res.triangular_sets) == ts else None
            else:
                got = counts.get(ts)
            if got is not None and got >= cur[0]:
                cur = (got, cand)
    return family, "biased family", rec


def _run_sampler(job):
    name, seed, n = job
    from p3p_classify.research.strata import SAMPLERS
    rng = random.Random(f"{seed}:{name}")
    rec = _Record()
    for i in range(n):
        rec.add(SAMPLERS[name](rng), f"strata.SAMPLERS[{name!r}], seed {seed}, draw {i}")
    return name, "strata.SAMPLERS", rec


def _run_job(job):
    return _run_family(job[1:]) if job[0] == "family" else _run_sampler(job[1:])


def physical_search(n_random: int = 6000, n_climb: int = 600, n_sampler: int = 2000, seed: int = 2026,
                    workers: int = 2, families=None, samplers=None) -> dict:
    """Search every stratum for the largest number of physical solutions attributed to each set.

    For each biased family (:data:`FAMILIES`: exact rational parametrisations of the strata, drawn
    with |p|, |q|, |r| < 2 and a, b > 0 where the stratum allows it, retried up to 20 times for a
    realizable scene) ``n_random`` points, then ``n_climb`` hill-climbing steps from the best point of
    each set (all points, and realizable points only); for each ``strata.SAMPLERS`` entry ``n_sampler``
    points.  A physical solution is one in ``SolveResult.solutions`` (real, x > 0, y > 0, v > 0); it
    is attributed to every set in its ``sets``.  Returns the JSON-ready summary.
    """
    from concurrent.futures import ProcessPoolExecutor

    from p3p_classify.research.strata import SAMPLERS
    fams = list(FAMILIES) if families is None else list(families)
    samps = list(SAMPLERS) if samplers is None else list(samplers)
    jobs = [("family", f, seed, n_random, n_climb) for f in fams] + [("sampler", s, seed, n_sampler) for s in samps]
    t0 = time.time()
    if workers > 1:
        with ProcessPoolExecutor(workers) as pool:
            results = list(pool.map(_run_job, jobs))
    else:
        results = [_run_job(j) for j in jobs]
    sets: dict = {}
    joint: dict = {}
    sources = {}
    for name, kind, rec in results:
        sources[f"{'family' if kind == 'biased family' else 'strata.SAMPLERS'}: {name}"] = {"kind": kind, "evaluated": rec.evaluated, "realizable": rec.realizable, "errors": rec.errors}
        for ts, s in rec.sets.items():
            m = sets.setdefault(ts, {"points": 0, "realizable_points": 0, "curve_points": 0, "max_physical": -1,
                                     "max_physical_realizable": -1, "max_complex": -1})
            for k in ("points", "realizable_points", "curve_points"):
                m[k] += s[k]
            for k, w in (("max_physical", "witness"), ("max_physical_realizable", "witness_realizable"),
                         ("max_complex", "witness_complex")):
                if s[k] > m[k] or (s[k] == m[k] and w in s and _height(s[w]) < _height(m.get(w))):
                    m[k], m[w] = s[k], s[w]
        for combo, c in rec.joint.items():
            j = joint.setdefault(combo, {})
            for k in ("max_total_physical", "max_total_physical_realizable"):
                w = "witness" + ("_realizable" if k.endswith("realizable") else "")
                if k in c and (c[k] > j.get(k, -1) or (c[k] == j[k] and _height(c[w]) < _height(j.get(w)))):
                    j[k], j[w] = c[k], c[w]
    by_name = {ts.name: ts for ts in TABLE}
    out_sets = {}
    for ts in TABLE:
        m = sets.get(ts.name, {"points": 0})
        m = dict(m, component=ts.component, table_bound=ts.bound,
                 seed_table1=SEED_TABLE1.get(ts.component) if ts.provenance != ADDED else None)
        out_sets[ts.name] = m
    return {
        "description": ("Largest number of physical solutions (real, x > 0, y > 0, v > 0) attributed to each"
                        " triangular set, found by exact search.  A found maximum is a LOWER BOUND on the true"
                        " physical maximum unless it equals the set's bound or docs/errata.md proves it."),
        "command": (f"python3 -m p3p_classify.errata search --n-random {n_random} --n-climb {n_climb}"
                    f" --n-sampler {n_sampler} --seed {seed}"),
        "seed": seed, "n_random": n_random, "n_climb": n_climb, "n_sampler": n_sampler,
        "points_evaluated": sum(s["evaluated"] for s in sources.values()),
        "elapsed_s": round(time.time() - t0, 1),
        "sources": sources,
        "sets": {k: out_sets[k] for k in by_name},
        "combinations": {k: joint[k] for k in sorted(joint)},
    }


def load_physical_maxima(path=DATA_FILE) -> dict:
    """The stored search results (package data unless ``path`` names another file)."""
    path = Path(path) if isinstance(path, str) else path
    with path.open(encoding="utf-8") as fh:
        return json.load(fh)


def check_witnesses(data: dict) -> list[str]:
    """Re-solve every stored witness; return the list of mismatches (empty when all reproduce)."""
    from p3p_classify.engine.solve import solve
    problems = []
    for combo, c in data.get("combinations", {}).items():
        for key, wkey in (("max_total_physical", "witness"), ("max_total_physical_realizable", "witness_realizable")):
            if wkey not in c:
                continue
            res = solve(*c[wkey]["params"])
            by_set = {ts: sum(1 for pt in res.solutions if ts in pt.sets) for ts in res.triangular_sets}
            if "+".join(res.triangular_sets) != combo or len(res.solutions) != c[key] or by_set != c[wkey]["by_set"]:
                problems.append(f"{combo} {wkey}: stored {c[key]} {c[wkey]['by_set']}, got {len(res.solutions)} {by_set}")
    for name, s in data["sets"].items():
        for key, wkey, count_of in (("max_physical", "witness", "solutions"),
                                    ("max_physical_realizable", "witness_realizable", "solutions"),
                                    ("max_complex", "witness_complex", "points")):
            if wkey not in s:
                continue
            res = solve(*s[wkey]["params"])
            got = sum(1 for pt in getattr(res, count_of) if name in pt.sets)
            if name not in res.triangular_sets or got != s[key]:
                problems.append(f"{name} {wkey}: stored {s[key]}, got {got} (sets {res.triangular_sets})")
            if wkey == "witness_realizable" and not res.realizable["realizable"]:
                problems.append(f"{name} {wkey}: not realizable")
    return problems


# ================================================================================================
# Command line
# ================================================================================================
def main(argv=None) -> int:
    import argparse
    ap = argparse.ArgumentParser(prog="python3 -m p3p_classify.errata",
                                 description="Print the computation behind an erratum and its verdict.")
    ap.add_argument("names", nargs="*", help="erratum names, 'all', or 'search'")
    ap.add_argument("--list", action="store_true", help="list the errata")
    ap.add_argument("--n-random", type=int, default=6000)
    ap.add_argument("--n-climb", type=int, default=600)
    ap.add_argument("--n-sampler", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("-o", "--output", default=None, help="search: write the JSON here (default: stdout)")
    ns = ap.parse_args(argv)
    if ns.list or not ns.names:
        for name, fn in ERRATA.items():
            print(f"{name:28s} {fn.meta[1]}")
        return 0
    if ns.names == ["search"]:
        data = physical_search(ns.n_random, ns.n_climb, ns.n_sampler, ns.seed, ns.workers)
        text = json.dumps(data, indent=1)
        if ns.output:
            Path(ns.output).write_text(text + "\n", encoding="utf-8")
            print(f"wrote {ns.output}: {data['points_evaluated']} points in {data['elapsed_s']} s", file=sys.stderr)
        else:
            print(text)
        return 0
    names = list(ERRATA) if ns.names == ["all"] else ns.names
    unknown = [n for n in names if n not in ERRATA]
    if unknown:
        print(f"unknown erratum: {', '.join(unknown)} (see --list)", file=sys.stderr)
        return 2
    ok = True
    for name in names:
        rep = run(name)
        print(rep.text())
        print()
        ok &= rep.verdict
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
