"""The README's examples are what the commands print, its paths exist, its layout is the package's."""
import doctest
import os
import pkgutil
import re
import subprocess
import sys

import pytest

import p3p_classify
from tests.conftest import ROOT

README = ROOT / "README.md"
TEXT = README.read_text(encoding="utf-8")
TIMING = (re.compile(r"\bin \d+(?:\.\d+)? s\b"), "in <T> s")


def _blocks():
    return re.findall(r"^```[a-z]*\n(.*?)^```", TEXT, flags=re.S | re.M)


def _sessions():
    """Every shell example: [(command, expected output lines)] in README order."""
    out = []
    for block in _blocks():
        if not block.startswith("$ "):
            continue
        for chunk in re.split(r"^\$ ", block, flags=re.M)[1:]:
            command, *expected = chunk.rstrip("\n").split("\n")
            out.append((command, expected))
    return out


def _pattern(expected) -> re.Pattern:
    """Expected lines as a regex: '...' stands for any lines, timings for any timing."""
    parts = []
    for line in expected:
        if line == "...":
            parts.append(r"(?:.*\n)*?")
        else:
            parts.append(re.escape(TIMING[0].sub(TIMING[1], line)) + r"\n")
    return re.compile("".join(parts))


def test_every_shell_example_prints_what_the_readme_shows(tmp_path):
    sessions = _sessions()
    assert len(sessions) >= 8
    env = {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    prelude = f'p3p-classify() {{ "{sys.executable}" -m p3p_classify "$@"; }}\npython3() {{ "{sys.executable}" "$@"; }}\n'
    for command, expected in sessions:
        command = command.split("  #")[0]
        out = subprocess.run(["bash", "-c", prelude + command + " 2>&1"], cwd=tmp_path, env=env, capture_output=True,
                             text=True, timeout=600)
        assert out.returncode == 0, (command, out.stdout, out.stderr)
        shown = TIMING[0].sub(TIMING[1], out.stdout).rstrip("\n")          # trailing blank lines aside
        shown = shown + "\n" if shown else ""
        assert _pattern(expected).fullmatch(shown), f"$ {command}\n--- README ---\n" + "\n".join(expected) + \
            "\n--- printed ---\n" + shown


def test_python_examples_run_as_doctests():
    result = doctest.testfile(str(README), module_relative=False, optionflags=doctest.ELLIPSIS, verbose=False)
    assert result.attempted >= 10 and result.failed == 0


def test_setup_commands_are_what_ci_runs():
    ci = (ROOT / ".ci" / "run").read_text()
    for line in ("python3 -m pip install -e '.[test]'", "python3 -m pytest -q"):
        assert f"\n{line}\n" in TEXT
        assert line.replace("pip install -e", "pip install -q -e") in ci or line in ci


def test_every_path_in_the_readme_exists():
    paths = set(re.findall(r"`((?:p3p_classify|docs|tests|notebooks|benchmarks|\.ci)/[^`\s]*)`", TEXT))
    paths |= set(re.findall(r"\]\(([^)#]+)\)", TEXT))
    paths |= set(re.findall(r"\b((?:docs|notebooks|benchmarks)/[\w./-]+\.(?:md|ipynb|py))", TEXT))
    assert len(paths) >= 10
    missing = [p for p in paths if not (ROOT / p.rstrip(".,;:")).exists()]
    assert not missing, missing


def test_layout_names_every_part_of_the_package():
    layout = TEXT[TEXT.index("## Layout"):]
    parts = [m.name for m in pkgutil.iter_modules(p3p_classify.__path__) if m.name != "__main__"]
    for name in parts:
        assert re.search(rf"`{name}(?:/|\.py)`", layout), name
    modules = {m.name for m in (ROOT / "p3p_classify").rglob("*.py")}
    stale = [name for name in re.findall(r"`(\w+\.py)`", layout) if name not in modules]
    assert not stale, stale                        # every module the layout names exists
    for folder in ("tests/integration/", "tests/golden/", "benchmarks/"):
        assert f"`{folder}`" in layout and (ROOT / folder).is_dir()
    order = [layout.index(f"`{n}") for n in ("errors.py", "exact/", "table/", "verify/", "engine/", "geometry/", "io/",
                                            "cli/")]
    assert order == sorted(order)


@pytest.mark.parametrize("word", ["physical", "seed", "coplanar rays", "glossary.md"])
def test_the_readme_defines_or_links_its_words(word):
    assert word in TEXT


def test_every_subcommand_is_named():
    from p3p_classify.cli.app import build_parser
    section = TEXT[TEXT.index("## The command line"):TEXT.index("## The decomposition")]
    action = next(a for a in build_parser()._actions if a.dest == "command")
    for name in action.choices:
        assert f"`{name}`" in section, name
