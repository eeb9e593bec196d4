"""Learning end to end with the real network and the offline corpora, then finding the
new object through the command interpreter (learn-then-find, thesis 3.7.3)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from PIL import Image, ImageDraw, ImageFilter

from conftest import run_homekb
from homekb.api import errors
from homekb.api.questions import ScriptedUser
from homekb.dialog.interpret import Interpreter
from homekb.learning import Learner
from homekb.learning.captions import TUXPAINT_DIR
from homekb.learning.images import ImageError

WRENCH = TUXPAINT_DIR / "household" / "tools" / "wrench.png"


@pytest.fixture(scope="module")
def washer_picture(tmp_path_factory) -> Path:
    """A flat metal washer: a grey ring, drawn."""
    path = tmp_path_factory.mktemp("pics") / "washer.png"
    im = Image.new("RGB", (256, 256), (250, 250, 250))
    d = ImageDraw.Draw(im)
    for r, c in ((100, 120), (96, 150), (90, 170), (84, 160)):
        d.ellipse((128 - r, 128 - r, 128 + r, 128 + r), fill=(c, c, c + 5))
    d.ellipse((88, 88, 168, 168), fill=(250, 250, 250))
    im.filter(ImageFilter.GaussianBlur(1.5)).save(path)
    return path


def share_learning_cache(data: Path, learning_cache: Path) -> None:
    """Give a CLI's data directory the run's learning cache (features, rasters, caption
    index: all by content), as the Learn service's test does, so each picture goes
    through the network once per run; the KB itself stays the directory's own."""
    (learning_cache / "learning").mkdir(exist_ok=True)
    data.mkdir(parents=True, exist_ok=True)
    (data / "learning").symlink_to(learning_cache / "learning")


def sizes(kb):
    return {g.graph: g.triples for g in kb.graphs() if g.triples}


def find(kb, command, *answers):
    user = ScriptedUser(list(answers))
    result = Interpreter(kb).run(command, user)
    return result, [q.text for q in user.asked]


def test_learn_a_wrench_then_find_it(fresh_kb):
    """The one cold learning of the wrench: the KB's own, empty learning cache (the other
    tests that learn share the run's ``learning_cache``), so every picture is computed."""
    stages = []
    learner = Learner(fresh_kb, images=3)
    r = learner.learn("wrench", WRENCH, user=ScriptedUser([]), progress=lambda p: stages.append(p.stage))
    assert r.analysis.features_cached == 0 and r.analysis.features_computed > 0     # cold
    assert "features" in stages
    assert r.sense.synset == "wrench.n.03"          # the hand tool, by the pictures
    assert r.assessment.ranked[0].sense.synset == "wrench.n.03"
    assert all(s.images > 0 for s in r.analysis.scores)
    assert r.message == "I saved the wrench: it is a kind of hand tool."
    assert stages[0] == "senses" and "search" in stages and stages[-1] == "update"
    assert not fresh_kb.check()
    # Figure 3.15, dialog 1: the robot knows the wrench but not where it is.
    result, asked = find(fresh_kb, "Find the wrench.", "It is on the sideboard.")
    assert result.ok, result.message
    assert asked == ["Where can I find the wrench?"]
    assert result.plan[-1].action == "find" and result.plan[-1].target.name == "sideboard"
    # the synonym is understood at once
    result, _ = find(fresh_kb, "Find the spanner", "on the sideboard")
    assert result.ok and result.plan[-1].obj.name == "wrench"
    # learning it again is quick: every feature comes from the cache
    again = Learner(fresh_kb, images=3).analyse("wrench", WRENCH)
    assert again.features_computed == 0 and again.features_cached == r.analysis.features_computed


def test_learn_washer_as_a_seal_then_find_the_seal(fresh_kb, learning_cache, washer_picture):
    learner = Learner(fresh_kb, data_dir=learning_cache, images=3, ask="always")
    user = ScriptedUser(["no", "a flat disk that prevents leakage"])
    r = learner.learn("washer", washer_picture, user=user)
    assert r.sense.synset == "washer.n.02" and r.decision.decided_by == "user"
    assert 1 <= len(user.asked) <= 2
    assert [c.label for c in r.update.classes] == ["washer", "seal", "fastener", "restraint"]
    # Figure 3.15, dialog 5: "Find the seal" finds the washer, asking where it is.
    result, asked = find(fresh_kb, "Find the seal.", "It is on the armchair.")
    assert result.ok, result.message
    assert asked == ["Where can I find the washer?"]
    assert result.plan[-1].obj.name == "washer" and result.plan[-1].target.name == "armchair"
    # the washing machine is still the washing machine
    result, asked = find(fresh_kb, "Go to the washing machine")
    assert result.ok and result.plan[-1].target.name == "washing_machine"


def test_learn_with_a_place(fresh_kb, learning_cache):
    r = Learner(fresh_kb, data_dir=learning_cache, images=3).learn(
        "wrench", WRENCH, where="on the desk", user=ScriptedUser([]))
    assert r.update.placement.place.name == "desk"
    result, asked = find(fresh_kb, "Find the wrench")
    assert result.ok and asked == [] and result.plan[-1].target.name == "desk"


def test_bad_input_is_refused_before_anything_is_stored(fresh_kb, learning_cache, tmp_path):
    learner = Learner(fresh_kb, data_dir=learning_cache, images=3)
    before = sizes(fresh_kb)
    big = tmp_path / "huge.png"
    Image.new("1", (9000, 6000)).save(big)
    text = tmp_path / "notes.jpg"
    text.write_text("not a picture")
    with pytest.raises(ImageError, match="too large"):
        learner.learn("wrench", big)
    with pytest.raises(ImageError, match="not an image"):
        learner.learn("wrench", text)
    with pytest.raises(errors.NotFound, match="no noun 'blorfing'"):
        learner.learn("blorfing", WRENCH)
    with pytest.raises(errors.NotFound, match="moon"):
        learner.learn("wrench", WRENCH, where="on the moon")
    with pytest.raises(errors.KBError):
        learner.learn("x'), halt, ('", WRENCH)
    assert sizes(fresh_kb) == before
    result, _ = find(fresh_kb, "Find the wrench")
    assert not result.ok and "don't know" in result.message


def test_cli_learn_and_images(tmp_path, monkeypatch, learning_cache):
    monkeypatch.setenv("HOMEKB_FEATURE_PACKS", "off")   # features computed, whatever this machine precomputed
    data = tmp_path / "data"
    share_learning_cache(data, learning_cache)
    done = run_homekb("learn", "--name", "wrench", "--image", str(WRENCH), "--images", "2",
                      "--where", "on the sideboard", "--answer", "a spanner", "--json",
                      data_dir=data, timeout=600)
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert out["sense"]["synset"] == "wrench.n.03"
    assert out["update"]["location"]["place"]["label"] == "sideboard"
    # the report separates what was found from what the network says (issue 15)
    assert all("evidence" in s and "classifier" in s for s in out["analysis"]["senses"])
    assert len(out["analysis"]["classified_as"]) == 3
    online = run_homekb("learn", "--name", "wrench", "--image", str(WRENCH), "--no-classifier",
                        "--server", "127.0.0.1:9", data_dir=data)
    assert online.returncode == 2 and "--no-classifier" in online.stderr     # the server's own setting
    # progress goes to stderr (a "[features]" line only where pictures are computed: the
    # shared cache may hold them all; the cold learning above checks that stage)
    assert "[senses]" in done.stderr and "[scores]" in done.stderr and "[update]" in done.stderr
    said = run_homekb("say", "Find the spanner", data_dir=data)
    assert said.returncode == 0 and "sideboard" in said.stdout
    bad = run_homekb("learn", "--name", "wrench", "--image", "/etc/hostname", data_dir=data)
    assert bad.returncode == 2 and "not an image file" in bad.stderr
    # the user's folders go into a data directory of their own: a folder registered in the
    # shared cache would join the corpus of every later learning in the run
    mine = tmp_path / "mine"
    pics = tmp_path / "pics"
    pics.mkdir()
    Image.new("RGB", (32, 32), (10, 120, 10)).save(pics / "green_zorblax.png")
    added = run_homekb("images", "add", str(pics), data_dir=mine)
    assert added.returncode == 0 and "1 image(s)" in added.stdout
    found = run_homekb("images", "search", "zorblax", "--json", data_dir=mine)
    assert [Path(h["path"]).name for h in json.loads(found.stdout)] == ["green_zorblax.png"]
    assert not (learning_cache / "learning" / "folders.json").exists()
    missing = run_homekb("images", "add", str(tmp_path / "nope"), data_dir=mine)
    assert missing.returncode == 2 and "no such folder" in missing.stderr
