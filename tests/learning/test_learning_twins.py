"""Twin classes: one thing the network was taught under two WordNet names.

ImageNet's "sunglass" class (WordNet: a burning lens) holds the same photos as its
"sunglasses" class, its "maillot" (tights for dancers) the same swimsuits as "maillot,
tank suit". The network splits its probability between such twins as it likes; counted
under one sense only, that split decided "sunglasses" clearly and wrongly (the lens) on
photos of dark glasses (bench_learning_photos.py, the network blinded to the true sense).
These tests read the real network's classifier head.
"""

from __future__ import annotations

import numpy as np
import pytest

from homekb.learning.choose import assess
from homekb.learning.classifier import (ClassView, covered_classes, imagenet_synsets, sense_mass,
                                        twin_classes)
from homekb.learning.features import EfficientNetLite2
from homekb.learning.scoring import SenseScore
from homekb.learning.senses import senses_of


@pytest.fixture(scope="module")
def twins():
    return twin_classes(EfficientNetLite2().classifier_weights()[0])


def _pairs(twins) -> set[tuple[str, str]]:
    names = imagenet_synsets()
    return {tuple(sorted((names[a], names[b]))) for a, bs in twins.items() for b in bs}


def test_the_network_s_twins_are_found_from_its_own_head(twins):
    pairs = _pairs(twins)
    assert ("sunglass.n.01", "sunglasses.n.01") in pairs       # plural folded
    assert ("maillot.n.01", "maillot.n.02") in pairs
    assert ("missile.n.01", "projectile.n.01") in pairs
    # alike-named different things are not twins: the crane bird and the crane machine,
    # the cornet and the French horn (both "horn")
    assert ("crane.n.04", "crane.n.05") not in pairs
    assert ("cornet.n.01", "french_horn.n.01") not in pairs
    assert len(pairs) < 20


def test_a_sense_s_mass_counts_the_twins_of_its_classes(twins):
    names = imagenet_synsets()
    probs = np.zeros(1000)
    probs[names.index("sunglass.n.01")] = 0.9       # the network's "burning lens" class
    assert sense_mass(probs, "sunglasses.n.01") == 0.0                  # without the twins
    assert sense_mass(probs, "sunglasses.n.01", twins) == pytest.approx(0.9)
    assert sense_mass(probs, "sunglass.n.01", twins) == pytest.approx(0.9)
    assert len(covered_classes("sunglasses.n.01", twins)) == 2
    assert covered_classes("dog.n.01", twins) == covered_classes("dog.n.01")   # no twins there


def test_a_twin_split_no_longer_decides_between_the_twins_senses(twins):
    """Dark glasses whose pictures favour the spectacles sense slightly; the network puts
    0.9 on its "sunglass" class. Counted under the lens only, the lens wins clearly
    (clear but wrong); with the twins both senses get the 0.9 and the pictures decide."""
    names = imagenet_synsets()
    probs = np.zeros(1000)
    probs[names.index("sunglass.n.01")] = 0.9
    glasses, lens = sorted(senses_of("sunglasses"), key=lambda s: s.synset != "sunglasses.n.01")

    def scores(tw):
        return [SenseScore(s, score, 10, (), evidence=8.0,
                           view=ClassView(len(covered_classes(s.synset, tw)), sense_mass(probs, s.synset, tw)))
                for s, score in ((glasses, 0.04), (lens, -0.01))]

    before = assess(scores(None), 0.06, absolute=True, classifier_weight=0.5, objects_only=True)
    assert before.case == "clear" and before.ranked[0].sense.synset == "sunglass.n.01"
    after = assess(scores(twins), 0.06, absolute=True, classifier_weight=0.5, objects_only=True)
    assert after.ranked[0].sense.synset == "sunglasses.n.01"
    assert after.combined[0] - after.combined[1] == pytest.approx(0.05)


def test_a_wider_margin_where_the_network_recognises_no_sense():
    """The network sees none of the word's senses (a thing it was never taught): the
    pictures and nearness alone decide, and a lead that would be clear with the
    network's support is asked about (bench: clear-but-wrong 4.8 -> 3.1 % on the photos
    with the network blinded); where it recognises a sense the usual margin holds."""
    glasses, lens = sorted(senses_of("sunglasses"), key=lambda s: s.synset != "sunglasses.n.01")

    def scores(mass, image=0.05):
        return [SenseScore(glasses, image, 10, (), evidence=8.0, view=ClassView(1, mass)),
                SenseScore(lens, 0.0, 10, (), evidence=8.0, view=ClassView(1, 0.0))]

    unseen = assess(scores(0.01), 0.045, absolute=True, classifier_weight=1.0, objects_only=True,
                    unseen_extra=0.02)
    assert unseen.case == "close" and unseen.threshold == pytest.approx(0.065)
    assert "recognises none" in unseen.why
    assert assess(scores(0.01), 0.045, absolute=True, classifier_weight=1.0, objects_only=True,
                  unseen_extra=0.0).case == "clear"
    # the network recognises the glasses (0.06 >= UNSEEN_MASS): 0.06 ahead is clear at 0.045
    seen = assess(scores(0.06, image=0.0), 0.045, absolute=True, classifier_weight=1.0, objects_only=True,
                  unseen_extra=0.02)
    assert seen.case == "clear" and seen.margin == pytest.approx(0.06)
