"""A simulated user for command dialogs, who knows where everything really is.

The core never imports this: episodes, benchmarks and tests do, to answer the robot's
questions from the world file's ground truth without scripting each run's questions.
How each kind of question is answered is the question type's own
(``homekb.api.questions.<label>.truthful``); this user only says what it knows.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from homekb.api.questions import Question, Truth, truthful_answer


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
        return truthful_answer(question, self.truth())

    def truth(self) -> Truth:
        """What this user knows about the object they want, from the world file."""
        obj = self.world.get(self.target)
        place = self.world.ground_truth()[self.target]
        namesakes = any(o.label == obj.label and o.id != obj.id for o in self.world.objects)
        return Truth(label=obj.label, colour=obj.colour, namesakes=namesakes,
                     relation=place.relation, place=self.world.get(place.target).label,
                     room=self.world.get(place.room).label, in_room=place.target_is_room)
