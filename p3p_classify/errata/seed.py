"""The seed, transcribed as printed: the polynomials of its OCR text, its T_i and its Table 1.

The seed (``/work/shared/seeds/000_a3e451edc5e0de71.txt``, an OCR'd Chinese summary of Gao, Hou,
Tang, Cheng, TPAMI 2003) is copied here term by term: ``'^'`` -> ``'**'``, implicit products made
explicit.  Garbled or missing parts are marked in comments.  Nothing here is used at run time;
the errata compare it with ES and with THE TABLE.  :func:`S` is the seed's own evaluator (the
table's text has its own, :func:`p3p_classify.table.text.sympy_namespace`).

>>> S("a0") - S("TS2_a")          # the printed a0 against the right a0 that TS2 prints (erratum a0)
a*b*r**2 - b*q*r**2
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from p3p_classify.table.decomposition import PARAMETERS, UNKNOWNS

__all__ = ["SEED", "SEED_T", "SEED_TABLE1", "S"]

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
    # then "+(" and a run of 57 terms that repeats itself and breaks off after "-2pa^2q-" (dangling sign
    # dropped here): b1_x1.  No ")x" and no constant term follow.  (A line printed after the break,
    # "+4pbr + prbq^2 - ... + 6r^2q", is not transcribed: where it belongs is not clear.)
    "b1_factor": "(1 - a - b)*x**2 + (q*a - q)*x + 1 - a + b",
    "b1_x3": "a**2*r**3 + 2*b*r**3*a - b*r**5*a - 2*a*r**3 + r**3 + b**2*r**3 - 2*r**3*b",
    "b1_x2": ("p*r**2 + p*a**2*r**2 - 2*b*r**3*q*a + 2*r**3*b*q - 2*r**3*q - 2*p*a*r**2 - 2*p*r**2*b + r**4*p*b"
              " + 4*a*r**3*q + b*q*a*r**5 - 2*r**3*a**2*q + 2*r**2*p*b*a + b**2*r**2*p - r**4*p*b"),
    "b1_x1": ('r**3*q**2 + r**5*b**2 + r*p**2*b**2 - 4*a*r**3 - 2*a*r**3*q**2 + r**3*q**2*a**2 + 2*a**2*r**3 -'
              ' 2*b**2*r**3 - 2*p**2*b*r + 4*p*a*r**2*q + 2*a*p**2*r*b - 2*a*r**2*q**2 - 2*p**2*a**2*r*q + r**2*p**2 -'
              ' 2*r**3*a - 2*p**3*b + p**3*b**2 - 2*p**2*q*r - 2*b**2*r**2*p + r**4*p*b + 2*p*a**2*r**2 - 2*r**3*a**2*q'
              ' + 2*r**2*b*q - 2*p**2*a**2*r*q + p*a**2*r**2 - 2*r**3*a - 2*p**3*b + p**3*b**2 - 2*p**2*a*r -'
              ' 2*b**2*r**2*p + r**4*p*b + 2*p*a**2*r**2 - 2*r**3*a - 2*p**3*a + p**3*a - 2*p**3*b + p**3*b**2 -'
              ' 2*p**2*a*r - 2*b**2*r**2*p + r**4*p*b + 2*p*a**2*r**2 - 2*r**3*a - 2*p**3*a + p**3*a - 2*p**3*b +'
              ' p**3*b**2 - 2*p**2*a*r - 2*b**2*r**2*p + r**4*p*b + 2*p*a**2*r**2 - 2*r**3*a - 2*p**3*a + p**3*a -'
              ' 2*p**3*b + p**3*b**2 - 2*p**2*a*r**2 - 2*p*a**2*q'),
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


# the names the transcription uses: the table's variables, the depths X, Y, Z, the sides A, B, C and v
_NAMES = {name: sp.Symbol(name) for name in PARAMETERS + UNKNOWNS + ("X", "Y", "Z", "A", "B", "C", "v")}


@lru_cache(maxsize=None)
def S(name: str) -> sp.Expr:
    """A seed polynomial (as printed), as an expanded sympy expression."""
    return sp.expand(sp.sympify(SEED[name], locals=_NAMES))
