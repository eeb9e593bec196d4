"""Spoken commands (thesis Listing 2.1 and ordinary speech) as typed data.

``parse_command(text)`` reads a command such as ``Go to the living room, take the soda,
and place it on the coffee table`` with the LALR grammar in ``grammar/command.lark`` and
returns a ``ParsedCommand``: one ``Clause`` per action, each with its action class
(bring, deliver, find, go, get, place) and keyword slots (object, source, destination,
recipient) holding ``NounPhrase``s.

The grammar knows syntax, not the house: a noun phrase is an optional determiner and a
run of ordinary words ("bottle of water", "rubik's cube"), kept as said (lower-cased)
for the language module to ground against the KB lexicon. So a concept learned at run
time is understood at once, and a name the KB does not have is the grounding module's
error, not a syntax error.

The grammar is composed (``command_grammar``): ``grammar/command.lark`` (what every
command shares), one ``grammar/actions/<action>.lark`` per action class (the rule that
says how its clauses go), and the verbs' terminals and rules built from the table
``homekb.lang.verbs.VERBS``. A clause rule needs no code here unless a clause of it
means something its slots do not say (``take``, ``bring ... to the F``, ``go``): a
rule ``<action>`` without a method of its own gives ``Clause(action=<action>)``, its
verb, its object and its slots.

Rules that decide what a clause means (documented in ``grammar/README.md``):

* ``take``: with a destination and no source it is a *deliver*; otherwise a *get*
  ("take the soda" = find and grasp it; "take the cup from the sink to the table" is a
  get that keeps both source and destination).
* ``bring``/``give`` ``the X to the F`` is a *deliver*; ``to me`` is the recipient.
* ``find``/``locate``/``look for``: the first located phrase after the object's name
  (``in``/``on``/``at``/... or ``from``) is the clause's ``source``.
* ``place``/``put``: the first located phrase after the object's name is the
  ``destination``.
* Any other verb: a located phrase after a name stays inside it
  (``NounPhrase.location``): "bring me the book on the shelf in the bedroom" has the
  object ``book`` located ``on`` the ``shelf``, itself ``in`` the ``bedroom``; only
  ``from``/``to`` fill the clause's source and destination.

Pronouns ("it", "them", "that", "this", ...) are kept as pronoun noun phrases;
``resolve_pronouns`` replaces each by the object of the nearest earlier clause that has
one. A pronoun with nothing before it to refer to is a syntax error.

User text never becomes Prolog source: it only ever becomes these dataclasses.
"""

from __future__ import annotations

import dataclasses
import functools
import re
from dataclasses import dataclass
from typing import Any, Callable, Iterable

from lark import Lark, Token
from lark.exceptions import UnexpectedInput, UnexpectedToken

from homekb.lang.lalr import lalr_parser_of
from homekb.lang.phrases import (Located, NounPhrase, PhraseBuilder, analyse, join, normalise, shown,
                                 stack_tokens, tok_span, word)
from homekb.lang.verbs import BY_TERMINAL, VERB_WORDS, VERBS, grammar_rules
from homekb.paths import GRAMMAR_DIR

__all__ = [
    "MAX_COMMAND_LENGTH",
    "ACTIONS",
    "ACTIONS_DIR",
    "RESERVED_WORDS",
    "HELP",
    "CommandSyntaxError",
    "NounPhrase",
    "Located",
    "Clause",
    "ParsedCommand",
    "command_grammar",
    "parse_command",
    "resolve_pronouns",
]

MAX_COMMAND_LENGTH = 1_000
"""Longest command accepted, in characters: a command is spoken, not a document."""

ACTIONS_DIR = GRAMMAR_DIR / "actions"
"""One grammar file per action class: ``<action>.lark`` defines the rule ``<action>``."""

ACTIONS = tuple(sorted(p.stem for p in ACTIONS_DIR.glob("*.lark")))
"""The action classes of thesis Listing 2.1 (``take`` maps to deliver or get): one per
file of ``grammar/actions``; ``homekb.dialog.actions`` refines each."""

FUNCTION_WORDS = tuple(
    """
    me up for to from of in inside into on onto at near under beside behind
    the an a some any my your our this that these those it them and then please
    something anything with here over away
    """.split()
)
"""The keywords of ``grammar/command.lark`` that are not verbs (but for "robot" and
"can/could/would/will you", keywords only where a command starts, so "find the robot"
and "bring me a can of soda" work)."""

RESERVED_WORDS = VERB_WORDS | frozenset(FUNCTION_WORDS)
"""Words that are never part of a name (``of`` joins two words of one: "bottle of
water"): the verbs and the function words. The grammar's WORD terminal is built from
this set; a test checks that every keyword terminal of the grammar is in it."""

HELP = (
    "I can bring, deliver, find, go to, get, place and take things (also fetch, grab, carry, "
    'put away): for example "Bring me the book" or "Go to the kitchen".'
)

END = "the end of the command"


# ---- the typed result ----------------------------------------------------------------


@dataclass(frozen=True)
class Clause:
    """One action of a command: its action class and keyword slots (Listing 2.1).

    ``action`` is the action class: bring, deliver, find, go, get or place. ``verb`` is
    the verb as said, normalised ("bring", "give me", "get me", "look for", "pick up",
    "take", "enter", ...). ``object`` is None for go; ``destination`` is where to go,
    deliver or place; ``source`` where to look or take from. ``recipient`` is "me" when
    the speaker said so ("bring me", "give me", "get me", "to me"), else None.
    ``source_preposition`` / ``destination_preposition`` are the words that introduced
    them ("from", "in", "on", "to", "into", ...; None for "enter the kitchen").
    ``span`` are the clause's character offsets in ``ParsedCommand.text`` and ``text``
    the clause's own text.
    """

    action: str
    verb: str
    object: NounPhrase | None
    source: NounPhrase | None
    destination: NounPhrase | None
    recipient: str | None
    span: tuple[int, int]
    text: str
    source_preposition: str | None = None
    destination_preposition: str | None = None


@dataclass(frozen=True)
class ParsedCommand:
    """A parsed command: its text (Unicode NFC; every span indexes it) and its clauses."""

    text: str
    clauses: tuple[Clause, ...]


# ---- errors -------------------------------------------------------------------------


class CommandSyntaxError(ValueError):
    """A command that does not parse, with what a person needs to rephrase it.

    ``column`` is 1-based and counts characters from the start of the text; ``found``
    is the offending word or character (or "the end of the command"); ``expected``
    what the grammar accepts there, in words; ``reason`` the short explanation that
    ``str()`` wraps with the command and what the robot can do.
    """

    def __init__(self, reason: str, *, text: str, column: int,
                 expected: list[str] | None = None, found: str = "") -> None:
        self.reason = reason
        self.text = text
        self.column = column
        self.expected = list(expected or [])
        self.found = found
        super().__init__(_command_message(reason, text, column))

    def __reduce__(self) -> tuple[Any, ...]:
        return (_rebuild_command_error,
                (self.reason, self.text, self.column, self.expected, self.found))


def _rebuild_command_error(reason: str, text: str, column: int, expected: list[str],
                           found: str) -> CommandSyntaxError:
    return CommandSyntaxError(reason, text=text, column=column, expected=expected, found=found)


def _command_message(reason: str, text: str, column: int) -> str:
    if not text.strip() or len(text) > MAX_COMMAND_LENGTH:
        return f"{reason[0].upper()}{reason[1:]}. {HELP}"
    return f'I did not understand "{shown(text)}" (at column {column}: {reason}). {HELP}'


# ---- command grammar: describing what was expected ------------------------------------

_VERB_TERMINALS = frozenset(BY_TERMINAL)
_LOC_PREPS = ("IN", "INSIDE", "INTO", "ON", "ONTO", "AT", "NEAR", "UNDER", "BESIDE", "BEHIND")
_NAME_TERMINALS = frozenset({"WORD", "DET", "DEMO", "IT"})
_PLACE_INTRO = frozenset({"TO", "INTO", "INSIDE", "FROM", *_LOC_PREPS,
                          *(v.terminal for v in VERBS if v.names == "place")})
_END_TERMINALS = frozenset({"$END", "PUNCT", "PLEASE"})


def _name_role(tokens: list[Token]) -> str:
    """What a name here would name: read from the tokens before it."""
    for tok in reversed(tokens):
        if tok.type in ("DET", "DEMO"):
            continue
        if tok.type == "WORD":
            return "another word of the name"
        if tok.type == "OF":
            return "a word"
        if tok.type in _PLACE_INTRO:
            return "the name of a place"
        return "the name of a thing"
    return "the name of a thing"


def _describe_command_expected(accepts: set[str], tokens: list[Token]) -> list[str]:
    out: list[str] = []
    if accepts & _VERB_TERMINALS:
        out.append("a verb (such as 'bring', 'find' or 'go')")
    named = accepts & _NAME_TERMINALS
    preps = [t for t in _LOC_PREPS if t in accepts]
    if {"IN", "ON"} <= set(preps):
        out.append("'in', 'on' or a similar preposition")
    else:
        out.extend(f"'{t.lower()}'" for t in preps)
    for t, words in (("ME", "'me'"), ("UP", "'up'"), ("FOR", "'for'"), ("FROM", "'from'"),
                     ("TO", "'to'"), ("AND", "'and'"), ("THEN", "'then'")):
        if t in accepts:
            out.append(words)
    if named:
        out.append(_name_role(tokens))
    if accepts & _END_TERMINALS and not accepts & _VERB_TERMINALS:
        out.append(END)
    return out


def _current_verb(tokens: list[Token]) -> str | None:
    """The verb terminal of the clause being read when the parse failed, if any."""
    for tok in reversed(tokens):
        if tok.type in _VERB_TERMINALS:
            return tok.type
        if tok.type in ("AND", "THEN", "COMMA", "SEMI", "PUNCT"):
            return None
    return None


_VERB_EXPECTED = "a verb (such as 'bring', 'find' or 'go')"


def _verb_hint(said: str) -> str:
    """ "; did you mean 'bring'?" for a misspelt verb ("brnig"), else nothing: said back, never
    acted on."""
    import difflib

    words = sorted({v.words.split()[0] for v in VERBS})
    close = difflib.get_close_matches(said.lower(), words, n=1, cutoff=0.75)
    return f"; did you mean '{close[0]}'?" if close and len(said) >= 3 else ""


def _after_also(e: UnexpectedInput, text: str) -> CommandSyntaxError | None:
    """An "and" read as joining two things where the clause takes one ("go to the kitchen
    and dance"): it joins two clauses, so what follows it should be a verb."""
    if not (isinstance(e, UnexpectedToken) and e.token.type == "ALSO"):
        return None
    m = re.compile(r"\s*([^\W_]+(?:['’-][^\W_]+)*)").match(text, e.token.end_pos)
    if m is None:
        return None
    said, column = m.group(1), m.start(1) + 1
    if said.lower() in FUNCTION_WORDS:
        reason = f"expected {_VERB_EXPECTED}, found '{said}'"
    else:
        reason = f"I don't know the verb '{said}'" + _verb_hint(said)
    return CommandSyntaxError(reason, text=text, column=column, expected=[_VERB_EXPECTED], found=said)


def _command_error(e: UnexpectedInput, text: str) -> CommandSyntaxError:
    also = _after_also(e, text)
    if also is not None:
        return also
    f = analyse(_parser(), e, text, end=END)
    tokens = stack_tokens(f.stack)
    expected = _describe_command_expected(f.accepts, tokens)
    verb = _current_verb(tokens)
    if f.found_type == "WORD" and f.accepts & _VERB_TERMINALS and "WORD" not in f.accepts:
        reason = f"I don't know the verb '{f.found}'" + _verb_hint(f.found)
    elif f.found_type == "$CHAR":
        ch = f'"{f.found}"' if f.found == "'" else f"'{f.found}'"
        reason = f"unexpected character {ch}; expected {join(expected)}"
    else:
        found = END if f.found_type == "$END" else f"'{f.found}'"
        reason = f"expected {join(expected)}, found {found}"
    if verb is not None and not reason.startswith("I don't know"):
        reason += f'; say "{BY_TERMINAL[verb].usage}"'
    return CommandSyntaxError(reason, text=text, column=f.column, expected=expected, found=f.found)


# ---- the grammar ---------------------------------------------------------------------


def _word_terminal() -> str:
    """WORD: a word of a name, never a reserved word (verbs first, as in the table)."""
    verbs = [w for v in VERBS if v.reserved for w in (v.words.split()[0], v.gerund)]
    reserved = [*dict.fromkeys([*verbs, *FUNCTION_WORDS])]
    return ("WORD: /(?!(?:" + "|".join(reserved) + r")(?![^\W_]|['’-][^\W_]))"
            r"[^\W_]+(?:['’-][^\W_]+)*/i" + "\n")


def _also_terminal() -> str:
    """ALSO: the "and" (or ", and" / ",") between two things of one clause ("a book and a
    cup", "the keys, the wallet and the phone"), told from the "and" between two clauses
    by the word after it: a verb, "then", "please" or "can you" starts a clause."""
    verbs = sorted({w for v in VERBS for w in (v.words.split()[0], v.gerund)})
    clause_start = "|".join([*verbs, "and", "then", "please", "thanks", "thank", "cheers", "i", "it", "them", "robot",
                             r"(?:can|could|would|will|do)\s+you", r"(?:can|could|may)\s+i"])
    after = rf"(?=\s*(?!(?:{clause_start})(?![^\W_]|['’-][^\W_]))[^\W\d_])"
    return "ALSO.3: /(?:," + r"\s*and(?=\s)|and(?=\s)|,)" + after + "/i\n"


def command_grammar() -> str:
    """The command grammar as the parser reads it: ``grammar/command.lark``, each action
    file of ``grammar/actions`` in turn, the rule ``clause`` (one alternative per action),
    the verbs' rules and terminals (``homekb.lang.verbs``) and WORD.

    Raises ValueError for a verb whose frame no action file uses (it could never be said).
    """
    actions = {a: (ACTIONS_DIR / f"{a}.lark").read_text(encoding="utf-8") for a in ACTIONS}
    used = "\n".join(actions.values())
    for v in VERBS:
        if f"_{v.frame}_verb" not in used:
            raise ValueError(f"the verb {v.words!r} has the frame {v.frame!r}, but no file of "
                             f"{ACTIONS_DIR} uses _{v.frame}_verb")
    parts = [(GRAMMAR_DIR / "command.lark").read_text(encoding="utf-8")]
    parts += [f"// ---- grammar/actions/{a}.lark\n{text}" for a, text in actions.items()]
    parts.append("?clause: " + " | ".join(ACTIONS) + "\n")
    parts.append(grammar_rules())
    parts.append(_word_terminal())
    parts.append(_also_terminal())
    return "\n".join(parts)


# ---- parser -------------------------------------------------------------------------


@dataclass(frozen=True)
class _Slot:
    """A clause slot while the tree is built: ("source", "from", <np>), ..."""

    role: str  # "source" | "destination" | "recipient"
    preposition: str | None
    phrase: NounPhrase | None
    span: tuple[int, int]


def _span_of(items: Iterable[Any]) -> tuple[int, int]:
    starts, ends = [], []
    for it in items:
        if it is None:
            continue
        if isinstance(it, Token):
            s = tok_span(it)
        elif isinstance(it, (NounPhrase, _Slot)):
            s = it.span
        else:
            continue
        starts.append(s[0])
        ends.append(s[1])
    return (min(starts), max(ends))


class _ToCommand(PhraseBuilder):
    """Builds the dataclasses while the LALR parser reduces (no intermediate tree).

    A clause rule ``<action>`` (or an alias of one of its alternatives) with a method
    here is read by that method; any other is read by ``__default__``."""

    # slots
    def _slot(role: str) -> Callable[..., _Slot]:  # type: ignore[misc]
        def build(self: "_ToCommand", c: list[Any]) -> _Slot:
            tok, phrase = c
            return _Slot(role, word(tok), phrase, (tok.start_pos, phrase.span[1]))
        return build

    source = _slot("source")
    source_plain = _slot("source")
    look_in = _slot("source")
    goal = _slot("destination")
    put_on = _slot("destination")
    del _slot

    def to_me(self, c: list[Token]) -> _Slot:
        toks = [t for t in c if isinstance(t, Token)]
        return _Slot("recipient", "to", None, (toks[0].start_pos, toks[-1].end_pos))

    # several things said in one clause, a thing said by its use, "for me"
    def np_list(self, c: list[Any]) -> _Many:
        return _Many(tuple(x for x in c if isinstance(x, NounPhrase)))

    np_plain_list = np_list

    def np_also(self, c: list[Any]) -> NounPhrase:
        return self.np(c)

    def np_plain_also(self, c: list[Any]) -> NounPhrase:
        return c[0]

    def use(self, c: list[Any]) -> NounPhrase:
        toks = [t for t in c if isinstance(t, Token)]
        said = " ".join(["something", *(word(t) for t in toks[1:])])
        det = "any" if word(toks[0]) == "anything" else "some"
        return NounPhrase(said, det, span=(toks[0].start_pos, toks[-1].end_pos), use=word(toks[2]))

    def for_me(self, c: list[Token]) -> _ForMe:
        return _ForMe()

    def want(self, c: list[Any]) -> tuple[Clause, ...]:
        return _clauses("bring", "want", c, recipient="me")

    def put_away(self, c: list[Any]) -> tuple[Clause, ...]:
        """ "put away the milk": a place with no destination (where its kind is kept)."""
        return _clauses("place", _verb(c) + " away", c)

    def deliver(self, c: list[Any]) -> tuple[Clause, ...]:
        if any(isinstance(s, _Slot) and s.role == "recipient" for s in c):
            return _clauses("bring", _verb(c), c, recipient="me")  # "deliver it to me"
        return _clauses("deliver", _verb(c), c)

    # clauses that mean more than their slots say
    def bring_me(self, c: list[Any]) -> tuple[Clause, ...]:
        return _clauses("bring", _verb(c), c, recipient="me")

    def bring_plain(self, c: list[Any]) -> tuple[Clause, ...]:
        return _bring_or_deliver(_verb(c), c)

    def give_me(self, c: list[Any]) -> tuple[Clause, ...]:
        return _clauses("bring", _verb(c) + " me", c, recipient="me")

    def give_plain(self, c: list[Any]) -> tuple[Clause, ...]:
        return _bring_or_deliver(_verb(c), c)

    def hand_over(self, c: list[Any]) -> tuple[Clause, ...]:
        """ "hand over the book", "pass the salt over": handed to the speaker."""
        return _clauses("bring", _verb(c) + " over", c, recipient="me")

    def get_me(self, c: list[Any]) -> tuple[Clause, ...]:
        return _clauses("bring", _verb(c) + " me", c, recipient="me")

    def take(self, c: list[Any]) -> tuple[Clause, ...]:
        slots = {s.role for s in c if isinstance(s, _Slot)}
        if "recipient" in slots:  # "take it to me", "carry the book to me"
            return _clauses("bring", _verb(c), c, recipient="me")
        action = "deliver" if slots == {"destination"} else "get"
        return _clauses(action, _verb(c), c)

    def go(self, c: list[Any]) -> tuple[Clause, ...]:
        toks = [t for t in c if isinstance(t, Token)]
        phrase = c[-1]
        prep = word(toks[1]) if len(toks) > 1 else None
        dest = _Slot("destination", prep, phrase, phrase.span)
        return _clauses("go", _verb(c), [*toks, dest])

    # every other clause: its action is its rule's name
    def __default__(self, data: Any, children: list[Any], meta: Any) -> Any:
        if data in ACTIONS:
            return _clauses(str(data), _verb(children), children)
        return super().__default__(data, children, meta)

    # the command
    def start(self, c: list[Any]) -> tuple[Clause, ...]:
        clauses = [x for part in c if isinstance(part, tuple) for x in part if isinstance(x, Clause)]
        if any(isinstance(x, _ForMe) for x in c) and clauses and clauses[-1].action == "get" \
                and clauses[-1].destination is None:
            # "get the milk for me": the speaker wants it, a bring
            clauses[-1] = dataclasses.replace(clauses[-1], action="bring", recipient="me")
        return tuple(clauses)


def _verb(c: list[Any]) -> str:
    """The verb as said, normalised: "look for", "pick up" (also for "pick the X up")."""
    return BY_TERMINAL[c[0].type].words


def _bring_or_deliver(verb: str, c: list[Any]) -> tuple[Clause, ...]:
    """"bring/give the X [to me]" is a bring; "bring/give the X to the F" a deliver."""
    if any(isinstance(s, _Slot) and s.role == "destination" for s in c):
        return _clauses("deliver", verb, c)
    recipient = "me" if any(isinstance(s, _Slot) and s.role == "recipient" for s in c) else None
    return _clauses("bring", verb, c, recipient=recipient)


class _Many:
    """Several things of one clause while the tree is built: "a book and a cup"."""

    __slots__ = ("phrases",)

    def __init__(self, phrases: tuple[NounPhrase, ...]) -> None:
        self.phrases = phrases


class _ForMe:
    """ "... for me" at the end of a command."""


def _clauses(action: str, verb: str, c: list[Any], recipient: str | None = None) -> tuple[Clause, ...]:
    """One clause, or one per thing when several were said ("bring me a book and a cup":
    two brings, so two trips for a robot with one hand). The clauses share the text said."""
    many = next((x for x in c if isinstance(x, _Many)), None)
    if many is None:
        return (_clause(action, verb, c, recipient),)
    span = _span_of([*c, *many.phrases])
    out = []
    for phrase in many.phrases:
        parts = [phrase if x is many else x for x in c]
        out.append(dataclasses.replace(_clause(action, verb, parts, recipient), span=span))
    return tuple(out)


def _clause(action: str, verb: str, c: list[Any], recipient: str | None = None) -> Clause:
    obj = next((x for x in c if isinstance(x, NounPhrase)), None)
    slots = {s.role: s for s in c if isinstance(s, _Slot)}
    source = slots.get("source")
    dest = slots.get("destination")
    if "recipient" in slots:
        recipient = "me"
    return Clause(
        action=action,
        verb=verb,
        object=obj,
        source=source.phrase if source else None,
        destination=dest.phrase if dest else None,
        recipient=recipient,
        span=_span_of(c),
        text="",  # filled in by parse_command, which has the text
        source_preposition=source.preposition if source else None,
        destination_preposition=dest.preposition if dest else None,
    )


@functools.lru_cache(maxsize=1)
def _parser() -> Lark:
    """The LALR parser, built once (building costs tens of milliseconds; a parse, less than one)."""
    return lalr_parser_of(command_grammar(), _ToCommand())


def _pronouns(phrase: NounPhrase | None) -> Iterable[NounPhrase]:
    while phrase is not None:
        if phrase.pronoun:
            yield phrase
        phrase = phrase.location.phrase if phrase.location else None


def _clause_pronouns(clause: Clause) -> list[NounPhrase]:
    out: list[NounPhrase] = []
    for p in (clause.object, clause.source, clause.destination):
        out.extend(_pronouns(p))
    return sorted(out, key=lambda p: p.span)


def _check_pronouns(text: str, clauses: tuple[Clause, ...]) -> None:
    has_antecedent = False
    for clause in clauses:
        for p in _clause_pronouns(clause):
            if not has_antecedent:
                raise CommandSyntaxError(
                    f"'{p.text}' has nothing to refer to: say which thing, for example "
                    '"take the cup"',
                    text=text, column=p.span[0] + 1, expected=["the name of a thing"],
                    found=text[p.span[0]:p.span[1]],
                )
        if clause.object is not None:
            has_antecedent = True


def parse_command(text: str, open_pronouns: bool = False) -> ParsedCommand:
    """Parse a spoken command into clauses (one per action) with keyword slots.

    Raises CommandSyntaxError (a ValueError) for empty or whitespace-only text, text
    longer than MAX_COMMAND_LENGTH characters, a pronoun with nothing to refer to (unless
    ``open_pronouns``: in a conversation, "it" may be what an earlier sentence was about),
    and anything the grammar does not accept, saying where and what was not understood.
    """
    if not isinstance(text, str):
        raise TypeError(f"a command must be a str, not {type(text).__name__}")
    if len(text) > MAX_COMMAND_LENGTH:
        raise CommandSyntaxError(
            f"the command is {len(text)} characters long; at most {MAX_COMMAND_LENGTH} are accepted",
            text=text, column=MAX_COMMAND_LENGTH + 1, expected=[], found=f"{len(text)} characters",
        )
    if not text.strip():
        what = "the command is empty" if not text else "the command is only whitespace"
        raise CommandSyntaxError(what, text=text, column=1,
                                 expected=["a verb (such as 'bring', 'find' or 'go')"], found=END)
    norm = normalise(text)
    try:
        clauses = _parser().parse(norm)
    except UnexpectedInput as e:
        raise _command_error(e, norm) from None
    clauses = tuple(dataclasses.replace(c, text=norm[c.span[0]:c.span[1]]) for c in clauses)
    if not open_pronouns:
        _check_pronouns(norm, clauses)
    return ParsedCommand(norm, clauses)


def _resolve(phrase: NounPhrase | None, antecedent: NounPhrase | None,
             keep_open: bool = False) -> NounPhrase | None:
    if phrase is None:
        return None
    if phrase.pronoun:
        if antecedent is None:
            if keep_open:
                return phrase
            raise ValueError(f"'{phrase.text}' has nothing to refer to")
        return dataclasses.replace(antecedent, span=phrase.span)
    if phrase.location is not None:
        inner = _resolve(phrase.location.phrase, antecedent, keep_open)
        if inner is not phrase.location.phrase:
            return dataclasses.replace(phrase, location=Located(phrase.location.preposition, inner))
    return phrase


def resolve_pronouns(cmd: ParsedCommand, keep_open: bool = False) -> ParsedCommand:
    """The command with every pronoun replaced by its antecedent.

    The antecedent of a pronoun is the object of the nearest earlier clause that has
    one (after that clause's own pronouns are resolved): in "take the soda and place it
    on the coffee table", "it" becomes the soda. The replacement is a copy of the
    antecedent's NounPhrase (``pronoun=False``) whose ``span`` is the pronoun's, so it
    still points at what was said; clause texts and spans are unchanged. Raises
    ValueError for a pronoun with no antecedent (``parse_command`` never returns one),
    unless ``keep_open``: then it stays a pronoun, for the conversation to resolve.
    """
    antecedent: NounPhrase | None = None
    out = []
    for clause in cmd.clauses:
        resolved = dataclasses.replace(
            clause,
            object=_resolve(clause.object, antecedent, keep_open),
            source=_resolve(clause.source, antecedent, keep_open),
            destination=_resolve(clause.destination, antecedent, keep_open),
        )
        out.append(resolved)
        if resolved.object is not None:
            antecedent = resolved.object
    return ParsedCommand(cmd.text, tuple(out))
