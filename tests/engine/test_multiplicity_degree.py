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


def test_resultant_degree_from_the_classifier_matches_resultant():
    """deg Res_y(p1, p2) read off the classifier's values of R's coefficients, on the strata's sample points
    (many with a lower degree), against the resultant of the specialised conics."""
    from p3p_classify.engine.classify import classify_point
    from p3p_classify.engine.specialise import conic_at
    from p3p_classify.research.strata import SAMPLERS
    rng = random.Random(11)
    seen = set()
    for sample in SAMPLERS.values():
        for _ in range(6):
            drawn = sample(rng)
            params = drawn[0] if isinstance(drawn[0], tuple) else drawn
            K1, K2 = conic_at("p1", params), conic_at("p2", params)
            if K1[2] == 0 and K2[2] == 0:
                continue                    # no constant y^2 coefficient: the degree is not read there
            if K1[2] == 0:
                K1, K2 = K2, K1
            deg = M.resultant_y(M._rows(K1), M._rows(K2)).degree()
            got = M._resultant_degree(classify_point(params).values)
            assert got == deg, (params, got, deg)
            seen.add(got)
    assert {1, 2, 3, 4} <= seen
