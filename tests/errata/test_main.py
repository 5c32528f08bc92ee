"""``python3 -m p3p_classify.errata``: listing, one computation, unknown names, the search subcommand."""
import subprocess
import sys

import p3p_classify.errata.__main__ as cli
from p3p_classify.errata.__main__ import main
from p3p_classify.research import search
from p3p_classify.errata.catalogue import ERRATA


def _errata(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "p3p_classify.errata", *args], capture_output=True, text=True,
                          timeout=600, cwd=cwd)


def test_list_names_every_erratum_in_order(capsys):
    assert main(["--list"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split()[0] for line in lines] == list(ERRATA)
    assert lines[0] == f"{'law_of_cosines':28s} law of cosines and the v-system"


def test_one_computation_prints_its_verdict():
    out = _errata("a1")
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("== a1: coefficient a1 of the quartic ==")
    assert "verdict     : CONFIRMED (2/2 checks) -- a1's b^2 r p term has the wrong sign" in out.stdout


def test_unknown_name_exits_2(capsys):
    assert main(["nope", "a1"]) == 2
    assert "unknown erratum: nope (see --list)" in capsys.readouterr().err


def test_search_writes_the_maxima_file(tmp_path, capsys, monkeypatch):
    """A tiny search (one family, one sampler, one process) writes the file table1 reads."""
    out = tmp_path / "maxima.json"

    def tiny(n_random, n_climb, n_sampler, seed, workers):
        return search.physical_search(n_random, n_climb, n_sampler, seed, workers, families=["K=0"], samplers=["K=0"])
    monkeypatch.setattr(cli, "physical_search", tiny)
    assert main(["search", "--n-random", "6", "--n-climb", "3", "--n-sampler", "4", "--workers", "1",
                 "-o", str(out)]) == 0
    data = search.load_physical_maxima(out)
    assert data["command"] == "python3 -m p3p_classify.errata search --n-random 6 --n-climb 3 --n-sampler 4 --seed 2026"
    assert set(data["sources"]) == {"family: K=0", "strata.SAMPLERS: K=0"}
    assert data["points_evaluated"] == sum(s["evaluated"] for s in data["sources"].values()) >= 10
    assert search.check_witnesses(data) == []
    assert f"wrote {out}" in capsys.readouterr().err
