"""Polynomials in (x, y) as coefficient lists over Q[x]."""
from __future__ import annotations

import pytest
from flint import acb, fmpq_mpoly_ctx, fmpq_poly

from p3p_classify.exact.bivariate import evaluate_in_y, in_y, inverse_mod


def test_in_y_evaluate_and_inverse():
    R = fmpq_mpoly_ctx.get(("x", "y"), "lex")
    x, y = R.gens()
    E = in_y(x * y ** 2 + 3 * x - 1)
    assert E == [fmpq_poly([-1, 3]), fmpq_poly([0]), fmpq_poly([0, 1])]
    assert evaluate_in_y(E, acb(2), acb(3)) == acb(23)
    phi = fmpq_poly([-2, 0, 1])                      # Q(sqrt 2)
    inv = inverse_mod(fmpq_poly([1, 1]), phi)       # 1 / (1 + sqrt 2) = sqrt 2 - 1
    assert inv == fmpq_poly([-1, 1])
    with pytest.raises(ZeroDivisionError):
        inverse_mod(fmpq_poly([0, 1, 1]) * 0 + phi, phi)
