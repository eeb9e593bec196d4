"""The user's answers to the robot's questions (thesis Table 2.3) as typed data.

``parse_answer(text, expects)`` reads an answer such as ``It's on the shelf in the
bedroom``, ``the red one``, ``no idea`` or ``yes`` with the LALR grammar in
``grammar/answer.lark`` and returns an ``Answer``.

``expects`` is what the question asked for. The grammar has one start rule per
expected type (as a conversation engine parses an answer with the rule for the field
it asked about): that rule is tried first, and the general rule ``answer`` after it,
so an answer of another type is still read and the caller can tell ("in the kitchen"
to "In which piece of furniture ...?" is a place ``in`` something: the caller grounds
it and finds a room, not furniture). The rule that matched decides how a bare noun
phrase is read:

=====================  =================  ==================================
expects                start rule         "the bedroom" / "red" is a
=====================  =================  ==================================
place, furniture, room place_answer       place (preposition None)
thing, class           thing_answer       thing
property               property_answer    property ("red"; "the red one")
choice                 choice_answer      thing ("the first one": ordinal)
yes_no                 yes_no_answer      (only yes / no; else the general rule)
None                   answer             thing
=====================  =================  ==================================

Names are kept as said (lower-cased), in ``homekb.lang.phrases.NounPhrase`` (as in
commands); grounding them against the KB is the caller's job.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

from lark import Lark, Token
from lark.exceptions import UnexpectedInput

from homekb.lang.phrases import NounPhrase, PhraseBuilder, analyse, join, normalise, shown, word
from homekb.lang.lalr import lalr_parser

__all__ = [
    "MAX_ANSWER_LENGTH",
    "KINDS",
    "EXPECTS",
    "RESERVED_WORDS",
    "Answer",
    "AnswerSyntaxError",
    "parse_answer",
]

MAX_ANSWER_LENGTH = 1_000
"""Longest answer accepted, in characters."""

KINDS = ("place", "thing", "property", "yes", "no", "unknown", "neither", "any", "ordinal", "other")


_START_FOR = {
    "place": "place_answer",
    "furniture": "place_answer",
    "room": "place_answer",
    "thing": "thing_answer",
    "class": "thing_answer",
    "property": "property_answer",
    "choice": "choice_answer",
    "yes_no": "yes_no_answer",
    None: "answer",
}
EXPECTS = tuple(k for k in _START_FOR if k is not None)
"""The answer types a question may expect (``parse_answer``'s ``expects``)."""

RESERVED_WORDS = frozenset(
    """
    in inside into on onto at near under beside behind next to of
    the an a some my your our this that these those one other
    first second third fourth fifth sixth seventh eighth ninth tenth last
    it it's its is isn't isnt they they're theyre are not i i'm im i'd am do does
    don't dont doesn't doesnt
    have know idea clue dunno sure mind matter think so maybe probably want would like
    yes yeah yep yup okay ok correct no nope nah
    any anything either whatever neither none them please thanks thank
    """.split()
)
"""Words that are never part of a name in an answer (also "2nd", "10th", ...); must
agree with the WORD terminal of ``grammar/answer.lark`` (a test checks it)."""

END = "the end of the answer"

_ORDINALS = {
    "first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5,
    "sixth": 6, "seventh": 7, "eighth": 8, "ninth": 9, "tenth": 10,
}

_HINTS = {
    "place_answer": 'I asked where: answer for example "on the shelf", "in the kitchen" '
                    "or \"I don't know\".",
    "thing_answer": 'I asked which one: answer for example "the red cup", '
                    '"a bottle of water" or "any".',
    "property_answer": 'I asked what it is like: answer for example "red" or "the red one".',
    "choice_answer": 'I asked you to choose: answer for example "the first one", '
                     '"in the bedroom" or "neither".',
    "yes_no_answer": 'I asked a yes-or-no question: answer "yes" or "no".',
    "answer": 'Answer for example "in the kitchen", "the red one", "yes", "no" '
              "or \"I don't know\".",
}


@dataclass(frozen=True)
class Answer:
    """An answer, read with the rule for the expected type or the general one.

    ``kind``: "place" | "thing" | "property" | "yes" | "no" | "unknown" | "neither" |
    "any" | "ordinal". ``phrase``: for place, the furniture or room as said (with its
    own ``.location`` for "the shelf in the bedroom"); for thing, the thing; for any,
    the class when one was said ("any drink"); else None. ``preposition``: for place,
    the word that introduced it ("on", "in", "at", "next to", ...) or None ("the
    bedroom"). ``value``: for property, the words ("red", "light blue"); for thing said
    as "the red one", the property words ("red"), with ``phrase`` None; for ordinal, the
    position as a string ("1", "2", ...; "-1" for "the last one"). ``text``: the answer
    as parsed (Unicode NFC). ``polarity``: "yes" or "no" when the answer said so, also
    in front of a content answer ("no, in the bedroom" is a place with polarity "no"),
    and for a content answer said to be wrong: "not the bedroom one", "not in the
    kitchen" (``negated``). ``kind`` "other": "the other one", "not that one": not the
    one meant, without saying which is.
    """

    kind: str
    phrase: NounPhrase | None
    preposition: str | None
    value: str | None
    text: str
    polarity: str | None = None
    negated: bool = False


class AnswerSyntaxError(ValueError):
    """An answer that does not parse: ``column`` (1-based, from the start of the text),
    ``found``, ``expected`` (in words), ``expects`` (the type asked for) and ``reason``."""

    def __init__(self, reason: str, *, text: str, column: int,
                 expected: list[str] | None = None, found: str = "",
                 expects: str | None = None) -> None:
        self.reason = reason
        self.text = text
        self.column = column
        self.expected = list(expected or [])
        self.found = found
        self.expects = expects
        hint = _HINTS[_START_FOR.get(expects, "answer")]
        if not text.strip() or len(text) > MAX_ANSWER_LENGTH:
            message = f"{reason[0].upper()}{reason[1:]}. {hint}"
        else:
            message = (f'I did not understand the answer "{shown(text)}" '
                       f"(at column {column}: {reason}). {hint}")
        super().__init__(message)

    def __reduce__(self) -> tuple[Any, ...]:
        return (_rebuild_answer_error,
                (self.reason, self.text, self.column, self.expected, self.found, self.expects))


def _rebuild_answer_error(reason: str, text: str, column: int, expected: list[str],
                          found: str, expects: str | None) -> AnswerSyntaxError:
    return AnswerSyntaxError(reason, text=text, column=column, expected=expected,
                             found=found, expects=expects)


# ---- parser -------------------------------------------------------------------------


@dataclass(frozen=True)
class _Partial:
    kind: str
    phrase: NounPhrase | None = None
    preposition: str | None = None
    value: str | None = None
    polarity: str | None = None
    negated: bool = False


@dataclass(frozen=True)
class _Polarity:
    value: str  # "yes" | "no"


def _words(name: Any) -> str:
    return " ".join(name.words)


class _ToAnswer(PhraseBuilder):
    """Builds the answer while the LALR parser reduces."""

    def loc_prep(self, c: list[Token]) -> Token:
        if len(c) == 1:
            return c[0]
        first, last = c[0], c[-1]  # "next to"
        return Token("NEXT_TO", "next to", first.start_pos, first.line, first.column,
                     last.end_line, last.end_column, last.end_pos)

    # yes / no
    def polar(self, c: list[Token]) -> _Polarity:
        return _Polarity("yes" if c[0].type in ("YES", "SURE") else "no")

    def think_so(self, c: list[Token]) -> _Polarity:
        return _Polarity("yes")

    def dont_think_so(self, c: list[Token]) -> _Polarity:
        return _Polarity("no")

    def polar_only(self, c: list[Any]) -> _Partial:
        if any(isinstance(t, Token) and t.type in ("NOT", "ISNT") for t in c):
            return _Partial("no", polarity="no")
        pol = next(x for x in c if isinstance(x, _Polarity)).value
        return _Partial(pol, polarity=pol)

    def with_content(self, c: list[Any]) -> _Partial:
        return _attach_polarity(c)

    # kinds
    def place(self, c: list[Any]) -> _Partial:
        prep = next(t for t in c if isinstance(t, Token) and t.type not in ("DET", "ONE"))
        return _Partial("place", c[-1], word(prep))

    def place_bare(self, c: list[Any]) -> _Partial:
        return _Partial("place", c[0], None)

    def thing(self, c: list[Any]) -> _Partial:
        return _Partial("thing", c[0])

    def thing_one(self, c: list[Any]) -> _Partial:
        return _Partial("thing", value=_words(c[1]))

    def property(self, c: list[Any]) -> _Partial:
        return _Partial("property", value=_words(c[0]))

    def property_one(self, c: list[Any]) -> _Partial:
        return _Partial("property", value=_words(c[1]))

    def ordinal(self, c: list[Any]) -> _Partial:
        tok = next(t for t in c if isinstance(t, Token) and t.type == "ORDINAL")
        said = word(tok)
        if said == "last":
            n = -1
        elif said in _ORDINALS:
            n = _ORDINALS[said]
        else:
            n = int(said.rstrip("stndrh"))
        return _Partial("ordinal", value=str(n))

    def negated(self, c: list[Any]) -> _Partial:
        """ "not the bedroom one": the content, said to be wrong (polarity "no")."""
        part = next(x for x in c if isinstance(x, _Partial))
        return _Partial(part.kind, part.phrase, part.preposition, part.value, "no", negated=True)

    def other(self, c: list[Any]) -> _Partial:
        return _Partial("other", polarity="no")

    def unknown(self, c: list[Any]) -> _Partial:
        return _Partial("unknown")

    def neither(self, c: list[Any]) -> _Partial:
        return _Partial("neither")

    def any_(self, c: list[Any]) -> _Partial:
        name = next((x for x in c if hasattr(x, "words")), None)
        if name is None:
            return _Partial("any")
        any_tok = c[0]
        phrase = NounPhrase(_words(name), word(any_tok), span=(any_tok.start_pos, name.span[1]))
        return _Partial("any", phrase)

    # start rules
    def answer(self, c: list[Any]) -> _Partial:
        return _attach_polarity(c)

    place_answer = thing_answer = property_answer = choice_answer = yes_no_answer = answer


def _attach_polarity(c: list[Any]) -> _Partial:
    part = next(x for x in c if isinstance(x, _Partial))
    pol = next((x.value for x in c if isinstance(x, _Polarity)), None)
    if pol is not None and part.polarity is None:
        part = _Partial(part.kind, part.phrase, part.preposition, part.value, pol, part.negated)
    return part


@functools.lru_cache(maxsize=1)
def _parser() -> Lark:
    """The LALR parser with one start rule per expected type, built once."""
    return lalr_parser("answer.lark", _ToAnswer(), start=sorted(set(_START_FOR.values())))


# ---- errors -------------------------------------------------------------------------

_LOC_PREPS = ("IN", "INSIDE", "INTO", "ON", "ONTO", "AT", "NEAR", "UNDER", "BESIDE", "BEHIND", "NEXT")
_END_TERMINALS = frozenset({"$END", "PUNCT", "PLEASE", "THANKS"})
_TERMINAL_TEXT = {
    "ORDINAL": "an ordinal such as 'first'",
    "DONT": "'don't'", "DOESNT": "'doesn't'", "ISNT": "'isn't'", "ITS": "'it's'",
    "THEYRE": "'they're'", "IM": "'i'm'", "ID": "'i'd'",
}


def _describe_answer_expected(accepts: set[str]) -> list[str]:
    out: list[str] = []
    preps = [t for t in _LOC_PREPS if t in accepts]
    if {"IN", "ON"} <= set(preps):
        out.append("'in', 'on' or a similar preposition")
    else:
        out.extend(f"'{t.lower()}'" for t in preps)
    if "WORD" in accepts:
        out.append("a name")
    rest = accepts - set(_LOC_PREPS) - _END_TERMINALS - {"WORD", "DET", "COMMA"}
    if "WORD" in accepts and "ONE" not in accepts:
        rest.discard("ORDINAL")  # there an ordinal only starts a name: "the first aid kit"
    for t in sorted(rest):
        out.append(_TERMINAL_TEXT.get(t, f"'{t.lower()}'"))
    if accepts & _END_TERMINALS:
        out.append(END)
    return out


def _answer_error(e: UnexpectedInput, text: str, start: str, expects: str | None
                  ) -> AnswerSyntaxError:
    f = analyse(_parser(), e, text, start, END)
    expected = _describe_answer_expected(f.accepts)
    found = END if f.found_type == "$END" else (f'"{f.found}"' if f.found == "'" else f"'{f.found}'")
    said = join(expected) if len(expected) <= 6 else "an answer"
    if f.found_type == "$CHAR":
        reason = f"unexpected character {found}"
    else:
        reason = f"expected {said}, found {found}"
    return AnswerSyntaxError(reason, text=text, column=f.column, expected=expected,
                             found=f.found, expects=expects)


def parse_answer(text: str, expects: str | None = None) -> Answer:
    """Parse the user's answer to a question that expects ``expects`` (see EXPECTS).

    The start rule for ``expects`` is tried first, then the general rule. Raises
    AnswerSyntaxError (a ValueError) for empty or whitespace-only text, text longer
    than MAX_ANSWER_LENGTH characters, and anything neither rule accepts; ValueError
    for an unknown ``expects``.
    """
    if not isinstance(text, str):
        raise TypeError(f"an answer must be a str, not {type(text).__name__}")
    if expects not in _START_FOR:
        raise ValueError(f"unknown expected answer type {expects!r}; one of {', '.join(EXPECTS)} or None")
    if len(text) > MAX_ANSWER_LENGTH:
        raise AnswerSyntaxError(
            f"the answer is {len(text)} characters long; at most {MAX_ANSWER_LENGTH} are accepted",
            text=text, column=MAX_ANSWER_LENGTH + 1, found=f"{len(text)} characters",
            expects=expects,
        )
    if not text.strip():
        what = "the answer is empty" if not text else "the answer is only whitespace"
        raise AnswerSyntaxError(what, text=text, column=1, found=END, expects=expects)
    norm = normalise(text)
    parser = _parser()
    part: _Partial | None = None
    start = _START_FOR[expects]
    if start != "answer":
        try:
            part = parser.parse(norm, start=start)
        except UnexpectedInput:
            part = None
    if part is None:
        try:
            part = parser.parse(norm, start="answer")
        except UnexpectedInput as e:
            raise _answer_error(e, norm, "answer", expects) from None
    return Answer(part.kind, part.phrase, part.preposition, part.value, norm, part.polarity, part.negated)
