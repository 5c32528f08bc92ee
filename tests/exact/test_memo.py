"""Per-point memos: every one the engine keeps is registered, and clearing them changes no answer."""
from flint import fmpq

from p3p_classify.engine import specialise
from p3p_classify.engine.solve import solve_point
from p3p_classify.exact import isolation, quartic
from p3p_classify.exact.memo import clear_point_memos
from p3p_classify.io.report import result_to_dict


def _point(*values):
    return tuple(fmpq(v) for v in values)


def test_clearing_empties_the_engine_memos_and_keeps_the_answers():
    generic, stratum = _point("1/3", "1/5", "1/7", "2/3", "3/4"), _point(0, "1/2", 0, "3/5", "2/5")
    before = [result_to_dict(solve_point(p), 30) for p in (generic, stratum)]
    assert isolation.isolate_coeffs.cache_info().currsize > 0            # the exact route isolated something
    assert specialise._LAST_POINT[0][0] is stratum
    clear_point_memos()
    assert isolation.isolate_coeffs.cache_info().currsize == 0
    assert isolation.sturm_real_root_count.cache_info().currsize == 0
    assert quartic._factors_of.cache_info().currsize == 0
    assert quartic._LAST_MODULAR[0] == (None, True) and specialise._LAST_POINT[0] == (None, None)
    assert all(entry[1] == (None, None) for entry in specialise._VALUES.values())
    assert [result_to_dict(solve_point(p), 30) for p in (generic, stratum)] == before
