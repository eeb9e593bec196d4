"""The ontology update (thesis sections 3.3.2 and 3.6): new classes, a new instance.

A class named for the word comes first, then up to three hypernym classes of the chosen
sense, in order. The walk stops at the first synset the KB already has a class for --
the class whose ``home:wordnetSense`` is that synset, or else one whose label or
synonym is one of the synset's lemmas (unless that class's own sense says it means
something else: a class "seal" for the animal is no parent for a washer). After four new
classes with no match, the last is linked to knowrob:HumanScaleObject. The instance is
located where the user says, or left with its location unknown. The whole change is one
``KnowledgeBase.assert_triples`` call: journaled, all or nothing, refused (and nothing
written) when it would make the KB inconsistent.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from homekb.api import errors
from homekb.lang.answers import AnswerSyntaxError, parse_answer
from homekb.lang.grounding import Grounder, GroundingError
from homekb.api.types import Entity, LiteralValue
from homekb.api.vocab import HOME_NS, HW_NS, KNOWROB_NS
from homekb.kb.knowledge import KnowledgeBase
from homekb.learning.senses import HypernymSet, Sense, is_ancestor

__all__ = ["NewClass", "Placement", "UpdatePlan", "plan_update", "apply_update", "parse_where",
           "LEARNED_GRAPH", "MAX_NEW_CLASSES"]

RDF_TYPE = "<http://www.w3.org/1999/02/22-rdf-syntax-ns#type>"
RDFS = "http://www.w3.org/2000/01/rdf-schema#"
OWL = "http://www.w3.org/2002/07/owl#"
SKOS_ALT = "<http://www.w3.org/2004/02/skos/core#altLabel>"
SENSE = HOME_NS + "wordnetSense"
HSO = KNOWROB_NS + "HumanScaleObject"
LEARNED_GRAPH = "learned"
MAX_NEW_CLASSES = 4
#: An instance under one of these cannot be grasped (it would contradict their axioms).
NOT_GRASPABLE = tuple(HOME_NS + c for c in ("Furniture", "Room", "Doorway", "Outdoors",
                                            "NonGraspableObject")) + (
    KNOWROB_NS + "Place", KNOWROB_NS + "Person", KNOWROB_NS + "Robot")


@dataclass(frozen=True)
class NewClass:
    """A class the update creates, with its parent (the next class up)."""

    iri: str
    label: str
    synset: str | None
    gloss: str
    parent: str
    alt_labels: tuple[str, ...] = ()

    def to_json(self) -> dict:
        return {"iri": self.iri, "label": self.label, "synset": self.synset, "gloss": self.gloss,
                "parent": self.parent, "alt_labels": list(self.alt_labels)}


@dataclass(frozen=True)
class Placement:
    """Where the new instance is: a property (isOn / isInside / inRoom) and a place."""

    property: str
    place: Entity
    said: str

    def to_json(self) -> dict:
        return {"property": self.property, "place": {"iri": self.place.iri, "label": self.place.label},
                "said": self.said}


@dataclass
class UpdatePlan:
    """Everything the update will write, before it is written."""

    word: str
    sense: str | None
    word_class: str                  # the instance's class (new or existing)
    classes: list[NewClass] = field(default_factory=list)
    attached_to: Entity | None = None
    instance: str = ""
    instance_label: str = ""
    graspable: bool = True
    placement: Placement | None = None
    triples: list[tuple] = field(default_factory=list)

    def to_json(self) -> dict:
        return {"word": self.word, "sense": self.sense, "word_class": self.word_class,
                "new_classes": [c.to_json() for c in self.classes],
                "attached_to": {"iri": self.attached_to.iri, "label": self.attached_to.label}
                if self.attached_to else None,
                "instance": {"iri": self.instance, "label": self.instance_label,
                             "graspable": self.graspable},
                "location": self.placement.to_json() if self.placement else None,
                "triples": len(self.triples)}


# ------------------------------------------------------------------ matching


class _KBClasses:
    """What the KB says about its classes that matching needs: senses and names."""

    def __init__(self, kb: KnowledgeBase) -> None:
        self.kb = kb
        self.sense_of: dict[str, str] = {}
        self.by_sense: dict[str, list[Entity]] = {}
        for e, v in kb.annotation_values(SENSE):
            self.sense_of.setdefault(e.iri, v.value)
            self.by_sense.setdefault(v.value, []).append(e)
        self.iris = {iri for _k, iri, _kind in kb.lexicon()}

    def match(self, synset: str, lemmas: tuple[str, ...]) -> Entity | None:
        """The KB class for this synset, or None (see the module's doc for the rule)."""
        found = self.by_sense.get(synset)
        if found:
            return sorted(found, key=_ns_rank)[0]
        best: tuple[int, int, Entity] | None = None
        for lem in lemmas:
            for c in self.kb.candidates(lem, kind="class"):
                s = self.sense_of.get(c.iri)
                if s is None:
                    rank = 1
                elif s == synset:
                    rank = 0
                elif is_ancestor(s, synset):
                    rank = 2          # the KB's class is more general: still true
                else:
                    continue          # a homonym: the KB's class means something else
                key = (rank, _ns_rank(c))
                if best is None or key < best[:2]:
                    best = (rank, _ns_rank(c), c)
        return best[2] if best else None


def _ns_rank(e: Entity) -> int:
    return 0 if e.iri.startswith(HOME_NS) else 1 if e.iri.startswith(KNOWROB_NS) else 2


def _camel(text: str) -> str:
    parts = re.findall(r"[A-Za-z0-9]+", text)
    name = "".join(p[:1].upper() + p[1:] for p in parts) or "Thing"
    return name if name[0].isalpha() else "C" + name


def _slug(text: str) -> str:
    s = re.sub(r"[^a-z0-9]+", "_", text.lower()).strip("_") or "thing"
    return s if s[0].isalpha() else "x_" + s


def _free(base: str, taken: set[str]) -> str:
    if base not in taken:
        return base
    i = 2
    while f"{base}_{i}" in taken:
        i += 1
    return f"{base}_{i}"


# ------------------------------------------------------------------ where


def parse_where(kb: KnowledgeBase, text: str) -> Placement | None:
    """Where the user says the object is ("on the sideboard", "in the bedroom"), grounded
    to one place; None for "I don't know". Raises InvalidArgument / NotFound."""
    try:
        ans = parse_answer(text, "place")
    except AnswerSyntaxError as exc:
        raise errors.InvalidArgument(f"where: {exc}") from None
    if ans.kind == "unknown":
        return None
    if ans.kind != "place" or ans.phrase is None:
        raise errors.InvalidArgument(f"where: '{text}' does not say where it is: say for example "
                                     "'on the sideboard' or 'in the bedroom'")
    g = Grounder(kb)
    try:
        ref = g.ground(ans.phrase, "location")
    except GroundingError as exc:
        raise errors.NotFound(f"where: {exc}") from None
    if not ref.members:
        raise errors.NotFound(f"where: no {ref.words} is known there")
    if not ref.unique:
        opts = ", ".join(sorted({f"the {m.label}" + (f" in the {g.facts.of(m).room.label}"
                                                     if g.facts.of(m).room else "") for m in ref.members}))
        raise errors.InvalidArgument(f"where: which {ref.words}? I know {opts}: "
                                     "say for example 'on the shelf in the bedroom'")
    place = ref.members[0]
    f = g.facts.of(place)
    if f.is_room:
        prop = HOME_NS + "inRoom"
    elif ans.preposition in ("in", "inside", "into"):
        prop = HOME_NS + "isInside"
    else:
        prop = HOME_NS + "isOn"
    return Placement(prop, place, text)


# ------------------------------------------------------------------ plan and apply


def plan_update(kb: KnowledgeBase, word: str, sense: Sense | None,
                placement: Placement | None = None) -> UpdatePlan:
    """The classes and the instance to add for ``word`` in ``sense`` (None: no WordNet
    sense fits; the word becomes a class under HumanScaleObject)."""
    known = _KBClasses(kb)
    taken = set(known.iris)
    word_set = HypernymSet(sense.synset, sense.lemmas, sense.gloss) if sense else \
        HypernymSet("", (word,), "")
    chain = [word_set] + (list(sense.chain) if sense else [])
    steps: list[HypernymSet] = []
    attach: Entity | None = None
    for k, hs in enumerate(chain):
        if len(steps) == MAX_NEW_CLASSES:
            break
        lemmas = hs.lemmas if k else tuple(dict.fromkeys((word,) + hs.lemmas))
        m = known.match(hs.synset, lemmas) if hs.synset else _label_only(kb, known, word)
        if m is not None:
            attach = m
            break
        steps.append(hs)
    if attach is None:
        attach = Entity(HSO, "HumanScaleObject", "human scale object")
    # New classes, nearest the word first; each one's parent is the next.
    iris = []
    for k, hs in enumerate(steps):
        base = HOME_NS + _camel(word if k == 0 else hs.lemmas[0])
        if base in taken and hs.synset:
            base = f"{base}_{hs.synset.rsplit('.', 1)[-1]}"
        iri = _free(base, taken)
        taken.add(iri)
        iris.append(iri)
    classes = []
    for k, hs in enumerate(steps):
        parent = iris[k + 1] if k + 1 < len(iris) else attach.iri
        label = word if k == 0 else hs.lemmas[0]
        alts = tuple(lem for lem in hs.lemmas if lem.lower() != label.lower()
                     and not kb.candidates(lem))
        classes.append(NewClass(iris[k], label, hs.synset or None, hs.gloss, parent, alts))
    word_class = iris[0] if iris else attach.iri
    supers = {e.iri for e in kb.get_super_classes_of_class_expression(f"<{attach.iri}>")} | {attach.iri}
    graspable = not (supers & set(NOT_GRASPABLE))
    inst = _free(HW_NS + _slug(word), taken)
    plan = UpdatePlan(word=word, sense=sense.synset if sense else None, word_class=word_class,
                      classes=classes, attached_to=attach, instance=inst, instance_label=word,
                      graspable=graspable, placement=placement)
    plan.triples = _triples(plan)
    return plan


def _label_only(kb: KnowledgeBase, known: _KBClasses, word: str) -> Entity | None:
    """For a word with no WordNet sense: a KB class by that name with no sense of its own."""
    for c in kb.candidates(word, kind="class"):
        if c.iri not in known.sense_of:
            return c
    return None


def _triples(plan: UpdatePlan) -> list[tuple]:
    t: list[tuple] = []
    for c in plan.classes:
        s = f"<{c.iri}>"
        t.append((s, RDF_TYPE, f"<{OWL}Class>"))
        t.append((s, f"<{RDFS}subClassOf>", f"<{c.parent}>"))
        t.append((s, f"<{RDFS}label>", LiteralValue(c.label)))
        for alt in c.alt_labels:
            t.append((s, SKOS_ALT, LiteralValue(alt)))
        if c.gloss:
            t.append((s, f"<{RDFS}comment>", LiteralValue(c.gloss)))
        if c.synset:
            t.append((s, f"<{SENSE}>", LiteralValue(c.synset)))
    i = f"<{plan.instance}>"
    t.append((i, RDF_TYPE, f"<{OWL}NamedIndividual>"))
    t.append((i, RDF_TYPE, f"<{plan.word_class}>"))
    t.append((i, f"<{RDFS}label>", LiteralValue(plan.instance_label)))
    t.append((i, f"<{HOME_NS}graspable>", plan.graspable))
    if plan.placement:
        t.append((i, f"<{plan.placement.property}>", f"<{plan.placement.place.iri}>"))
    return t


def apply_update(kb: KnowledgeBase, plan: UpdatePlan) -> int:
    """Write the plan as one journaled, all-or-nothing change. Raises Inconsistent (with
    the broken rules) and writes nothing when it would make the KB inconsistent."""
    try:
        return kb.assert_triples(plan.triples, graph=LEARNED_GRAPH)
    except errors.Inconsistent as exc:
        raise errors.Inconsistent(f"learning '{plan.word}' would make the knowledge base "
                                  f"inconsistent, so nothing was saved: {exc}") from None
