"""The errata registry: what counts toward a verdict and what does not."""
from p3p_classify.errata.catalogue import ERRATA, run, run_all
from p3p_classify.errata.registry import Erratum


def _report(*checks, remark=None):
    rep = Erratum("demo", "a demonstration", "what the seed prints", "what is right")
    if remark:
        rep.remark(remark)
    for label, ok in checks:
        rep.check(label, ok)
    return rep


def test_verdict_needs_checks_and_every_check():
    assert _report(("holds", True)).verdict
    assert not _report(("holds", True), ("fails", False)).verdict
    assert not _report().verdict                          # nothing computed: nothing confirmed


def test_remarks_are_printed_but_never_counted():
    rep = _report(remark="read off the seed's layout")
    assert not rep.verdict and rep.checks == []
    assert "  remark: read off the seed's layout" in rep.text()
    assert "NOT CONFIRMED (0/0 checks)" in rep.text()


def test_report_text_marks_each_check():
    text = _report(("holds", True), ("fails", False)).text()
    assert "  [ok] holds" in text and "  [FAIL] fails" in text and "(1/2 checks)" in text


def test_catalogue_is_in_the_order_of_the_document():
    names = list(ERRATA)
    assert len(names) == 35 and names[0] == "law_of_cosines" and names[-1] == "table1"
    order = ["a0", "ts3_constant", "ti_inconsistent", "exclusivity", "physical_ts4"]   # one per section
    assert [names.index(n) for n in order] == sorted(names.index(n) for n in order)


def test_run_all_runs_each_once(monkeypatch):
    seen = []
    monkeypatch.setattr("p3p_classify.errata.catalogue.run", lambda name: seen.append(name) or name)
    assert run_all() == list(ERRATA) and seen == list(ERRATA)


def test_a_computation_reports_its_intermediate_results():
    rep = run("a1")
    assert rep.verdict and any(line.startswith("  seed a1 - coefficient = ") for line in rep.lines)
