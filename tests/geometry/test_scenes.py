"""Scene input: bad geometry gets a specific error, rationalisation of bearings, exact vanishing of the conditions."""
import random

import numpy as np
import pytest
from flint import fmpq

from p3p_classify.geometry.generator import generate
from p3p_classify.geometry.scenes import GeometryError, scene
from p3p_classify.exact.rationals import InputError
from p3p_classify.geometry.pose import solve_scene


def test_rationalisation_reports_lost_degeneracy():
    # bearings (1,0,1), (0,1,2) have irrational cosines; the exact parameters lie on a0 = 0
    s = scene([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [1, 0, 1], [0, 1, 2]])
    assert s.rationalised["bearings"] == ["B", "C"]
    assert s.rationalised["strata_lost"] == ["a0"]
    assert any("DEGENERACY LOST" in f for f in s.flags)


def test_same_square_class_bearings_stay_exact():
    # |f|^2 = 2, 8, 18: all products are squares, so the cosines are rational
    s = scene([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[1, 1, 0], [2, 0, 2], [0, 3, 3]])
    assert s.exact and s.params[:3] == (fmpq(1), fmpq(1), fmpq(1))


def test_coplanar_rays_are_flagged_and_solved():
    rec = generate("coplanar rays", random.Random(2))
    s = scene(rec["world"], rec["bearings"])
    res = solve_scene(s)
    assert any("coplanar" in f for f in s.flags) and res.poses


@pytest.mark.parametrize("world, bearings, kw, message", [
    ([[0, 0, 0], [1, 1, 1], [2, 2, 2]], [[0, 0, 1], [0, 1, 1], [1, 0, 1]], {}, "collinear"),
    ([[0, 0, 0], [0, 0, 0], [2, 2, 2]], [[0, 0, 1], [0, 1, 1], [1, 0, 1]], {}, "coincide"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 0, 0]], [[0, 0, 1], [0, 1, 1], [1, 0, 1], [1, 1, 1]], {}, "B and D coincide"),
    ([[0, 0, 0], [1, 0, 0]], [[0, 0, 1], [0, 1, 1]], {}, "expected 3 or 4 rows"),
    ([[0, 0, 0], [1, 0, 0], [0, 1]], [[0, 0, 1], [0, 1, 1], [1, 0, 1]], {}, r"world\[2\]: expected 3 coordinates"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 1, 1]], {}, "bearings: expected 3 rows"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 1, 1], [float("nan"), 0, 1]], {}, "not a finite number"),
    ([[0, 0, 0], [1, 0, float("inf")], [0, 1, 0]], [[0, 0, 1], [0, 1, 1], [1, 0, 1]], {}, "not a finite number"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 0, 0], [1, 0, 1]], {}, "zero vector"),
    ([[0, 0, 0], [1, 0, "x"], [0, 1, 0]], [[0, 0, 1], [0, 1, 1], [1, 0, 1]], {}, "not a number"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], None, {"pixels": [[1, 2], [3, 4], [5, 6]]}, "need a camera matrix"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], None, {"pixels": [[1, 2], [3, 4], [5, 6]], "K": [[1, 0, 0], [0, 1, 0], [0, 0, 0]]},
     "singular"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], None, {}, "either bearings"),
    (5, [[0, 0, 1]], {}, "expected 3 or 4 rows of 3 coordinates, got the number 5"),
    ([0, 0, 0, 1, 0, 0, 0, 1, 0], [[0, 0, 1]], {}, "got 9 rows"),
    ("abc", [[0, 0, 1]], {}, "got the string 'abc'"),
    (np.arange(12), [[0, 0, 1]] * 4, {}, "got 12 rows"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.ones((3, 2)), {}, r"bearings\[0\]: expected 3 coordinates, got 2"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 1, 1], [1, 0, 1]], {"angle_tol": 0}, "angle_tol must lie"),
])
def test_bad_geometry_gets_a_specific_error(world, bearings, kw, message):
    with pytest.raises(InputError, match=message):
        scene(world, bearings, **kw)


def test_geometry_error_is_an_input_error():
    assert issubclass(GeometryError, InputError)


def test_exact_vanishing_needs_no_factorisation(monkeypatch):
    # |f_C|^2 = P Q with 90-bit primes P, Q: factoring it took ~10 s (pixels + K as floats: seconds per scene).
    # Counted instead of timed: the work is a bounded number of exact square tests (3 products of two
    # norms, 3 norms, at most 1 + 2 + 4 in the radical basis), whatever the size of the numbers
    from p3p_classify.geometry import scenes
    square_tests = []
    monkeypatch.setattr(scenes, "rational_sqrt", lambda x, _real=scenes.rational_sqrt: square_tests.append(x) or _real(x))
    u, v = 1110475872764779108271440706, 547118704554314227188261125
    s = scene([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 3, 4], [u, v, 0]])
    assert 0 < len(square_tests) <= 13
    assert "q" in s.rationalised["input_vanishing"] and "q" in s.rationalised["strata_lost"]


def test_exact_vanishing_uses_independent_radicals():
    # norms 2, 3, 8 (sqrt 8 = 2 sqrt 2): p = 2/sqrt(24) = r = 1/sqrt(6) exactly; p + r and q do not vanish
    from p3p_classify.geometry.scenes import exact_vanishing
    got = exact_vanishing((2, 1, 1), (fmpq(2), fmpq(3), fmpq(8)), fmpq(1), fmpq(1), names=("pmr", "ppr", "q"))
    assert got == ["pmr"]


def test_rationalising_a_tiny_coordinate():
    # the chord ball to the rationalised bearing straddles 0 (x ** 2 of such a ball is NaN in python-flint)
    s = scene([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1], [0, 1, 1], [1, 0, fmpq(1, 10**400)]])
    assert s.rationalised["max_angle_rad"] <= fmpq(1, 10**30) and s.bearings[2] == (1, 0, 0)


def test_long_double_is_read_exactly():
    x = np.longdouble(1) / 3
    s = scene([[0, 0, 0], [1, 0, 0], [x, 1, 0]], [[0, 0, 1], [0, 3, 4], [3, 0, 4]])
    num, den = x.as_integer_ratio()
    assert s.world[2][0] == fmpq(num, den)


def test_parallel_bearings_are_flagged_by_pair_and_side():
    world = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    same = scene(world, [[0, 0, 1], [0, 0, 2], [0, 1, 1]]).flags
    assert [f for f in same if "parallel" in f] == \
        ["bearings of A and B are parallel (the same ray): the camera is on the line through them"]
    opposite = scene(world, [[0, 1, 1], [1, 0, 1], [0, -2, -2]]).flags
    assert [f for f in opposite if "parallel" in f] == \
        ["bearings of A and C are parallel (opposite rays): the camera is on the line through them"]
    both = scene(world, [[1, 2, 3], [2, 4, 6], [-1, -2, -3]]).flags
    assert [f[:26] for f in both if "parallel" in f] == ["bearings of A and B are pa", "bearings of A and C are pa",
                                                         "bearings of B and C are pa"]
    assert not any("parallel" in f for f in scene(world, [[0, 0, 1], [0, 1, 1], [1, 0, 1]]).flags)


def test_exact_coordinates_keep_the_size_limit():
    # fmpq coordinates skip the text parser, but not the limit of to_rational (10^1000)
    world = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    bearings = [[0, 0, 1], [0, 1, 1], [1, 0, 1]]
    assert scene([[fmpq(10) ** 999, 0, 0], *world[1:]], bearings).world[0][0] == fmpq(10) ** 999
    with pytest.raises(InputError, match=r"too many digits.*for world\[0\]\[0\]"):
        scene([[fmpq(10) ** 1000, 0, 0], *world[1:]], bearings)
    with pytest.raises(InputError, match=r"too many digits.*for bearings\[1\]\[2\]"):
        scene(world, [[0, 0, 1], [0, 1, fmpq(1, 10 ** 1000)], [1, 0, 1]])
