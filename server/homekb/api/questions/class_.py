"""class: "Which drink do you want?": which of several objects (thesis Table 2.3).

Also asks which of several places of one name a destination is ("Which shelf do you
mean: the shelf or the shelf?" when their rooms do not tell them apart).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from homekb.api.questions.base import Question, QuestionType, Truth, join_or


def ask(cls: str, options: Sequence[str] = ()) -> Question:
    text = f"Which {cls} do you want?"
    if options:
        text = f"Which {cls} do you want: {join_or(['the ' + o for o in options])}?"
    return Question("class", text, "thing", tuple(options), cls)


def ask_which_place(words: str, options: Sequence[str]) -> Question:
    """Which of the places called ``words`` is meant (a destination: a place is expected)."""
    q = ask(words, options)
    return replace(q, text=q.text.replace("do you want", "do you mean"), expects="place")


def truthful(question: Question, truth: Truth) -> str:
    """Its name; its colour when another object has the same name."""
    if truth.namesakes and truth.colour:
        return f"the {truth.colour} one"
    return f"the {truth.label}"


TYPE = QuestionType("class", ("thing", "place"), ask, truthful)
