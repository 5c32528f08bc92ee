"""derive.case_split: some set applies at every parameter point after all carve-outs, and gaps are named."""
from p3p_classify.derive.case_split import case_split_proof, table_problems
from p3p_classify.table import decomposition


def test_the_table_is_covered():
    ok, log = case_split_proof()
    assert ok, [line for line in log if line.startswith("FAIL")]
    assert any("TS3 (all); TS12 carved out by TS3" in line for line in log)
    assert any("no parameter point" in line for line in log)
    assert table_problems() == []


def _fails(says=None):
    ok, log = case_split_proof()
    bad = [line for line in log if line.startswith("FAIL")]
    assert not ok and bad, log
    if says:
        assert any(says in line for line in bad), bad
    return bad


# the carve-out mutations of issue 15 (TS3 unless TS12, ...) are in test_registry.MUTATIONS, run through run_checks


def test_a_missing_curve_row_leaves_the_line_uncovered(table):
    table(drop=("TS17",))
    _fails("b = 0, am1 = 0")


def test_condition_names_must_be_conditions(table, monkeypatch):
    """The classifier evaluates only CONDITIONS; a row naming anything else is refused, in words."""
    table(TS4=dict(nonzero=("b", "p", "a6")))
    assert any("TS4's nonzero condition a6 is not in CONDITIONS" in line for line in _fails())
    monkeypatch.setattr(decomposition, "CONDITIONS", decomposition.CONDITIONS + ("Q",))
    assert any("Q, which depends on x or y" in p for p in table_problems())


def test_unless_must_name_another_row(table):
    table(drop=("TS15",))
    assert any("TS10 is carved out by TS15, which is no row" in line for line in _fails())
