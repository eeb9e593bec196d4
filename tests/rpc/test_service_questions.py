"""Questions about the home over the Command service's stream, on a real server.

A client's Interpretation of a question must be the one a local Conversation gives: the
same kind, message and HomeAnswer (every item, with how it is known), also for "why?"
after a plan in the same stream.
"""

from __future__ import annotations

from homekb.api.home_answer import AnswerItem, HomeAnswer
from homekb.api.memory import MemoryAnswer
from homekb.api.questions import ScriptedUser
from homekb.api.types import Entity, Placement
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


def test_memory_replies_cross_the_stream_as_data(remote):
    """A statement and a question about the past: the client gets the MemoryAnswer itself
    (kind, thing, place, time, the placements), not only its sentence."""
    with remote.conversation() as conv:
        told = conv.say("I put the book on the dining table")
        asked = conv.say("Where did you see the book last?")
        claim = conv.say("Where is the book?")
    assert told.kind == "statement" and told.ok
    assert isinstance(told.answer, MemoryAnswer) and told.answer.kind == "statement"
    assert told.answer.about.name == "book" and told.answer.place.name == "dining_table"
    assert isinstance(asked.answer, MemoryAnswer) and asked.answer.about.name == "book"
    assert claim.kind == "question" and "dining table" in claim.message


def test_memory_answer_messages_round_trip_every_field():
    book = Entity("https://w3id.org/homekb/world#book", "book", "book")
    table = Entity("https://w3id.org/homekb/world#dining_table", "dining_table", "dining table")
    seen = Placement(book, "on", table, "saw", "robot", 0.9, 100.0, 200.0, 150.0, 1, "step 3", 0.5)
    answer = MemoryAnswer("was_at", "The book was on the dining table.", book, table, 120.0, (seen,))
    assert pc.memory_answer(pc.memory_answer_pb(answer)) == answer
    bare = MemoryAnswer("last_seen", "I have not seen the book.", book)
    assert pc.memory_answer(pc.memory_answer_pb(bare)) == bare
