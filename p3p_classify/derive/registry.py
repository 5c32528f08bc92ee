"""The check registry: what ``p3p-classify derive --check / --list / --only`` runs.

:data:`CHECKS` maps each check's name to a :class:`Check`: the identities (in
:data:`IDENTITIES` order), then ``sound:TSn`` and ``complete:TSn`` for every row of the table.
:func:`run_checks` runs them (all, or those named) and returns one summary line;
:func:`check_names` gives the ``--list`` lines.  A check that raises counts as failed, with the
error in its proof log (``-v``), so a broken table is reported by name, not by a traceback.
"""
from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from p3p_classify.derive import identities as ids
from p3p_classify.derive.bounds import bounds_proof, check_table1_bounds
from p3p_classify.derive.case_split import case_split_proof, check_case_split
from p3p_classify.derive.completeness import ALL, SHARE, completeness_proof
from p3p_classify.derive.kernel import row, rows
from p3p_classify.derive.soundness import soundness_proof

__all__ = ["Check", "CHECKS", "IDENTITIES", "check_names", "run_checks", "run_check"]


@dataclass(frozen=True)
class Check:
    """One named check: ``prove()`` returns (passed, proof log); calling the check returns whether it passed."""

    name: str
    doc: str                                        # its description; the first line is what --list prints
    prove: Callable[[], tuple[bool, list[str]]]

    def __call__(self) -> bool:
        return run_check(self)[0]


def run_check(check: Check) -> tuple[bool, list[str]]:
    """(passed, log) of one check; an exception is a failure whose log says what was raised."""
    try:
        ok, log = check.prove()
    except Exception as e:      # noqa: BLE001 - a proof that crashes has failed; say how
        return False, [f"FAIL raised {type(e).__name__}: {e}"]
    return bool(ok), log


IDENTITIES = [ids.check_es, ids.check_resultant, ids.check_quartic_irreducible, ids.check_linear_combination,
              ids.check_bezout, ids.check_main_branch_lemma, ids.check_k_line, ids.check_r8, ids.check_cubic,
              ids.check_b_zero, ids.check_curve_locus, ids.check_gram, ids.check_common_factor_locus,
              ids.check_curve_is_a_line, check_case_split, check_table1_bounds]
_PROOFS = {ids.check_common_factor_locus: ids.common_factor_locus_proof, check_case_split: case_split_proof,
           check_table1_bounds: bounds_proof}


def _identity(fn) -> Check:
    return Check(fn.__name__, fn.__doc__, _PROOFS.get(fn, lambda: (fn(), [])))


def _where(ts) -> str:
    return " and ".join(filter(None, [" = ".join(ts.zero) + " = 0" if ts.zero else "",
                                      ", ".join(ts.nonzero) + " != 0" if ts.nonzero else ""])) or "everywhere"


def _on_row(name: str, proof):
    """The proof applied to the row as the table has it when the check runs."""
    def prove():
        ts = row(name)
        return (False, [f"FAIL the table has no row {name}"]) if ts is None else proof(ts)
    return prove


def _sound_check(ts) -> Check:
    return Check(f"sound:{ts.name}",
                 f"{ts.name} (C{ts.component}, {ts.provenance}): Zero({{{', '.join(ts.chain)}}}) solves"
                 f" p1 = p2 = 0 where {_where(ts)} (exact pseudo-remainders, or the row family's lemma).",
                 _on_row(ts.name, soundness_proof))


def _complete_check(ts) -> Check:
    share = SHARE.get(ts.name, ALL)
    return Check(f"complete:{ts.name}",
                 f"{ts.name}: every solution of ES{'' if share == ALL else ' with ' + share} where {_where(ts)}"
                 f"{' (unless ' + ', '.join(ts.unless) + ')' if ts.unless else ''} lies in"
                 f" Zero({{{', '.join(ts.chain)}}}).",
                 _on_row(ts.name, completeness_proof))


CHECKS: dict[str, Check] = {c.__name__: _identity(c) for c in IDENTITIES}
CHECKS.update({f"sound:{ts.name}": _sound_check(ts) for ts in rows()})
CHECKS.update({f"complete:{ts.name}": _complete_check(ts) for ts in rows()})


def check_names() -> list[tuple[str, str]]:
    """(name, one-line description) of every check, in run order."""
    return [(n, c.doc.strip().splitlines()[0]) for n, c in CHECKS.items()]


def _resolve(only) -> list[str]:
    """Check names from ``only`` (exact names; 'TS8' or 'sound_TS8' for 'sound:TS8', 'complete_TS8' for
    'complete:TS8'; 'es' for 'check_es')."""
    if not only:
        return list(CHECKS)
    names, unknown = [], []
    for n in (s.strip() for s in only):
        for cand in (n, f"check_{n}", f"sound:{n}", n.replace("sound_", "sound:", 1),
                     n.replace("complete_", "complete:", 1)):
            if cand in CHECKS:
                names.append(cand)
                break
        else:
            if n:
                unknown.append(n)
    if unknown:
        raise KeyError("unknown check(s): " + ", ".join(unknown) + " (see p3p-classify derive --list)")
    return names


def run_checks(verbose: bool = False, only=None) -> tuple[bool, str]:
    """Run the checks (all, or the names in ``only``); returns (all passed, one-line summary).

    Raises KeyError for a name in ``only`` that is not a check.

    >>> run_checks(only=["check_es", "TS8"])[1].split(" in ")[0]
    'derive --check: 2/2 checks passed (1 identities, 1 sets sound, 0 sets complete)'
    """
    names = _resolve(only)
    t0 = time.time()
    failed = []
    n_sets = sum(1 for nm in names if nm.startswith("sound:"))
    n_complete = sum(1 for nm in names if nm.startswith("complete:"))
    for name in names:
        check = CHECKS[name]
        t1 = time.time()
        ok, log = run_check(check)
        if verbose:
            print(f"{'ok  ' if ok else 'FAIL'} {name} [{time.time() - t1:.2f} s]: {check.doc.strip().splitlines()[0]}")
            for line in log:
                print("       " + line)
        if not ok:
            failed.append(name)
    n = len(names)
    summary = (f"derive --check: {n - len(failed)}/{n} checks passed "
               f"({n - n_sets - n_complete} identities, {n_sets} sets sound, {n_complete} sets complete)"
               f" in {time.time() - t0:.1f} s")
    if failed:
        summary += "; FAILED: " + ", ".join(failed)
    return not failed, summary
