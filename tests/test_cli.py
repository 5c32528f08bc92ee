import json
import subprocess
import sys


def run(*args, stdin=None):
    return subprocess.run([sys.executable, "-m", "p3p_classify.cli", *args], input=stdin,
                          capture_output=True, text=True, timeout=600)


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
    from p3p_classify.algebraic import roots_of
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
