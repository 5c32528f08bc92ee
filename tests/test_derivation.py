"""derive --check: the exact proofs run in the default suite, and they fail when the table drifts."""
import dataclasses
import re
import subprocess
import sys

import pytest

from p3p_classify import derivation as d
from p3p_classify.decomposition import POLYNOMIALS, TABLE

ROW = {ts.name: ts for ts in TABLE}
SUMMARY = re.compile(r"derive --check: (\d+)/(\d+) checks passed \((\d+) identities, (\d+) sets sound\) in [\d.]+ s")


def _cli(*args, timeout=600):
    return subprocess.run([sys.executable, "-m", "p3p_classify.cli", "derive", *args],
                          capture_output=True, text=True, timeout=timeout)


def test_derive_check_command():
    """The full `p3p-classify derive --check` (every identity, every set) passes: one summary line, exit 0."""
    out = _cli("--check")
    assert out.returncode == 0, out.stdout + out.stderr
    m = SUMMARY.fullmatch(out.stdout.strip())
    assert m, out.stdout
    assert m[1] == m[2] and int(m[3]) == len(d.IDENTITIES) and int(m[4]) == len(TABLE), out.stdout


def test_derive_list_and_only():
    out = _cli("--list")
    assert out.returncode == 0, out.stderr
    names = [ln.split()[0] for ln in out.stdout.splitlines()]
    assert names == list(d.CHECKS) and "check_r8" in names and "sound:TS8" in names
    out = _cli("--check", "--only", "check_r8,sound:TS8,TS10", "-v")
    assert out.returncode == 0, out.stdout + out.stderr
    assert out.stdout.strip().splitlines()[-1].startswith("derive --check: 3/3 checks passed (1 identities, 2 sets sound)")
    assert "method: pseudo-remainder chain" in out.stdout and "method: L lemma" in out.stdout
    out = _cli("--check", "--only", "no_such_check")
    assert out.returncode == 2 and "unknown check" in out.stderr


def test_fast_identities():
    for check in (d.check_es, d.check_resultant, d.check_linear_combination, d.check_bezout, d.check_k_line,
                  d.check_r8, d.check_b_zero, d.check_gram, d.check_main_branch_lemma, d.check_cubic):
        assert check(), check.__name__


def test_methods():
    """The formerly slow rows are now proven by exact pseudo-division (or the L lemma for K = a0 = 0)."""
    method = {name: d.soundness_proof(ts)[1][0] for name, ts in ROW.items()}
    for name in ("TS1", "TS2", "TS3", "TS6", "TS8", "TS9", "TS4", "TS5", "TS11", "TS19"):
        assert method[name] == "method: pseudo-remainder chain", (name, method[name])
    assert method["TS10"] == method["TS15"] == "method: L lemma"
    assert method["TS12"] == "method: Y1 lemma"


# (polynomial, text to replace, replacement, checks that must now fail)
MUTATIONS = [
    ("R8", "+ 3*a**2*p**2", "+ 2*a**2*p**2", ["check_r8", "sound:TS8", "sound:TS10"]),
    ("K", "+ a*r**2", "+ 2*a*r**2", ["check_k_line", "sound:TS8", "sound:TS11"]),
    ("TS3x", "- 4*p**2 + r**2*p**2", "- 4*p**2 + r**2*q**2", ["sound:TS3"]),
    ("a2", "+ q**2 + 2", "+ q**2 + 3", ["check_resultant", "sound:TS1"]),
    ("S", "- p*q**2*r**2 - 2*p*r**2 + 2*q*r**3", "- p*q**2*r**2 - 2*p*r**2 + 3*q*r**3",
     ["check_bezout", "sound:TS1", "sound:TS12", "sound:TS19"]),
    ("a7", "(6*q", "(5*q", ["check_cubic", "sound:TS2"]),
    ("Q", "1 - a + b", "1 - a - b", ["sound:TS9", "sound:TS10", "sound:TS5"]),
    ("TS4y", "- 2", "- 1", ["sound:TS4"]),
    ("TS6x", "q*x - 1", "q*x - 2", ["sound:TS6"]),
]


@pytest.mark.parametrize("name, old, new, failing", MUTATIONS, ids=[m[0] for m in MUTATIONS])
def test_mutated_table_fails(monkeypatch, name, old, new, failing):
    """Change one coefficient of THE TABLE: the checks that depend on it must fail (so the proofs can fail)."""
    assert POLYNOMIALS[name].count(old) == 1
    monkeypatch.setitem(POLYNOMIALS, name, POLYNOMIALS[name].replace(old, new))
    for check in failing:
        assert not d.CHECKS[check](), f"{check} still passes with {name} mutated"


def test_nonzero_conditions_matter():
    """Dropping b != 0 from TS9 makes it claim the line x = x0 (all y) at b = p = r = 0, which is no solution."""
    ok, log = d.soundness_proof(dataclasses.replace(ROW["TS9"], nonzero=("ab1",)))
    assert not ok, log
    assert d.soundness(ROW["TS9"])
