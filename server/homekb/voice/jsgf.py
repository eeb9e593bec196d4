"""Recognition grammars in JSGF, generated from the Lark grammars and the KB's names.

The robot already knows which sentences it understands (``grammar/command.lark`` with its
action files and verbs, ``grammar/answer.lark``) and which words its house has (the KB's
lexicon). ``command_jsgf`` and ``answer_jsgf`` turn the two into one JSGF grammar each for
PocketSphinx, so that it listens only for sentences the parser will read:

* every rule of the Lark grammar becomes a JSGF rule, EBNF for EBNF (``[x]``, ``x*``,
  ``x+``, alternatives, aliases);
* every keyword terminal becomes the words its regular expression matches (enumerated:
  ``/(?:the|an|a)/i`` is ``the | an | a``, ``/it['’]?s/`` is ``its | it's``); punctuation
  and look-aheads are silent (``<NULL>``); a word the acoustic model's dictionary lacks is
  left out;
* the rule ``name`` (a run of ordinary words in the parser) becomes the KB's names of the
  kind the context needs: a place (room or furniture) after "to", "from", "in", "on", ...
  and in "go to" clauses, a thing elsewhere, a colour in "the red one". So the recognizer
  does not hear "go to the book".

What Lark calls a rule is read from its grammar builder (``lark.load_grammar``), so a new
verb, action file or answer rule is listened for as soon as the parser reads it.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from lark import Token
from lark.grammar import NonTerminal, Terminal
from lark.load_grammar import GrammarBuilder

try:  # Python 3.11+: the regular-expression parser, to enumerate a keyword's words
    import re._parser as sre_parse  # type: ignore[import-not-found]
    import re._constants as sre_constants  # type: ignore[import-not-found]
except ImportError:  # pragma: no cover - older Pythons
    import sre_constants  # type: ignore[no-redef]
    import sre_parse  # type: ignore[no-redef]

from homekb.lang.commands import command_grammar
from homekb.paths import GRAMMAR_DIR

__all__ = ["Vocabulary", "ROLES", "ANSWER_STARTS", "command_jsgf", "answer_jsgf", "terminal_words"]

ROLES = ("thing", "place", "room", "furniture", "property")
"""What a name may name in a recognition grammar: a thing (object or class), a place
(room or furniture), a room, a piece of furniture, or a property (a colour)."""

# Rules whose names are places (rooms or furniture): the clause slots of command.lark and
# grammar/actions/*.lark ("place" there is an action, whose object is a thing), and the
# place answers of answer.lark; and the rules whose names are properties ("the red one").
_COMMAND_PLACE_RULES = frozenset({"source", "source_plain", "goal", "look_in", "put_on", "located", "go"})
# Where a thing is put down ("place it on the coffee table") is a piece of furniture: the
# interpreter refuses a room there ("the living room is not a piece of furniture"), so the
# recognizer does not listen for one (a room heard there was always a misreading).
_FURNITURE_RULES = frozenset({"put_on"})
_ANSWER_PLACE_RULES = frozenset({"place", "place_bare", "located"})
_PROPERTY_RULES = frozenset({"thing_one", "property", "property_one"})
# Rules whose silent alternatives are not listened for: two clauses are joined by a word
# ("and", "then"), not by a comma, which speech does not have. Letting any two clauses
# follow each other unjoined makes "put the cup on the table" also "put the cup on that,
# take any, blue": far more sentences to mistake the one said for.
_SPOKEN_RULES = frozenset({"_sep"})

ANSWER_STARTS: dict[str, tuple[tuple[str, str], ...]] = {
    # expects: (start rule, role of its names), ...; "I don't know" is heard for every type
    "place": (("place_answer", "place"), ("unknown", "thing")),
    "room": (("place_answer", "room"), ("unknown", "thing")),
    "furniture": (("place_answer", "furniture"), ("unknown", "thing")),
    "thing": (("thing_answer", "thing"), ("any_", "thing"), ("unknown", "thing")),
    "class": (("thing_answer", "thing"), ("any_", "thing"), ("unknown", "thing")),
    "property": (("property_answer", "property"), ("unknown", "thing")),
    "choice": (("choice_answer", "place"), ("choice_answer", "thing"), ("unknown", "thing")),
    "yes_no": (("yes_no_answer", "thing"),),
}
"""For each answer type a question may expect (``homekb.lang.answers.EXPECTS``), the
start rules of ``grammar/answer.lark`` listened for, each with the kind of name it takes."""


@dataclass(frozen=True)
class Vocabulary:
    """The names a recognition grammar may contain, by role (each a name as said, lower case)."""

    things: tuple[str, ...]
    rooms: tuple[str, ...]
    furniture: tuple[str, ...]
    properties: tuple[str, ...] = ()

    def names(self, role: str) -> tuple[str, ...]:
        if role == "thing":
            return self.things
        if role == "room":
            return self.rooms
        if role == "furniture":
            return self.furniture
        if role == "place":
            return tuple(dict.fromkeys(self.rooms + self.furniture))
        if role == "property":
            return self.properties
        raise ValueError(f"unknown role {role!r}; one of {', '.join(ROLES)}")

    def words(self) -> set[str]:
        return {w for names in (self.things, self.rooms, self.furniture, self.properties)
                for n in names for w in n.split()}


# ---------------------------------------------------------------- keywords as words


class _Infinite(Exception):
    """A pattern that matches infinitely many strings (``\\d+``): not a keyword."""


def _strings(parsed: Iterable) -> set[str]:
    out = {""}
    for op, av in parsed:
        out = {a + b for a in out for b in _item(op, av)}
    return out


def _item(op, av) -> set[str]:
    c = sre_constants
    if op is c.LITERAL:
        return {chr(av)}
    if op is c.IN:
        chars = set()
        for kind, val in av:
            if kind is c.LITERAL:
                chars.add(chr(val))
            elif kind is c.CATEGORY and val is c.CATEGORY_SPACE:
                chars.add(" ")
            else:
                raise _Infinite()
        return chars
    if op is c.CATEGORY and av is c.CATEGORY_SPACE:
        return {" "}
    if op is c.BRANCH:
        out: set[str] = set()
        for branch in av[1]:
            try:
                out |= _strings(branch)
            except _Infinite:
                continue  # "\d+(?:st|nd)": not words one says
        return out
    if op is c.SUBPATTERN:
        return _strings(av[-1])
    if op in (c.MAX_REPEAT, c.MIN_REPEAT):
        lo, hi, sub = av
        inner = _strings(sub)
        if inner <= {" "}:
            return {" "}  # \s+ between two words
        if hi is c.MAXREPEAT or hi > 3:
            raise _Infinite()
        return {"".join(p) for n in range(lo, hi + 1) for p in itertools.product(sorted(inner), repeat=n)}
    if op in (c.ASSERT, c.ASSERT_NOT, c.AT):
        return {""}
    raise _Infinite()


def _pattern_words(token: Token) -> set[str]:
    text = str(token)
    if token.type == "STRING":
        found = {text[1:text.rindex('"')]}
    else:
        body, flags = text[1:text.rindex("/")], text[text.rindex("/") + 1:]
        try:
            found = _strings(sre_parse.parse(body, re.I if "i" in flags else 0))
        except _Infinite:
            # punctuation runs ("[.!?]+") are silent; a run of letters (WORD) says nothing
            # a keyword list could hold
            return set() if re.search(r"[A-Za-z]|\\[wW]", body) else {""}
    # one spelling a word: a keyword's typographic apostrophe (it’s) is the ASCII one
    # (it's); what is not a word (",", ";") is silent
    return {" ".join(_spoken(s).split()) for s in found}


def _spoken(s: str) -> str:
    s = s.lower().replace("’", "'")
    return " ".join(w for w in re.split(r"\s+", s) if re.fullmatch(r"[^\W_]+(?:['-][^\W_]+)*", w))


def terminal_words(definitions: dict, name: str, _seen: frozenset = frozenset()) -> set[str]:
    """The word sequences a terminal of a Lark grammar matches ("" for a silent one: a comma,
    a look-ahead); empty for one that matches infinitely many (WORD, digits)."""
    if name in _seen:
        return set()
    tree = definitions[name].tree
    return _tree_words(definitions, tree, _seen | {name})


def _tree_words(defs: dict, tree, seen: frozenset) -> set[str]:
    if isinstance(tree, Terminal):
        return terminal_words(defs, tree.name, seen)
    if isinstance(tree, Token):
        return _pattern_words(tree)
    if tree.data == "expansions":
        return set().union(*(_tree_words(defs, t, seen) for t in tree.children))
    if tree.data == "expansion":
        out = {""}
        for child in tree.children:
            part = _tree_words(defs, child, seen)
            out = {(a + " " + b).strip() for a in out for b in part}
        return out
    if tree.data in ("value", "literal"):
        return _tree_words(defs, tree.children[0], seen)
    if tree.data == "maybe":
        return _tree_words(defs, tree.children[0], seen) | {""}
    return set()


# ---------------------------------------------------------------- rules as JSGF


def _definitions(grammar_text: str) -> dict:
    builder = GrammarBuilder()
    builder.load_grammar(grammar_text, "<grammar>")
    return {str(k): d for k, d in builder._definitions.items()}


class _Writer:
    """Writes the JSGF rules reachable from some start rules, each rule once per role."""

    def __init__(self, definitions: dict, vocab: Vocabulary, known: Callable[[str], bool],
                 place_rules: frozenset[str]) -> None:
        self.defs = definitions
        self.place_rules = place_rules
        self._current = ""
        self.vocab = vocab
        self.known = known
        self.rules: dict[str, str] = {}

    def ref(self, rule: str, role: str) -> str:
        """``<rule_role>``, written when first used; ``<VOID>`` for a rule with nothing to say."""
        if rule == "name":
            return self._names(role)
        if rule in _FURNITURE_RULES:
            role = "furniture"
        elif rule in self.place_rules:
            role = role if role in ("room", "furniture") and rule in ("place", "place_bare") else "place"
        elif rule in _PROPERTY_RULES:
            role = "property"
        key = f"{_ident(rule)}_{role}"
        if key not in self.rules:
            self.rules[key] = "<VOID>"  # while it is being written: a recursive reference
            outer, self._current = self._current, rule
            self.rules[key] = self._expr(self.defs[rule].tree, role)
            self._current = outer
        body = self.rules[key]
        if not body:
            return ""
        return f"<{key}>"

    def _names(self, role: str) -> str:
        key = f"names_{role}"
        if key not in self.rules:
            names = sorted(n for n in self.vocab.names(role) if all(self.known(w) for w in n.split()))
            self.rules[key] = " | ".join(names) if names else "<VOID>"
        return f"<{key}>"

    def _terminal(self, name: str) -> str:
        key = f"t_{_ident(name)}"
        if key not in self.rules:
            said = terminal_words(self.defs, name)
            words = sorted(s for s in said if s and all(self.known(w) for w in s.split()))
            if words:
                self.rules[key] = " | ".join(words)
            elif "" in said:
                self.rules[key] = ""
            else:
                self.rules[key] = "<VOID>"
        return f"<{key}>" if self.rules[key] else ""

    def _expr(self, tree, role: str) -> str:
        """The JSGF of a Lark EBNF tree; "" for what is silent (a comma, an optional
        comma): PocketSphinx turns every <NULL> into a null transition, and closing over
        those is what its grammar compiler spends its time on."""
        if isinstance(tree, NonTerminal):
            return self.ref(tree.name, role)
        if isinstance(tree, Terminal):
            return self._terminal(tree.name)
        data = tree.data
        if data == "expansions":
            alts = list(dict.fromkeys(self._expr(t, role) for t in tree.children))
            if self._current in _SPOKEN_RULES:  # said aloud: not empty, not optional
                alts = list(dict.fromkeys(_strip_optional(a) for a in alts if a)) or [""]
            if "" in alts:  # one alternative says nothing: the whole is optional
                rest = [a for a in alts if a]
                return f"[{_group(rest)}]" if rest else ""
            return _group(alts)
        if data == "alias":
            return self._expr(tree.children[0], role)
        if data == "expansion":
            return " ".join(p for p in (self._expr(t, role) for t in tree.children) if p)
        if data == "value":
            return self._expr(tree.children[0], role)
        if data == "maybe":
            body = self._expr(tree.children[0], role)
            return f"[{_strip_optional(body)}]" if body else ""
        if data == "expr":
            inner, op = tree.children[0], str(tree.children[1])
            body = self._expr(inner, role)
            if not body:
                return ""
            if op == "?":
                return f"[{_strip_optional(body)}]"
            return f"({body}){op}"
        raise ValueError(f"a Lark construct the JSGF writer does not know: {data}")

    def text(self, name: str, publics: list[str]) -> str:
        lines = ["#JSGF V1.0;", f"grammar {name};", "public <utterance> = " + " | ".join(publics) + ";"]
        lines += [f"<{k}> = {v};" for k, v in self.rules.items() if v]
        return "\n".join(lines) + "\n"


def _group(alts: list[str]) -> str:
    return alts[0] if len(alts) == 1 else "(" + " | ".join(alts) + ")"


def _is_optional(body: str) -> bool:
    """Whether a JSGF expression is one optional group "[...]" (brackets balanced)."""
    if not (body.startswith("[") and body.endswith("]")):
        return False
    depth = 0
    for i, ch in enumerate(body):
        depth += ch == "["
        depth -= ch == "]"
        if depth == 0 and i < len(body) - 1:
            return False
    return True


def _strip_optional(body: str) -> str:
    """"x" for "[x]": an optional inside an optional is the same optional."""
    return body[1:-1] if _is_optional(body) else body


def _ident(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9]", "_", name.lstrip("?")).strip("_").lower() or "rule"


def command_jsgf(vocab: Vocabulary, known: Callable[[str], bool]) -> str:
    """The JSGF grammar of every command the parser reads, with the KB's names in its slots.
    ``known``: whether the acoustic model's dictionary has a word."""
    w = _Writer(_definitions(command_grammar()), vocab, known, _COMMAND_PLACE_RULES)
    return w.text("command", [w.ref("start", "thing")])


def answer_jsgf(expects: str, vocab: Vocabulary, known: Callable[[str], bool]) -> str:
    """The JSGF grammar of the answers to a question that expects ``expects`` (place, room,
    furniture, thing, class, property, choice, yes_no)."""
    if expects not in ANSWER_STARTS:
        raise ValueError(f"no answer grammar for {expects!r}; one of {', '.join(ANSWER_STARTS)}")
    defs = _definitions((GRAMMAR_DIR / "answer.lark").read_text(encoding="utf-8"))
    w = _Writer(defs, vocab, known, _ANSWER_PLACE_RULES)
    publics = [w.ref(rule, role) for rule, role in ANSWER_STARTS[expects]]
    # "I don't know" and its like end with the answer's tail: said alone, they still count
    return w.text(f"answer_{_ident(expects)}", list(dict.fromkeys(publics)))
