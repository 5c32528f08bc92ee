#!/usr/bin/env python3
"""Compare ``batch`` of this tree (fast lane) with a reference tree's ``batch``, byte for byte.

    python3 scripts/compare_lane.py --reference /work/main [--generic 100000] [--stratum 3000] [--bad 3000]

Three input files (written to a temporary folder, or kept with ``--keep DIR``):

* generic: the parameters of ``generate --kind generic`` scenes (``--unique`` distinct ones), each line
  spelled at random -- fractions reduced or not, decimals and exponents (as JSON numbers or strings)
  where the value has them, spaces, key orders, ids of every JSON type (big, exotic, nested), no id;
* strata: ``--stratum`` lines of every stratum of :data:`p3p_classify.research.strata.SAMPLERS`;
* bad: lines that must fail or take the general path: duplicate, missing and extra keys, NaN,
  booleans, null, nesting, BOM, bytes that are not UTF-8, blank lines, broken JSON, zero denominators,
  huge numbers, escapes, clashing keys.

Both trees run ``p3p-classify batch FILE`` (and ``--workers 2`` on the generic file); each output
must be the same bytes.  Not a pytest file (it takes minutes); the property tests are test_lane.py.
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

KEYS = ("p", "q", "r", "a", "b")
IDS = ["0", "-0", "1e400", "-1e-400", "1.0", "-0.0", "1E5", "0.1", "2.5e-3", "1" * 4500, "12345678901234567890.5",
       "true", "false", "null", "[]", "[1, 2]", '{"k": [1, {"m": null}]}', '"\\u00e9"', '"a\\"b"', '"\u00e9\u2028x"',
       '""', '"x y"', '"7"', "NaN", "-Infinity", "3.141592653589793", "1e-7", "123456789012345678901234567890"]


def _decimal(num: int, den: int) -> str | None:
    for k in range(0, 12):
        if (10 ** k) % den == 0:
            scaled = str(abs(num) * (10 ** k // den)).rjust(k + 1, "0")
            text = scaled[:len(scaled) - k] + ("." + scaled[len(scaled) - k:] if k else "")
            return ("-" if num < 0 else "") + text
    return None


def spell(value: str, rng: random.Random) -> str:
    """A random JSON text for the rational ``value`` ("n/d" or "n")."""
    num, _, den = value.partition("/")
    num, den = int(num), int(den or 1)
    options = [json.dumps(value), f'"{num}/{den}"', f'"{3 * num}/{3 * den}"', f'" {num} / {den}"', f'"{-num}/-{den}"']
    dec = _decimal(num, den)
    if dec is not None:
        options += [dec, json.dumps(dec), dec + ("0" if "." in dec else ".0"), dec + "e0", dec + "E-0"]
    if den == 1:
        options += [str(num), f"{num}0e-1"]
    return rng.choice(options[:1] * 4 + options)


def line_of(values, rng: random.Random, ident=None) -> str:
    pairs = [(k, spell(v, rng)) for k, v in zip(KEYS, values)]
    roll = rng.random()
    if roll < 0.6:
        pairs.append(("id", str(ident)))
    elif roll < 0.9:
        pairs.append(("id", rng.choice(IDS + [json.dumps(f"scene-{ident}")])))
    if rng.random() < 0.3:
        rng.shuffle(pairs)
    sep = rng.choice([(", ", ": "), (",", ":"), (" ,", " : "), ("\t,", ":\t")]) if rng.random() < 0.2 else (", ", ": ")
    return "{" + sep[0].join(json.dumps(k) + sep[1] + v for k, v in pairs) + "}"


def generic_lines(n: int, unique: int, rng: random.Random) -> list[str]:
    from p3p_classify.geometry.generator import generate
    gen = random.Random(rng.random())
    points = [tuple(generate("generic", gen)["truth"]["params"][k] for k in KEYS) for _ in range(unique)]
    return [line_of(points[i % unique], rng, i) for i in range(n)]


def strata_lines(per: int, rng: random.Random) -> list[str]:
    from p3p_classify.research.strata import SAMPLERS
    out = []
    for name in sorted(SAMPLERS):
        for _ in range(per):
            out.append(line_of([str(v) for v in SAMPLERS[name](rng)], rng, f"{len(out)}"))
    return out


def bad_lines(n: int, rng: random.Random, good: list[str]) -> list[bytes]:
    def mutate(line: str) -> bytes:
        kind = rng.randrange(16)
        if kind == 0:
            return line.replace('"q"', '"p"', 1).encode()
        if kind == 1:
            return line.replace('"b"', '"x"', 1).encode()
        if kind == 2:
            return line.replace("}", ', "q": "1/2"}', 1).encode()
        if kind == 3:
            return (line[:-1] + ', "error": 1, "n_real": [2]}').encode()
        if kind == 4:
            return (line[:-1] + ', "id": NaN}').encode()
        if kind == 5:
            return rng.choice(["", "   ", "\t", "{}", "[]", "null", "1", '"x"', "{", '{"p": }']).encode()
        if kind == 6:
            return ("\ufeff" + line).encode()
        if kind == 7:
            return line.encode()[:rng.randrange(1, len(line))] + b"\xff\xfe" + line.encode()[-3:]
        if kind == 8:
            return line.replace('"a": ', '"a": true, "A": ', 1).encode()
        if kind == 9:
            k = rng.choice(KEYS)
            return json.dumps({**{key: "1/3" for key in KEYS}, k: rng.choice(["1/0", "1e99999", "NaN", "", "0x10",
                                                                             "1_000", "\u0661", "inf", None, [1]])}).encode()
        if kind == 10:
            return (line[:-1] + ', "deep": ' + "[" * 120 + "]" * 120 + "}").encode()
        if kind == 11:
            return line.replace('"r"', '"\\u0072"', 1).encode()
        if kind == 12:
            return (line + rng.choice([" x", "}", ",", " {}"])).encode()
        if kind == 13:
            return json.dumps({k: "9" * 1200 + "/7" for k in KEYS}).encode()
        if kind == 14:
            return line.replace('"p": ', '"p": Infinity, "P": ', 1).encode()
        return (line[:-1] + ', "id": ' + "1" * 5000 + "}").encode()
    def pick() -> str:          # half of them in json.dumps's spelling, where every mutation applies
        line = rng.choice(good)
        try:
            return json.dumps(json.loads(line)) if rng.random() < 0.5 else line
        except ValueError:      # an id of more digits than Python's int() reads
            return line
    return [mutate(pick()) for _ in range(n)]


def run(tree: str, path: str, out: str, workers: int = 1) -> dict:
    env = {**os.environ, "PYTHONPATH": tree}
    code = ("import json, resource, sys, time\nfrom p3p_classify.cli.app import main\nt = time.perf_counter()\n"
            "c = main(sys.argv[1:])\nme, kids = resource.getrusage(resource.RUSAGE_SELF), "
            "resource.getrusage(resource.RUSAGE_CHILDREN)\nprint(json.dumps({'code': c, 'cpu': me.ru_utime + "
            "me.ru_stime + kids.ru_utime + kids.ru_stime}), file=sys.stderr)")
    p = subprocess.run([sys.executable, "-c", code, "batch", path, "-o", out, "--workers", str(workers)],
                       env=env, capture_output=True, text=True, check=False, cwd=tempfile.gettempdir())
    info = json.loads(p.stderr.strip().splitlines()[-1])
    info["summary"] = p.stderr.strip().splitlines()[-2] if len(p.stderr.strip().splitlines()) > 1 else ""
    return info


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--reference", required=True, help="the reference tree (its batch is the general path)")
    ap.add_argument("--generic", type=int, default=100_000)
    ap.add_argument("--unique", type=int, default=3000)
    ap.add_argument("--stratum", type=int, default=3000)
    ap.add_argument("--bad", type=int, default=3000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--keep", metavar="DIR", help="keep the inputs and outputs here")
    ns = ap.parse_args(argv)
    rng = random.Random(ns.seed)
    folder = ns.keep or tempfile.mkdtemp(prefix="lane-compare-")      # left for a look when a file differs
    os.makedirs(folder, exist_ok=True)
    generic = generic_lines(ns.generic, ns.unique, rng)
    files = {"generic": [ln.encode() for ln in generic], "strata": [ln.encode() for ln in strata_lines(ns.stratum, rng)],
             "bad": bad_lines(ns.bad, rng, generic[:2000])}
    failed = 0
    for name, lines in files.items():
        path = os.path.join(folder, f"{name}.jsonl")
        with open(path, "wb") as fh:
            fh.write(b"\n".join(lines) + b"\n")
        for workers in ((1, 2) if name == "generic" else (1,)):
            t = time.time()
            ref = run(ns.reference, path, os.path.join(folder, f"{name}.ref.{workers}.out"), workers)
            new = run(ROOT, path, os.path.join(folder, f"{name}.new.{workers}.out"), workers)
            same = open(os.path.join(folder, f"{name}.ref.{workers}.out"), "rb").read() == \
                open(os.path.join(folder, f"{name}.new.{workers}.out"), "rb").read()
            failed += not same or ref["code"] != new["code"] or ref["summary"] != new["summary"]
            print(f"{name:8s} {len(lines):>7} lines  --workers {workers}: same bytes {'yes' if same else 'NO'}; "
                  f"exit {ref['code']}/{new['code']}; CPU {ref['cpu']:.1f} s -> {new['cpu']:.1f} s "
                  f"({time.time() - t:.0f} s wall); {new['summary']}", flush=True)
    if ns.keep:
        print(f"inputs and outputs in {folder}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
