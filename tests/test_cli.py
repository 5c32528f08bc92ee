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
