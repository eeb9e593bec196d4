"""general_pos: "Where can I find the rubik's cube?": an open question (thesis Table 2.3).

Asked when the KB knows no place, or too many to offer.
"""

from __future__ import annotations

from homekb.api.questions.base import Question, QuestionType, Truth, at_its_place


def ask(about: str) -> Question:
    return Question("general_pos", f"Where can I find {about}?", "place", (), about)


def truthful(question: Question, truth: Truth) -> str:
    """The room first, as the thesis's subjects did ("In the kitchen")."""
    if question.expects != "furniture":
        return f"in the {truth.room}"
    return at_its_place(truth)


TYPE = QuestionType("general_pos", ("place",), ask, truthful)
