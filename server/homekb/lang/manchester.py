"""Manchester OWL syntax class expressions (the thesis's "DL queries") as typed data.

``parse(text)`` reads a class expression such as
``Drink and hasDefaultLocation some (Cupboard or Refrigerator)`` with the LALR grammar
in ``grammar/manchester.lark`` and returns frozen dataclasses. Names are kept as the
user wrote them (a plain name, a prefixed name or a full IRI); resolving them against
the ontology is the knowledge facade's job, not this module's.

Every expression has ``to_json()``, the plain tree the Prolog side reads (the shape is
a contract, documented in ``grammar/README.md``), and ``__str__``, canonical Manchester
text that parses back to an equal value (used to echo a query to the user).

User text never becomes Prolog source: it only ever becomes these dataclasses, so a
hostile name such as ``'x''), halt, (''`` is just ``NameRef("x'), halt, ('")``.
"""

from __future__ import annotations

import functools
import math
import re
from dataclasses import dataclass
from decimal import Decimal
from typing import Any, ClassVar, Literal as _Lit, Union

from lark import Lark, Token, Transformer
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken

from homekb.api import errors
from homekb.api.errors import DLSyntaxError  # defined with the other errors, so rpc and the client need no lang
from homekb.lang.lalr import lalr_parser
from homekb.lang.phrases import join

__all__ = [
    "MAX_QUERY_LENGTH",
    "MAX_DEPTH",
    "DLSyntaxError",
    "NameRef",
    "PrefixedRef",
    "IriRef",
    "Ref",
    "Prop",
    "Literal",
    "ClassRef",
    "And",
    "Or",
    "Not",
    "Some",
    "Only",
    "Value",
    "Cardinality",
    "OneOf",
    "ClassExpression",
    "parse",
]

MAX_QUERY_LENGTH = 10_000
"""Longest query accepted, in characters: a DL query is typed or generated, not a file."""

MAX_DEPTH = 100
"""Deepest nesting accepted; keeps every tree walk (and the Prolog reader) far from any
recursion limit while leaving room for any query a person or program would write."""


KEYWORDS = frozenset(
    {"and", "or", "not", "some", "only", "value", "min", "max", "exactly", "inverse", "true", "false"}
)
_NAME_RE = re.compile(r"[^\W\d]\w*(?:-\w+)*")
_PNAME_PREFIX_RE = re.compile(r"(?:[^\W\d]\w*(?:-\w+)*)?")
_PNAME_LOCAL_RE = re.compile(r"\w+(?:-\w+)*")
_IRI_RE = re.compile(r'[^<>"{}|^`\\\x00-\x20]+')

XSD_BOOLEAN = "xsd:boolean"
XSD_INTEGER = "xsd:integer"
XSD_DECIMAL = "xsd:decimal"
XSD_DOUBLE = "xsd:double"
XSD_STRING = "xsd:string"
RDF_LANGSTRING = "rdf:langString"


# ---- names ------------------------------------------------------------------------


@dataclass(frozen=True)
class NameRef:
    """A plain or quoted name as written (quotes removed, '' unescaped).

    Kept unresolved: it may be a local name or a label, which only the KB can tell.
    """

    text: str

    def to_json(self) -> dict[str, Any]:
        return {"name": self.text}

    def __str__(self) -> str:
        if _NAME_RE.fullmatch(self.text) and self.text.lower() not in KEYWORDS:
            return self.text
        return "'" + self.text.replace("'", "''") + "'"


@dataclass(frozen=True)
class PrefixedRef:
    """A prefixed name such as ``home:Mug``; the prefix is expanded by the KB's prefix table."""

    prefix: str
    local: str

    def to_json(self) -> dict[str, Any]:
        return {"prefix": self.prefix, "local": self.local}

    def __str__(self) -> str:
        return f"{self.prefix}:{self.local}"


@dataclass(frozen=True)
class IriRef:
    """A full IRI (written in angle brackets, stored without them): needs no resolving."""

    iri: str

    def to_json(self) -> dict[str, Any]:
        return {"iri": self.iri}

    def __str__(self) -> str:
        return f"<{self.iri}>"


Ref = Union[NameRef, PrefixedRef, IriRef]


def _datatype_text(ref: Ref) -> str:
    """A datatype reference as the one string the contract carries (no angle brackets)."""
    if isinstance(ref, PrefixedRef):
        return f"{ref.prefix}:{ref.local}"
    if isinstance(ref, IriRef):
        return ref.iri
    return ref.text


def _render_datatype(datatype: str) -> str:
    """Write a datatype string back so that it parses to the same string."""
    prefix, colon, local = datatype.partition(":")
    if colon and _PNAME_PREFIX_RE.fullmatch(prefix) and _PNAME_LOCAL_RE.fullmatch(local):
        return datatype
    if _NAME_RE.fullmatch(datatype) and datatype.lower() not in KEYWORDS:
        return datatype
    if _IRI_RE.fullmatch(datatype):
        return f"<{datatype}>"
    return str(NameRef(datatype))


@dataclass(frozen=True)
class Prop:
    """A property, possibly ``inverse P``; object or data property is the resolver's call."""

    ref: Ref
    inverse: bool = False

    def to_json(self) -> dict[str, Any]:
        return {"ref": self.ref.to_json(), "inverse": self.inverse}

    def __str__(self) -> str:
        return f"inverse {self.ref}" if self.inverse else str(self.ref)


# ---- literals ---------------------------------------------------------------------

_ESCAPES = {'"': '"', "\\": "\\", "'": "'", "n": "\n", "t": "\t", "r": "\r", "b": "\b", "f": "\f"}
_ESCAPE_RE = re.compile(r'\\(["\\\'ntrbf]|u[0-9A-Fa-f]{4}|U[0-9A-Fa-f]{8})')


def _unescape_string(body: str) -> str:
    def repl(m: re.Match[str]) -> str:
        e = m.group(1)
        if e[0] in "uU":
            code = int(e[1:], 16)
            if code > 0x10FFFF or 0xD800 <= code <= 0xDFFF:
                raise errors.InvalidArgument(f"\\{e} in a string is not a Unicode character")
            return chr(code)
        return _ESCAPES[e]

    return _ESCAPE_RE.sub(repl, body)


def _escape_string(s: str) -> str:
    out = s.replace("\\", "\\\\").replace('"', '\\"')
    out = out.replace("\n", "\\n").replace("\r", "\\r").replace("\t", "\\t")
    out = out.replace("\b", "\\b").replace("\f", "\\f")
    return f'"{out}"'


def _decimal_lexical(x: float) -> str:
    """xsd:decimal lexical form of a float: plain digits, always with a point."""
    if not math.isfinite(x):
        return repr(x)
    text = format(Decimal(repr(x)), "f")
    return text if "." in text else text + ".0"


@dataclass(frozen=True)
class Literal:
    """A data value after ``value``: bool, int, float (xsd:decimal) or lexical str.

    ``datatype`` is a prefixed name or full IRI as written; when not given it is filled
    from the Python type (xsd:boolean, xsd:integer, xsd:decimal, xsd:string, or
    rdf:langString with a language tag), so ``Literal(42)`` equals what ``42`` parses to.
    """

    value: str | int | float | bool
    datatype: str | None = None
    lang: str | None = None

    def __post_init__(self) -> None:
        if self.datatype is None:
            if self.lang is not None:
                dt = RDF_LANGSTRING
            elif isinstance(self.value, bool):
                dt = XSD_BOOLEAN
            elif isinstance(self.value, int):
                dt = XSD_INTEGER
            elif isinstance(self.value, float):
                dt = XSD_DECIMAL
            else:
                dt = XSD_STRING
            object.__setattr__(self, "datatype", dt)

    @property
    def lexical(self) -> str:
        """The value's lexical form, as the JSON contract carries it."""
        v = self.value
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, int):
            return str(v)
        if isinstance(v, float):
            return _decimal_lexical(v)
        return v

    def to_json(self) -> dict[str, Any]:
        return {"value": self.lexical, "datatype": self.datatype, "lang": self.lang}

    def __str__(self) -> str:
        v, dt = self.value, self.datatype
        if self.lang is not None:
            return f"{_escape_string(self.lexical)}@{self.lang}"
        if isinstance(v, bool) and dt == XSD_BOOLEAN:
            return self.lexical
        if isinstance(v, int) and not isinstance(v, bool) and dt == XSD_INTEGER:
            return self.lexical
        if isinstance(v, float) and dt == XSD_DECIMAL and math.isfinite(v):
            return self.lexical
        if isinstance(v, str) and dt == XSD_STRING:
            return _escape_string(v)
        return f"{_escape_string(self.lexical)}^^{_render_datatype(dt or XSD_STRING)}"


# ---- class expressions --------------------------------------------------------------


def _wrap(e: "ClassExpression") -> str:
    """Render an operand that must be a primary: parenthesise and / or."""
    return f"({e})" if isinstance(e, (And, Or)) else str(e)


@dataclass(frozen=True)
class ClassRef:
    """A named class (or a datatype, as a restriction filler: the resolver decides)."""

    ref: Ref

    def to_json(self) -> dict[str, Any]:
        return {"op": "class", "ref": self.ref.to_json()}

    def __str__(self) -> str:
        return str(self.ref)


class _NAry:
    """Shared behaviour of And / Or: operands flattened, at least two."""

    op: ClassVar[str]
    args: tuple["ClassExpression", ...]

    def __post_init__(self) -> None:
        flat: list[ClassExpression] = []
        for a in self.args:
            if type(a) is type(self):
                flat.extend(a.args)  # type: ignore[attr-defined]
            else:
                flat.append(a)
        if len(flat) < 2:
            raise ValueError(f"{self.op!r} needs at least two operands, got {len(flat)}")
        object.__setattr__(self, "args", tuple(flat))

    def to_json(self) -> dict[str, Any]:
        return {"op": self.op, "args": [a.to_json() for a in self.args]}


@dataclass(frozen=True)
class And(_NAry):
    """Intersection; nested intersections are flattened so equal queries compare equal."""

    op: ClassVar[str] = "and"
    args: tuple["ClassExpression", ...]

    def __str__(self) -> str:
        return " and ".join(f"({a})" if isinstance(a, Or) else str(a) for a in self.args)


@dataclass(frozen=True)
class Or(_NAry):
    """Union; nested unions are flattened."""

    op: ClassVar[str] = "or"
    args: tuple["ClassExpression", ...]

    def __str__(self) -> str:
        return " or ".join(str(a) for a in self.args)


@dataclass(frozen=True)
class Not:
    """Complement."""

    arg: "ClassExpression"

    def to_json(self) -> dict[str, Any]:
        return {"op": "not", "arg": self.arg.to_json()}

    def __str__(self) -> str:
        return f"not {_wrap(self.arg)}"


@dataclass(frozen=True)
class Some:
    """Existential restriction (owl:someValuesFrom): ``Mug hasDefaultLocation some Cabinet``."""

    prop: Prop
    filler: "ClassExpression"

    def to_json(self) -> dict[str, Any]:
        return {"op": "some", "prop": self.prop.to_json(), "filler": self.filler.to_json()}

    def __str__(self) -> str:
        return f"{self.prop} some {_wrap(self.filler)}"


@dataclass(frozen=True)
class Only:
    """Universal restriction (owl:allValuesFrom)."""

    prop: Prop
    filler: "ClassExpression"

    def to_json(self) -> dict[str, Any]:
        return {"op": "only", "prop": self.prop.to_json(), "filler": self.filler.to_json()}

    def __str__(self) -> str:
        return f"{self.prop} only {_wrap(self.filler)}"


@dataclass(frozen=True)
class Value:
    """hasValue restriction: an individual (a Ref) or a data value (a Literal)."""

    prop: Prop
    value: Union[Ref, Literal]

    def to_json(self) -> dict[str, Any]:
        if isinstance(self.value, Literal):
            v: dict[str, Any] = {"literal": self.value.to_json()}
        else:
            v = {"ref": self.value.to_json()}
        return {"op": "value", "prop": self.prop.to_json(), "value": v}

    def __str__(self) -> str:
        return f"{self.prop} value {self.value}"


CardinalityKind = _Lit["min", "max", "exactly"]


@dataclass(frozen=True)
class Cardinality:
    """Qualified (filler given) or unqualified (filler None) cardinality restriction."""

    kind: CardinalityKind
    n: int
    prop: Prop
    filler: "ClassExpression | None" = None

    def __post_init__(self) -> None:
        if self.kind not in ("min", "max", "exactly"):
            raise ValueError(f"cardinality kind must be min, max or exactly, not {self.kind!r}")
        if isinstance(self.n, bool) or not isinstance(self.n, int) or self.n < 0:
            raise ValueError(f"cardinality must be a non-negative integer, not {self.n!r}")

    def to_json(self) -> dict[str, Any]:
        return {
            "op": self.kind,
            "n": self.n,
            "prop": self.prop.to_json(),
            "filler": None if self.filler is None else self.filler.to_json(),
        }

    def __str__(self) -> str:
        head = f"{self.prop} {self.kind} {self.n}"
        return head if self.filler is None else f"{head} {_wrap(self.filler)}"


@dataclass(frozen=True)
class OneOf:
    """An enumeration of individuals: ``{kitchen, 'living room'}``."""

    items: tuple[Ref, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "items", tuple(self.items))
        if not self.items:
            raise ValueError("oneOf needs at least one individual")

    def to_json(self) -> dict[str, Any]:
        return {"op": "oneof", "items": [i.to_json() for i in self.items]}

    def __str__(self) -> str:
        return "{" + ", ".join(str(i) for i in self.items) + "}"


ClassExpression = Union[ClassRef, And, Or, Not, Some, Only, Value, Cardinality, OneOf]


# ---- errors -------------------------------------------------------------------------

_TERMINAL_TEXT = {
    "_AND": "'and'",
    "_OR": "'or'",
    "_NOT": "'not'",
    "_SOME": "'some'",
    "_ONLY": "'only'",
    "_VALUE": "'value'",
    "MIN": "'min'",
    "MAX": "'max'",
    "EXACTLY": "'exactly'",
    "_INVERSE": "'inverse'",
    "_LPAR": "'('",
    "_RPAR": "')'",
    "_LBRACE": "'{'",
    "_RBRACE": "'}'",
    "_COMMA": "','",
    "_DTSEP": "'^^'",
    "LANGTAG": "a language tag",
    "$END": "end of query",
}
_NAME_TERMINALS = frozenset({"NAME", "QUOTED_NAME", "PNAME", "IRI"})
_LITERAL_TERMINALS = frozenset({"TRUE", "FALSE", "INT", "SIGNED_INT", "DECIMAL", "DOUBLE", "STRING"})
_NUMBER_TERMINALS = frozenset({"INT", "SIGNED_INT", "DECIMAL", "DOUBLE"})
END = "end of query"


def _join_expected(items: list[str]) -> str:
    # words ("a class name") read best first, then tokens, then "end of query"
    return join(sorted(items, key=lambda s: (s == END, s.startswith("'"), s)))


def _quote_found(found: str) -> str:
    return found if found == END else f"'{found}'"


def _name_role(accepts: set[str], stack: list[Any]) -> str:
    """What kind of name the parser wanted, from its state and the tokens before."""
    if accepts & _LITERAL_TERMINALS:
        return "an individual name"
    if "_NOT" in accepts or "_LBRACE" in accepts:
        return "a class name"
    prev = [v.type for v in stack[-2:] if isinstance(v, Token)]
    if prev and prev[-1] == "_DTSEP":
        return "a datatype name"
    if prev and prev[-1] in ("_LBRACE", "_COMMA"):
        return "an individual name"
    if prev and (prev[-1] == "_INVERSE" or prev[-2:] == ["_INVERSE", "_LPAR"]):
        return "a property name"
    return "a name"


def _describe_expected(accepts: set[str], stack: list[Any]) -> list[str]:
    out: set[str] = set()
    value_position = bool(accepts & {"TRUE", "STRING"})
    for t in accepts:
        if t in _NAME_TERMINALS:
            out.add(_name_role(accepts, stack))
        elif t in _LITERAL_TERMINALS:
            if value_position:
                out.add("a literal")
            elif t in _NUMBER_TERMINALS:
                out.add("a non-negative integer")
            else:
                out.add("a literal")
        else:
            out.add(_TERMINAL_TEXT.get(t, t))
    return sorted(out)


def _end_position(text: str) -> tuple[int, int]:
    """Line and column just past the last non-blank character."""
    body = text.rstrip()
    line = body.count("\n") + 1
    column = len(body) - (body.rfind("\n") + 1) + 1
    return line, column


def _accepted_before(text: str, pos: int) -> tuple[set[str], list[Any]]:
    """Terminals the grammar accepts at ``pos``, exactly.

    The failed parse is no guide: LALR may already have reduced on the bad lookahead
    (after "(A and (B or C)" a missing ')' would hide 'and' and 'or'), and its
    lookahead sets are merged across contexts. So the text before ``pos`` is parsed
    again, stopping before the offending token, and the parser asked what it accepts.
    """
    ip = _parser().parse_interactive(text[:pos])
    ip.exhaust_lexer()
    return set(ip.accepts()), list(ip.parser_state.value_stack)


def _from_lark(e: UnexpectedInput, text: str) -> DLSyntaxError:
    if isinstance(e, UnexpectedToken) and e.token.type == "$END":
        pos = len(text)
    else:
        pos = e.pos_in_stream if e.pos_in_stream is not None else len(text)
    try:
        accepts, stack = _accepted_before(text, pos)
    except (UnexpectedInput, _CardinalityError):  # pragma: no cover - prefix parsed once already
        accepts = set(getattr(e, "expected", None) or getattr(e, "allowed", None) or ())
        stack = []
    expected = _describe_expected(accepts, stack)
    if isinstance(e, UnexpectedToken) and e.token.type == "$END":
        line, column = _end_position(text)
        found = END
        reason = f"expected {_join_expected(expected)}, found {END}"
        return DLSyntaxError(reason, text=text, line=line, column=column, expected=expected, found=found)
    if isinstance(e, UnexpectedToken):
        found = str(e.token)
        reason = f"expected {_join_expected(expected)}, found {_quote_found(found)}"
        return DLSyntaxError(
            reason, text=text, line=e.line, column=e.column, expected=expected, found=found
        )
    assert isinstance(e, UnexpectedCharacters)
    pos = e.pos_in_stream
    rest = text[pos:].split("\n", 1)[0]
    ch = text[pos] if pos < len(text) else ""
    if ch == "'":
        found = rest[:40]
        problem = "empty quoted name ''" if rest.startswith("''") and not rest.startswith("'''") else (
            "unterminated quoted name (no closing ' on this line; write '' for a quote inside a name)"
        )
    elif ch == '"':
        found = rest[:40]
        problem = "unterminated string or bad escape (escapes: \\\" \\\\ \\n \\t \\uXXXX)"
    elif ch == "<":
        found = rest.split(" ", 1)[0][:60] if rest else ch
        problem = "bad IRI: it must end with '>' and hold no spaces, quotes, braces or '\\'"
    else:
        found = ch
        problem = f"unexpected character {_quote_found(found)}"
    reason = f"{problem}; expected {_join_expected(expected)}"
    return DLSyntaxError(reason, text=text, line=e.line, column=e.column, expected=expected, found=found)


# ---- parser -------------------------------------------------------------------------


class _ToAst(Transformer):
    """Builds the dataclasses while the LALR parser reduces (no intermediate tree)."""

    # refs
    def name_ref(self, c: list[Token]) -> NameRef:
        return NameRef(str(c[0]))

    def quoted_ref(self, c: list[Token]) -> NameRef:
        return NameRef(str(c[0])[1:-1].replace("''", "'"))

    def prefixed_ref(self, c: list[Token]) -> PrefixedRef:
        prefix, _, local = str(c[0]).partition(":")
        return PrefixedRef(prefix, local)

    def iri_ref(self, c: list[Token]) -> IriRef:
        return IriRef(str(c[0])[1:-1])

    # properties
    def prop(self, c: list[Ref]) -> Prop:
        return Prop(c[0])

    def inverse_prop(self, c: list[Ref]) -> Prop:
        return Prop(c[0], inverse=True)

    # literals
    def lit_bool(self, c: list[Token]) -> Literal:
        return Literal(str(c[0]).lower() == "true", XSD_BOOLEAN)

    def lit_int(self, c: list[Token]) -> Literal:
        return Literal(int(str(c[0])), XSD_INTEGER)

    def lit_decimal(self, c: list[Token]) -> Literal:
        return Literal(float(str(c[0])), XSD_DECIMAL)

    def lit_double(self, c: list[Token]) -> Literal:
        return Literal(str(c[0]), XSD_DOUBLE)

    def lit_string(self, c: list[Token]) -> Literal:
        return Literal(_unescape_string(str(c[0])[1:-1]), XSD_STRING)

    def lit_typed(self, c: list[Any]) -> Literal:
        return Literal(_unescape_string(str(c[0])[1:-1]), _datatype_text(c[1]))

    def lit_lang(self, c: list[Token]) -> Literal:
        return Literal(_unescape_string(str(c[0])[1:-1]), RDF_LANGSTRING, str(c[1])[1:])

    def individual(self, c: list[Ref]) -> Ref:
        return c[0]

    # class expressions
    def class_ref(self, c: list[Ref]) -> ClassRef:
        return ClassRef(c[0])

    def group(self, c: list[Any]) -> Any:
        return c[0]

    def oneof(self, c: list[Ref]) -> OneOf:
        return OneOf(tuple(c))

    def not_(self, c: list[Any]) -> Not:
        return Not(c[0])

    def conj(self, c: list[Any]) -> And:
        return And(tuple(c))

    def disj(self, c: list[Any]) -> Or:
        return Or(tuple(c))

    def some(self, c: list[Any]) -> Some:
        return Some(c[0], c[1])

    def only(self, c: list[Any]) -> Only:
        return Only(c[0], c[1])

    def value(self, c: list[Any]) -> Value:
        return Value(c[0], c[1])

    def card_kind(self, c: list[Token]) -> str:
        return str(c[0]).lower()

    def card_n(self, c: list[Token]) -> int:
        tok = c[0]
        if tok.type != "INT":
            raise _CardinalityError(tok)
        return int(str(tok))

    def cardinality(self, c: list[Any]) -> Cardinality:
        return Cardinality(c[1], c[2], c[0], c[3])


class _CardinalityError(Exception):
    """Raised inside the parser for ``min 1.5`` / ``min -1``; turned into DLSyntaxError."""

    def __init__(self, token: Token) -> None:
        super().__init__(str(token))
        self.token = token


@functools.lru_cache(maxsize=1)
def _parser() -> Lark:
    """The LALR parser, built once (grammar analysis costs milliseconds; a parse, microseconds)."""
    return lalr_parser("manchester.lark", _ToAst())


def _depth(expr: ClassExpression) -> int:
    """Nesting depth, walked without recursion."""
    deepest = 0
    todo: list[tuple[Any, int]] = [(expr, 1)]
    while todo:
        e, d = todo.pop()
        deepest = max(deepest, d)
        if isinstance(e, (And, Or)):
            todo.extend((a, d + 1) for a in e.args)
        elif isinstance(e, Not):
            todo.append((e.arg, d + 1))
        elif isinstance(e, (Some, Only)):
            todo.append((e.filler, d + 1))
        elif isinstance(e, Cardinality) and e.filler is not None:
            todo.append((e.filler, d + 1))
    return deepest


def parse(text: str) -> ClassExpression:
    """Parse a Manchester-syntax class expression.

    Raises DLSyntaxError (a ValueError) for empty or whitespace-only text, text longer
    than MAX_QUERY_LENGTH characters, nesting deeper than MAX_DEPTH, and any syntax
    error, with the line, column, what was expected and what was found.

    A text parsed before is not parsed again (a robot asks the same few questions over
    and over; parsing one cost about a third of a warm DL query): the expressions are
    immutable, so the kept one is the one a new parse would give. Errors are not kept.
    """
    if not isinstance(text, str):
        raise TypeError(f"a DL query must be a str, not {type(text).__name__}")
    return _parse_kept(text) if len(text) <= _KEPT_LENGTH else _parse(text)


#: texts up to this long are kept, 4,096 of them at most (a few MB whatever clients send)
_KEPT_LENGTH = 1000


@functools.lru_cache(maxsize=4096)
def _parse_kept(text: str) -> ClassExpression:
    return _parse(text)


def _parse(text: str) -> ClassExpression:
    if len(text) > MAX_QUERY_LENGTH:
        raise DLSyntaxError(
            f"the query is {len(text)} characters long; at most {MAX_QUERY_LENGTH} are accepted",
            text=text,
            line=1,
            column=MAX_QUERY_LENGTH + 1,
            expected=[],
            found=f"{len(text)} characters",
            show_query=False,
        )
    if not text.strip():
        what = "the query is empty" if not text else "the query is only whitespace"
        try:
            _parser().parse("")
        except UnexpectedInput as e:
            expected = _from_lark(e, "").expected
        else:  # pragma: no cover - the grammar has no empty sentence
            expected = []
        raise DLSyntaxError(
            f"{what}; expected a class expression such as Drink or hasDefaultLocation some Cupboard",
            text=text,
            line=1,
            column=1,
            expected=expected,
            found=END,
        )
    try:
        expr = _parser().parse(text)
    except _CardinalityError as ce:
        tok = ce.token
        raise DLSyntaxError(
            f"expected a non-negative integer, found '{tok}'",
            text=text,
            line=tok.line,
            column=tok.column,
            expected=["a non-negative integer"],
            found=str(tok),
        ) from None
    except UnexpectedInput as e:
        raise _from_lark(e, text) from None
    if _depth(expr) > MAX_DEPTH:
        raise DLSyntaxError(
            f"the query nests more than {MAX_DEPTH} levels deep",
            text=text,
            line=1,
            column=1,
            expected=[],
            found="",
            show_query=False,
        )
    return expr
