"""The robot API in two places: the in-process brain and the gRPC client behave the same.

The simulation's one reasoner runs over either (``homekb_sim.reasoner.Reasoner``), so what it
asks must answer alike: commands with their dialog and plan (with and without the planned act
steps), parses, the places an answer names, a room's furniture, believed places.
"""

from __future__ import annotations

import inspect

import pytest

from homekb.api import errors
from homekb.api.robot import RobotAPI
from homekb.brain import Brain
from homekb.rpc.client import HomekbClient
from homekb_sim.reasoner import Reasoner

HW = "https://w3id.org/homekb/world#"
EXTRA = ("say", "parse", "learn")


@pytest.fixture(scope="module")
def brain(house_kb) -> Brain:
    return Brain(house_kb)


def _shape(result):
    """What a user sees of an interpretation: the dialog, the plan, the steps."""
    return (result.ok, result.message, [(e.label, e.question, e.answer) for e in result.record.transcript],
            [s.describe() for s in result.plan], [(s.kind, s.description) for s in result.record.steps])


def test_both_implement_the_robot_api(brain, remote):
    assert isinstance(brain, RobotAPI)
    assert isinstance(remote, RobotAPI)


@pytest.mark.parametrize("name", EXTRA)
def test_say_parse_learn_take_the_protocols_arguments(name):
    """Each implementation takes every argument the Protocol names, with its default (it may
    take more: the client's timeout)."""
    declared = inspect.signature(getattr(RobotAPI, name)).parameters
    for impl in (Brain, HomekbClient):
        got = inspect.signature(getattr(impl, name)).parameters
        for pname, p in declared.items():
            assert pname in got, f"{impl.__name__}.{name} lacks {pname}"
            assert got[pname].default == p.default, f"{impl.__name__}.{name}({pname}) default"
            assert got[pname].kind == p.kind, f"{impl.__name__}.{name}({pname}) kind"


def test_the_brain_exposes_declared_knowledge_methods_only(brain, house_kb):
    assert brain.default_locations("mug") == house_kb.default_locations("mug")
    with pytest.raises(AttributeError, match="close"):
        brain.close  # noqa: B018 (the facade's lifecycle is not the API's)


@pytest.mark.parametrize("command,answers", [
    ("Bring me the book", ["in the bedroom"]),
    ("Find a drink", ["the milk"]),
    ("Go to the kitchen", []),
    ("Go to the living room, take the soda, and place it on the coffee table", []),
])
@pytest.mark.parametrize("plan_acts", [True, False])
def test_say_is_the_same_in_process_and_over_grpc(brain, remote, command, answers, plan_acts):
    here = brain.say(command, answers=list(answers), plan_acts=plan_acts)
    there = remote.say(command, answers=list(answers), plan_acts=plan_acts)
    assert _shape(here) == _shape(there)


def test_a_plans_fallback_places_cross_the_wire(brain, remote):
    # the user names the kitchen; the KB believes the shelves: the find's fallback
    here = brain.say("Bring me the book from the kitchen")
    there = remote.say("Bring me the book from the kitchen")
    find = next(s for s in here.plan if s.action == "find")
    assert [p.name for p in find.fallback] == ["bedroom_shelf", "living_room_shelf"]
    assert here.plan == there.plan


def test_plan_acts_false_leaves_the_acts_to_the_executor(brain):
    full = brain.say("Bring me the book", answers=["in the bedroom"])
    bare = brain.say("Bring me the book", answers=["in the bedroom"], plan_acts=False)
    acts = [s for s in full.record.steps if s.kind == "act"]
    assert len(acts) == len(full.plan) == 5
    assert [s for s in bare.record.steps if s.kind == "act"] == []
    assert [s for s in full.record.steps if s.kind != "act"] == bare.record.steps
    assert [s.describe() for s in bare.plan] == [s.describe() for s in full.plan]


def test_parse_is_the_same(brain, remote):
    text = "Find the bottle of wine in the kitchen"
    assert [g.to_json() for g in brain.parse(text)] == [g.to_json() for g in remote.parse(text)]


def test_the_sims_reasoner_answers_alike_over_both(brain, remote):
    here, there = Reasoner(brain), Reasoner(remote)
    for said in ("on the shelf in the bedroom", "in the kitchen", "the fridge"):
        assert here.resolve_place(said) == there.resolve_place(said)
    assert here.furniture_in(HW + "kitchen") == there.furniture_in(HW + "kitchen")
    assert [p.label for p in here.furniture_in(HW + "kitchen")]
    assert here.known_places(HW + "makeup") == there.known_places(HW + "makeup")
    assert here.members(HW + "book") == there.members(HW + "book")
    for reasoner in (here, there):
        with pytest.raises(errors.PlaceNotUnderstood):
            reasoner.resolve_place("I don't know")
