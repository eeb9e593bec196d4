"""Memory as data: what the robot saw and what it was told about where things are, when.

A :class:`PlaceEvent` is one report to remember (a sighting, a user's claim, an import);
a :class:`Placement` (in ``homekb.api.types``, as ``Facts`` carries them) is one stretch of time an object was believed at a place, with its
source, confidence and, for a belief now, its ranking score. The KB keeps them in its
``memory`` graph (``prolog/kb_memory.pl``): a new place closes the old placement, never
deletes it. Times are seconds since the epoch.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

from homekb.api.types import Entity, Placement

SOURCES = ("saw", "said", "imported")
"""Who a report comes from: the robot's camera, a user, another system."""

RELATIONS = ("on", "in", "room", "gone")
"""How an object is at its place: on a furniture, inside one, in a room (on its floor), or
gone (used up, thrown away: no place)."""


@dataclass(frozen=True)
class PlaceEvent:
    """``object`` is ``relation`` ``place`` since ``at`` (None: now), by ``source``.

    A sighting with ``place`` None: the robot did not see it anywhere it was believed to be
    (every open placement closes). A claim with ``relation`` "gone" and no place: the user
    says it is finished. ``agent`` names the user who said it (None: "user" / "robot");
    ``confidence`` None takes the source's default (saw 1.0, said 0.8, imported 0.7);
    ``label`` names the time point ("episode 2, step 3")."""

    object: str
    place: str | None
    relation: str = "on"
    source: str = "saw"
    agent: str | None = None
    confidence: float | None = None
    at: float | None = None
    label: str | None = None

    def to_json(self, ref: Any) -> dict[str, Any]:
        """The request's data, names as ``ref(name)`` makes them."""
        return {"object": ref(self.object), "place": ref(self.place) if self.place is not None else None,
                "relation": self.relation, "source": self.source, "agent": self.agent,
                "confidence": self.confidence, "at": self.at, "label": self.label}


@dataclass(frozen=True)
class MemoryAnswer:
    """What the robot said to a statement or a history question, as data: ``kind`` (statement,
    was_at, last_seen, where_seen, seen_at, happened), the ``text`` it says, the object
    (``about``) and the place it is about, the time asked about or told (``at``), and the
    placements the answer rests on. ``HomeAnswer`` covers questions about now; over gRPC
    this one is the Command service's ``Result.memory``."""

    kind: str
    text: str
    about: Entity | None = None
    place: Entity | None = None
    at: float | None = None
    placements: tuple[Placement, ...] = ()

    def to_json(self) -> dict[str, Any]:
        def ent(e: Entity | None) -> dict[str, str] | None:
            return None if e is None else {"iri": e.iri, "name": e.name, "label": e.label}

        return {"kind": self.kind, "text": self.text, "about": ent(self.about), "place": ent(self.place),
                "at": self.at, "placements": [p.to_json() for p in self.placements]}


@dataclass(frozen=True)
class HistoryCompaction:
    """What compacting history did: ``folded`` placements became ``summaries`` summaries."""

    folded: int
    summaries: int


def step_label(step: int) -> str:
    """The time-point label of an episode's step ("step 3"): what the simulator gives the
    sightings of that step, and what "Where was the soda at step 3?" asks about."""
    return f"step {step}"


def now() -> float:
    """The time a report without one is given: now, in seconds since the epoch."""
    return time.time()


__all__ = ["RELATIONS", "SOURCES", "HistoryCompaction", "MemoryAnswer", "PlaceEvent", "Placement", "now", "step_label"]
