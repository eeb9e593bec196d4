"""Questions about the home ("Where is the book?", "How many cups are in the kitchen?") as data.

``parse_question(text)`` reads a question with ``grammar/question.lark`` appended to the
command grammar (``homekb.lang.commands.command_grammar``), so its things and places are
the command's noun phrases, grounded later exactly as a command's are; it returns a
``ParsedQuestion``: the kind, the subject phrase, the place asked about. The grammar is
read from the files when the parser is first built, so a change to the command grammar's
noun phrases is a change here too.

``looks_like_question(text)`` says whether a sentence that did not parse is still meant as
a question about the home (it starts with where / what / why / how many / whereabouts, or
"is there" and the like), so the dialog answers "I did not understand the question"
rather than handing it to the command reader, which would refuse "where" as a verb.

User text never becomes Prolog source: it only ever becomes these dataclasses.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from typing import Any

from lark import Lark, Token
from lark.exceptions import UnexpectedInput

from homekb.lang.commands import MAX_COMMAND_LENGTH, command_grammar
from homekb.lang.lalr import lalr_parser_of
from homekb.lang.phrases import Located, NounPhrase, PhraseBuilder, analyse, join, normalise, shown
from homekb.paths import GRAMMAR_DIR

__all__ = ["KINDS", "ParsedQuestion", "QuestionSyntaxError", "QUESTION_HELP", "looks_like_question",
           "parse_question", "question_grammar"]

#: the kinds of question the grammar tells apart (its rules of the same names)
KINDS = ("where", "usual_place", "contents", "exists", "count", "definition", "why", "place_check")

QUESTION_HELP = ('I can answer where things are or usually go ("Where is the book?"), what is on or in '
                 'a place ("What\'s in the fridge?"), whether there is something ("Is there any milk?"), '
                 'how many ("How many cups are in the kitchen?"), what something is ("What is a durian?") '
                 'and, after a command, why I chose a place ("Why the shelf?").')

END = "the end of the question"


@dataclass(frozen=True)
class ParsedQuestion:
    """A question: its ``kind`` (one of ``KINDS``), the thing it is about (``subject``: a
    noun phrase, None for "Why?"), the place it asks about (``place``: "in the kitchen",
    the located phrase; for a subject said with its place, "the milk in the fridge", that
    place stays inside the subject), ``there`` for "why there?", and the text (NFC)."""

    kind: str
    text: str
    subject: NounPhrase | None = None
    place: Located | None = None
    there: bool = False


class QuestionSyntaxError(ValueError):
    """A question that does not parse: ``column`` (1-based) and ``found`` say where and what."""

    def __init__(self, reason: str, *, text: str, column: int, found: str = "") -> None:
        self.reason = reason
        self.text = text
        self.column = column
        self.found = found
        if not text.strip() or len(text) > MAX_COMMAND_LENGTH:
            message = f"{reason[0].upper()}{reason[1:]}. {QUESTION_HELP}"
        else:
            message = f'I did not understand the question "{shown(text)}" (at column {column}: {reason}). ' \
                      + QUESTION_HELP
        super().__init__(message)

    def __reduce__(self) -> tuple[Any, ...]:
        return (_rebuild, (self.reason, self.text, self.column, self.found))


def _rebuild(reason: str, text: str, column: int, found: str) -> QuestionSyntaxError:
    return QuestionSyntaxError(reason, text=text, column=column, found=found)


# ---- the grammar -----------------------------------------------------------------------


def question_grammar() -> str:
    """The command grammar as composed now, then ``grammar/question.lark`` (start ``question``)."""
    return command_grammar() + "\n// ---- grammar/question.lark\n" + \
        (GRAMMAR_DIR / "question.lark").read_text(encoding="utf-8")


def _phrase(c: list[Any]) -> NounPhrase | None:
    return next((x for x in c if isinstance(x, NounPhrase)), None)


def _place(c: list[Any]) -> Located | None:
    return next((x for x in c if isinstance(x, Located)), None)


class _ToQuestion(PhraseBuilder):
    """Builds the ParsedQuestion while the parser reduces (text filled in afterwards)."""

    def _simple(kind: str):  # type: ignore[misc]
        def build(self: "_ToQuestion", c: list[Any]) -> ParsedQuestion:
            return ParsedQuestion(kind, "", _phrase(c), _place(c))
        return build

    where = _simple("where")
    usual_place = _simple("usual_place")
    exists = _simple("exists")
    count = _simple("count")
    definition = _simple("definition")
    del _simple

    def contents(self, c: list[Any]) -> ParsedQuestion:
        return ParsedQuestion("contents", "", None, _place(c))

    def place_check(self, c: list[Any]) -> ParsedQuestion:
        phrase = _phrase(c)
        # "is the milk in the fridge": the place is the subject's located phrase
        assert phrase is not None
        return ParsedQuestion("place_check", "", phrase, phrase.location)

    def why(self, c: list[Any]) -> ParsedQuestion:
        there = any(isinstance(t, Token) and t.type == "Q_THERE" for t in c)
        return ParsedQuestion("why", "", _phrase(c), None, there)

    def question(self, c: list[Any]) -> ParsedQuestion:
        return next(x for x in c if isinstance(x, ParsedQuestion))


@functools.lru_cache(maxsize=1)
def _parser() -> Lark:
    """The LALR parser, built once per process from the grammar files as they are then."""
    return lalr_parser_of(question_grammar(), _ToQuestion(), start=["question"])


# ---- reading ---------------------------------------------------------------------------


_QUESTION_START = re.compile(
    r"\s*(?:robot\s*,?\s*)?(?:(?:can|could|would|will)\s+you\s+(?:please\s+)?tell\s+me\b|"
    r"(?:please\s+)?tell\s+me\b|do\s+you\s+know\b|any\s+idea\b|i\s+wonder\b)?\s*,?\s*"
    r"(?:where|whereabouts|wheres|what|whats|why|how\s+many|how\s+come|is\s+there|are\s+there|there's|"
    r"do\s+we\s+have|have\s+we\s+got)(?![^\W_])", re.I)


def looks_like_question(text: str) -> bool:
    """Whether ``text`` is meant as a question about the home, parsed or not: it opens
    with a question word this grammar answers (after "Robot," or "could you tell me")."""
    return bool(_QUESTION_START.match(normalise(text)))


def parse_question(text: str, explain: bool = True) -> ParsedQuestion:
    """The question ``text`` as data. Raises QuestionSyntaxError (a ValueError) for empty or
    overlong text and for anything the grammar does not accept, saying where and what was
    expected there (``explain``; without it, only where: the conversation's first reader
    offers every command to this parser, and says nothing of a refusal)."""
    if not isinstance(text, str):
        raise TypeError(f"a question must be a str, not {type(text).__name__}")
    if len(text) > MAX_COMMAND_LENGTH:
        raise QuestionSyntaxError(f"the question is {len(text)} characters long; at most "
                                  f"{MAX_COMMAND_LENGTH} are accepted", text=text,
                                  column=MAX_COMMAND_LENGTH + 1, found=f"{len(text)} characters")
    if not text.strip():
        raise QuestionSyntaxError("the question is empty", text=text, column=1, found=END)
    norm = normalise(text)
    try:
        parsed = _parser().parse(norm, start="question")
    except UnexpectedInput as e:
        if not explain:
            column = (getattr(e, "column", None) or 0)
            raise QuestionSyntaxError("not a question this grammar takes", text=norm, column=column) from None
        f = analyse(_parser(), e, norm, start="question", end=END)
        found = END if f.found_type == "$END" else f"'{f.found}'"
        raise QuestionSyntaxError(f"unexpected {found}" + _expected(f.accepts), text=norm,
                                  column=f.column, found=f.found) from None
    if parsed.kind == "place_check" and parsed.place is None:
        raise QuestionSyntaxError("say where, for example \"is the milk in the fridge?\"",
                                  text=norm, column=len(norm.rstrip()) + 1, found=END)
    return ParsedQuestion(parsed.kind, norm, parsed.subject, parsed.place, parsed.there)


def _expected(accepts: set[str]) -> str:
    words = []
    if accepts & {"WORD", "DET"}:
        words.append("the name of a thing or a place")
    if accepts & {"IN", "ON", "INSIDE", "UNDER", "AT"}:
        words.append("'in', 'on' or a similar preposition")
    if accepts & {"$END", "PUNCT"}:
        words.append(END)
    return f"; expected {join(words)}" if words else ""
