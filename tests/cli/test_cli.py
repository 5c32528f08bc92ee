import json
import subprocess
import sys

from tests.conftest import run_cli


def run(*args, stdin=None):
    return run_cli(*args, stdin=stdin)


def test_solve_negative_positional_json():
    out = run("solve", "-1/3", "2/5", "-1/7", "6/5", "3/4", "--json", "--digits", "20")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d["components"] == [1] and d["n_complex"] == 4 and len(d["solutions"]) == 1


def test_batch_bad_lines_do_not_stop_it():
    lines = ['{"p":"1/3","q":0.4,"r":-0.125,"a":1.2,"b":"3/4","id":7}', '{"p":1}', "not json",
             '{"p":"1/0","q":1,"r":1,"a":1,"b":1}', '[1,2]', '{"p":0,"q":"1/2","r":0,"a":"1/3","b":"2/3"}']
    out = run("batch", "-", "--workers", "2", stdin="\n".join(lines) + "\n")
    assert out.returncode == 0
    rows = [json.loads(ln) for ln in out.stdout.splitlines()]
    assert len(rows) == 6
    assert rows[0]["id"] == 7 and rows[0]["error"] is None
    assert "missing key" in rows[1]["error"] and "not JSON" in rows[2]["error"]
    assert "zero denominator" in rows[3]["error"] and "not a JSON object" in rows[4]["error"]
    assert rows[5]["solutions"][0]["x"] == "4"
    assert "6 lines" in out.stderr


def test_json_number_read_as_decimal_text():
    out = run("batch", "-", stdin='{"p":0.1,"q":0.2,"r":0.3,"a":1.1,"b":0.9}\n')
    exact = run("batch", "-", stdin='{"p":"1/10","q":"1/5","r":"3/10","a":"11/10","b":"9/10"}\n')
    assert json.loads(out.stdout)["solutions"] == json.loads(exact.stdout)["solutions"]


# ---- --exact output: the interval really isolates a root of the polynomial ------------------------

def _isolates(form, decimal, digits):
    """The polynomial has exactly one root in [lo, hi]; the decimal agrees with it to ``digits`` digits."""
    from decimal import Decimal
    from fractions import Fraction
    from flint import fmpq, fmpq_poly, fmpz_poly
    from p3p_classify.exact.algebraic import roots_of
    poly = fmpz_poly([int(c) for c in form["polynomial"]])
    lo, hi = (fmpq(*map(int, s.split("/"))) if "/" in s else fmpq(int(s)) for s in form["interval"])
    assert lo <= hi and poly.degree() >= 1
    assert fmpq_poly(poly).gcd(fmpq_poly(poly).derivative()).degree() == 0    # squarefree
    inside = 0
    for z in roots_of(poly):               # flint's certified isolation, refined until decided
        if not z.is_real:
            continue
        prec = 64
        while True:
            a, b = z.isolating_interval(prec)
            if b < lo or a > hi:
                break
            if lo <= a and b <= hi:
                inside += 1
                break
            prec *= 2
            assert prec < 1 << 14
    assert inside == 1, form
    d = Fraction(Decimal(decimal))          # exact value of the printed decimal
    ulp = Fraction(Decimal(1).scaleb(Decimal(decimal).adjusted() - digits + 1))
    assert Fraction(int(lo.p), int(lo.q)) - ulp <= d <= Fraction(int(hi.p), int(hi.q)) + ulp, (decimal, form)


def test_solve_json_exact_intervals_isolate():
    out = run("solve", "-1/3", "2/5", "-1/7", "6/5", "3/4", "--json", "--exact")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d["solutions"]
    for s in d["solutions"]:
        for k in ("x", "y"):
            _isolates(s["exact"][k], s[k], 30)


def test_batch_exact_intervals_isolate():
    lines = ['{"p":"1558/7029","q":"19506/10153","r":"7814/14157","a":"17555016908/15000696323",'
             '"b":"777528675/15000696323"}',                                  # generic scene: fast path
             '{"p":0,"q":"1/2","r":0,"a":"1/3","b":"2/3"}',                   # TS13, rational x
             '{"p":"1/3","q":0.4,"r":-0.125,"a":1.2,"b":"3/4"}']
    out = run("batch", "-", "--exact", "--digits", "40", stdin="\n".join(lines) + "\n")
    assert out.returncode == 0, out.stderr
    rows = [json.loads(ln) for ln in out.stdout.splitlines()]
    assert all(r["error"] is None for r in rows) and sum(len(r["solutions"]) for r in rows) >= 4
    for r in rows:
        for s in r["solutions"]:
            for k in ("x", "y"):
                _isolates(s["exact"][k], s[k], 40)


# ---- batch: workers, order, progress bar -----------------------------------------------------------

def _lines(n):
    import random
    rng = random.Random(1)
    out = []
    for i in range(n):
        vals = {k: f"{rng.randint(-30, 30)}/{rng.randint(1, 9)}" for k in "pqrab"}
        out.append(json.dumps({**vals, "id": i}))
    out.insert(n // 2, "not json")
    return out


def test_batch_two_workers_keep_order_and_match_one_worker():
    lines = _lines(300)
    one = run("batch", "-", "--workers", "1", stdin="\n".join(lines) + "\n")
    two = run("batch", "-", "--workers", "2", stdin="\n".join(lines) + "\n")
    assert one.returncode == 0 and two.returncode == 0, two.stderr
    assert one.stdout == two.stdout
    rows = [json.loads(ln) for ln in two.stdout.splitlines()]
    assert len(rows) == 301
    assert [r.get("id") for r in rows if "id" in r] == list(range(300))
    assert "not JSON" in rows[150]["error"]


def test_batch_progress_bar():
    lines = _lines(120)
    out = run("batch", "-", "--workers", "2", "--progress", "always", stdin="\n".join(lines) + "\n")
    assert out.returncode == 0, out.stderr
    assert "[#" in out.stderr and "121/121 lines" in out.stderr       # (text mode turns the \r into \n)
    assert "batch: 121 lines" in out.stderr
    quiet = run("batch", "-", "--progress", "never", stdin="\n".join(lines) + "\n")
    assert "[#" not in quiet.stderr and quiet.stdout == out.stdout


# ---- adversarial batch input (review of issue 3) -------------------------------------------------

def test_batch_every_kind_of_bad_line_gets_its_error_and_order_is_kept():
    good = '{"p":"-1/3","q":"2/5","r":"-1/7","a":"6/5","b":"3/4","id":%d}'
    big = "1" * 5000
    lines = [
        good % 0,
        '{"p": %s, "q": 1, "r": 1, "a": 1, "b": 2, "id": 1}' % big,     # 5000-digit JSON number: crashed; now refused
        '{"p": 1, "q": 1, "r": 1, "a": 1, "b": 1, "id": %s}' % big,     # ... also as an echoed key
        '{"p": 1, "p": 2, "q": 1, "r": 1, "a": 1, "b": 1}',              # duplicate key
        '42',
        '{"p": 1e400, "q": 1, "r": 1, "a": 1, "b": 2, "id": 1e400, "w": 1.00000000000000000001}',
        '{"p": [1], "q": null, "r": true, "a": 1, "b": 1}',
        '{"p": NaN, "q": 1, "r": 1, "a": 1, "b": 1}',
        '{"p": "1e999999999", "q": 1, "r": 1, "a": 1, "b": 1}',         # hung (billion-digit integer)
        '{"p": 1, "q": 1, "r": 1, "a": 1, "b": 1, "n_real": 9, "table1": 0}',
        '{"p": 1, "q": 1, "r": 1, "a": 1, "b": 1, "note": "a\u2028b"}',  # U+2028 inside a string
        good % 11,
    ]
    data = ("\n".join(lines) + "\n").encode("utf-8")
    data += b'{"p": 1, "q": 1, "r": 1, "a": 1, "b": 1, "id": "\xff"}\r\n'   # not UTF-8: crashed the batch
    data += (good % 13 + "\r\n").encode()
    for workers in ("1", "2"):
        out = subprocess.run([sys.executable, "-m", "p3p_classify", "batch", "-", "--workers", workers],
                             input=data, capture_output=True, timeout=600)
        assert out.returncode == 0, out.stderr
        # every output line is valid JSON (ints read as text: one has 5000 digits)
        rows = [json.loads(ln, parse_int=lambda t: int(t) if len(t) < 100 else t) for ln in out.stdout.decode().splitlines()]
        assert len(rows) == 14
        assert [r.get("id") for r in (rows[0], rows[11], rows[13])] == [0, 11, 13]
        assert "too many digits" in rows[1]["error"] and rows[1]["id"] == 1
        assert rows[2]["error"] is None
        assert out.stdout.decode().splitlines()[2].startswith('{"id": ' + big)
        assert "duplicate key" in rows[3]["error"]
        assert rows[4]["error"] == "not a JSON object: number"
        raw5 = out.stdout.decode().splitlines()[5]
        assert '"id": 1e400' in raw5 and '"w": 1.00000000000000000001' in raw5 and "Infinity" not in raw5
        assert "expected a number" in rows[6]["error"]
        assert "not a finite number" in rows[7]["error"]
        assert "exponent too large" in rows[8]["error"]
        assert "n_real, table1" in rows[9]["error"] and rows[9]["n_real"] == 3
        assert rows[10]["note"] == "a\u2028b" and rows[10]["error"] is None
        assert "not UTF-8" in rows[12]["error"]
        assert "14 lines" in out.stderr.decode() and "with errors" in out.stderr.decode()


def test_batch_unreadable_input_and_unwritable_output_exit_nonzero(tmp_path):
    out = run("batch", str(tmp_path / "missing.jsonl"))
    assert out.returncode != 0 and "error" in out.stderr
    src = tmp_path / "in.jsonl"
    src.write_text('{"p":1,"q":1,"r":1,"a":1,"b":1}\n')
    out = run("batch", str(src), "-o", str(tmp_path / "no" / "such" / "dir.jsonl"))
    assert out.returncode != 0 and "error" in out.stderr
    empty = tmp_path / "empty.jsonl"
    empty.write_text("")
    out = run("batch", str(empty), "-o", str(tmp_path / "out.jsonl"))
    assert out.returncode == 0 and "0 lines" in out.stderr


def test_digits_must_be_positive():
    for cmd in (["solve", "1", "1", "1", "1", "1"], ["batch", "-"]):
        out = run(*cmd, "--digits", "0", stdin="")
        assert out.returncode == 2 and "at least 1" in out.stderr and "Traceback" not in out.stderr


def test_solve_digits_are_correct_to_n_significant_digits():
    import mpmath
    from decimal import Decimal
    mpmath.mp.dps = 150
    p, q, r, a, b = (mpmath.mpf(n) / d for n, d in ((-1, 3), (2, 5), (-1, 7), (6, 5), (3, 4)))
    for n in (1, 5, 30, 100):
        out = run("solve", "-1/3", "2/5", "-1/7", "6/5", "3/4", "--json", "--digits", str(n))
        sol = json.loads(out.stdout)["solutions"][0]
        x0, y0 = (mpmath.mpf(str(Decimal(sol[k]))) for k in ("x", "y"))
        x, y = mpmath.findroot([lambda x, y: (1 - a) * y ** 2 - a * x ** 2 - p * y + a * r * x * y + 1,
                                lambda x, y: (1 - b) * x ** 2 - b * y ** 2 - q * x + b * r * x * y + 1], (x0, y0))
        for shown, true in ((sol["x"], x), (sol["y"], y)):
            ulp = mpmath.mpf(10) ** (mpmath.floor(mpmath.log10(abs(true))) - n + 1)
            assert abs(mpmath.mpf(shown) - true) <= ulp / 2 * (1 + mpmath.mpf(10) ** -20), (n, shown)
            assert len(shown.replace("-", "").replace(".", "").lstrip("0")) == n


def test_solve_text_output_for_a_curve_and_a_bound():
    out = run("solve", "-1", "1", "1", "1", "1")
    assert out.returncode == 0
    assert "x - y - 1 = 0, a curve of solutions" in out.stdout and "no bound" in out.stdout and "None" not in out.stdout


def test_solve_json_has_every_batch_field():
    out = run("solve", "0", "1/2", "0", "1/3", "2/3", "--json")
    line = run("batch", "-", stdin='{"p":0,"q":"1/2","r":0,"a":"1/3","b":"2/3"}\n')
    d, row = json.loads(out.stdout), json.loads(line.stdout)
    assert set(d) == set(row) >= {"components", "triangular_sets", "n_complex", "n_real", "infinite", "solutions",
                                  "vanishing", "realizable", "table1", "error"}
    assert d == row
