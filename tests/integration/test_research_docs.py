"""docs/research.md shows what its commands print: every ``$ p3p-classify ...`` (and ``$ python3 -c ...``)
line of a code block is run in a scratch folder and its output (stdout, then stderr) compared with the
lines shown under it."""
from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path


ROOT = Path(__file__).resolve().parents[2]
DOC = ROOT / "docs" / "research.md"


def shown_commands(text: str) -> list[tuple[str, str]]:
    """(command, shown output) for every ``$ `` line inside a fenced block of ``text``."""
    out = []
    for block in re.findall(r"^```\n(.*?)^```", text, flags=re.S | re.M):
        current = None
        for line in block.splitlines():
            if line.startswith("$ "):
                current = [line[2:], []]
                out.append(current)
            elif current is not None:
                current[1].append(line)
    return [(cmd, "\n".join(lines)) for cmd, lines in out]


def _run(command: str, cwd: Path) -> str:
    args = shlex.split(command)
    if args[0] == "p3p-classify":
        args = [sys.executable, "-m", "p3p_classify", *args[1:]]
    elif args[0] == "python3":
        args = [sys.executable, *args[1:]]
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    r = subprocess.run(args, cwd=cwd, capture_output=True, text=True, timeout=600, env=env)
    assert r.returncode == 0, f"{command}: {r.stderr}"
    return (r.stdout + r.stderr).rstrip("\n")


def test_the_doc_shows_commands():
    assert len(shown_commands(DOC.read_text(encoding="utf-8"))) >= 6


def test_every_shown_command_prints_what_the_doc_shows(tmp_path):
    commands = shown_commands(DOC.read_text(encoding="utf-8"))
    for command, shown in commands:                     # in order: a later command may read an earlier file
        assert _run(command, tmp_path) == shown, f"docs/research.md is stale for: {command}"


if __name__ == "__main__":                              # print the current outputs (to update the doc by hand)
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        for command, _ in shown_commands(DOC.read_text(encoding="utf-8")):
            print("$ " + command)
            print(_run(command, Path(tmp)))
