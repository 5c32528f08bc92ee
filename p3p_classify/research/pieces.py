"""Every piece of the derivation's case split, decided exactly: empty, not realizable, or reached.

The case split (:func:`p3p_classify.derive.case_split.case_split_pieces`) cuts the parameter space
C^5 into finitely many pieces, each given by conditions of the table that vanish and conditions that
do not; every parameter point lies on exactly one piece, and the combination of applying triangular
sets is constant on each.  So the combinations a point can have are exactly the combinations of the
non-empty pieces, and a catalogue that decides every piece misses no intersection of strata.

Each piece gets one status, with its certificate:

* ``"reached"``: an exact rational parameter point on the piece (checked by evaluating every
  condition of the piece exactly) that a real scene has (``solve_point(...).realizable``: the scene
  conditions and a physical solution, decided exactly);
* ``"empty"``: no complex point.  The ideal of the zero conditions plus ``1 - t * (product of the
  nonzero conditions)`` has the reduced Groebner basis {1} over Q (sympy; Rabinowitsch's trick: the
  nonzero conditions are saturated away);
* ``"not realizable"``: a polynomial that no real scene can make vanish lies in that ideal
  (:data:`OBSTRUCTIONS`: a, b -- a side of the triangle would be 0 --, p^2 - 4, q^2 - 4, r^2 - 4 --
  an angle between two rays would be 0 or pi), or, with ES (p1, p2) added to the ideal, one of them
  times x or y, or x or y alone (:func:`solution_obstruction`: at every solution of every point either
  the point is no scene or the solution is not physical); ``witness`` is then a rational point of the
  piece when one is known (the piece has real points, only no scene), else None;
* ``"undecided"``: none of these; listed so that a reader sees it (none today).

Witnesses come from a pool of exact points (:func:`candidate_points`: the samplers of
:mod:`p3p_classify.research.strata`, the scene generator, a few targeted constructions); how a
witness was found does not matter, only that it is checked.  Nothing is decided by a float.
"""
from __future__ import annotations

import random

import sympy as sp
from flint import fmpq

from p3p_classify.table.decomposition import PARAMETERS

__all__ = ["OBSTRUCTIONS", "SOLUTION_FACTORS", "pieces", "locate", "decide_empty", "obstruction",
           "solution_obstruction", "solution_reason", "candidate_points", "decide_all", "EMPTY_REASON"]

#: polynomials in the parameters that vanish at no real scene, with what their vanishing means
OBSTRUCTIONS = (("a", "a = |BC|^2/|AB|^2 = 0: B = C, not a scene"),
                ("b", "b = |AC|^2/|AB|^2 = 0: A = C, not a scene"),
                ("p**2 - 4", "p^2 = 4: the rays to B and C make an angle 0 or pi, not a scene"),
                ("q**2 - 4", "q^2 = 4: the rays to A and C make an angle 0 or pi, not a scene"),
                ("r**2 - 4", "r^2 = 4: the rays to A and B make an angle 0 or pi, not a scene"))

#: unknowns that no physical solution has at 0 (a physical solution has x, y > 0)
SOLUTION_FACTORS = (("x", "x = 0, not physical"), ("y", "y = 0, not physical"))

EMPTY_REASON = ("no complex point: the zero conditions and 1 - t * (product of the nonzero conditions) have "
                "the Groebner basis {1} over Q")

DRAWS = 150              # draws per sampler for the witness pool


def pieces() -> list[tuple]:
    """(zero conditions, nonzero conditions, applying sets) of every piece the case split leaves."""
    from p3p_classify.derive.case_split import case_split_pieces
    return case_split_pieces()


def _on(values, piece) -> bool:
    zeros, nonzero = piece[0], piece[1]
    return all(values[c] == 0 for c in zeros) and all(values[c] != 0 for c in nonzero)


def locate(params, all_pieces) -> int:
    """The index of the one piece the exact point ``params`` lies on (InternalError if not exactly one)."""
    from p3p_classify.engine.classify import classify_point
    from p3p_classify.errors import InternalError
    values = classify_point(params).values
    hits = [i for i, pc in enumerate(all_pieces) if _on(values, pc)]
    if len(hits) != 1:
        raise InternalError(f"the point {params} lies on {len(hits)} pieces of the case split, not one")
    return hits[0]


def _ideal(piece):
    """The piece's zero conditions and 1 - t * prod(nonzero), as sympy expressions, with the generators."""
    from p3p_classify.derive.kernel import SYMS, condition, to_sympy
    t = sp.Symbol("t_sat")
    zeros, nonzero = piece[0], piece[1]
    gens = [to_sympy(condition(c)) for c in zeros]
    gens.append(1 - t * sp.Mul(*[to_sympy(condition(c)) for c in nonzero]))
    return gens, (t,) + tuple(SYMS[:5])


def _basis(piece):
    gens, syms = _ideal(piece)
    return sp.groebner(gens, *syms, order="grevlex")


def decide_empty(piece) -> bool:
    """The piece has no complex point (its saturated ideal is the unit ideal)."""
    return list(_basis(piece).exprs) == [1]


def obstruction(piece, basis=None) -> str | None:
    """The first polynomial of :data:`OBSTRUCTIONS` that vanishes on the whole piece (in its saturated
    ideal), as its text; None if there is none."""
    from p3p_classify.derive.kernel import SYMS
    basis = _basis(piece) if basis is None else basis
    names = dict(zip(PARAMETERS, SYMS[:5]))
    for text, _ in OBSTRUCTIONS:
        if basis.contains(sp.sympify(text, locals=names)):
            return text
    return None


def _names():
    from p3p_classify.derive.kernel import SYMS
    return dict(zip(("p", "q", "r", "a", "b", "x", "y"), SYMS))


def solution_obstruction(piece) -> str | None:
    """A product f * g (f one of :data:`OBSTRUCTIONS` or 1, g one of :data:`SOLUTION_FACTORS`) that lies in the
    ideal of the piece together with ES (p1, p2), saturated by the nonzero conditions: at every solution of
    every point of the piece f = 0 (not a scene) or g = 0 (not physical).  None if there is none."""
    from p3p_classify.derive.kernel import es, to_sympy
    gens, syms = _ideal(piece)
    names = _names()
    basis = sp.groebner(gens + [to_sympy(f) for f in es()], syms[0], names["x"], names["y"], *syms[1:],
                        order="grevlex")
    for g, _ in SOLUTION_FACTORS:
        for f in [None] + [t for t, _ in OBSTRUCTIONS]:
            text = g if f is None else f"({f})*{g}"
            if basis.contains(sp.expand(sp.sympify(text, locals=names))):
                return text
    return None


def solution_reason(text: str) -> str:
    """The sentence for a solution obstruction found by :func:`solution_obstruction`."""
    why = dict(OBSTRUCTIONS + SOLUTION_FACTORS)
    g = text.rsplit("*", 1)[-1]
    head = (f"{text} lies in the ideal of the piece and ES (p1, p2), saturated by its nonzero conditions, so at "
            f"every solution of every point of the piece")
    if text == g:
        return f"{head} {why[g]}: no physical solution, no scene"
    f = text.rsplit("*", 1)[0][1:-1]
    return f"{head} either {why[f]} or {why[g]}"


# ---- the witness pool ------------------------------------------------------------------------------------

def _small(rng, lo=-2, hi=2, den=7):
    return fmpq(rng.randint(lo * den, hi * den), rng.randint(1, den))


def _k0_a0_p0(rng):
    """K = a0 = 0 (on_k0_a0) with p = 0: there a1 vanishes too (a1 = p r^2 (p q - 2 r) e^2 G / c^2 on
    that surface), a2 need not."""
    from p3p_classify.research.strata import on_k0_a0
    return on_k0_a0(fmpq(0), _small(rng), _small(rng))


def _k0_a0_pq2r(rng):
    """K = a0 = 0 (on_k0_a0) with p q = 2 r: the other factor of a1 there."""
    from p3p_classify.research.strata import on_k0_a0
    p, q = _small(rng), _small(rng)
    return on_k0_a0(p, q, p * q / 2)


def _search_strata(rng):
    """The strata only the physical-maximum search draws (TS12's and a = 1 with p = +-r), small arguments."""
    from p3p_classify.research.strata import PARAMETRISATIONS
    name = rng.choice(["p=q=0,a0=0 (TS12)", "r=2,q=p,a0=0 (TS12)", "r=-2,q=-p,a0=0 (TS12)",
                       "a=1,p=r (K=0)", "a=1,p=-r (K=0)"])
    build = PARAMETRISATIONS[name]
    nargs = build.__code__.co_argcount
    return build(*[_small(rng, -3, 3) for _ in range(nargs)])


def _right_triangle_seen_in_its_plane(rng) -> tuple:
    """A parameter point of TS15 (R identically 0) that a real scene has: the camera in the plane of
    a triangle with a right angle at C, on its circumcircle.  Then AB is a diameter, seen at a right
    angle (r = 0), and the rays are coplanar: p = 2 cos(beta), q = 2 sin(beta), so p^2 + q^2 = 4
    (G = 0).  On TS5's stratum (p^2 + q^2) a = q^2, (p^2 + q^2) b = p^2, r = 0 (the sides
    |BC|^2 : |AC|^2 : |AB|^2 = q^2 : p^2 : 4 of the right triangle), and there TS4's quadratic is
    p^2 (q x - 1) G / (p^2 + q^2) = 0 identically: the solutions form a line (``errata
    ts5_x_equation``).  Rational cos/sin from a random rational slope s (stereographic).
    """
    s = fmpq(rng.randint(1, 40), rng.randint(1, 40))
    cos, sin = (1 - s * s) / (1 + s * s), 2 * s / (1 + s * s)
    p, q = 2 * cos, 2 * sin
    return (p, q, fmpq(0), q * q / 4, p * p / 4)


#: targeted constructions for pieces the samplers reach only off real scenes (name -> draw(rng))
TARGETED = {"right triangle seen in its plane": _right_triangle_seen_in_its_plane,
            "K = a0 = 0, p = 0": _k0_a0_p0,
            "K = a0 = 0, p q = 2 r": _k0_a0_pq2r,
            "the search's strata": _search_strata}


def _stratum_points(piece, rng, tries=20):
    """Rational points of a piece whose zero conditions the kernel's Stratum solves one variable at a time
    (nothing left over): the other parameters drawn small, the solved ones back-substituted exactly."""
    from p3p_classify.derive.kernel import Stratum, condition, to_sympy
    from p3p_classify.derive.kernel import SYMS
    st = Stratum([condition(c) for c in piece[0]], [condition(c) for c in piece[1]])
    if st.empty or st.left:
        return
    solved = [v for _, v in st.elims]
    syms = dict(zip(PARAMETERS, SYMS[:5]))
    for _ in range(tries):
        values = {syms[v]: sp.Rational(rng.randint(-14, 14), rng.randint(1, 7)) for v in PARAMETERS
                  if v not in solved}
        ok = True
        for z, v in reversed(st.elims):
            e = sp.expand(to_sympy(z).subs(values))
            c1 = e.coeff(syms[v], 1)
            if c1 == 0:
                ok = False
                break
            values[syms[v]] = -(e - c1 * syms[v]) / c1
        if ok:
            yield tuple(fmpq(int(sp.numer(values[syms[v]])), int(sp.denom(values[syms[v]]))) for v in PARAMETERS)


def candidate_points(all_pieces=None):
    """Exact parameter points, deterministic (fixed seeds): (source, params, rational scene or None)."""
    from p3p_classify.geometry.generator import KINDS, generate
    from p3p_classify.research.strata import SAMPLERS
    for kind in KINDS:
        sc = generate(kind, random.Random(0))
        yield kind, _params_of(sc), {"world": sc["world"][:3], "bearings": sc["bearings"][:3]}
    rng = random.Random(20261224)
    for name, draw in list(SAMPLERS.items()) + list(TARGETED.items()):
        for _ in range(DRAWS):
            params = draw(rng)
            if params is not None:
                yield name, tuple(fmpq(v) for v in params), None
    for i, piece in enumerate(all_pieces or ()):
        for params in _stratum_points(piece, rng):
            yield f"piece {i} solved", params, None


def _params_of(sc) -> tuple:
    return tuple(fmpq(*map(int, (sc["truth"]["params"][k].split("/") + ["1"])[:2])) for k in PARAMETERS)


def decide_all(known=None) -> list[dict]:
    """One record per piece: its conditions, applying sets, status and certificate (see the module text).

    ``known``: earlier piece records (``zero``, ``nonzero``, ``status``, ``reason``); a piece that no pool
    point reaches takes its earlier status and reason if it had one other than reached, instead of
    recomputing the Groebner bases (the catalogue test does so, and recomputes a sample itself)."""
    from p3p_classify.engine.solve import solve_point
    all_pieces = pieces()
    best: dict = {}          # piece -> (realizable, has scene, source, params, scene)
    for source, params, scene in candidate_points(all_pieces):
        i = locate(params, all_pieces)
        real = solve_point(params).realizable["realizable"]
        rank = (real, scene is not None)
        if i not in best or rank > best[i][0]:
            best[i] = (rank, source, params, scene)
    out = []
    for i, piece in enumerate(all_pieces):
        rec = {"zero": list(piece[0]), "nonzero": list(piece[1]), "sets": list(piece[2])}
        found = best.get(i)
        point = None if found is None else dict(zip(PARAMETERS, (str(v) for v in found[2])))
        if found is not None and found[0][0]:
            rec.update(status="reached", reason=None, witness=point, source=found[1], rational_scene=found[3])
            out.append(rec)
            continue
        old = next((k for k in known or () if (tuple(k["zero"]), tuple(k["nonzero"])) == piece[:2]
                    and k["status"] != "reached"), None)
        if old is not None:
            rec.update(status=old["status"], reason=old["reason"], witness=None if old["status"] == "empty" else point,
                       source=None if found is None else found[1], rational_scene=None)
            out.append(rec)
            continue
        basis = _basis(piece)
        if list(basis.exprs) == [1]:
            rec.update(status="empty", reason=EMPTY_REASON, witness=None, source=None, rational_scene=None)
        else:
            text = obstruction(piece, basis)
            if text is not None:
                why = dict(OBSTRUCTIONS)[text]
                rec.update(status="not realizable", reason=f"{text} lies in the piece's ideal (saturated by its "
                                                           f"nonzero conditions), so {why}",
                           witness=point, source=None if found is None else found[1], rational_scene=None)
            elif (text := solution_obstruction(piece)) is not None:
                rec.update(status="not realizable", reason=solution_reason(text), witness=point,
                           source=None if found is None else found[1], rational_scene=None)
            else:
                rec.update(status="undecided", reason="no realizable point found and no obstruction proven",
                           witness=point, source=None if found is None else found[1], rational_scene=None)
        out.append(rec)
    return out
