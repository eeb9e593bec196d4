"""aspect: "What colour is it?": a property that tells the objects apart (thesis Table 2.3).

Asked when several objects fit and their colours differ; restated with the colours as
options when the answer did not fit.
"""

from __future__ import annotations

from collections.abc import Sequence

from homekb.api.questions.base import Question, QuestionType, Truth, join_or
from homekb.api.questions.english import be, it


def ask(prop: str, about: str, options: Sequence[str] = ()) -> Question:
    text = f"What {prop} {be(about)} {it(about)}?"
    if options:
        text = f"What {prop} {be(about)} {about}: {join_or(options)}?"
    return Question("aspect", text, "property", tuple(options), about)


def truthful(question: Question, truth: Truth) -> str:
    """Its colour."""
    return truth.colour or "I don't know"


TYPE = QuestionType("aspect", ("property",), ask, truthful)
