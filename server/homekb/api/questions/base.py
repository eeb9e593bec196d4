"""What every question type shares: the question as data, how options are said, what a
user who knows the truth knows, and what a question type is.

A question type (one module of this package each) is its label, the answer types its
questions expect, its templates (thesis Table 2.3) and how a user who knows the truth
answers it. The simulation and the tests use that last part (``homekb.testing.users``),
so a new question type brings its simulated answer along.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class Question:
    """A question to the user and what kind of answer it expects."""

    label: str
    text: str
    expects: str                         # property | thing | place | room | furniture
    options: tuple[str, ...] = ()
    about: str = ""                      # the object, as the robot says it

    def to_json(self) -> dict:
        return asdict(self)


def join_or(items: Sequence[str]) -> str:
    """ "a", "a or b", "a, b or c" """
    items = list(items)
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " or " + items[-1]


def restate(q: Question) -> Question:
    """The question again, saying which answers fit (when it has no options to spell out)."""
    return Question(q.label, q.text[:-1] + "? Please tell me a room or a piece of furniture.",
                    q.expects, q.options, q.about)


def numbered(q: Question) -> Question:
    """The question once more, its options by number ("1. the shelf in the bedroom; 2. ..."):
    the follow-up when the options said in words did not get an answer understood, so it
    differs from the question that failed. An answer "the second", "2nd" picks by number.
    Asked of a question that was numbered already, the words differ again (a follow-up
    never repeats the question that failed): the numbers to say, and "I don't know"."""
    opts = "; ".join(f"{i}. {o}" for i, o in enumerate(q.options, 1))
    if q.text.startswith(_NUMBERED):
        numbers = join_or([str(i) for i in range(1, len(q.options) + 1)])
        return Question(q.label, f"Please say just {numbers} (or that you don't know). Which do you mean: {opts}?",
                        q.expects, q.options, q.about)
    return Question(q.label, f"{_NUMBERED} Which do you mean: {opts}?", q.expects, q.options, q.about)


_NUMBERED = "Sorry, I did not get that; you can answer with a number."


@dataclass(frozen=True)
class Truth:
    """What a user who wants one object and knows the house knows about it: its ``label``
    and ``colour``, whether another object has the same label (``namesakes``), and where
    it is: ``relation`` ("on", "in") the ``place`` (a furniture's label; the room's when
    it lies in the room at no furniture: ``in_room``) in the ``room`` (a label)."""

    label: str
    colour: str | None
    namesakes: bool
    relation: str
    place: str
    room: str
    in_room: bool


def at_its_place(truth: Truth) -> str:
    """The furniture it is on or in ("on the sofa"); "I don't know" when it is at none."""
    if truth.in_room:
        return "I don't know"
    return f"{truth.relation} the {truth.place}"


@dataclass(frozen=True)
class QuestionType:
    """One kind of question: its ``label``, the answer types its questions may expect
    (``homekb.lang.answers.EXPECTS``), its main template ``ask``, and ``truthful``: what
    a user who knows the truth answers to one of its questions."""

    label: str
    expects: tuple[str, ...]
    ask: Callable[..., Question]
    truthful: Callable[[Question, Truth], str]
