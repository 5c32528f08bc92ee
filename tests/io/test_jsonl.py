"""The JSON-lines runner: one output line per input line, and no line can stop the batch."""
import json

import pytest

from p3p_classify.errors import InternalError, MAX_MESSAGE, PrecisionError
from p3p_classify.io.jsonl import MAX_NESTING, _lines, exact_value, record
from tests.conftest import run_cli

GOOD = '{"p": 0, "q": "1/2", "r": 0, "a": "1/3", "b": "2/3"}'


def _value(obj):
    return {"value": str(exact_value(obj["v"], "v"))}


def test_every_line_blank_included_is_one_line_and_a_bom_is_skipped():
    data = b"\xef\xbb\xbf" + b'{"v": 1}\n\n   \r\n{"v": 2}\r\n{"v": 3}'
    assert _lines(data) == ['{"v": 1}', "", "   ", '{"v": 2}', '{"v": 3}']
    assert _lines(b"") == [] and _lines(b"\n") == [""] and _lines(b"a\n") == ["a"]
    assert record("", ("v",), _value)["error"] == "blank line"


def test_batch_output_line_k_answers_input_line_k():
    lines = [GOOD.replace("}", ', "id": 0}'), "", GOOD.replace("}", ', "id": 2}'), "  ", "{", GOOD.replace("}", ', "id": 5}')]
    data = "\ufeff" + "\n".join(lines) + "\n"                 # a BOM rejected the first line
    for workers in ("1", "2"):
        out = run_cli("batch", "-", "--workers", workers, stdin=data)
        assert out.returncode == 0, out.stderr
        rows = [json.loads(ln) for ln in out.stdout.splitlines()]
        assert len(rows) == 6
        assert [r.get("id") for r in rows] == [0, None, 2, None, None, 5]
        assert rows[0]["error"] is None and rows[1]["error"] == rows[3]["error"] == "blank line"
        assert "not JSON" in rows[4]["error"]
        assert "6 lines, 3 solved, 3 with errors" in out.stderr


def test_failed_lines_carry_every_result_key():
    out = run_cli("batch", "-", stdin=GOOD + '\n{"p": 1, "id": "x"}\nnot json\n')
    rows = [json.loads(ln) for ln in out.stdout.splitlines()]
    assert set(rows[1]) == set(rows[0]) | {"id"} and set(rows[2]) == set(rows[0])
    assert rows[1]["components"] is None and rows[1]["solutions"] is None and rows[1]["id"] == "x"


@pytest.mark.parametrize("depth", [MAX_NESTING, MAX_NESTING + 1, 330, 5000])
def test_deep_nesting_is_one_bad_line(depth):
    inner = depth - 1                              # the line's object is level 1
    lines = ['{"id": %s}' % ("[" * inner + "]" * inner), GOOD]
    out = [record(ln, ("p", "q", "r", "a", "b"), lambda obj: {"ok": True}) for ln in lines]
    if depth <= MAX_NESTING:
        assert out[0]["error"] is None
        assert json.loads(json.dumps(out[0]))["id"] is not None
    else:
        assert "nested too deeply" in out[0]["error"]
    assert out[1]["error"] is None


def test_deep_nesting_does_not_stop_the_batch():
    bad = GOOD[:-1] + ', "x": ' + '{"k": ' * 330 + "1" + "}" * 330 + "}"
    out = run_cli("batch", "-", "--workers", "2", stdin="\n".join([bad, GOOD, bad, GOOD]) + "\n")
    assert out.returncode == 0 and "Traceback" not in out.stderr
    rows = [json.loads(ln) for ln in out.stdout.splitlines()]
    assert [r["error"] is None for r in rows] == [False, True, False, True]


def test_nan_in_an_echoed_key_never_reaches_the_output():
    row = record('{"v": 1, "id": NaN, "w": [Infinity], "k": 3}', ("v",), _value)
    text = json.dumps(row, allow_nan=False)           # valid JSON
    assert "NaN" not in text.replace('"id', "").split("error")[0]
    assert "id, w: NaN and Infinity are not JSON" in row["error"] and row["k"] == 3 and "id" not in row
    assert record('{"v": NaN}', ("v",), _value)["error"] == "v: not a finite number: NaN"


def test_messages_are_capped_and_internal_failures_marked():
    def boom(obj):
        raise ZeroDivisionError("x" * 500_000)
    row = record('{"v": 1}', ("v",), boom)
    assert row["error"].startswith("internal error (a bug, please report): ZeroDivisionError: ")
    assert len(row["error"]) <= MAX_MESSAGE + 50 and "characters elided" in row["error"]

    def internal(obj):
        raise InternalError("two routes disagree")
    assert record('{"v": 1}', ("v",), internal)["error"] == \
        "internal error (a bug, please report): two routes disagree"

    def capped(obj):
        raise PrecisionError("could not separate")
    assert record('{"v": 1}', ("v",), capped)["error"] == "precision limit reached: could not separate"
    long_text = record('{"v": "%s"}' % ("9" * 500_000 + "x"), ("v",), _value)["error"]
    assert len(long_text) < 400 and "too many digits" in long_text


def test_batch_counts_internal_errors_in_its_summary(tmp_path, capsys):
    from types import SimpleNamespace
    from p3p_classify.io.jsonl import run
    src = tmp_path / "in.jsonl"
    src.write_text('{"v": 1}\n{"v": 2}\n')

    def compute(obj):                   # line 2 hits a bug
        return {"value": str(exact_value(obj["v"], "v"))} if str(obj["v"]) == "1" else 1 / 0

    ns = SimpleNamespace(input=str(src), output=str(tmp_path / "out.jsonl"), workers=1, progress="never")
    assert run(ns, lambda line: record(line, ("v",), compute), (), "demo") == 0
    assert "demo: 2 lines, 1 solved, 1 with errors (1 internal: a bug, please report)" in capsys.readouterr().err
    rows = [json.loads(ln) for ln in (tmp_path / "out.jsonl").read_text().splitlines()]
    assert rows[1]["error"].startswith("internal error (a bug, please report): ZeroDivisionError")
