"""derive.completeness: each row gives every solution in its share."""
import dataclasses

import pytest

from p3p_classify.derive.completeness import SHARE, completeness_proof
from p3p_classify.derive.soundness import soundness
from tests.derive.conftest import ROW


@pytest.mark.parametrize("name", sorted(ROW))
def test_every_row_is_complete(name):
    ok, log = completeness_proof(ROW[name])
    assert ok, (name, log)


def test_shares_name_rows_of_the_table():
    assert set(SHARE) <= set(ROW)


def test_a_sound_but_incomplete_row_is_caught():
    """TS11 with its y-equation taken from p1 is sound but misses the solutions on x = p/r at a = 1, p = +-r."""
    bad = dataclasses.replace(ROW["TS11"], chain=("xline", "p1"))
    assert soundness(bad)
    ok, log = completeness_proof(bad)
    assert not ok, log
