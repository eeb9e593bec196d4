"""Commands as people say them, over the thesis house (issue 14): several things in one
plan, a class by its use, "did you mean", pronouns across the sentences of one
conversation, refusals that say the right thing, and answers to the robot's questions as
people give them, with a follow-up that differs from the question that failed."""

from __future__ import annotations

import pytest

from homekb.api.questions import ScriptedUser
from homekb.dialog.conversation import Conversation
from homekb.dialog.interpret import CommandRefused, Interpreter, parse_goals


def say(kb, text, *answers):
    user = ScriptedUser(list(answers))
    return Interpreter(kb).run(text, user), user


def acts(result) -> list[str]:
    return [f"{s.action}:{s.obj.name}" for s in result.plan if s.obj is not None and s.action != "find"]


# ---- several things --------------------------------------------------------------

def test_a_book_and_a_cup_are_one_plan_of_two_trips(house_kb):
    """The robot has one arm (thesis 2.4): each thing is grasped and handed over in turn."""
    result, user = say(house_kb, "Bring me a book and a cup", "the novel", "the red one")
    assert result.ok, result.message
    assert [g.action for g in result.goals] == ["bring", "bring"]
    assert acts(result) == ["grasp:novel", "hand_over:novel", "grasp:red_cup", "hand_over:red_cup"]
    assert result.message == "Done: Bring me a book and a cup"


def test_find_the_milk_and_the_juice_looks_for_each(house_kb):
    result, _ = say(house_kb, "Find the milk and the juice")
    assert result.ok and [s.obj.name for s in result.plan if s.action == "find"] == ["milk", "juice"]


# ---- a class by its use ------------------------------------------------------------

def test_something_to_drink_is_a_drink(house_kb):
    result, user = say(house_kb, "Bring me something to drink", "the milk")
    assert result.ok and result.goals[0].object.referent.entity.name == "Drink"
    assert user.asked[0].text == "Which drink do you want?"
    assert acts(result)[0] == "grasp:milk"


def test_something_to_read_is_a_book(house_kb):
    (goal,) = parse_goals(house_kb, "I'd like something to read")
    assert goal.object.referent.entity.name == "Book"


def test_a_use_the_ontology_does_not_have_is_said_plainly(house_kb):
    result, user = say(house_kb, "Bring me something to wear")
    assert not result.ok and user.asked == []
    assert "I don't know anything to wear" in result.message
    assert "to drink" in result.message and "learn" not in result.message


# ---- did you mean ------------------------------------------------------------------

def test_did_you_mean_yes_goes_on_with_the_kb_word(house_kb):
    result, user = say(house_kb, "Find the bottel of wine", "yes")
    assert [q.text for q in user.asked] == ["Did you mean the bottle of wine?"]
    assert user.asked[0].label == "did_you_mean" and user.asked[0].expects == "yes_no"
    assert result.ok and result.goals[0].object.referent.entity.name == "bottle_of_wine"
    assert result.record.transcript[0].question == "Did you mean the bottle of wine?"


def test_did_you_mean_no_refuses_saying_the_word(house_kb):
    result, user = say(house_kb, "Find the bottel of wine", "no")
    assert not result.ok and not result.plan
    assert result.message.startswith("I don't know what a 'bottel of wine' is")


def test_did_you_mean_for_a_place(house_kb):
    result, user = say(house_kb, "Go to the kitchn", "yeah")
    assert user.asked[0].text == "Did you mean the kitchen?"
    assert result.ok and result.plan[0].target.name == "kitchen"


def test_without_someone_to_ask_the_refusal_asks(house_kb):
    """The ParseCommand RPC and `homekb parse` have no user: the refusal says it."""
    with pytest.raises(CommandRefused) as info:
        parse_goals(house_kb, "find the bottel of wine")
    assert str(info.value).endswith("Did you mean the bottle of wine?")


def test_an_answer_neither_yes_nor_no_is_asked_again_then_taken_as_no(house_kb):
    result, user = say(house_kb, "Find the bottel of wine", "banana", "hmm")
    assert len(user.asked) == 2 and user.asked[1].text != user.asked[0].text
    assert not result.ok


# ---- pronouns across sentences ----------------------------------------------------

def test_it_refers_to_the_thing_the_last_sentence_was_about(house_kb):
    conversation = Conversation(house_kb)
    first = conversation.say("Find the bottle of wine", ScriptedUser([]))
    assert first.ok
    second = conversation.say("Bring it to me", ScriptedUser([]))
    assert second.ok, second.message
    assert acts(second) == ["grasp:bottle_of_wine", "hand_over:bottle_of_wine"]
    third = conversation.say("Deliver it to me", ScriptedUser([]))
    assert third.ok and acts(third)[0] == "grasp:bottle_of_wine"


def test_them_refers_to_all_the_things_of_the_last_sentence(house_kb):
    conversation = Conversation(house_kb)
    conversation.say("Find the milk and the juice", ScriptedUser([]))
    result = conversation.say("Bring them to me", ScriptedUser([]))
    assert result.ok and acts(result) == ["grasp:milk", "hand_over:milk", "grasp:juice", "hand_over:juice"]


def test_it_refers_to_the_one_the_user_chose(house_kb):
    conversation = Conversation(house_kb)
    conversation.say("Find a book", ScriptedUser(["the dictionary"]))
    result = conversation.say("Bring it to me", ScriptedUser([]))
    assert result.ok and acts(result)[0] == "grasp:dictionary"


def test_it_with_nothing_said_before_is_refused(house_kb):
    result = Conversation(house_kb).say("Bring it to me", ScriptedUser([]))
    assert not result.ok and "'it' has nothing to refer to" in result.message


# ---- refusals ----------------------------------------------------------------------

def test_an_unknown_room_is_not_something_to_learn(house_kb):
    result, _ = say(house_kb, "Go to the garage")
    assert not result.ok and "learn --name" not in result.message
    assert "This house has no garage" in result.message
    for room in ("kitchen", "bedroom", "living room", "lobby"):
        assert room in result.message


def test_an_unknown_furniture_is_not_something_to_learn(house_kb):
    result, _ = say(house_kb, "Put the cup on the workbench")
    assert not result.ok and "no workbench" in result.message and "learn --name" not in result.message


def test_people_are_out_of_scope_said_plainly(house_kb):
    for text in ("Take Michael to the exit", "Follow me", "Guide the guest to the door",
                 "How many people are in the kitchen?", "Bring me the guest", "please follow me to the kitchen"):
        result, user = say(house_kb, text)
        assert not result.ok and user.asked == [], text
        assert "people" in result.message and "learn" not in result.message, (text, result.message)


def test_an_unknown_verb_names_what_the_robot_can_do(house_kb):
    result, _ = say(house_kb, "Dance for me")
    assert "I don't know the verb 'Dance'" in result.message and "I can bring" in result.message


# ---- answers as people give them ---------------------------------------------------

def test_the_bedroom_one(house_kb):
    result, user = say(house_kb, "Find the book", "the bedroom one")
    assert user.asked[0].text == "Is it on the shelf in the bedroom or in the living room?"
    assert result.ok and result.plan[0].target.name == "bedroom_shelf"


def test_the_one_in_the_living_room_and_numbers(house_kb):
    for answer, shelf in (("the one in the living room", "living_room_shelf"), ("the second", "living_room_shelf"),
                          ("the first one", "bedroom_shelf"), ("the last one", "living_room_shelf")):
        result, _ = say(house_kb, "Find the book", answer)
        assert result.ok and result.plan[0].target.name == shelf, answer


def test_neither_asks_where_instead(house_kb):
    result, user = say(house_kb, "Find the book", "neither", "in the kitchen", "on the kitchen table")
    assert [q.label for q in user.asked][:2] == ["options_pos", "general_pos"]
    assert result.ok and result.plan[0].target.name == "kitchen_table"


def test_not_the_red_one(house_kb):
    result, user = say(house_kb, "Bring me a cup", "not the red one", "the blue one")
    assert result.ok and "grasp:red_cup" not in acts(result)


def test_a_follow_up_differs_from_the_question_that_failed(house_kb):
    result, user = say(house_kb, "Find the book", "banana", "potato", "2")
    texts = [q.text for q in user.asked]
    assert texts[1] != texts[0] and "1." in texts[-1] and "2." in texts[-1]
    assert result.ok and result.plan[0].target.name == "living_room_shelf"


def test_the_other_one_is_asked_about_by_number(house_kb):
    result, user = say(house_kb, "Find the book", "the other one", "1")
    assert user.asked[1].text != user.asked[0].text
    assert result.ok and result.plan[0].target.name == "bedroom_shelf"


# ---- put away ------------------------------------------------------------------------

def test_put_away_goes_where_its_kind_is_kept(house_kb):
    result, user = say(house_kb, "put the milk away")
    assert result.ok and user.asked == []
    assert [s.target.name for s in result.plan if s.action == "place"] == ["fridge"]


def test_put_away_asks_which_when_its_kind_has_several_places(house_kb):
    result, user = say(house_kb, "put away the mug", "the sideboard")
    assert user.asked[0].text == "Which place do you mean: the kitchen cabinet or the sideboard?"
    assert result.ok and [s.target.name for s in result.plan if s.action == "place"] == ["sideboard"]


def test_put_away_what_has_no_usual_place_says_so(house_kb):
    result, user = say(house_kb, "put away the keys", "on the lobby table")
    assert not result.ok and "I don't know where the keys are kept" in result.message


def test_it_after_a_question_about_the_home_is_its_subject(house_kb):
    conversation = Conversation(house_kb)
    asked = conversation.say("Where is the remote control?", ScriptedUser([]))
    assert asked.kind == "question"
    result = conversation.say("Bring it to me", ScriptedUser([]))
    assert result.ok and acts(result) == ["grasp:remote_control", "hand_over:remote_control"]


def test_it_keeps_the_place_an_earlier_answer_settled(house_kb):
    """"Find the book" / "the bedroom one" / "Bring it to me": no "which shelf?" again."""
    conversation = Conversation(house_kb)
    conversation.say("Find the book", ScriptedUser(["the bedroom one"]))
    user = ScriptedUser([])
    result = conversation.say("Bring it to me", user)
    assert result.ok and user.asked == []
    assert [s.target.name for s in result.plan if s.action == "find"] == ["bedroom_shelf"]


def test_a_refusal_without_a_user_asks_and_does_not_offer_to_teach(house_kb):
    with pytest.raises(CommandRefused) as info:
        parse_goals(house_kb, "find the bottel of wine")
    assert "learn" not in str(info.value)
