"""The words the output uses, in one place: what each name means, for people.

``solve``'s text output prints these phrases next to the names, and ``docs/glossary.md``
lists every entry of every dictionary here (a test checks that the two agree).

* :data:`CONDITIONS` -- every condition of the table (``table.decomposition.CONDITIONS``) that a
  result's ``vanishing`` list can name, and the seed's names I0 ... I8 that it uses for some of them
  (:data:`SEED_NAMES`: I1 is a0, I2 is b0, I3 is a5, I5 is r, I7 is p);
* :data:`TERMS` -- the words of the output (p, q, r, a, b, x, y, physical, seed, ...);
* :data:`REALIZABILITY` -- the scene conditions that ``realizable.failed`` can list;
* :data:`ROUTES` -- the routes ``solve --verify`` can cross-check with.

>>> SEED_NAMES["I5"], CONDITIONS["r"]
('r', 'r = 2 cos(angle AOB) is 0: the rays to A and B are perpendicular')
>>> condition_phrase("I5")
"r = 0 (the seed's I5): r = 2 cos(angle AOB) is 0: the rays to A and B are perpendicular"
"""
from __future__ import annotations

from p3p_classify.engine.classify import SEED_CONDITIONS

__all__ = ["CONDITIONS", "SEED_NAMES", "TERMS", "REALIZABILITY", "ROUTES", "condition_phrase", "term"]

#: The seed's names (I0 ... I8) of table conditions, as the classifier reports them in ``vanishing``.
SEED_NAMES: dict[str, str] = dict(SEED_CONDITIONS)

#: Table condition name -> what it is and what its vanishing means.
CONDITIONS: dict[str, str] = {
    "I0": "p^2 + q^2 + r^2 - pqr - 1, the seed's nondegeneracy polynomial; the table does not use it "
          "(it is not the coplanarity condition: that is G)",
    "G": "p^2 + q^2 + r^2 - pqr - 4; zero exactly when the three rays are coplanar "
         "(the camera centre lies in the plane of A, B, C)",
    "a0": "the leading coefficient of the quartic R = Res_y(p1, p2) (R has degree below 4 when it vanishes)",
    "a1": "the x^3 coefficient of the quartic R",
    "a2": "the x^2 coefficient of the quartic R",
    "a3": "the x coefficient of the quartic R",
    "a4": "the constant term of the quartic R (x = 0 is a root of R when it vanishes)",
    "a5": "the leading coefficient of TS2's cubic",
    "K": "-r^2 Q(p/r), the bracket of b0; where it vanishes, the line x = p/r carries solutions "
         "besides the main branch",
    "b0": "b K^2, the leading coefficient of the main branch's y-equation",
    "ab1": "a + b - 1; zero when |BC|^2 + |AC|^2 = |AB|^2 (a right angle at C)",
    "am1": "a - 1; zero when |BC| = |AB|",
    "bm1": "b - 1; zero when |AC| = |AB|",
    "I8": "(p^2 + q^2) b - p^2 (the seed's I8)",
    "I6": "r p^2 - 4 p q + r q^2 (the seed prints it garbled; docs/errata.md, i6_reading)",
    "D": "(r^2 - 4)(p^2 - p q r + q^2), a coefficient of the equations of TS3's stratum",
    "TS3a": "D a + (p r - 2 q)^2, the first equation of TS3's stratum M",
    "TS3b": "D b + (q r - 2 p)^2, the second equation of TS3's stratum M",
    "qm2": "q - 2; zero when angle AOC is 0 (the rays to A and C coincide)",
    "qp2": "q + 2; zero when angle AOC is pi (the rays to A and C are opposite)",
    "pmr": "p - r; zero when angles BOC and AOB are equal",
    "ppr": "p + r; zero when angles BOC and AOB add up to pi",
    "a": "a = |BC|^2/|AB|^2 is 0: B and C coincide (no scene)",
    "b": "b = |AC|^2/|AB|^2 is 0: A and C coincide (no scene)",
    "p": "p = 2 cos(angle BOC) is 0: the rays to B and C are perpendicular",
    "q": "q = 2 cos(angle AOC) is 0: the rays to A and C are perpendicular",
    "r": "r = 2 cos(angle AOB) is 0: the rays to A and B are perpendicular",
}

#: The words of the output.
TERMS: dict[str, str] = {
    "p, q, r": "twice the cosines of the angles BOC, AOC, AOB at the camera centre O "
               "(p = 2 cos(angle BOC), q = 2 cos(angle AOC), r = 2 cos(angle AOB))",
    "a, b": "a = |BC|^2/|AB|^2 and b = |AC|^2/|AB|^2, the squared sides of the triangle ABC over |AB|^2",
    "x, y": "the unknowns x = |OA|/|OC| and y = |OB|/|OC|; then |OC| = |AB|/sqrt(v) with v = x^2 + y^2 - r x y",
    "ES": "the system p1 = p2 = 0 in x and y that the parameters p, q, r, a, b define",
    "p1, p2": "p1 = (1-a) y^2 - a x^2 - p y + a r x y + 1 and p2 = (1-b) x^2 - b y^2 - q x + b r x y + 1",
    "R": "the quartic a0 x^4 + a1 x^3 + a2 x^2 + a3 x + a4 = Res_y(p1, p2): the x of every solution is a root of it",
    "Q": "(1-a-b) x^2 + q (a-1) x + 1 - a + b, the part of b p1 + (1-a) p2 free of y",
    "complex, real": "counts of the distinct solutions of ES over the complex numbers and over the reals",
    "physical": "a real solution with x > 0, y > 0 and v = x^2 + y^2 - r x y > 0: positive distances |OA|, |OB|, |OC|",
    "multiplicity": "how many coinciding solutions a solution stands for (2 on the danger cylinder)",
    "seed": "the OCR transcription of Gao, Hou, Tang, Cheng (TPAMI 2003) that the project started from; "
            "its names I0 ... I8 are kept where the output uses them",
    "triangular set": "a row TS1 ... TS19 of the table: an equation f(x) = 0 and an equation g(x, y) = 0 "
                      "that give the solutions on one stratum of the parameters",
    "component": "C1 ... C17, the group of solutions a triangular set gives (the seed's numbering, "
                 "kept where a seed set survives)",
    "stratum": "the parameter points where given conditions vanish and others do not",
    "vanishing": "the table's conditions that are zero at these parameters; they decide which triangular sets apply",
    "curve of solutions": "infinitely many solutions: p1 and p2 share a factor, printed as its equation; "
                          "it meets the physical region or has no physical point",
    "coplanar rays": "the three rays lie in one plane (G = 0): the camera centre is in the plane of A, B, C",
    "realizable": "whether some real scene (a camera and a triangle ABC) has these parameters",
    "Table 1": "the seed's bound on the number of complex solutions of each component, checked on every solve",
}

#: Scene conditions that ``realizable.failed`` can name.
REALIZABILITY: dict[str, str] = {
    "angles_in_open_interval": "every angle between two rays lies strictly between 0 and pi (|p|, |q|, |r| < 2)",
    "gram_determinant_nonnegative": "the three rays exist in space (Gram determinant of the unit rays >= 0, G <= 0)",
    "sides_positive": "the sides are positive (a > 0, b > 0)",
    "triangle_inequalities": "the sides sqrt(a), sqrt(b), 1 form a triangle",
}

#: ``solve --verify ROUTE``: the routes and what they are.
ROUTES: dict[str, str] = {
    "oracle": "the independent route (a shear, a resultant and factorisation over Q)",
    "msolve": "msolve, an independent exact real solver (F4 Groebner bases; the optional msolve extra)",
}


def condition_phrase(name: str) -> str:
    """One vanishing condition in words, with the table's name when the classifier used the seed's."""
    table_name = SEED_NAMES.get(name, name)
    alias = f" (the seed's {name})" if table_name != name else ""
    return f"{table_name} = 0{alias}: {CONDITIONS.get(table_name, 'a condition of the table')}"


def term(name: str) -> str:
    """The glossary phrase of an output word (:data:`TERMS`)."""
    return TERMS[name]
