"""From an utterance to a plan: parse, ground, refine each goal, plan its subtasks.

    text -> homekb.lang.commands (grammar/command.lark, grammar/actions/*.lark) -> clauses
         -> grounding (KB lexicon, the keyword roles of the clause's action class) -> goals
         -> the action class's refinement (homekb.dialog.actions: KB first, then questions)
         -> plan (subtasks with coordinates from the KB)

Everything is recorded as steps (ask / check / infer / act) and a transcript.
"""

from __future__ import annotations

from dataclasses import dataclass

from homekb.api import errors
from homekb.api.goals import Goal, Interpretation, Keyword
from homekb.api.questions import User
from homekb.dialog.actions import ACTIONS, Planner
from homekb.dialog.refine import Refiner, TaskFailed
from homekb.kb.knowledge import KnowledgeBase
from homekb.lang.commands import Clause, CommandSyntaxError, NounPhrase, parse_command, resolve_pronouns
from homekb.lang.grounding import Grounder, GroundingError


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
    roles = ACTIONS[clause.action].roles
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
        planner = Planner(self.kb, refiner, result, grounder.facts)
        held = None
        try:
            for goal in result.goals:
                held = ACTIONS[goal.action].refine(goal, planner, held)
        except TaskFailed as exc:
            result.message = str(exc)
            return result
        if self.plan_acts:
            for sub in result.plan:
                result.record.add("act", sub.describe())
        result.ok = True
        result.message = "Done: " + "; ".join(g.text for g in result.goals)
        return result
