"""specific_pos: "In which piece of furniture in the living room can I find a toy?": the
furniture, once the room is known (thesis Table 2.3)."""

from __future__ import annotations

from collections.abc import Sequence

from homekb.api.questions.base import Question, QuestionType, Truth, at_its_place, join_or


def ask(about: str, room: str | None = None, options: Sequence[str] = ()) -> Question:
    where = f" in the {room}" if room else ""
    text = f"In which piece of furniture{where} can I find {about}?"
    if options:
        text = text[:-1] + ": " + join_or(["the " + o for o in options]) + "?"
    return Question("specific_pos", text, "furniture", tuple(options), about)


def truthful(question: Question, truth: Truth) -> str:
    """The furniture it is at."""
    return at_its_place(truth)


TYPE = QuestionType("specific_pos", ("furniture",), ask, truthful)
