"""Questions the robot asks (thesis Table 2.3) and the users who answer them.

A question has a label (aspect, class, general_pos, options_pos, specific_pos,
or where_else when the robot did not see the object where it expected), its
text filled with KB concepts, the type of answer it expects, and the options it
offers. Users are anything with ``answer(question) -> str | None``: a scripted
list, a terminal, or (in the simulation) a truthful user.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Protocol, TextIO

LABELS = ("aspect", "class", "general_pos", "options_pos", "specific_pos", "where_else")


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


def ask_aspect(prop: str, about: str, options: Sequence[str] = ()) -> Question:
    text = f"What {prop} is it?"
    if options:
        text = f"What {prop} is {about}: {join_or(options)}?"
    return Question("aspect", text, "property", tuple(options), about)


def ask_class(cls: str, options: Sequence[str] = ()) -> Question:
    text = f"Which {cls} do you want?"
    if options:
        text = f"Which {cls} do you want: {join_or(['the ' + o for o in options])}?"
    return Question("class", text, "thing", tuple(options), cls)


def ask_general_pos(about: str) -> Question:
    return Question("general_pos", f"Where can I find {about}?", "place", (), about)


def ask_options_pos(places: Sequence[tuple[str, str]], about: str) -> Question:
    """places: (furniture label, room label). One furniture kind: "Is it on the shelf in the
    living room or in the bedroom?"; several in one room: "Is it on the fridge or the kitchen
    table in the kitchen?"; else "Is it on the desk in the bedroom or the sofa in ..."."""
    furnitures = {f for f, _ in places}
    if len(furnitures) == 1:
        (f,) = furnitures
        rooms = [r for _, r in places]
        text = f"Is it on the {f} " + join_or([f"in the {r}" for r in rooms]) + "?"
        return Question("options_pos", text, "room", tuple(rooms), about)
    rooms = {r for _, r in places}
    if len(rooms) == 1:  # one room (the user may have just said it): name the furniture only
        (r,) = rooms
        opts = [f"the {f}" for f, _ in places]
        return Question("options_pos", "Is it on " + join_or(opts) + f" in the {r}?", "furniture",
                        tuple(opts), about)
    opts = [f"the {f} in the {r}" for f, r in places]
    return Question("options_pos", "Is it on " + join_or(opts) + "?", "place", tuple(opts), about)


def ask_specific_pos(about: str, room: str | None = None, options: Sequence[str] = ()) -> Question:
    where = f" in the {room}" if room else ""
    text = f"In which piece of furniture{where} can I find {about}?"
    if options:
        text = text[:-1] + ": " + join_or(["the " + o for o in options]) + "?"
    return Question("specific_pos", text, "furniture", tuple(options), about)


def ask_where_else(about: str) -> Question:
    return Question("where_else", "Do you know where I can find it?", "place", (), about)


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


