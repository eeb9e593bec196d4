"""The action classes: one module each, meeting the grammar by name and the simulation
by the kinds of subtask they plan."""

from __future__ import annotations

import pytest

from homekb.api.plan import SUBTASKS, Subtask
from homekb.dialog import actions
from homekb.dialog.actions import ACTIONS, Action
from homekb.dialog.interpret import Interpreter
from homekb.api.questions import ScriptedUser
from homekb.lang import commands


def test_every_action_the_grammar_says_has_a_module():
    assert set(ACTIONS) == set(commands.ACTIONS)
    for name, action in ACTIONS.items():
        assert isinstance(action, Action) and action.name == name
        module = getattr(actions, name)
        assert module.ACTION is action and module.ROLES is action.roles


def test_roles_name_slots_and_what_they_must_name():
    for action in ACTIONS.values():
        assert set(action.roles) <= {"object", "source", "destination"}, action.name
        assert set(action.roles.values()) <= {"object", "location", "furniture", "goal"}, action.name
    # go also reaches a world file's waypoints (the entrance, the dock)
    assert ACTIONS["go"].roles == {"destination": "goal"}
    assert ACTIONS["place"].roles["destination"] == "furniture"


def test_the_simulation_runs_every_kind_of_subtask():
    from homekb_sim.executor import Executor  # the simulation: pybullet, loaded only here

    for kind in SUBTASKS:
        assert callable(getattr(Executor, f"_{kind}", None)), kind


def test_every_subtask_is_said():
    for kind in SUBTASKS:
        assert Subtask(kind).describe()[0].isupper()
    with pytest.raises(KeyError):
        Subtask("dance").describe()


@pytest.mark.parametrize("text,kinds", [
    ("Go to the kitchen", ["move_to"]),
    ("Find the makeup", ["move_to", "find"]),
    ("take the makeup", ["move_to", "find", "grasp"]),
    ("Bring me the makeup", ["move_to", "find", "grasp", "move_to", "hand_over"]),
    ("Deliver the makeup to the desk", ["move_to", "find", "grasp", "move_to", "place"]),
    ("take the makeup and put it on the desk", ["move_to", "find", "grasp", "move_to", "place"]),
    ("put the makeup on the desk", ["move_to", "find", "grasp", "move_to", "place"]),
])
def test_each_action_plans_its_subtasks(house_kb, text, kinds):
    result = Interpreter(house_kb).run(text, ScriptedUser([]))
    assert result.ok, result.message
    assert [s.action for s in result.plan] == kinds


def test_place_after_take_uses_the_object_in_hand(house_kb):
    result = Interpreter(house_kb).run("take the makeup and put it on the desk", ScriptedUser([]))
    assert any(s.description == "The makeup is in my hand" for s in result.record.steps)
