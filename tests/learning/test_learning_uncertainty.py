"""The failure kinds of issue 15, each on pictures made here or shipped by Debian.

* senses that share their hypernyms got the same images and tied (two robins);
* a sense whose images come from broad hypernyms or loose captions won by a margin no
  question is asked at (its evidence is now weighed);
* a sense with no images read as a margin of 1.0 for its rival;
* an answer naming two senses ("a tree frog") picked one of them;
* the network's own 1,000-class view went unused.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image, ImageDraw

from homekb.api.questions import ScriptedUser
from homekb.learning.captions import TUXPAINT_DIR, CaptionIndex, user_corpus
from homekb.learning.choose import assess, decide
from homekb.learning.classifier import ClassView, classes_under, imagenet_synsets, sense_mass
from homekb.learning.features import ColourHistogram
from homekb.learning.learner import Learner
from homekb.learning.scoring import SenseScore, describe_evidence, score_sense
from homekb.learning.senses import senses_of, synset_info
from homekb.learning.sources import ImageHit
from homekb.testing.senses import TruthfulSenseUser

LEMON = TUXPAINT_DIR / "food" / "fruit" / "lemon.png"


def _disk(path: Path, colour, background=(255, 255, 255)) -> Path:
    im = Image.new("RGB", (96, 96), background)
    ImageDraw.Draw(im).ellipse((12, 12, 84, 84), fill=colour)
    im.save(path)
    return path


@pytest.fixture(scope="module")
def birds(tmp_path_factory) -> tuple[Path, Path]:
    """A folder of captioned pictures: red-breasted robins, American robins (brown),
    thrushes (grey), and a red robin to learn from."""
    root = tmp_path_factory.mktemp("birds")
    for i, shade in enumerate((0, 3, 6)):
        _disk(root / f"redbreast-{i}.png", (205 + shade, 68 + shade, 36 + shade))
        _disk(root / f"american_robin-{i}.png", (110 + shade, 85, 50 + shade))
        _disk(root / f"thrush-{i}.png", (140 + shade, 140 + shade, 140 + shade))
    shown = _disk(tmp_path_factory.mktemp("shown") / "robin.png", (210, 70, 35))
    return root, shown


def _learner(root: Path, data: Path, **kw) -> Learner:
    src = CaptionIndex([user_corpus(root)], cache_file=data / "captions.json")
    return Learner(None, data_dir=data, source=src, backbone=ColourHistogram(), images=3, classifier=False, **kw)


def test_senses_sharing_their_hypernyms_no_longer_tie(birds, tmp_path):
    root, shown = birds
    thesis = _learner(root, tmp_path, own_queries=False).analyse("robin", shown)
    a, b = thesis.scores            # robin.n.01 (Old World), robin.n.02 (American)
    assert [h.path for h in a.hits] == [h.path for h in b.hits]      # the same thrushes
    assert a.score == pytest.approx(b.score)
    ours = _learner(root, tmp_path).analyse("robin", shown)
    old_world, american = ours.scores
    assert any("redbreast" in h.path for h in old_world.hits)
    assert any("american_robin" in h.path for h in american.hits)
    assert old_world.score > american.score
    # the thrushes both found weigh half for each; the report says so
    assert old_world.shared >= 3 and old_world.evidence < old_world.images
    assert "shared with other senses" in describe_evidence(old_world)
    asm = _learner(root, tmp_path).assess(ours)
    assert asm.ranked[0].sense.synset == "robin.n.01"


def _hits(n: int, tier: str, tag: str) -> list[ImageHit]:
    return [ImageHit(f"/{tag}/{i}.png", tag, "test", tier) for i in range(n)]


def test_broad_hypernyms_and_loose_captions_are_weak_evidence():
    s = senses_of("binder")[2]                     # the ring binder
    rng = np.random.default_rng(7)
    shown = rng.normal(size=16)
    hits = _hits(4, "kind", "broad")
    vectors = {h.path: rng.normal(size=16) for h in hits}
    empty = (synset_info("entity.n.01"), (), [], "nothing found", {})
    broad = (synset_info("artifact.n.01"), ("binder artifact",), hits, "kinds of the hypernym", {"kind": 4})
    exact = [ImageHit(h.path, h.caption, h.source, "exact") for h in hits]   # the same files
    own = (synset_info(s.synset), ("binder ring-binder",), exact, None, {"exact": 4})
    weak = score_sense(s, shown, [empty, empty, empty, broad], vectors, shared={})
    strong = score_sense(s, shown, [own], vectors, shared={})
    assert weak.score == pytest.approx(strong.score)              # same pictures, same similarity
    assert weak.evidence == pytest.approx(4 * 0.4 * 0.5)          # third hypernym set, kinds only
    assert strong.evidence == pytest.approx(4.0)
    halved = score_sense(s, shown, [own], vectors, shared={h.path: 2 for h in hits})
    assert halved.evidence == pytest.approx(2.0) and halved.shared == 4
    # the weakly backed sense wins on similarity, yet the robot asks instead of trusting it
    senses = senses_of("binder")
    scores = [SenseScore(senses[0], -0.02, 10, (), evidence=8.0), SenseScore(senses[1], -0.03, 10, (), evidence=8.0),
              SenseScore(senses[2], 0.09, 4, (), evidence=weak.evidence), SenseScore(senses[3], 0.0, 10, (), evidence=8.0)]
    a = assess(scores, 0.025, absolute=True)
    assert a.case == "uncertain" and a.ranked[0].sense.synset == senses[2].synset
    assert "rests on 0.8 image(s)" in a.why


def test_a_sense_with_no_images_is_asked_about_not_beaten():
    wrench = senses_of("wrench")
    scores = [SenseScore(wrench[0], None, 0, (), evidence=0.0), SenseScore(wrench[1], 0.05, 12, (), evidence=9.0),
              SenseScore(wrench[2], None, 0, (), evidence=0.0)]
    a = assess(scores, 0.025, absolute=True)
    assert a.case == "uncertain" and a.margin is None and a.doubt.synset == "wrench.n.01"
    user = TruthfulSenseUser("wrench.n.01", wrench)
    d = decide(a, user)
    assert len(user.asked) == 1 and "a sharp strain on muscles or ligaments" in user.asked[0].text
    assert d.sense.synset == "wrench.n.01" and d.decided_by == "user"
    assert decide(a, None).sense.synset == "twist.n.09"      # nobody to ask: the best score


def test_a_picture_shows_a_thing_not_an_abstraction():
    wrench = senses_of("wrench")       # sprain and twist are no physical things; the spanner is
    scores = [SenseScore(s, v, 10, (), evidence=9.0) for s, v in zip(wrench, (0.2, 0.3, 0.1))]
    a = assess(scores, 0.025, absolute=True, objects_only=True)
    assert a.case == "one_thing" and a.ranked[0].sense.synset == "wrench.n.03"
    d = decide(a, ScriptedUser([]))
    assert d.sense.synset == "wrench.n.03" and not d.asked and "physical thing" in d.note
    # ask="always" still confirms it
    d = decide(a, ScriptedUser(["yes"]), ask="always")
    assert [q.label for q, _ in d.asked] == ["confirm"] and d.decided_by == "user"


def test_an_answer_naming_two_senses_gets_a_follow_up_not_a_guess():
    frog = senses_of("tree frog")      # tree_toad.n.01 and tree_frog.n.02 both go by "tree frog"
    scores = [SenseScore(s, v, 10, (), evidence=9.0) for s, v in zip(frog, (0.031, 0.03))]
    a = assess(scores, 0.025, absolute=True)
    assert a.case == "close"
    user = ScriptedUser(["a tree frog", "the second one"])
    d = decide(a, user)
    assert [q.label for q in user.asked] == ["sense", "gloss"]
    assert frog[0].gloss in user.asked[1].text and frog[1].gloss in user.asked[1].text
    assert d.sense.synset == "tree_frog.n.02" and d.decided_by == "user"
    # no answer to the follow-up: learned as a plain object rather than guessed
    d = decide(a, ScriptedUser(["a tree frog"]))
    assert d.sense is None and "several senses" in d.note


def test_the_classifier_s_classes_map_onto_wordnet():
    names = imagenet_synsets()
    assert len(names) == 1000 and names[0] == "tench.n.01"
    washer = senses_of("washer")                   # person, seal, washing machine
    assert [len(classes_under(s.synset)) for s in washer] == [0, 0, 1]
    assert len(classes_under("dog.n.01")) > 100
    probs = np.zeros(1000)
    probs[names.index("washer.n.03")] = 0.9
    assert sense_mass(probs, "washer.n.03") == pytest.approx(0.9)
    assert sense_mass(probs, "washer.n.02") is None
    # the network sure of the washing machine outweighs a small similarity lead of the seal,
    # and settles it though the person sense found little
    scores = [SenseScore(washer[0], 0.00, 2, (), evidence=1.0, view=ClassView(0, None)),
              SenseScore(washer[1], 0.03, 10, (), evidence=9.0, view=ClassView(0, None)),
              SenseScore(washer[2], 0.01, 10, (), evidence=9.0, view=ClassView(1, 0.9))]
    a = assess(scores, 0.025, absolute=True, classifier_weight=0.1)
    assert a.case == "clear" and a.ranked[0].sense.synset == "washer.n.03"
    assert assess(scores, 0.025, absolute=True).case == "uncertain"    # without it: ask


def test_the_network_recognises_a_lemon_and_says_so(learning_cache, birds):
    root, _shown = birds
    src = CaptionIndex([user_corpus(root)], cache_file=learning_cache / "birds.json")
    learner = Learner(None, data_dir=learning_cache, source=src, images=3)
    a = learner.analyse("lemon", LEMON)
    assert a.classified_as[0][0] == "lemon.n.01"
    fruit = next(s for s in a.scores if s.sense.synset == "lemon.n.01")
    assert fruit.view.covers == 1 and fruit.mass > 0.5
    assert "the network puts" in describe_evidence(fruit) and "found no image" in describe_evidence(fruit)
    asm = learner.assess(a)
    assert asm.case == "clear" and asm.ranked[0].sense.synset == "lemon.n.01"
    assert decide(asm, ScriptedUser([])).asked == []
    # without the classifier nothing was found for any sense: the robot must ask
    assert Learner(None, data_dir=learning_cache, source=src, images=3, classifier=False).assess(a).case == "no_images"
