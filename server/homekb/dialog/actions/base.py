"""What an action class's refinement is made of: the plan's steps, with the KB's
coordinates, and what one command carries from clause to clause.

An action class (one module of this package each) is its name, the roles of its
keywords and ``refine``: from its grounded goal to subtasks appended to the plan. The
refinements share the searches of ``homekb.dialog.refine`` and the steps of ``Planner``
(go where the object is and look, grasp it, put it down, move to someone).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from homekb.api import errors
from homekb.api.goals import Goal, Interpretation, Referent
from homekb.api.plan import Subtask
from homekb.api.questions.english import be, is_plural, them
from homekb.api.types import Entity
from homekb.api.vocab import HW_NS
from homekb.dialog.refine import Hyp, Refiner, TaskFailed
from homekb.kb.knowledge import KnowledgeBase
from homekb.lang.factcache import FactCache
from homekb.lang.grounding import plural as plural_of

#: the individual a world file's ``person:`` makes: who "bring" and "deliver" hand things to
PERSON = HW_NS + "person"


@dataclass
class Planner:
    """One command's plan while its goals are refined in turn: the refiner that asks, the
    interpretation the subtasks and choices go into, and what one clause leaves the next:
    ``here``, the room an earlier clause went to (places there are looked at first);
    ``at``, where the robot stands after the last move (it does not move there again);
    ``last``, the object the previous clause handled and where ("it"); ``found``, the
    objects already seen at their places (not looked for there again)."""

    kb: KnowledgeBase
    refiner: Refiner
    result: Interpretation
    facts: FactCache
    here: Entity | None = None
    at: Entity | None = None
    last: Hyp | None = None
    found: set[tuple[str, str]] = field(default_factory=set)

    def add(self, sub: Subtask) -> None:
        self.result.plan.append(sub)

    # ------------------------------------------------------------------ steps

    def which(self, goal: Goal) -> Hyp:
        """The object the goal means and where: "it" is the previous clause's object; a
        phrase an earlier clause resolved keeps that answer; else the refiner's search."""
        ref = goal.object.referent
        if self.last is not None and (goal.pronoun or self._same(ref, self.last)):
            self.result.record.add("check", f"The {self.last.obj.label} {be(self.last.obj.label)} "
                                   + ("the ones" if is_plural(self.last.obj.label) else "the one") + " I just handled")
            return self.last
        hyp = self.refiner.remembered(ref)
        if hyp is not None:
            self.result.record.add("check", f"I know which {ref.words} and where: the "
                                   f"{hyp.obj.label}" + (f" at the {hyp.place.label}" if hyp.place else ""))
            return hyp
        return self.refiner.locate(ref, goal.source.referent if goal.source else None, here=self.here)

    def go_and_find(self, goal: Goal) -> Hyp:
        """Which object the goal means and where (asking when needed); move there and find it."""
        hyp = self.which(goal)
        self.result.chosen.append({"action": goal.action, "object": hyp.obj.label,
                                   "place": hyp.place.label if hyp.place else None,
                                   "room": hyp.room.label if hyp.room else None})
        self.find(hyp)
        return hyp

    def find(self, hyp: Hyp) -> None:
        """Move to the hypothesis's place and look for the object, unless it was seen there
        already in this command (then at most the move back)."""
        where = hyp.place or hyp.room
        key = (where.iri if where else "", hyp.obj.iri)
        self.go(hyp.place, hyp.room)
        if key in self.found:
            self.result.record.add("check", f"I found the {hyp.obj.label} there already")
        else:
            self.add(Subtask("find", target=where, obj=hyp.obj, room=hyp.room,
                             fallback=self.refiner.fallback_for(hyp)))
            self.found.add(key)
        self.last = hyp

    def grasp(self, hyp: Hyp) -> None:
        self.add(Subtask("grasp", target=hyp.place, obj=hyp.obj, room=hyp.room))
        self.last = hyp

    def held_or_fetch(self, goal: Goal, held: Entity | None) -> Entity:
        """The object in the robot's hand if the goal means it ("place it ..."); else fetch it
        (the one an earlier clause found, without looking again)."""
        ref = goal.object.referent
        if held is not None and (goal.pronoun or held.iri in {m.iri for m in ref.members}
                                 or held.iri == ref.entity.iri
                                 or (self.last is not None and self._same(ref, self.last))):
            self.result.record.add("check", f"The {held.label} {be(held.label)} in my hand")
            return held
        hyp = self.go_and_find(goal)
        self.grasp(hyp)
        return hyp.obj

    def put_down(self, goal: Goal, obj: Entity) -> None:
        """Move to the goal's destination (asking which, when several fit) and place ``obj``."""
        dest = self.refiner.choose_place(goal.destination.referent, "where to put it")
        self.result.chosen.append({"action": goal.action, "object": obj.label, "destination": dest.label})
        self.go(dest)
        self.add(Subtask("place", target=dest, obj=obj, room=self.room(dest)))
        if self.last is not None:
            self.last = Hyp(self.last.obj, dest, self.room(dest), "known")
        return None

    def put_away(self, goal: Goal, obj: Entity) -> None:
        """Put ``obj`` where things of its kind are kept: its default location (the KB's
        class axioms), the user asked which when there are several; refused when its
        kind has none."""
        f = self.facts.of(obj)
        places = tuple(dict.fromkeys(place for place, _room in f.defaults))
        if not places:
            raise TaskFailed(f"I don't know where the {obj.label} {be(obj.label)} kept: no place is "
                             f"the usual place of {plural_of(obj.label) if not is_plural(obj.label) else obj.label}. "
                             f"Tell me where to put {them(obj.label)}, for example \"put the {obj.label} on the table\".")
        self.result.record.add("infer", f"Infer where the {obj.label} {be(obj.label)} kept: "
                               + " or ".join(f"the {pl.label}" for pl in places))
        labels = {pl.label for pl in places}
        words = labels.pop() if len(labels) == 1 else "place"  # "Which shelf do you mean: ...?"
        ref = Referent(words, "class" if len(places) > 1 else "individual", places[0], places,
                       "furniture", None, True)
        dest = self.refiner.choose_place(ref, "where it goes")
        self.result.chosen.append({"action": goal.action, "object": obj.label, "destination": dest.label})
        self.go(dest)
        self.add(Subtask("place", target=dest, obj=obj, room=self.room(dest)))
        if self.last is not None:
            self.last = Hyp(self.last.obj, dest, self.room(dest), "known")

    def go(self, target: Entity | None, room: Entity | None = None) -> None:
        """Move to ``target`` (or its ``room``), unless the robot is there already."""
        where = target or room
        if where is not None and self.at is not None and where.iri == self.at.iri:
            self.result.record.add("check", f"I am at the {where.label} already")
            return
        self.add(self.move(target, room))
        self.at = where

    @staticmethod
    def _same(ref: Referent, hyp: Hyp) -> bool:
        """Whether the phrase means the object ``hyp`` is about (by name, or as its class)."""
        members = {m.iri for m in ref.members}
        return hyp.obj.iri == ref.entity.iri or (ref.unique and hyp.obj.iri in members)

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
            return self.facts.of(Entity(PERSON, "person", "person")).entity
        except errors.NotFound:
            raise TaskFailed("I don't know where you are: this house has no person "
                             "(the world file's 'person:')") from None


Refine = Callable[[Goal, Planner, "Entity | None"], "Entity | None"]
"""An action class's refinement: (goal, planner, what the robot holds) -> what it holds after."""


@dataclass(frozen=True)
class Action:
    """One action class: its ``name`` (as the grammar says it: ``homekb.lang.commands.ACTIONS``),
    the ``roles`` of its keywords (what each slot must name: "object", "location", "furniture"
    or "goal", a location or a waypoint; thesis Listing 2.1; a slot not listed names a location) and ``refine``."""

    name: str
    roles: Mapping[str, str]
    refine: Refine
