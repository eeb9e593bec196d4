"""The sim's only way to the knowledge base: one reasoner over the robot API.

The simulation knows geometry, not ontology. Whatever it needs from the KB goes through
:class:`Reasoner`: interpret a command (with its dialog), say which objects a find accepts,
turn a spoken place into furniture or a room, list the furniture of a room, say where the KB
believes an object is, take observations, learn an object. It asks all of it of a
:class:`homekb.api.robot.RobotAPI`: the in-process brain (``homekb.brain.Brain``, a fresh KB
per episode) or the gRPC client of a running server (``homekb episode run --server``); the
two behave the same, so the sim does not know which it has.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from homekb.api import errors
from homekb.api.errors import PlaceNotUnderstood
from homekb.api.goals import Interpretation
from homekb.api.learned import LearnReport
from homekb.api.memory import PlaceEvent
from homekb.api.questions import User
from homekb.api.robot import RobotAPI
from homekb.api.types import Place
from homekb.api.vocab import HOME_NS, OBSERVATIONS_GRAPH

#: How an observed relation is stated: on a furniture, inside one, on the floor of a room
#: (the now triple prolog/kb_memory.pl keeps for the best belief).
PROPERTIES = {"on": HOME_NS + "isOn", "in": HOME_NS + "isInside", "room": HOME_NS + "inRoom"}

#: What a learn step did (its message, sense, new instance and where the KB believes it is).
Learned = LearnReport

__all__ = ["BeliefChange", "Learned", "Observation", "Place", "PlaceNotUnderstood", "Reasoner",
           "members_of", "write_now_only", "write_observations"]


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


def members_of(kb: RobotAPI, iri: str) -> frozenset[str]:
    """The individuals ``iri`` stands for: a class's instances, or the individual itself."""
    try:
        found = kb.ask(f"<{iri}>").results
    except errors.NotFound:  # not a class: an individual
        return frozenset({iri})
    return frozenset(e.iri for e in found)


def write_observations(store: RobotAPI, observations: Sequence[Observation],
                       known_of: Callable[[str], list[str]], at: float | None = None,
                       label: str | None = None) -> list[BeliefChange]:
    """What the camera saw, into the KB's memory (``RobotAPI.remember``, source "saw"): each
    object seen somewhere new has its old placement closed (kept in history) and the seen
    one opened, which becomes its now place; one not seen where the KB had it has its
    placements closed. ``known_of(object IRI)``: its places as believed. ``at``: the time
    of the sighting (None: now); ``label``: the time point's name (an episode step)."""
    events, changes = [], []
    for o in observations:
        known = known_of(o.object)
        if o.place is not None and o.place in known:
            events.append(PlaceEvent(f"<{o.object}>", f"<{o.place}>", o.relation, "saw", at=at, label=label))
            continue                      # seen where believed: the sighting is refreshed
        if o.place is None and not known:
            continue
        events.append(PlaceEvent(f"<{o.object}>", f"<{o.place}>" if o.place is not None else None,
                                 o.relation, "saw", at=at, label=label))
        changes.append(BeliefChange(o.object, tuple(known), o.place))
    if events:
        store.remember(events)
    return changes


def write_now_only(store: RobotAPI, observations: Sequence[Observation],
                   known_of: Callable[[str], list[str]]) -> list[BeliefChange]:
    """The robot before memory (the peer of bench/bench_memory.py's episodes): what the
    camera saw overwrites the object's place (old places retracted, the seen one asserted
    in the observations graph); no history, no time, no source."""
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


class Reasoner:
    """What the simulation asks of the knowledge base, over any RobotAPI. ``memory`` False:
    the robot before issue 16, which keeps only "now" (sightings overwrite, nothing the user
    tells it is kept): the peer the moving-objects episodes are measured against.
    ``time_label``: the time point the robot's sightings are labelled with (the runner sets
    "step N" for an episode's N-th command), so memory can say where things were then."""

    def __init__(self, api: RobotAPI, policy: str = "best", memory: bool = True) -> None:
        self.api = api
        self.policy = policy
        self.memory = memory
        self.time_label: str | None = None

    def interpret(self, text: str, user: User) -> Interpretation:
        """Understand a command, asking ``user``; the plan's acts are left to the executor."""
        return self.api.say(text, user=user, policy=self.policy, plan_acts=False)

    def members(self, iri: str) -> frozenset[str]:
        """The objects a find for ``iri`` accepts: the individual itself, or a class's instances."""
        return members_of(self.api, iri)

    def resolve_place(self, text: str) -> list[Place]:
        """The places an answer to "where" names; raises PlaceNotUnderstood."""
        return self.api.resolve_place(text)

    def furniture_in(self, room_iri: str) -> list[Place]:
        """The furniture of a room."""
        return self.api.furniture_in(f"<{room_iri}>")

    def known_places(self, object_iri: str) -> list[Place]:
        """Where the KB believes an object is (stated or observed)."""
        return self.api.known_places(f"<{object_iri}>")

    def observe(self, observations: Sequence[Observation]) -> list[BeliefChange]:
        """Write what the robot saw; old beliefs that differ are retracted first."""
        if not observations:
            return []
        facts = self.api.facts([o.object for o in observations])   # one call for all of them
        def known_of(obj: str) -> list[str]:
            return [k.iri for k in facts[obj].known] if obj in facts else []

        if not self.memory:
            return write_now_only(self.api, observations, known_of)
        return write_observations(self.api, observations, known_of, label=self.time_label)

    def tell(self, text: str, user: User) -> Interpretation | None:
        """Say ``text`` to the robot (a statement: "I moved the soda to the coffee table");
        the robot that keeps only now does not take it (None)."""
        if not self.memory:
            return None
        return self.api.say(text, user=user, policy=self.policy, plan_acts=False)

    def learn(self, name: str, image: str, where: str | None, user: User, images: int = 3,
              ask: str = "close") -> LearnReport:
        """Learn a new object concept from a picture (thesis chapter 3), as ``homekb learn``;
        ``ask``: when to ask the sense question (close, always, never)."""
        return self.api.learn(name, image, where=where, user=user, images_per_query=images, ask=ask)
