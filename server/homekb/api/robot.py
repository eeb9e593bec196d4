"""The robot's whole API: the knowledge methods, and commands and learning on top.

:class:`RobotAPI` is what the simulation and any other client of the brain use. Two things
implement it: the gRPC client (``homekb.rpc.client.HomekbClient``, over a running server) and
the in-process brain (``homekb.brain.Brain``, over an open KnowledgeBase). Code written
against it does not care where the KB runs.

A question's answerer is a ``User`` (anything with ``answer(question)``) or a plain function
of the question; ``answers`` gives the answers in order instead.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol, runtime_checkable

from homekb.api.goals import Goal, Interpretation
from homekb.api.learned import LearnReport
from homekb.api.protocol import KnowledgeAPI
from homekb.api.questions import Question, ScriptedUser, User

Answerer = User | Callable[[Question], "str | None"]


@dataclass
class _CallbackUser:
    """A function of the question, as a User."""

    fn: Callable[[Question], str | None]

    def answer(self, question: Question) -> str | None:
        return self.fn(question)


def as_user(user: Answerer | None, answers: Sequence[str] | None) -> User:
    """The one User behind ``user=`` or ``answers=`` (not both; neither: no answers at all)."""
    if user is not None and answers is not None:
        raise TypeError("give answers or user, not both")
    if user is None:
        return ScriptedUser(list(answers or []))
    return user if hasattr(user, "answer") else _CallbackUser(user)  # type: ignore[arg-type]


@runtime_checkable
class RobotAPI(KnowledgeAPI, Protocol):
    """Every knowledge method, plus giving the robot a command and teaching it an object."""

    def say(self, text: str, *, answers: Sequence[str] | None = None, user: Answerer | None = None,
            policy: str = "best", plan_acts: bool = True) -> Interpretation:
        """Interpret a command, asking ``user`` (or taking ``answers`` in order) when the KB
        cannot decide; ``policy`` "best" or "fixed" (the thesis's); ``plan_acts`` False leaves
        the act steps to whoever executes the plan (the simulation records the real ones)."""
        ...

    def parse(self, text: str) -> list[Goal]:
        """The goals of a command, grounded, before refinement."""
        ...

    def learn(self, name: str, image: str | Path | bytes, *, where: str | None = None,
              answers: Sequence[str] | None = None, user: Answerer | None = None,
              images_per_query: int = 0, ask: str = "close") -> LearnReport:
        """Learn a new object from its name and a picture (0 images per query: the default,
        10); ``ask``: "close", "always" or "never" (when to ask the sense question)."""
        ...


__all__ = ["Answerer", "RobotAPI", "as_user"]
