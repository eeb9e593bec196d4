"""where_else: "Do you know where I can find it?": asked by the robot that did not see the
object where it expected it (as the subject of thesis Table 2.5 was asked)."""

from __future__ import annotations

from homekb.api.questions.base import Question, QuestionType, Truth, at_its_place
from homekb.api.questions.english import them


def ask(about: str, said: str = "") -> Question:
    """``said``: what the robot says first ("I do not see the soda on the dining table.")."""
    text = f"Do you know where I can find {them(about)}?"
    return Question("where_else", f"{said} {text}" if said else text, "place", (), about)


def truthful(question: Question, truth: Truth) -> str:
    """The room, as for an open question."""
    if question.expects != "furniture":
        return f"in the {truth.room}"
    return at_its_place(truth)


TYPE = QuestionType("where_else", ("place",), ask, truthful)
