"""The fast lane of ``pose-batch`` (cli.geometry.pose_fast) against the general path (cli.geometry.pose_line).

Every comparison is on the bytes the runner writes (``_run_chunk``): the lane's line must be the
general path's line, whatever the input and options; and the lane must really be taken on the lines
``generate`` writes.  Lines are generated scenes of every kind, spelled and mutated at random.
"""
import json
import random

import pytest
from flint import fmpq
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from p3p_classify.cli import geometry
from p3p_classify.cli.geometry import LANE_KEYS, SCENE_KEYS, pose_fast, pose_line
from p3p_classify.geometry.generator import KINDS, generate
from p3p_classify.io import lane
from p3p_classify.io.jsonl import _dump, _parse, echo
from p3p_classify.io.runner import _run_chunk

from .test_lane import _IDS, _SPACE, _spellings

_RNG = random.Random(12)
#: two generated scenes of every kind, as ``generate`` writes them (with an id)
RECORDS = [{"id": i, **generate(kind, _RNG)} for i, kind in enumerate(k for k in KINDS for _ in range(2))]


def _bytes(fn, line: str, options=(30, False, False, False)) -> str:
    text, _errors = _run_chunk((fn, options, 0, [line]))
    return text


def _same(line: str, options=(30, False, False, False)) -> None:
    assert _bytes(pose_fast, line, options) == _bytes(pose_line, line, options), line


def _cell(v: str, draw) -> str:
    """A JSON text for the exact value of the string v (a generated cell): its own spelling mostly."""
    if draw(st.integers(0, 3)):
        return json.dumps(v)
    value = fmpq(v)
    den = int(value.q)
    while den % 10 == 0:
        den //= 10
    while den % 2 == 0:
        den //= 2
    while den % 5 == 0:
        den //= 5
    if den == 1:                                  # a finite decimal: every spelling (_spellings needs one)
        return draw(st.sampled_from(_spellings(value)))
    num, den = int(value.p), int(value.q)
    return draw(st.sampled_from([f'"{num}/{den}"', f'"{2 * num}/{2 * den}"', f'" {num} / {den} "', f'"{-num}/-{den}"']))


@st.composite
def lines(draw):
    rec = dict(draw(st.sampled_from(RECORDS)))
    if draw(st.booleans()):
        rec["world"], rec["bearings"] = rec["world"][:3], rec["bearings"][:3]
    texts = {k: json.dumps(v) for k, v in rec.items()}
    for k in LANE_KEYS:
        if draw(st.integers(0, 2)) == 0:          # cells spelled otherwise (numbers, decimals, spaces)
            texts[k] = "[" + ", ".join("[" + ", ".join(_cell(c, draw) for c in row) + "]" for row in rec[k]) + "]"
    shape = draw(st.sampled_from(["plain"] * 8 + [
        "duplicate", "extra", "missing", "null", "pixels", "clash", "truth compact", "truth duplicate",
        "truth nan", "truth float", "truth unicode", "truth deep", "truth escape", "not a list", "row",
        "bad cell", "zero bearing", "no id", "garbage", "bom", "minus zero", "big int"]))
    pairs = list(texts.items())
    if shape == "duplicate":
        k, v = draw(st.sampled_from(pairs))
        pairs.insert(draw(st.integers(0, len(pairs))), (k, draw(st.sampled_from([v, "1", "[]", texts["world"]]))))
    elif shape == "extra":
        pairs.insert(draw(st.integers(0, len(pairs))), (draw(st.sampled_from(["x", "note", "ID", "meta"])),
                                                        draw(_IDS)))
    elif shape == "missing":
        pairs = [p for p in pairs if p[0] != draw(st.sampled_from(LANE_KEYS))]
    elif shape == "null":
        pairs = [(k, "null" if k == draw(st.sampled_from(LANE_KEYS)) else v) for k, v in pairs]
    elif shape == "pixels":
        pairs.append((draw(st.sampled_from(["pixels", "K"])), draw(st.sampled_from(["null", "[[1, 2]]", "[]"]))))
    elif shape == "clash":
        pairs.insert(draw(st.integers(0, len(pairs))),
                     (draw(st.sampled_from(["poses", "selected", "error", "params", "flags", "infinite"])),
                      draw(_IDS)))
    elif shape.startswith("truth"):
        t = rec["truth"]
        text = {"truth compact": lambda: json.dumps(t, separators=(",", ":")),
                "truth duplicate": lambda: texts["truth"][:-1] + ', "t": [1]}',
                "truth nan": lambda: texts["truth"][:-1] + ', "z": NaN}',
                "truth float": lambda: texts["truth"][:-1] + f', "z": {draw(st.sampled_from(["0.5", "1e3", "1.0"]))}}}',
                "truth unicode": lambda: json.dumps({**t, "z": "\u00e9"}, ensure_ascii=False),
                "truth escape": lambda: texts["truth"][:-1] + ', "z": "a\\"b"}'}
        if shape == "truth deep":
            depth = draw(st.sampled_from([97, 98, 99, 100, 120]))
            value = "[" * depth + "1" + "]" * depth
        else:
            value = text[shape]()
        pairs = [(k, value if k == "truth" else v) for k, v in pairs]
    elif shape == "not a list":
        pairs = [(k, '"1/2"' if k == "world" else v) for k, v in pairs]
    elif shape == "row":
        pairs = [(k, texts["bearings"].replace("[", "", 2).replace("]", "", 1) if k == "bearings" else v)
                 for k, v in pairs]
    elif shape == "bad cell":
        bad = draw(st.sampled_from(['"1/0"', "NaN", "true", "null", '"x"', "1e400", '"1/2/3"', "[1]"]))
        pairs = [(k, texts["world"].replace(json.dumps(rec["world"][0][0]), bad, 1) if k == "world" else v)
                 for k, v in pairs]
    elif shape == "zero bearing":
        pairs = [(k, '[[0, 0, 0]' + texts["bearings"][texts["bearings"].index("]") + 1:] if k == "bearings" else v)
                 for k, v in pairs]
    elif shape == "no id":
        pairs = [p for p in pairs if p[0] != "id"]
    elif shape == "minus zero":
        pairs = [(k, "-0" if k == "id" else v) for k, v in pairs]
    elif shape == "big int":
        pairs = [(k, "7" * draw(st.sampled_from([3999, 4000, 4300, 4301])) if k == "id" else v) for k, v in pairs]
    if draw(st.booleans()):
        pairs = draw(st.permutations(pairs))
    if draw(st.integers(0, 3)) == 0:              # other spacing at the top level
        sp = [draw(_SPACE) for _ in range(4 * len(pairs) + 2)]
        body = ",".join(f"{sp[4 * i]}{json.dumps(k)}{sp[4 * i + 1]}:{sp[4 * i + 2]}{v}{sp[4 * i + 3]}"
                        for i, (k, v) in enumerate(pairs))
        line = sp[-2] + "{" + body + "}" + sp[-1]
    else:
        line = "{" + ", ".join(f"{json.dumps(k)}: {v}" for k, v in pairs) + "}"
    if shape == "garbage":
        line += draw(st.sampled_from(["x", "}", ",", " 1", "{}"]))
    elif shape == "bom":
        line = "\ufeff" + line
    return line


_OPTIONS = st.tuples(st.sampled_from([30, 30, 1, 7, 200]), st.booleans(), st.booleans(), st.booleans())


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(lines())
def test_the_lane_writes_the_general_paths_bytes_on_random_lines(line):
    _same(line)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(lines(), _OPTIONS)
def test_the_lane_writes_the_general_paths_bytes_with_every_option(line, options):
    _same(line, options)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(lines())
def test_parse_raw_is_the_general_parse_or_none(line):
    got = lane.parse_raw(line, SCENE_KEYS, LANE_KEYS)
    if got is None:
        return
    obj, texts = got
    ref = _parse(line)
    assert list(obj) == list(ref) and set(LANE_KEYS) <= set(obj)
    for k in obj:
        if k in SCENE_KEYS:
            assert obj[k] == ref[k] and repr(obj[k]) == repr(ref[k])        # the same tokens, types too
            try:
                rows = geometry._lane_rows(obj[k], k, False)
            except Exception:                                     # the general path says why
                rows = None
            if rows is not None:
                assert rows == geometry._exact_rows(ref[k], k)
        else:
            assert texts[k] == _dump(echo(ref[k])), k      # what the general path writes for the key


def test_the_lane_is_taken_on_generated_lines_of_every_kind():
    for rec in RECORDS:
        line = json.dumps(rec)
        for options in ((30, False, False, False), (7, True, True, True)):
            got = pose_fast(line, *options)
            assert type(got) is str, rec["kind"]
            assert got + "\n" == _bytes(pose_line, line, options)


def test_doubtful_lines_are_not_taken():
    line = json.dumps(RECORDS[0])
    for doubtful in (line.replace('"kind"', '"world"'), line.replace('"truth": {', '"truth": {"t": 1, '),
                     line.replace('"id": 0', '"id": 0.5'), line.replace('"id": 0', '"id": NaN'),
                     line.replace('"id": 0', '"id": "\\u00e9"'), "\ufeff" + line, line[:-1], line + "x"):
        assert lane.parse_raw(doubtful, SCENE_KEYS, LANE_KEYS) is None, doubtful
        _same(doubtful)


def test_a_lane_that_differs_from_the_general_path_is_not_used(monkeypatch):
    line = json.dumps(RECORDS[0])
    monkeypatch.setattr(lane, "_CHECKED", {})
    monkeypatch.setattr(geometry, "echo_text", lambda obj, keys, raw: "{" + "".join(f'"{k}": 0, ' for k in raw))
    assert type(pose_fast(line)) is dict                      # the general path's object, from the first line
    assert lane._CHECKED == {("pose-batch", 30, False, False, False): False}
    assert type(pose_fast(json.dumps(RECORDS[1]))) is dict    # and on every later line
    _same(line)


@pytest.mark.parametrize("kind", KINDS)
def test_every_kind_gives_the_general_paths_bytes(kind):
    rng = random.Random(9)
    for i in range(3):
        line = json.dumps({"id": i, **generate(kind, rng)})
        _same(line)
        _same(line, (12, True, True, False))
