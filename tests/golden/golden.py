#!/usr/bin/env python3
"""Golden set of the p3p_classify command line: byte-exact outputs of every subcommand.

What it proves: a tree that passes ``check`` gives, for every case below, the same exit code,
stdout, stderr (timings normalised to ``<T>``) and output files, byte for byte, as the tree
``record`` was run on.  Cases: ``generate`` for every scene kind (and with --perturb, --points 3),
``pose-batch`` on all generated scenes, ``batch`` with and without --exact on 1 and 2 workers,
``solve`` in text, --json, --exact and --verify mode, ``derive``, ``map`` with each --count,
every --help text and the error paths (bad lines, bad arguments, missing files).

It talks only to ``p3p_classify.cli.main``, in a subprocess run in an empty temporary folder, so it
runs unchanged against any package layout that keeps that entry point.  The inputs are fixed
files beside this script, made once by make_inputs.py (strata.SAMPLERS and ``generate`` of the
recording tree) and never regenerated: params.jsonl, scenes.jsonl, scenes_bad.jsonl.

  python3 golden.py record [--pythonpath DIR]            # expected.json (sha256) + outputs.json.gz
  python3 golden.py check  [--pythonpath DIR] [--jobs 2] # exit 1 when any case differs
"""
from __future__ import annotations

import argparse
import concurrent.futures
import difflib
import gzip
import hashlib
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ENTRY = "import sys; from p3p_classify.cli import main; sys.exit(main(sys.argv[1:]))"
INPUTS = ("params.jsonl", "scenes.jsonl", "scenes_bad.jsonl")
KINDS = ("generic", "danger-cylinder", "circumcircle", "K=0", "a0=0", "K=0,a0=0", "r=0,a+b=1",
         "r=0,a+b=1,I8=0", "p=r=0", "p=r=0,a+b=1", "coplanar rays", "coplanar rays,K=0")
NORMALISE = ((re.compile(r"(\bin |\[)\d+(?:\.\d+)? s\b"), r"\1<T> s"),          # "in 2.6 s", "[0.12 s]"
             # a crash: keep the exception line, drop the frames (file paths and line numbers of the layout)
             (re.compile(r"(Traceback \(most recent call last\):\n)(?:[ \t].*\n)+"), r"\1  <frames>\n"))
SOLVE_POINTS = {                                            # name -> P Q R A B
    "generic": "-1/3 2/5 -1/7 6/5 3/4", "curve": "-1 -1 -1 1 1", "ts13": "0 1/2 0 1/3 2/3",
    "ones": "1 1 1 1 1", "zeros": "0 0 0 0 0", "decimals": "0.5 0.25 -0.125 1.5 0.75",
    "a0": "2 -15/4 8/3 -16/7 -9/7", "k0": "4/3 8/3 2 29/4 -15/4", "k0a0": "4/3 8/3 2 1/16 9/16",
    "ts3": "-15/4 9/2 5 -1369/4431 -1600/4431", "ts6": "4/3 8/3 8/5 20/9 5/9",
    "coplanar-k0": "-1848/925 -70/37 48/25 -10637/2500 29/4",
    "double": "-20/7 -54754/188603 6/5 1363/2471 105246440/66576859",
    "r0ab1i8": "78/5 10/9 0 625/123826 123201/123826", "b0a1q-2": "37/4 -2 -37/4 1 0",
}


SIMPLE = """
help: --help
help-no-args:
generate-stdout: generate -n 2 --seed 3
generate-n0: generate -n 0 --seed 3 -o out.jsonl
generate-bad-kind: generate --kind nope --seed 1
pose-batch-d20: pose-batch scenes.jsonl -o out.jsonl --digits 20
pose-batch-d20-w2: pose-batch scenes.jsonl -o out.jsonl --digits 20 --workers 2
pose-batch-bad: pose-batch scenes_bad.jsonl -o out.jsonl
pose-batch-stdout: pose-batch scenes_bad.jsonl --digits 8
batch-d12: batch params.jsonl -o out.jsonl --digits 12
batch-missing-input: batch missing.jsonl -o out.jsonl
batch-digits0: batch params.jsonl --digits 0
solve-generic-json-d12: solve -1/3 2/5 -1/7 6/5 3/4 --json --digits 12
solve-zero-denominator: solve 1 1 1 1 1/0
solve-not-a-number: solve 1 abc 1 1 1
solve-digits0: solve 1 1 1 1 1 --digits 0
solve-four-args: solve 1 1 1 1
derive-list: derive --list
derive-check: derive --check
derive-check-only-v: derive --check --only check_es,check_bezout -v
derive-check-unknown: derive --check --only nope
derive-no-mode: derive
map-pq: map --fixed r=1/2,a=1,b=1 --x p -2 2 9 --y q -2 2 9 -o map.csv
map-curve-stdout: map --fixed p=-1,q=-1,r=-1 --x a 0 2 9 --y b 0 2 9 --count complex
map-ts13-multiple: map --fixed p=0,q=1/2,r=0 --x a 0 1 5 --y b 0 1 5 --count multiple -o map.csv
map-bad-fixed: map --fixed p=1/2,q --x a 1/10 3 9 --y b 1/10 3 9
map-grid-of-1: map --fixed p=1/2,q=1/2,r=1/2 --x a 0 1 1 --y b 0 1 3
"""
GROUPS = ("help", "generate", "pose", "batch", "solve", "derive", "map")   # name prefix -> report order


def cases() -> dict:
    """name -> argument list; stored inputs and ``-o FILE`` outputs are found in the arguments."""
    c = {name: shlex.split(cmd) for name, _, cmd in (ln.partition(":") for ln in SIMPLE.strip().splitlines())}
    for cmd in ("solve", "batch", "derive", "pose-batch", "generate", "map"):
        c[f"help-{cmd}"] = [cmd, "--help"]
    for kind, extra in [(k, "") for k in KINDS] + [("generic", "--perturb 1/1000"), ("danger-cylinder", "--perturb 1/1000"),
                                                   ("K=0", "--points 3"), ("circumcircle", "--points 3 --perturb 1/1000")]:
        name = f"generate-{kind}" + extra.replace(" ", "")
        c[name] = ["generate", "--kind", kind, "-n", "20", "--seed", "1", *extra.split(), "-o", "out.jsonl"]
    for mode in ("", " --exact"):
        for w in "12":
            c[f"batch{mode.replace(' -', '')}-w{w}"] = ["batch", "params.jsonl", "-o", "out.jsonl", *mode.split(), "--workers", w]
    for name, pt in SOLVE_POINTS.items():
        for mode in ("", "--json", "--json --exact", "--verify"):
            if mode != "--json" or name in ("generic", "curve", "ts13", "zeros"):
                c[f"solve-{name}{mode.replace(' ', '')}"] = ["solve", *pt.split(), *mode.split()]
    ab = ["--x", "a", "1/10", "3", "9", "--y", "b", "1/10", "3", "9"]
    for count in ("physical", "real", "complex", "multiple"):
        c[f"map-pqr-half-{count}"] = ["map", "--fixed", "p=1/2,q=1/2,r=1/2", *ab, "--count", count, "-o", "map.csv"]
    return dict(sorted(c.items(), key=lambda kv: GROUPS.index(kv[0].split("-")[0])))


def environment(pythonpath) -> dict:
    env = dict(os.environ, COLUMNS="80", PYTHONIOENCODING="utf-8", PYTHONDONTWRITEBYTECODE="1")
    if pythonpath:
        env["PYTHONPATH"] = str(Path(pythonpath).resolve())
    return env


def run_case(args, env) -> dict:
    """Run one case in a fresh folder; return its exit code and raw (timing-normalised) outputs."""
    with tempfile.TemporaryDirectory(prefix="golden-") as tmp:
        for a in args:
            if a in INPUTS:
                shutil.copy(HERE / a, tmp)
        out = subprocess.run([sys.executable, "-c", ENTRY, *args], cwd=tmp, env=env, capture_output=True,
                             stdin=subprocess.DEVNULL, timeout=900)
        files = {}
        for i, a in enumerate(args[:-1]):
            if a in ("-o", "--output") and args[i + 1] != "-":
                path = Path(tmp, args[i + 1])
                files[args[i + 1]] = path.read_bytes() if path.exists() else None
    return {"cmd": list(args), "exit": out.returncode, "stdout": normalise(out.stdout),
            "stderr": normalise(out.stderr), "files": files}


def normalise(data: bytes) -> bytes:
    t = data.decode("utf-8", "surrogateescape")
    for pattern, repl in NORMALISE:
        t = pattern.sub(repl, t)
    return t.encode("utf-8", "surrogateescape")


def sha(data) -> str:
    return "missing" if data is None else hashlib.sha256(data).hexdigest()


def digest(res) -> dict:
    return {"cmd": res["cmd"], "exit": res["exit"], "stdout": sha(res["stdout"]), "stderr": sha(res["stderr"]),
            "files": {k: sha(v) for k, v in res["files"].items()}}


def text(data):
    return None if data is None else data.decode("utf-8", "surrogateescape")


def run_all(todo: dict, env, jobs: int) -> dict:
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:       # each job is a subprocess
        futures = {name: pool.submit(run_case, args, env) for name, args in todo.items()}
        return {name: f.result() for name, f in futures.items()}


def which(env) -> str:
    with tempfile.TemporaryDirectory() as tmp:
        out = subprocess.run([sys.executable, "-c", "import p3p_classify; print(p3p_classify.__file__)"],
                             cwd=tmp, env=env, capture_output=True, text=True)
    where = out.stdout.strip() or "NOT IMPORTABLE: " + out.stderr.strip().splitlines()[-1]
    print(f"golden: p3p_classify from {where}", flush=True)
    return where


def record(ns) -> int:
    env, t0 = environment(ns.pythonpath), time.time()
    where = which(env)
    missing = [f for f in INPUTS if not (HERE / f).exists()]
    if missing:
        sys.exit(f"golden: missing inputs {missing}: run make_inputs.py first")
    results = run_all(cases(), env, ns.jobs)
    manifest = {"recorded_from": where, "python": sys.version.split()[0],
                "inputs": {f: sha((HERE / f).read_bytes()) for f in INPUTS},
                "cases": {name: digest(r) for name, r in results.items()}}
    (HERE / "expected.json").write_text(json.dumps(manifest, indent=1) + "\n", encoding="utf-8")
    full = {name: {"stdout": text(r["stdout"]), "stderr": text(r["stderr"]),
                   "files": {k: text(v) for k, v in r["files"].items()}} for name, r in results.items()}
    blob = gzip.compress(json.dumps(full, sort_keys=True).encode(), mtime=0)
    if len(blob) < 3_000_000:
        (HERE / "outputs.json.gz").write_bytes(blob)
    else:
        (HERE / "outputs.json.gz").unlink(missing_ok=True)
    print(f"golden: recorded {len(results)} cases in {time.time() - t0:.1f} s "
          f"(outputs.json.gz: {len(blob) / 1e6:.2f} MB{'' if len(blob) < 3_000_000 else ', too big, not kept'})")
    return 0


def show_diff(label, old, new, lines=12) -> None:
    if old is None or new is None:
        print(f"    {label}: {'missing' if new is None else 'new'}")
        return
    diff = list(difflib.unified_diff(old.splitlines(), new.splitlines(), "expected", "actual", n=1, lineterm=""))
    for ln in diff[:lines]:
        print("    " + (ln if len(ln) <= 200 else ln[:200] + " ..."))
    if len(diff) > lines:
        print(f"    ... ({len(diff) - lines} more diff lines)")


def check(ns) -> int:
    env, t0 = environment(ns.pythonpath), time.time()
    which(env)
    manifest = json.loads((HERE / "expected.json").read_text(encoding="utf-8"))
    expected, changed = manifest["cases"], [f for f in INPUTS if sha((HERE / f).read_bytes()) != manifest["inputs"][f]]
    if manifest["python"] != sys.version.split()[0]:
        print(f"golden: warning: recorded with Python {manifest['python']} (argparse texts may differ)")
    gz = HERE / "outputs.json.gz"
    full = json.loads(gzip.decompress(gz.read_bytes())) if gz.exists() else None
    todo = cases()
    results = run_all(todo, env, ns.jobs)
    differ = 0
    for name in sorted(set(todo) | set(expected), key=list({**expected, **todo}).index):
        exp, res = expected.get(name), results.get(name)
        if exp is None or res is None:
            differ += 1
            print(f"DIFFERS {name}: {'not in expected.json' if exp is None else 'case no longer in the script'}")
            continue
        got = digest(res)
        bad = [k for k in ("cmd", "exit", "stdout", "stderr") if got[k] != exp[k]]
        bad += [f"file {f}" for f in sorted(set(got["files"]) | set(exp["files"]))
                if got["files"].get(f) != exp["files"].get(f)]
        if not bad:
            continue
        differ += 1
        print(f"DIFFERS {name}: {', '.join(bad)}" + (f" (exit {exp['exit']} -> {got['exit']})" if "exit" in bad else ""))
        for k in bad:
            if full and name in full and k in ("stdout", "stderr"):
                show_diff(k, full[name][k], text(res[k]))
            elif full and name in full and k.startswith("file "):
                f = k[5:]
                show_diff(k, full[name]["files"].get(f), text(res["files"].get(f)))
    for f in changed:
        print(f"golden: INPUT {f} CHANGED since record: the comparison proves nothing")
    n = len(set(todo) | set(expected))
    print(f"golden: ran in {time.time() - t0:.1f} s")
    print(f"golden: {n} cases, {n - differ} identical, {differ} differ")
    return 1 if differ or changed else 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mode", choices=("record", "check"))
    ap.add_argument("--pythonpath", metavar="DIR", help="tree to import p3p_classify from (default: as installed)")
    ap.add_argument("--jobs", type=int, default=2, help="cases run in parallel (default 2)")
    ns = ap.parse_args()
    return {"record": record, "check": check}[ns.mode](ns)


if __name__ == "__main__":
    sys.exit(main())
