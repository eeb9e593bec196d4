"""What an action class's refinement is made of: the plan's steps, with the KB's
coordinates, and what one command carries from clause to clause.

An action class (one module of this package each) is its name, the roles of its
keywords and ``refine``: from its grounded goal to subtasks appended to the plan. The
refinements share the searches of ``homekb.dialog.refine`` and the steps of ``Planner``
(go where the object is and look, grasp it, put it down, move to someone).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

from homekb.api import errors
from homekb.api.goals import Goal, Interpretation
from homekb.api.plan import Subtask
from homekb.api.types import Entity
from homekb.dialog.refine import Hyp, Refiner, TaskFailed
from homekb.kb.knowledge import KnowledgeBase
from homekb.lang.factcache import FactCache


@dataclass
class Planner:
    """One command's plan while its goals are refined in turn: the refiner that asks, the
    interpretation the subtasks and choices go into, and ``here``, the room an earlier
    clause went to (places there are looked at first)."""

    kb: KnowledgeBase
    refiner: Refiner
    result: Interpretation
    facts: FactCache
    here: Entity | None = None

    def add(self, sub: Subtask) -> None:
        self.result.plan.append(sub)

    # ------------------------------------------------------------------ steps

    def go_and_find(self, goal: Goal) -> Hyp:
        """Which object the goal means and where (asking when needed); move there and find it."""
        hyp = self.refiner.locate(goal.object.referent,
                                  goal.source.referent if goal.source else None, here=self.here)
        self.result.chosen.append({"action": goal.action, "object": hyp.obj.label,
                                   "place": hyp.place.label if hyp.place else None,
                                   "room": hyp.room.label if hyp.room else None})
        self.add(self.move(hyp.place, hyp.room))
        self.add(Subtask("find", target=hyp.place, obj=hyp.obj, room=hyp.room))
        return hyp

    def grasp(self, hyp: Hyp) -> None:
        self.add(Subtask("grasp", target=hyp.place, obj=hyp.obj, room=hyp.room))

    def held_or_fetch(self, goal: Goal, held: Entity | None) -> Entity:
        """The object in the robot's hand if the goal means it ("place it ..."); else fetch it."""
        ref = goal.object.referent
        if held is not None and (goal.pronoun or held.iri in {m.iri for m in ref.members}):
            self.result.record.add("check", f"The {held.label} is in my hand")
            return held
        hyp = self.refiner.locate(ref, goal.source.referent if goal.source else None, here=self.here)
        self.add(self.move(hyp.place, hyp.room))
        self.add(Subtask("find", target=hyp.place, obj=hyp.obj, room=hyp.room))
        self.grasp(hyp)
        return hyp.obj

    def put_down(self, goal: Goal, obj: Entity) -> None:
        """Move to the goal's destination (asking which, when several fit) and place ``obj``."""
        dest = self.refiner.choose_place(goal.destination.referent, "where to put it")
        self.result.chosen.append({"action": goal.action, "object": obj.label, "destination": dest.label})
        self.add(self.move(dest))
        self.add(Subtask("place", target=dest, obj=obj, room=self.room(dest)))
        return None

    # ------------------------------------------------------------------ coordinates

    def move(self, target: Entity | None, room: Entity | None = None) -> Subtask:
        """A move to ``target`` (or, when the place is unknown, to ``room``) with its x, y."""
        if target is None:
            return Subtask("move_to", target=room, room=room, **self._xy(room))
        return Subtask("move_to", target=target, room=room or self.room(target), **self._xy(target))

    def _xy(self, e: Entity | None) -> dict:
        if e is None:
            return {}
        f = self.facts.of(e)
        return {"x": f.x, "y": f.y} if f.x is not None else {}

    def room(self, e: Entity) -> Entity | None:
        """The room ``e`` is in (``e`` itself for a room)."""
        f = self.facts.of(e)
        return e if f.is_room else f.room

    def is_room(self, e: Entity) -> bool:
        return self.facts.of(e).is_room

    def person(self) -> Entity:
        """The person to hand things to; a house whose world file has no ``person:`` makes
        "bring" fail with a message, not with the KB's NotFound."""
        try:
            return self.kb.get_one_individual("hw:person")
        except errors.NotFound:
            raise TaskFailed("I don't know where you are: this house has no person "
                             "(the world file's 'person:')") from None


Refine = Callable[[Goal, Planner, "Entity | None"], "Entity | None"]
"""An action class's refinement: (goal, planner, what the robot holds) -> what it holds after."""


@dataclass(frozen=True)
class Action:
    """One action class: its ``name`` (as the grammar says it: ``homekb.lang.commands.ACTIONS``),
    the ``roles`` of its keywords (what each slot must name: "object", "location" or
    "furniture"; thesis Listing 2.1; a slot not listed names a location) and ``refine``."""

    name: str
    roles: Mapping[str, str]
    refine: Refine
