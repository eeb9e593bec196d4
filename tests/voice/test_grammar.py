"""Recognition grammars generated from grammar/*.lark and the KB's names: what they let the
recognizer hear is what the parser reads, with names of the kind each slot needs."""

from __future__ import annotations

import random

import pytest

from homekb.lang.answers import parse_answer
from homekb.lang.commands import CommandSyntaxError, parse_command
from homekb.voice.fsg import compile_jsgf
from homekb.voice.jsgf import Vocabulary, _definitions, answer_jsgf, command_jsgf, terminal_words
from homekb.lang.commands import command_grammar

VOCAB = Vocabulary(things=("book", "bottle of wine", "cup", "drink", "salad bowl"),
                   rooms=("kitchen", "bedroom", "living room"),
                   furniture=("shelf", "coffee table", "sofa"), properties=("red", "blue"))


def everything(word: str) -> bool:
    return True


@pytest.fixture(scope="module")
def commands():
    return compile_jsgf(command_jsgf(VOCAB, everything))


def test_keywords_are_the_words_their_patterns_match():
    defs = _definitions(command_grammar())
    assert terminal_words(defs, "DET") == {"the", "an", "a", "some", "any", "my", "your", "our"}
    assert terminal_words(defs, "ASK") == {"can you", "could you", "would you", "will you"}
    assert terminal_words(defs, "COMMA") == {""} and terminal_words(defs, "PUNCT") == {""}
    assert terminal_words(defs, "WORD") == set()  # a run of letters: the KB's names stand in
    answers = _definitions(open(__import__("homekb.paths", fromlist=["x"]).GRAMMAR_DIR / "answer.lark").read())
    assert terminal_words(answers, "ITS") == {"its", "it's"}
    assert "first" in terminal_words(answers, "ORDINAL") and "2nd" not in terminal_words(answers, "ORDINAL")


@pytest.mark.parametrize("said", [
    "bring me the book", "could you please bring me the salad bowl",
    "go to the kitchen and find a drink", "take the cup to the coffee table",
    "find the bottle of wine in the kitchen", "take the cup and put it on the shelf in the bedroom",
    "robot bring me the book on the shelf in the bedroom", "look for a cup then go to the living room",
    "enter the bedroom", "pick the cup up from the sofa",
])
def test_commands_the_parser_reads_are_heard(commands, said):
    parse_command(said)
    assert commands.accepts(said.split()), said


@pytest.mark.parametrize("said", [
    "go to the book",            # a thing where a place goes
    "bring me the kitchen",      # a place where a thing goes
    "put the cup in the kitchen",  # a room where a thing is put down (on furniture)
    "bring me the spoon",        # not a name of this house
    "find the book the cup",     # two clauses need a word between them when spoken
    "bring me",
])
def test_what_the_robot_would_not_understand_is_not_listened_for(commands, said):
    assert not commands.accepts(said.split()), said


def test_every_sentence_the_grammar_says_parses(commands):
    """A few hundred random walks through the automaton: each is a command the parser reads."""
    by_src = {}
    for a, b, w in commands.arcs:
        by_src.setdefault(a, []).append((b, w))
    rng = random.Random(7)
    for _ in range(300):
        s, words = commands.start, []
        while True:
            moves = by_src.get(s, [])
            if s in commands.finals and (not moves or rng.random() < 0.3):
                break
            b, w = rng.choice(moves)
            if w is not None:
                words.append(w)
            s = b
        text = " ".join(words)
        try:
            parse_command(text)
        except CommandSyntaxError as exc:
            # the one rule past syntax: a pronoun needs a thing before it ("put it on the
            # shelf" alone); the grammar says it, the parser's verdict (Recognizer.load's
            # ``accepts``) turns the hearing down
            assert "nothing to refer to" in exc.reason, f"the grammar says {text!r}, which the parser refuses: {exc}"


@pytest.mark.parametrize("expects, yes, no", [
    ("room", ["in the bedroom", "the kitchen", "it's in the living room", "i don't know"],
     ["on the sofa", "yes", "the book"]),
    ("furniture", ["on the shelf", "on the shelf in the bedroom", "the sofa please"], ["in the kitchen"]),
    ("thing", ["the bottle of wine", "any drink", "the red one"], ["on the shelf", "yes"]),
    ("yes_no", ["yes", "no", "yes please", "i don't think so"], ["the book", "in the kitchen"]),
])
def test_an_open_question_listens_for_its_answer_type(expects, yes, no):
    auto = compile_jsgf(answer_jsgf(expects, VOCAB, everything))
    for said in yes:
        parse_answer(said, expects)
        assert auto.accepts(said.split()), (expects, said)
    for said in no:
        assert not auto.accepts(said.split()), (expects, said)


def test_words_the_dictionary_lacks_are_left_out():
    auto = compile_jsgf(command_jsgf(Vocabulary(("book", "zqxbook"), ("kitchen",), ()), lambda w: w != "zqxbook"))
    assert auto.accepts("bring me the book".split())
    assert not auto.accepts("bring me the zqxbook".split())
