"""The three houses besides the thesis house, in pybullet: each loads from its world file
alone (two of them without geometry: a generated plan) and runs its episode of twelve
commands of two to four clauses; the plan rules hold in the executed runs."""

from __future__ import annotations

import pytest

from conftest import REPO
from homekb_sim.episode import load_episode
from homekb_sim.runner import run_episode

EPISODES = REPO / "episodes"
HOUSES = {
    "small_flat": EPISODES / "small_flat" / "01_a_day_in_the_flat.yaml",
    "family_house": EPISODES / "family_house" / "01_a_family_saturday.yaml",
    "shared_house": EPISODES / "shared_house" / "01_house_chores.yaml",
}


def looked_at(cmd) -> list[str]:
    """The furniture the robot's camera looked at, in order ("Look at the shelf: ...")."""
    return [s.description.split(":", 1)[0][len("Look at the "):]
            for s in cmd.interpretation.record.steps if s.description.startswith("Look at the ")]


def asked(cmd) -> list[str]:
    return [e.question for e in cmd.interpretation.record.transcript]


def grasped(cmd) -> list[str]:
    return [d.description for d in cmd.execution.done if d.action == "grasp" and d.ok]


@pytest.fixture(scope="module", params=sorted(HOUSES))
def house_run(request):
    episode = load_episode(HOUSES[request.param])
    return request.param, run_episode(episode)


def test_every_command_of_the_house_succeeds(house_run):
    name, run = house_run
    assert len(run.commands) >= 10
    for cmd in run.commands:
        clauses = len(cmd.interpretation.goals)
        assert 2 <= clauses <= 4, cmd.say
        assert cmd.ok, f"{name}: {cmd.say}: {cmd.message}"
        assert all(c.ok for c in cmd.checks), [c.detail for c in cmd.checks if not c.ok]
    assert run.ok


def test_the_named_place_is_looked_at_before_the_kb_place(house_run):
    name, run = house_run
    say, named, believed = {
        # the user names a place the object is not at: the robot looks there (a room: at
        # each of its pieces of furniture) first, then where the KB believed it is
        "small_flat": ("Take the banana from the hallway and put it on the desk",
                       {"shoe rack", "hall table"}, "worktop"),
        "family_house": ("Take the drill from the garage shelf and put it on the kitchen table",
                         {"garage shelf"}, "workbench"),
        "shared_house": ("Take Ben's mug from the kitchen counter and put it on the mug rack",
                         {"kitchen counter"}, "ben's desk"),
    }[name]
    cmd = next(c for c in run.commands if c.say == say)
    looks = looked_at(cmd)
    assert set(looks[:len(named)]) == named, looks
    assert looks[len(named)] == believed, looks
    assert asked(cmd) == []
    assert len(grasped(cmd)) == 1


def test_chained_clauses_grasp_once_and_ask_at_most_once_per_thing(house_run):
    _, run = house_run
    for cmd in run.commands:
        assert len(grasped(cmd)) <= 1, cmd.say
        questions = asked(cmd)
        assert len(questions) == len(set(questions)), (cmd.say, questions)


def test_the_issues_commands_in_the_thesis_house():
    """The plans the issue found wrong, run in pybullet in the thesis house."""
    run = run_episode(load_episode(EPISODES / "plan_rules" / "01_the_thesis_house.yaml"))
    assert run.ok, [(c.say, c.message) for c in run.commands if not c.ok]
    apple, book, bowl, keys, milk = run.commands
    # the living room the user named is searched before the kitchen table the KB believed
    looks = looked_at(apple)
    assert looks[-1] == "kitchen table" and {"dining table", "sofa", "sideboard"} <= set(looks[:-1])
    assert asked(apple) == [] and len(grasped(apple)) == 1
    # "it" is the book grasped: no "Which book do you want?", no second grasp
    assert asked(book) == [] and len(grasped(book)) == 1
    # found once, grasped where it was found
    assert len(grasped(bowl)) == 1 and looked_at(bowl).count("kitchen table") == 1
    # the bedroom is searched before the one question, "where else?"
    steps = [s.description for s in keys.interpretation.record.steps]
    first_ask = next(i for i, d in enumerate(steps) if d.startswith("Ask "))
    bedroom = {"bed", "nightstand", "shelf", "dresser"}
    assert bedroom <= {d.split(":", 1)[0][len("Look at the "):] for d in steps[:first_ask]
                       if d.startswith("Look at the ")}
    assert len(asked(keys)) == 1 and "in the bedroom" in asked(keys)[0]
    assert len(grasped(milk)) == 1
