"""The network's view for senses it was never taught (issue 15, "not known to the
network"): what it sees is placed in WordNet, and the sense whose chain it shares most is
favoured (classifier.sense_nearness, choose.NEAR_WEIGHT)."""

from __future__ import annotations

from homekb.learning.choose import assess
from homekb.learning.classifier import ClassView, classes_under, imagenet_synsets, sense_nearness
from homekb.learning.scoring import SenseScore
from homekb.learning.senses import senses_of

STOVE = {s.synset: s for s in senses_of("stove")}     # stove.n.01 the kitchen range, stove.n.02 a heater


def _seen(*names: str) -> list[tuple[int, float]]:
    index = {n: i for i, n in enumerate(imagenet_synsets())}
    return [(index[n], 1.0 / len(names)) for n in names]


def test_what_the_network_sees_is_placed_in_wordnet():
    # a kitchen range, which no ImageNet class is under: the network sees kitchen appliances
    seen = _seen("microwave.n.02", "dishwasher.n.01", "refrigerator.n.01")
    assert classes_under("stove.n.01") == ()
    kitchen, heater = sense_nearness(seen, "stove.n.01"), sense_nearness(seen, "stove.n.02")
    assert kitchen > heater > 0
    assert sense_nearness(_seen("dishwasher.n.01"), "dishwasher.n.01") == 1.0   # the class itself
    assert sense_nearness([], "stove.n.01") == 0.0


def _scores(seen, image_kitchen, image_heater):
    out = []
    for syn, score in (("stove.n.01", image_kitchen), ("stove.n.02", image_heater)):
        view = ClassView(len(classes_under(syn)), 0.0 if classes_under(syn) else None, sense_nearness(seen, syn))
        out.append(SenseScore(STOVE[syn], score, 20, (), evidence=20.0, view=view))
    return out + [SenseScore(s, -0.05, 20, (), evidence=20.0, view=ClassView(0, None, 0.0))
                  for syn, s in STOVE.items() if syn not in ("stove.n.01", "stove.n.02")]


def test_the_nearness_speaks_for_a_sense_the_network_was_never_taught():
    seen = _seen("microwave.n.02", "dishwasher.n.01", "refrigerator.n.01")
    # the pictures found lean a little to the heater; the network's view of the photo does not
    scores = _scores(seen, 0.010, 0.030)
    by_images = assess(scores, 0.06, absolute=True, classifier_weight=0.5, objects_only=True, near_weight=0.0)
    assert by_images.ranked[0].sense.synset == "stove.n.02"
    with_near = assess(scores, 0.06, absolute=True, classifier_weight=0.5, objects_only=True, near_weight=1.0)
    assert with_near.ranked[0].sense.synset == "stove.n.01"
    # without the classifier's view (classifier_weight 0) the nearness does not count either
    off = assess(scores, 0.06, absolute=True, classifier_weight=0.0, objects_only=True, near_weight=1.0)
    assert off.ranked[0].sense.synset == "stove.n.02"
    assert with_near.ranked[0].view.to_json()["near"] > with_near.ranked[1].view.to_json()["near"]
