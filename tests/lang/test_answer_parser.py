"""Answers to the robot's questions (thesis Table 2.3): kind, phrase, preposition, value,
and how the expected answer type steers the reading."""

from __future__ import annotations

import logging
import pickle
import re

import pytest
from lark import Lark, logger as lark_logger

from homekb.lang.answers import (EXPECTS, MAX_ANSWER_LENGTH, RESERVED_WORDS, Answer, AnswerSyntaxError, _parser, parse_answer)
from homekb.lang.commands import Located, NounPhrase
from homekb.paths import GRAMMAR_DIR


def NP(text: str, det: str | None = "the", loc: Located | None = None) -> NounPhrase:
    return NounPhrase(text, det, loc)


def read(text: str, expects: str | None = None) -> tuple:
    a = parse_answer(text, expects)
    return (a.kind, a.phrase, a.preposition, a.value)


def refuse(text: str, expects: str | None = None) -> AnswerSyntaxError:
    with pytest.raises(AnswerSyntaxError) as info:
        parse_answer(text, expects)
    return info.value


# ---- the grammar itself -----------------------------------------------------------------


def test_grammar_is_conflict_free_lalr(caplog):
    lark_logger.setLevel(logging.DEBUG)
    try:
        with caplog.at_level(logging.DEBUG, logger="lark"):
            Lark((GRAMMAR_DIR / "answer.lark").read_text(encoding="utf-8"), parser="lalr",
                 lexer="contextual", maybe_placeholders=True, debug=True,
                 start=["answer", "place_answer", "thing_answer", "property_answer",
                        "choice_answer", "yes_no_answer"])
    finally:
        lark_logger.setLevel(logging.WARNING)
    assert not [r for r in caplog.records if "conflict" in r.getMessage().lower()]


def test_reserved_words_agree_with_grammar():
    terms = {t.name: t for t in _parser().terminals}
    word = terms["WORD"].pattern.to_regexp()
    word_re = re.compile(word, re.I)
    keywords = [re.compile(t.pattern.to_regexp(), re.I) for n, t in terms.items()
                if t.priority == 2]
    for w in RESERVED_WORDS | {"2nd", "10th", "its"}:
        assert not word_re.fullmatch(w), w  # never a word of a name
        assert any(k.fullmatch(w) or k.fullmatch(w + " you") for k in keywords), w  # a keyword takes it
    for k in keywords:  # every keyword's words are reserved
        assert any(k.fullmatch(w) for w in RESERVED_WORDS | {"2nd", "next"}), k.pattern


@pytest.mark.parametrize("word", sorted(RESERVED_WORDS - {"of", "to"}))
def test_reserved_word_is_never_a_name(word):
    try:
        a = parse_answer(f"the cup {word}")
    except AnswerSyntaxError:
        return
    assert a.phrase is None or word not in a.phrase.text.split()


# ---- Table 2.3 answers -------------------------------------------------------------------


@pytest.mark.parametrize("text,phrase,prep", [
    ("It is on the shelf", NP("shelf"), "on"),
    ("it's on the shelf", NP("shelf"), "on"),
    ("It\u2019s on the shelf", NP("shelf"), "on"),
    ("its on the shelf", NP("shelf"), "on"),
    ("on the kitchen cabinet", NP("kitchen cabinet"), "on"),
    ("In the kitchen", NP("kitchen"), "in"),
    ("in the bedroom", NP("bedroom"), "in"),
    ("the one in the bedroom", NP("bedroom"), "in"),
    ("It's the one on the left table", NP("left table"), "on"),
    ("at the door", NP("door"), "at"),
    ("next to the sink", NP("sink"), "next to"),
    ("inside the drawer", NP("drawer"), "inside"),
    ("I think it is under the bed", NP("bed"), "under"),
    ("maybe in the garage", NP("garage"), "in"),
    ("they are in the cupboard.", NP("cupboard"), "in"),
    ("on the shelf in the living room", NP("shelf", loc=Located("in", NP("living room"))), "on"),
])
@pytest.mark.parametrize("expects", [None, "place", "furniture", "room", "choice", "thing"])
def test_place_answers(text, phrase, prep, expects):
    assert read(text, expects) == ("place", phrase, prep, None)


@pytest.mark.parametrize("expects", ["place", "furniture", "room"])
def test_bare_noun_phrase_is_a_place_when_a_place_is_expected(expects):
    assert read("the bedroom", expects) == ("place", NP("bedroom"), None, None)
    assert read("living room", expects) == ("place", NP("living room", None), None, None)
    assert read("the shelf in the bedroom", expects) == (
        "place", NP("shelf", loc=Located("in", NP("bedroom"))), None, None)
    assert read("it's the kitchen cabinet", expects) == (
        "place", NP("kitchen cabinet"), None, None)


@pytest.mark.parametrize("expects", [None, "thing", "class", "choice"])
def test_bare_noun_phrase_is_a_thing_otherwise(expects):
    assert read("the bedroom", expects) == ("thing", NP("bedroom"), None, None)


@pytest.mark.parametrize("text,phrase", [
    ("The drill", NP("drill")),
    ("A bottle of water please", NP("bottle of water", "a")),
    ("A bottle of water, please.", NP("bottle of water", "a")),
    ("it is a dishwashing soap", NP("dishwashing soap", "a")),
    ("dishwashing", NP("dishwashing", None)),
    ("I want the orange juice", NP("orange juice")),
    ("I'd like a coke, thanks", NP("coke", "a")),
    ("I would like some tea, thank you", NP("tea", "some")),
    ("the first aid kit", NP("first aid kit")),
    ("the book on the shelf", NP("book", loc=Located("on", NP("shelf")))),
    ("the Rubik's cube", NP("rubik's cube")),
    ("the café au lait", NP("café au lait")),
])
@pytest.mark.parametrize("expects", [None, "thing", "class", "choice"])
def test_thing_answers(text, phrase, expects):
    assert read(text, expects) == ("thing", phrase, None, None)


@pytest.mark.parametrize("text,value", [
    ("the red one", "red"),
    ("the dishwashing one", "dishwashing"),
    ("the light blue one", "light blue"),
    ("red one", "red"),
    ("It's the big one!", "big"),
])
def test_the_x_one(text, value):
    assert read(text) == ("thing", None, None, value)
    assert read(text, "class") == ("thing", None, None, value)
    assert read(text, "property") == ("property", None, None, value)


@pytest.mark.parametrize("text,value", [
    ("red", "red"), ("Red.", "red"), ("light blue", "light blue"), ("it is red", "red"),
    ("it's dishwashing", "dishwashing"), ("the red one", "red"),
])
def test_property_answers(text, value):
    assert read(text, "property") == ("property", None, None, value)


def test_property_word_without_expectation_is_a_thing():
    assert read("red") == ("thing", NP("red", None), None, None)


@pytest.mark.parametrize("text", ["yes", "Yes.", "yeah", "yep", "yup", "sure", "ok", "okay",
                                  "correct", "yes please", "yes, please", "yes, it is",
                                  "Yes it is!", "I think so", "yes, thanks"])
@pytest.mark.parametrize("expects", [None, "yes_no", "place"])
def test_yes(text, expects):
    a = parse_answer(text, expects)
    assert (a.kind, a.polarity, a.phrase) == ("yes", "yes", None)


@pytest.mark.parametrize("text", ["no", "No!", "nope", "nah", "no, it isn't", "no it is not", "it isnt",
                                  "it is not", "it isn't", "I don't think so", "no thanks",
                                  "they're not"])
@pytest.mark.parametrize("expects", [None, "yes_no", "furniture"])
def test_no(text, expects):
    a = parse_answer(text, expects)
    assert (a.kind, a.polarity, a.phrase) == ("no", "no", None)


def test_yes_or_no_with_content():
    a = parse_answer("yes, it's in the kitchen", "yes_no")
    assert (a.kind, a.phrase, a.preposition, a.polarity) == ("place", NP("kitchen"), "in", "yes")
    a = parse_answer("No, in the bedroom", "room")
    assert (a.kind, a.phrase, a.preposition, a.polarity) == ("place", NP("bedroom"), "in", "no")
    a = parse_answer("no, the bedroom", "room")
    assert (a.kind, a.phrase, a.preposition, a.polarity) == ("place", NP("bedroom"), None, "no")
    a = parse_answer("yes, the red one", "class")
    assert (a.kind, a.value, a.polarity) == ("thing", "red", "yes")


@pytest.mark.parametrize("text", ["I don't know", "I do not know", "I don\u2019t know", "i dont know",
                                  "no idea", "No idea.", "not sure", "I'm not sure",
                                  "I am not sure", "I have no idea", "no clue", "dunno",
                                  "I dunno"])
@pytest.mark.parametrize("expects", [None, "place", "furniture", "room", "thing", "class",
                                     "property", "choice", "yes_no"])
def test_unknown(text, expects):
    assert read(text, expects) == ("unknown", None, None, None)


@pytest.mark.parametrize("text", ["neither", "Neither.", "neither of them", "neither one",
                                  "none", "none of them"])
@pytest.mark.parametrize("expects", [None, "choice", "room"])
def test_neither(text, expects):
    assert read(text, expects) == ("neither", None, None, None)


@pytest.mark.parametrize("text,phrase", [
    ("any", None), ("Any drink", NounPhrase("drink", "any")), ("anything", None),
    ("any of them", None), ("any one", None), ("either", None), ("either one", None),
    ("whatever", None), ("I don't mind", None), ("it doesn't matter", None),
    ("doesn't matter", None), ("any soft drink please", NounPhrase("soft drink", "any")),
])
@pytest.mark.parametrize("expects", [None, "class", "thing", "choice"])
def test_any(text, phrase, expects):
    assert read(text, expects) == ("any", phrase, None, None)


@pytest.mark.parametrize("text,value", [
    ("the first one", "1"), ("the second one", "2"), ("first", "1"), ("the third", "3"),
    ("the 2nd one", "2"), ("the last one", "-1"), ("It's the second one.", "2"),
    ("the tenth", "10"), ("11th", "11"),
])
@pytest.mark.parametrize("expects", [None, "choice", "room", "class"])
def test_ordinal(text, value, expects):
    assert read(text, expects) == ("ordinal", None, None, value)


# ---- expected type: specific rule first, general rule after ------------------------------------


def test_wrong_type_is_read_with_the_general_rule():
    # asked for furniture, told a room: still a place, the caller checks the grounded type
    assert read("in the kitchen", "furniture") == ("place", NP("kitchen"), "in", None)
    # asked for a property, told a place
    assert read("in the kitchen", "property") == ("place", NP("kitchen"), "in", None)
    assert read("the kitchen", "property") == ("thing", NP("kitchen"), None, None)
    # asked yes/no, told a thing
    assert read("the kitchen", "yes_no") == ("thing", NP("kitchen"), None, None)
    # asked for a place, told yes
    assert read("yes", "place")[0] == "yes"


def test_text_and_polarity_fields():
    a = parse_answer("It is on the shelf")
    assert a == Answer("place", NP("shelf"), "on", None, "It is on the shelf", None)
    assert a.text == "It is on the shelf"
    assert a.phrase.span == (9, 18)


def test_unknown_expects_is_an_error():
    with pytest.raises(ValueError, match="expected answer type"):
        parse_answer("yes", "colour")
    assert set(EXPECTS) == {"place", "furniture", "room", "thing", "class", "property",
                            "choice", "yes_no"}


# ---- refusals -----------------------------------------------------------------------------------


def test_empty_whitespace_long():
    e = refuse("")
    assert "empty" in str(e)
    e = refuse("  \t")
    assert "whitespace" in str(e)
    e = refuse("x" * (MAX_ANSWER_LENGTH + 1))
    assert str(MAX_ANSWER_LENGTH) in str(e) and len(str(e)) < 400
    with pytest.raises(TypeError):
        parse_answer(3)  # type: ignore[arg-type]


@pytest.mark.parametrize("text,column,found", [
    ("the", 4, "the end of the answer"),
    ("on the", 7, "the end of the answer"),
    ("in the kitchen #", 16, "#"),
    ("x'), halt, ('", 2, "'"),
    ("yes no", 5, "no"),
    ("the cup the", 9, "the"),
    ("I", 2, "the end of the answer"),
])
def test_refusals_say_where(text, column, found):
    e = refuse(text)
    assert (e.column, e.found) == (column, found), str(e)
    assert str(e).startswith("I did not understand the answer")


def test_refusal_hint_follows_expected_type():
    assert "I asked where" in str(refuse("on the", "furniture"))
    assert "yes-or-no" in str(refuse("on the", "yes_no"))
    assert "what it is like" in str(refuse("on the", "property"))
    e = refuse("on the", "room")
    assert e.expects == "room" and e.expected == ["a name"]


def test_error_pickles():
    e = refuse("on the", "room")
    e2 = pickle.loads(pickle.dumps(e))
    assert (str(e2), e2.column, e2.expected, e2.expects) == (str(e), e.column, e.expected, e.expects)
