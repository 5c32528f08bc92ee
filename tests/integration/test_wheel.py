"""The package as users get it: build a wheel, install it in a fresh environment, run it from elsewhere.

Data files are package data read with importlib.resources, so an installed wheel must run
``p3p-classify derive --check`` and ``python -m p3p_classify.errata table1`` (which reads
``p3p_classify/data/physical_maxima.json``) with no checkout in sight.  The wheel is built from a copy
of the tree (a build writes build/ and *.egg-info beside its sources) with ``python -m build``, whose
isolated build environment takes setuptools and wheel from the package index.  The venv sees the
system's site-packages (flint, sympy, ... need not be downloaded), so the test checks that it imports
the wheel's p3p_classify and not the editable install of the checkout.
"""
import os
import re
import shutil
import subprocess
import sys
import zipfile

import pytest

from tests.conftest import ROOT

pytest.importorskip("build", reason="the test extra (build) is not installed")


def _run(cmd, cwd, env, timeout=900):
    out = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert out.returncode == 0, f"{cmd} exited {out.returncode}\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}"
    return out


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(python, scripts dir, cwd, env) of a venv with the freshly built wheel installed."""
    tmp = tmp_path_factory.mktemp("wheel")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    src = tmp / "src"
    src.mkdir()
    for name in ("pyproject.toml", "README.md", "LICENSE"):
        shutil.copy2(ROOT / name, src / name)
    shutil.copytree(ROOT / "p3p_classify", src / "p3p_classify", ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    dist = tmp / "dist"
    _run([sys.executable, "-m", "build", "--wheel", "--outdir", dist, src], cwd=tmp, env=env)
    (wheel,) = dist.glob("p3p_classify-*.whl")
    with zipfile.ZipFile(wheel) as zf:
        assert "p3p_classify/data/physical_maxima.json" in zf.namelist()
    venv = tmp / "venv"
    _run([sys.executable, "-m", "venv", "--system-site-packages", venv], cwd=tmp, env=env)
    bindir = venv / ("Scripts" if os.name == "nt" else "bin")
    python = bindir / "python"
    _run([python, "-m", "pip", "install", "--quiet", "--no-deps", "--no-index", "--ignore-installed", wheel],
         cwd=tmp, env=env)
    work = tmp / "elsewhere"            # no checkout here: nothing can be found beside the cwd
    work.mkdir()
    return python, bindir, work, env


def test_wheel_contains_the_data_and_imports_from_the_venv(installed):
    python, _, work, env = installed
    out = _run([python, "-c", "import p3p_classify, sys; print(p3p_classify.__file__); print(sys.prefix)"],
               cwd=work, env=env)
    module, prefix = out.stdout.split()
    assert module.startswith(prefix) and not module.startswith(str(ROOT)), module


def test_installed_derive_check(installed):
    _, bindir, work, env = installed
    out = _run([bindir / "p3p-classify", "derive", "--check"], cwd=work, env=env)
    passed = re.search(r"derive --check: (\d+)/(\d+) checks passed", out.stdout)
    assert passed and passed[1] == passed[2], out.stdout[-2000:]


def test_installed_errata_table1(installed):
    python, _, work, env = installed
    out = _run([python, "-m", "p3p_classify.errata", "table1"], cwd=work, env=env)
    assert "[ok] data/physical_maxima.json exists" in out.stdout
    assert "verdict     : CONFIRMED" in out.stdout
