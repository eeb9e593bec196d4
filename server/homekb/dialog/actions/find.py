"""find: go where the object is and look at it ("Find the hammer on the table").

Verbs and grammar: ``grammar/actions/find.lark`` (find, locate, look for). What the robot
holds stays in its hand.
"""

from __future__ import annotations

from homekb.api.goals import Goal
from homekb.api.types import Entity
from homekb.dialog.actions.base import Action, Planner

ROLES = {"object": "object", "source": "location"}


def refine(goal: Goal, p: Planner, held: Entity | None) -> Entity | None:
    p.go_and_find(goal)
    return held


ACTION = Action("find", ROLES, refine)
