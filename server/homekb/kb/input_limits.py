"""What an RDF file may cost before the parser sees it.

SWI-Prolog's Turtle parser recurses on nested ``[ ]`` and ``( )`` (2,000 levels
crashed the process), and its XML parser expands every entity a DTD declares (a
"billion laughs" file runs for minutes). Both are refused here, with the place, by
a scan that is linear in the file and never expands anything.
"""

from __future__ import annotations

import re

from homekb.api import errors

MAX_NESTING = 100             # [ ] and ( ) inside each other in Turtle
MAX_ENTITY_EXPANSION = 1_000_000   # characters one XML entity may stand for

_TURTLE_TOKEN = re.compile(
    r'"""(?:[^"\\]|\\.|"(?!""))*"""'
    r"|'''(?:[^'\\]|\\.|'(?!''))*'''"
    r'|"(?:[^"\\\n]|\\.)*"'
    r"|'(?:[^'\\\n]|\\.)*'"
    r"|<[^>\s]*>"
    r"|#[^\n]*"
    r"|[\[\]()]", re.S)

_ENTITY_DECL = re.compile(r"<!ENTITY\s+(%\s+)?([^\s>]+)\s+(SYSTEM|PUBLIC)?\s*(\"[^\"]*\"|'[^']*')", re.S)
_ENTITY_REF = re.compile(r"[&%]([A-Za-z_][\w.-]*);")


def check_turtle(text: str, source: str) -> None:
    """Refuse Turtle nested deeper than MAX_NESTING (InvalidArgument, with the line)."""
    depth = 0
    for m in _TURTLE_TOKEN.finditer(text):
        tok = m.group()
        if tok in "[(":
            depth += 1
            if depth > MAX_NESTING:
                line = text.count("\n", 0, m.start()) + 1
                raise errors.InvalidArgument(
                    f"{source}: line {line}: brackets nested more than {MAX_NESTING} deep; "
                    "refused before parsing (it would exhaust the parser's stack)")
        elif tok in "])":
            depth = max(0, depth - 1)


def check_xml(text: str, source: str) -> None:
    """Refuse RDF/XML whose DTD declares external or parameter entities, or an entity that
    expands to more than MAX_ENTITY_EXPANSION characters (InvalidArgument)."""
    decls: dict[str, str] = {}
    for m in _ENTITY_DECL.finditer(text):
        parameter, name, external, value = m.groups()
        if external or parameter:
            kind = "an external" if external else "a parameter"
            raise errors.InvalidArgument(f"{source}: the DTD declares {kind} entity '{name}'; "
                                         "only internal entities (such as &owl;) are read")
        decls[name] = value[1:-1]
    sizes: dict[str, int] = {}

    def size(name: str, seen: tuple[str, ...]) -> int:
        if name in sizes:
            return sizes[name]
        if name in seen:
            raise errors.InvalidArgument(f"{source}: the entity '{name}' refers to itself")
        value = decls.get(name, "")
        total = len(_ENTITY_REF.sub("", value)) + sum(
            size(ref, seen + (name,)) for ref in _ENTITY_REF.findall(value) if ref in decls)
        if total > MAX_ENTITY_EXPANSION:
            raise errors.InvalidArgument(
                f"{source}: the entity '{name}' expands to more than {MAX_ENTITY_EXPANSION:,} characters "
                "(an entity bomb); refused before parsing")
        sizes[name] = total
        return total

    for name in decls:
        size(name, ())


def check_rdf(text: str, source: str, fmt: str) -> None:
    """The check for ``fmt`` ("turtle" or "xml")."""
    (check_xml if fmt == "xml" else check_turtle)(text, source)
