"""The question grammar: each kind as people phrase it, and what is no question.

The grammar is the command grammar's noun phrases plus grammar/question.lark, so the
subject and the place come back as the command parser's NounPhrase / Located.
"""

from __future__ import annotations

import logging

import pytest
from lark import Lark
from lark import logger as lark_logger

from homekb.lang.questions import QuestionSyntaxError, looks_like_question, parse_question, question_grammar


def test_grammar_is_conflict_free_lalr(caplog):
    """Every question has one reading: Lark reports no shift/reduce or reduce/reduce conflict
    (a resolved one once made "Do we have soda?" unparsable: "do" was shifted for "do you know")."""
    lark_logger.setLevel(logging.DEBUG)
    try:
        with caplog.at_level(logging.DEBUG, logger="lark"):
            Lark(question_grammar(), parser="lalr", lexer="contextual", maybe_placeholders=True, debug=True,
                 start=["question"])
    finally:
        lark_logger.setLevel(logging.WARNING)
    assert not [r for r in caplog.records if "conflict" in r.getMessage().lower()]

CASES = [  # text, kind, subject words, place words (None: none)
    ("Where is the book?", "where", "book", None),
    ("where's my phone", "where", "phone", None),
    ("wheres the remote", "where", "remote", None),
    ("Whereabouts are the keys?", "where", "keys", None),
    ("where can I find a cup", "where", "cup", None),
    ("where did I leave my wallet", "where", "wallet", None),
    ("Could you tell me where the keys are?", "where", "keys", None),
    ("any idea where the remote is", "where", "remote", None),
    ("Robot, where is the bottle of wine, please?", "where", "bottle of wine", None),
    ("Where do cups go?", "usual_place", "cups", None),
    ("where does the book usually live", "usual_place", "book", None),
    ("where are cups kept", "usual_place", "cups", None),
    ("where is the milk usually", "usual_place", "milk", None),
    ("where do you keep the cereal", "usual_place", "cereal", None),
    ("where should I put the mug", "usual_place", "mug", None),
    ("where is the book supposed to be", "usual_place", "book", None),
    ("do you know where cups go", "usual_place", "cups", None),
    ("What's on the dining table?", "contents", None, "dining table"),
    ("whats in the fridge", "contents", None, "fridge"),
    ("what is there in the kitchen", "contents", None, "kitchen"),
    ("what do we have in the fridge", "contents", None, "fridge"),
    ("what things are on the desk", "contents", None, "desk"),
    ("is there anything on the sofa", "contents", None, "sofa"),
    ("anything in the fridge?", "contents", None, "fridge"),
    ("Is there any milk?", "exists", "milk", None),
    ("Do we have soda?", "exists", "soda", None),
    ("have we got any juice", "exists", "juice", None),
    ("got any milk", "exists", "milk", None),
    ("any milk left?", "exists", "milk", None),
    ("How many cups are in the kitchen?", "count", "cups", "kitchen"),
    ("how many books are there", "count", "books", None),
    ("how many cups do we have", "count", "cups", None),
    ("What is a durian?", "definition", "durian", None),
    ("what's a wrench", "definition", "wrench", None),
    ("what kind of thing is a sponge", "definition", "sponge", None),
    ("what does durian mean", "definition", "durian", None),
    ("tell me about the trunk", "definition", "trunk", None),
    ("do you know what a drill is", "definition", "drill", None),
    ("is the milk in the fridge", "place_check", "milk", "fridge"),
    ("Why the shelf?", "why", "shelf", None),
    ("Why did you go to the kitchen?", "why", "kitchen", None),
    ("why?", "why", None, None),
]


@pytest.mark.parametrize("text,kind,subject,place", CASES, ids=[c[0] for c in CASES])
def test_each_kind_as_people_say_it(text, kind, subject, place):
    q = parse_question(text)
    assert q.kind == kind
    assert (q.subject.text if q.subject else None) == subject
    assert (q.place.phrase.text if q.place else None) == place


def test_why_there_and_a_located_subject():
    assert parse_question("Why there?").there
    q = parse_question("how many cups in the kitchen")
    assert q.subject.text == "cups" and q.subject.location.phrase.text == "kitchen"


@pytest.mark.parametrize("text", ["Bring me the book", "Can you bring me the book?", "Go to the kitchen",
                                  "Find the bottle of wine in the kitchen", "I put the keys in the drawer"])
def test_commands_and_statements_are_no_questions(text):
    with pytest.raises(QuestionSyntaxError):
        parse_question(text)
    assert not looks_like_question(text)


@pytest.mark.parametrize("text,column", [("where is", 9), ("what is on", 11), ("how many", 9)])
def test_an_unfinished_question_says_where(text, column):
    with pytest.raises(QuestionSyntaxError) as exc:
        parse_question(text)
    assert exc.value.column == column
    assert looks_like_question(text)
    assert f"column {column}" in str(exc.value)


def test_empty_and_huge_input_are_refused_plainly():
    for text, words in [("", "empty"), ("   ", "empty"), ("where is the " + "book " * 400, "characters long")]:
        with pytest.raises(QuestionSyntaxError) as exc:
            parse_question(text)
        assert words in str(exc.value)


def test_contents_now():
    """ "what is on the nightstand right now": the time word ends the question (issue 14)."""
    from homekb.lang.questions import parse_question as parse

    for text in ("what is on the nightstand right now", "whats in the fridge at the moment",
                 "is there anything on the sofa now?"):
        q = parse(text)
        assert q.kind == "contents" and q.place.phrase.text in ("nightstand", "fridge", "sofa"), text
