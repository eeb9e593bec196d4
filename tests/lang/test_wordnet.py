"""homekb.lang.wordnet reads the real WordNet 3.0 that scripts/setup.sh installs.

The facts asserted are WordNet 3.0's own (checked by hand against the data), the ones
the thesis's concept learning leans on: "wrench" is ambiguous, one of its senses is the
tool also called a spanner, and its hypernym chain runs up through hand_tool and tool.
"""

from __future__ import annotations

import pytest

import homekb.lang.wordnet as hwn
from homekb.lang.wordnet import lemma, wordnet


@pytest.fixture(scope="module")
def wn():
    return wordnet()


def test_it_is_wordnet_3_0(wn):
    assert wn.get_version() == "3.0"


def test_reader_is_cached():
    assert wordnet() is wordnet()


def test_wrench_noun_senses(wn):
    names = [s.name() for s in wn.synsets("wrench", "n")]
    assert names == ["wrench.n.01", "twist.n.09", "wrench.n.03"]
    tool = wn.synset("wrench.n.03")
    assert set(tool.lemma_names()) == {"wrench", "spanner"}
    assert [h.name() for h in tool.hypernyms()] == ["hand_tool.n.01"]
    chain = [s.name() for s in tool.hypernym_paths()[0]]
    assert chain[-4:] == ["implement.n.01", "tool.n.01", "hand_tool.n.01", "wrench.n.03"]
    assert tool.lexname() == "noun.artifact"  # needs the lexnames file setup writes


def test_spanner_is_the_wrench_tool(wn):
    assert [s.name() for s in wn.synsets("spanner", "n")] == ["wrench.n.03"]


def test_washer_has_three_noun_senses(wn):
    senses = wn.synsets("washer", "n")
    assert len(senses) == 3
    assert {h.name() for s in senses for h in s.hypernyms()} == {
        "worker.n.01",
        "seal.n.08",
        "white_goods.n.01",
    }


def test_mug_drinking_vessel_sense(wn):
    mug = wn.synset("mug.n.04")
    assert "mug" in mug.lemma_names()
    assert [h.name() for h in mug.hypernyms()] == ["drinking_vessel.n.01"]
    assert len(wn.synsets("mug", "n")) == 4


def test_sense_keys_resolve(wn):
    # index.sense (wordnet-sense-index) is installed: sense keys map back to lemmas.
    assert wn.lemma_from_key("spanner%1:06:00::").synset().name() == "wrench.n.03"


@pytest.mark.parametrize(
    "word, expected",
    [
        ("books", "book"),
        ("knives", "knife"),
        ("Knives", "knife"),
        ("mice", "mouse"),
        ("boxes", "box"),
        ("book", "book"),
        ("coffee mugs", "coffee mug"),
        ("Zorblax", "zorblax"),  # unknown: itself, lowercased
    ],
)
def test_lemma(word, expected):
    assert lemma(word) == expected


def test_missing_data_says_run_setup(tmp_path, monkeypatch):
    monkeypatch.setattr(hwn, "NLTK_DATA_DIR", tmp_path)
    hwn.wordnet.cache_clear()
    try:
        with pytest.raises(RuntimeError, match=r"WordNet data not found in .*run scripts/setup\.sh"):
            hwn.wordnet()
    finally:
        hwn.wordnet.cache_clear()
