"""did_you_mean: "Did you mean the bottle of wine?": a word the KB does not have, close to
one it has (a misspelling, a near miss).

Asked before the robot acts on the nearer name, never instead of asking: "yes" goes on
with the KB's word, "no" refuses saying which word the robot does not know. The one
option is the KB's name (``homekb.lang.grounding.Grounder.suggest``).
"""

from __future__ import annotations

from homekb.api.questions.base import Question, QuestionType, Truth


def ask(said: str, suggestion: str) -> Question:
    """``said``: the words as the user said them; ``suggestion``: the KB's name."""
    return Question("did_you_mean", f"Did you mean the {suggestion}?", "yes_no", (suggestion,), said)


def truthful(question: Question, truth: Truth) -> str:
    """Yes when the suggestion is the object's name."""
    return "yes" if question.options and question.options[0] == truth.label.lower() else "no"


TYPE = QuestionType("did_you_mean", ("yes_no",), ask, truthful)
