"""The matcher: order-free, multiplicity-aware."""
import itertools

import numpy as np

from p3p_classify.groundtruth.matcher import distance, match

I = np.eye(3)
T = np.array([1.0, 2.0, 5.0])


def _rot(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def test_distance_small_angles_and_translation():
    rot, tr = distance(_rot(1e-10), T * (1 + 1e-12), I, T)
    assert abs(rot - 1e-10) < 1e-20 and abs(tr - 1e-12) < 1e-15   # T * (1 + 1e-12) is itself rounded


def test_matching_does_not_depend_on_order():
    exact = [(I, T), (_rot(0.5), T + 1), (_rot(1.0), T - 1)]
    mult = [2, 1, 1]
    returned = [(I, T), (I, T + 1e-9), (_rot(0.5), T + 1), (_rot(0.5), T + 1), (_rot(2.0), T)]
    seen = set()
    for perm in itertools.permutations(range(len(returned))):
        m = match([returned[i] for i in perm], exact, mult, 1e-6)
        hits = tuple(sorted(m.hits(j) for j in range(3)))
        seen.add((hits, len(m.duplicates), len(m.unmatched)))
    assert seen == {((0, 1, 2), 1, 1)}     # the double pose twice, the single once plus a duplicate, one far


def test_nan_is_never_matched():
    m = match([(np.full((3, 3), np.nan), T)], [(I, T)], [1], 1.0)
    assert m.matched == {} and m.unmatched == [0]
