"""The catalogue is generated, not typed in: regenerating it gives the shipped file, and every
record's instance re-solves to what it says."""
from __future__ import annotations

from pathlib import Path

from p3p_classify import solve
from p3p_classify.research import catalogue
from p3p_classify.research.structure import point_structure
from p3p_classify.table.decomposition import PARAMETERS

SHIPPED = Path(catalogue.__file__).resolve().parent.parent / "data" / catalogue.PATH


def test_regenerated_catalogue_is_the_shipped_file():
    assert catalogue.dumps(catalogue.build()) == SHIPPED.read_text(encoding="utf-8")


def test_every_record_resolves_and_is_consistent():
    rows = catalogue.load()
    assert rows
    for r in rows:
        params = tuple(r["params"][k] for k in PARAMETERS)
        s = point_structure(params)
        assert s["components"] == r["components"] and s["n_physical"] == r["n_physical"], r["stratum"]
        # a reached stratum's instance is one a real scene has: scene conditions and a physical solution
        assert solve(*params).realizable["realizable"] == r["reached"] or not r["reached"]
        if r["rational_scene"] is None:
            assert r["rational_scene_reason"]
        if not r["reached"]:
            assert r["unreachable_reason"]


def test_rational_scenes_give_their_parameters():
    from p3p_classify.geometry.scenes import scene
    for r in catalogue.load():
        if r["rational_scene"]:
            s = scene(r["rational_scene"]["world"], r["rational_scene"]["bearings"])
            assert tuple(str(v) for v in s.params) == tuple(r["params"][k] for k in PARAMETERS), r["stratum"]


def test_summary_table_lists_every_stratum():
    table = catalogue.summary_table()
    assert all(r["stratum"] in table for r in catalogue.load())


def test_every_unreached_row_has_a_computed_reason():
    """'Not reached' is never 'not found among the draws': the reason is the table's computation that
    the stratum forces a = 0 or b = 0, and the row's instance shows it."""
    from p3p_classify.engine.classify import classify_point
    unreached = [r for r in catalogue.load() if not r["reached"]]
    assert unreached
    for r in unreached:
        params = tuple(r["params"][k] for k in PARAMETERS)
        sets = tuple(classify_point(tuple(_q(v) for v in params)).sets)
        assert r["unreachable_reason"] == catalogue.degenerate_reason(sets), r["stratum"]
        forced = r["unreachable_reason"].split(" is the monomial ")[1].split(",")[0]
        assert r["params"][forced] == "0", r["stratum"]


def test_ts15_is_reached_by_a_real_scene_with_a_physical_line_of_solutions():
    row = next(r for r in catalogue.load() if r["stratum"] == "sets TS15")
    params = tuple(row["params"][k] for k in PARAMETERS)
    res = solve(*params)
    assert row["reached"] and res.realizable["realizable"]
    assert [c.to_dict() for c in res.curves] == row["curves"] and all(c["physical"] for c in row["curves"])
    p, q, r, a, b = (_q(v) for v in params)
    assert r == 0 and p * p + q * q == 4 and a == q * q / 4 and b == p * p / 4   # right triangle seen in its plane


def test_targeted_search_lands_on_ts15_only():
    import random

    from p3p_classify.engine.classify import classify_point
    rng = random.Random(3)
    for _ in range(20):
        params = catalogue._right_triangle_seen_in_its_plane(rng)
        assert classify_point(params).sets == ["TS15"]


def _q(text):
    from p3p_classify.exact.rationals import to_rational
    return to_rational(text)


def test_the_docs_show_the_current_summary_table():
    root = Path(__file__).resolve().parents[2]
    table = catalogue.summary_table()
    for doc in ("docs/research.md", "README.md"):
        assert table in (root / doc).read_text(encoding="utf-8"), f"{doc}: regenerate the table from summary_table()"
