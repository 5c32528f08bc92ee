import subprocess
import sys

import pytest


@pytest.mark.slow
def test_derive_check_command():
    out = subprocess.run([sys.executable, "-m", "p3p_classify.cli", "derive", "--check"],
                         capture_output=True, text=True, timeout=3000)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "checks passed" in out.stdout


def test_fast_identities():
    from p3p_classify import derivation as d
    for check in (d.check_es, d.check_resultant, d.check_linear_combination, d.check_bezout, d.check_k_line,
                  d.check_r8, d.check_b_zero, d.check_gram, d.check_main_branch_lemma):
        assert check(), check.__name__
