"""Scores per sense (thesis 3.4.2) and their centring: what all the images found share
(an ImageNet network's "this is a line drawing") must not decide the sense."""

from __future__ import annotations

import numpy as np
import pytest

from homekb.learning.scoring import background_of, score_sense, unit
from homekb.learning.senses import senses_of
from homekb.learning.sources import ImageHit

DURIAN = senses_of("durian")     # the tree, the fruit


def hits(prefix, n):
    return [ImageHit(f"{prefix}{i}.svg", prefix, "test", "exact") for i in range(n)]


def vectors():
    """Drawings: the tree sense's images are six near-copies of one line drawing (a tight
    cluster, so their plain cosine to any drawing is high); the fruit sense's are varied
    (each with the fruit direction e2 and its own e3 either way). The shown picture is a
    drawing of a fruit."""
    e = np.eye(4)
    v = {f"tree{i}.svg": 1.0 * e[0] + 0.05 * e[1] + 0.01 * i * e[3] for i in range(6)}
    v |= {f"fruit{i}.svg": 0.6 * e[0] + 0.5 * e[2] + (-1) ** i * 0.5 * e[3] for i in range(6)}
    shown = 0.8 * e[0] + 0.4 * e[2]
    return shown, v


def score(sense, prefix, shown, v, background=None):
    rows = [(sense.chain[0], (f"durian {prefix}",), hits(prefix, 6), None, {"exact": 6})]
    return score_sense(sense, shown, rows, v, background).score


def test_plain_cosines_follow_what_the_images_share():
    shown, v = vectors()
    tree, fruit = score(DURIAN[0], "tree", shown, v), score(DURIAN[1], "fruit", shown, v)
    assert tree > fruit                           # the thesis's score picks the tree


def test_centred_cosines_follow_what_tells_the_senses_apart():
    shown, v = vectors()
    bg = background_of(list(v.values()))
    assert bg == pytest.approx(np.mean([unit(x) for x in v.values()], axis=0))
    tree = score(DURIAN[0], "tree", shown, v, bg)
    fruit = score(DURIAN[1], "fruit", shown, v, bg)
    assert fruit > 0 > tree                       # centred: the fruit, as the picture shows


def test_per_set_scores_and_counts_survive_centring():
    shown, v = vectors()
    bg = background_of(list(v.values()))
    rows = [(DURIAN[1].chain[0], ("durian edible fruit",), hits("fruit", 3), None, {}),
            (DURIAN[1].chain[1], ("durian fruit",), hits("fruit", 6), "hypernym alone", {})]
    s = score_sense(DURIAN[1], shown, rows, v, bg)
    assert s.images == 6 and [x.images for x in s.sets] == [3, 6]
    assert all(x.score is not None for x in s.sets)
    assert background_of([]) is None


def test_networks_centre_by_default_and_histograms_do_not(tmp_path):
    from homekb.learning.choose import CENTRED_MARGINS, DEFAULT_MARGINS
    from homekb.learning.features import ColourHistogram, EfficientNetLite2
    from homekb.learning.learner import Learner

    net = Learner(None, data_dir=tmp_path, backbone=EfficientNetLite2())
    assert net.centre and net.margin == CENTRED_MARGINS["efficientnet-lite2"]
    hist = Learner(None, data_dir=tmp_path, backbone=ColourHistogram())
    assert not hist.centre and hist.margin == DEFAULT_MARGINS["colour-histogram"]
    plain = Learner(None, data_dir=tmp_path, backbone=EfficientNetLite2(), centre=False)
    assert plain.margin == DEFAULT_MARGINS["efficientnet-lite2"]
