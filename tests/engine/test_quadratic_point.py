"""QuadraticPoint (y a real root of an irreducible quadratic at rational x, isolated only when asked for) must
answer as the point whose y is isolated at once."""
import random

from flint import fmpq_poly, fmpz_poly

from p3p_classify.engine import solve as _solve
from p3p_classify.engine.points import Point, QuadraticPoint
from p3p_classify.exact.algebraic import primitive, roots_of_irreducible
from p3p_classify.exact.memo import clear_point_memos
from p3p_classify.io.report import result_to_dict
from p3p_classify.research.strata import SAMPLERS


def _quadratics(rng, n):
    out = []
    while len(out) < n:
        e = [rng.randint(-10 ** rng.randint(1, 25), 10 ** rng.randint(1, 25)) for _ in range(3)]
        f = fmpz_poly(e)
        if f.degree() != 2 or e[1] * e[1] - 4 * e[2] * e[0] <= 0:
            continue
        factors = f.factor()[1]
        if len(factors) == 1 and factors[0][1] == 1 and factors[0][0].degree() == 2:
            out.append(primitive(f))
    return out


def test_balls_digits_and_identity_match_the_isolated_root():
    rng = random.Random(3)
    x = roots_of_irreducible(fmpz_poly([-3, 7]))[0]          # x = 3/7
    phi = fmpq_poly([-3, 7])
    for psi in _quadratics(rng, 60):
        roots = roots_of_irreducible(psi)
        quadratic = tuple(fmpq_poly([c]) for c in reversed(fmpq_poly(psi).coeffs()))
        pts = [QuadraticPoint(x, phi, quadratic, psi, upper) for upper in (False, True)]
        for pt, root in zip(pts, roots):
            assert pt.is_real
            for prec in (64, 200, 1000):
                b = pt.y_ball(prec)
                assert b.overlaps(root.ball(prec)) and b.imag == 0
                assert b.real.rel_accuracy_bits() > prec - 16
            for n in (3, 30, 80):
                assert pt.digits(n) == (x.digits(n), root.digits(n))
        assert not pts[0].same_as(pts[1]) and not pts[1].same_as(pts[0])
        twin = QuadraticPoint(x, phi, quadratic, psi, True)
        assert twin.same_as(pts[1]) and pts[1].same_as(Point(x, phi, quadratic=quadratic, y=roots[1]))
        assert twin.y.equals(roots[1]) and pts[0].y.equals(roots[0])       # made on demand: the same root
        fresh = roots_of_irreducible(psi)[1]                                  # (never refined)
        assert twin.y.isolating_interval() == fresh.isolating_interval()


def test_engine_answers_as_with_the_root_isolated_at_once(monkeypatch):
    rng = random.Random(8)
    params = [SAMPLERS[name](rng) for name in ("K=0,a0=0", "K=0", "small integers") for _ in range(15)]

    def run():
        out = []
        for p in params:
            clear_point_memos()
            out.append(result_to_dict(_solve.solve_point(p), 30, exact=True))
        return out
    lazy = run()
    made = []

    def eager(x, phi, quadratic, psi, upper, sets=()):
        low, high = roots_of_irreducible(psi)
        made.append(psi)
        return Point(x, phi, quadratic=quadratic, y=high if upper else low, sets=sets)
    monkeypatch.setattr(_solve, "QuadraticPoint", eager)
    assert run() == lazy
    assert made                 # the strata do have such points
