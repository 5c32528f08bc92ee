#!/usr/bin/env python3
"""Compare ``pose-batch`` of this tree (fast lane) with a reference tree's ``pose-batch``, byte for byte.

    python3 scripts/compare_pose_lane.py --reference /work/main [--lines 2000] [--unique 150] [--keep DIR]

Input files (written to a temporary folder, or kept with ``--keep DIR``):

* one per generator kind: ``--lines`` lines cycled from ``--unique`` scenes of ``generate --kind K``
  (three or four points), most as ``generate`` writes them, the others re-spelled at random: cells as
  JSON numbers, unreduced fractions, decimals, spaces; ids of every JSON type; extra keys; other
  spacing; keys reordered;
* bad: lines that must fail or take the general path: duplicate keys (also inside ``truth``),
  missing or null world/bearings, pixels/K, clashing keys, NaN, floats and non-ASCII text in echoed
  keys, deep nesting, bad cells, bytes that are not UTF-8, blank lines, broken JSON.

Both trees run ``p3p-classify pose-batch FILE`` with each option set of :data:`OPTIONS` (and
``--workers 2`` once); each output must be the same bytes.  Not a pytest file (it takes minutes);
the property tests are test_lane_pose.py.
"""
from __future__ import annotations

import argparse
import json
import os
import random
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

OPTIONS = ([], ["--exact"], ["--echo-input"], ["--digits", "7"], ["--digits", "200"], ["--numbers", "binary"],
           ["--exact", "--echo-input", "--digits", "12"])
IDS = ["0", "-0", "1e400", "1.0", "0.1", "1" * 4500, "true", "null", "[]", "[1, 2]", '{"k": [1, {"m": null}]}',
       '"\\u00e9"', '"a\\"b"', '"\u00e9x"', '""', '"7"', "NaN", "12345678901234567890123"]
MAIN = "import sys; from p3p_classify.cli.app import main; sys.exit(main(sys.argv[1:]))"


def _spell(cell: str, rng: random.Random) -> str:
    from flint import fmpq
    v = fmpq(cell)
    num, den = int(v.p), int(v.q)
    choice = rng.randrange(6)
    if choice == 0 and den == 1:
        return str(num)                                   # a JSON number
    if choice == 1:
        return f'"{2 * num}/{2 * den}"'
    if choice == 2:
        return f'" {num} / {den} "'
    if choice == 3 and den in (1, 2, 4, 5, 8, 10):
        return repr(num / den)                            # a decimal JSON number (exact: den divides 10^k)
    return json.dumps(cell)


def _line(rec: dict, i: int, rng: random.Random) -> str:
    rec = {**rec, "id": i}
    if rng.random() < 0.7:
        return json.dumps(rec)                            # as generate writes it
    texts = {k: json.dumps(v) for k, v in rec.items()}
    for k in ("world", "bearings"):
        if rng.random() < 0.5:
            texts[k] = "[" + ", ".join("[" + ", ".join(_spell(c, rng) for c in row) + "]" for row in rec[k]) + "]"
    if rng.random() < 0.3:
        texts["id"] = rng.choice(IDS)
    if rng.random() < 0.2:
        texts[rng.choice(["note", "x", "meta"])] = rng.choice(IDS)
    pairs = list(texts.items())
    if rng.random() < 0.2:
        rng.shuffle(pairs)
    sep, colon = (", ", ": ") if rng.random() < 0.8 else rng.choice([(",", ":"), (" , ", " : "), (",\t", ":")])
    return "{" + sep.join(f"{json.dumps(k)}{colon}{v}" for k, v in pairs) + "}"


def kind_files(tmp: str, n: int, unique: int, seed: int) -> dict:
    from p3p_classify.geometry.generator import KINDS, generate
    rng = random.Random(seed)
    paths = {}
    for kind in KINDS:
        recs = [generate(kind, rng) for _ in range(unique)]
        for rec in recs[::3]:                             # every third scene with three points
            rec["world"], rec["bearings"] = rec["world"][:3], rec["bearings"][:3]
        path = os.path.join(tmp, f"kind-{KINDS.index(kind)}.jsonl")
        with open(path, "w") as fh:
            for i in range(n):
                fh.write(_line(recs[i % unique], i, rng) + "\n")
        paths[kind] = path
    return paths


def bad_file(tmp: str, n: int, seed: int) -> str:
    from p3p_classify.geometry.generator import generate
    rng = random.Random(seed)
    recs = [{"id": i, **generate("generic", rng)} for i in range(20)]
    out = []
    for _ in range(n):
        rec = rng.choice(recs)
        line = json.dumps(rec)
        t = json.dumps(rec["truth"])
        depth = rng.choice([98, 99, 100, 101])
        mutations = [
            line.replace('"kind"', '"world"'), line.replace('"kind"', '"id"'),
            line.replace('"truth": {', '"truth": {"t": 1, '), line.replace(t, t[:-1] + ', "z": NaN}'),
            line.replace(t, t[:-1] + ', "z": 0.5}'), line.replace(t, json.dumps(rec["truth"], separators=(",", ":"))),
            line.replace(t, json.dumps({**rec["truth"], "z": "\u00e9"}, ensure_ascii=False)),
            line.replace(t, "[" * depth + "1" + "]" * depth),
            line.replace('"world": ', '"pixels": [[1, 2]], "world": '), line.replace('"bearings": ', '"K": null, "bearings": '),
            line.replace('"bearings": [', '"bearings": null, "x": ['), line.replace('"world": [', '"world": "1/2", "y": ['),
            line.replace('"kind"', '"poses"'), line.replace('"kind"', '"error"'), line.replace('"kind"', '"selected"'),
            line.replace(json.dumps(rec["world"][0][0]), rng.choice(['"1/0"', "NaN", "true", "null", "[1]", '"x"', "1e400"]), 1),
            line.replace(json.dumps(rec["bearings"][1]), "[0, 0, 0]"), line.replace(json.dumps(rec["world"][1]),
                                                                                    json.dumps(rec["world"][0])),
            line[:-1], line + "}", "", "   ", "[]", "null", '"x"', "\ufeff" + line, line.replace('"id": ', '"id": -0, "i": '),
            line.replace('"world": [[', '"world": [[[1], '), line.replace('"world": [[', '"world": [1, ['),
        ]
        out.append(rng.choice(mutations))
    path = os.path.join(tmp, "bad.jsonl")
    with open(path, "wb") as fh:
        for ln in out:
            fh.write(ln.encode("utf-8") + b"\n")
        fh.write(b'{"id": 1, "world": "\xff"}\n\xfe\n\r\n')
    return path


def run(tree: str, args: list) -> tuple[bytes, bytes, int]:
    env = {**os.environ, "PYTHONPATH": tree}
    done = subprocess.run([sys.executable, "-c", MAIN, "pose-batch", *args], capture_output=True, env=env,
                          cwd=tree, check=False)
    return done.stdout, done.stderr, done.returncode


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--reference", required=True, help="the tree whose pose-batch is the reference")
    ap.add_argument("--lines", type=int, default=2000)
    ap.add_argument("--unique", type=int, default=150)
    ap.add_argument("--bad", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=4)
    ap.add_argument("--keep", default=None, help="write the inputs here and keep them")
    ns = ap.parse_args(argv)
    tmp = ns.keep or tempfile.mkdtemp()
    os.makedirs(tmp, exist_ok=True)
    files = {**kind_files(tmp, ns.lines, ns.unique, ns.seed), "bad": bad_file(tmp, ns.bad, ns.seed)}
    failures = 0
    for name, path in files.items():
        for opts in OPTIONS + ((["--workers", "2"],) if name in ("generic", "bad") else ()):
            t = time.time()
            mine, ref = run(ROOT, [path, *opts]), run(ns.reference, [path, *opts])
            same = mine == ref
            failures += not same
            print(f"{name:22s} {' '.join(opts):38s} {'same bytes' if same else 'DIFFERENT'} "
                  f"({len(mine[0].splitlines())} lines, {time.time() - t:.0f} s)", flush=True)
    print(f"compare_pose_lane: {failures} differing run(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
