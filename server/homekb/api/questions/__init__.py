"""Questions the robot asks (thesis Table 2.3) and the users who answer them.

A question has a label (aspect, class, general_pos, options_pos, specific_pos,
did_you_mean for a word close to one the KB knows, where_else when the robot did not
see the object where it expected, or memory_conflict when what a user said and what the
robot saw disagree), its text filled
with KB concepts, the type of answer it expects, and the options it offers. Each
question type is one module of this package (its templates, the answer types it
expects, how a truthful simulated user answers it) and one entry of ``TYPES``. Users
are anything with ``answer(question) -> str | None``: a scripted list, a terminal, or
(in the simulation) a truthful user.
"""

from __future__ import annotations

from homekb.api.questions import (aspect, class_, did_you_mean, general_pos, memory_conflict, options_pos, specific_pos,
                                  where_else)
from homekb.api.questions.base import Question, QuestionType, Truth, at_its_place, join_or, numbered, restate
from homekb.api.questions.users import KeyedUser, ScriptedUser, TerminalUser, User, scripted

__all__ = [
    "TYPES", "LABELS", "Question", "QuestionType", "Truth", "join_or", "numbered", "restate", "truthful_answer",
    "ask_aspect", "ask_class", "ask_did_you_mean", "ask_general_pos", "ask_options_pos", "ask_specific_pos",
    "ask_where_else", "User", "ScriptedUser", "KeyedUser", "TerminalUser", "scripted",
]

TYPES: dict[str, QuestionType] = {t.label: t for t in (
    aspect.TYPE, class_.TYPE, did_you_mean.TYPE, general_pos.TYPE, options_pos.TYPE, specific_pos.TYPE, where_else.TYPE,
    memory_conflict.TYPE,
)}
"""Every question type of a command dialog, by label."""

LABELS = tuple(label for label in TYPES if label != "did_you_mean")
"""The labels of thesis Table 2.3's types, where_else and memory_conflict (issue 16), in table
order (what an episode file's answers are keyed by); did_you_mean, asked about a word before any of them, is in
``TYPES`` but not here."""

ask_aspect = aspect.ask
ask_class = class_.ask
ask_did_you_mean = did_you_mean.ask
ask_general_pos = general_pos.ask
ask_options_pos = options_pos.ask
ask_specific_pos = specific_pos.ask
ask_where_else = where_else.ask


def truthful_answer(question: Question, truth: Truth) -> str:
    """What a user who knows ``truth`` answers: the question type's own answer (for a label
    of no type here, the furniture it is at)."""
    kind = TYPES.get(question.label)
    return kind.truthful(question, truth) if kind else at_its_place(truth)
