"""get: find the object and grasp it ("take the soda", "pick up the ball"); with a
destination ("take the cup from the sink to the table") put it down there.

Verbs and grammar: ``grammar/actions/get.lark`` (get, grasp, pick up, and take, which is
a deliver when it has a destination and no source). Afterwards the robot holds the
object, for a following "place it ...".
"""

from __future__ import annotations

from homekb.api.goals import Goal
from homekb.api.types import Entity
from homekb.dialog.actions.base import Action, Planner

ROLES = {"object": "object", "source": "location", "destination": "furniture"}


def refine(goal: Goal, p: Planner, held: Entity | None) -> Entity | None:
    obj = p.held_or_fetch(goal, held)  # "find the ball and pick it up": grasped once
    if goal.destination is not None:  # take ... from ... to ...
        return p.put_down(goal, obj)
    return obj


ACTION = Action("get", ROLES, refine)
