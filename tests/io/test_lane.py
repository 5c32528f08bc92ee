"""The fast lane of ``batch`` (p3p_classify.io.lane) against the general path (cli.app.solve_line).

Every comparison is on the bytes the runner writes (``_run_chunk``): the lane's line must be the
general path's line, whatever the input; and the lane must really be taken on plain lines.
"""
import json
import random

import pytest
from flint import fmpq
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from p3p_classify.cli.app import KEYS, batch_line, solve_line
from p3p_classify.io import lane
from p3p_classify.io.jsonl import _parse, exact_value
from p3p_classify.io.runner import _run_chunk
from p3p_classify.research.strata import SAMPLERS

# generic points (the fast path answers them) with decimal-friendly values, so that every spelling
# of a number -- fraction, decimal, exponent, JSON number -- can be written for them
_DEC = [fmpq(n, d) for d in (1, 2, 4, 5, 8, 10, 16, 20, 25, 40) for n in range(-30, 31)]


def _point(rng: random.Random) -> tuple:
    p, q, r = (rng.choice([v for v in _DEC if -2 < v < 2]) for _ in range(3))
    a, b = (rng.choice([v for v in _DEC if 0 < v < 4]) for _ in range(2))
    return p, q, r, a, b


def _decimal_text(v: fmpq) -> str | None:
    """v as a finite decimal (None when it has none)."""
    num, den = int(v.p), int(v.q)
    k = 0
    while den % 2 == 0 or den % 5 == 0:
        if 10 ** k % den == 0:
            break
        k += 1
    if 10 ** k % den:
        return None
    scaled = abs(num) * (10 ** k // den)
    digits = str(scaled).rjust(k + 1, "0")
    text = digits[:len(digits) - k] + ("." + digits[len(digits) - k:] if k else "")
    return ("-" if num < 0 else "") + text


def _spellings(v: fmpq) -> list[str]:
    """JSON texts (numbers and strings) that all mean v."""
    num, den = int(v.p), int(v.q)
    out = [f'"{num}/{den}"', f'"{2 * num}/{2 * den}"', f'" {num} / {den} "', f'"{-num}/-{den}"']
    if num >= 0:
        out.append(f'"+{num}/{den}"')
    dec = _decimal_text(v)
    if dec is not None:
        out += [dec, f'"{dec}"', f"{dec}0" if "." in dec else f"{dec}.0", f"{dec}e0", f"{dec}E+0",
                f'"{dec}e-0"', dec.replace("0.", "00.", 1) if dec.startswith("0.") else f'"{dec}"']
        if den == 1:
            out += [str(num), f'"{num}"', f"{num * 10}e-1", f"{num}.00E0"]
    return out


_IDS = st.one_of(
    st.integers(-10 ** 30, 10 ** 30).map(str),
    st.sampled_from(["0", "-0", "1e400", "-1e-400", "1.0", "-0.0", "1E5", "0.1", "2.5e-3", "1" * 4500,
                     "12345678901234567890.5", "true", "false", "null", "NaN", "Infinity", "-Infinity",
                     "[]", "[1, 2]", '{"k": 1}', '"\\u00e9"', '"a\\"b"', '"\u00e9\u2028x"', '""', '"x y"']),
    st.text(alphabet=st.characters(blacklist_categories=("Cs",), blacklist_characters='"\\\n'), max_size=12)
    .map(lambda s: '"' + s + '"'),
    st.floats(allow_nan=False, allow_infinity=False).map(repr),
)
_SPACE = st.sampled_from(["", "", "", " ", "  ", "\t", "\r", " \t "])


@st.composite
def lines(draw):
    rng = random.Random(draw(st.integers(0, 2 ** 32)))
    values = _point(rng)
    pairs = [(k, draw(st.sampled_from(_spellings(v)))) for k, v in zip(KEYS, values)]
    if draw(st.booleans()):
        pairs.append(("id", draw(_IDS)))
    shape = draw(st.sampled_from(["plain"] * 6 + ["duplicate", "extra", "missing", "nonfinite", "bool", "null",
                                                  "array", "bom", "garbage", "escaped key", "not object"]))
    if shape == "duplicate":
        k, v = draw(st.sampled_from(pairs))
        pairs.insert(draw(st.integers(0, len(pairs))), (k, draw(st.sampled_from([v, '"1/3"', "2", "NaN"]))))
    elif shape == "extra":
        pairs.insert(draw(st.integers(0, len(pairs))), (draw(st.sampled_from(["x", "error", "n_real", "ID"])),
                                                        draw(_IDS)))
    elif shape == "missing":
        pairs.pop(draw(st.integers(0, 4)))
    elif shape in ("nonfinite", "bool", "null", "array"):
        i = draw(st.integers(0, 4))
        bad = {"nonfinite": draw(st.sampled_from(["NaN", "Infinity", "-Infinity"])), "bool": "true",
               "null": "null", "array": "[1]"}[shape]
        pairs[i] = (pairs[i][0], bad)
    order = draw(st.permutations(pairs))
    key = (lambda k: '"\\u0070"' if k == "p" else json.dumps(k)) if shape == "escaped key" else json.dumps
    sp = [draw(_SPACE) for _ in range(4 * len(order) + 2)]
    body = ",".join(f"{sp[4 * i]}{key(k)}{sp[4 * i + 1]}:{sp[4 * i + 2]}{v}{sp[4 * i + 3]}"
                    for i, (k, v) in enumerate(order))
    text = sp[-2] + "{" + body + "}" + sp[-1]
    if shape == "bom":
        text = "\ufeff" + text
    elif shape == "garbage":
        text += draw(st.sampled_from(["x", "}", ",", " 1", "{}"]))
    elif shape == "not object":
        text = "[" + text + "]"
    return text


def _bytes(fn, line: str, digits: int = 30, exact: bool = False) -> str:
    text, _errors = _run_chunk((fn, (digits, exact), 0, [line]))
    return text


def _same(line: str, digits: int = 30, exact: bool = False) -> None:
    assert _bytes(batch_line, line, digits, exact) == _bytes(solve_line, line, digits, exact), line


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(lines())
def test_the_lane_writes_the_general_paths_bytes_on_random_lines(line):
    _same(line)


@settings(max_examples=60, deadline=None)
@given(lines(), st.sampled_from([1, 5, 30, 60]), st.booleans())
def test_the_lane_writes_the_general_paths_bytes_with_digits_and_exact(line, digits, exact):
    _same(line, digits, exact)


@settings(max_examples=300, deadline=None)
@given(lines())
def test_lane_parse_is_the_general_parse_or_none(line):
    obj = lane.parse(line, KEYS)
    if obj is None:
        return
    ref = _parse(line)
    assert list(obj.items()) == list(ref.items())
    assert [type(v) for v in obj.values()] == [type(v) for v in ref.values()]
    assert set(KEYS) <= set(obj) <= set(KEYS) | {"id"}
    assert lane.exact_values(obj, KEYS) == tuple(exact_value(ref[k], k) for k in KEYS)


@settings(max_examples=300, deadline=None)
@given(st.one_of(st.integers(-10 ** 40, 10 ** 40).map(str),
                 st.tuples(st.integers(-10 ** 40, 10 ** 40), st.integers(-10 ** 40, 10 ** 40))
                 .map(lambda t: f"{t[0]}/{t[1]}"),
                 st.text(alphabet="0123456789-+/ .eE_", max_size=12)))
def test_exact_values_reads_every_spelling_as_exact_value_does(text):
    try:
        ref = exact_value(text, "p")
    except Exception as e:
        with pytest.raises(type(e)):
            lane.exact_values({"p": text}, ("p",))
        return
    assert lane.exact_values({"p": text}, ("p",)) == (ref,)


def test_the_lane_is_taken_on_plain_lines_and_not_on_doubtful_ones():
    plain = '{"p": "1/4", "q": 0.5, "r": "-3/8", "a": 1.25, "b": "3/4", "id": 7}'
    assert type(batch_line(plain)) is str
    assert type(batch_line(plain.replace('"id": 7', '"id": [7]'))) is dict
    for doubtful in (plain.replace('"id"', '"p"'), plain.replace('"id"', '"x"'), plain.replace("7", "NaN"),
                     "\ufeff" + plain, plain.replace('"1/4"', '"1\\/4"'), plain[:-1]):
        assert lane.parse(doubtful, KEYS) is None, doubtful
        _same(doubtful)


def test_duplicate_keys_never_take_the_lane():
    line = '{"p": "1/4", "q": 0.5, "r": "-3/8", "a": 1.25, "b": "3/4", "b": "3/4"}'
    assert lane.parse(line, KEYS) is None
    assert json.loads(_bytes(batch_line, line))["error"] == 'duplicate key "b"'


@pytest.mark.parametrize("name", sorted(SAMPLERS))
def test_every_stratum_gives_the_general_paths_bytes(name):
    rng = random.Random(5)
    for i in range(6):
        params = SAMPLERS[name](rng)
        obj = {k: str(v) for k, v in zip(KEYS, params)}
        obj["id"] = i
        _same(json.dumps(obj))
        _same(json.dumps(obj), 12, True)


def test_a_failing_solve_and_a_non_fast_result_are_solved_once(monkeypatch):
    import p3p_classify.engine.solve as solve
    from p3p_classify.cli.app import result_keys
    from p3p_classify.errors import PrecisionError
    result_keys()                                   # solved once per process, before counting
    calls = []
    real = solve.solve_point

    def counting(params, *a, **k):
        calls.append(params)
        if params[0] == fmpq(1, 5):
            raise PrecisionError("a precision limit, for the test")
        return real(params, *a, **k)
    monkeypatch.setattr(solve, "solve_point", counting)
    monkeypatch.setattr("p3p_classify.cli.app._SOLVER", [])
    failing = "precision limit reached: a precision limit, for the test"
    for line, error in (('{"p": 0, "q": "1/2", "r": 0, "a": "1/3", "b": "2/3", "id": 7}', None),  # exact route
                        ('{"p": "1/5", "q": 0.5, "r": "-3/8", "a": 1.25, "b": "3/4"}', failing)):
        calls.clear()
        text = _bytes(batch_line, line)
        assert len(calls) == 1 and json.loads(text)["error"] == error
        calls.clear()
        assert _bytes(solve_line, line) == text and len(calls) == 1


def test_a_changed_result_format_is_followed_not_the_template(monkeypatch):
    import p3p_classify.cli.app as app
    from p3p_classify.io.report import result_to_dict

    def changed(res, digits=30, exact=False):
        d = result_to_dict(res, digits, exact)
        d["route"] = res.route                      # a new key, as a later format might add
        return d
    monkeypatch.setattr(app, "result_to_dict", changed)
    monkeypatch.setattr(lane, "_CHECKED", {})
    line = '{"p": "1/4", "q": 0.5, "r": "-3/8", "a": 1.25, "b": "3/4", "id": 7}'
    assert '"route": "fast path"' in _bytes(batch_line, line)
    _same(line)
    assert lane._CHECKED == {30: False}
