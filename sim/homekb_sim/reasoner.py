"""The sim's only way to the knowledge base: a narrow client interface.

The simulation knows geometry, not ontology (DESIGN.md §3). Whatever it needs from
the reasoner goes through :class:`Reasoner`: interpret a command (with its dialog),
say which objects a find accepts, turn a spoken place into furniture or a room, list
the furniture of a room, say where the KB believes an object is, and take
observations. :class:`InProcessReasoner` implements it over a
:class:`homekb.knowledge.KnowledgeBase` in this process; a gRPC client can implement
the same methods (``homekb episode run --server HOST:PORT``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

from homekb.api import errors
from homekb.api.vocab import HOME_NS
from homekb.lang.answers import AnswerSyntaxError, parse_answer
from homekb.api.questions import User
from homekb.lang.grounding import Grounder, GroundingError
from homekb.api.goals import Interpretation
from homekb.dialog.interpret import Interpreter
from homekb.api.types import Entity
from homekb.kb.knowledge import OBSERVATIONS_GRAPH, KnowledgeBase

HOME = HOME_NS
#: How an observed relation is stated: on a furniture, inside one, on the floor of a room.
PROPERTIES = {"on": HOME + "isOn", "in": HOME + "isInside", "room": HOME + "inRoom"}


class PlaceNotUnderstood(ValueError):
    """An answer that names no room or piece of furniture ("I don't know" included)."""


@dataclass(frozen=True)
class Place:
    """A furniture or a room, as the reasoner names it."""

    iri: str
    label: str
    is_room: bool
    room_label: str | None = None

    def describe(self) -> str:
        if self.is_room or not self.room_label:
            return f"the {self.label}"
        return f"the {self.label} in the {self.room_label}"


@dataclass(frozen=True)
class Observation:
    """The robot saw ``object`` ``relation`` ("on", "in" or "room") ``place``; ``place``
    None: the object is no longer where it was (the robot took it away)."""

    object: str
    place: str | None
    relation: str = "on"


@dataclass(frozen=True)
class BeliefChange:
    """What an observation changed in the KB: the places forgotten and the one stated."""

    object: str
    forgot: tuple[str, ...]
    stated: str | None


@dataclass(frozen=True)
class Learned:
    """What a learn step did: the robot's sentence, the new instance, and where the KB
    now believes it is (``place`` None: unknown) with ``relation`` "on", "in" or "room"."""

    message: str
    instance: str
    place: str | None = None
    relation: str = "on"
    sense: str | None = None
    questions: int = 0


def members_of(kb, iri: str) -> frozenset[str]:
    """The individuals ``iri`` stands for: a class's instances, or the individual itself.
    ``kb`` is anything with ``ask`` (the knowledge facade or the gRPC client)."""
    try:
        found = kb.ask(f"<{iri}>").results
    except errors.NotFound:  # not a class: an individual
        return frozenset({iri})
    return frozenset(e.iri for e in found)


def place_answer(text: str):
    """The user's answer parsed as a place; PlaceNotUnderstood when it is none."""
    try:
        answer = parse_answer(text, expects="place")
    except AnswerSyntaxError as exc:
        raise PlaceNotUnderstood(f"I did not understand '{text}' as a place ({exc})") from None
    if answer.phrase is None:
        raise PlaceNotUnderstood(f"'{text}' names no room or piece of furniture")
    return answer


def write_observations(store, observations: Sequence[Observation],
                       known_of: Callable[[str], list[str]]) -> list[BeliefChange]:
    """What the camera saw, into the KB: each object seen somewhere new loses its old
    places and gains the seen one (in the observations graph); one not seen where the KB
    had it loses that place. ``store`` is a KnowledgeBase or a HomekbClient (both take
    retract_triples / assert_triples); ``known_of(object IRI)``: its places as believed."""
    retract, state, changes = [], [], []
    for o in observations:
        known = known_of(o.object)
        if o.place is not None and o.place in known:
            continue
        for old in known:
            retract += [(f"<{o.object}>", f"<{prop}>", f"<{old}>") for prop in PROPERTIES.values()]
        if o.place is not None:
            state.append((f"<{o.object}>", f"<{PROPERTIES[o.relation]}>", f"<{o.place}>"))
        if known or o.place is not None:
            changes.append(BeliefChange(o.object, tuple(known), o.place))
    if retract:
        store.retract_triples(retract)
    if state:
        store.assert_triples(state, graph=OBSERVATIONS_GRAPH)
    return changes


class Reasoner(Protocol):
    """What the simulation asks of the knowledge base."""

    def interpret(self, text: str, user: User) -> Interpretation:
        """Understand a command, asking ``user``; the plan's acts are left to the executor."""

    def members(self, iri: str) -> frozenset[str]:
        """The objects a find for ``iri`` accepts: the individual itself, or a class's instances."""

    def resolve_place(self, text: str) -> list[Place]:
        """The places an answer to "where" names; raises PlaceNotUnderstood."""

    def furniture_in(self, room_iri: str) -> list[Place]:
        """The furniture of a room."""

    def known_places(self, object_iri: str) -> list[Place]:
        """Where the KB believes an object is (stated or observed)."""

    def observe(self, observations: Sequence[Observation]) -> list[BeliefChange]:
        """Write what the robot saw; old beliefs that differ are retracted first."""

    def learn(self, name: str, image: str, where: str | None, user: User, images: int,
              ask: str = "close") -> Learned:
        """Learn a new object concept from a picture (thesis chapter 3), as ``homekb learn``;
        ``ask``: when to ask the sense question (close, always, never)."""


_RELATION = {"isOn": "on", "isInside": "in", "inRoom": "room"}


class InProcessReasoner:
    """:class:`Reasoner` over a KnowledgeBase in this process."""

    def __init__(self, kb: KnowledgeBase, policy: str = "best", learning_data: str | None = None) -> None:
        self.kb = kb
        self.policy = policy
        self.learning_data = learning_data   # where learning keeps its caches (default: the KB's)

    def learn(self, name: str, image: str, where: str | None, user: User, images: int = 3,
              ask: str = "close") -> Learned:
        from homekb.learning import Learner

        r = Learner(self.kb, data_dir=self.learning_data, images=images, ask=ask).learn(
            name, image, where=where, user=user)
        pl = r.update.placement
        rel = _RELATION.get(pl.property.rsplit("#", 1)[-1].rsplit(":", 1)[-1], "on") if pl else "on"
        return Learned(r.message, r.update.instance, pl.place.iri if pl else None, rel,
                       r.sense.synset if r.sense else None, r.questions)

    def interpret(self, text: str, user: User) -> Interpretation:
        return Interpreter(self.kb, policy=self.policy, plan_acts=False).run(text, user)

    def members(self, iri: str) -> frozenset[str]:
        return members_of(self.kb, iri)

    def resolve_place(self, text: str) -> list[Place]:
        answer = place_answer(text)
        grounder = Grounder(self.kb)
        try:
            ref = grounder.ground(answer.phrase, "location")
        except GroundingError as exc:
            raise PlaceNotUnderstood(str(exc)) from None
        return self._places(ref.members, grounder)

    def furniture_in(self, room_iri: str) -> list[Place]:
        found = self.kb.ask(f"Furniture and (locatedIn value <{room_iri}>)").results
        return self._places(found, Grounder(self.kb))

    def known_places(self, object_iri: str) -> list[Place]:
        grounder = Grounder(self.kb)
        facts = grounder.facts.of(Entity(object_iri, "", ""))
        return self._places(facts.known, grounder)

    def observe(self, observations: Sequence[Observation]) -> list[BeliefChange]:
        if not observations:
            return []
        facts = self.kb.facts([o.object for o in observations])
        return write_observations(
            self.kb, observations, lambda obj: [k.iri for k in facts[obj].known] if obj in facts else [])

    def _places(self, entities: Sequence[Entity], grounder: Grounder) -> list[Place]:
        grounder.facts.prefetch(entities)
        out = []
        for e in entities:
            f = grounder.facts.of(e)
            out.append(Place(e.iri, e.label, f.is_room, f.room.label if f.room and not f.is_room else None))
        return out
