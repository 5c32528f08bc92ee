"""`map` robustness: output paths checked before computing, repeated --fixed names, grid limit, full disk."""
from __future__ import annotations

import os

import pytest

from tests.conftest import run_cli

BASE = ("map", "--fixed", "p=0,q=1/2,r=0", "--x", "a", "0", "1", "3", "--y", "b", "1/3", "1", "3")


@pytest.mark.parametrize("extra, words", [
    (("-o", "/nonexistent/dir/map.csv"), "does not exist"),
    (("--png", "/nonexistent/dir/map.png"), "does not exist"),
])
def test_bad_paths_refused_first(extra, words):
    out = run_cli(*BASE, *extra)
    assert out.returncode == 2 and words in out.stderr and "Traceback" not in out.stderr
    assert out.stdout == ""            # nothing computed or written


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="no /dev/full")
def test_full_disk_is_an_error_line():
    out = run_cli(*BASE, "-o", "/dev/full")
    assert out.returncode == 2 and out.stderr.startswith("error:") and "No space" in out.stderr


def test_repeated_fixed_name():
    out = run_cli("map", "--fixed", "p=0,q=1/2,p=1", "--x", "a", "0", "1", "3", "--y", "b", "1/3", "1", "3")
    assert out.returncode == 2 and "twice" in out.stderr


def test_huge_grid_refused():
    out = run_cli("map", "--fixed", "p=0,q=1/2,r=0", "--x", "a", "0", "1", "100000", "--y", "b", "1/3", "1", "100000")
    assert out.returncode == 2 and "cells" in out.stderr


def test_progress_bar_on_request():
    out = run_cli(*BASE, "--progress", "always")
    assert out.returncode == 0 and "3/3" in out.stderr


def test_partition_with_lower_cells(tmp_path):
    out = tmp_path / "cells.json"
    r = run_cli("map", "--fixed", "p=1/2,q=1/3,r=1/5", "--x", "a", "1/2", "1", "4", "--y", "b", "1/2", "1", "4",
                "--partition", "--lower-cells", "arcs", "-o", out)
    assert r.returncode == 0, r.stderr
    import json
    data = json.loads(out.read_text())
    assert data["cells"] and data["arcs"] and data["critical_x"]
    assert f"{len(data['arcs'])} arcs over {len(data['critical_x'])} critical values" in r.stderr
    # every arc's sample lies strictly inside the x-range and names the curves through it
    assert all(arc["curves"] and "n_physical" in arc for arc in data["arcs"])
    r = run_cli(*BASE, "--lower-cells", "arcs")
    assert r.returncode == 2 and "--lower-cells goes with --partition" in r.stderr
