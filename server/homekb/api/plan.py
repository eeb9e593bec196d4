"""Subtasks: what the robot will physically do, as plain data.

Each disambiguated goal becomes subtasks (thesis Algorithm 5 lines 25-28 and
section 2.1.3): move to a place with its coordinates from the KB, find an object
at a furniture, grasp it, place it, hand it over, return to the person. The
simulated robot executes these; it never reads the ontology.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from homekb.api.types import Entity

SUBTASKS = {
    "move_to": "Move to {where}",
    "find": "Find {what} at {where}",
    "grasp": "Grasp {what}",
    "place": "Place {what} on {where}",
    "hand_over": "Hand {what} over to the person",
}
"""Every kind of subtask and how it is said (``{where}``: the target, and its room when
that is another; ``{what}``: the object). The simulation's executor runs each kind with
its method ``_<kind>`` (sim/homekb_sim/executor.py)."""

ACTIONS = tuple(SUBTASKS)


@dataclass(frozen=True)
class Subtask:
    """One physical action: ``move_to`` a target (with x, y), ``find``/``grasp`` an object at a
    furniture, ``place`` it on a furniture, ``hand_over`` to the person."""

    action: str
    target: Entity | None = None        # where: a furniture, a room or the person
    obj: Entity | None = None           # what: the object
    x: float | None = None
    y: float | None = None
    room: Entity | None = None
    #: a find's places to look next, in order, when the object is not at ``target`` (the
    #: KB's belief, after the place the user named): looked at before asking "where else?"
    fallback: tuple[Entity, ...] = ()

    def describe(self) -> str:
        where = f"the {self.target.label}" if self.target else ""
        if self.room and self.target and self.room.iri != self.target.iri:
            where += f" in the {self.room.label}"
        what = f"the {self.obj.label}" if self.obj else ""
        return SUBTASKS[self.action].format(where=where, what=what)

    def to_json(self) -> dict:
        d = asdict(self)
        return {k: v for k, v in d.items() if v is not None and v != ()}
