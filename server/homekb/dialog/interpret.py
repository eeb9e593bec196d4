"""From an utterance to a plan: parse, ground, refine each goal, plan its subtasks.

    text -> command_parser (grammar/command.lark) -> clauses
         -> grounding (KB lexicon, Listing 2.1 types) -> goals
         -> refine (one algorithm per action class; KB first, then questions)
         -> plan (subtasks with coordinates from the KB)

Everything is recorded as steps (ask / check / infer / act) and a transcript.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from homekb.api import errors
from homekb.lang.commands import Clause, CommandSyntaxError, NounPhrase, parse_command, resolve_pronouns
from homekb.api.questions import User
from homekb.lang.grounding import Grounder, GroundingError
from homekb.api.goals import Goal, Interpretation, Keyword, Referent
from homekb.api.types import Entity
from homekb.kb.knowledge import KnowledgeBase
from homekb.api.plan import Subtask
from homekb.dialog.refine import Refiner, TaskFailed
from homekb.api.steps import Record

#: role of each keyword, per action class (thesis Listing 2.1)
ROLES = {
    "bring": {"object": "object", "source": "location"},
    "deliver": {"object": "object", "source": "location", "destination": "furniture"},
    "find": {"object": "object", "source": "location"},
    "go": {"destination": "location"},
    "get": {"object": "object", "source": "location", "destination": "furniture"},
    "place": {"object": "object", "destination": "furniture"},
}


class CommandRefused(errors.InvalidArgument):
    """A sentence the robot does not understand, or whose words it cannot ground."""


def parse_goals(kb: KnowledgeBase, text: str, grounder: Grounder | None = None) -> list[Goal]:
    """The goals of a command, grounded, before refinement. Raises CommandRefused."""
    try:
        parsed = resolve_pronouns(parse_command(text))
    except CommandSyntaxError as exc:
        raise CommandRefused(str(exc)) from None
    grounder = grounder or Grounder(kb)
    goals = []
    for clause in parsed.clauses:
        goals.append(_goal(grounder, clause))
    return goals


def _goal(grounder: Grounder, clause: Clause) -> Goal:
    roles = ROLES[clause.action]
    kws = {}
    for slot in ("object", "source", "destination"):
        np: NounPhrase | None = getattr(clause, slot)
        if np is None:
            continue
        role = roles.get(slot, "location")
        try:
            kws[slot] = Keyword(_said(np), grounder.ground(np, role))
        except GroundingError as exc:
            raise CommandRefused(f"{exc}") from None
    return Goal(clause.action, clause.verb, clause.text, kws.get("object"), kws.get("source"),
                kws.get("destination"), pronoun=bool(clause.object and clause.object.pronoun))


def _said(np: NounPhrase) -> str:
    text = (np.determiner + " " if np.determiner else "") + np.text
    if np.location is not None:
        text += f" {np.location.preposition} {_said(np.location.phrase)}"
    return text


@dataclass
class Interpreter:
    """Interprets commands on one KB; ``policy`` chooses questions ("best" or "fixed").
    ``plan_acts``: count each planned subtask as an act step (off when an executor, such
    as the simulation, records the acts it really performs)."""

    kb: KnowledgeBase
    policy: str = "best"
    plan_acts: bool = True

    def run(self, text: str, user: User) -> Interpretation:
        """Interpret ``text``, asking ``user`` when needed. Never raises for bad input:
        a refused or failed command comes back with ok False and a message."""
        result = Interpretation(command=text)
        grounder = Grounder(self.kb)
        try:
            result.goals = parse_goals(self.kb, text, grounder)
        except CommandRefused as exc:
            result.message = str(exc)
            return result
        refiner = Refiner(self.kb, user, result.record, self.policy, grounder)
        self._facts = grounder.facts
        held: Entity | None = None
        self._here = None
        try:
            for goal in result.goals:
                held = self._refine(goal, refiner, result, held)
        except TaskFailed as exc:
            result.message = str(exc)
            return result
        if self.plan_acts:
            for sub in result.plan:
                result.record.add("act", sub.describe())
        result.ok = True
        result.message = "Done: " + "; ".join(g.text for g in result.goals)
        return result

    # ------------------------------------------------------------------ per action class

    def _refine(self, goal: Goal, refiner: Refiner, result: Interpretation, held: Entity | None):
        action = goal.action
        if action == "go":
            dest = refiner.choose_place(goal.destination.referent, "where to go")
            result.plan.append(self._move(dest))
            self._here = dest if refiner._is_room(dest) else self._room(dest)
            result.chosen.append({"action": "go", "destination": dest.label})
            return held
        if action == "place":
            obj = self._held_or_fetch(goal, refiner, result, held)
            return self._put_down(goal, obj, refiner, result)
        hyp = refiner.locate(goal.object.referent, goal.source.referent if goal.source else None,
                             here=self._here)
        result.chosen.append({"action": action, "object": hyp.obj.label,
                              "place": hyp.place.label if hyp.place else None,
                              "room": hyp.room.label if hyp.room else None})
        result.plan.append(self._move(hyp.place, hyp.room))
        result.plan.append(Subtask("find", target=hyp.place, obj=hyp.obj, room=hyp.room))
        if action == "find":
            return held
        result.plan.append(Subtask("grasp", target=hyp.place, obj=hyp.obj, room=hyp.room))
        if action == "bring":
            person = self._person()
            result.plan.append(self._move(person))
            result.plan.append(Subtask("hand_over", target=person, obj=hyp.obj))
            return None
        if goal.destination is not None:  # deliver, or take ... to ...
            return self._put_down(goal, hyp.obj, refiner, result)
        return hyp.obj

    def _held_or_fetch(self, goal, refiner, result, held):
        ref = goal.object.referent
        if held is not None and (goal.pronoun or held.iri in {m.iri for m in ref.members}):
            result.record.add("check", f"The {held.label} is in my hand")
            return held
        hyp = refiner.locate(ref, goal.source.referent if goal.source else None, here=self._here)
        result.plan.append(self._move(hyp.place, hyp.room))
        result.plan.append(Subtask("find", target=hyp.place, obj=hyp.obj, room=hyp.room))
        result.plan.append(Subtask("grasp", target=hyp.place, obj=hyp.obj, room=hyp.room))
        return hyp.obj

    def _put_down(self, goal, obj, refiner, result):
        dest = refiner.choose_place(goal.destination.referent, "where to put it")
        result.chosen.append({"action": goal.action, "object": obj.label, "destination": dest.label})
        result.plan.append(self._move(dest))
        result.plan.append(Subtask("place", target=dest, obj=obj, room=self._room(dest)))
        return None

    # ------------------------------------------------------------------ coordinates

    def _move(self, target: Entity | None, room: Entity | None = None) -> Subtask:
        if target is None:
            return Subtask("move_to", target=room, room=room, **self._xy(room))
        return Subtask("move_to", target=target, room=room or self._room(target), **self._xy(target))

    def _xy(self, e: Entity | None) -> dict:
        if e is None:
            return {}
        f = self._facts.of(e)
        return {"x": f.x, "y": f.y} if f.x is not None else {}

    def _room(self, e: Entity) -> Entity | None:
        f = self._facts.of(e)
        return e if f.is_room else f.room

    def _person(self) -> Entity:
        return self.kb.get_one_individual("hw:person")
