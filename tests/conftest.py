"""Shared helpers for the test suite (mirrors the package: tests/<subpackage>/test_<module>.py;
the long cross-checks and the notebook, peer, derive and errata suites are in tests/integration/)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def run_cli(*args, stdin=None, timeout=600, env=None):
    """Run ``python3 -m p3p_classify ARGS`` (what ``p3p-classify`` runs) and capture its output."""
    return subprocess.run([sys.executable, "-m", "p3p_classify", *map(str, args)], input=stdin,
                          capture_output=True, text=True, timeout=timeout, env=env)


@pytest.fixture
def cli():
    """The command line as a function: ``cli("solve", "0", "1/2", ...)`` -> CompletedProcess."""
    return run_cli


def rational(text):
    """An exact fraction from the "num/den" (or integer) text of a JSON record, parsed here, not by the package."""
    from flint import fmpq
    num, _, den = str(text).partition("/")
    return fmpq(int(num), int(den or 1))


def as_float(text) -> float:
    """The float nearest the "num/den" (or decimal) text of a JSON record."""
    num, _, den = str(text).partition("/")
    return int(num) / int(den) if den else float(num)


def record_truth(rec) -> tuple:
    """(R, t) of a generated record's true pose, exactly: R as 3 rows of fmpq, t as 3 fmpq."""
    t = rec["truth"]
    return tuple(tuple(rational(c) for c in row) for row in t["R"]), tuple(rational(c) for c in t["t"])


def record_truth_arrays(rec) -> tuple:
    """(R, t) of a generated record's true pose as float64 numpy arrays."""
    import numpy as np
    return (np.array([[as_float(c) for c in row] for row in rec["truth"]["R"]]),
            np.array([as_float(c) for c in rec["truth"]["t"]]))
