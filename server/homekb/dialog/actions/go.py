"""go: move to a room or a piece of furniture ("Go to the kitchen", "enter the bedroom").

Verbs and grammar: ``grammar/actions/go.lark`` (go, navigate, enter in
``homekb.lang.verbs``). Later clauses look in the room it went to first.
"""

from __future__ import annotations

from homekb.api.goals import Goal
from homekb.api.types import Entity
from homekb.dialog.actions.base import Action, Planner

ROLES = {"destination": "goal"}  # a room, a piece of furniture or a waypoint


def refine(goal: Goal, p: Planner, held: Entity | None) -> Entity | None:
    dest = p.refiner.choose_place(goal.destination.referent, "where to go")
    p.go(dest)
    p.here = dest if p.is_room(dest) else p.room(dest)
    p.result.chosen.append({"action": "go", "destination": dest.label})
    return held


ACTION = Action("go", ROLES, refine)
