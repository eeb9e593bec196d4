"""place: put the object on a piece of furniture ("place it on the coffee table"); the
object in the robot's hand when the command means it, else fetched first.

Verbs and grammar: ``grammar/actions/place.lark`` (place, put).
"""

from __future__ import annotations

from homekb.api.goals import Goal
from homekb.api.types import Entity
from homekb.dialog.actions.base import Action, Planner

ROLES = {"object": "object", "destination": "furniture"}


def refine(goal: Goal, p: Planner, held: Entity | None) -> Entity | None:
    obj = p.held_or_fetch(goal, held)
    return p.put_down(goal, obj)


ACTION = Action("place", ROLES, refine)
