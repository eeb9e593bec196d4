"""options_pos: "Is it on the shelf in the living room or in the bedroom?": a choice of
the places the KB knows (thesis Table 2.3).

Also asks which of several destinations of one name is meant ("Which shelf do you mean:
the one in the bedroom or the one in the living room?").
"""

from __future__ import annotations

from collections.abc import Sequence

from homekb.api.questions.base import Question, QuestionType, Truth, at_its_place, join_or
from homekb.api.questions.english import be, it


def ask(places: Sequence[tuple[str, str]], about: str) -> Question:
    """places: (furniture label, room label). One furniture kind: "Is it on the shelf in the
    living room or in the bedroom?"; several in one room: "Is it on the fridge or the kitchen
    table in the kitchen?"; else "Is it on the desk in the bedroom or the sofa in ..."."""
    subject = f"{be(about).capitalize()} {it(about)}"  # "Is it", "Are they" (the keys)
    furnitures = {f for f, _ in places}
    if len(furnitures) == 1:
        (f,) = furnitures
        rooms = [r for _, r in places]
        text = f"{subject} on the {f} " + join_or([f"in the {r}" for r in rooms]) + "?"
        return Question("options_pos", text, "room", tuple(rooms), about)
    rooms = {r for _, r in places}
    if len(rooms) == 1:  # one room (the user may have just said it): name the furniture only
        (r,) = rooms
        opts = [f"the {f}" for f, _ in places]
        return Question("options_pos", f"{subject} on " + join_or(opts) + f" in the {r}?", "furniture",
                        tuple(opts), about)
    opts = [f"the {f} in the {r}" for f, r in places]
    return Question("options_pos", f"{subject} on " + join_or(opts) + "?", "place", tuple(opts), about)


def ask_which_place(words: str, rooms: Sequence[str], about: str) -> Question:
    """Which of the places called ``words``, one in each of ``rooms``, is meant."""
    return Question("options_pos", f"Which {words} do you mean: "
                    + join_or([f"the one in the {r}" for r in rooms]) + "?",
                    "place", tuple(f"the {words} in the {r}" for r in rooms), about)


def truthful(question: Question, truth: Truth) -> str:
    """The true place when it is offered; else the room, or the furniture when the options
    do not name its room."""
    if not truth.in_room and any(o in (f"the {truth.place}", f"the {truth.place} in the {truth.room}")
                                 for o in question.options):
        return f"{truth.relation} the {truth.place}"     # the true place is offered: name it
    if question.expects != "furniture":
        if not any(truth.room in o for o in question.options) and not truth.in_room:
            return f"{truth.relation} the {truth.place}"
        return f"in the {truth.room}"
    return at_its_place(truth)


TYPE = QuestionType("options_pos", ("room", "furniture", "place"), ask, truthful)
