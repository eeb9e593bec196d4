"""deliver: fetch the object and put it on a piece of furniture ("Deliver the apple to
the dining table", "take the cup to the kitchen table", "bring the cup to the sink").

Verbs and grammar: ``grammar/actions/deliver.lark`` (deliver), and the deliveries that
take (get.lark) and bring/give (bring.lark) make. A delivery always has a destination.
"""

from __future__ import annotations

from homekb.api.goals import Goal
from homekb.api.types import Entity
from homekb.dialog.actions.base import Action, Planner

ROLES = {"object": "object", "source": "location", "destination": "furniture"}


def refine(goal: Goal, p: Planner, held: Entity | None) -> Entity | None:
    obj = p.held_or_fetch(goal, held)
    return p.put_down(goal, obj)


ACTION = Action("deliver", ROLES, refine)
