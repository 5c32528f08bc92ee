"""The catalogue is generated, not typed in: regenerating it gives the shipped file, and every
record's instance re-solves to what it says."""
from __future__ import annotations

from pathlib import Path

from p3p_classify import solve
from p3p_classify.research import catalogue, pieces
from p3p_classify.research.structure import point_structure
from p3p_classify.table.decomposition import PARAMETERS

SHIPPED = Path(catalogue.__file__).resolve().parent.parent / "data" / catalogue.PATH


def test_regenerated_catalogue_is_the_shipped_file():
    """Everything but the pieces' Groebner decisions is recomputed (those are re-checked on a sample below)."""
    assert catalogue.dumps(catalogue.build(reuse=catalogue.load())) == SHIPPED.read_text(encoding="utf-8")


def _shipped_pieces():
    return [pc for r in catalogue.load() for pc in r.get("pieces", ())]


def test_every_piece_of_the_case_split_is_listed_once():
    """The combinations are complete: the case split's pieces partition the parameter space, and the
    catalogue lists every one of them (with its applying sets) exactly once."""
    shipped = [(tuple(pc["zero"]), tuple(pc["nonzero"]), r["stratum"]) for r in catalogue.load()
               for pc in r.get("pieces", ())]
    proof = [(z, n, "sets " + "+".join(sets)) for z, n, sets in pieces.pieces()]
    assert sorted(shipped) == sorted(proof)
    assert len(set(shipped)) == len(shipped)


def test_every_piece_has_a_decision_with_its_certificate():
    all_pieces = pieces.pieces()
    index = {(tuple(z), tuple(n)): i for i, (z, n, _) in enumerate(all_pieces)}
    statuses = set()
    for pc in _shipped_pieces():
        statuses.add(pc["status"])
        assert pc["status"] in ("reached", "empty", "not realizable"), pc
        if pc["status"] == "empty":
            assert pc["witness"] is None and pc["reason"] == pieces.EMPTY_REASON
            continue
        # a reached or not realizable piece shows a rational point on it: it has real points
        params = tuple(_q(pc["witness"][k]) for k in PARAMETERS)
        assert pieces.locate(params, all_pieces) == index[(tuple(pc["zero"]), tuple(pc["nonzero"]))], pc
        assert solve(*params).realizable["realizable"] == (pc["status"] == "reached"), pc
    assert statuses == {"reached", "empty", "not realizable"}


def test_a_sample_of_the_reasons_recomputes():
    """Every parameter obstruction, and the emptiness of the three smallest empty pieces, recomputed (the
    obstruction a*x with ES takes about a minute: its check at the piece's point is the next test)."""
    by_key = {(tuple(z), tuple(n)): (z, n, s) for z, n, s in pieces.pieces()}
    shipped = _shipped_pieces()
    empty = sorted((pc for pc in shipped if pc["status"] == "empty"), key=lambda pc: len(pc["zero"]))[:3]
    for pc in empty:
        assert pieces.decide_empty(by_key[(tuple(pc["zero"]), tuple(pc["nonzero"]))]), pc
    for pc in shipped:
        piece = by_key[(tuple(pc["zero"]), tuple(pc["nonzero"]))]
        if pc["status"] == "not realizable" and " lies in the piece's ideal " in pc["reason"]:
            assert pc["reason"].startswith(pieces.obstruction(piece) + " lies in"), pc


def test_solution_obstructions_hold_at_the_pieces_point():
    """A piece with a*x (say) in its ideal with ES: at its rational point no solution is physical and a = 0 or
    every solution has x = 0 (the proof is the Groebner basis; this is the check at one exact point)."""
    rows = [pc for pc in _shipped_pieces() if pc["status"] == "not realizable" and "ES (p1, p2)" in pc["reason"]]
    assert rows
    for pc in rows:
        params = tuple(_q(pc["witness"][k]) for k in PARAMETERS)
        res = solve(*params)
        assert not res.realizable["has_physical_solution"]
        factor = pc["reason"].split(" lies in")[0]
        param = factor.rsplit("*", 1)[0][1:-1] if "*" in factor else None
        assert not res.infinite
        assert (param is not None and params[PARAMETERS.index(param)] == 0) or all(
            pt.x.rational is not None and pt.x.rational == 0 for pt in res.points), pc


def test_every_record_resolves_and_is_consistent():
    rows = catalogue.load()
    assert rows
    for r in rows:
        if r["params"] is None:         # a combination no parameter point has: every piece is empty
            assert r["pieces"] and all(pc["status"] == "empty" for pc in r["pieces"]) and not r["reached"]
            continue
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
    """'Not reached' is never 'not found among the draws': for a sampler's stratum the reason is the table's
    computation that the stratum forces a = 0 or b = 0, and the row's instance shows it; for a combination
    of sets it is the reasons of its pieces, none of which is reached."""
    from p3p_classify.engine.classify import classify_point
    unreached = [r for r in catalogue.load() if not r["reached"]]
    assert unreached
    for r in unreached:
        if "pieces" in r:
            assert not any(pc["status"] == "reached" for pc in r["pieces"])
            assert r["unreachable_reason"] == catalogue._combination_reason(r["pieces"]), r["stratum"]
            continue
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
        params = pieces._right_triangle_seen_in_its_plane(rng)
        assert classify_point(params).sets == ["TS15"]


def _q(text):
    from p3p_classify.exact.rationals import to_rational
    return to_rational(text)


def test_the_docs_show_the_current_summary_table():
    root = Path(__file__).resolve().parents[2]
    table = catalogue.summary_table()
    for doc in ("docs/research.md", "README.md"):
        assert table in (root / doc).read_text(encoding="utf-8"), f"{doc}: regenerate the table from summary_table()"


def test_no_means_proven_and_not_found_means_searched():
    # a row may say "no" only with a proof; a search that found nothing says "not found"
    from p3p_classify.research.catalogue import NO_CONSTRUCTION, SEARCHED_ONLY
    rows = catalogue.load()
    for r in rows:
        assert r["rational_scene_status"] == ("yes" if r["rational_scene"] else r["rational_scene_status"])
        if r["rational_scene"] is None and NO_CONSTRUCTION in (r["rational_scene_reason"] or ""):
            assert r["rational_scene_status"] == "not found", r["stratum"]
        if r["stratum"] in SEARCHED_ONLY:
            assert r["rational_scene_status"] == "not found", r["stratum"]
        if "draws" in (r["unreachable_reason"] or ""):
            assert r["real_scene_status"] == "not found", r["stratum"]
    by = {r["stratum"]: r for r in rows}
    assert by["b=0"]["rational_scene_status"] == "no" and by["seed I0=0"]["rational_scene_status"] == "no"
    assert by["sets TS2+TS15"]["real_scene_status"] == "no"


def test_strata_built_by_a_generator_kind_of_another_name_have_its_rational_scene():
    from p3p_classify import scene, solve_scene
    from p3p_classify.research.catalogue import KIND_OF_STRATUM
    rows = {r["stratum"]: r for r in catalogue.load()}
    for stratum, kind in KIND_OF_STRATUM.items():
        rec = rows[stratum]
        assert rec["generator_kind"] == kind and rec["rational_scene_status"] == "yes"
        # the scene's exact solve lands on the stratum: here a double solution
        res = solve_scene(scene(rec["rational_scene"]["world"], rec["rational_scene"]["bearings"]))
        assert 2 in [pose.multiplicity for pose in res.poses]
