"""The written-out top coefficients of Res_y(p1, p2) (multiplicity._high_degree) against resultant_y."""
import random

from flint import fmpq

from p3p_classify.engine import multiplicity as M


def _conic(rng, zeros):
    return tuple(fmpq(0) if k in zeros else fmpq(rng.randint(-4, 4), rng.randint(1, 3)) for k in range(6))


def test_high_degree_matches_resultant():
    rng = random.Random(7)
    seen = set()
    for _ in range(3000):
        K1 = _conic(rng, rng.sample(range(6), rng.randint(0, 3)))
        if K1[2] == 0:
            continue
        K2 = _conic(rng, rng.sample(range(6), rng.randint(0, 5)))
        deg = M.resultant_y(M._rows(K1), M._rows(K2)).degree()
        got = M._high_degree(K1, K2)
        assert got == (deg if deg >= 3 else None), (K1, K2)
        seen.add(got)
    assert seen == {3, 4, None}
