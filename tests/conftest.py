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
