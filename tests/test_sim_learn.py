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


def test_learn_step_is_checked(tmp_path: Path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("learn:\n  - name: wrench\n    image: nowhere.png\n  - name: hammer\n"
                   "    image: tuxpaint:household/tools/wrench.png\n    truth: {on: sideboard}\n"
                   "commands: [Find the wrench]\n")
    with pytest.raises(EpisodeError) as exc:
        load_episode(bad)
    messages = [str(e) for e in exc.value.errors]
    assert any("learn[0].image: no such image file" in m for m in messages)
    assert any("learn[0]: an object learned with no 'where' needs 'truth'" in m for m in messages)
    assert any("learn[1].name: world 'thesis_house' already has 'hammer'" in m for m in messages)
