"""Every notebook in notebooks/ executes top to bottom (its cells assert what they show);
01_decomposition is also checked to still show what docs/errata.md cites."""
import pytest

from tests.conftest import ROOT

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def _execute(path):
    nbformat = pytest.importorskip("nbformat", reason="the notebooks/test extra (nbformat) is not installed")
    nbclient = pytest.importorskip("nbclient", reason="the notebooks/test extra (nbclient) is not installed")
    nb = nbformat.read(path, as_version=4)
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3").execute(cwd=str(path.parent))
    return nb


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_executes(path):
    nb = _execute(path)
    if path.name == "01_decomposition.ipynb":
        text = "\n".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
        assert "corrected:  [0, 0]" in text                       # TS3 with r^2 q^2 reduces ES to zero
        assert "['TS13']" in text and "('4', '2.549509757')" in text   # the added set solves its instance
