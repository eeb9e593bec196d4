"""Learn steps in episodes (thesis Table 3.5, Figure 3.15): an object is learned from a
picture with the real network and the offline corpora, made to exist in pybullet, and then
found by the robot's camera."""

from __future__ import annotations

from pathlib import Path

import pytest

from conftest import REPO
from homekb_sim.episode import EpisodeError, load_episode
from homekb_sim.runner import run_episode

EPISODES = REPO / "episodes" / "table_3_5"
HW = "https://w3id.org/homekb/world#"


def test_learn_the_wrench_then_find_it_on_the_sideboard(learning_cache):
    episode = load_episode(EPISODES / "01_find_the_wrench.yaml")
    assert [s.object for s in episode.learn] == ["wrench"]
    assert "wrench" in [o.id for o in episode.world.objects]
    run = run_episode(episode, learning_data=learning_cache)
    assert run.ok, [c.message for c in run.commands]
    learned = run.learned[0]
    assert learned.learned.sense == "wrench.n.03" and learned.learned.instance == HW + "wrench"
    assert learned.placed.target == "sideboard"
    cmd = run.commands[0]
    # Figure 3.15, dialog 1: the robot knows what a wrench is, not where; it asks.
    assert [ex.question for ex in cmd.interpretation.record.transcript][0] == "Where can I find the wrench?"
    assert cmd.execution.found == {HW + "wrench": "wrench"}
    assert [d.action for d in cmd.execution.done] == ["move_to", "find"]
    assert "wrench" not in run.moved        # it really rested on the sideboard all along
    assert run.to_json()["learned"][0]["placed"] == {"on": "sideboard"}


def load_errors(tmp_path: Path, text: str) -> list[str]:
    """The error messages of loading an episode file with this text."""
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(EpisodeError) as exc:
        load_episode(bad)
    return [str(e) for e in exc.value.errors]


def test_learn_step_is_checked(tmp_path: Path):
    messages = load_errors(tmp_path, "learn:\n  - name: wrench\n    image: nowhere.png\n  - name: hammer\n"
                           "    image: tuxpaint:household/tools/wrench.png\n    truth: {on: sideboard}\n"
                           "commands: [Find the wrench]\n")
    assert any("learn[0].image: no such image file" in m for m in messages)
    assert any("learn[0]: an object learned with no 'where' needs 'truth'" in m for m in messages)
    assert any("learn[1].name: world 'thesis_house' already has 'hammer'" in m for m in messages)


#: The true sense of each of the eight objects (Table 3.3's senses marked in blue).
TRUE_SENSES = {"wrench": "wrench.n.03", "durian": "durian.n.02", "sponge": "sponge.n.01",
               "nail": "nail.n.02", "washer": "washer.n.02", "pitcher": "pitcher.n.02",
               "trunk": "trunk.n.02", "drill": "drill.n.01"}


def test_table_3_5_learn_the_eight_then_find_each(learning_cache):
    """Section 3.7.3 whole: eight objects learned from their pictures (real WordNet, the real
    network, the offline corpora), then the eight commands in pybullet."""
    episode = load_episode(EPISODES / "00_all_eight.yaml")
    run = run_episode(episode, learning_data=learning_cache)
    learned = {lr.step.name: lr for lr in run.learned}
    assert {n: lr.learned.sense for n, lr in learned.items()} == TRUE_SENSES
    # every sense question was answered by the user who knows the object, none unanswered
    assert all(a is not None for lr in run.learned for a in lr.answers)
    # the washing machine's round door stays close to the seal on the pictures: asked, whichever leads
    assert "automatic washer" in learned["washer"].asked[0] and "seal" in learned["washer"].asked[0]
    assert run.ok, [c.message for c in run.commands if not c.ok]
    dialogs = [[ex.question for ex in c.interpretation.record.transcript] for c in run.commands]
    found = [set(c.execution.found.values()) for c in run.commands]
    assert found == [{o} for o in ("wrench", "durian", "sponge", "nail", "washer", "pitcher", "trunk", "drill")]
    # Figure 3.15: 1 asks where the wrench is; 4 asks only the furniture in the bedroom; 5
    # reaches the washer through "seal"; 8 asks which tool, then the furniture in the lobby
    assert dialogs[0][0] == "Where can I find the wrench?"
    assert dialogs[3] == ["In which piece of furniture in the bedroom can I find the nail?"]
    assert dialogs[4][0] == "Where can I find the washer?"
    assert dialogs[7][0].startswith("Which tool do you want")
    assert dialogs[7][1] == "In which piece of furniture in the lobby can I find the drill?"
    # inherited or given places need no question about the place: the durian is fruit
    # (kept on an eating table or in the fridge: one question of options), the pitcher
    # was placed when taught, the sponge and the trunk are placed by the command
    assert [len(d) for d in dialogs[1:3]] == [1, 0] and dialogs[5] == [] and dialogs[6] == []
    assert dialogs[1][0].startswith("Is it on the ")


def test_a_learn_step_sense_is_checked_against_wordnet(tmp_path: Path):
    messages = load_errors(tmp_path, "learn:\n  - name: wrench\n    image: tuxpaint:household/tools/wrench.png\n"
                           "    sense: drill.n.01\n    truth: {on: sideboard}\n"
                           "  - name: nail\n    image: tuxpaint:household/tools/wrench.png\n"
                           "    sense: nail.n.02\n    answers: [a fastener]\n    truth: {on: desk}\n"
                           "commands: [Find the wrench]\n")
    assert any("learn[0].sense: 'drill.n.01' is not a noun sense of 'wrench'" in m for m in messages)
    assert any("learn[1]: give 'answers' or 'sense'" in m for m in messages)
