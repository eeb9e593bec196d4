"""Spoken commands: thesis Listing 2.1 and ordinary speech, what each clause means, and
what a refusal tells the person."""

from __future__ import annotations

import logging
import pickle
import re

import pytest
from lark import Lark, logger as lark_logger
from lark.exceptions import UnexpectedInput

from homekb.lang import commands
from homekb.lang.commands import (ACTIONS, ACTIONS_DIR, MAX_COMMAND_LENGTH, RESERVED_WORDS, Clause, CommandSyntaxError, Located, NounPhrase, ParsedCommand, _ToCommand, command_grammar, parse_command, resolve_pronouns)
from homekb.lang.lalr import lalr_parser_of
from homekb.lang.verbs import VERBS, Verb
from homekb.paths import GRAMMAR_DIR


def NP(text: str, det: str | None = "the", loc: Located | None = None) -> NounPhrase:
    return NounPhrase(text, det, loc)


def one(text: str) -> Clause:
    cmd = parse_command(text)
    assert len(cmd.clauses) == 1, cmd
    return cmd.clauses[0]


def slots(c: Clause) -> tuple:
    return (c.action, c.verb, c.object, c.source, c.destination, c.recipient)


def refuse(text: str) -> CommandSyntaxError:
    with pytest.raises(CommandSyntaxError) as info:
        parse_command(text)
    return info.value


# ---- the grammar itself -----------------------------------------------------------------


def test_grammar_is_conflict_free_lalr(caplog):
    """Lark resolves LALR conflicts silently unless debug is on: there must be none."""
    lark_logger.setLevel(logging.DEBUG)
    try:
        with caplog.at_level(logging.DEBUG, logger="lark"):
            Lark(command_grammar(), parser="lalr", lexer="contextual", maybe_placeholders=True,
                 debug=True)
    finally:
        lark_logger.setLevel(logging.WARNING)
    assert not [r for r in caplog.records if "conflict" in r.getMessage().lower()]


_KEYWORD = re.compile(r"^([A-Z_]+)\.2:\s*/(?:\(\?:)?([a-z|]+)\)?/i _B$", re.M)


def test_reserved_words_are_the_keywords_of_the_grammar():
    """Every keyword terminal of the composed grammar (command.lark, the action files, the
    verbs' part) is reserved, and every reserved word is a keyword: but for ROBOT and ASK,
    keywords only where a command starts."""
    keywords = {name: words.split("|") for name, words in _KEYWORD.findall(command_grammar())}
    assert {"ME", "PLEASE", "BRING", "LOOK", "PICK"} <= set(keywords)
    said = {w for name, words in keywords.items() if name not in ("ROBOT", "ASK") for w in words}
    assert said == RESERVED_WORDS
    assert "robot" not in RESERVED_WORDS


def test_each_action_file_defines_its_clause_rule():
    assert ACTIONS == ("bring", "deliver", "find", "get", "go", "place")
    for action in ACTIONS:
        text = (ACTIONS_DIR / f"{action}.lark").read_text(encoding="utf-8")
        assert re.search(rf"^{action}:", text, re.M), action


def test_a_verb_synonym_is_one_row(monkeypatch):
    """The docs' recipe for a synonym ("fetch" said like "bring"): one row of VERBS, and
    the grammar, the reserved words, Clause.verb and the usage follow."""
    fetch = Verb("fetch", "bring", "fetch me the <object> [from the <place>]")
    monkeypatch.setattr(commands, "VERBS", (*VERBS, fetch))
    monkeypatch.setattr("homekb.lang.verbs.VERBS", (*VERBS, fetch))
    monkeypatch.setattr(commands, "BY_TERMINAL", {**commands.BY_TERMINAL, "FETCH": fetch})
    parser = lalr_parser_of(command_grammar(), _ToCommand())
    (c,) = parser.parse("fetch me the cup from the kitchen")
    assert (c.action, c.verb, c.object, c.source, c.recipient) == (
        "bring", "fetch", NP("cup"), NP("kitchen"), "me")
    (c,) = parser.parse("fetch the cup to the table")
    assert (c.action, c.verb, c.destination) == ("deliver", "fetch", NP("table"))
    with pytest.raises(UnexpectedInput):  # reserved: never part of a name
        parser.parse("find the fetch")


def test_a_verb_without_a_rule_is_refused(monkeypatch):
    monkeypatch.setattr(commands, "VERBS", (*VERBS, Verb("fetch", "fech", "fetch the <object>")))
    with pytest.raises(ValueError, match="fech"):
        command_grammar()


@pytest.mark.parametrize("word", sorted(RESERVED_WORDS - {"of"}))
def test_reserved_word_is_never_a_name(word):
    with pytest.raises(CommandSyntaxError):
        parse_command(f"find the {word}")
    try:  # "find the cup please" is fine: but the word never joins the name
        cmd = parse_command(f"find the cup {word}")
    except CommandSyntaxError:
        return
    assert cmd.clauses[0].object == NP("cup")


def test_of_joins_words_but_is_no_name():
    assert one("find the bottle of water").object == NP("bottle of water")
    e = refuse("find the of")
    assert e.column == 10 and e.found == "of"
    e = refuse("find the bottle of")
    assert e.found == "the end of the command" and "a word" in e.expected


# ---- Listing 2.1, verb by verb -------------------------------------------------------------


def test_bring():
    assert slots(one("Bring me the book")) == ("bring", "bring", NP("book"), None, None, "me")
    assert slots(one("Bring the book")) == ("bring", "bring", NP("book"), None, None, None)
    assert slots(one("Bring the book from the kitchen")) == (
        "bring", "bring", NP("book"), NP("kitchen"), None, None)
    c = one("Bring me the salad bowl from the kitchen cabinet")
    assert slots(c) == ("bring", "bring", NP("salad bowl"), NP("kitchen cabinet"), None, "me")
    assert c.source_preposition == "from"
    assert slots(one("bring the book to me")) == ("bring", "bring", NP("book"), None, None, "me")


@pytest.mark.parametrize("text,obj", [
    ("Bring me the soap", "soap"),
    ("Bring me the salad bowl", "salad bowl"),
    ("Bring me the book", "book"),
])
def test_thesis_bring_commands(text, obj):
    assert slots(one(text)) == ("bring", "bring", NP(obj), None, None, "me")


def test_give_me_and_get_me():
    assert slots(one("Give me the bottle of water")) == (
        "bring", "give me", NP("bottle of water"), None, None, "me")
    assert slots(one("give me the cup from the shelf")) == (
        "bring", "give me", NP("cup"), NP("shelf"), None, "me")
    assert slots(one("give the cup to me")) == ("bring", "give", NP("cup"), None, None, "me")
    assert slots(one("get me a drink")) == ("bring", "get me", NP("drink", "a"), None, None, "me")


def test_bring_or_give_to_a_place_is_deliver():
    c = one("bring the cup to the kitchen")
    assert slots(c) == ("deliver", "bring", NP("cup"), None, NP("kitchen"), None)
    assert c.destination_preposition == "to"
    assert slots(one("give the cup to the dining table")) == (
        "deliver", "give", NP("cup"), None, NP("dining table"), None)


def test_deliver():
    c = one("Deliver the apple to the dining table")
    assert slots(c) == ("deliver", "deliver", NP("apple"), None, NP("dining table"), None)
    assert c.destination_preposition == "to"
    assert slots(one("deliver the apple from the kitchen to the dining table")) == (
        "deliver", "deliver", NP("apple"), NP("kitchen"), NP("dining table"), None)
    # a located phrase before "to" stays with the object
    c = one("deliver the book on the shelf to the desk")
    assert c.object == NP("book", loc=Located("on", NP("shelf")))
    assert c.destination == NP("desk")


def test_take_rule():
    # destination, no source -> deliver
    assert slots(one("Take the cup to the kitchen table")) == (
        "deliver", "take", NP("cup"), None, NP("kitchen table"), None)
    # neither -> get ("find and grasp")
    assert slots(one("take the soda")) == ("get", "take", NP("soda"), None, None, None)
    # source only -> get
    assert slots(one("take the soda from the fridge")) == (
        "get", "take", NP("soda"), NP("fridge"), None, None)
    # source and destination -> get, keeping both
    c = one("take the cup from the sink to the table")
    assert slots(c) == ("get", "take", NP("cup"), NP("sink"), NP("table"), None)
    assert (c.source_preposition, c.destination_preposition) == ("from", "to")


def test_find():
    assert slots(one("find the cup")) == ("find", "find", NP("cup"), None, None, None)
    assert slots(one("locate the keys")) == ("find", "locate", NP("keys"), None, None, None)
    c = one("Look for the wallet in the bedroom")
    assert slots(c) == ("find", "look for", NP("wallet"), NP("bedroom"), None, None)
    assert c.source_preposition == "in"
    c = one("find the cup from the kitchen")
    assert c.source == NP("kitchen") and c.source_preposition == "from"
    c = one("find the cup at the sink")
    assert c.source == NP("sink") and c.source_preposition == "at"


def test_find_trailing_location_is_the_source_chain():
    c = one("find the cup in the cabinet in the kitchen")
    assert c.object == NP("cup")
    assert c.source == NP("cabinet", loc=Located("in", NP("kitchen")))
    assert c.source_preposition == "in"


def test_go():
    c = one("go to the kitchen")
    assert slots(c) == ("go", "go", None, None, NP("kitchen"), None)
    assert c.destination_preposition == "to"
    c = one("Navigate to the lobby")
    assert slots(c) == ("go", "navigate", None, None, NP("lobby"), None)
    c = one("Enter the bedroom")
    assert slots(c) == ("go", "enter", None, None, NP("bedroom"), None)
    assert c.destination_preposition is None
    c = one("go into the bedroom")
    assert slots(c) == ("go", "go", None, None, NP("bedroom"), None)
    assert c.destination_preposition == "into"
    assert one("go inside the bathroom").destination_preposition == "inside"
    assert one("go to the table in the kitchen").destination == NP(
        "table", loc=Located("in", NP("kitchen")))


def test_get():
    assert slots(one("get the cup")) == ("get", "get", NP("cup"), None, None, None)
    assert slots(one("grasp the cup from the table")) == (
        "get", "grasp", NP("cup"), NP("table"), None, None)
    assert slots(one("Pick up the ball")) == ("get", "pick up", NP("ball"), None, None, None)
    c = one("Pick the ball up")
    assert slots(c) == ("get", "pick up", NP("ball"), None, None, None)
    assert c.text == "Pick the ball up" and c.span == (0, 16)
    assert slots(one("pick up the ball from the floor")) == (
        "get", "pick up", NP("ball"), NP("floor"), None, None)
    assert slots(one("pick the ball up from the floor")) == (
        "get", "pick up", NP("ball"), NP("floor"), None, None)


def test_place():
    c = one("place the cup on the table")
    assert slots(c) == ("place", "place", NP("cup"), None, NP("table"), None)
    assert c.destination_preposition == "on"
    c = one("Put the mug in the kitchen cabinet")
    assert slots(c) == ("place", "put", NP("mug"), None, NP("kitchen cabinet"), None)
    assert c.destination_preposition == "in"
    assert one("put the mug into the cabinet").destination_preposition == "into"
    assert one("put the mug inside the cabinet").destination_preposition == "inside"
    c = one("put the mug on the shelf in the bedroom")
    assert c.destination == NP("shelf", loc=Located("in", NP("bedroom")))
    c = one("put the book from the shelf on the table")
    assert (c.object, c.source, c.destination) == (NP("book"), NP("shelf"), NP("table"))


# ---- the thesis's commands -------------------------------------------------------------------

TABLE_2_4 = [
    ("Go to the kitchen.", [("go", None, None, NP("kitchen"))]),
    ("Find the bottle of wine in the kitchen.", [("find", NP("bottle of wine"), NP("kitchen"), None)]),
    ("Go to the living room and find a book.",
     [("go", None, None, NP("living room")), ("find", NP("book", "a"), None, None)]),
    ("Find a toy in the living room.", [("find", NP("toy", "a"), NP("living room"), None)]),
    ("Find the makeup.", [("find", NP("makeup"), None, None)]),
    ("Find the Rubik's cube.", [("find", NP("rubik's cube"), None, None)]),
    ("Find the hammer on the table.", [("find", NP("hammer"), NP("table"), None)]),
    ("Find a drink.", [("find", NP("drink", "a"), None, None)]),
]


@pytest.mark.parametrize("text,expected", TABLE_2_4)
def test_table_2_4(text, expected):
    cmd = parse_command(text)
    assert [(c.action, c.object, c.source, c.destination) for c in cmd.clauses] == expected


@pytest.mark.parametrize("text,obj,source", [
    ("Find the wrench", "wrench", None),
    ("Find the sponge on the kitchen cabinet", "sponge", "kitchen cabinet"),
    ("Find the nail in the bedroom", "nail", "bedroom"),
    ("Find the luggage on the bed", "luggage", "bed"),
    ("Find the tool in the lobby", "tool", "lobby"),
])
def test_chapter_3_commands(text, obj, source):
    c = one(text)
    assert c.action == "find" and c.object == NP(obj)
    assert c.source == (NP(source) if source else None)


def test_three_clauses_with_pronoun():
    text = "Go to the living room, take the soda, and place it on the coffee table"
    cmd = parse_command(text)
    assert [c.action for c in cmd.clauses] == ["go", "get", "place"]
    go, take, place = cmd.clauses
    assert go.destination == NP("living room")
    assert take.verb == "take" and take.object == NP("soda")
    assert place.object == NounPhrase("it", None, pronoun=True)
    assert place.destination == NP("coffee table")
    assert [c.text for c in cmd.clauses] == [
        "Go to the living room", "take the soda", "place it on the coffee table"]
    for c in cmd.clauses:
        assert text[c.span[0]:c.span[1]] == c.text
    assert text[place.object.span[0]:place.object.span[1]] == "it"

    resolved = resolve_pronouns(cmd)
    assert resolved.clauses[2].object == NP("soda")
    assert resolved.clauses[2].object.pronoun is False
    assert resolved.clauses[2].object.span == place.object.span
    assert resolved.clauses[:2] == cmd.clauses[:2]


def test_resolve_pronouns_chains_and_nests():
    cmd = parse_command("take the cup, put it on the table and then bring it to me")
    r = resolve_pronouns(cmd)
    assert [c.object for c in r.clauses] == [NP("cup")] * 3
    r = resolve_pronouns(parse_command("find the box and put the ball in it"))
    assert r.clauses[1].destination == NP("box")
    r = resolve_pronouns(parse_command("find the shelf, then bring me the book on it"))
    assert r.clauses[1].object == NP("book", loc=Located("on", NP("shelf")))
    # the antecedent skips clauses without an object
    r = resolve_pronouns(parse_command("take the cup, go to the kitchen and place it on the sink"))
    assert r.clauses[2].object == NP("cup")
    with pytest.raises(ValueError):
        resolve_pronouns(ParsedCommand("x", (dataclass_clause_with_pronoun(),)))


def dataclass_clause_with_pronoun() -> Clause:
    return Clause("get", "take", NounPhrase("it", None, pronoun=True), None, None, None, (0, 1), "x")


def test_pronouns_that_this_them():
    cmd = parse_command("find the cups and bring them to me")
    assert cmd.clauses[1].object == NounPhrase("them", None, pronoun=True)
    cmd = parse_command("find the cup and take that")
    assert cmd.clauses[1].object == NounPhrase("that", None, pronoun=True)
    # followed by a name, "this"/"that" are determiners
    assert one("take that cup").object == NP("cup", "that")
    assert one("take this red cup").object == NP("red cup", "this")


# ---- located phrases, names, determiners ----------------------------------------------------


def test_located_phrase_stays_in_the_object():
    c = one("Bring me the book on the shelf in the bedroom")
    assert c.object == NP("book", loc=Located("on", NP("shelf", loc=Located("in", NP("bedroom")))))
    assert c.source is None
    text = "Bring me the book on the shelf in the bedroom"
    assert text[c.object.span[0]:c.object.span[1]] == "the book on the shelf in the bedroom"
    shelf = c.object.location.phrase
    assert text[shelf.span[0]:shelf.span[1]] == "the shelf in the bedroom"
    c = one("get the cup in the kitchen cabinet")
    assert c.object == NP("cup", loc=Located("in", NP("kitchen cabinet")))
    c = one("bring me the book on the desk from the study")
    assert c.object == NP("book", loc=Located("on", NP("desk")))
    assert c.source == NP("study")


@pytest.mark.parametrize("prep", ["in", "inside", "into", "on", "onto", "at", "near", "under",
                                  "beside", "behind"])
def test_located_prepositions(prep):
    assert one(f"bring me the cup {prep} the box").object == NP("cup", loc=Located(prep, NP("box")))


@pytest.mark.parametrize("det", ["the", "a", "an", "some", "any", "my", "your", "our", "this",
                                 "that", "these", "those"])
def test_determiners(det):
    assert one(f"bring me {det} apple").object == NP("apple", det)


def test_no_determiner():
    assert one("bring me water").object == NP("water", None)
    assert one("go to kitchen").destination == NP("kitchen", None)


def test_multiword_names():
    assert one("find the bottle of water").object == NP("bottle of water")
    assert one("find the box of the toys").object == NP("box of the toys")
    assert one("find the t-shirt").object == NP("t-shirt")
    assert one("find the 7-up can").object == NP("7-up can")
    assert one("bring me a can of soda").object == NP("can of soda", "a")
    assert one("find the robot").object == NP("robot")
    assert one("find the theater ticket").object == NP("theater ticket")
    assert one("Find the Rubik\u2019s cube").object == NP("rubik's cube")


# ---- politeness, punctuation, case, spacing --------------------------------------------------


@pytest.mark.parametrize("text", [
    "go to the kitchen",
    "Go to the kitchen.",
    "GO TO THE KITCHEN!",
    "go to the kitchen?!",
    "please go to the kitchen",
    "Please, go to the kitchen",
    "go to the kitchen please",
    "go to the kitchen, please.",
    "Robot, go to the kitchen",
    "robot go to the kitchen",
    "could you go to the kitchen?",
    "Can you go to the kitchen",
    "would you please go to the kitchen?",
    "Robot, could you please go to the kitchen, please?",
    "will you go to the kitchen",
    "   go    to\tthe \n kitchen   ",
])
def test_politeness_and_punctuation(text):
    c = one(text)
    assert slots(c) == ("go", "go", None, None, NP("kitchen"), None)
    assert c.text.lower().split() == ["go", "to", "the", "kitchen"]


@pytest.mark.parametrize("text", [
    "go to the kitchen and find the cup",
    "go to the kitchen, find the cup",
    "go to the kitchen, and find the cup",
    "go to the kitchen then find the cup",
    "go to the kitchen and then find the cup",
    "go to the kitchen, then find the cup",
    "go to the kitchen, and then find the cup.",
    "go to the kitchen. find the cup.",
    "Go to the kitchen. Then find the cup!",
    "go to the kitchen; find the cup",
])
def test_clause_separators(text):
    cmd = parse_command(text)
    assert [c.action for c in cmd.clauses] == ["go", "find"]
    assert cmd.clauses[1].object == NP("cup")


def test_case_is_kept_in_text_but_not_in_names():
    cmd = parse_command("BRING ME THE Salad BOWL")
    assert cmd.clauses[0].object == NP("salad bowl")
    assert cmd.clauses[0].text == "BRING ME THE Salad BOWL"
    assert cmd.text == "BRING ME THE Salad BOWL"


# ---- bad and odd input ----------------------------------------------------------------------


def test_unicode_names():
    assert one("Bring me the café au lait").object == NP("café au lait")
    assert one("Bring me the 日本茶").object == NP("日本茶")
    # decomposed accents are composed first (NFC); spans index the composed text
    cmd = parse_command("Bring me the cafe\u0301")
    assert cmd.clauses[0].object == NP("café")
    assert cmd.text == "Bring me the café"


@pytest.mark.parametrize("text", [
    "Find the x'), halt, ('",
    "Find the 'cup'",
    'Find the "cup"',
    "find the cup_1",
    "find the cup :- halt.",
    "find the cup(X)",
    "find the cup \\+ true",
    "go to the kitchen; drop table rooms; --",
])
def test_hostile_names_are_refused_cleanly(text):
    e = refuse(text)
    assert e.column >= 1 and e.found
    assert "I did not understand" in str(e)


def test_hostile_quote_reports_the_character():
    e = refuse("Find the x'), halt, ('")
    assert e.column == 11 and e.found == "'"
    assert "unexpected character" in str(e) and "column 11" in str(e)


def test_empty_and_whitespace():
    e = refuse("")
    assert "empty" in str(e) and e.column == 1
    e = refuse("   \n\t ")
    assert "only whitespace" in str(e)
    assert "I can bring" in str(e)


def test_too_long():
    e = refuse("go to the kitchen " * 600)  # about 10 kB
    assert str(MAX_COMMAND_LENGTH) in str(e) and e.column == MAX_COMMAND_LENGTH + 1
    assert len(str(e)) < 400
    assert one("find the " + "x" * (MAX_COMMAND_LENGTH - 9)).object.text == "x" * 991


def test_long_but_allowed_command_is_quoted_short():
    text = "find the " + " ".join(["cup"] * 200) + " #"
    e = refuse(text)
    assert len(str(e)) < 500 and "…" in str(e)


def test_not_a_string():
    with pytest.raises(TypeError):
        parse_command(None)  # type: ignore[arg-type]


# ---- refusals: never misread, say what was not understood ---------------------------------------


def test_unknown_verb():
    e = refuse("sing a song")
    assert e.column == 1 and e.found == "sing"
    assert "I don't know the verb 'sing'" in str(e)
    assert str(e).startswith('I did not understand "sing a song" (at column 1:')
    assert "I can bring, deliver, find, go to, get, place and take things" in str(e)
    e = refuse("go to the kitchen and dance")
    assert e.column == 23 and "the verb 'dance'" in str(e)


@pytest.mark.parametrize("text,column,found,needs,usage", [
    ("bring", 6, "the end of the command", "the name of a thing", "bring me the <object>"),
    ("bring me", 9, "the end of the command", "the name of a thing", "bring me the <object>"),
    ("find", 5, "the end of the command", "the name of a thing", "find the <object>"),
    ("find the", 9, "the end of the command", "the name of a thing", "find the <object>"),
    ("go the kitchen", 4, "the", "'to'", "go to the <place>"),
    ("go", 3, "the end of the command", "'to'", "go to the <place>"),
    ("go to", 6, "the end of the command", "the name of a place", "go to the <place>"),
    ("place the cup", 14, "the end of the command", "'in', 'on' or a similar preposition",
     "place the <object> on the <furniture>"),
    ("put the cup", 12, "the end of the command", "'in', 'on' or a similar preposition",
     "put the <object> on the <furniture>"),
    ("deliver the cup", 16, "the end of the command", "'to'", "deliver the <object> to the <furniture>"),
    ("deliver the cup on the table", 29, "the end of the command", "'to'", "deliver the <object> to"),
    ("look the cup", 6, "the", "'for'", "look for the <object>"),
    ("pick the ball", 14, "the end of the command", "'up'", "pick up the <object>"),
    ("give the cup", 13, "the end of the command", "'to'", "give me the <object>"),
    ("take the cup to", 16, "the end of the command", "the name of a place", "take the <object>"),
    ("enter", 6, "the end of the command", "the name of a place", "enter the <room>"),
])
def test_incomplete_commands(text, column, found, needs, usage):
    e = refuse(text)
    assert (e.column, e.found) == (column, found), str(e)
    assert needs in e.expected, e.expected
    assert usage in str(e)


def test_missing_name_is_a_place_after_to():
    e = refuse("go to the")
    assert e.expected == ["the name of a place"]


def test_trailing_garbage():
    e = refuse("go to the kitchen ;-)")
    assert e.found == "-" and e.column == 20
    e = refuse("bring me the book the")
    assert e.found == "the" and e.column == 19
    e = refuse("go to the kitchen and")
    assert e.found == "the end of the command" and any("verb" in x for x in e.expected)
    # "find the cup and the plate" is two finds now (issue 14); one place to go is one
    e = refuse("go to the kitchen and the bedroom")
    assert e.found == "the" and e.column == 23


def test_sentences_that_are_not_commands():
    for text in ["the cup", "it", "please", "robot", "could you", "and go to the kitchen",
                 "kitchen", "to the kitchen", "what is in the kitchen?"]:
        e = refuse(text)
        assert e.column >= 1


def test_pronoun_needs_an_antecedent():
    e = refuse("take it")
    assert e.column == 6 and e.found == "it"
    assert "'it' has nothing to refer to" in str(e)
    e = refuse("go to the kitchen and take it")
    assert e.column == 28 and "nothing to refer to" in str(e)
    e = refuse("put the cup on it")
    assert e.column == 16
    e = refuse("Place them on the table")
    assert "'them' has nothing to refer to" in str(e)


def test_error_pickles():
    e = refuse("go the kitchen")
    e2 = pickle.loads(pickle.dumps(e))
    assert (str(e2), e2.column, e2.found, e2.expected) == (str(e), e.column, e.found, e.expected)
    assert isinstance(e2, ValueError)


# ---- contract and speed -------------------------------------------------------------------


def test_dataclasses_are_frozen_and_hashable():
    cmd = parse_command("bring me the book on the shelf")
    with pytest.raises(Exception):
        cmd.clauses[0].action = "go"  # type: ignore[misc]
    hash(cmd)
    assert cmd == parse_command("bring me the book on the shelf")


def test_span_not_compared_but_kept():
    a = one("find the cup").object
    b = one("please find the cup").object
    assert a == b and a.span != b.span


def test_no_grammar_names_of_the_house():
    """The grammar is syntax only: it names no object, furniture or room."""
    for path in [GRAMMAR_DIR / "command.lark", *sorted(ACTIONS_DIR.glob("*.lark"))]:
        text = path.read_text(encoding="utf-8")
        code = "\n".join(line.split("//")[0] for line in text.splitlines())
        for word in ["kitchen", "bedroom", "table", "shelf", "soda", "book", "cup", "cabinet"]:
            assert not re.search(rf"\b{word}\b", code, re.I), (path.name, word)
