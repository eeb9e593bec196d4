"""bring: fetch the object and hand it to the person (thesis Algorithm 5: "Bring me the
soap").

Verbs and grammar: ``grammar/actions/bring.lark`` (bring, give me, get me). The robot's
hand is empty afterwards.
"""

from __future__ import annotations

from homekb.api.goals import Goal
from homekb.api.plan import Subtask
from homekb.api.types import Entity
from homekb.dialog.actions.base import PERSON, Action, Planner

ROLES = {"object": "object", "source": "location"}


def refine(goal: Goal, p: Planner, held: Entity | None) -> Entity | None:
    p.facts.expect([PERSON])  # fetched with the object's places, not in a call of its own
    obj = p.held_or_fetch(goal, held)  # "take the soda and bring it to me": the one held
    person = p.person()
    p.go(person)
    p.add(Subtask("hand_over", target=person, obj=obj))
    return None


ACTION = Action("bring", ROLES, refine)
