"""Issue 15's failure kinds end to end, on pictures drawn here: a whole analysis (caption
search, colour features, scores, evidence) and the choice, not scores written by hand
(test_learning_uncertainty.py has those, one rule at a time)."""

from __future__ import annotations

from pathlib import Path

import pytest
from PIL import Image, ImageDraw

from homekb.api.questions import ScriptedUser
from homekb.learning.captions import CaptionIndex, user_corpus
from homekb.learning.choose import decide
from homekb.learning.features import ColourHistogram
from homekb.learning.learner import Learner
from homekb.testing.senses import TruthfulSenseUser


def _shape(path: Path, colour, kind: str = "bar") -> Path:
    im = Image.new("RGB", (96, 96), (255, 255, 255))
    d = ImageDraw.Draw(im)
    (d.rectangle((20, 40, 76, 56), fill=colour) if kind == "bar" else d.ellipse((16, 16, 80, 80), fill=colour))
    im.save(path)
    return path


def _learner(root: Path, data: Path, **kw) -> Learner:
    src = CaptionIndex([user_corpus(root)], cache_file=data / "captions.json")
    return Learner(None, data_dir=data, source=src, backbone=ColourHistogram(), images=3, classifier=False, **kw)


@pytest.fixture(scope="module")
def tools(tmp_path_factory) -> Path:
    """Pictures of hand tools only: no picture shows a sprain or a pulling movement."""
    root = tmp_path_factory.mktemp("tools")
    for i, shade in enumerate((0, 8, 16)):
        _shape(root / f"spanner-{i}.png", (90 + shade, 90 + shade, 100 + shade))
        _shape(root / f"hammer-{i}.png", (120 + shade, 70, 40))
    return root


def test_a_sense_no_picture_shows_is_asked_about_not_beaten(tools, tmp_path):
    shown = _shape(tmp_path / "grey_thing.png", (95, 95, 105))
    learner = _learner(tools, tmp_path / "data")
    a = learner.analyse("wrench", shown)
    found = {s.sense.synset: s.images for s in a.scores}
    assert found["wrench.n.03"] > 0 and found["wrench.n.01"] == 0 and found["twist.n.09"] == 0
    # the objects_only rule would settle it (one physical sense); without it the
    # picture-less senses are a reason to ask, not a margin of 1.0 for the spanner
    plain = _learner(tools, tmp_path / "data", objects_only=False)
    asm = plain.assess(a)
    assert asm.case == "uncertain" and asm.margin is None
    user = TruthfulSenseUser("wrench.n.01", a.senses)   # it was a sprain after all
    d = decide(asm, user)
    assert len(user.asked) == 1 and d.sense.synset == "wrench.n.01" and d.decided_by == "user"


@pytest.fixture(scope="module")
def frogs(tmp_path_factory) -> Path:
    """Green tree frogs and brown toads, captioned by what they are."""
    root = tmp_path_factory.mktemp("frogs")
    for i, shade in enumerate((0, 6, 12)):
        _shape(root / f"tree_frog-{i}.png", (40 + shade, 170 + shade, 60), "disk")
        _shape(root / f"tree_toad-{i}.png", (45 + shade, 165 + shade, 65), "disk")
        _shape(root / f"frog-{i}.png", (60 + shade, 150, 70 + shade), "disk")
    return root


def test_an_answer_two_senses_share_gets_the_glosses_not_a_guess(frogs, tmp_path):
    shown = _shape(tmp_path / "green.png", (42, 168, 62), "disk")
    learner = _learner(frogs, tmp_path / "data", ask="always")
    a = learner.analyse("tree frog", shown)
    assert {s.sense.synset for s in a.scores} == {"tree_toad.n.01", "tree_frog.n.02"}
    asm = learner.assess(a)
    user = ScriptedUser(["a tree frog", "the Old World one with suckers on the toes"])
    d = decide(asm, user, "always")
    # "a tree frog" names both senses: the robot reads out their glosses and asks again
    assert [q.label for q in user.asked][1] == "gloss"
    assert all(s.sense.gloss in user.asked[1].text for s in a.scores)
    assert d.sense.synset == "tree_frog.n.02" and d.decided_by == "user"
    nobody = decide(asm, ScriptedUser(["a tree frog"]), "always")
    assert nobody.sense is None and "several senses" in nobody.note   # never a guess
