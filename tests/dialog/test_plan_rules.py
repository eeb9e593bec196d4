"""Plans that respect what the user says (issue 13), each rule in the thesis house and in
the small flat (kb/worlds/small_flat.yaml, loaded from its world file alone): the places
visited, the questions asked and the objects grasped."""

from __future__ import annotations

from pathlib import Path

import pytest

from homekb.api.questions import ScriptedUser
from homekb.dialog.interpret import Interpreter
from homekb.kb.knowledge import KnowledgeBase
from homekb.paths import DEFAULT_WORLD

FLAT = Path(__file__).resolve().parents[2] / "kb" / "worlds" / "small_flat.yaml"


@pytest.fixture(scope="module", params=["thesis", "flat"])
def home(request, tmp_path_factory):
    """(house name, KB), one house at a time (one KB is open per process): pytest runs
    every test with the thesis house, then every test with the flat."""
    name = request.param
    world = FLAT if name == "flat" else DEFAULT_WORLD
    with KnowledgeBase(tmp_path_factory.mktemp(name), world=world) as kb:
        yield name, kb


def say(kb, text, *answers):
    user = ScriptedUser(list(answers))
    result = Interpreter(kb).run(text, user)
    return result, user


def moves(result) -> list[str]:
    return [s.target.name for s in result.plan if s.action == "move_to"]


def grasps(result) -> list[str]:
    return [s.obj.name for s in result.plan if s.action == "grasp"]


def finds(result):
    return [s for s in result.plan if s.action == "find"]


def questions(user) -> list[str]:
    return [q.text for q in user.asked]


def said(result) -> list[str]:
    return [s.description[5:-1] for s in result.record.steps if s.description.startswith('Say "')]


# ------------------------------------------------------------ a source the user names

NAMED_FURNITURE = {
    # house: (command, object, the place named, the KB's belief, what the robot says)
    "thesis": ("Pick up the milk from the dining table", "milk", "dining_table", "fridge",
               "I thought the milk was in the fridge; I'll look on the dining table first"),
    "flat": ("Pick up the sponge from the worktop", "sponge", "worktop", "sink_cabinet",
             "I thought the sponge was in the sink cabinet; I'll look on the worktop first"),
}


def test_a_named_furniture_is_looked_at_first_and_the_kb_place_after(home):
    name, kb = home
    command, obj, named, believed, sentence = NAMED_FURNITURE[name]
    result, user = say(kb, command)
    assert result.ok, result.message
    assert questions(user) == []
    assert moves(result) == [named]
    (find,) = finds(result)
    assert find.target.name == named and [p.name for p in find.fallback] == [believed]
    assert grasps(result) == [obj]
    assert said(result) == [sentence]


NAMED_ROOM = {
    "thesis": ("Take the apple from the living room to the dining table", "apple", "living_room",
               "kitchen_table", "dining_table",
               "I thought the apple was on the kitchen table; I'll look in the living room first"),
    "flat": ("Take the apple from the kitchen to the desk", "apple", "kitchenette", "hall_table", "desk",
             "I thought the apple was on the hall table; I'll look in the kitchenette first"),
}


def test_a_named_room_is_searched_first_and_the_kb_place_after(home):
    name, kb = home
    command, obj, room, believed, dest, sentence = NAMED_ROOM[name]
    result, user = say(kb, command)
    assert result.ok, result.message
    assert questions(user) == []
    assert moves(result) == [room, dest]          # not the belief, nor back to it
    (find,) = finds(result)
    assert find.target.name == room and [p.name for p in find.fallback] == [believed]
    assert grasps(result) == [obj]
    assert said(result) == [sentence]


def test_a_named_place_the_kb_agrees_with_needs_no_fallback(home):
    name, kb = home
    command, obj, place = {"thesis": ("Take the soda from the sideboard", "soda", "sideboard"),
                           "flat": ("Take the towel from the bathroom shelf", "towel", "bathroom_shelf")}[name]
    result, user = say(kb, command)
    assert result.ok and questions(user) == [] and said(result) == []
    assert moves(result) == [place] and grasps(result) == [obj]
    assert finds(result)[0].fallback == ()


# ------------------------------------------------------------ "it"

IT = {
    # any book will do, all at the place named: the one grasped is "it"
    "thesis": ("Grasp a book from the bedroom shelf and place it on the desk", "bedroom_shelf", "desk"),
    "flat": ("Grasp a book from the nightstand and place it on the desk", "nightstand", "desk"),
}


def test_it_is_the_object_now_held_no_second_grasp_or_question(home):
    name, kb = home
    command, source, dest = IT[name]
    result, user = say(kb, command)
    assert result.ok, result.message
    assert questions(user) == []
    assert moves(result) == [source, dest]
    assert len(grasps(result)) == 1
    assert [s.action for s in result.plan] == ["move_to", "find", "grasp", "move_to", "place"]
    assert result.plan[-1].obj == result.plan[2].obj


# ------------------------------------------------------------ one question, one answer

FIND_THEN_PLACE = {
    # an object of no known place: asked once; "it" is then grasped where it was found
    "thesis": ("Find the salad bowl and place it on the coffee table", "on the dining table",
               "Where can I find the salad bowl?", "salad_bowl", "dining_table", "coffee_table"),
    "flat": ("Find the house keys and put them on the hall table", "on the shoe rack",
             "Where can I find the keys?", "keys", "shoe_rack", "hall_table"),
}


def test_find_then_place_asks_once_and_moves_once_to_each_place(home):
    name, kb = home
    command, answer, question, obj, place, dest = FIND_THEN_PLACE[name]
    result, user = say(kb, command, answer)          # one answer only: a second question fails
    assert result.ok, result.message
    assert questions(user) == [question]
    assert moves(result) == [place, dest]
    assert len(finds(result)) == 1 and grasps(result) == [obj]


def test_an_answer_given_once_holds_for_later_clauses_that_name_the_object(home):
    name, kb = home
    command, answer, question, obj, place = {
        "thesis": ("Find the salad bowl, then bring me the salad bowl", "on the dining table",
                   "Where can I find the salad bowl?", "salad_bowl", "dining_table"),
        "flat": ("Find the keys and then bring me the keys", "on the shoe rack",
                 "Where can I find the keys?", "keys", "shoe_rack"),
    }[name]
    result, user = say(kb, command, answer)
    assert result.ok, result.message
    assert questions(user) == [question]
    assert moves(result) == [place, "person"]
    assert grasps(result) == [obj]


def test_no_second_move_to_where_the_robot_is(home):
    name, kb = home
    command, place, obj = {"thesis": ("Go to the kitchen table and take the apple", "kitchen_table", "apple"),
                           "flat": ("Go to the worktop and pick up the rag", "worktop", "rag")}[name]
    result, user = say(kb, command)
    assert result.ok and questions(user) == []
    assert moves(result) == [place]
    assert grasps(result) == [obj]
    assert any(s.description == f"I am at the {result.plan[0].target.label} already"
               for s in result.record.steps)


# ------------------------------------------------------------ a room named for a find

def test_a_room_the_user_went_to_is_searched_before_any_question(home):
    name, kb = home
    room = {"thesis": "bedroom", "flat": "hallway"}[name]
    result, user = say(kb, f"Go to the {room} and find my keys")
    assert result.ok, result.message
    assert questions(user) == []
    assert moves(result) == [room]
    (find,) = finds(result)
    assert find.target.name == room and find.obj.name == "keys"


def test_a_room_named_in_the_find_itself_narrows_the_question(home):
    # "in the R" with no known place: the question is about the furniture in R, not
    # "where can I find it?" (thesis Table 2.4, "Find a toy in the living room")
    name, kb = home
    room_label = {"thesis": "bedroom", "flat": "hallway"}[name]
    result, user = say(kb, f"Find my keys in the {room_label}")
    assert questions(user)[0] == f"In which piece of furniture in the {room_label} can I find the keys?"


def test_take_then_bring_it_grasps_once(home):
    name, kb = home
    room = {"thesis": "kitchen", "flat": "kitchenette"}[name]
    result, user = say(kb, "Go to the kitchen, take the milk and bring it to me")
    assert result.ok, result.message
    assert questions(user) == []
    assert moves(result) == [room, "fridge", "person"]
    assert grasps(result) == ["milk"]
    assert [s.action for s in result.plan][-2:] == ["move_to", "hand_over"]


def test_find_then_pick_it_up_looks_and_grasps_once(home):
    name, kb = home
    obj, place = {"thesis": ("soda", "sideboard"), "flat": ("towel", "bathroom_shelf")}[name]
    label = obj.replace("_", " ")
    result, user = say(kb, f"Find the {label}, pick it up and put it on the desk")
    assert result.ok, result.message
    assert moves(result) == [place, "desk"]
    assert len(finds(result)) == 1 and grasps(result) == [obj]

