"""Moving objects in pybullet (issue 16): a person moves the soda between commands; the robot
with memory looks where it has seen the soda before asking, the robot that keeps only
"now" asks; what the user tells it is taken only with memory. Episode moves and tells
are checked when the file is read."""

from __future__ import annotations

import pytest

from homekb.brain import open_brain
from homekb_sim.episode import EpisodeError, load_episode
from homekb_sim.reasoner import Reasoner
from homekb_sim.runner import run_episode

SODA = "soda"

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


@pytest.fixture(scope="module")
def remembered(episode, tmp_path_factory):
    """The episode run with memory, and what its KB says afterwards of the soda's history
    (asked before the KB closes: one KB open at a time)."""
    with open_brain(tmp_path_factory.mktemp("brain"), world=episode.world_path) as brain:
        run = run_episode(episode, Reasoner(brain, episode.policy))
        history = brain.history(SODA)
        by_step = {p.label: p for p in history if p.source == "saw"}
        step2, step3 = by_step["step 2"], by_step["step 3"]
        between = ((step2.last_seen or step2.since) + step3.since) / 2
        answers = {q: brain.say(q, answers=[]) for q in
                   ("Where was the soda at step 2?", "where was the soda during step three", "Where was the soda at step 9?")}
        at_a_time = brain.where_was(SODA, between)
    return run, history, at_a_time, answers


def test_memory_looks_where_it_saw_the_soda_before_asking(remembered):
    run = remembered[0]
    assert all(c.ok for c in run.commands), [c.message for c in run.commands]
    third, fourth = run.commands[2], run.commands[3]
    assert asks(third) == []                                   # the sideboard, from history
    assert [look.split(":")[0] for look in looks(third)] == ["Look at the dining table", "Look at the sideboard"]
    assert fourth.told and "kitchen table" in fourth.told[0]
    assert "memory_conflict" in [e.label for e in fourth.interpretation.record.transcript]
    assert looks(fourth)[0].startswith("Look at the kitchen table")   # the user's word, chosen first


def test_sightings_carry_their_step_and_history_answers_at_a_step_and_at_a_clock_time(remembered):
    # Each step's sightings are labelled "step N" (a sighting at a new step starts a placement
    # of its own); "where was the soda at step 2?" and where_was at a time between steps 2
    # and 3 answer from history: the dining table, where a person had put it before step 2.
    _, history, between, answers = remembered
    seen = [(p.label, p.place.label) for p in history if p.source == "saw"]
    assert ("step 2", "dining table") in seen and ("step 3", "sideboard") in seen
    assert [p.place.label for p in between] == ["dining table"]
    at2, at3, at9 = answers.values()
    assert at2.ok and "At step 2 the soda was on the dining table: I saw it there" in at2.message
    assert at3.ok and "At step 3 the soda was on the sideboard" in at3.message
    assert at9.ok and at9.message == "I did not see the soda at step 9."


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
