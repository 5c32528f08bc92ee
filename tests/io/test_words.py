"""The output's words: one dictionary (io.words), listed word for word in docs/glossary.md."""
import re

from p3p_classify.engine.classify import SEED_CONDITIONS, classify
from p3p_classify.io import words
from p3p_classify.table.decomposition import CONDITIONS
from tests.conftest import ROOT

GLOSSARY = ROOT / "docs" / "glossary.md"


def _glossary_rows() -> dict:
    rows = {}
    for line in GLOSSARY.read_text(encoding="utf-8").splitlines():
        m = re.fullmatch(r"\| `([^`]+)` \| (.*) \|", line)
        if m:
            rows[m.group(1)] = m.group(2).replace("\\|", "|")
    return rows


def test_glossary_lists_every_word_of_the_dictionary_word_for_word():
    rows = _glossary_rows()
    for table in (words.CONDITIONS, words.TERMS, words.REALIZABILITY, words.ROUTES):
        for name, phrase in table.items():
            assert rows.get(name) == phrase, name


def test_every_name_that_vanishing_can_hold_has_words():
    # vanishing = the seed's names for some conditions, then every other condition of the table by name
    possible = set(SEED_CONDITIONS) | {c for c in CONDITIONS if c not in SEED_CONDITIONS.values()}
    rows = _glossary_rows()
    for name in possible:
        table_name = words.SEED_NAMES.get(name, name)
        assert table_name in words.CONDITIONS, name
        assert table_name in rows, name
        if name != table_name:                    # the key: the seed's name next to the table's
            assert f"{name} = {table_name}" in GLOSSARY.read_text(encoding="utf-8")
    assert set(words.CONDITIONS) == set(CONDITIONS)    # no stale words either


def test_condition_phrase_shows_both_names():
    assert words.condition_phrase("I7").startswith("p = 0 (the seed's I7): ")
    assert words.condition_phrase("K").startswith("K = 0: ")
    c = classify(0, "1/2", 0, "1/3", "2/3")
    for name in c.vanishing:
        assert words.CONDITIONS[words.SEED_NAMES.get(name, name)] in words.condition_phrase(name)


def test_glossary_paths_exist():
    text = GLOSSARY.read_text(encoding="utf-8")
    for path in re.findall(r"`((?:p3p_classify|docs|tests)/[^`]+)`", text):
        assert (ROOT / path).exists(), path


def test_every_scene_condition_has_words():
    from p3p_classify.engine.physical import SCENE_CONDITIONS
    assert set(words.REALIZABILITY) == set(SCENE_CONDITIONS)
