"""The KnowRob-style query language as data: ``triple(X, rdf:type, home:'Mug'), has_type(X, C)``.

``parse(text)`` reads a conjunction of goals with the LALR grammar ``grammar/query.lark``
and returns a :class:`Query`; ``Query.to_json()`` is the goal data the reasoner's
``query`` method evaluates (prolog/kb_query.pl), and ``parse_statements(text)`` the
ground statements its ``tell`` method writes. The text never reaches Prolog as text:
only these values do, after every predicate was checked against :data:`PREDICATES` by
name and arity, so ``shell('rm -rf /')``, ``halt``, ``assert(foo)``, operators (``X = Y``,
``a :- b``, ``;``, ``\\+``) and nested terms are refused here as InvalidArgument with the
column, before anything is asked of the KB (the reasoner checks the same list again).

Terms: variables (``X``, ``Obj``, ``_``), names (a bare lower-case word ``mug``, a quoted
label ``"salad bowl"`` or ``'salad bowl'``), prefixed names (``home:Mug``,
``home:'Salad bowl'``, ``hw:mug``), ``<IRIs>``, and literals (``5``, ``2.5``, ``1e3``,
``"5"^^xsd:integer``, ``"red"@en``).
"""

from __future__ import annotations

import functools
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, Union

from lark import Lark, Token, Transformer
from lark.exceptions import UnexpectedInput, VisitError

from homekb.api.errors import InvalidArgument
from homekb.lang.lalr import lalr_parser
from homekb.lang.phrases import analyse, join, shown

__all__ = [
    "CORE", "MAX_QUERY_CHARS", "MAX_GOALS", "MAX_TERM_CHARS", "DEFAULT_ROWS", "MAX_ROWS", "PREDICATES", "TELL_PREDICATES",
    "QuerySyntaxError", "Var", "Name", "Prefixed", "Iri", "Lit", "Term", "Goal", "Query",
    "parse", "parse_statements",
]

MAX_QUERY_CHARS = 10_000
"""Longest query text accepted: a query is typed or generated, never a file."""

MAX_GOALS = 32
"""Most goals in one query: a conjunction a person or a program would write, not a dump."""

MAX_TERM_CHARS = 1_000
"""Longest single term (a label, an IRI, a literal's lexical form)."""

DEFAULT_ROWS = 1_000
"""Rows an answer holds unless the caller asks for fewer or more."""

MAX_ROWS = 100_000
"""Most rows one answer may hold: the reply of one call, not a dump of the store."""

#: The query language's predicates, by name, with their arity: nothing else can be asked.
#: The first group is the KnowRob-style core; the rest are the read-only knowledge methods
#: that take names or flags (Tables 2.1 and 2.2, home knowledge, names), with their arguments
#: in declaration order (``direct`` and ``kind`` included) and the answer as the last argument.
#: prolog/kb_query.pl holds the same table (kb_query_predicate/3, kb_query_method/3), and
#: tests/api/test_query.py checks the two agree.
PREDICATES: Mapping[str, int] = MappingProxyType({
    "triple": 3,
    "instance_of": 2,
    "has_type": 2,
    "subclass_of": 2,
    "is_at": 2,
    "default_location": 2,
    "usual_at": 2,
    "label": 2,
    # Table 2.1
    "get_all_classes_of_individual": 2,
    "get_data_prop_values_of_indiv": 3,
    "get_first_type_of_individual": 3,
    "get_individuals_of_class": 3,
    "get_object_property_of_individual": 3,
    "get_prop_values_of_indiv": 3,
    "individual_belongs_to_class": 3,
    # Table 2.2
    "check_exists_class": 2,
    "check_individual_exists": 2,
    "contains_a_data_property": 2,
    "contains_a_data_type": 2,
    "contains_an_individual": 2,
    "contains_an_object_property": 2,
    "entity_exists": 2,
    "get_classes_name": 1,
    "get_first_instance_of_class": 2,
    "get_immediate_super_class_of": 2,
    "get_individuals_name": 1,
    "get_name_of_class_as_ontology": 2,
    "get_one_class": 2,
    "get_one_data_property": 2,
    "get_one_data_type": 2,
    "get_one_individual": 2,
    "get_one_object_property": 2,
    "get_owl_datatype": 2,
    "get_range_of_data_property": 2,
    "get_super_classes_of_class": 3,
    # home knowledge and names
    "room_of": 2,
    "resolve": 3,
    "candidates": 3,
})

#: the KnowRob-style predicates, as a refusal names them
CORE = ("triple/3", "instance_of/2", "has_type/2", "subclass_of/2", "is_at/2", "default_location/2", "usual_at/2",
        "label/2")

#: what ``tell`` writes: a stated triple, a type, where an object is (all arguments ground)
TELL_PREDICATES: Mapping[str, int] = MappingProxyType({"triple": 3, "has_type": 2, "is_at": 2})


class QuerySyntaxError(InvalidArgument):
    """A query that is refused before the KB sees it: says where (1-based column), what
    was found there and, for a syntax error, what the grammar accepts there instead."""

    def __init__(self, reason: str, *, text: str, column: int, found: str = "",
                 expected: list[str] | None = None) -> None:
        self.reason = reason
        self.text = text
        self.column = column
        self.found = found
        self.expected = sorted(expected or [])
        super().__init__(f"query refused at column {column}: {reason}")


# ---- terms -----------------------------------------------------------------------------


@dataclass(frozen=True)
class Var:
    """A variable; names starting with ``_`` are not reported in the answer."""

    name: str

    def to_json(self) -> dict[str, Any]:
        return {"var": self.name}

    def __str__(self) -> str:
        return self.name


@dataclass(frozen=True)
class Name:
    """A label or local name, resolved by the KB (individual or class by the argument's place)."""

    text: str

    def to_json(self) -> dict[str, Any]:
        return {"name": self.text}

    def __str__(self) -> str:
        return '"' + self.text.replace("\\", "\\\\").replace('"', '\\"') + '"'


@dataclass(frozen=True)
class Prefixed:
    """A prefixed name, ``home:Mug``; the KB expands the prefix."""

    prefix: str
    local: str

    def to_json(self) -> dict[str, Any]:
        return {"prefix": self.prefix, "local": self.local}

    def __str__(self) -> str:
        if re.fullmatch(r"[A-Za-z0-9_][A-Za-z0-9_-]*", self.local):
            return f"{self.prefix}:{self.local}"
        return f"{self.prefix}:'" + self.local.replace("'", "''") + "'"


@dataclass(frozen=True)
class Iri:
    """A full IRI (written in angle brackets, kept without them)."""

    iri: str

    def to_json(self) -> dict[str, Any]:
        return {"iri": self.iri}

    def __str__(self) -> str:
        return f"<{self.iri}>"


@dataclass(frozen=True)
class Lit:
    """A literal: lexical form, datatype as written (prefixed or IRI) or None, language tag."""

    value: str
    datatype: str | None = None
    lang: str | None = None

    def to_json(self) -> dict[str, Any]:
        return {"literal": {"value": self.value, "datatype": self.datatype, "lang": self.lang}}

    def __str__(self) -> str:
        body = '"' + self.value.replace("\\", "\\\\").replace('"', '\\"') + '"'
        if self.lang is not None:
            return f"{body}@{self.lang}"
        return f"{body}^^{self.datatype}" if self.datatype else body


Term = Union[Var, Name, Prefixed, Iri, Lit]


@dataclass(frozen=True)
class Goal:
    """One goal: a whitelisted predicate and its arguments; ``column`` is where it was written."""

    pred: str
    args: tuple[Term, ...]
    column: int = field(default=0, compare=False)

    def to_json(self) -> dict[str, Any]:
        return {"pred": self.pred, "args": [a.to_json() for a in self.args]}

    def __str__(self) -> str:
        return f"{self.pred}({', '.join(str(a) for a in self.args)})"


@dataclass(frozen=True)
class Query:
    """A conjunction of goals, as parsed."""

    goals: tuple[Goal, ...]

    @property
    def variables(self) -> tuple[str, ...]:
        """The variables an answer reports: first appearance order, ``_``-prefixed left out."""
        seen: dict[str, None] = {}
        for g in self.goals:
            for a in g.args:
                if isinstance(a, Var) and not a.name.startswith("_"):
                    seen.setdefault(a.name, None)
        return tuple(seen)

    def to_json(self) -> list[dict[str, Any]]:
        """The goal data of the reasoner's ``query`` and ``tell`` methods."""
        return [g.to_json() for g in self.goals]

    def __str__(self) -> str:
        return ", ".join(str(g) for g in self.goals)


# ---- parser ----------------------------------------------------------------------------

_ESCAPES = {'"': '"', "\\": "\\", "'": "'", "n": "\n", "t": "\t", "r": "\r"}


def _unquote_double(tok: str) -> str:
    return re.sub(r'\\(["\\\'ntr])', lambda m: _ESCAPES[m.group(1)], tok[1:-1])


def _unquote_single(tok: str) -> str:
    return tok[1:-1].replace("''", "'")


class _TooLong(Exception):
    """A term longer than MAX_TERM_CHARS, raised while reducing (turned into QuerySyntaxError)."""

    def __init__(self, token: Token) -> None:
        super().__init__(str(token)[:40])
        self.token = token


class _ToGoals(Transformer):
    """Builds the goals while the LALR parser reduces (no intermediate tree)."""

    @staticmethod
    def _checked(tok: Token) -> str:
        if len(tok) > MAX_TERM_CHARS:
            raise _TooLong(tok)
        return str(tok)

    def var(self, c: list[Token]) -> Var:
        return Var(self._checked(c[0]))

    def atom_name(self, c: list[Token]) -> Name:
        return Name(self._checked(c[0]))

    def quoted_name(self, c: list[Token]) -> Name:
        return Name(_unquote_single(self._checked(c[0])))

    def string_name(self, c: list[Token]) -> Name:
        return Name(_unquote_double(self._checked(c[0])))

    def prefixed(self, c: list[Token]) -> Prefixed:
        prefix, _, local = self._checked(c[0]).partition(":")
        return Prefixed(prefix, local)

    def prefixed_quoted(self, c: list[Token]) -> Prefixed:
        prefix, _, local = self._checked(c[0]).partition(":")
        return Prefixed(prefix, _unquote_single(local))

    def iri(self, c: list[Token]) -> Iri:
        return Iri(self._checked(c[0])[1:-1])

    def lit_int(self, c: list[Token]) -> Lit:
        return Lit(self._checked(c[0]).lstrip("+"), "xsd:integer")

    def lit_decimal(self, c: list[Token]) -> Lit:
        return Lit(self._checked(c[0]).lstrip("+"), "xsd:decimal")

    def lit_double(self, c: list[Token]) -> Lit:
        return Lit(self._checked(c[0]).lstrip("+"), "xsd:double")

    def lit_typed(self, c: list[Any]) -> Lit:
        dt = c[1]
        return Lit(_unquote_double(self._checked(c[0])), str(dt) if isinstance(dt, Prefixed) else dt.iri)

    def lit_lang(self, c: list[Token]) -> Lit:
        return Lit(_unquote_double(self._checked(c[0])), None, str(c[1])[1:])

    def goal(self, c: list[Any]) -> Goal:
        head, *args = c
        self._checked(head)
        args = [a for a in args if a is not None]
        return Goal(str(head), tuple(args), head.column)

    def start(self, c: list[Any]) -> Query:
        return Query(tuple(g for g in c if isinstance(g, Goal)))


@functools.lru_cache(maxsize=1)
def _parser() -> Lark:
    """The LALR parser, built once."""
    return lalr_parser("query.lark", _ToGoals())


_TERMINALS = {
    "_LPAR": "'('", "_RPAR": "')'", "_COMMA": "','", "_DOT": "'.'", "_DTSEP": "'^^'",
    "VAR": "a variable", "ATOM": "a name", "QUOTED": "a quoted name", "STRING": "a quoted name",
    "PNAME": "a prefixed name", "PNAME_QUOTED": "a prefixed name", "IRI": "an <IRI>",
    "INT": "a number", "DECIMAL": "a number", "DOUBLE": "a number", "LANGTAG": "a language tag",
    "$END": "the end of the query",
}

#: what an operator or a piece of Prolog syntax is, for the one-line refusal
_REFUSED = (
    (":-", "':-' (a rule or a directive) is no part of the query language"),
    ("\\+", "'\\+' (negation) is no part of the query language"),
    ("->", "'->' (if-then) is no part of the query language"),
    (";", "';' (or) is no part of the query language: goals are joined by ',' (and) only"),
    ("|", "'|' is no part of the query language: goals are joined by ',' (and) only"),
    ("[", "lists are no part of the query language: give each goal on its own, joined by ','"),
    ("{", "'{' is no part of the query language"),
)
_OPERATOR_CHARS = set("=<>+-*/\\^~@#&$?!:`")


def _refusal(text: str, pos: int) -> str | None:
    """The words for a piece of Prolog syntax at ``pos`` that the language leaves out."""
    rest = text[pos:]
    for start, words in _REFUSED:
        if rest.startswith(start):
            return words
    if rest[:1] in _OPERATOR_CHARS:
        op = re.match(r"[=<>+\-*/\\^~@#&$?!:`]+", rest)
        return f"operators such as '{op.group(0) if op else rest[0]}' are no part of the query language"
    return None


def _syntax_error(e: UnexpectedInput, text: str) -> QuerySyntaxError:
    f = analyse(_parser(), e, text, end="the end of the query")
    expected = (["a predicate name"] if f.accepts == {"ATOM"}
                else sorted({_TERMINALS.get(t, t) for t in f.accepts}))
    if f.found_type == "_LPAR" and "_LPAR" not in f.accepts:
        reason = ("nested terms are no part of the query language: an argument is a name, a variable "
                  "or a literal")
        return QuerySyntaxError(reason, text=text, column=f.column, found="(", expected=expected)
    if f.found_type == "VAR" and f.accepts == {"ATOM"}:
        reason = (f"expected a predicate name such as has_type, found the variable '{shown(f.found, 40)}' "
                  "(a goal is a predicate and its arguments; operators such as '=' are no part of the "
                  "query language)")
        return QuerySyntaxError(reason, text=text, column=f.column, found=f.found, expected=["a predicate name"])
    if f.found_type == "$CHAR" and text[f.pos:f.pos + 1] in ("'", '"'):
        quote = text[f.pos]
        reason = (f"unterminated quoted name: no closing {quote} on this line"
                  + (" (write '' for a quote inside a name)" if quote == "'" else ""))
        return QuerySyntaxError(reason, text=text, column=f.column, found=quote, expected=expected)
    if f.found_type == "$CHAR" or f.found in (":", "=", "-", "+", "\\"):
        words = _refusal(text, f.pos)
        if words is not None:
            return QuerySyntaxError(words, text=text, column=f.column, found=text[f.pos:f.pos + 2].strip(),
                                    expected=expected)
    found = f.found if f.found_type == "$END" else f"'{shown(f.found, 40)}'"
    return QuerySyntaxError(f"expected {join(expected)}, found {found}", text=text, column=f.column,
                            found=f.found, expected=expected)


def _checked_goal(g: Goal, i: int, text: str, table: Mapping[str, int], what: str) -> None:
    arity = table.get(g.pred)
    if arity is None:
        known = sorted(table) if len(table) <= 8 else [*CORE, "or a knowledge method such as room_of"]
        raise QuerySyntaxError(
            f"goal {i}: '{shown(g.pred, 40)}' is no predicate of {what} (use {', '.join(known)})",
            text=text, column=g.column, found=g.pred)
    if len(g.args) != arity:
        raise QuerySyntaxError(
            f"goal {i}, {g.pred}/{len(g.args)}: {g.pred} takes {arity} argument{'s' if arity != 1 else ''}, "
            f"not {len(g.args)}", text=text, column=g.column, found=g.pred)


def _parse(text: str, table: Mapping[str, int], what: str) -> Query:
    if not isinstance(text, str):
        raise TypeError(f"a query must be a str, not {type(text).__name__}")
    if len(text) > MAX_QUERY_CHARS:
        raise QuerySyntaxError(f"the query is {len(text)} characters long; at most {MAX_QUERY_CHARS} "
                               "are accepted", text=text[:80], column=MAX_QUERY_CHARS + 1)
    if not text.strip():
        raise QuerySyntaxError("the query is empty; write goals such as instance_of(X, \"drink\")",
                               text=text, column=1, found="the end of the query")
    try:
        query: Query = _parser().parse(text)
    except VisitError as e:
        if isinstance(e.orig_exc, _TooLong):
            tok = e.orig_exc.token
            raise QuerySyntaxError(f"a term of {len(tok)} characters; at most {MAX_TERM_CHARS} are accepted",
                                   text=text[:80], column=tok.column or 1, found=str(tok)[:40]) from None
        raise
    except _TooLong as e:
        tok = e.token
        raise QuerySyntaxError(f"a term of {len(tok)} characters; at most {MAX_TERM_CHARS} are accepted",
                               text=text[:80], column=tok.column or 1, found=str(tok)[:40]) from None
    except UnexpectedInput as e:
        raise _syntax_error(e, text) from None
    if len(query.goals) > MAX_GOALS:
        raise QuerySyntaxError(f"{len(query.goals)} goals; at most {MAX_GOALS} are accepted in one query",
                               text=text[:80], column=query.goals[MAX_GOALS].column)
    for i, g in enumerate(query.goals, 1):
        _checked_goal(g, i, text, table, what)
    return query


def parse(text: str) -> Query:
    """Parse a query: goals of :data:`PREDICATES` joined by ',', an optional final '.'.

    Raises QuerySyntaxError (an InvalidArgument) with the column for a syntax error, an
    unknown predicate or a wrong arity, a text, term or conjunction over its limit.
    """
    return _parse(text, PREDICATES, "the query language")


def parse_statements(text: str) -> Query:
    """Parse what ``tell`` writes: ground goals of :data:`TELL_PREDICATES` (no variables)."""
    query = _parse(text, TELL_PREDICATES, "tell")
    for i, g in enumerate(query.goals, 1):
        for a in g.args:
            if isinstance(a, Var):
                raise QuerySyntaxError(f"goal {i}, {g.pred}/{len(g.args)}: '{a.name}' is a variable; tell "
                                       "writes only ground statements (names and literals)",
                                       text=text, column=g.column, found=a.name)
    return query
