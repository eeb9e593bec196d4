"""The robot's answer to a question about the home, as data that crosses every boundary.

A question ("Where is the book?", "How many cups are in the kitchen?") is answered from
the KB in words (``HomeAnswer.text``) and as data: one ``AnswerItem`` per thing the
answer is about, each saying how the robot knows what it says (``status``):

    known    a stated or observed fact ("the soda is on the sideboard")
    default  believed from a default-location rule of the thing's class ("books are
             usually on a bookshelf"), not seen or told
    unknown  the KB has nothing to say (no place known, a word it does not know)

so a caller (a client, the sentence-set checker, a test) can tell a fact from a belief
without reading the sentence. The dialog layer fills it (``homekb.dialog.home_questions``);
the gRPC layer carries it (``homekb.rpc.protoconv``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from homekb.api.types import Entity

#: the kinds of question, as ``HomeAnswer.kind`` names them
KINDS = ("where", "usual_place", "contents", "exists", "count", "definition", "why")
#: how the robot knows an item
STATUSES = ("known", "default", "unknown")


def _entity_json(e: Entity | None) -> dict | None:
    return None if e is None else {"iri": e.iri, "name": e.name, "label": e.label}


def _entity_from(d: dict | None) -> Entity | None:
    return None if not d else Entity(d["iri"], d["name"], d["label"])


@dataclass(frozen=True)
class AnswerItem:
    """One thing the answer says: ``entity`` is (or may be) at ``place`` (in ``room``) by
    ``relation`` (isOn / isInside / locatedIn / a class axiom's property), known or believed
    by default; or a class (``entity``) with the chain of classes above it and its gloss.
    ``count`` is how many things the item stands for (a count, an existence answer).
    ``because`` is what the belief rests on: the class axiom's filler for a default, the
    fact or the user's answer for a choice the robot made."""

    entity: Entity | None = None
    place: Entity | None = None
    room: Entity | None = None
    relation: str = ""
    status: str = "known"
    count: int = 0
    because: str = ""
    classes: tuple[Entity, ...] = ()
    gloss: str = ""

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise ValueError(f"status must be one of {STATUSES}, not {self.status!r}")

    def to_json(self) -> dict:
        return {"entity": _entity_json(self.entity), "place": _entity_json(self.place),
                "room": _entity_json(self.room), "relation": self.relation, "status": self.status,
                "count": self.count, "because": self.because,
                "classes": [_entity_json(c) for c in self.classes], "gloss": self.gloss}

    @classmethod
    def from_json(cls, d: dict) -> AnswerItem:
        return cls(entity=_entity_from(d.get("entity")), place=_entity_from(d.get("place")),
                   room=_entity_from(d.get("room")), relation=d.get("relation", ""),
                   status=d.get("status", "known"), count=int(d.get("count", 0)),
                   because=d.get("because", ""),
                   classes=tuple(_entity_from(c) for c in d.get("classes", ()) if c),
                   gloss=d.get("gloss", ""))


@dataclass(frozen=True)
class HomeAnswer:
    """A question's answer: its ``kind`` (one of ``KINDS``), the ``subject`` as said ("the
    book", "cups"), what it was grounded to (``subject_entity``: an individual or a class;
    None for a word the KB does not know), where it was asked about (``place``: "in the
    kitchen"), the ``items``, the total ``count`` (exists / count), and the ``text`` the
    robot says."""

    kind: str
    subject: str
    text: str
    items: tuple[AnswerItem, ...] = field(default_factory=tuple)
    subject_entity: Entity | None = None
    place: Entity | None = None
    count: int = 0

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, not {self.kind!r}")

    @property
    def known(self) -> bool:
        """Whether anything in the answer is a fact or a belief (not all unknown)."""
        return any(i.status != "unknown" for i in self.items)

    def to_json(self) -> dict:
        return {"kind": self.kind, "subject": self.subject, "text": self.text,
                "subject_entity": _entity_json(self.subject_entity), "place": _entity_json(self.place),
                "count": self.count, "items": [i.to_json() for i in self.items]}

    @classmethod
    def from_json(cls, d: dict) -> HomeAnswer:
        return cls(kind=d["kind"], subject=d.get("subject", ""), text=d.get("text", ""),
                   items=tuple(AnswerItem.from_json(i) for i in d.get("items", ())),
                   subject_entity=_entity_from(d.get("subject_entity")), place=_entity_from(d.get("place")),
                   count=int(d.get("count", 0)))


__all__ = ["AnswerItem", "HomeAnswer", "KINDS", "STATUSES"]
