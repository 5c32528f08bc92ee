"""Property-based tests (hypothesis): number parsing, solve on random and degenerate rationals,
relabelling of A, B, C, the JSON-lines reader on random JSON and bytes, and the argument parser.

The default suite runs a few thousand cases in all, derandomized (the same cases every run); the
``slow`` marker runs each property with 20 times as many, freshly random.

Relabellings, derived from the definitions (p = 2 cos BOC, q = 2 cos AOC, r = 2 cos AOB,
a = |BC|^2/|AB|^2, b = |AC|^2/|AB|^2, x = |OA|/|OC|, y = |OB|/|OC|):

* swapping A and B maps (p, q, r, a, b) to (q, p, r, b, a) and (x, y) to (y, x); it maps p1 to p2
  and p2 to p1, so every solution (complex too, with its multiplicity) maps to one;
* swapping B and C maps (p, q, r, a, b) to (p, r, q, a/b, 1/b) and (x, y) to (x/y, 1/y)
  (|OA|/|OB|, |OC|/|OB|); v' = (x^2 + 1 - q x)/y^2 = b v/y^2, so for b > 0 it maps the physical
  solutions (x, y > 0, v > 0) one to one.  Solutions with y = 0 go to infinity, so only the
  physical ones are compared.
"""
from __future__ import annotations

import contextlib
import io
import json
from decimal import Decimal
from fractions import Fraction

import pytest
from flint import fmpq
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from p3p_classify import solve
from p3p_classify.errors import InputError, P3PError, PrecisionError
from p3p_classify.exact.rationals import MAX_DIGITS, to_rational
from p3p_classify.io.jsonl import _lines, dumps, record

SLOW = 20


def cases(n: int, slow: bool = False):
    """hypothesis settings: n cases (derandomized) by default, SLOW * n (random) under -m slow."""
    return settings(max_examples=n * SLOW if slow else n, deadline=None, database=None, derandomize=not slow,
                    suppress_health_check=list(HealthCheck))


# ---- strategies ----------------------------------------------------------------------------------------

SPECIAL = [0, 1, -1, 2, -2, Fraction(1, 2), Fraction(-1, 2), Fraction(5, 4), Fraction(3, 2), Fraction(1, 3)]
small = st.fractions(min_value=-5, max_value=5, max_denominator=12)
angle = st.one_of(st.sampled_from(SPECIAL), small, st.fractions(min_value=-2, max_value=2, max_denominator=60))
side = st.one_of(st.sampled_from([0, 1, Fraction(1, 2), 2, Fraction(4, 3)]), st.fractions(0, 4, max_denominator=12),
                 small)
height = st.one_of(st.integers(1, 60).map(lambda k: Fraction(1, 10 ** k)),
                   st.integers(1, 60).map(lambda k: Fraction(10 ** k + 1, 7)),
                   st.integers(1, 40).map(lambda k: Fraction(10 ** k + 1, 10 ** k)))
generic = st.tuples(angle, angle, angle, side, side)


def _zeros(t):
    values, mask = t
    return tuple(0 if z else v for v, z in zip(values, mask))


degenerate = st.one_of(
    generic.map(lambda t: (*t[:3], 1, t[4])),                       # a = 1
    generic.map(lambda t: (*t[:4], 1)),                             # b = 1
    generic.map(lambda t: (*t[:4], 1 - t[3])),                      # a + b = 1
    generic.map(lambda t: (t[0], t[0], t[0], *t[3:])),              # p = q = r
    generic.map(lambda t: (t[0], t[1], t[0], *t[3:])),              # p = r
    generic.map(lambda t: (t[0], t[0], t[0], 1, 1)),                # equilateral-type
    st.tuples(generic, st.tuples(*[st.booleans()] * 5)).map(_zeros),  # zeros anywhere
    st.tuples(height, height, height, side, side),                  # tiny and huge heights
    st.tuples(angle, angle, angle, height, height),
)
parameters = st.one_of(generic, degenerate)


def _solved(params):
    """solve(), allowing only the documented errors; None when it raised one."""
    try:
        return solve(*params)
    except PrecisionError:
        return None
    except P3PError as e:                      # no input error on valid rationals
        raise AssertionError(f"{type(e).__name__} at {params}: {e}") from e


def _decimal_pairs(res, digits=30):
    return [(Decimal(x), Decimal(y), pt.multiplicity) for pt in res.solutions for x, y in [pt.digits(digits)]]


def _close(u: Decimal, v: Decimal, digits=30) -> bool:
    """Equal up to two units in the last of ``digits`` significant digits."""
    if u == v:
        return True
    scale = max(abs(u), abs(v))
    return abs(u - v) <= 2 * scale * Decimal(10) ** (1 - digits)


# ---- number parsing ----------------------------------------------------------------------------------------

def _parsing_exact(n, d, mantissa, exponent, f):
    assert to_rational(f"{n}/{d}") == fmpq(n, d)
    assert to_rational(f" {n} / {d} ") == fmpq(n, d)
    text = f"{mantissa}e{exponent}"
    assert to_rational(text) == fmpq(*Fraction(Decimal(text)).as_integer_ratio())
    assert to_rational(f) == fmpq(*f.as_integer_ratio())
    assert to_rational(str(fmpq(n, d))) == fmpq(n, d)


_parse_args = (st.integers(-10 ** 300, 10 ** 300), st.integers(1, 10 ** 300),
               st.decimals(allow_nan=False, allow_infinity=False, places=20).map(lambda d: format(d, "f")),
               st.integers(-300, 300), st.floats(allow_nan=False, allow_infinity=False))


@cases(600)
@given(*_parse_args)
def test_parsing_is_exact(n, d, mantissa, exponent, f):
    _parsing_exact(n, d, mantissa, exponent, f)


@pytest.mark.slow
@cases(600, slow=True)
@given(*_parse_args)
def test_parsing_is_exact_slow(n, d, mantissa, exponent, f):
    _parsing_exact(n, d, mantissa, exponent, f)


number_like = st.one_of(st.text(max_size=40), st.text(alphabet="0123456789+-./eE _", max_size=40),
                        st.builds(lambda k: "1" * k, st.integers(MAX_DIGITS - 2, MAX_DIGITS + 2)),
                        st.builds(lambda e: f"1e{e}", st.integers(-2 * MAX_DIGITS, 2 * MAX_DIGITS)))


def _parsing_total(text):
    try:
        value = to_rational(text, "p")
    except InputError as e:
        assert "\n" not in str(e) and len(str(e)) < 400
        return
    assert isinstance(value, fmpq)
    assert abs(value.p) < 10 ** MAX_DIGITS and value.q < 10 ** MAX_DIGITS


@cases(800)
@given(number_like)
def test_parsing_returns_an_exact_number_or_an_input_error(text):
    _parsing_total(text)


@pytest.mark.slow
@cases(800, slow=True)
@given(number_like)
def test_parsing_returns_an_exact_number_or_an_input_error_slow(text):
    _parsing_total(text)


# ---- solve ---------------------------------------------------------------------------------------------------

def _solve_property(params):
    res = _solved(params)
    if res is None:
        return
    assert res.n_complex >= res.n_real >= len(res.solutions)
    for pt in res.solutions:
        x, y = (Decimal(v) for v in pt.digits(20))
        assert x > 0 and y > 0 and pt.multiplicity >= 1


@cases(500)
@given(parameters)
def test_solve_raises_only_documented_errors(params):
    _solve_property(params)


@pytest.mark.slow
@cases(500, slow=True)
@given(parameters)
def test_solve_raises_only_documented_errors_slow(params):
    _solve_property(params)


def _swap_ab(params):
    p, q, r, a, b = params
    res, swapped = _solved(params), _solved((q, p, r, b, a))
    if res is None or swapped is None:
        return
    assert (res.n_complex, res.n_real, res.infinite) == (swapped.n_complex, swapped.n_real, swapped.infinite)
    mapped = sorted((y, x, m) for x, y, m in _decimal_pairs(res))
    other = sorted(_decimal_pairs(swapped))
    assert len(mapped) == len(other), params
    for (x1, y1, m1), (x2, y2, m2) in zip(mapped, other):
        assert _close(x1, x2) and _close(y1, y2) and m1 == m2, (params, mapped, other)
    # every complex solution maps too: same multiplicities
    if not res.infinite:
        assert sorted(pt.multiplicity for pt in res.points) == sorted(pt.multiplicity for pt in swapped.points)


@cases(250)
@given(parameters)
def test_swapping_a_and_b_maps_the_solutions(params):
    _swap_ab(params)


@pytest.mark.slow
@cases(250, slow=True)
@given(parameters)
def test_swapping_a_and_b_maps_the_solutions_slow(params):
    _swap_ab(params)


def _swap_bc(params):
    p, q, r, a, b = params
    if b <= 0:
        return
    res, swapped = _solved(params), _solved((p, r, q, Fraction(a) / b, 1 / Fraction(b)))
    if res is None or swapped is None or res.infinite or swapped.infinite:
        return
    digits = 34
    mapped = sorted((x / y, 1 / y, m) for x, y, m in _decimal_pairs(res, digits))
    other = sorted(_decimal_pairs(swapped, digits))
    assert len(mapped) == len(other), (params, mapped, other)
    for (x1, y1, m1), (x2, y2, m2) in zip(mapped, other):
        assert _close(x1, x2, 25) and _close(y1, y2, 25) and m1 == m2, (params, mapped, other)


@cases(200)
@given(parameters)
def test_swapping_b_and_c_maps_the_physical_solutions(params):
    _swap_bc(params)


@pytest.mark.slow
@cases(200, slow=True)
@given(parameters)
def test_swapping_b_and_c_maps_the_physical_solutions_slow(params):
    _swap_bc(params)


# ---- the JSON-lines reader ------------------------------------------------------------------------------------

json_values = st.recursive(
    st.one_of(st.none(), st.booleans(), st.integers(), st.floats(allow_nan=False, allow_infinity=False),
              st.text(max_size=12), st.sampled_from(["1/3", "-0.5", "1e-3", "nan", "1/0"])),
    lambda children: st.one_of(st.lists(children, max_size=4), st.dictionaries(st.text(max_size=4), children,
                                                                               max_size=4)),
    max_leaves=20)
json_lines = st.one_of(
    st.dictionaries(st.sampled_from(["p", "q", "r", "a", "b", "id", "components", "error"]), json_values,
                    max_size=7).map(json.dumps),
    json_values.map(json.dumps),
    st.text(max_size=60),
    st.sampled_from(["", "   ", "{", "[1,", '{"p": NaN}', '{"id": Infinity}', '{"p": 1, "p": 2}',
                     "[" * 200 + "]" * 200, '{"x": ' + "[" * 150 + "]" * 150 + "}"]),
)


def _compute(obj):
    from p3p_classify.io.jsonl import exact_value
    return {"value": [str(exact_value(obj[k], k)) for k in ("p", "q") if k in obj]}


def _reader_line(line):
    out = record(line, ("p", "q"), _compute, ("value",), {"value": None})
    text = dumps(out)
    back = json.loads(text, parse_constant=lambda c: (_ for _ in ()).throw(AssertionError(c)))
    assert "\n" not in text and "error" in back and "value" in back
    assert back["error"] is None or isinstance(back["error"], str) and len(back["error"]) <= 1100


@cases(700)
@given(json_lines)
def test_reader_answers_every_line_with_valid_json(line):
    _reader_line(line)


@pytest.mark.slow
@cases(700, slow=True)
@given(json_lines)
def test_reader_answers_every_line_with_valid_json_slow(line):
    _reader_line(line)


def _reader_bytes(data):
    lines = _lines(data)
    body = data[3:] if data.startswith(b"\xef\xbb\xbf") else data
    assert len(lines) == body.count(b"\n") + (1 if body and not body.endswith(b"\n") else 0)
    for ln in lines:
        _reader_line(ln)


@cases(300)
@given(st.binary(max_size=200) | st.lists(st.sampled_from([b"\n", b"\r\n", b"{}", b'{"p": 1}', b"\xef\xbb\xbf", b"\xff",
                                                           b" "]), max_size=12).map(b"".join))
def test_reader_on_random_bytes_gives_one_answer_per_line(data):
    _reader_bytes(data)


@pytest.mark.slow
@cases(300, slow=True)
@given(st.binary(max_size=400))
def test_reader_on_random_bytes_gives_one_answer_per_line_slow(data):
    _reader_bytes(data)


# ---- the argument parser --------------------------------------------------------------------------------------

value_token = st.one_of(st.fractions(min_value=-9, max_value=9, max_denominator=9).map(str),
                        st.sampled_from(["-1/3", "-0.5", "-.5", "-1e-3", "-inf", "-nan", "-e5", "1e5", "-x", "-"]))
option_tokens = st.sampled_from([["--json"], ["--exact"], ["--verify"], ["--verify", "oracle"], ["--digits", "7"],
                                 ["--digits", "-3"], ["--verify=oracle"], ["--bogus"], ["-h"]])


def _parse_solve(values, options, positions):
    from p3p_classify.cli.app import build_parser
    from p3p_classify.cli.args import protect_values, restore_values
    argv = list(values)
    for opts, at in zip(options, positions):
        at = min(at, len(argv))
        argv[at:at] = opts
    parser = build_parser()
    marked_argv, marked = protect_values(["solve", *argv], parser)
    with contextlib.redirect_stderr(io.StringIO()), contextlib.redirect_stdout(io.StringIO()):
        try:
            ns = restore_values(parser.parse_args(marked_argv), marked)
        except SystemExit as e:
            assert e.code in (0, 2)
            return
    assert [ns.p, ns.q, ns.r, ns.a, ns.b] == [v for v in argv if v in values][:5] or len(values) != 5
    assert ns.verify in (None, "oracle") and ns.digits >= 1


_solve_argv = (st.lists(value_token, min_size=0, max_size=6), st.lists(option_tokens, max_size=3),
               st.lists(st.integers(0, 6), min_size=3, max_size=3))


@cases(500)
@given(*_solve_argv)
def test_the_argument_parser_reads_values_as_typed_or_says_why_not(values, options, positions):
    _parse_solve(values, options, positions)


@pytest.mark.slow
@cases(500, slow=True)
@given(*_solve_argv)
def test_the_argument_parser_reads_values_as_typed_or_says_why_not_slow(values, options, positions):
    _parse_solve(values, options, positions)


# ---- library = solve --json = batch ---------------------------------------------------------------------------

def test_library_equals_solve_json_equals_batch():
    import random
    from p3p_classify.cli.app import solve_line
    from p3p_classify.io.report import result_to_dict
    from tests.conftest import run_cli
    rng = random.Random(9)
    points = []
    for i in range(120):
        p, q, r, a, b = (Fraction(rng.randint(-12, 12), rng.randint(1, 6)) for _ in range(5))
        family = i % 6
        if family == 1:
            a = 1
        elif family == 2:
            b = 1 - a
        elif family == 3:
            q = r = p
        elif family == 4:
            p, r = 0, 0
        points.append(tuple(str(v) for v in (p, q, r, a, b)))
    lines = [json.dumps(dict(zip("pqrab", pt))) for pt in points]
    batch = run_cli("batch", "-", "--workers", "2", stdin="\n".join(lines) + "\n")
    assert batch.returncode == 0, batch.stderr
    rows = [json.loads(ln) for ln in batch.stdout.splitlines()]
    assert len(rows) == len(points)
    for pt, row, line in zip(points, rows, lines):
        if row["error"] is None:
            lib = json.loads(json.dumps({**result_to_dict(solve(*pt)), "error": None}))
            assert lib == row, pt
        assert json.loads(dumps(solve_line(line))) == row
    for pt in points[:6]:
        out = run_cli("solve", *pt, "--json")
        assert out.returncode == 0 and json.loads(out.stdout) == rows[points.index(pt)], pt
