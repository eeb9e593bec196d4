"""The question types: one module each (its templates, the answers it expects, how a
user who knows the truth answers it), and the truthful user that dispatches to them."""

from __future__ import annotations

import pytest

from homekb.api import questions
from homekb.api.questions import (LABELS, TYPES, Question, Truth, ask_aspect, ask_class, ask_general_pos,
                                  ask_options_pos, ask_specific_pos, ask_where_else, truthful_answer)
from homekb.api.questions import class_, options_pos
from homekb.lang.answers import EXPECTS, parse_answer
from homekb.paths import DEFAULT_WORLD
from homekb.testing.users import TruthfulUser
from homekb.world import load_world

#: one question of each template, as the refiner and the simulation ask them
ASKED = [
    ask_aspect("colour", "the cup"),
    ask_aspect("colour", "the cup", ["red", "blue"]),
    ask_class("cup"),
    ask_class("cup", ["red cup", "mug"]),
    class_.ask_which_place("shelf", ["shelf", "shelf"]),
    ask_general_pos("the ball"),
    ask_options_pos([("shelf", "bedroom"), ("shelf", "living room")], "a book"),
    ask_options_pos([("fridge", "kitchen"), ("sink", "kitchen")], "a cup"),
    ask_options_pos([("fridge", "kitchen"), ("sofa", "living room")], "a cup"),
    options_pos.ask_which_place("shelf", ["bedroom", "living room"], "the shelf"),
    ask_specific_pos("the toy", "living room", ["sofa", "armchair"]),
    ask_where_else("the soda", "I do not see the soda on the dining table."),
]


def test_labels_are_the_types_in_table_order():
    assert LABELS == ("aspect", "class", "general_pos", "options_pos", "specific_pos", "where_else",
                      "memory_conflict")
    assert all(TYPES[label].label == label for label in LABELS)


def test_each_type_expects_answers_the_answer_grammar_reads():
    for kind in TYPES.values():
        assert kind.expects and set(kind.expects) <= set(EXPECTS), kind.label


@pytest.mark.parametrize("q", ASKED, ids=lambda q: q.label)
def test_each_template_asks_what_its_type_expects(q):
    assert q.label in TYPES and q.expects in TYPES[q.label].expects
    assert q.text.endswith("?")


def test_the_templates_of_table_2_3():
    assert ask_class("drink").text == "Which drink do you want?"
    assert ask_options_pos([("shelf", "living room"), ("shelf", "bedroom")], "a book").text == \
        "Is it on the shelf in the living room or in the bedroom?"
    assert ask_specific_pos("a toy", "living room").text == \
        "In which piece of furniture in the living room can I find a toy?"
    assert ask_where_else("the soda").text == "Do you know where I can find it?"
    assert ask_where_else("the soda", "I do not see the soda.").text == \
        "I do not see the soda. Do you know where I can find it?"
    assert class_.ask_which_place("shelf", ["shelf", "shelf"]).text == \
        "Which shelf do you mean: the shelf or the shelf?"
    assert questions.restate(ask_general_pos("the ball")).text == \
        "Where can I find the ball? Please tell me a room or a piece of furniture."


ON_SOFA = Truth(label="teddy bear", colour="brown", namesakes=False, relation="on", place="sofa",
                room="living room", in_room=False)
ON_FLOOR = Truth(label="sock", colour="white", namesakes=False, relation="in", place="bedroom",
                 room="bedroom", in_room=True)


def test_each_type_answers_truthfully_in_its_own_way():
    assert truthful_answer(ask_aspect("colour", "the bear"), ON_SOFA) == "brown"
    assert truthful_answer(ask_class("toy"), ON_SOFA) == "the teddy bear"
    twin = Truth("cup", "red", True, "on", "fridge", "kitchen", False)
    assert truthful_answer(ask_class("cup"), twin) == "the red one"
    assert truthful_answer(ask_general_pos("the bear"), ON_SOFA) == "in the living room"
    assert truthful_answer(ask_where_else("the bear"), ON_SOFA) == "in the living room"
    assert truthful_answer(ask_specific_pos("the bear", "living room"), ON_SOFA) == "on the sofa"
    assert truthful_answer(ask_specific_pos("the sock", "bedroom"), ON_FLOOR) == "I don't know"
    offered = ask_options_pos([("sofa", "living room"), ("bed", "bedroom")], "the bear")
    assert truthful_answer(offered, ON_SOFA) == "on the sofa"
    rooms = ask_options_pos([("shelf", "living room"), ("shelf", "bedroom")], "the bear")
    assert truthful_answer(rooms, ON_SOFA) == "in the living room"
    elsewhere = ask_options_pos([("bed", "bedroom"), ("desk", "bedroom")], "the bear")
    assert truthful_answer(elsewhere, ON_SOFA) == "on the sofa"
    # a label of no type: the furniture it is at
    assert truthful_answer(Question("sense", "Which?", "choice"), ON_SOFA) == "on the sofa"


@pytest.mark.parametrize("q", ASKED, ids=lambda q: q.label)
def test_truthful_answers_parse_as_the_question_expects(q):
    parse_answer(truthful_answer(q, ON_SOFA), expects=q.expects)


def test_the_truthful_user_knows_the_world_file():
    world = load_world(DEFAULT_WORLD)
    user = TruthfulUser(world, "red_cup")
    # the world file: two cups, the red one on the kitchen table
    assert user.truth() == Truth("cup", "red", True, "on", "kitchen table", "kitchen", False)
    assert TruthfulUser(world, "sock").truth().in_room        # on the lobby's floor
    assert user.answer(ask_class("cup")) == "the red one"
    assert user.answer(ask_aspect("colour", "the cup")) == "red"
    assert [q.label for q in user.asked] == ["class", "aspect"]
