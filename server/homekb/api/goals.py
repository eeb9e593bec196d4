"""What the robot made of a command, as data that crosses every boundary.

A phrase's ``Referent`` (what it denotes in the KB), a goal's ``Keyword`` and ``Goal``, and
the whole ``Interpretation`` (goals, plan, steps, dialog) are plain dataclasses: the
interpreter makes them, the gRPC layer sends them, the client and the simulation read them.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from homekb.api.plan import Subtask
from homekb.api.questions import english
from homekb.api.steps import Record
from homekb.api.types import Entity


@dataclass(frozen=True)
class Referent:
    """What a phrase denotes: one individual, or a class and the individuals it covers."""

    words: str                       # as said: "bottle of water"
    kind: str                        # "individual" | "class"
    entity: Entity                   # the individual, or the class
    members: tuple[Entity, ...]      # the individuals it may mean (one for an individual)
    role: str                        # object | furniture | room | location
    located: Referent | None = None  # "the shelf in the bedroom": the bedroom
    definite: bool = True

    @property
    def unique(self) -> bool:
        return len(self.members) == 1

    def describe(self) -> str:
        """How the robot says it: "the bottle of water", "a drink"."""
        if self.kind == "individual" or self.definite:
            return f"the {self.words}"
        return english.a(self.words)  # "a drink", "an apple", "some milk", "some keys"


@dataclass(frozen=True)
class Keyword:
    """A keyword of a goal: the words as said and what they were grounded to."""

    said: str
    referent: Referent

    def to_json(self) -> dict:
        r = self.referent
        return {"said": self.said, "kind": r.kind,
                "grounded": {"iri": r.entity.iri, "label": r.entity.label},
                "candidates": [{"iri": m.iri, "label": m.label} for m in r.members]}


@dataclass(frozen=True)
class Goal:
    """One clause as a goal: the action class and its keywords."""

    action: str
    verb: str
    text: str
    object: Keyword | None = None
    source: Keyword | None = None
    destination: Keyword | None = None
    pronoun: bool = False

    def to_json(self) -> dict:
        return {"action": self.action, "verb": self.verb, "text": self.text,
                "object": self.object.to_json() if self.object else None,
                "source": self.source.to_json() if self.source else None,
                "destination": self.destination.to_json() if self.destination else None}


@dataclass
class Interpretation:
    """What the robot made of a command: goals, the plan, the steps and the dialog."""

    command: str
    goals: list[Goal] = field(default_factory=list)
    plan: list[Subtask] = field(default_factory=list)
    record: Record = field(default_factory=Record)
    ok: bool = False
    message: str = ""
    chosen: list[dict] = field(default_factory=list)
    #: which reader of the conversation took the sentence: command | question | statement
    kind: str = "command"
    #: for a question about the home, the answer as data (a HomeAnswer; None otherwise)
    answer: object | None = None

    def to_json(self) -> dict:
        return {"command": self.command, "kind": self.kind, "ok": self.ok, "message": self.message,
                **({"answer": self.answer.to_json()} if self.answer is not None else {}),
                "goals": [g.to_json() for g in self.goals],
                "chosen": self.chosen,
                "plan": [s.to_json() for s in self.plan],
                **self.record.to_json()}
