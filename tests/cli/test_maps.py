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
