"""Image sources: the caption index over Debian's corpora and a user's folder, the
WordNet-ID corpus, and several sources at once."""

from __future__ import annotations

from pathlib import Path

import pytest
from PIL import Image

from homekb.api import errors
from homekb.learning.captions import (CaptionIndex, FolderRegistry, caption_head_terms, default_corpora, user_corpus)
from homekb.learning.imagenet import WordNetIdSource, synset_wnid, wnid_synset
from homekb.learning.sources import ImageQuery, MultiSource
from homekb.learning.senses import senses_of


@pytest.fixture(scope="module")
def debian_index(tmp_path_factory) -> CaptionIndex:
    corpora = default_corpora()
    missing = [str(c.root) for c in corpora if not c.root.is_dir()]
    assert not missing, f"image corpora missing ({missing}): run scripts/setup.sh"
    return CaptionIndex(corpora, tmp_path_factory.mktemp("idx") / "captions.json")


def _png(path: Path, colour=(200, 30, 30)) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.new("RGB", (40, 30), colour).save(path)
    return path


def test_caption_terms_have_lemmas_and_phrases_title_first():
    terms, head = caption_head_terms("Two Hand Tools; wrenches; household tools")
    assert terms[:head] == ("hand", "tool", "hand_tool")
    assert "wrench" in terms[head:] and "household_tool" in terms


def test_the_debian_corpora_are_indexed(debian_index):
    counts = debian_index.counts()
    assert counts["openclipart"] > 5000 and counts["tuxpaint"] > 500


def test_word_and_hypernym_finds_captions_with_both(debian_index):
    s = senses_of("wrench")[2]
    r = debian_index.search(ImageQuery("wrench", "tool", "tool.n.01", ("tool",)), 10)
    exact = [h for h in r.hits if h.tier == "exact"]
    assert len(exact) >= 3 and all("wrench" in h.caption.lower() for h in exact)
    assert r.hits[:len(exact)] == exact  # best tier first
    assert s.synset == "wrench.n.03"


def test_kinds_of_the_hypernym_stand_in_for_a_search_engine(debian_index):
    r = debian_index.search(ImageQuery("wrench", "hand tool", "hand_tool.n.01", ("hand tool",)), 10)
    assert r.fallback == "kinds of the hypernym"
    captions = " ".join(h.caption.lower() for h in r.hits)
    assert "hammer" in captions and "screwdriver" in captions
    assert "wrench" not in captions  # the word itself says nothing about the sense


def test_a_query_that_finds_little_says_so(debian_index):
    r = debian_index.search(ImageQuery("pen", "correctional institution",
                                       "correctional_institution.n.01", ("correctional institution",)), 10)
    assert len(r.hits) < 10
    assert r.fallback in ("kinds of the hypernym", "nothing found")
    nothing = debian_index.search(ImageQuery.plain("zzzqqq"), 5)
    assert nothing.hits == [] and nothing.fallback == "nothing found"


def test_search_is_deterministic_and_excludes(debian_index):
    q = ImageQuery("washer", "fastener", "fastener.n.02", ("fastener",))
    a = debian_index.search(q, 8)
    b = debian_index.search(q, 8, exclude={a.hits[0].path})
    assert [h.path for h in a.hits] == [h.path for h in debian_index.search(q, 8).hits]
    assert a.hits[0].path not in [h.path for h in b.hits]


def test_user_folder_captions_from_txt_or_file_name(tmp_path):
    folder = tmp_path / "mine"
    _png(folder / "IMG_0001.png")
    (folder / "IMG_0001.txt").write_text("My grandmother's teapot\nsecond line ignored\n")
    _png(folder / "kitchen" / "red_spatula-2.png")
    (folder / "notes.md").write_text("not an image")
    reg = FolderRegistry(tmp_path / "learning")
    root, n = reg.add(folder)
    assert n == 2 and reg.folders() == [root]
    reg.add(folder)  # twice is once
    assert reg.folders() == [root]
    idx = CaptionIndex([user_corpus(root)], tmp_path / "idx.json")
    assert [Path(h.path).name for h in idx.search("teapot", 5).hits] == ["IMG_0001.png"]
    hit = idx.search("spatula", 5).hits
    assert [Path(h.path).name for h in hit] == ["red_spatula-2.png"] and "kitchen" in hit[0].caption


def test_adding_a_missing_or_empty_folder_is_refused(tmp_path):
    reg = FolderRegistry(tmp_path / "learning")
    with pytest.raises(errors.InvalidArgument, match="no such folder"):
        reg.add(tmp_path / "nope")
    (tmp_path / "empty").mkdir()
    with pytest.raises(errors.InvalidArgument, match="no images"):
        reg.add(tmp_path / "empty")
    assert reg.folders() == []


def test_the_index_is_rebuilt_when_a_folder_changes(tmp_path):
    folder = tmp_path / "pics"
    _png(folder / "kettle.png")
    cache = tmp_path / "idx.json"
    assert len(CaptionIndex([user_corpus(folder)], cache)) == 1
    _png(folder / "toaster.png")
    idx = CaptionIndex([user_corpus(folder)], cache)
    assert len(idx) == 2 and idx.search("toaster", 3).hits


def test_wordnet_ids():
    assert wnid_synset("n03481172") == "hammer.n.02"
    assert synset_wnid("hammer.n.02") == "n03481172"
    with pytest.raises(errors.InvalidArgument):
        wnid_synset("hammer")


def test_wnid_corpus_answers_by_meaning(tmp_path):
    root = tmp_path / "photos"
    _png(root / f"{synset_wnid('hammer.n.02')}_1_hammer.png")
    _png(root / f"{synset_wnid('screwdriver.n.01')}_7_screwdriver.png")
    _png(root / synset_wnid("banana.n.02") / "b1.png", (230, 220, 40))
    src = WordNetIdSource(root)
    assert len(src.images()) == 3
    r = src.search(ImageQuery("wrench", "hand tool", "hand_tool.n.01", ("hand tool",)), 10)
    assert sorted(h.synset for h in r.hits) == ["hammer.n.02", "screwdriver.n.01"]
    assert {h.tier for h in r.hits} == {"kind"}
    fruit = src.search(ImageQuery("durian", "edible fruit", "edible_fruit.n.01", ("edible fruit",)), 10)
    assert [h.synset for h in fruit.hits] == ["banana.n.02"]
    assert src.search("hammer", 5).hits[0].synset == "hammer.n.02"
    with pytest.raises(errors.NotFound):
        WordNetIdSource(tmp_path / "missing")


def test_multisource_takes_better_tiers_first(tmp_path, debian_index):
    root = tmp_path / "photos"
    _png(root / f"{synset_wnid('hammer.n.02')}_1_hammer.png")
    both = MultiSource([debian_index, WordNetIdSource(root)])
    r = both.search(ImageQuery("wrench", "hand tool", "hand_tool.n.01", ("hand tool",)), 6)
    tiers = [h.tier for h in r.hits]
    assert tiers == sorted(tiers, key=["exact", "hypernym", "kind"].index)
    assert any(h.source.startswith("wnid:") for h in r.hits)
