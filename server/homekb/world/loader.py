"""Reading a world file: the strict YAML loader, and ``load_world``/``parse_world``.

A world file is written by hand, so reading it must not guess: a key written twice
in one mapping is refused, and ``on:`` or ``no`` stay words (only true/false are
booleans; YAML 1.1 would silently read them as True and False). Every error, from
an unreadable file to a YAML syntax error to a broken entry that ``checks`` finds,
is a :class:`WorldError` naming the file and the path (and line) of the entry.
The simulator's episode files are read with the same :func:`load_strict_yaml`, so
both kinds of file follow one set of YAML rules.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from homekb.world.checks import Checker
from homekb.world.model import World, WorldError
from homekb.world.rdf import ClassResolverFn, default_class_resolver


def load_world(path: str | Path, resolve_class: ClassResolverFn | None = None) -> World:
    """Read, validate and return the world file at ``path``.

    ``resolve_class`` maps a class name to its IRI (or ``None``); by default the
    project's ontology is used. Raises :class:`WorldError` on any problem.
    """
    path_text = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise WorldError(path_text, "file", "no such file") from None
    except UnicodeDecodeError as exc:
        raise WorldError(path_text, "file", f"not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    except OSError as exc:
        raise WorldError(path_text, "file", f"cannot read it: {exc.strerror or exc}") from None
    return parse_world(text, resolve_class, file=path_text)


def parse_world(text: str, resolve_class: ClassResolverFn | None = None,
                file: str = "<world>") -> World:
    """Validate world-file text (YAML) and return the world; ``file`` names it in errors."""
    if resolve_class is None:
        resolve_class = default_class_resolver()
    try:
        node = yaml.compose(text, Loader=_StrictLoader)
        _check_limits(node, file)
        data = load_strict_yaml(text)
    except WorldError:
        raise
    except RecursionError:
        raise WorldError(file, "YAML", "nested too deeply (a world file needs a few levels, "
                         "not thousands)") from None
    except ValueError as exc:  # an escape such as "\U00110000" names no character
        raise WorldError(file, "YAML", f"YAML error: {exc}") from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "YAML"
        problem = exc.problem or exc.context or "cannot be parsed"
        if exc.context and exc.problem:
            problem = f"{problem} ({exc.context})"
        kind = "YAML error" if isinstance(exc, yaml.constructor.ConstructorError) else "YAML syntax error"
        raise WorldError(file, where, f"{kind}: {problem}", mark.line + 1 if mark else None,
                         mark.column + 1 if mark else None) from None
    except yaml.YAMLError as exc:
        raise WorldError(file, "YAML", f"YAML syntax error: {exc}") from None
    checker = Checker(file, _line_index(node), resolve_class)
    world = checker.world(data)
    if checker.errors:
        first = checker.errors[0]
        first.errors = list(checker.errors)
        raise first
    assert world is not None
    return world


#: at most this many nodes once aliases are expanded: a 300-byte "alias bomb" names billions
MAX_NODES = 200_000
MAX_DEPTH = 64


def _check_limits(node: yaml.Node | None, file: str) -> None:
    """Refuse what would exhaust the machine before anything walks the tree: aliases that
    expand to more than MAX_NODES nodes, nesting deeper than MAX_DEPTH, and text that is not
    Unicode (a lone surrogate from an escape such as "\uD800")."""
    sizes: dict[int, int] = {}

    def size(n: yaml.Node, depth: int) -> int:
        if depth > MAX_DEPTH:
            raise WorldError(file, _where(n), f"nested more than {MAX_DEPTH} levels deep",
                             n.start_mark.line + 1, n.start_mark.column + 1)
        if id(n) in sizes:
            return sizes[id(n)]
        sizes[id(n)] = 1  # a cycle through an alias counts once here; the constructor refuses it
        if isinstance(n, yaml.MappingNode):
            total = 1 + sum(size(k, depth + 1) + size(v, depth + 1) for k, v in n.value)
        elif isinstance(n, yaml.SequenceNode):
            total = 1 + sum(size(v, depth + 1) for v in n.value)
        else:
            total = 1
            if any("\ud800" <= ch <= "\udfff" for ch in n.value):
                raise WorldError(file, _where(n), "text that is not Unicode (a lone surrogate such as "
                                 "\\uD800)", n.start_mark.line + 1, n.start_mark.column + 1)
        if total > MAX_NODES:
            raise WorldError(file, _where(n), f"aliases expand to more than {MAX_NODES:,} entries",
                             n.start_mark.line + 1, n.start_mark.column + 1)
        sizes[id(n)] = total
        return total

    if node is not None:
        size(node, 0)


def _where(n: yaml.Node) -> str:
    return f"line {n.start_mark.line + 1}, column {n.start_mark.column + 1}"


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate keys in a mapping, and reads booleans as YAML
    1.2 does: only true/false. (YAML 1.1 reads the key ``on:`` as ``True``, and ``no``
    as false.)"""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        seen: set[Any] = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            try:
                duplicate = key in seen
            except TypeError:
                duplicate = False
            if duplicate:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key!r}", key_node.start_mark)
            try:
                seen.add(key)
            except TypeError:
                pass
        return super().construct_mapping(node, deep=deep)


_StrictLoader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_StrictLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF"))


def load_strict_yaml(text: str) -> Any:
    """YAML text read as world and episode files are read: a key twice in one mapping is
    an error, and only true/false are booleans (YAML 1.1 would read the key ``on:`` as
    ``True``). Raises ``yaml.YAMLError``; a ``yaml.MarkedYAMLError`` says where."""
    return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - a SafeLoader subclass


def _line_index(node: yaml.Node | None) -> dict[str, tuple[int, int]]:
    """Maps entry paths (``rooms[0].extent``) to 1-based (line, column) of the entry."""
    index: dict[str, tuple[int, int]] = {}

    def walk(n: yaml.Node, path: str) -> None:
        if isinstance(n, yaml.MappingNode):
            for key, value in n.value:
                sub = f"{path}.{key.value}" if path else str(key.value)
                index[sub] = (key.start_mark.line + 1, key.start_mark.column + 1)
                walk(value, sub)
        elif isinstance(n, yaml.SequenceNode):
            for i, item in enumerate(n.value):
                sub = f"{path}[{i}]"
                index[sub] = (item.start_mark.line + 1, item.start_mark.column + 1)
                walk(item, sub)

    if node is not None:
        walk(node, "")
    return index
