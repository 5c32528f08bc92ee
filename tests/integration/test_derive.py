"""derive --check: the exact proofs run in the default suite, and they fail when the table drifts."""
import dataclasses
import re

import pytest

from tests.conftest import ROOT, run_cli

from p3p_classify.derive import checks as d
from p3p_classify.table.decomposition import POLYNOMIALS, TABLE

ROW = {ts.name: ts for ts in TABLE}
SUMMARY = re.compile(r"derive --check: (\d+)/(\d+) checks passed "
                     r"\((\d+) identities, (\d+) sets sound, (\d+) sets complete\) in [\d.]+ s")


def _cli(*args, timeout=600):
    return run_cli("derive", *args, timeout=timeout)


def test_derive_check_command():
    """The full `p3p-classify derive --check` (every identity, every set) passes: one summary line, exit 0."""
    out = _cli("--check")
    assert out.returncode == 0, out.stdout + out.stderr
    m = SUMMARY.fullmatch(out.stdout.strip())
    assert m, out.stdout
    assert m[1] == m[2] and int(m[3]) == len(d.IDENTITIES) and int(m[4]) == int(m[5]) == len(TABLE), out.stdout


def test_derive_list_and_only():
    out = _cli("--list")
    assert out.returncode == 0, out.stderr
    names = [ln.split()[0] for ln in out.stdout.splitlines()]
    assert names == list(d.CHECKS) and "check_r8" in names and "sound:TS8" in names
    out = _cli("--check", "--only", "check_r8,sound:TS8,TS10", "-v")
    assert out.returncode == 0, out.stdout + out.stderr
    assert out.stdout.strip().splitlines()[-1].startswith(
        "derive --check: 3/3 checks passed (1 identities, 2 sets sound, 0 sets complete)")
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
    ("R8", "+ 3*a**2*p**2", "+ 2*a**2*p**2", ["check_r8", "sound:TS8", "sound:TS10", "complete:TS8", "complete:TS10",
                                                "check_table1_bounds"]),
    ("K", "+ a*r**2", "+ 2*a*r**2", ["check_k_line", "sound:TS8", "sound:TS11"]),
    ("TS3x", "- 4*p**2 + r**2*p**2", "- 4*p**2 + r**2*q**2", ["sound:TS3", "complete:TS3"]),
    ("a2", "+ q**2 + 2", "+ q**2 + 3", ["check_resultant", "sound:TS1"]),
    ("S", "- p*q**2*r**2 - 2*p*r**2 + 2*q*r**3", "- p*q**2*r**2 - 2*p*r**2 + 3*q*r**3",
     ["check_bezout", "sound:TS1", "sound:TS12", "sound:TS19"]),
    ("a7", "(6*q", "(5*q", ["check_cubic", "sound:TS2", "complete:TS2"]),
    ("Q", "1 - a + b", "1 - a - b", ["sound:TS9", "sound:TS10", "sound:TS5"]),
    ("TS4y", "- 2", "- 1", ["sound:TS4"]),
    ("TS6x", "q*x - 1", "q*x - 2", ["sound:TS6", "complete:TS6"]),
    ("TS4x", "4*b - p**2", "4*b - 2*p**2", ["sound:TS4", "complete:TS4"]),
    ("TS3a", "D*a", "2*D*a", ["sound:TS3", "complete:TS3", "complete:TS6"]),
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


# ---- completeness: the strata reach every point, and the sets that apply give every solution -------

def _with_row(monkeypatch, **changes):
    """THE TABLE with one row changed (derivation reads d.TABLE when it walks the case tree)."""
    name = changes.pop("name")
    row = dataclasses.replace(ROW[name], **changes)
    monkeypatch.setattr(d, "TABLE", tuple(row if ts.name == name else ts for ts in TABLE))
    return row


def test_every_row_has_a_completeness_proof():
    """derive --check proves completeness as well as soundness: one complete:TSn per row, and they pass."""
    for ts in TABLE:
        check = d.CHECKS[f"complete:{ts.name}"]
        ok, log = d.completeness_proof(ts)
        assert ok and check(), (ts.name, log)
    for name in ("check_case_split", "check_common_factor_locus", "check_curve_is_a_line", "check_table1_bounds"):
        assert d.CHECKS[name](), name


def test_a_sound_but_incomplete_row_is_caught():
    """TS11 with its y-equation taken from p1 is sound but misses the solutions on x = p/r at a = 1, p = +-r."""
    bad = dataclasses.replace(ROW["TS11"], chain=("xline", "p1"))
    assert d.soundness(bad)
    ok, log = d.completeness_proof(bad)
    assert not ok, log


@pytest.mark.parametrize("change", [
    dict(name="TS1", nonzero=("b", "K", "a0", "q")),      # a hole at q = 0 inside the main branch
    dict(name="TS9", nonzero=("b", "ab1", "q")),          # a hole at p = q = r = 0
    dict(name="TS14", zero=("b", "q")),                   # b = 0 covered only at q = 0
    dict(name="TS10", unless=()),                         # the case tree's carve-out no longer matches
    dict(name="TS12", unless=("TS3", "TS6")),
], ids=lambda c: f"{c['name']}")
def test_a_coverage_gap_is_caught(monkeypatch, change):
    _with_row(monkeypatch, **dict(change))
    ok, log = d.case_split_proof()
    assert not ok, log


@pytest.mark.parametrize("change", [
    dict(name="TS17", zero=("b", "am1", "qm2")),          # the line x = 1 needs p = r as well
    dict(name="TS15", zero=("a0", "a1", "a2", "a3")),     # R = 0 identically needs all five coefficients
    dict(name="TS18", chain=("xm1", "FREE")),
], ids=lambda c: c["name"])
def test_a_wrong_curve_stratum_is_caught(monkeypatch, change):
    _with_row(monkeypatch, **dict(change))
    assert not d.check_common_factor_locus()


@pytest.mark.parametrize("name, bound", [("TS4", 1), ("TS13", 1), ("TS1", 3), ("TS10", 0)])
def test_a_wrong_table1_bound_is_caught(name, bound):
    ok, log = d.bound_proof(dataclasses.replace(ROW[name], bound=bound))
    assert not ok, log


def test_a_bound_needs_the_curve_carved_out():
    """Without `unless TS15`, TS5's R can vanish identically (G = 0): no finite bound is proven."""
    ok, log = d.bound_proof(dataclasses.replace(ROW["TS5"], unless=()))
    assert not ok, log


def test_curve_components_are_lines():
    """The common factor at a TS15 point with r != 0 is the line b r^2 y + H; e.g. x - y - 1 at (-1, 1, 1, 1, 1)."""
    from p3p_classify.engine.solve import solve
    assert d.check_curve_is_a_line()
    assert solve(-1, 1, 1, 1, 1).curves == ["x - y - 1"]


# ---- sampling on the strata that strata.SAMPLERS has no sampler for (evidence, not proof) ----------

def _ts12_point(rng):
    """a0 = a5 = 0 with p r = 2 q: p = q = 0 (any r), or r = 2s, q = s p; a0 = 0 via a = m^2 b."""
    from flint import fmpq
    from p3p_classify.research.strata import small_rational
    while True:
        m, kind = small_rational(rng, -3, 3, 5), rng.randrange(3)
        if kind == 0:
            p_, q_, r_ = fmpq(0), fmpq(0), small_rational(rng, -3, 3, 5)
        else:
            s = 1 if kind == 1 else -1
            p_ = small_rational(rng, -3, 3, 5)
            q_, r_ = s * p_, fmpq(2 * s)
        den = m * m + 1 - m * r_
        if den != 0:
            return p_, q_, r_, m * m / den, 1 / den


def _ts15_point(rng):
    """R = 0 identically: coplanar rays (G = 0), b (4 - r^2) = 4 - q^2, a (4 - r^2) = q^2 + r^2 - p q r."""
    from p3p_classify.research.strata import cos_pair
    while True:
        (cb, sb), (cg, sg) = cos_pair(rng), cos_pair(rng)
        q_, r_ = cb, cg
        p_ = (cb * cg - sb * sg) / 2 if rng.random() < 0.5 else (cb * cg + sb * sg) / 2
        if r_ * r_ != 4:
            return p_, q_, r_, (q_ * q_ + r_ * r_ - p_ * q_ * r_) / (4 - r_ * r_), (4 - q_ * q_) / (4 - r_ * r_)


@pytest.mark.parametrize("name, sampler", [("TS12", _ts12_point), ("TS15", _ts15_point)])
def test_unsampled_strata_match_the_oracle(name, sampler):
    """200 exact points on which `name` applies: the engine agrees with the independent route (verify=True)."""
    import random

    from p3p_classify.engine.solve import solve_point
    rng = random.Random(2026)
    hits = tries = 0
    while hits < 200:
        tries += 1
        assert tries < 1000
        res = solve_point(sampler(rng), verify=True)      # raises on any disagreement with the oracle
        assert res.triangular_sets
        hits += name in res.triangular_sets


# ---- the docs cite the checks that exist --------------------------------------------------------------

def test_docs_cite_existing_checks_and_every_identity():
    root = ROOT
    texts = {p: (root / p).read_text() for p in ("docs/decomposition.md", "docs/errata.md",
                                                  "notebooks/01_decomposition.ipynb")}
    for path, text in texts.items():
        for ref in re.findall(r"\b(check_[a-z0-9_]+|complete:TS\d+|sound:TS\d+)", text):
            assert ref in d.CHECKS, (path, ref)
    for check in d.IDENTITIES:
        assert check.__name__ in texts["docs/decomposition.md"], check.__name__
