"""The sentence set: what people say to the robot, in several houses, with what it should do.

Files ``tests/dialog/sentences/*.yaml`` hold the cases (their README says the format); the
test ``tests/dialog/test_sentence_set.py`` and ``bench/bench_sentences.py`` run them all.
Each case is said in a fresh conversation over its house's KB, its ``answers`` given in
order to the robot's questions, and judged by its kind's checker in ``CHECKERS``:

    right    the robot did or said what was expected
    refused  it declined a sentence it should have taken (wrong, but not silently)
    misread  it took the sentence as something else: a plan or answer for another goal,
             or a plan for a sentence it should have refused (the worst kind of wrong)
    wrong    any other miss (a refusal without the reason, a missing part of an answer)
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from homekb.api.goals import Goal, Interpretation
from homekb.api.questions import ScriptedUser
from homekb.dialog.conversation import Conversation
from homekb.kb.knowledge import KnowledgeBase
from homekb.paths import ROOT, WORLDS_DIR as WORLD_DIR
from homekb.testing.memory_checks import check_statement
from homekb.testing.question_checks import check_question
from homekb.testing.verdicts import Verdict

SENTENCE_DIR = ROOT / "tests" / "dialog" / "sentences"
KINDS = ("command", "question", "answer", "statement", "out_of_scope")


@dataclass(frozen=True)
class Case:
    """One thing said (or several in a row: a conversation, judged on the last)."""

    house: str
    kind: str
    say: tuple[str, ...]
    answers: tuple[str, ...]
    expect: dict
    where: str  # file and case number, for messages

    @property
    def text(self) -> str:
        return " / ".join(self.say)


Checker = Callable[[Case, Interpretation], Verdict]


def load_cases(directory: Path = SENTENCE_DIR) -> list[Case]:
    """Every case of every file, in file order. Raises ValueError naming the file and case
    for a malformed one."""
    cases = []
    for path in sorted(directory.glob("*.yaml")):
        doc = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
        house = doc.get("house")
        if not house or not (WORLD_DIR / f"{house}.yaml").exists():
            raise ValueError(f"{path.name}: 'house' must name a world in kb/worlds, not {house!r}")
        for i, raw in enumerate(doc.get("cases") or [], 1):
            where = f"{path.name} case {i}"
            kind = raw.get("kind", doc.get("kind"))
            if kind not in KINDS:
                raise ValueError(f"{where}: kind {kind!r} is not one of {', '.join(KINDS)}")
            say = raw.get("say")
            say = (say,) if isinstance(say, str) else tuple(say or ())
            if not say or not all(isinstance(s, str) and s.strip() for s in say):
                raise ValueError(f"{where}: 'say' must be a sentence or a list of them")
            answers = tuple(str(a) for a in raw.get("answers") or ())
            cases.append(Case(house, kind, say, answers, dict(raw.get("expect") or {}), where))
    return cases


def local(iri: str | None) -> str | None:
    """An IRI's local name (the world file's id for the house's things)."""
    if iri is None:
        return None
    return iri.rsplit("#", 1)[-1].rsplit("/", 1)[-1]


# ---------------------------------------------------------------- checkers

def _goal_errors(goal: Goal, want: dict) -> list[str]:
    errs = []
    if goal.action != want.get("action"):
        errs.append(f"action {goal.action} (expected {want.get('action')})")
    for slot in ("object", "source", "destination"):
        kw = getattr(goal, slot)
        got = local(kw.referent.entity.iri) if kw is not None else None
        if got != want.get(slot):
            errs.append(f"{slot} {got} (expected {want.get(slot)})")
    return errs


def _plan_objects(result: Interpretation) -> list[str]:
    seen: list[str] = []
    for sub in result.plan:
        name = local(sub.obj.iri) if sub.obj is not None else None
        if name and name not in seen:
            seen.append(name)
    return seen


def _plan_places(result: Interpretation) -> list[str]:
    """Where the plan looks for things, in order (the targets of its finds)."""
    return [local(s.target.iri) for s in result.plan if s.action == "find" and s.target is not None]


def check_command(case: Case, result: Interpretation) -> Verdict:
    """``expect``: ``goals`` (each: action and the slots it has, object / source /
    destination, as world ids or class local names; a slot not given must be empty),
    ``objects`` (the objects the plan acts on, in order), ``places`` (where its finds
    look, in order: the answer "the bedroom one" must send it to the bedroom's shelf),
    ``ok`` (default true)."""
    want_ok = case.expect.get("ok", True)
    if want_ok and not result.ok and not result.goals:
        return Verdict("refused", result.message)
    if "goals" in case.expect:
        wanted = case.expect["goals"]
        if len(result.goals) != len(wanted):
            return Verdict("misread" if result.goals else "refused",
                           f"{len(result.goals)} goals (expected {len(wanted)}): {result.message}")
        for i, (goal, want) in enumerate(zip(result.goals, wanted), 1):
            errs = _goal_errors(goal, want)
            if errs:
                return Verdict("misread", f"goal {i}: " + "; ".join(errs))
    if "objects" in case.expect and _plan_objects(result) != list(case.expect["objects"]):
        return Verdict("misread" if result.plan else "wrong",
                       f"plan acts on {_plan_objects(result)} (expected {case.expect['objects']})")
    if "places" in case.expect and _plan_places(result) != list(case.expect["places"]):
        return Verdict("misread" if result.plan else "wrong",
                       f"plan looks at {_plan_places(result)} (expected {case.expect['places']})")
    if result.ok != want_ok:
        return Verdict("wrong", f"ok {result.ok} (expected {want_ok}): {result.message}")
    return Verdict("right")


def check_refusal(case: Case, result: Interpretation) -> Verdict:
    """``expect``: ``says`` (words the refusal must contain, any case) and ``never``
    (words it must not: "learn" for a person's name). A plan or answer is a misread."""
    if result.ok or result.plan:
        return Verdict("misread", f"taken as {result.kind}: {result.message}")
    message = result.message.lower()
    missing = [w for w in case.expect.get("says", ()) if w.lower() not in message]
    present = [w for w in case.expect.get("never", ()) if w.lower() in message]
    if missing or present:
        return Verdict("wrong", (f"missing {missing} " if missing else "")
                       + (f"has {present} " if present else "") + f"in: {result.message}")
    return Verdict("right")


#: kind -> checker (command: the goals; answer: the plan after the user's answers)
CHECKERS: dict[str, Checker] = {
    "command": check_command,
    "answer": check_command,
    "out_of_scope": check_refusal,
    "question": lambda case, result: Verdict(*check_question(case, result)),
    "statement": check_statement,
}


# ---------------------------------------------------------------- running

@dataclass
class Outcome:
    case: Case
    verdict: Verdict
    result: Interpretation | None = None
    seconds: float = 0.0
    round: int = 0


@dataclass
class Tally:
    """Right / refused / misread / wrong per kind."""

    counts: dict[str, dict[str, int]] = field(default_factory=dict)

    def add(self, outcome: Outcome) -> None:
        per = self.counts.setdefault(outcome.case.kind, {"right": 0, "refused": 0, "misread": 0, "wrong": 0})
        per[outcome.verdict.status] += 1


def run_cases(cases: list[Case], data_root: Path, rounds: int = 1) -> Iterator[Outcome]:
    """Say every case, house by house (one KB each, under ``data_root``), each case in a
    fresh conversation, ``rounds`` times over on the same KB (the outcome says which
    round: the first meets tables as the KB opened them, a later one tables the earlier
    rounds filled, as on a robot that has been talked to). A kind with no checker yet is
    judged wrong, not skipped."""
    by_house: dict[str, list[Case]] = {}
    for case in cases:
        by_house.setdefault(case.house, []).append(case)
    for house, group in by_house.items():
        with KnowledgeBase(data_root / house, world=WORLD_DIR / f"{house}.yaml") as kb:
            for rnd in range(rounds):
                for case in group:
                    checker = CHECKERS.get(case.kind)
                    conversation = Conversation(kb)
                    user = ScriptedUser(list(case.answers))
                    start = time.perf_counter()
                    for text in case.say:
                        result = conversation.say(text, user)
                    seconds = time.perf_counter() - start
                    verdict = (checker(case, result) if checker is not None
                               else Verdict("wrong", f"no checker for kind {case.kind!r}"))
                    yield Outcome(case, verdict, result, seconds, rnd)


__all__ = ["CHECKERS", "Case", "Checker", "KINDS", "Outcome", "SENTENCE_DIR", "Tally", "Verdict",
           "check_command", "check_refusal", "load_cases", "local", "run_cases"]
