#!/usr/bin/env python3
"""One-off: write the golden set's stored inputs beside golden.py (already done; do not rerun casually).

  python3 make_inputs.py DIR     # DIR: the tree the golden set is recorded from (has strata.SAMPLERS)

params.jsonl: 12 points of every strata.SAMPLERS stratum (seeded), special points (zeros, a=1, b=1,
a+b=1, p=q=r, curves), JSON-number forms and bad lines; scenes.jsonl: the outputs of golden.py's
``generate`` cases, concatenated; scenes_bad.jsonl: odd and bad scenes.  Rerunning it changes the
inputs, so the manifest must then be recorded again from the old tree.
"""
import json
import random
import sys
from pathlib import Path

from golden import HERE, cases, environment, run_all

BAD_PARAMS = [b'{"p": 1, "q": 1, "r": 1, "a": 1}', b'{}', b'{"p": "x", "q": 1, "r": 1, "a": 1, "b": 1}',
              b'{"p": null, "q": 1, "r": 1, "a": 1, "b": 1}', b'{"p": true, "q": 1, "r": 1, "a": 1, "b": 1}',
              b'{"p": [1], "q": 1, "r": 1, "a": 1, "b": 1}', b'{"p": "1/0", "q": 1, "r": 1, "a": 1, "b": 1}',
              b'{"p": 1, "q": 1, "r": 1, "a": 1, "b": "0/0"}', b'', b'   ', b'not json', b'[1, 2]', b'42',
              b'{"p": NaN, "q": 1, "r": 1, "a": 1, "b": 1}', b'{"p": -Infinity, "q": 1, "r": 1, "a": 1, "b": 1}',
              b'{"p": 1, "p": 2, "q": 1, "r": 1, "a": 1, "b": 1}', b'{"p": 1, "q": 1, "r": 1, "a": 1, "b": 2, "solutions": 3}',
              b'{"p": "\xff", "q": 1, "r": 1, "a": 1, "b": 1}', b'{"p": 1, "q": 1, "r": 1, "a": 1, "b": 3}\r',
              b'{"p": 1e400, "q": 1, "r": 1, "a": 1, "b": 1}']
SPECIAL_PARAMS = ["0 0 0 0 0", "1 1 1 1 1", "-1 -1 -1 1 1", "2 2 2 1 1", "-2 -2 -2 1 1", "1/2 1/2 1/2 1/3 2/3",
                  "-3/2 -3/2 -3/2 2 5", "0 0 0 1 1", "2 2 2 0 0", "0 1/2 0 1/3 2/3", "1/3 2/5 -1/7 1 3/4",
                  "1/3 2/5 -1/7 6/5 1", "1/3 2/5 -1/7 1/4 3/4", "1/3 2/5 -1/7 1 0", "1/3 2/5 -1/7 0 1",
                  "1/3 2/5 -1/7 1 1", "5/2 5/2 5/2 7/3 -4/3", "0 0 0 0 1", "1 0 0 0 0", "-2 2 -2 1 0",
                  "123456789/987654321 -987654321/123456789 31415926/10000000 271828/100000 1/1000000007"]
NUMBER_PARAMS = ['{"p": 0.5, "q": 0.25, "r": -0.125, "a": 1.5, "b": 0.75, "id": 1}',
                 '{"p": 1e-3, "q": 2, "r": -1, "a": 3, "b": 1E2, "id": 1e400}',
                 '{"p": "1/2", "q": " -3/7 ", "r": "0.125", "a": 1, "b": 2, "note": {"x": [1, 2.5]}}']
BAD_SCENES = ['{"id": "rationalised", "world": [[0,0,0],[1,0,0],[0,1,0]], "bearings": [[0,0,1],[1,0,4],[0,1,4]]}',
              '{"world": [[0,0,0],[1,0,0],[0,1,0],[1,1,1]], "pixels": [[320,240],[480,240],[320,400],[470,390]],'
              ' "K": [[800,0,320],[0,800,240],[0,0,1]]}',
              '{"world": [[0,0,5],[1,0,5],[0,1,5]], "bearings": [[0.0,0.0,1.0],[0.196,0,0.98],[0,0.196,0.98]]}',
              '{"bearings": [[0,0,1]]}', '{"world": 3, "bearings": [[0,0,1]]}',
              '{"world": [[0,0,0],[1,0,0]], "bearings": [[0,0,1],[1,0,1]]}',
              '{"world": [[0,0,0],[1,0,0],[0,1,0]], "bearings": [[0,0,"1/0"],[1,0,1],[0,1,1]]}',
              '{"world": [[0,0,0],[1,0,0],[2,0,0]], "bearings": [[0,0,1],[1,0,1],[2,0,1]]}',
              '{"world": [[0,0,0],[1,0,0],[0,1,0]], "bearings": [[0,0,0],[1,0,1],[0,1,1]]}',
              '{"world": [[0,0,0],[1,0,0],[0,1,0]], "pixels": [[1,2],[3,4],[5,6]]}',
              '{"world": [[0,0,0],[1,0,0],[0,1,0]], "bearings": [[0,0,1],[0,0,2],[0,1,1]]}', '', 'not json', '[]']


def main(pythonpath: str, jobs: int = 2) -> int:
    sys.path.insert(0, str(Path(pythonpath).resolve()))
    from p3p_classify.strata import SAMPLERS
    strata = []
    for i, (name, sample) in enumerate(SAMPLERS.items()):
        rng = random.Random(1000 + i)
        strata += [json.dumps({"id": f"{name} #{j}", **dict(zip("pqrab", map(str, sample(rng))))}).encode()
                   for j in range(12)]
    special = [json.dumps({"id": f"special {pt}", **dict(zip("pqrab", pt.split()))}).encode() for pt in SPECIAL_PARAMS]
    mid = len(strata) // 2
    lines = strata[:mid] + special + [s.encode() for s in NUMBER_PARAMS] + BAD_PARAMS + strata[mid:]
    (HERE / "params.jsonl").write_bytes(b"\n".join(lines) + b"\n")
    env = environment(pythonpath)
    gen = {n: a for n, a in cases().items() if n.startswith("generate-") and "20" in a}
    scenes = b"".join(r["files"]["out.jsonl"] or b"" for r in run_all(gen, env, jobs).values())
    (HERE / "scenes.jsonl").write_bytes(scenes)
    (HERE / "scenes_bad.jsonl").write_text("\n".join(BAD_SCENES) + "\n", encoding="utf-8")
    n_scenes = scenes.count(b"\n")
    print(f"golden: wrote {len(lines)} parameter lines, {n_scenes} scenes, {len(BAD_SCENES)} odd scenes")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
