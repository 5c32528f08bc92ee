"""Behaviour unchanged, proven: every CLI subcommand on the golden inputs prints byte-identical output.

The manifest (tests/golden/expected.json) was recorded before the package was restructured;
an output that an issue changes on purpose is re-recorded with ``golden.py record`` in the
same commit as the change.  Slow (about 20 s): run with ``-m slow``.
"""
import subprocess
import sys

import pytest

from tests.conftest import ROOT


@pytest.mark.slow
def test_golden_outputs_are_byte_identical():
    out = subprocess.run([sys.executable, str(ROOT / "tests" / "golden" / "golden.py"), "check", "--jobs", "2"],
                         capture_output=True, text=True, timeout=1200)
    assert out.returncode == 0, out.stdout[-5000:] + out.stderr[-2000:]
