"""From an utterance to a plan: parse, ground, refine each goal, plan its subtasks.

    text -> homekb.lang.commands (grammar/command.lark, grammar/actions/*.lark) -> clauses
         -> grounding (KB lexicon, the keyword roles of the clause's action class) -> goals
         -> the action class's refinement (homekb.dialog.actions: KB first, then questions)
         -> plan (subtasks with coordinates from the KB)

Everything is recorded as steps (ask / check / infer / act) and a transcript.

Before refinement, two things may need the user or the conversation:

* a word the KB does not have but is close to one it has ("the bottel of wine") is asked
  about ("Did you mean the bottle of wine?", question type ``did_you_mean``): yes goes on
  with the KB's word, no refuses saying which word is not known. Never a silent correction.
* a pronoun with nothing before it in the command ("Bring it to me") refers to the thing
  the conversation's last turn was about (``earlier``: the conversation's turns).

A sentence about people (taking, following, guiding or counting them) is refused saying
so (``homekb.lang.scope``), never with a suggestion to teach a name as an object.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from homekb.api import errors
from homekb.api.goals import Goal, Interpretation, Keyword, Referent
from homekb.api.questions import User
from homekb.api.steps import Step
from homekb.api.types import Entity
from homekb.dialog.actions import ACTIONS, Planner
from homekb.dialog.confirm import confirm_word
from homekb.api.plan import Subtask
from homekb.api.questions.english import be
from homekb.dialog.refine import Hyp, Refiner, TaskFailed
from homekb.kb.knowledge import KnowledgeBase
from homekb.lang import scope
from homekb.lang.answers import AnswerSyntaxError, parse_answer
from homekb.lang.commands import (Clause, CommandSyntaxError, Located, NounPhrase, ParsedCommand, parse_command,
                                  resolve_pronouns)
from homekb.lang.grounding import Grounder, GroundingError, UnknownUse, UnknownWord, WrongType

#: asks the user whether ``said`` meant ``suggestion``: True for yes
Confirm = Callable[[str, str], bool]


class CommandRefused(errors.InvalidArgument):
    """A sentence the robot does not understand, or whose words it cannot ground."""


def parse_goals(kb: KnowledgeBase, text: str, grounder: Grounder | None = None,
                confirm: Confirm | None = None, earlier: Sequence[Interpretation] = ()) -> list[Goal]:
    """The goals of a command, grounded, before refinement. Raises CommandRefused.

    ``confirm`` is asked about a word close to one the KB knows (without it the refusal
    says "Did you mean ...?"); ``earlier`` are the conversation's turns, for a pronoun
    with nothing before it in the command."""
    grounder = grounder or Grounder(kb)
    try:
        parsed = parse_command(text, open_pronouns=bool(earlier))
    except CommandSyntaxError as exc:
        raise CommandRefused(_refusal(text, str(exc), exc)) from None
    parsed = resolve_pronouns(parsed, keep_open=True)
    antecedents = _antecedents(earlier, grounder)
    goals = []
    for clause in _expand_them(parsed, antecedents):
        goals.append(_goal(grounder, clause, parsed, confirm, antecedents))
    return goals


def _refusal(text: str, message: str, exc: Exception | None = None) -> str:
    """The message for a sentence the robot cannot take: about people, said so plainly."""
    reason = scope.sentence_reason(text)
    return reason if reason is not None else message


def _antecedents(earlier: Sequence[Interpretation], grounder: Grounder) -> tuple[Referent, ...]:
    """What "it" / "them" may mean from the conversation's turns: the things the last turn
    that was about things acted on (its plan's objects), or else the things its goals
    named, or the thing a question was about ("Where is the remote?" / "Bring it to me")."""
    for turn in reversed(earlier):
        subject = getattr(turn.answer, "subject_entity", None)  # a question about the home
        if subject is not None:
            try:
                return (grounder.ground(NounPhrase(subject.label, "the"), "object"),)
            except GroundingError:
                continue  # a question about a place, not a thing
        objs: list[Entity] = []
        for sub in turn.plan:
            if sub.obj is not None and sub.obj.iri not in {o.iri for o in objs}:
                objs.append(sub.obj)
        if objs:
            return tuple(Referent(o.label, "individual", o, (o,), "object") for o in objs)
        refs = [g.object.referent for g in turn.goals if g.object is not None]
        if refs:
            return tuple(refs)
    return ()


def _settled_before(goals: list[Goal], earlier: Sequence[Interpretation], refiner: Refiner,
                    grounder: Grounder) -> None:
    """ "it" from an earlier sentence is where that sentence's plan found or put it, when the
    KB itself knows no place for it (only usual ones): "Find the book" / "the bedroom one" /
    "Bring it to me" does not ask "which shelf?" again. A place the KB knows (stated or
    seen since) is fresher, and is left to the search."""
    turn = next((t for t in reversed(earlier) if any(s.obj is not None for s in t.plan)), None)
    if turn is None:
        return
    where: dict[str, Subtask] = {}
    for sub in turn.plan:
        if sub.action in ("find", "place") and sub.obj is not None and sub.target is not None:
            where[sub.obj.iri] = sub
    for goal in goals:
        kw = goal.object
        if kw is None or kw.said not in _PRONOUNS or kw.referent.kind != "individual":
            continue
        sub = where.get(kw.referent.entity.iri)
        if sub is None or grounder.facts.of(kw.referent.entity).known:
            continue
        refiner.remember(kw.referent, Hyp(kw.referent.entity, sub.target, sub.room, "told"))
        refiner.record.add("check", f"I know where the {kw.referent.entity.label} "
                           f"{be(kw.referent.entity.label)} from before: the {sub.target.label}")


_PRONOUNS = frozenset({"it", "them", "this", "that", "these", "those"})


def _expand_them(parsed: ParsedCommand, antecedents: tuple[Referent, ...]) -> list[Clause]:
    """ "Bring them to me" after "Find the keys and the wallet": one clause per thing."""
    out: list[Clause] = []
    for clause in parsed.clauses:
        obj = clause.object
        if obj is not None and obj.pronoun and obj.text == "them" and len(antecedents) > 1:
            out.extend(dataclasses.replace(clause, object=dataclasses.replace(obj, text=f"them#{i}"))
                       for i in range(len(antecedents)))
        else:
            out.append(clause)
    return out


def _goal(grounder: Grounder, clause: Clause, parsed: ParsedCommand, confirm: Confirm | None,
          antecedents: tuple[Referent, ...]) -> Goal:
    roles = ACTIONS[clause.action].roles
    kws = {}
    earlier = False
    for slot in ("object", "source", "destination"):
        np: NounPhrase | None = getattr(clause, slot)
        if np is None:
            continue
        role = roles.get(slot, "location")
        if np.pronoun:  # nothing before it in this command: the conversation's last thing
            kws[slot] = Keyword(np.text.split("#")[0], _earlier_referent(np, antecedents, parsed.text))
            earlier = earlier or slot == "object"
            continue
        kws[slot] = Keyword(_said(np), _ground(grounder, np, role, parsed.text, confirm))
    return Goal(clause.action, clause.verb, clause.text, kws.get("object"), kws.get("source"),
                kws.get("destination"), pronoun=bool(clause.object and clause.object.pronoun and not earlier))


def _earlier_referent(np: NounPhrase, antecedents: tuple[Referent, ...], text: str) -> Referent:
    if not antecedents:
        raise CommandRefused(str(CommandSyntaxError(
            f"'{np.text}' has nothing to refer to: say which thing, for example \"take the cup\"",
            text=text, column=np.span[0] + 1, expected=["the name of a thing"], found=np.text)))
    if "#" in np.text:
        return antecedents[int(np.text.split("#")[1])]
    return antecedents[-1]


def _ground(grounder: Grounder, np: NounPhrase, role: str, text: str, confirm: Confirm | None) -> Referent:
    """Ground ``np``; a word the KB does not have but is close to one it has is asked about."""
    try:
        return grounder.ground(np, role)
    except UnknownWord as exc:
        said = text[np.span[0]:np.span[1]]
        first = not text[:np.span[0]].strip(" ,.!?").split()
        if exc.role == "object" and scope.is_person(exc.words, _said_words(said, exc.words), first,
                                                    article=np.determiner is not None):
            raise CommandRefused(scope.PEOPLE) from None
        suggestion = None if isinstance(exc, UnknownUse) else grounder.suggest(exc.words, exc.role)
        if suggestion is None:
            raise CommandRefused(_refusal(text, str(exc))) from None
        if confirm is None:
            known = str(exc).split(" You can teach me")[0]  # not "teach me" and "did you mean" at once
            raise CommandRefused(f"{known} Did you mean the {suggestion}?") from None
        if not confirm(exc.words, suggestion):
            raise CommandRefused(_not_meant(exc)) from None
        return _ground(grounder, _replace_words(np, exc.words, suggestion), role, text, confirm)
    except WrongType as exc:
        if role == "object" and scope.is_person(np.text):
            raise CommandRefused(scope.PEOPLE) from None
        raise CommandRefused(_refusal(text, str(exc))) from None
    except GroundingError as exc:
        raise CommandRefused(_refusal(text, str(exc))) from None


def _said_words(said: str, words: str) -> str:
    """The words of the phrase as typed (their case), without the determiner."""
    parts = said.split()
    n = len(words.split())
    return " ".join(parts[-n:]) if len(parts) >= n else said


def _not_meant(exc: UnknownWord) -> str:
    """ "No" to "Did you mean ...?": what the robot does not know, and nothing else."""
    return str(exc)


def _replace_words(np: NounPhrase, old: str, new: str) -> NounPhrase:
    """``np`` with the phrase whose words are ``old`` (itself or one it is located at) said as ``new``."""
    if np.text == old:
        return dataclasses.replace(np, text=new, use=None)
    if np.location is not None:
        inner = _replace_words(np.location.phrase, old, new)
        return dataclasses.replace(np, location=Located(np.location.preposition, inner))
    return np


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

    def run(self, text: str, user: User, earlier: Sequence[Interpretation] = ()) -> Interpretation:
        """Interpret ``text``, asking ``user`` when needed; ``earlier`` are the turns of the
        conversation before it (what "it" may mean). Never raises for bad input: a refused
        or failed command comes back with ok False and a message."""
        if earlier and _says_the_other_one(text):
            return self._the_other_one(text, user, earlier)
        return self._run(text, user, earlier)

    def _run(self, text: str, user: User, earlier: Sequence[Interpretation],
             excluded: frozenset[tuple[str, str]] = frozenset()) -> Interpretation:
        result = Interpretation(command=text)
        grounder = Grounder(self.kb)

        def confirm(said: str, suggestion: str) -> bool:
            return confirm_word(user, result.record, said, suggestion)

        try:
            result.goals = parse_goals(self.kb, text, grounder, confirm, earlier)
        except CommandRefused as exc:
            result.message = str(exc)
            return result
        refiner = Refiner(self.kb, user, result.record, self.policy, grounder, excluded=excluded)
        _settled_before(result.goals, earlier, refiner, grounder)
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
        result.message = "Done: " + "; ".join(dict.fromkeys(g.text for g in result.goals))
        return result

    def _the_other_one(self, text: str, user: User, earlier: Sequence[Interpretation]) -> Interpretation:
        """ "The other one" / "not that one" after a plan: the command before, planned again
        without what it chose (of two options, the remaining one; of more, the rest are
        asked about: an answer given then may be the one now rejected, so none is reused)."""
        chosen: frozenset[tuple[str, str]] = frozenset()
        for i in range(len(earlier) - 1, -1, -1):
            turn = earlier[i]
            if turn.kind != "command":
                continue
            chosen |= {(s.obj.iri, s.target.iri) for s in turn.plan
                       if s.action == "find" and s.obj is not None and s.target is not None}
            if not _says_the_other_one(turn.command) and chosen:
                break  # the command itself ("the other one" twice: neither of those)
        else:
            result = Interpretation(command=text)
            result.message = (f"'{text}' has nothing to refer to: I have not chosen anything yet. "
                              'Say which thing, for example "Bring me the book".')
            return result
        result = self._run(turn.command, user, earlier[:i], chosen)
        result.command = text
        result.record.steps.insert(0, Step("check", f'"{text}": not what I chose for "{turn.command}"'))
        return result


def _says_the_other_one(text: str) -> bool:
    """ "the other one", "no, not that one": an answer that rejects what was chosen without
    saying which is meant (the answer grammar's "other")."""
    try:
        return parse_answer(text, expects="thing").kind == "other"
    except AnswerSyntaxError:
        return False
