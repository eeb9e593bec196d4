"""Precomputed features (pack.py): a corpus's features computed once, ahead of any
learning, answer a new data directory's feature lookups, so its first learning runs the
network on the user's picture only; the caption index built ahead is taken too."""

from __future__ import annotations

import json

import numpy as np
from PIL import Image

from homekb.learning.captions import CaptionIndex, user_corpus
from homekb.learning.features import ColourHistogram, FeatureCache, FeaturePack, embed_files
from homekb.learning.images import load_image
from homekb.learning.pack import CAPTIONS_SEED, precompute

COLOURS = {"red_mug": (200, 30, 30), "green_cup": (30, 180, 40), "blue_bowl": (20, 40, 200)}


def _corpus(tmp_path):
    root = tmp_path / "pictures"
    root.mkdir()
    for name, rgb in COLOURS.items():
        Image.new("RGB", (40, 30), rgb).save(root / f"{name}.png")
    return root


def test_a_pack_answers_a_new_data_directory_and_nothing_is_computed(tmp_path):
    root = _corpus(tmp_path)
    net = ColourHistogram()
    steps = []
    r = precompute(net, out_dir=tmp_path / "packs", corpora=[user_corpus(root)],
                   progress=lambda d, t, m: steps.append(m))
    assert (r.images, r.computed, r.failed) == (3, 3, 0) and steps
    pictures = sorted(str(p) for p in root.glob("*.png"))
    fresh = FeatureCache(tmp_path / "data" / "features", packs=tmp_path / "packs")
    e = embed_files(pictures, net, fresh)
    assert (e.computed, e.cached, e.packed) == (0, 3, 3)
    for p in pictures:  # the packed rows are what the backbone computes
        assert np.allclose(e.vectors[p], net.embed([load_image(p).image])[0])
    # without the pack the same lookups compute every image
    bare = embed_files(pictures, net, FeatureCache(tmp_path / "other", packs=None))
    assert (bare.computed, bare.packed) == (3, 0)
    # a second build reuses the pack it wrote: nothing is computed again
    again = precompute(net, out_dir=tmp_path / "packs", corpora=[user_corpus(root)])
    assert (again.computed, again.reused) == (0, 3)


def test_a_missing_or_broken_pack_is_no_pack(tmp_path):
    (tmp_path / "packs").mkdir()
    (tmp_path / "packs" / "rgb-hist-8-v1.npz").write_bytes(b"not a pack")
    cache = FeatureCache(tmp_path / "features", packs=tmp_path / "packs")
    assert cache.get("rgb-hist-8-v1", "0" * 64) is None
    assert FeatureCache(tmp_path / "features", packs=tmp_path / "none").get("rgb-hist-8-v1", "0" * 64) is None
    FeaturePack.write(tmp_path / "packs" / "k.npz", {"a" * 64: np.ones(4, np.float32)})
    assert len(FeaturePack(tmp_path / "packs" / "k.npz")) == 1
    assert FeaturePack(tmp_path / "packs" / "k.npz").get("b" * 64) is None


def test_the_caption_index_built_ahead_is_taken_not_rebuilt(tmp_path):
    root = _corpus(tmp_path)
    precompute(ColourHistogram(), out_dir=tmp_path / "packs", corpora=[user_corpus(root)])
    seed = tmp_path / "packs" / CAPTIONS_SEED
    assert seed.is_file()
    reads = []

    def counting(folder):
        reads.append(folder)
        return user_corpus(root).reader(folder)

    corpus = user_corpus(root).__class__(user_corpus(root).name, root, counting)
    mine = tmp_path / "data" / "captions.json"
    index = CaptionIndex([corpus], cache_file=mine, seed_file=seed)
    assert [h.path for h in index.search("mug", 5).hits] == [str(root / "red_mug.png")]
    assert reads == [] and json.loads(mine.read_text()) == json.loads(seed.read_text())
    # other corpora than the seed's: built from the pictures, as before
    (root / "yellow_plate.png").write_bytes((root / "red_mug.png").read_bytes())
    other = CaptionIndex([corpus], cache_file=tmp_path / "data2" / "captions.json", seed_file=seed)
    assert len(other.entries()) == 4 and reads == [root]
