"""place: put the object on a piece of furniture ("place it on the coffee table"); the
object in the robot's hand when the command means it, else fetched first.

Verbs and grammar: ``grammar/actions/place.lark`` (place, put, set, leave). "Put away the
milk" has no destination: it goes where things of its kind are kept, the default
location the KB infers from its class (thesis 2.2: the fridge for milk), asked about
when there are several.
"""

from __future__ import annotations

from homekb.api.goals import Goal
from homekb.api.types import Entity
from homekb.dialog.actions.base import Action, Planner

ROLES = {"object": "object", "destination": "furniture"}


def refine(goal: Goal, p: Planner, held: Entity | None) -> Entity | None:
    obj = p.held_or_fetch(goal, held)
    if goal.destination is None:
        return p.put_away(goal, obj)
    return p.put_down(goal, obj)


ACTION = Action("place", ROLES, refine)
