"""derive.soundness: every row is sound, by the method expected, and a wrong stratum is not."""
import dataclasses

import pytest

from p3p_classify.derive.soundness import soundness, soundness_proof
from tests.derive.conftest import ROW

CHAIN = ("TS1", "TS2", "TS3", "TS6", "TS8", "TS9", "TS4", "TS5", "TS11", "TS19")


def test_methods():
    """Most rows are proven by exact pseudo-division; K = a0 = 0 and R = 0 by the L lemma, TS12 by the Y1 lemma."""
    method = {name: soundness_proof(ts)[1][0] for name, ts in ROW.items()}
    for name in CHAIN:
        assert method[name] == "method: pseudo-remainder chain", (name, method[name])
    assert method["TS10"] == method["TS15"] == "method: L lemma"
    assert method["TS12"] == "method: Y1 lemma"


@pytest.mark.parametrize("name", ["TS3", "TS4", "TS9", "TS13", "TS14", "TS16", "TS17", "TS18"])
def test_fast_rows_are_sound(name):
    ok, log = soundness_proof(ROW[name])
    assert ok, log


def test_nonzero_conditions_matter():
    """Dropping b != 0 from TS9 makes it claim the line x = x0 (all y) at b = p = r = 0, which is no solution."""
    ok, log = soundness_proof(dataclasses.replace(ROW["TS9"], nonzero=("ab1",)))
    assert not ok, log
    assert soundness(ROW["TS9"])


def test_a_wrong_y_equation_is_unsound():
    ok, log = soundness_proof(dataclasses.replace(ROW["TS4"], chain=("TS4x", "TS3y")))
    assert not ok, log
