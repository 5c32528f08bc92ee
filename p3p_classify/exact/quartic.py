"""The certified quartic: exact real-root count, Ferrari seeds, interval Newton, :class:`CertifiedRoot`.

Floats only propose: Ferrari's formulas (repaired by Aberth's iteration when needed) give
approximate roots, which are refined by Newton's method in ball arithmetic and then
*certified* by the interval Newton test (:func:`~p3p_classify.exact.isolation.newton_certify`).
The number of real roots is decided exactly: sign(disc) = (-1)^(number of conjugate pairs)
for a squarefree real quartic, and for disc > 0 the classical P, D test (Rees 1922) tells four
real roots from none.  Whenever anything cannot be certified, :func:`certified_real_roots`
returns None and the caller uses the exact route (factorisation over Q + isolation).

>>> roots = certified_real_roots((1, 0, -5, 0, 4))          # x^4 - 5 x^2 + 4 = (x^2 - 1)(x^2 - 4)
>>> [CertifiedRoot((1, 0, -5, 0, 4), e, i, 144).rational for e, i in roots]
[-2, -1, 1, 2]
>>> r = CertifiedRoot((1, 0, -2, 0, -1), *certified_real_roots((1, 0, -2, 0, -1))[1], 144)
>>> r.rational is None, r.digits(20)                        # sqrt(1 + sqrt(2))
(True, '1.5537739740300373073')
"""
from __future__ import annotations

from math import isfinite

from flint import acb, arb, ctx, fmpq, fmpz, fmpz_poly

from p3p_classify.errors import InternalError, PrecisionError
from p3p_classify.exact.algebraic import AlgebraicNumber, arb_interval, factor_over_q
from p3p_classify.exact.isolation import BallPolynomial, newton_certify, refine_real_root
from p3p_classify.exact.memo import last_point_memo, point_memo
from p3p_classify.exact.precision import BASE_PREC, check_precision, next_precision, precision

__all__ = ["quartic_discriminant", "real_root_count", "ferrari_roots", "certify_simple_real_root",
           "certified_real_roots", "has_rational_root_mod_small_primes", "real_roots_of", "CertifiedRoot", "BallPolynomial"]


def quartic_discriminant(a: int, b: int, c: int, d: int, e: int) -> int:
    """Discriminant of a x^4 + b x^3 + c x^2 + d x + e (exact integers), as (4 I^3 - J^2) / 27.

    Computed with flint integers when the coefficients are large (fast multiplication: the
    coefficients of huge inputs have 10^5 bits), with Python ints otherwise (cheaper for small
    ones); returned as a Python int.
    """
    return int(_twenty_seven_disc(*_integers((a, b, c, d, e)))[0] // 27)


def _twenty_seven_disc(a, b, c, d, e) -> tuple:
    """(27 disc = 4 I^3 - J^2, a e, b d, c^2, b^2) for integers a..e of one representation
    (the products come along for :func:`real_root_count`)."""
    ae, bd, cc, bb = a * e, b * d, c * c, b * b
    i = 12 * ae - 3 * bd + cc
    j = c * (72 * ae + 9 * bd - 2 * cc) - 27 * (a * d * d + e * bb)
    return 4 * i * i * i - j * j, ae, bd, cc, bb


_SMALL = 1 << 2048      # below this size Python's integer products beat the conversion to fmpz


def _integers(values: tuple) -> tuple:
    """The exact integers ``values`` in a fast representation for products: as given when all are
    small (the engine passes Python ints), flint integers otherwise (only the speed differs)."""
    if -_SMALL < min(values) and max(values) < _SMALL:
        return values
    return tuple(map(fmpz, values))


def real_root_count(a: int, b: int, c: int, d: int, e: int):
    """Exact number of real roots of a squarefree quartic (a != 0); None if not squarefree or undecided.

    sign(disc) = (-1)^(number of conjugate pairs); for disc > 0, P = 8 a c - 3 b^2 and
    D = 64 a^3 e - 16 a^2 c^2 + 16 a b^2 c - 16 a^2 b d - 3 b^4 tell four real roots from none.
    """
    a, b, c, d, e = _integers((a, b, c, d, e))
    disc, ae, bd, cc, bb = _twenty_seven_disc(a, b, c, d, e)
    if disc == 0:
        return None
    if disc < 0:
        return 2
    P = 8 * a * c - 3 * bb
    D = 16 * a * (a * (4 * ae - cc - bd) + bb * c) - 3 * bb * bb
    if P > 0 or D > 0:
        return 0
    if P < 0 and D < 0:
        return 4
    return None


def ferrari_roots(b: float, c: float, d: float, e: float) -> list[complex]:
    """Approximate roots of the monic quartic x^4 + b x^3 + c x^2 + d x + e (floats; uncertified).

    Ferrari's method in complex floats: t = x + b/4 gives the depressed quartic
    t^4 + P t^2 + Q t + R, which splits into two quadratics through a root m != 0 of the
    resolvent cubic m^3 + P m^2 + (P^2/4 - R) m - Q^2/8 (Cardano); m = 0 only for the
    biquadratic t^4 + P t^2 + R.
    """
    s = b / 4
    s2 = s * s
    P = c - 6 * s2
    Q = d - 2 * c * s + 8 * s2 * s
    R = e - d * s + c * s2 - 3 * s2 * s2
    B = P * P / 4 - R
    p3 = B - P * P / 3
    q3 = 2 * P * P * P / 27 - P * B / 3 - Q * Q / 8
    w = complex(q3 * q3 / 4 + p3 * p3 * p3 / 27) ** 0.5
    h = -q3 / 2
    u = h + w if h * w.real >= 0 else h - w          # the larger of h +- w: no cancellation
    if u == 0:
        m = -P / 3
    else:
        S = u ** (1 / 3)
        m = S - p3 / (3 * S) - P / 3
        if abs(m) < 1e-8 * (abs(P) + abs(B) ** 0.5 + 1e-300):      # m ~ 0: take another cube root
            m = S * _CUBE_ROOTS[1] - p3 / (3 * S * _CUBE_ROOTS[1]) - P / 3
    if abs(m) < 1e-300:      # biquadratic: t^4 + P t^2 + R
        r = complex(P * P - 4 * R) ** 0.5
        t1, t2 = ((-P + r) / 2) ** 0.5, ((-P - r) / 2) ** 0.5
        out = (t1, -t1, t2, -t2)
    else:
        sq = (2 * m) ** 0.5
        half = P / 2 + m
        corr = Q / (2 * sq)
        d1 = (sq * sq - 4 * (half - corr)) ** 0.5   # t^2 + sq t + (P/2 + m - Q/(2 sq))
        d2 = (sq * sq - 4 * (half + corr)) ** 0.5   # t^2 - sq t + (P/2 + m + Q/(2 sq))
        out = ((-sq + d1) / 2, (-sq - d1) / 2, (sq + d2) / 2, (sq - d2) / 2)
    return [t - s for t in out]


_CUBE_ROOTS = (1, complex(-0.5, 3 ** 0.5 / 2), complex(-0.5, -(3 ** 0.5) / 2))


def _polish(fl: tuple, z, steps: int = 2):
    """Newton steps on the float quartic ``fl``; a float stays a float, a complex a complex."""
    a, b, c, d, e = fl
    for _ in range(steps):
        g = ((4 * a * z + 3 * b) * z + 2 * c) * z + d
        if g == 0:
            break
        z = z - ((((a * z + b) * z + c) * z + d) * z + e) / g
    return z


def _aberth(fl: tuple, zs: list, iterations: int = 60) -> list:
    """Aberth-Ehrlich iteration on all roots at once (floats; repairs poor or colliding seeds)."""
    a, b, c, d, e = fl
    # break the conjugate symmetry of the seeds (it would keep a pair off the real axis) and
    # separate coincident ones
    zs = [complex(z) * (1 + 1e-3 * (k + 1) * (1 + 2j)) + 1e-3 * (k + 1) * 1j for k, z in enumerate(zs)]
    for _ in range(iterations):
        moved = 0.0
        new = []
        for k, z in enumerate(zs):
            f = (((a * z + b) * z + c) * z + d) * z + e
            g = ((4 * a * z + 3 * b) * z + 2 * c) * z + d
            if f == 0:
                new.append(z)
                continue
            s = sum(1 / (z - w) for j, w in enumerate(zs) if j != k and z != w)
            if g == 0:
                step = 1e-3 * (1 + abs(z))
            else:
                ratio = f / g
                step = ratio / (1 - ratio * s)
            new.append(z - step)
            moved = max(moved, abs(step) / (1 + abs(z)))
        zs = new
        if moved < 1e-15:
            break
    return zs


def certify_simple_real_root(coeffs: tuple, seed, prec: int):
    """(enclosure, isolating interval) of a simple real root of sum coeffs[i] x^(n-i) near ``seed``, or None."""
    with precision(prec):
        return newton_certify(BallPolynomial(coeffs, prec), seed)


def certified_real_roots(coeffs: tuple, prec: int = 160, with_poly: bool = False):
    """The real roots of the squarefree integer quartic sum coeffs[i] x^(4-i), certified, ascending.

    Returns a list of (enclosure, isolating interval) pairs -- each interval holds exactly
    one root, the enclosures are pairwise disjoint and their number is the exact number of
    real roots -- or None when the fast certification does not succeed (a multiple root,
    clustered roots, overflow, ...): the caller then uses the exact route.  With
    ``with_poly`` the ball polynomial (a :class:`~p3p_classify.exact.isolation.BallPolynomial`)
    comes along: ``(roots, F)``.
    """
    old = ctx.prec                      # (set and restored directly: this runs once per solved point)
    ctx.prec = prec
    try:
        F = BallPolynomial(coeffs, prec)
        roots = real_roots_of(coeffs, F)
    finally:
        ctx.prec = old
    return (roots, F) if with_poly else roots


def real_roots_of(coeffs: tuple, F: BallPolynomial):
    """:func:`certified_real_roots` with the ball polynomial ``F`` given (run at ctx.prec = F.prec)."""
    a, b, c, d, e = coeffs
    if a == 0:
        return None
    want = real_root_count(a, b, c, d, e)
    if want is None:
        return None
    if want == 0:
        return []
    try:
        fl = (1.0, b / a, c / a, d / a, e / a)
        approx = ferrari_roots(*fl[1:])
    except (OverflowError, ZeroDivisionError, ValueError):
        return None
    out = _certify_seeds(F, fl, approx, want)
    if out is None:          # poor seeds (widely spread or clustered roots): repair them once
        try:
            approx = _aberth(fl, [_polish(fl, z) for z in approx])
        except (OverflowError, ZeroDivisionError, ValueError):
            return None
        out = _certify_seeds(F, fl, approx, want)
    return out


def _certify_seeds(F: BallPolynomial, fl, approx, want):
    """Certified (enclosure, interval) pairs from the ``want`` most nearly real seeds, ascending, or None."""
    if want < len(approx):      # the want smallest |imag| / (1 + |real|), ties in the seeds' order
        realness = [abs(z.imag) / (1 + abs(z.real)) for z in approx]
        approx = [approx[k] for k in sorted(range(len(approx)), key=realness.__getitem__)[:want]]
    try:
        seeds = sorted([_polish(fl, z.real, 1) for z in approx])      # (float or complex z)
    except (OverflowError, ZeroDivisionError):
        return None
    if not all(map(isfinite, seeds)):
        return None
    out = []
    for s in seeds:
        got = newton_certify(F, s)
        if got is None:
            return None
        if out and not out[-1][0] < got[0]:      # two seeds on the same root, or out of order
            return None
        out.append(got)
    return out


def _integer_in(t: arb):
    """The integer in the ball ``t`` if it holds exactly one, False if it holds none, else None."""
    if not t.contains_integer():
        return False
    return t.unique_fmpz()


#: primes for :func:`has_rational_root_mod_small_primes` (2, 3, 5 hardly ever show that a quartic of the
#: table has no root modulo them; measured on generic instances)
_WITNESS_PRIMES = (7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47)
_POWERS_MOD = {p: tuple((t, t * t % p, t * t * t % p, t ** 4 % p) for t in range(1, p)) for p in _WITNESS_PRIMES}
_LAST_MODULAR: list = last_point_memo((None, True))      # [(coeffs, answer)]: the last polynomial's (its real roots share it)


def has_rational_root_mod_small_primes(coeffs: tuple) -> bool:
    """False when the integer quartic ``coeffs`` (highest degree first) provably has no rational root, else
    True (it may have one: undecided).

    A rational root u/v in lowest terms has v | lead (Gauss), so for a prime p not dividing the lead,
    v is invertible mod p and u/v mod p is a root of ``coeffs`` mod p.  A prime p with p not dividing the
    lead and no root mod p therefore proves that there is no rational root (exact integer arithmetic
    only).  Tried on :data:`_WITNESS_PRIMES`; the answer for the last polynomial is remembered (the
    real roots of one quartic share the tuple).

    >>> has_rational_root_mod_small_primes((1, 0, -2, 0, -1)), has_rational_root_mod_small_primes((2, -1, 0, 0, -1))
    (False, True)
    """
    last = _LAST_MODULAR[0]
    if last[0] is coeffs:
        return last[1]
    answer = True
    for p in _WITNESS_PRIMES:
        a, b, c, d, e = [k % p for k in coeffs]
        if not a:
            continue
        if not e:
            continue                # t = 0 is a root mod p
        if 0 not in [(a * t4 + b * t3 + c * t2 + d * t + e) % p for t, t2, t3, t4 in _POWERS_MOD[p]]:
            answer = False
            break
    _LAST_MODULAR[0] = (coeffs, answer)
    return answer


@point_memo(maxsize=1024)
def _factors_of(coeffs: tuple) -> tuple:
    """Irreducible factors over Q of the integer polynomial ``coeffs`` (highest degree first)."""
    return tuple(f for f, _ in factor_over_q(fmpz_poly(list(reversed(coeffs)))))


class CertifiedRoot(AlgebraicNumber):
    """A simple real root of the squarefree integer polynomial ``coeffs`` (highest degree first).

    Certified by interval Newton (:func:`certified_real_roots`): ``interval`` holds this root
    and no other root of ``coeffs``, ``enclosure`` (inside it) has about ``prec`` bits of
    relative accuracy.  Refinement is Newton's iteration with doubling precision
    (:func:`~p3p_classify.exact.isolation.refine_real_root`).  The minimal polynomial
    (factorisation over Q) is computed only when asked for.  Rationality is decided exactly
    without a precision bound: a rational root u/v in lowest terms has v | lead, so lead * x
    is an integer n -- refuted or proposed by the current ball, then F(n / lead) = 0 tested
    exactly; if the ball is too wide for that, the rational roots of ``coeffs`` (its linear
    factors over Q) are compared exactly with the isolating interval.
    """

    __slots__ = ("_coeffs", "_rational_known", "_lead")

    def __init__(self, coeffs: tuple, enclosure: arb, interval: arb, prec: int, lead: arb | None = None):
        self._coeffs = coeffs
        self._isolating = interval
        self._ball = acb(enclosure)
        self._prec = prec
        self.is_real = True
        self._poly = None
        self._rational = None
        self._rational_known = False
        self._lead = lead           # coeffs[0] as a ball (exact), to save a conversion

    @property
    def coeffs(self) -> tuple:
        """The squarefree integer polynomial this is a root of (highest degree first)."""
        return self._coeffs

    @property
    def poly(self) -> fmpz_poly:
        """The minimal polynomial (the factor of ``coeffs`` over Q that vanishes here)."""
        if self._poly is None:
            factors = _factors_of(self._coeffs)
            if len(factors) == 1:
                self._poly = factors[0]
            else:
                self._poly = self._linear_factor(factors) or self._vanishing_factor(factors)
            if self._poly.degree() == 1 and not self._rational_known:
                self._rational = fmpq(-self._poly[0], self._poly[1])
                self._rational_known = True
        return self._poly

    def _linear_factor(self, factors):
        """The linear factor whose root lies in the isolating interval (so is this root), or None."""
        lo, hi = arb_interval(self._isolating)
        for f in factors:
            if f.degree() == 1 and lo <= fmpq(-f[0], f[1]) <= hi:
                return f
        return None

    def _vanishing_factor(self, factors):
        """The non-linear factor vanishing here: distinct factors share no root, so balls separate them."""
        candidates = [f for f in factors if f.degree() > 1]
        prec = self._prec
        while True:
            x = self.ball(prec)
            with precision(prec):
                hits = [f for f in candidates if f(x).contains(0)]
            if len(hits) == 1:
                return hits[0]
            if not hits:
                raise InternalError(f"a certified root of {self._coeffs} is a root of none of its factors")
            prec = next_precision(prec, "identifying the minimal polynomial of a root")

    @property
    def rational(self):
        """The value as an fmpq if it is rational, else None (decided exactly)."""
        if not self._rational_known:
            self._rational = self._find_rational()
            self._rational_known = True
        return self._rational

    def _find_rational(self):
        coeffs, lead = self._coeffs, self._coeffs[0]
        la = self._lead if self._lead is not None else arb(lead)         # exact
        old = ctx.prec                 # (a plain save and restore: a context manager costs more than the test)
        ctx.prec = self._prec + 16
        try:
            n = _integer_in(self._ball.real * la)
            if n is not None:
                return None if n is False else self._root_at(n, la)
        finally:
            ctx.prec = old
        # the ball is too wide: a prime may prove that there is no rational root at all; else one
        # refinement to the bits it needs
        if not has_rational_root_mod_small_primes(coeffs):
            return None
        m, e = self._ball.real.mid().man_exp()
        need = max(abs(lead).bit_length() + max(0, int(m.bit_length()) + int(e)) + 32, self._prec)
        try:
            x = self.real_ball(need)
        except PrecisionError:         # beyond a service's precision cap: the exact route needs none
            x = None
        if x is not None:
            old = ctx.prec
            ctx.prec = need + 16
            try:
                n = _integer_in(x * la)
                if n is not None:
                    return None if n is False else self._root_at(n, la)
            finally:
                ctx.prec = old
        f = self._linear_factor(_factors_of(coeffs))     # still undecided: the rational roots of F, exactly
        return None if f is None else fmpq(-f[0], f[1])

    def _root_at(self, n: fmpz, la: arb):
        """n / lead if it is a root of F lying in this root's isolating interval (so is this root), else
        None (run at a working precision of at least the root's precision + 16 bits)."""
        coeffs, lead = self._coeffs, self._coeffs[0]
        m = int(n)
        # lead^k * F(n / lead), exactly (homogeneous Horner).  With lead and n small every product has
        # a small factor, so Python ints are cheapest; otherwise flint integers (fast big products)
        if -_SMALL < lead < _SMALL and -_SMALL < m < _SMALL:
            total, lead_power = 0, 1
        else:
            coeffs, lead, m = tuple(map(fmpz, coeffs)), fmpz(lead), n
            total, lead_power = fmpz(0), fmpz(1)
        for c in coeffs:
            total = total * m + c * lead_power
            lead_power *= lead
        if total != 0:
            return None                        # the only candidate is not a root: x is irrational
        cand = fmpq(n, la.unique_fmpz())       # a root of F; it is x iff it lies in x's isolating interval
        around = arb(n) / la                   # a ball around cand decides the usual case ...
        if not around.overlaps(self._isolating):
            return None
        if self._isolating.contains(around):
            return cand
        lo, hi = arb_interval(self._isolating)  # ... the exact endpoints the rest
        return cand if lo <= cand <= hi else None

    def ball(self, prec: int = BASE_PREC) -> acb:
        """An enclosure with about ``prec`` bits of accuracy (refined by certified Newton steps)."""
        if self._rational_known and self._rational is not None:
            with precision(prec):
                return acb(self._rational)
        if prec > self._prec:
            check_precision(prec, "refining a certified root")
            got = refine_real_root(self._coeffs, self._ball.real, self._isolating, prec + 16)
            if got is None:            # cannot happen for a simple root: try the plain certification
                cert = certify_simple_real_root(self._coeffs, self._ball.real.mid(), prec + 16)
                got = cert[0] if cert is not None and self._isolating.contains(cert[1]) else None
            if got is None:            # ... and then the exact isolation
                return AlgebraicNumber(self.poly, self._ball, self._prec).ball(prec)
            self._ball, self._prec = acb(got), prec
        return self._ball

    def isolating_interval(self, prec: int = BASE_PREC) -> tuple[fmpq, fmpq]:
        """Rational (lo, hi) containing this real root and no other root of ``coeffs``."""
        if self.rational is not None:
            return self.rational, self.rational
        return arb_interval(self.real_ball(max(prec, self._prec)))
