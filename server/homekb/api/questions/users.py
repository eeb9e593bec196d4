"""Whoever answers the robot's questions: anything with ``answer(question) -> str | None``.

Here the users the core needs: a scripted list (``homekb say --answer``), answers by
label (episode files) and a person at a terminal. Simulated users who know the truth
live in ``homekb.testing``.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Protocol, TextIO

from homekb.api.questions.base import Question


class User(Protocol):
    """Whoever answers the robot's questions."""

    def answer(self, question: Question) -> str | None: ...


@dataclass
class ScriptedUser:
    """Answers in order (``homekb say --answer``); None when the script has run out."""

    answers: list[str] = field(default_factory=list)
    asked: list[Question] = field(default_factory=list)

    def answer(self, question: Question) -> str | None:
        self.asked.append(question)
        return self.answers.pop(0) if self.answers else None


@dataclass
class KeyedUser:
    """Answers by question label, each label's answers in order (episode files)."""

    by_label: dict[str, list[str]]

    def answer(self, question: Question) -> str | None:
        queue = self.by_label.get(question.label) or []
        return queue.pop(0) if queue else None


@dataclass
class TerminalUser:
    """Asks on a terminal: the question on ``out``, the answer from ``inp``."""

    inp: TextIO
    out: TextIO

    def answer(self, question: Question) -> str | None:
        self.out.write(f"robot: {question.text}\nyou: ")
        self.out.flush()
        line = self.inp.readline()
        return line.strip() if line else None


def scripted(answers: Iterable[str]) -> ScriptedUser:
    return ScriptedUser(list(answers))
