"""The conversation's memory reader (dialog/memory_talk.py, grammar/memory.lark): statements
kept as the user's claims with their time, history questions answered from memory, and
everything else left to the next reader."""

from __future__ import annotations

import datetime as dt
import time

import pytest

from homekb.api.memory import MemoryAnswer, PlaceEvent
from homekb.api.questions import ScriptedUser
from homekb.dialog.conversation import READERS, Conversation
from homekb.dialog.memory_talk import _parser, may_be_memory, parse_memory, read_memory
from homekb.kb.knowledge import KnowledgeBase

NOW = dt.datetime(2026, 3, 4, 15, 0).timestamp()


@pytest.mark.parametrize("text, kind, thing, place", [
    ("I put the keys in the drawer", "put", "the keys", "the drawer"),
    ("i've just put my keys on the table.", "put", "my keys", "the table"),
    ("The soda is on the dining table now", "is_at", "The soda", "the dining table"),
    ("the soda's in the fridge", "is_at", "the soda", "the fridge"),
    ("Robot, the milk is finished", "gone", "the milk", None),
    ("we're out of milk", "gone", "milk", None),
    ("I moved the book to the shelf in the bedroom", "moved", "the book", "the shelf in the bedroom"),
    ("Where was the soda at 10:00?", "was_at", "the soda", None),
    ("where was the bottle of water an hour ago", "was_at", "the bottle of water", None),
    ("When did you last see the keys?", "last_seen", "the keys", None),
    ("when was the last time you saw my wallet", "last_seen", "my wallet", None),
    ("Where did you see the book last?", "where_seen", "the book", None),
    ("What did you see on the table?", "seen_at", "", "the table"),
    ("What happened to the soda?", "happened", "the soda", None),
])
def test_the_grammar_reads_statements_and_history_questions(text, kind, thing, place):
    talk = parse_memory(text, now=NOW)
    assert talk is not None and (talk.kind, talk.thing, talk.place) == (kind, thing, place)


@pytest.mark.parametrize("text", ["Bring me the soda", "Where is the book?", "Put the soda on the table",
                                  "Where did I leave my wallet?", "What is on the table?", "", "   ",
                                  "I " * 400, "Is the soda on the table?", "the soda"])
def test_anything_else_is_left_to_the_next_reader(text):
    assert parse_memory(text, now=NOW) is None


@pytest.mark.parametrize("text", ["I left the stapler on the desk", "i have just put my keys on the table",
                                  "I threw away the milk", "the milk's all gone", "There's no more soda",
                                  "Robot, we're out of milk", "the keys are in the drawer now",
                                  "When have you last seen the keys?", "What happened to the soda?"])
def test_the_cheap_filter_lets_every_memory_sentence_through(text):
    _parser().parse(text.replace("'", " '"))   # the grammar takes it (contractions split)
    assert may_be_memory(text) and parse_memory(text, now=NOW) is not None


@pytest.mark.parametrize("text", ["Bring me the soda", "Find a drink", "Put the soda on the table",
                                  "Could you fetch me the keys please", "Go to the kitchen and find a toy",
                                  "I need the book", "Can I have a cup"])
def test_a_command_is_not_parsed_as_memory_at_all(text):
    """Commands are offered to the memory reader first: they skip its 10-15 ms Earley parse."""
    assert not may_be_memory(text)


@pytest.mark.parametrize("text, hour, minute, day", [
    ("Where was the soda at 10:00?", 10, 0, 4), ("Where was the soda at 16:30?", 16, 30, 3),
    ("Where was the soda at 3 pm?", 15, 0, 4), ("Where was the soda at 9 o'clock?", 9, 0, 4),
])
def test_a_time_is_the_latest_such_moment_not_in_the_future(text, hour, minute, day):
    at = dt.datetime.fromtimestamp(parse_memory(text, now=NOW).at)
    assert (at.hour, at.minute, at.day) == (hour, minute, day)


def test_ago():
    assert parse_memory("where was the soda ten minutes ago", now=NOW).at == pytest.approx(NOW - 600)
    assert parse_memory("where was the soda an hour ago", now=NOW).at == pytest.approx(NOW - 3600)


@pytest.fixture(scope="module")
def kb(tmp_path_factory):
    with KnowledgeBase(tmp_path_factory.mktemp("talk")) as kb:
        yield kb


def say(kb, *texts: str, answers=()):
    conversation = Conversation(kb)
    user = ScriptedUser(list(answers))
    return [conversation.say(t, user) for t in texts]


def test_the_memory_reader_comes_before_commands():
    assert read_memory in READERS and READERS.index(read_memory) < len(READERS) - 1


def test_a_statement_is_kept_as_the_users_claim_with_its_time(kb):
    before = time.time()
    (r,) = say(kb, "I put the remote control on the sofa")
    assert (r.kind, r.ok) == ("statement", True) and "sofa" in r.message
    assert isinstance(r.answer, MemoryAnswer) and r.answer.about.label == "remote control"
    (belief,) = [b for b in kb.beliefs("remote control") if b.source == "said"]
    assert belief.place.label == "sofa" and belief.agent == "user" and belief.since >= before
    assert kb.history("remote control")[0].source == "stated"   # the world file's place is history


def test_the_milk_is_finished(kb):
    (r,) = say(kb, "The milk is finished")
    assert r.ok and r.kind == "statement"
    assert [(b.relation, b.source) for b in kb.beliefs("milk")] == [("gone", "said")]
    (r,) = say(kb, "What happened to the milk?")
    assert r.kind == "question" and "you said it was finished" in r.message


def test_where_was_the_soda_at_ten(kb):
    yesterday = dt.date.today() - dt.timedelta(days=1)
    at = dt.datetime.combine(yesterday, dt.time(9, 30)).timestamp()
    kb.remember([PlaceEvent("hw:soda", "dining table", at=at),
                 PlaceEvent("hw:soda", "coffee table", at=at + 3600)])
    r = say(kb, "Where was the soda at 10:00?")[0]
    if dt.datetime.now().time() >= dt.time(10, 0):      # today's 10:00 is past: asked about today,
        assert r.ok and "10:00" in r.message             # when it had been on the coffee table since
        assert r.answer.place.label == "coffee table"    # yesterday's 10:30
    else:
        assert r.ok and "the soda was on the dining table: I saw it there" in r.message
        assert r.answer.place.label == "dining table"


def test_where_was_it_at_a_step_answers_from_the_sightings_labelled_so(kb):
    # An episode's steps are named time points: its sightings carry "step N" (the simulator
    # labels them); "at step 3" asks about those, not about a clock time.
    assert parse_memory("Where was the soda at step 3?", now=NOW).step == 3
    assert parse_memory("where was the soda during step two", now=NOW).step == 2
    assert parse_memory("Where was the soda at 3?", now=NOW).step is None
    t = time.time() - 900
    kb.remember([PlaceEvent("hw:apple", "dining table", at=t, label="step 1"),
                 PlaceEvent("hw:apple", "kitchen counter", at=t + 60, label="step 2")])
    one, two, nine, seen = say(kb, "Where was the apple at step 1?", "where was the apple during step two",
                               "Where was the apple at step 9?", "What did you see on the kitchen counter at step 2?")
    assert one.ok and one.message == "At step 1 the apple was on the dining table: I saw it there."
    assert two.answer.place.label == "kitchen counter"
    assert nine.message == "I did not see the apple at step 9."
    assert "the apple" in seen.message and seen.answer.kind == "seen_at"


def test_history_questions(kb):
    kb.remember([PlaceEvent("hw:banana", "dining table", at=time.time() - 600)])
    last, where, seen = say(kb, "When did you last see the banana?", "Where did you see the banana last?",
                            "What did you see on the dining table?")
    assert last.ok and last.message.startswith("I last saw the banana on the dining table ten minutes ago")
    assert where.answer.place.label == "dining table"
    assert seen.ok and "the banana" in seen.message and seen.answer.kind == "seen_at"
    (never,) = say(kb, "When did you last see the hammer?")
    assert never.ok and "not seen the hammer" in never.message


def test_a_statement_then_a_command_uses_the_claim_against_the_sighting(kb):
    kb.remember([PlaceEvent("hw:bottle_of_water", "dining table", at=time.time() - 600)])
    statement, command = say(kb, "The bottle of water is on the coffee table now", "Bring me the bottle of water",
                             answers=["no"])
    assert statement.ok
    assert command.ok and command.record.transcript[0].label == "memory_conflict"
    assert command.record.transcript[0].question.startswith("You said the bottle of water is on the coffee table; "
                                                            "I saw it on the dining table ten minutes ago.")
    find = next(s for s in command.plan if s.action == "find")
    assert find.target.label == "coffee table" and find.fallback[0].label == "dining table"


@pytest.mark.parametrize("text, says", [
    ("I put the flurb on the sofa", "flurb"),
    ("I put the soda on the shelf", "Which shelf do you mean: the shelf in the bedroom or the shelf in the living room?"),
    ("I put the soda on the moon", "moon"),
    ("The soda is in the kitchen cabinet drawer thing", "kitchen cabinet drawer thing"),
])
def test_a_statement_it_cannot_place_is_refused_and_nothing_is_stored(kb, text, says):
    before = kb.history("soda")
    (r,) = say(kb, text)
    assert r.kind == "statement" and not r.ok and says in r.message
    assert kb.history("soda") == before
