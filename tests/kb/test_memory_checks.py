"""The statement checker of the sentence set (homekb.testing.memory_checks) tells a right
reply from a wrong one: the place, a refusal, a reply taken as another kind."""

from __future__ import annotations

import pytest

from homekb.api.questions import ScriptedUser
from homekb.dialog.conversation import Conversation
from homekb.kb.knowledge import KnowledgeBase
from homekb.testing.memory_checks import check_statement
from homekb.testing.sentences import Case


@pytest.fixture(scope="module")
def kb(tmp_path_factory):
    with KnowledgeBase(tmp_path_factory.mktemp("checks")) as kb:
        yield kb


def verdict(kb, say: list[str], expect: dict) -> str:
    conversation = Conversation(kb)
    for text in say:
        result = conversation.say(text, ScriptedUser([]))
    return check_statement(Case("thesis_house", "statement", tuple(say), (), expect, "test"), result).status


def test_the_checker_judges_place_kind_and_refusal(kb):
    assert verdict(kb, ["I put the keys on the sofa"], {"object": "keys", "place": "sofa"}) == "right"
    assert verdict(kb, ["I put the pen on the sofa"], {"object": "pen", "place": "desk"}) == "wrong"
    assert verdict(kb, ["I put the flurb on the sofa"], {"place": "sofa"}) == "refused"
    assert verdict(kb, ["I put the flurb on the sofa"], {"ok": False, "says": ["flurb"]}) == "right"
    assert verdict(kb, ["Bring me the soda"], {"place": "sideboard"}) == "misread"
    assert verdict(kb, ["I put the comb on the sofa"], {"ok": False, "says": ["comb"]}) == "right"
    assert verdict(kb, ["I put the laptop on the bed", "Find the laptop"],
                   {"kind": "command", "place": "bed", "fallback": "desk"}) == "right"
    assert verdict(kb, ["I put the notebook on the bed", "Find the notebook"],
                   {"kind": "command", "place": "desk"}) == "wrong"
