"""Commands as people say them (issue 14): verb synonyms, polite and indirect forms,
several things in one clause, a class by its use, "for me"; and the answers to the
robot's questions as people give them ("not the red one", "the other one", "2")."""

from __future__ import annotations

import pytest

from homekb.lang.answers import parse_answer
from homekb.lang.commands import CommandSyntaxError, NounPhrase, parse_command


def clauses(text: str) -> list[tuple]:
    """(action, verb, object words, source words, destination words, recipient) per clause."""
    out = []
    for c in parse_command(text).clauses:
        out.append((c.action, c.verb, c.object.text if c.object else None,
                    c.source.text if c.source else None,
                    c.destination.text if c.destination else None, c.recipient))
    return out


@pytest.mark.parametrize("text,want", [
    ("Fetch me the book", [("bring", "fetch", "book", None, None, "me")]),
    ("fetch the cup from the kitchen", [("bring", "fetch", "cup", "kitchen", None, None)]),
    ("Grab the remote", [("get", "grab", "remote", None, None, None)]),
    ("hand me the keys", [("bring", "hand me", "keys", None, None, "me")]),
    ("Pass me the salt, please", [("bring", "pass me", "salt", None, None, "me")]),
    ("pass the book to me", [("bring", "pass", "book", None, None, "me")]),
    ("Carry the book to the desk", [("deliver", "carry", "book", None, "desk", None)]),
    ("carry the book to me", [("bring", "carry", "book", None, None, "me")]),
    ("take the mug to me", [("bring", "take", "mug", None, None, "me")]),
    ("deliver the soda to me", [("bring", "deliver", "soda", None, None, "me")]),
    ("Search for the wallet in the bedroom", [("find", "search for", "wallet", "bedroom", None, None)]),
    ("move to the kitchen", [("go", "move", None, None, "kitchen", None)]),
    ("head to the lobby", [("go", "head", None, None, "lobby", None)]),
    ("set the cup on the table", [("place", "set", "cup", None, "table", None)]),
    ("leave the book on the desk", [("place", "leave", "book", None, "desk", None)]),
])
def test_verb_synonyms(text, want):
    assert clauses(text) == want


def test_a_verb_that_is_also_a_word_of_names_stays_free_in_names():
    """"hand" of "hand tool", "set" of "chess set": verbs only where a verb may stand."""
    assert clauses("find the hand tool") == [("find", "find", "hand tool", None, None, None)]
    assert clauses("bring me the chess set") == [("bring", "bring", "chess set", None, None, "me")]
    assert clauses("hand me the hand tool") == [("bring", "hand me", "hand tool", None, None, "me")]


@pytest.mark.parametrize("text", [
    "Can you bring me the book?", "Could you please bring me the book?",
    "Please could you bring me the book", "would you mind bringing me the book?",
    "Do you mind bringing me the book", "Hey robot, bring me the book",
    "hi, can you bring me the book please", "I want you to bring me the book",
    "I'd like you to bring me the book", "I need the book", "i want the book",
    "I'd like the book, thanks", "I would like the book.", "can I have the book?",
    "Could I please have the book", "Get the book for me, thanks!", "bring me the book thank you",
])
def test_polite_and_indirect_forms_are_a_bring(text):
    ((action, _verb, obj, _src, _dest, recipient),) = clauses(text)
    assert (action, obj, recipient) == ("bring", "book", "me")


def test_find_for_me_stays_a_find():
    assert clauses("find the keys for me") == [("find", "find", "keys", None, None, None)]


@pytest.mark.parametrize("text,objects,action", [
    ("Bring me a book and a cup", ["book", "cup"], "bring"),
    ("Find the keys and the wallet", ["keys", "wallet"], "find"),
    ("find the keys, the wallet and the phone", ["keys", "wallet", "phone"], "find"),
    ("find the keys, the wallet, and the phone", ["keys", "wallet", "phone"], "find"),
    ("pick up the cup and the plate", ["cup", "plate"], "get"),
    ("put the book and the pen on the desk", ["book", "pen"], "place"),
    ("I need the milk and an apple", ["milk", "apple"], "bring"),
])
def test_several_things_in_one_clause_are_one_clause_each(text, objects, action):
    got = clauses(text)
    assert [c[2] for c in got] == objects and {c[0] for c in got} == {action}


def test_several_things_keep_the_clause_slots_and_text():
    cmd = parse_command("Find the keys and the wallet in the bedroom")
    assert [c.source for c in cmd.clauses] == [NounPhrase("bedroom", "the")] * 2
    assert {c.text for c in cmd.clauses} == {"Find the keys and the wallet in the bedroom"}


def test_and_before_a_verb_still_starts_a_clause():
    assert clauses("Go to the living room, take the soda, and place it on the coffee table") == [
        ("go", "go", None, None, "living room", None), ("get", "take", "soda", None, None, None),
        ("place", "place", "it", None, "coffee table", None)]
    got = clauses("bring me the book and go to the kitchen")
    assert [c[0] for c in got] == ["bring", "go"]
    got = clauses("find the cup and then bring it to me")
    assert [c[0] for c in got] == ["find", "bring"]


def test_an_and_where_one_thing_is_taken_names_the_unknown_verb():
    e = _refuse("go to the kitchen and dance")
    assert "I don't know the verb 'dance'" in str(e) and e.column == 23
    e = _refuse("go to the kitchen and the bedroom")
    assert e.found == "the" and e.column == 23


@pytest.mark.parametrize("text,words,det", [
    ("Bring me something to drink", "something to drink", "some"),
    ("fetch me something to eat", "something to eat", "some"),
    ("I'd like something to read", "something to read", "some"),
    ("bring me anything to write with", "something to write with", "any"),
    ("find something to play with in the bedroom", "something to play with", "some"),
])
def test_a_class_by_its_use(text, words, det):
    obj = parse_command(text).clauses[0].object
    assert (obj.text, obj.determiner, obj.use) == (words, det, words.split()[2])


def test_something_alone_is_not_a_thing():
    _refuse("bring me something")


def _refuse(text: str) -> CommandSyntaxError:
    with pytest.raises(CommandSyntaxError) as info:
        parse_command(text)
    return info.value


def test_a_leading_pronoun_is_open_only_in_a_conversation():
    _refuse("Bring it to me")
    (c,) = parse_command("Bring it to me", open_pronouns=True).clauses
    assert c.object.pronoun and c.recipient == "me"


# ---- answers ------------------------------------------------------------------------

@pytest.mark.parametrize("text,expects,kind,value,negated", [
    ("the bedroom one", "room", "thing", "bedroom", False),
    ("not the bedroom one", "room", "thing", "bedroom", True),
    ("not in the kitchen", "place", "place", None, True),
    ("no, not the red one", "thing", "thing", "red", True),
    ("not that one", "thing", "other", None, False),
    ("the other one", "choice", "other", None, False),
    ("2", "room", "ordinal", "2", False),
    ("the 3rd", "thing", "ordinal", "3", False),
    ("the last one", "choice", "ordinal", "-1", False),
])
def test_answers_as_people_give_them(text, expects, kind, value, negated):
    a = parse_answer(text, expects=expects)
    assert (a.kind, a.value, a.negated) == (kind, value, negated)


@pytest.mark.parametrize("text", ["bring the book here", "bring the book over here", "take the book here",
                                  "deliver the book here"])
def test_here_is_to_the_speaker(text):
    ((action, _verb, obj, _src, dest, recipient),) = clauses(text)
    assert (action, obj, dest, recipient) == ("bring", "book", None, "me")


@pytest.mark.parametrize("text,verb", [("put away the milk", "put away"), ("put the milk away", "put away"),
                                       ("Could you put the milk away please", "put away")])
def test_put_away_is_a_place_with_no_destination(text, verb):
    assert clauses(text) == [("place", verb, "milk", None, None, None)]


def test_a_misspelt_verb_is_said_back_with_the_nearest_verb():
    e = _refuse("brnig me the book")
    assert "I don't know the verb 'brnig'; did you mean 'bring'?" in str(e)
    assert "did you mean" not in str(_refuse("sing a song"))


@pytest.mark.parametrize("text,want", [
    ("hand over the book", [("bring", "hand over", "book", None, None, "me")]),
    ("Hand me over the remote control", [("bring", "hand me", "remote control", None, None, "me")]),
    ("pass the salt over", [("bring", "pass over", "salt", None, None, "me")]),
    ("bring over the cup from the kitchen", [("bring", "bring over", "cup", "kitchen", None, "me")]),
    ("hand the book over here", [("bring", "hand", "book", None, None, "me")]),
])
def test_handing_over(text, want):
    """ "hand over the X", "hand me over the X", "pass the X over": a hand-over to the speaker."""
    assert clauses(text) == want
