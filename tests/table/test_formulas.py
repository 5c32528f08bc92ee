"""table.formulas: the scalar P3P formulas, checked against the table's own polynomials."""
import random

from flint import fmpq

from p3p_classify.exact import linalg as la
from p3p_classify.research.strata import small_rational
from p3p_classify.table.formulas import (camera_coplanarity, camera_es, cosine_parameters, side_parameters, sides_through,
                                         v_in_y, v_value)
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


def test_camera_es_is_es_rescaled():
    # world points at rational distances from O = 0 (Pythagorean triples), so p, q, r are rational: camera_es
    # (built on camera_es_in_eta) at (xi, eta) must be |OC|^2 times ES and v at x = xi |OA|/|OC|,
    # y = eta |OB|/|OC|, and camera_coplanarity dA dB dC G
    rng = random.Random(4)
    A, B, C = (3, 4, 0), (0, 5, 12), (fmpq(2), fmpq(3), fmpq(6))          # |A| = 5, |B| = 13, |C| = 7
    nA, nB, nC = fmpq(5), fmpq(13), fmpq(7)
    for scale in (1, -2, fmpq(1, 3)):
        A_ = tuple(scale * fmpq(c) for c in A)
        dA, dB, dC = la.norm2(A_), la.norm2(B), la.norm2(C)
        gAB, gBC, gAC = la.dot(A_, B), la.dot(B, C), la.dot(A_, C)
        p, q, r = cosine_parameters(*(tuple(c / n for c in P) for P, n in ((A_, abs(scale) * nA), (B, nB), (C, nC))))
        a, b = side_parameters(A_, B, C)
        P1, P2 = es_polynomials((p, q, r, a, b))
        G = p * p + q * q + r * r - p * q * r - 4
        assert camera_coplanarity(dA, dB, dC, gAB, gBC, gAC) == dA * dB * dC * G
        for _ in range(20):
            xi, eta = small_rational(rng, -4, 4, 7), small_rational(rng, -4, 4, 7)
            x, y = xi * abs(scale) * nA / nC, eta * nB / nC
            got = camera_es(a, b, dA, dB, dC, gAB, gBC, gAC, xi, eta)
            assert got == (dC * P1(x, y), dC * P2(x, y), dC * v_value(x, y, r))
