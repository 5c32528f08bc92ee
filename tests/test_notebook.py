"""notebooks/01_decomposition.ipynb executes top to bottom; its cells assert what they derive.

(tests/test_notebooks.py executes the other notebooks; this one also checks that the
walkthrough still shows what docs/errata.md cites: the corrected TS3 and the added TS13.)
"""
import time
from pathlib import Path

import pytest

NOTEBOOK = Path(__file__).resolve().parent.parent / "notebooks" / "01_decomposition.ipynb"


def test_decomposition_notebook_executes():
    nbformat = pytest.importorskip("nbformat", reason="nbformat is not installed (pip install '.[notebooks]')")
    nbclient = pytest.importorskip("nbclient", reason="nbclient is not installed (pip install '.[notebooks]')")
    nb = nbformat.read(NOTEBOOK, as_version=4)
    t0 = time.time()
    nbclient.NotebookClient(nb, timeout=120, kernel_name="python3").execute(cwd=str(NOTEBOOK.parent))
    assert time.time() - t0 < 60, "the walkthrough must stay under a minute"
    text = "\n".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert "corrected:  [0, 0]" in text                       # TS3 with r^2 q^2 reduces ES to zero
    assert "['TS13']" in text and "('4', '2.549509757')" in text   # the added set solves its instance
