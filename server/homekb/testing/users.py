"""A simulated user for command dialogs, who knows where everything really is.

The core never imports this: episodes, benchmarks and tests do, to answer the robot's
questions from the world file's ground truth without scripting each run's questions.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from homekb.api.questions import Question


@dataclass
class TruthfulUser:
    """A user who wants one object and knows where everything really is (the world file's
    ground truth): names it, says its colour, and answers "where" with the room first, as
    the thesis's subjects did ("In the kitchen"), then the furniture when asked for it."""

    world: object            # homekb.world.World
    target: str              # the id of the object the user wants
    asked: list[Question] = field(default_factory=list)

    def answer(self, question: Question) -> str | None:
        self.asked.append(question)
        obj = self.world.get(self.target)
        place = self.world.ground_truth()[self.target]
        room = self.world.get(place.room).label
        where = self.world.get(place.target).label
        if question.label == "class":
            namesakes = [o for o in self.world.objects if o.label == obj.label and o.id != obj.id]
            if namesakes and obj.colour:
                return f"the {obj.colour} one"
            return f"the {obj.label}"
        if question.label == "aspect":
            return obj.colour or "I don't know"
        if question.label == "options_pos" and not place.target_is_room \
                and any(o in (f"the {where}", f"the {where} in the {room}") for o in question.options):
            return f"{place.relation} the {where}"     # the true place is offered: name it
        if question.label in ("general_pos", "where_else", "options_pos") and question.expects != "furniture":
            if question.label == "options_pos" and not any(room in o for o in question.options) \
                    and not place.target_is_room:
                return f"{place.relation} the {where}"
            return f"in the {room}"
        if place.target_is_room:
            return "I don't know"
        return f"{place.relation} the {where}"
