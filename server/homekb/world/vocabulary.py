"""A home's own words (format v2): its classes, categories and default locations.

A house has kinds of things the shipped ontology lacks (a hallway, a trash can, "cleaning
supplies"), and its own idea of where things usually are. A v2 world file declares
them, and the checker reads them first: the rooms, furniture and objects below may then
use the new classes, and the KB gets them, with the world's ABox, from ``rdf``. Every
name is checked before anything exists: a parent or a member that names no class, a
class declared twice or already in the ontology, a cycle of parents, a default location
that is no room or furniture. All of them are reported at once, with their entries.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

from rdflib import Graph, URIRef
from rdflib.namespace import OWL, RDF, RDFS

from homekb.paths import ONTOLOGY_DIR
from homekb.world.model import HOME, DefaultLocation, WorldClass
from homekb.world.rdf import ClassResolver, ClassResolverFn, class_resolver_from_turtle

_CLASS_KEYS = ("name", "parent", "labels", "plural", "wordnet")
_CATEGORY_KEYS = ("name", "parent", "labels", "plural", "wordnet", "members")
_DEFAULT_KEYS = ("class", "at", "mode")
DEFAULT_MODES = ("extend", "replace")
#: What a class or a category hangs from when the file names no parent.
DEFAULT_PARENT = str(HOME.GraspableObject)
FURNITURE, ROOM = str(HOME.Furniture), str(HOME.Room)
_NAME = re.compile(r"[A-Za-z][A-Za-z0-9]*\Z")
_SENSE = re.compile(r"[a-z0-9_'.\-]+\.n\.\d{2}\Z")


@dataclass
class LocalResolver:
    """Class names resolved against the file's own classes first, then ``base``."""

    base: ClassResolverFn
    local: dict[str, str] = field(default_factory=dict)  # normalised name or label -> IRI

    def add(self, name: str, iri: str) -> None:
        self.local[_norm(name)] = iri

    def __call__(self, name: str) -> str | None:
        if not isinstance(name, str):
            return None
        return self.local.get(_norm(name)) or self.base(name)

    def names(self) -> list[str]:
        more = getattr(self.base, "names", None)
        return sorted(set(self.local) | set(more() if callable(more) else []))


@lru_cache(maxsize=4)
def _ontology_parents(files: tuple[str, ...]) -> dict[str, frozenset[str]]:
    """Told named superclasses of every class of the ontology files (subClassOf,
    equivalentClass both ways, members of an equivalent intersection)."""
    g = Graph()
    for f in files:
        g.parse(f, format="turtle")
    parents: dict[str, set[str]] = {}
    for cls in set(g.subjects(RDF.type, OWL.Class)):
        if isinstance(cls, URIRef):
            parents.setdefault(str(cls), set())
    for s, o in g.subject_objects(RDFS.subClassOf):
        if isinstance(s, URIRef) and isinstance(o, URIRef):
            parents.setdefault(str(s), set()).add(str(o))
    for s, o in g.subject_objects(OWL.equivalentClass):
        if isinstance(s, URIRef) and isinstance(o, URIRef):
            parents.setdefault(str(s), set()).add(str(o))
            parents.setdefault(str(o), set()).add(str(s))
        elif isinstance(s, URIRef):
            for lst in g.objects(o, OWL.intersectionOf):
                for member in g.items(lst):
                    if isinstance(member, URIRef):
                        parents.setdefault(str(s), set()).add(str(member))
    return {k: frozenset(v) for k, v in parents.items()}


@lru_cache(maxsize=4)
def _shipped_resolver(files: tuple[tuple[str, float], ...]) -> ClassResolver:
    return class_resolver_from_turtle([f for f, _ in files])


def shipped_resolver() -> ClassResolver:
    """Class names by the ontology files alone (read again when one changes), for the
    duplicate check: a KB's resolver also knows the classes of the world it loaded last,
    which are this file's own, not duplicates."""
    return _shipped_resolver(tuple((str(p), p.stat().st_mtime) for p in sorted(ONTOLOGY_DIR.glob("*.ttl"))))


def ontology_parents() -> dict[str, frozenset[str]]:
    """The told named superclasses of the project's ontology files, read once."""
    return _ontology_parents(tuple(str(p) for p in sorted(ONTOLOGY_DIR.glob("*.ttl"))))


class Vocabulary:
    """Reads ``classes``, ``categories`` and ``defaults`` of a v2 file for a checker."""

    def __init__(self, checker: Any) -> None:
        self.c = checker
        self.resolver = LocalResolver(checker.resolve_class)
        self.builtin = ontology_parents()
        self.classes: list[WorldClass] = []
        self._parents: dict[str, set[str]] = {}  # the file's classes -> parent IRIs
        self._paths: dict[str, str] = {}  # the file's class IRIs -> entry path

    # -- declarations ------------------------------------------------------------------

    def declare(self, top: dict[str, Any]) -> None:
        """Name every class of the file (so that they may name each other in any order),
        then check their parents, members and cycles."""
        entries: list[tuple[str, dict[str, Any], bool]] = []
        for key, keys, is_category in (("classes", _CLASS_KEYS, False),
                                       ("categories", _CATEGORY_KEYS, True)):
            for i, raw in enumerate(self.c.section(key, top.get(key), False)):
                path = f"{key}[{i}]"
                what = "a category (a mapping with name and members)" if is_category else \
                    "a class (a mapping with name and parent)"
                item = self.c.mapping(path, raw, what)
                if item is None:
                    continue
                self.c.keys(path, item, keys, ("name", "members") if is_category else ("name",))
                entries.append((path, item, is_category))
        declared: list[tuple[str, dict[str, Any], bool, str, str, tuple[str, ...]]] = []
        seen_words: dict[str, str] = {}
        for path, item, is_category in entries:
            local = self._local_name(f"{path}.name", item.get("name")) if "name" in item else None
            if local is None:
                continue
            iri = str(HOME[local])
            default_label = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", " ", local).lower()
            labels = self.c.labels(f"{path}.labels", item.get("labels"), None) \
                if "labels" in item else (default_label,)
            clash = False
            words = list({_norm(w): w for w in reversed([local, *labels])}.values())[::-1]
            for word in words:  # the name and a label of one entry may be one word
                key = _norm(word)
                if key in seen_words:
                    self.c.err(f"{path}.name" if word == local else f"{path}.labels",
                               f"duplicate name '{word}' (already declared by {seen_words[key]})")
                    clash = True
                    continue
                existing = shipped_resolver()(word)
                if existing is not None:
                    self.c.err(f"{path}.name" if word == local else f"{path}.labels",
                               f"duplicate name '{word}': the ontology already has the class "
                               f"{_short(existing)}; use it as the parent, or pick another name")
                    clash = True
                    continue
                seen_words[key] = path
            if clash:
                continue
            for word in (local, *labels):
                self.resolver.add(word, iri)
            self._paths[iri] = path
            declared.append((path, item, is_category, local, iri, labels))
        for path, item, is_category, local, iri, labels in declared:
            parents = self._class_names(f"{path}.parent", item["parent"]) if "parent" in item else (DEFAULT_PARENT,)
            members: tuple[str, ...] = ()
            if is_category:
                members = self._class_names(f"{path}.members", item.get("members"), category=local) or ()
            plural = self.c.text(f"{path}.plural", item["plural"], "a plural word") if "plural" in item else None
            sense = None
            if "wordnet" in item:
                sense = self.c.text(f"{path}.wordnet", item["wordnet"], "a WordNet sense like lamp.n.02")
                if sense is not None and not _SENSE.match(sense):
                    self.c.err(f"{path}.wordnet", f"'{sense}' is not a WordNet noun sense (write it as lamp.n.02)")
                    sense = None
            if parents is None:
                continue
            self._parents[iri] = set(parents)
            for member in members:
                if member in self._parents or member in self._paths:
                    self._parents.setdefault(member, set()).add(iri)
            self.classes.append(WorldClass(local, iri, parents, labels, plural, sense, members))
        self._cycles()

    def _local_name(self, path: str, value: Any) -> str | None:
        if not isinstance(value, str) or not value.strip():
            self.c.err(path, f"expected a class name like TrashCan or 'trash can', got {_show(value)}")
            return None
        words = value.split()
        local = "".join(w[:1].upper() + w[1:] for w in words) if len(words) > 1 or value.islower() else value
        if not _NAME.match(local):
            self.c.err(path, f"'{value}' is not a class name (letters and digits, starting with a letter)")
            return None
        return local

    def _class_names(self, path: str, value: Any, category: str | None = None) -> tuple[str, ...] | None:
        names = value if isinstance(value, list) else [value]
        if not names or not all(isinstance(n, str) and n.strip() for n in names):
            self.c.err(path, f"expected a class name or a list of class names, got {_show(value)}")
            return None
        out: list[str] = []
        bad = False
        for i, name in enumerate(names):
            sub = f"{path}[{i}]" if isinstance(value, list) else path
            iri = self.resolver(name.strip())
            if iri is None:
                hint = difflib.get_close_matches(name, self.resolver.names(), n=1)
                what = f"category '{category}' names no class '{name}'" if category else f"unknown class '{name}'"
                self.c.err(sub, what + (f" (did you mean '{hint[0]}'?)" if hint else ""))
                bad = True
            elif iri not in out:
                out.append(iri)
        return tuple(out) if not bad else None

    def _cycles(self) -> None:
        """A class that is its own ancestor through the file's parents and members."""
        reported: set[str] = set()
        for start in self._parents:
            stack: list[tuple[str, list[str]]] = [(p, [start, p]) for p in self._parents[start]]
            seen: set[str] = set()
            while stack:
                node, trail = stack.pop()
                if node == start:
                    if start not in reported:
                        reported.update(trail)
                        names = " -> ".join(_short(t) for t in trail)
                        self.c.err(f"{self._paths.get(start, 'classes')}.parent",
                                   f"a cycle of classes: {names}")
                    break
                if node in seen:
                    continue
                seen.add(node)
                for nxt in self._parents.get(node, ()):
                    stack.append((nxt, trail + [nxt]))

    # -- what a class is -------------------------------------------------------------------

    def ancestors(self, iri: str) -> set[str] | None:
        """Every named superclass of ``iri`` (itself included) by the file's classes and the
        ontology files; ``None`` for a class neither knows (one the KB learned)."""
        if iri not in self._parents and iri not in self.builtin:
            return None
        out, todo = {iri}, [iri]
        while todo:
            cur = todo.pop()
            for nxt in (self._parents.get(cur, set()) | set(self.builtin.get(cur, ()))):
                if nxt not in out:
                    out.add(nxt)
                    todo.append(nxt)
        return out

    def is_place_class(self, iri: str) -> bool | None:
        found = self.ancestors(iri)
        return None if found is None else bool(found & {FURNITURE, ROOM})

    # -- defaults --------------------------------------------------------------------------

    def defaults(self, value: Any, places: dict[str, str], others: dict[str, str]) -> list[DefaultLocation]:
        """``places``: room and furniture ids -> 'room'/'furniture'; ``others``: the other
        ids (objects, waypoints) -> what they are, for the error message."""
        out: list[DefaultLocation] = []
        for i, raw in enumerate(self.c.section("defaults", value, False)):
            path = f"defaults[{i}]"
            item = self.c.mapping(path, raw, "a default location (a mapping with class and at)")
            if item is None:
                continue
            self.c.keys(path, item, _DEFAULT_KEYS, ("class", "at"))
            cls = self._class_names(f"{path}.class", item["class"]) if "class" in item else None
            mode = "extend"
            if "mode" in item:
                if item["mode"] not in DEFAULT_MODES:
                    self.c.err(f"{path}.mode", f"expected one of: {', '.join(DEFAULT_MODES)}, got {_show(item['mode'])}")
                else:
                    mode = item["mode"]
            at = item.get("at")
            names = at if isinstance(at, list) else [at]
            if "at" in item and (not names or not all(isinstance(n, str) and n.strip() for n in names)):
                self.c.err(f"{path}.at", f"expected room or furniture ids (or their classes), got {_show(at)}")
                continue
            ids: list[str] = []
            kinds: list[str] = []
            ok = "at" in item
            for j, name in enumerate(names if "at" in item else []):
                sub = f"{path}.at[{j}]" if isinstance(at, list) else f"{path}.at"
                name = name.strip()
                if name in places:
                    ids.append(name)
                    continue
                if name in others:
                    self.c.err(sub, f"'{name}' is {others[name]}, not a room or a piece of furniture")
                    ok = False
                    continue
                iri = self.resolver(name)
                if iri is None:
                    hint = difflib.get_close_matches(name, list(places), n=1)
                    self.c.err(sub, f"no room or furniture '{name}', and no class of that name"
                               + (f" (did you mean '{hint[0]}'?)" if hint else ""))
                    ok = False
                elif self.is_place_class(iri) is False:
                    self.c.err(sub, f"'{name}' ({_short(iri)}) is not a kind of room or furniture")
                    ok = False
                else:
                    kinds.append(iri)
            if cls is None or not ok:
                continue
            for c in cls:
                out.append(DefaultLocation(c, tuple(ids), tuple(kinds), mode))
        return out


def _norm(text: str) -> str:
    return " ".join(re.sub(r"[_\-]", " ", text.lower()).split())


def _short(iri: str) -> str:
    for ns, prefix in ((str(HOME), "home:"), ("http://knowrob.org/kb/knowrob.owl#", "knowrob:")):
        if iri.startswith(ns):
            return prefix + iri[len(ns):]
    return iri


def _show(value: Any) -> str:
    text = f"'{value}'" if isinstance(value, str) else ("nothing" if value is None else repr(value))
    return text if len(text) <= 60 else text[:57] + "..."

