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
