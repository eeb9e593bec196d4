"""What learning an object did, in the few fields every caller reads.

``homekb learn`` prints the whole result; a caller that only needs the outcome (the
simulation placing the new object, a script) reads a ``LearnReport``: the robot's sentence,
the sense chosen, the new instance and where the KB now believes it is. The in-process
brain returns a ``LearnSummary``; the gRPC client's ``LearnOutcome`` has the same fields.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

#: the local names of the location properties, and how a place relation is said
RELATIONS = {"isOn": "on", "isInside": "in", "inRoom": "room"}


def relation_of(property_iri: str | None) -> str:
    """ "on", "in" or "room" for a location property's IRI (or prefixed name); "on" by default."""
    if not property_iri:
        return "on"
    return RELATIONS.get(property_iri.rsplit("#", 1)[-1].rsplit(":", 1)[-1], "on")


class LearnReport(Protocol):
    """The outcome of a learn, however it ran."""

    @property
    def message(self) -> str: ...
    @property
    def sense(self) -> str | None: ...        # the WordNet synset chosen ("wrench.n.03")
    @property
    def instance(self) -> str | None: ...     # the new individual's IRI
    @property
    def place(self) -> str | None: ...        # where it is, None when unknown
    @property
    def relation(self) -> str: ...            # "on", "in" or "room"
    @property
    def questions(self) -> int: ...           # how many questions the robot asked


@dataclass(frozen=True)
class LearnSummary:
    """A LearnReport as plain data."""

    message: str
    sense: str | None
    instance: str | None
    place: str | None = None
    relation: str = "on"
    questions: int = 0
