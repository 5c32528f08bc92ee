"""derive.registry: the named checks, run_checks, the CLI front end, and the mutations derive must refuse."""
import re

import pytest

from p3p_classify.derive.registry import CHECKS, IDENTITIES, Check, run_check, run_checks
from p3p_classify.table import decomposition
from p3p_classify.table.decomposition import POLYNOMIALS
from tests.conftest import ROOT, run_cli
from tests.derive.conftest import change_table


def test_registry_order_and_names():
    names = list(CHECKS)
    assert names[:len(IDENTITIES)] == [c.__name__ for c in IDENTITIES]
    rows = [ts.name for ts in decomposition.TABLE]
    assert names[len(IDENTITIES):] == [f"sound:{n}" for n in rows] + [f"complete:{n}" for n in rows]


def test_only_resolves_short_names():
    ok, summary = run_checks(only=["es", "sound_TS8", "complete_TS4", "TS10"])
    assert ok and summary.startswith("derive --check: 4/4 checks passed (1 identities, 2 sets sound, 1 sets complete)")
    with pytest.raises(KeyError, match="unknown check"):
        run_checks(only=["no_such_check"])


def test_a_check_that_raises_fails_with_the_error():
    def boom():
        raise ZeroDivisionError("x")
    ok, log = run_check(Check("boom", "raises", boom))
    assert not ok and log == ["FAIL raised ZeroDivisionError: x"]


def test_cli_list_and_only():
    out = run_cli("derive", "--list")
    assert out.returncode == 0, out.stderr
    assert [ln.split()[0] for ln in out.stdout.splitlines()] == list(CHECKS)
    out = run_cli("derive", "--check", "--only", "check_r8,sound:TS8,TS10", "-v")
    assert out.returncode == 0, out.stdout + out.stderr
    assert out.stdout.strip().splitlines()[-1].startswith(
        "derive --check: 3/3 checks passed (1 identities, 2 sets sound, 0 sets complete)")
    assert "method: pseudo-remainder chain" in out.stdout and "method: L lemma" in out.stdout
    out = run_cli("derive", "--check", "--only", "no_such_check")
    assert out.returncode == 2 and "unknown check" in out.stderr


def test_docs_cite_existing_checks_and_every_identity():
    texts = {p: (ROOT / p).read_text() for p in ("docs/decomposition.md", "docs/errata.md",
                                                  "notebooks/01_decomposition.ipynb")}
    for path, text in texts.items():
        for ref in re.findall(r"\b(check_[a-z0-9_]+|complete:TS\d+|sound:TS\d+)", text):
            assert ref in CHECKS, (path, ref)
    for check in IDENTITIES:
        assert check.__name__ in texts["docs/decomposition.md"], check.__name__


# ---- mutations: each is a wrong table that derive must refuse, naming the check that fails -------------------
#
# (id, change, failing checks, text the first failing check's proof log must contain or None).  A change is
# ("poly", name, old, new) for a coefficient of POLYNOMIALS, ("rows", {name: field changes}), ("drop", name)
# or ("conditions", name to remove from CONDITIONS).  Each run uses --only the listed checks, which must all fail.

MUTATIONS = [
    # coefficients of the polynomials
    ("R8", ("poly", "R8", "+ 3*a**2*p**2", "+ 2*a**2*p**2"),
     ["check_r8", "sound:TS8", "sound:TS10", "complete:TS8", "complete:TS10", "check_table1_bounds"], None),
    ("K", ("poly", "K", "+ a*r**2", "+ 2*a*r**2"), ["check_k_line", "sound:TS8", "sound:TS11"], None),
    ("TS3x", ("poly", "TS3x", "- 4*p**2 + r**2*p**2", "- 4*p**2 + r**2*q**2"), ["sound:TS3", "complete:TS3"], None),
    ("a2", ("poly", "a2", "+ q**2 + 2", "+ q**2 + 3"), ["check_resultant", "sound:TS1"], None),
    ("S", ("poly", "S", "- p*q**2*r**2 - 2*p*r**2 + 2*q*r**3", "- p*q**2*r**2 - 2*p*r**2 + 3*q*r**3"),
     ["check_bezout", "sound:TS1", "sound:TS12", "sound:TS19"], None),
    ("a7", ("poly", "a7", "(6*q", "(5*q"), ["check_cubic", "sound:TS2", "complete:TS2"], None),
    ("Q", ("poly", "Q", "1 - a + b", "1 - a - b"), ["sound:TS9", "sound:TS10", "sound:TS5"], None),
    ("TS4y", ("poly", "TS4y", "- 2", "- 1"), ["sound:TS4"], None),
    ("TS6x", ("poly", "TS6x", "q*x - 1", "q*x - 2"), ["sound:TS6", "complete:TS6"], None),
    ("TS4x", ("poly", "TS4x", "4*b - p**2", "4*b - 2*p**2"), ["sound:TS4", "complete:TS4"], None),
    ("TS3a", ("poly", "TS3a", "D*a", "2*D*a"), ["sound:TS3", "complete:TS3", "complete:TS6"], None),
    # coverage gaps and carve-outs (issue 15: a point where no set applies after the carve-outs)
    ("TS1-hole-q", ("rows", {"TS1": dict(nonzero=("b", "K", "a0", "q"))}), ["check_case_split"], "no set applies"),
    ("TS9-hole-q", ("rows", {"TS9": dict(nonzero=("b", "ab1", "q"))}), ["check_case_split"], "no set applies"),
    ("TS14-q", ("rows", {"TS14": dict(zero=("b", "q"))}), ["check_case_split"], "no set applies"),
    ("TS10-no-unless", ("rows", {"TS10": dict(unless=())}), ["check_table1_bounds"], "TS10"),
    ("TS3-unless-TS12", ("rows", {"TS3": dict(unless=("TS12",))}), ["check_case_split"], "no set applies after"),
    ("TS15-unless-TS5", ("rows", {"TS15": dict(unless=("TS5",))}), ["check_case_split"], "no set applies after"),
    ("TS19-unless-TS12", ("rows", {"TS19": dict(unless=("TS12",))}), ["check_case_split"], "no set applies after"),
    ("TS15-unless-TS10", ("rows", {"TS15": dict(unless=("TS10",))}), ["check_case_split"], "r x != p are given by no"),
    ("TS11-from-p1", ("rows", {"TS11": dict(chain=("xline", "p1"))}), ["complete:TS11"], None),
    # curves (the strata where p1, p2 share a factor)
    ("TS17-stratum", ("rows", {"TS17": dict(zero=("b", "am1", "qm2"))}), ["check_common_factor_locus"], "x = 1"),
    ("TS15-stratum", ("rows", {"TS15": dict(zero=("a0", "a1", "a2", "a3"))}), ["check_common_factor_locus"], None),
    ("TS18-chain", ("rows", {"TS18": dict(chain=("xm1", "FREE"))}), ["check_common_factor_locus"], "x = -1"),
    # Table 1 bounds (issue 16: too high is caught as well as too low)
    ("TS4-bound-1", ("rows", {"TS4": dict(bound=1)}), ["check_table1_bounds"], "TS4"),
    ("TS1-bound-3", ("rows", {"TS1": dict(bound=3)}), ["check_table1_bounds"], "TS1"),
    ("TS6-bound-2", ("rows", {"TS6": dict(bound=2)}), ["check_table1_bounds"], "never attained"),
    ("TS10-bound-3", ("rows", {"TS10": dict(bound=3)}), ["check_table1_bounds"], "never attained"),
    ("TS12-bound-4", ("rows", {"TS12": dict(bound=4)}), ["check_table1_bounds"], "never attained"),
    ("TS5-no-unless", ("rows", {"TS5": dict(unless=())}), ["check_table1_bounds"], "no proof that R"),
    # names (issue 17: conditions outside CONDITIONS, missing rows)
    ("no-I8-condition", ("conditions", "I8"), ["check_case_split"], "I8 is not in CONDITIONS"),
    ("TS4-a6", ("rows", {"TS4": dict(nonzero=("b", "p", "a6"))}), ["check_case_split"], "a6 is not in CONDITIONS"),
    ("drop-TS15", ("drop", "TS15"), ["check_common_factor_locus", "check_case_split", "check_table1_bounds",
                                     "sound:TS15"], "a0 = a1 = a2 = a3 = a4 = 0"),
    ("drop-TS17", ("drop", "TS17"), ["check_common_factor_locus", "check_case_split"], "the line x = 1"),
    ("drop-TS18", ("drop", "TS18"), ["check_common_factor_locus", "check_case_split"], "the line x = -1"),
]


def _apply(monkeypatch, change):
    kind = change[0]
    if kind == "poly":
        _, name, old, new = change
        assert POLYNOMIALS[name].count(old) == 1
        monkeypatch.setitem(POLYNOMIALS, name, POLYNOMIALS[name].replace(old, new))
    elif kind == "rows":
        change_table(monkeypatch, **change[1])
    elif kind == "drop":
        change_table(monkeypatch, drop=(change[1],))
    else:
        monkeypatch.setattr(decomposition, "CONDITIONS", tuple(c for c in decomposition.CONDITIONS if c != change[1]))


@pytest.mark.parametrize("change, failing, says", [m[1:] for m in MUTATIONS], ids=[m[0] for m in MUTATIONS])
def test_derive_refuses_a_wrong_table(monkeypatch, change, failing, says):
    """Apply one mutation of THE TABLE: run_checks (what `derive --check` runs) fails, naming exactly these checks."""
    _apply(monkeypatch, change)
    ok, summary = run_checks(only=failing)
    assert not ok, summary
    assert summary.split("; FAILED: ")[1].split(", ") == failing, summary
    if says:
        ok, log = run_check(CHECKS[failing[0]])
        assert any(line.startswith("FAIL") and says in line for line in log), log


def test_every_mutation_is_undone():
    """The mutations above are local to their test: the table passes the same checks again."""
    ok, summary = run_checks(only=["check_case_split", "check_common_factor_locus", "check_table1_bounds"])
    assert ok, summary
