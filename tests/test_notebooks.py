"""Every notebook in notebooks/ executes top to bottom (its cells assert what they show)."""
from pathlib import Path

import pytest

# 01_decomposition has its own test (tests/test_notebook.py) that also checks what it shows
NOTEBOOKS = sorted(p for p in (Path(__file__).resolve().parent.parent / "notebooks").glob("*.ipynb")
                   if p.name != "01_decomposition.ipynb")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_executes(path):
    nbformat = pytest.importorskip("nbformat", reason="the notebooks/test extra (nbformat) is not installed")
    nbclient = pytest.importorskip("nbclient", reason="the notebooks/test extra (nbclient) is not installed")
    nb = nbformat.read(path, as_version=4)
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3").execute(cwd=str(path.parent))
