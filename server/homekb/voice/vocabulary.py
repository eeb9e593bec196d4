"""The names the robot listens for, read from the KB through the KnowledgeAPI.

The same lexicon the grounder reads (``KnowledgeAPI.lexicon``: labels, alternative labels,
local names of every individual), sorted into the roles of a recognition grammar: rooms,
furniture, things (the graspable objects, their classes, what was learned) and the colours
of the graspable objects. ``fingerprint`` tells when the lexicon changed (a word
learned, a world loaded), so the grammars are generated again.
"""

from __future__ import annotations

import hashlib

from homekb.api.protocol import KnowledgeAPI
from homekb.api.vocab import HOME_NS
from homekb.voice.jsgf import Vocabulary

ROOM = HOME_NS + "Room"
FURNITURE = HOME_NS + "Furniture"
GRASPABLE = HOME_NS + "GraspableObject"


def fingerprint(lexicon: list[tuple[str, str, str]]) -> str:
    """A digest of the lexicon: equal while no name was added, removed or retyped."""
    h = hashlib.sha256()
    for key, iri, kind in sorted(lexicon):
        h.update(f"{key}\x00{iri}\x00{kind}\n".encode())
    return h.hexdigest()


def vocabulary_of(kb: KnowledgeAPI, lexicon: list[tuple[str, str, str]] | None = None) -> Vocabulary:
    """The KB's names by role (``lexicon``: the KB's, when the caller already has it).

    Every name of an individual that is a room, a piece of furniture or a graspable object
    (labels, alternative labels, local names: "sofa", "couch"), and the label of every
    class of such things ("drink", "table"), with all its names for a class that has a
    WordNet sense (a learned one: "wrench", "spanner"). Not the lexicon's every spelling of every
    class ("bed piece of furniture", "book copy"): each name more is one more to mistake
    the right one for."""
    lexicon = kb.lexicon() if lexicon is None else lexicon
    room_classes = _subclasses(kb, ROOM)
    furniture_classes = _subclasses(kb, FURNITURE)
    thing_classes = _subclasses(kb, GRASPABLE)
    individuals = sorted({iri for _k, iri, kind in lexicon if kind == "individual"})
    facts = kb.facts(individuals) if individuals else {}
    role_of: dict[str, str] = {}
    colours: set[str] = set()
    for iri, f in facts.items():
        if f.is_room:
            role_of[iri] = "room"
        elif f.is_furniture:
            role_of[iri] = "furniture"
        elif f.is_graspable:
            role_of[iri] = "thing"
            colours.update(c for c in f.colours if c)
    by_role: dict[str, set[str]] = {"room": set(), "furniture": set(), "thing": set()}
    # a class with a WordNet sense (what concept learning writes) is heard by all its names:
    # "Find the spanner" right after the wrench was learned
    sensed = {e.iri for e, _v in kb.annotation_values(HOME_NS + "wordnetSense")}
    for key, iri, kind in lexicon:
        if kind == "individual" and iri in role_of:
            by_role[role_of[iri]].add(_said(key))
        elif kind == "class" and iri in sensed and iri in thing_classes:
            by_role["thing"].add(_said(key))
    for role, classes in (("room", room_classes), ("furniture", furniture_classes), ("thing", thing_classes)):
        by_role[role].update(_said(label) for label in classes.values() if label)
    return Vocabulary(things=tuple(sorted(by_role["thing"])), rooms=tuple(sorted(by_role["room"])),
                      furniture=tuple(sorted(by_role["furniture"])), properties=tuple(sorted(colours)))


def _said(name: str) -> str:
    return " ".join(name.lower().split())


def _subclasses(kb: KnowledgeAPI, cls: str) -> dict[str, str]:
    """``cls`` and its subclasses, IRI -> label."""
    found = {e.iri: e.label for e in kb.ask(f"<{cls}>", kind="subclasses").results}
    found.setdefault(cls, cls.rsplit("#", 1)[-1].lower())
    return found
