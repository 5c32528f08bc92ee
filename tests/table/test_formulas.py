"""table.formulas: the scalar P3P formulas, checked against the table's own polynomials."""
import random

from flint import fmpq

from p3p_classify.exact import linalg as la
from p3p_classify.research.strata import small_rational
from p3p_classify.table.formulas import cosine_parameters, side_parameters, sides_through, v_in_y, v_value
from p3p_classify.table.polynomials import es_polynomials


def test_sides_through_puts_the_point_on_es():
    rng = random.Random(1)
    for _ in range(200):
        x, y, p, q, r = (small_rational(rng, -5, 5, 7) for _ in range(5))
        if v_value(x, y, r) == 0:
            continue
        P1, P2 = es_polynomials((p, q, r, *sides_through(x, y, p, q, r)))
        assert P1(x, y) == 0 and P2(x, y) == 0


def test_v_is_the_law_of_cosines_and_in_y_form_agrees():
    # X^2 + Y^2 - X Y r = c'^2 with x = X/Z, y = Y/Z, v = c'^2 / Z^2
    x, y, r = fmpq(2, 3), fmpq(5, 7), fmpq(-1, 4)
    E = v_in_y(r)
    assert sum(c(x) * y ** j for j, c in enumerate(E)) == v_value(x, y, r) == x * x + y * y - r * x * y


def test_parameters_of_a_scene():
    # rational unit bearings and depths: p, q, r from the bearings, a, b from the world points solve ES
    uA, uB, uC = (fmpq(3, 5), fmpq(4, 5), fmpq(0)), (fmpq(0), fmpq(1), fmpq(0)), (fmpq(0), fmpq(0), fmpq(1))
    X, Y, Z = fmpq(2), fmpq(3), fmpq(5)
    A, B, C = la.scale(X, uA), la.scale(Y, uB), la.scale(Z, uC)
    p, q, r = cosine_parameters(uA, uB, uC)
    a, b = side_parameters(A, B, C)
    assert (p, q, r) == (0, 0, fmpq(8, 5))
    P1, P2 = es_polynomials((p, q, r, a, b))
    assert P1(X / Z, Y / Z) == 0 and P2(X / Z, Y / Z) == 0
