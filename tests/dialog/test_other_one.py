""" "The other one" / "not that one" after a plan picks the remaining option (issue 14), and a
numbered follow-up that fails is not asked again in the same words."""

from __future__ import annotations

from homekb.api.questions import ScriptedUser
from homekb.dialog.conversation import Conversation


def finds(result) -> list[str]:
    return [s.target.name for s in result.plan if s.action == "find"]


def test_the_other_one_after_a_choice_of_two_places_is_the_remaining_place(house_kb):
    conversation = Conversation(house_kb)
    user = ScriptedUser(["the bedroom one"])
    first = conversation.say("Find the book", user)
    assert finds(first) == ["bedroom_shelf"]
    again = conversation.say("no, the other one", user)
    assert again.ok and again.kind == "command" and finds(again) == ["living_room_shelf"]
    assert user.asked == user.asked[:1]  # no second question: of two options one remains
    assert again.command == "no, the other one"


def test_not_that_one_after_a_choice_of_things_asks_about_the_rest(house_kb):
    conversation = Conversation(house_kb)
    user = ScriptedUser(["the red one", "the blue one"])
    first = conversation.say("Bring me a cup", user)
    assert "red_cup" in {s.obj.name for s in first.plan if s.obj is not None}
    again = conversation.say("not that one", user)
    chosen = {s.obj.name for s in again.plan if s.obj is not None}
    assert again.ok and "red_cup" not in chosen and "blue_cup" in chosen


def test_the_other_one_twice_of_two_says_there_is_no_other(house_kb):
    conversation = Conversation(house_kb)
    user = ScriptedUser(["the bedroom one"])
    conversation.say("Find the book", user)
    conversation.say("the other one", user)
    third = conversation.say("the other one", user)
    assert not third.ok and "no other book" in third.message and not third.plan


def test_the_other_one_with_nothing_chosen_before_is_refused(house_kb):
    result = Conversation(house_kb).say("the other one", ScriptedUser([]))
    assert not result.ok and not result.plan


def test_a_numbered_follow_up_that_fails_is_asked_in_other_words(house_kb):
    user = ScriptedUser(["the other one", "the other one", "2"])
    result = Conversation(house_kb).say("Find the book", user)
    texts = [q.text for q in user.asked]
    assert len(texts) == 3 and len(set(texts)) == 3, texts
    assert "1." in texts[2] and "2." in texts[2]
    assert result.ok and finds(result) == ["living_room_shelf"]
