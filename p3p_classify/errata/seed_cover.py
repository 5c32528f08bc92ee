"""The seed's own sets read as a classifier (the "seed cover"), for the errata on T_i and coverage.

:func:`seed_cover` says which seed sets Zero(TS_i/T_i) apply at a parameter point, with the T_i as
printed or with their identically vanishing factors dropped; the added-set errata use it to show
that no seed set gives the solutions of TS12..TS19.

>>> seed_cover(("1/2", "1/3", "1/5", "2", "3"))
['TS1']
"""
from __future__ import annotations

from functools import lru_cache, wraps

import sympy as sp

from p3p_classify.errata.algebra import T, a, b, p, q, r, rational, seed_factor, solve_linear
from p3p_classify.errata.seed import SEED, SEED_T, S
from p3p_classify.table.decomposition import POLYNOMIALS

__all__ = ["seed_strata", "identically_vanishing_factors", "seed_cover"]


def _per_text(fn):
    """Cache ``fn()`` (seconds of sympy) per text of THE TABLE and of the transcription, which tests change."""
    cached = lru_cache(maxsize=2)(lambda key: fn())

    @wraps(fn)
    def current():
        return cached((tuple(POLYNOMIALS.items()), tuple(SEED.items())))
    return current


@_per_text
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


@_per_text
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
    vals = dict(zip((p, q, r, a, b), (rational(v) for v in params)))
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

