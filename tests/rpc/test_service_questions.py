"""Questions about the home over the Command service's stream, on a real server.

A client's Interpretation of a question must be the one a local Conversation gives: the
same kind, message and HomeAnswer (every item, with how it is known), also for "why?"
after a plan in the same stream.
"""

from __future__ import annotations

from homekb.api.home_answer import AnswerItem, HomeAnswer
from homekb.api.questions import ScriptedUser
from homekb.api.types import Entity
from homekb.dialog.conversation import Conversation
from homekb.rpc import protoconv as pc

QUESTIONS = ["Where is the book?", "what's in the fridge", "How many cups are in the kitchen?",
             "is there any milk in the bedroom", "What is a cup?", "where is the durian"]


def test_questions_over_the_stream_are_answered_as_locally(remote, house_kb):
    local = Conversation(house_kb)
    with remote.conversation() as conv:
        for text in QUESTIONS:
            got = conv.say(text)
            want = local.say(text, ScriptedUser([]))
            assert got.kind == want.kind == "question", text
            assert got.ok and got.message == want.message, text
            assert isinstance(got.answer, HomeAnswer)
            assert got.answer == want.answer, text
            assert got.plan == [] and got.goals == []


def test_why_after_a_plan_in_the_same_stream(remote):
    with remote.conversation() as conv:
        plan = conv.say("Bring me the book", answers=["in the bedroom"])
        assert plan.kind == "command" and plan.ok
        why = conv.say("Why the shelf?")
    assert why.kind == "question" and why.answer.kind == "why"
    [item] = why.answer.items
    assert item.status == "default" and item.place.name == "bedroom_shelf"
    assert "bookshelf" in why.answer.text


def test_a_command_keeps_kind_command_and_no_answer(remote):
    result = remote.say("Go to the kitchen")
    assert result.kind == "command" and result.answer is None and result.ok


def test_answer_messages_round_trip_every_field():
    e = Entity("https://w3id.org/homekb/world#book", "book", "book")
    shelf = Entity("https://w3id.org/homekb/world#bedroom_shelf", "bedroom_shelf", "shelf")
    answer = HomeAnswer("definition", "book", "A book is ...",
                        (AnswerItem(e, shelf, None, "hasDefaultLocation", "default", 2, "bookshelf",
                                    (shelf,), "pages bound together"), AnswerItem(status="unknown")),
                        e, shelf, 3)
    assert pc.home_answer(pc.home_answer_pb(answer)) == answer
