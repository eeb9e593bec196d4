"""Moving objects in pybullet (issue 16): a person moves the soda between commands; the robot
with memory looks where it has seen the soda before asking, the robot that keeps only
"now" asks; what the user tells it is taken only with memory. Episode moves and tells
are checked when the file is read."""

from __future__ import annotations

import pytest

from homekb_sim.episode import EpisodeError, load_episode
from homekb_sim.runner import run_episode

EPISODE = """
episode: test_soda_moves
world: thesis_house
seed: 3
commands:
  - say: Find the soda.
    user: {truthful: soda}
  - say: Find the soda.
    moves: [{soda: dining_table}]
    user: {truthful: soda}
  - say: Find the soda.
    moves: [{soda: sideboard}]
    user: {truthful: soda}
  - say: Find the soda.
    moves: [{soda: kitchen_table}]
    tell: I moved the soda to the kitchen table
    user: {truthful: soda}
"""


def asks(command) -> list[str]:
    return [s.description for s in command.interpretation.record.steps if s.kind == "ask"]


def looks(command) -> list[str]:
    return [s.description for s in command.interpretation.record.steps if s.description.startswith("Look at")]


@pytest.fixture(scope="module")
def episode(tmp_path_factory):
    path = tmp_path_factory.mktemp("moving") / "soda.yaml"
    path.write_text(EPISODE)
    return load_episode(path)


def test_memory_looks_where_it_saw_the_soda_before_asking(episode):
    run = run_episode(episode)
    assert all(c.ok for c in run.commands), [c.message for c in run.commands]
    third, fourth = run.commands[2], run.commands[3]
    assert asks(third) == []                                   # the sideboard, from history
    assert [look.split(":")[0] for look in looks(third)] == ["Look at the dining table", "Look at the sideboard"]
    assert fourth.told and "kitchen table" in fourth.told[0]
    assert "memory_conflict" in [e.label for e in fourth.interpretation.record.transcript]
    assert looks(fourth)[0].startswith("Look at the kitchen table")   # the user's word, chosen first


def test_the_robot_that_keeps_only_now_asks_and_ignores_what_it_is_told(episode):
    run = run_episode(episode, memory=False)
    third, fourth = run.commands[2], run.commands[3]
    assert [e.label for e in third.interpretation.record.transcript] == ["where_else"]
    assert fourth.told == []
    assert not looks(fourth)[0].startswith("Look at the kitchen table")


@pytest.mark.parametrize("moves, message", [
    ("[{durian: sofa}]", "no object 'durian'"),
    ("[{soda: kitchen}]", "no furniture 'kitchen'"),
    ("soda", "expected a list of {object: furniture}"),
])
def test_a_bad_move_is_named_with_its_place_in_the_file(tmp_path, moves, message):
    path = tmp_path / "bad.yaml"
    path.write_text(f"episode: bad\nworld: thesis_house\ncommands:\n  - say: Find the soda.\n    moves: {moves}\n")
    with pytest.raises(EpisodeError) as exc:
        load_episode(path)
    assert message in str(exc.value) and "commands[0].moves" in str(exc.value)


def test_an_episode_keys_an_answer_to_the_memory_conflict_question(tmp_path):
    # memory_conflict is a question label: an episode's keyed user answers it (no: look
    # where the user said first); an unknown label is still refused.
    path = tmp_path / "keyed.yaml"
    path.write_text("episode: keyed\nworld: thesis_house\ncommands:\n  - say: Find the soda.\n"
                    "    user: {keyed: {memory_conflict: [no], where_else: [on the sideboard]}}\n")
    assert load_episode(path).commands[0].user.keyed["memory_conflict"] == ("no",)
    path.write_text(path.read_text().replace("memory_conflict", "memory_conflct"))
    with pytest.raises(EpisodeError, match="did you mean 'memory_conflict'"):
        load_episode(path)
