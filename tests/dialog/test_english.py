"""Grammatical English in every sentence the robot says (issue 14): number agreement
("the keys are"), articles ("an apple", "some milk", never "a milk") and pronouns ("Are
they on the shelf?" for keys), over every question template of api/questions and over
the dialog's refusals, confirmations, steps and plan descriptions, each said with a
singular, a plural and a mass noun."""

from __future__ import annotations

import re

import pytest

from homekb.api.questions import (TYPES, ScriptedUser, ask_aspect, ask_class, ask_did_you_mean, ask_general_pos,
                                  ask_options_pos, ask_specific_pos, ask_where_else, numbered, restate)
from homekb.api.questions import class_, memory_conflict, options_pos
from homekb.api.questions.english import a, be, is_mass, is_plural, it, there_is_no
from homekb.dialog.interpret import Interpreter

SINGULAR, PLURAL, MASS = "book", "keys", "milk"


def agreement_errors(text: str) -> list[str]:
    """The agreement mistakes in one sentence, for the nouns of this test's house."""
    bad = [
        (r"(?<!of )\b(?:keys|chips|cookies|glasses|cups) (?:is|was)\b", "a plural with a singular verb"),
        (r"\b(?:a|an) (?:keys|chips|cookies|cups|milk|water|juice|bread|wine|cereal)\b",
         "an article before a plural or mass noun"),
        (r"(?<!and )\b(?:the|a|an) (?:book|cup|apple|sofa|shelf|milk) (?:are|were)\b",
         "a singular with a plural verb"),
        (r"\ba (?:apple|orange|armchair|umbrella|egg)\b", "'a' before a vowel"),
        (r"\ban (?:book|cup|banana|pen|sofa)\b", "'an' before a consonant"),
    ]
    return [f"{why}: {text!r}" for pattern, why in bad if re.search(pattern, text, re.I)]


# ---- the words --------------------------------------------------------------------

@pytest.mark.parametrize("label,plural,mass,article", [
    ("book", False, False, "a book"), ("apple", False, False, "an apple"),
    ("keys", True, False, "some keys"), ("chips", True, False, "some chips"),
    ("glass", False, False, "a glass"), ("news", False, False, "a news"),
    ("milk", False, True, "some milk"), ("orange juice", False, True, "some orange juice"),
    ("bottle of wine", False, False, "a bottle of wine"), ("bag of chips", False, False, "a bag of chips"),
    ("umbrella", False, False, "an umbrella"), ("unicorn", False, False, "a unicorn"),
    ("rubik's cube", False, False, "a rubik's cube"), ("children", True, False, "some children"),
])
def test_number_and_article_of_a_label(label, plural, mass, article):
    assert (is_plural(label), is_mass(label), a(label)) == (plural, mass, article)
    assert be(label) == ("are" if plural else "is") and it(label) == ("they" if plural else "it")


def test_there_is_no():
    assert there_is_no("keys") == "there are no keys"
    assert there_is_no("milk") == "there is no milk" and there_is_no("cup") == "there is no cup"


# ---- every question template ------------------------------------------------------

def _templates(noun: str) -> list:
    about = f"the {noun}"
    asked = [
        ask_aspect("colour", about), ask_aspect("colour", about, ["red", "blue"]),
        ask_class(noun), ask_class(noun, ["red one", "blue one"]),
        class_.ask_which_place(noun, ["shelf", "shelf"]),
        ask_did_you_mean(noun + "x", noun),
        ask_general_pos(about),
        ask_options_pos([("shelf", "bedroom"), ("shelf", "living room")], about),
        ask_options_pos([("fridge", "kitchen"), ("sink", "kitchen")], about),
        ask_options_pos([("fridge", "kitchen"), ("sofa", "living room")], about),
        options_pos.ask_which_place("shelf", ["bedroom", "living room"], about),
        ask_specific_pos(about, "living room"), ask_specific_pos(about, "living room", ["sofa", "armchair"]),
        ask_where_else(about), ask_where_else(about, f"I do not see {about} on the table."),
        memory_conflict.ask(noun, "coffee table", "on", "user", "sofa", "on", 600.0, "seen"),
    ]
    asked += [restate(q) for q in asked[:1]] + [numbered(q) for q in asked if q.options]
    return asked


def test_the_templates_cover_every_question_type():
    assert {q.label for q in _templates(SINGULAR)} == set(TYPES)


@pytest.mark.parametrize("noun", [SINGULAR, PLURAL, MASS])
def test_every_question_template_agrees_with_its_noun(noun):
    for q in _templates(noun):
        assert not agreement_errors(q.text), q.text
        if is_plural(noun):
            assert not re.search(r"\b(?:is it|find it)\b", q.text, re.I), q.text


def test_a_question_about_keys_says_they():
    assert ask_aspect("colour", "the keys").text == "What colour are they?"
    assert ask_options_pos([("shelf", "bedroom"), ("shelf", "hall")], "the keys").text.startswith("Are they on")
    assert ask_where_else("the keys").text == "Do you know where I can find them?"
    assert ask_options_pos([("shelf", "bedroom"), ("shelf", "hall")], "the book").text.startswith("Is it on")


# ---- the dialog's sentences: refusals, confirmations, steps, plans ------------------

SAID = [
    ("Find the keys", ["in the lobby", "on the lobby table"]),
    ("Bring me the keys", ["I don't know", "no idea", "nope"]),
    ("Find the keys in the bedroom", []),
    ("Find the milk in the bedroom", []),
    ("Bring me some milk", []),
    ("Bring me the chips", []),
    ("Find the cookies", ["the chips"]),
    ("Find a cup", ["the red one"]),
    ("Take the keys to the bed", ["on the lobby table"]),
    ("Go to the keys", []),
    ("Find the sofa", []),
    ("Find the kyes", ["no"]),
    ("Find the mlik", ["yes"]),
    ("Bring me an apple and the keys", ["on the kitchen table", "on the lobby table"]),
    ("Find the book", ["banana", "potato"]),
    ("Put the milk on the garage", []),
    ("Put away the keys", ["on the lobby table"]),
    ("put the milk away", []),
    ("put away the mug", ["the sideboard"]),
    ("Bring me something to wear", []),
    ("Take Michael to the exit", []),
]


def _sentences(result, user) -> list[str]:
    out = [result.message, *(q.text for q in user.asked), *(s.description for s in result.record.steps)]
    return out + [s.describe() for s in result.plan]


@pytest.mark.parametrize("text,answers", SAID, ids=[t for t, _ in SAID])
def test_every_sentence_of_a_dialog_agrees(house_kb, text, answers):
    user = ScriptedUser(list(answers))
    result = Interpreter(house_kb).run(text, user)
    said = _sentences(result, user)
    errors = [e for s in said for e in agreement_errors(s)]
    assert not errors, errors


def test_the_keys_are_said_as_a_plural(house_kb):
    """The sentences the issue saw ("the keys is") and their siblings."""
    user = ScriptedUser([])
    result = Interpreter(house_kb).run("Find the keys in the bedroom", user)
    said = " | ".join(_sentences(result, user))
    assert "the keys were" in said or "the keys are" in said or "keys are" in said, said
    user = ScriptedUser(["no"])
    result = Interpreter(house_kb).run("Find the kyes", user)
    assert result.message.startswith("I don't know what 'kyes' are"), result.message
    result = Interpreter(house_kb).run("Go to the keys", ScriptedUser([]))
    assert "the keys are not" in result.message, result.message
