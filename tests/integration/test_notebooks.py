"""Every notebook in notebooks/ executes top to bottom (its cells assert what they show), shows at least one
picture (an image/png output) and has no error output; 01_decomposition is also checked to still show what
docs/errata.md cites."""
import pytest

from tests.conftest import ROOT

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def _execute(path):
    nbformat = pytest.importorskip("nbformat", reason="the test extra (nbformat) is not installed")
    nbclient = pytest.importorskip("nbclient", reason="the test extra (nbclient) is not installed")
    pytest.importorskip("matplotlib", reason="the notebooks draw with matplotlib (the test extra)")
    nb = nbformat.read(path, as_version=4)
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3").execute(cwd=str(path.parent))
    return nb


def _outputs(nb):
    return [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]


def test_there_are_notebooks():
    assert len(NOTEBOOKS) >= 3, [p.name for p in NOTEBOOKS]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_executes(path):
    nb = _execute(path)
    outputs = _outputs(nb)
    errors = [o for o in outputs if o.get("output_type") == "error"]
    assert not errors, [f"{o.get('ename')}: {o.get('evalue')}" for o in errors]
    stderr = [o["text"] for o in outputs if o.get("output_type") == "stream" and o.get("name") == "stderr"
              and ("Traceback" in o["text"] or "Error" in o["text"])]
    assert not stderr, stderr
    images = [o for o in outputs if "image/png" in o.get("data", {})]
    assert images, f"{path.name} shows no picture (no image/png output)"
    if path.name == "01_decomposition.ipynb":
        text = "\n".join(o.get("text", "") for o in outputs)
        assert "corrected:  [0, 0]" in text                       # TS3 with r^2 q^2 reduces ES to zero
        assert "['TS13']" in text and "('4', '2.549509757')" in text   # the added set solves its instance
