"""What the command and the answer grammars share: noun phrases and error analysis.

Both grammars read a thing or a place the same way (an optional determiner, a run of
ordinary words, located phrases to the right) and both explain a refusal the same way
(parse the text before the offending token again and ask the parser what it accepts
there). This module holds those parts once; ``homekb.lang.commands`` and
``homekb.lang.answers`` build on it.
"""

from __future__ import annotations

import dataclasses
import unicodedata
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

from lark import Lark, Token, Transformer, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken

from homekb.api.questions.base import join_or

__all__ = [
    "NounPhrase",
    "Located",
    "NameWords",
    "PhraseBuilder",
    "Failure",
    "analyse",
    "stack_tokens",
    "join",
    "normalise",
    "shown",
    "word",
    "tok_span",
]


@dataclass(frozen=True)
class NounPhrase:
    """A noun phrase as said: the name words, its determiner, where it is said to be.

    ``text`` is the name's words lower-cased and joined by single spaces ("bottle of
    water", "rubik's cube"); for a pronoun it is the pronoun ("it"). ``span`` is the
    (start, end) character offsets of the whole phrase (determiner and located phrase
    included) in ``ParsedCommand.text``; it does not take part in ``==``, so phrases
    that say the same thing compare equal wherever they were said.
    """

    text: str
    determiner: str | None = None
    location: "Located | None" = None
    span: tuple[int, int] = field(default=(0, 0), compare=False)
    pronoun: bool = False
    #: for a thing said by its use ("something to drink"): the verb of the use ("drink")
    use: str | None = None


@dataclass(frozen=True)
class Located:
    """A located phrase inside a noun phrase: "the shelf *in the bedroom*"."""

    preposition: str  # "in" | "inside" | "into" | "on" | "onto" | "at" | "near" | "under" | "beside" | "behind"
    phrase: NounPhrase


# ---- text ------------------------------------------------------------------------------


def normalise(text: str) -> str:
    """NFC, and the typographic apostrophe as a plain one (same length, spans unchanged)."""
    return unicodedata.normalize("NFC", text).replace("\u2019", "'").replace("\u02bc", "'")


def shown(text: str, width: int = 80) -> str:
    """The text as quoted back to a person: one line, at most ``width`` characters."""
    flat = " ".join(text.split())
    return flat if len(flat) <= width else flat[: width - 1] + "…"


def join(items: list[str]) -> str:
    """ "nothing", "a", "a or b", "a, b or c": what was expected, in words."""
    return join_or(items) or "nothing"


def word(tok: Token) -> str:
    """A token's text, lower-cased: how a name's words and keywords are kept."""
    return str(tok).lower()


def tok_span(tok: Token) -> tuple[int, int]:
    return (tok.start_pos, tok.end_pos)  # type: ignore[return-value]


# ---- noun phrases while the parser reduces ---------------------------------------------


class NameWords:
    """The words of a name while the tree is built."""

    __slots__ = ("words", "span")

    def __init__(self, words: list[str], span: tuple[int, int]) -> None:
        self.words = words
        self.span = span


class PhraseBuilder(Transformer):
    """Noun phrases, built while the LALR parser reduces (the rules ``name``, ``det``,
    ``loc_prep``, ``named``, ``pronoun``, ``located``, ``np`` and ``np_plain`` of both
    grammars)."""

    def name(self, c: list[Any]) -> NameWords:
        toks = [t for t in c if isinstance(t, Token)]
        return NameWords([word(t) for t in toks], (toks[0].start_pos, toks[-1].end_pos))

    def det(self, c: list[Token]) -> Token:
        return c[0]

    def loc_prep(self, c: list[Token]) -> Token:
        return c[0]

    def named(self, c: list[Any]) -> NounPhrase:
        det, name = c
        start = det.start_pos if det is not None else name.span[0]
        return NounPhrase(" ".join(name.words), word(det) if det is not None else None,
                          span=(start, name.span[1]))

    def pronoun(self, c: list[Token]) -> NounPhrase:
        return NounPhrase(word(c[0]), None, span=tok_span(c[0]), pronoun=True)

    def located(self, c: list[Any]) -> Located:
        return Located(word(c[0]), c[1])

    def np(self, c: list[Any]) -> NounPhrase:
        phrase = c[0]
        loc = c[1] if len(c) > 1 else None
        if loc is None:
            return phrase
        return dataclasses.replace(phrase, location=loc, span=(phrase.span[0], loc.phrase.span[1]))

    def np_plain(self, c: list[Any]) -> NounPhrase:
        return c[0]


# ---- error analysis -------------------------------------------------------------------


def _tokens(obj: Any) -> list[Token]:
    """The tokens inside a parser stack value (a token, a tree or a list of them), in order."""
    if isinstance(obj, Token):
        return [obj]
    if isinstance(obj, Tree):
        children: Iterable[Any] = obj.children
    elif isinstance(obj, (list, tuple)):
        children = obj
    else:
        return []
    return [tok for child in children for tok in _tokens(child)]


def stack_tokens(stack: list[Any]) -> list[Token]:
    """The tokens on the parser stack, oldest first (built values, such as noun phrases,
    hold none). A rule inlined into its parent (``_find_verb: LOOK FOR``) waits on the
    stack as one tree: its tokens count one by one, as if written in the parent."""
    return [tok for v in stack for tok in _tokens(v)]


def _accepted_before(parser: Lark, text: str, pos: int, start: str | None = None
                     ) -> tuple[set[str], list[Any]]:
    """Terminals the grammar accepts at ``pos``, exactly, and the parser stack there.

    The failed parse is no guide (LALR may have reduced on the bad lookahead, and its
    lookahead sets are merged across contexts), so the text before ``pos`` is parsed
    again and the parser asked what it accepts next.
    """
    ip = parser.parse_interactive(text[:pos], start=start)
    ip.exhaust_lexer()
    return set(ip.accepts()), list(ip.parser_state.value_stack)


@dataclass(frozen=True)
class Failure:
    """Where and how a parse failed, before it is put into words."""

    pos: int            # 0-based offset of the offending token or character
    column: int         # 1-based column reported to the user
    found: str          # the token, the character, or ``end``
    found_type: str     # terminal name, "$END", or "$CHAR" for a character no terminal takes
    accepts: set[str]
    stack: list[Any]


def analyse(parser: Lark, e: UnexpectedInput, text: str, start: str | None = None,
            end: str = "the end of the command") -> Failure:
    """Where ``e`` happened in ``text``, what was found there (``end`` at the end of the
    text) and what ``parser`` accepts there instead."""
    if isinstance(e, UnexpectedToken) and e.token.type == "$END":
        pos = len(text)
        column = len(text.rstrip()) + 1
        found, found_type = end, "$END"
    elif isinstance(e, UnexpectedToken):
        pos = e.token.start_pos if e.token.start_pos is not None else len(text)
        column = pos + 1
        found, found_type = str(e.token), e.token.type
    else:
        assert isinstance(e, UnexpectedCharacters)
        pos = e.pos_in_stream
        column = pos + 1
        found, found_type = (text[pos] if pos < len(text) else end), "$CHAR"
    try:
        accepts, stack = _accepted_before(parser, text, pos, start)
    except UnexpectedInput:  # pragma: no cover - the prefix parsed once already
        accepts = set(getattr(e, "expected", None) or getattr(e, "allowed", None) or ())
        stack = []
    return Failure(pos, column, found, found_type, accepts, stack)
