"""Plans that use memory (dialog/memory_plans.py over the KB's ranked beliefs): a claim and a
sighting that disagree produce the memory_conflict question, the answer decides where the
robot looks first and the other place is its fallback; a fresh sighting outranks an old
claim; the places of an object's history are looked at before "where else?"."""

from __future__ import annotations

import time

import pytest

from homekb.api.memory import PlaceEvent
from homekb.api.questions import ScriptedUser
from homekb.dialog.interpret import Interpreter
from homekb.kb.knowledge import KnowledgeBase

MINUTE = 60.0


@pytest.fixture
def kb(tmp_path):
    with KnowledgeBase(tmp_path / "data") as kb:
        yield kb


def finds(result) -> list[tuple[str, list[str]]]:
    return [(s.target.label, [f.label for f in s.fallback]) for s in result.plan if s.action == "find"]


CONFLICT = ("You said the soda is on the coffee table; I saw it on the dining table ten minutes ago. "
            "Shall I look on the dining table first?")


@pytest.mark.parametrize("answer, first, then", [
    ("yes", "dining table", "coffee table"),
    ("no", "coffee table", "dining table"),
    ("No, look on the coffee table", "coffee table", "dining table"),
    ("the dining table please", "dining table", "coffee table"),
])
def test_a_claim_against_a_sighting_asks_which_to_look_at_first(kb, answer, first, then):
    now = time.time()
    kb.remember([PlaceEvent("hw:soda", "dining table", at=now - 10 * MINUTE)])
    kb.remember([PlaceEvent("hw:soda", "coffee table", source="said", at=now - 5 * MINUTE)])
    result = Interpreter(kb).run("Bring me the soda", ScriptedUser([answer]))
    assert result.ok, result.message
    assert [(e.label, e.question) for e in result.record.transcript] == [("memory_conflict", CONFLICT)]
    (target, fallback), = finds(result)
    assert target == first and fallback[0] == then


def test_a_claim_that_agrees_with_the_sighting_asks_nothing(kb):
    now = time.time()
    kb.remember([PlaceEvent("hw:soda", "dining table", at=now - 10 * MINUTE),
                 PlaceEvent("hw:soda", "dining table", source="said", agent="Ana", at=now - 5 * MINUTE)])
    result = Interpreter(kb).run("Bring me the soda", ScriptedUser([]))
    assert result.ok and result.record.transcript == []
    assert finds(result)[0][0] == "dining table"


def test_a_fresh_sighting_outranks_an_old_claim_and_the_named_user_is_quoted(kb):
    now = time.time()
    kb.remember([PlaceEvent("hw:soda", "coffee table", source="said", agent="Ana", at=now - 5 * 3600)])
    kb.remember([PlaceEvent("hw:soda", "dining table", source="said", agent="Ben", at=now - 4 * 3600)])
    kb.remember([PlaceEvent("hw:soda", "kitchen counter", at=now - 2 * MINUTE)])   # closes both claims
    result = Interpreter(kb).run("Bring me the soda", ScriptedUser([]))
    assert result.record.transcript == []                    # nothing left to disagree with
    (target, fallback), = finds(result)
    assert target == "kitchen counter"
    assert set(fallback) >= {"coffee table", "dining table"}   # where it was said to be, after
    kb.remember([PlaceEvent("hw:soda", "sideboard", source="said", agent="Ana", at=now - MINUTE)])
    result = Interpreter(kb).run("Bring me the soda", ScriptedUser(["yes"]))
    assert result.record.transcript[0].question.startswith("Ana said the soda is on the sideboard; "
                                                           "I saw it on the kitchen counter two minutes ago.")


def test_without_memory_the_plan_is_as_before(kb):
    result = Interpreter(kb).run("Bring me the soda", ScriptedUser([]))
    assert finds(result) == [("sideboard", [])]
