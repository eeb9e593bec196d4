"""The typed values the knowledge API takes and returns.

Everything that crosses the boundary out of the knowledge base is one of these
dataclasses, never a raw Prolog term or a string to parse: the facade builds them
from the reasoner's JSON, the gRPC client from the wire messages, and both hand
out the very same values.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

XSD = "http://www.w3.org/2001/XMLSchema#"


@dataclass(frozen=True)
class Entity:
    """A class, individual, property or datatype: its IRI, local name and label."""

    iri: str
    name: str
    label: str

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Entity:
        return cls(iri=d["iri"], name=str(d["name"]), label=str(d["label"]))

    def __str__(self) -> str:
        return self.label


@dataclass(frozen=True)
class LiteralValue:
    """A data value: lexical form, datatype IRI (or None) and language tag (or None)."""

    value: str
    datatype: str | None = None
    lang: str | None = None

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> LiteralValue:
        return cls(value=str(d["literal"]), datatype=d.get("datatype"), lang=d.get("lang"))

    @classmethod
    def of(cls, value: object) -> LiteralValue | None:
        """The literal a write's object stands for: a LiteralValue as it is, a Python bool,
        int or float as its xsd value; None for anything else (a name, written as an entity)."""
        if isinstance(value, LiteralValue):
            return value
        if isinstance(value, bool):
            return cls("true" if value else "false", "xsd:boolean")
        if isinstance(value, int):
            return cls(str(value), "xsd:integer")
        if isinstance(value, float):
            return cls(repr(value), "xsd:double")
        return None

    def to_python(self) -> bool | int | float | str:
        """The value as a Python bool, int, float or str, by its datatype."""
        dt = (self.datatype or "").removeprefix(XSD)
        if dt == "boolean":
            return self.value in ("true", "1")
        if dt in ("integer", "int", "long", "short", "byte", "nonNegativeInteger", "positiveInteger"):
            return int(self.value)
        if dt in ("double", "float", "decimal"):
            return float(self.value)
        return self.value

    def __str__(self) -> str:
        return self.value


Value = Entity | LiteralValue


def value_from_json(d: dict[str, Any]) -> Value:
    """An entity or a literal, from the API's JSON."""
    return LiteralValue.from_json(d) if "literal" in d else Entity.from_json(d)


#: the object of a fact to write: a name (``pre:local``, ``<IRI>``, a label) or a literal,
#: given as a LiteralValue or as a Python bool / int / float (typed xsd:boolean, integer, double)
FactObject = str | LiteralValue | bool | int | float

#: a fact to write: (subject, predicate, object); subject and predicate are names
FactTriple = tuple[str, str, FactObject]


@dataclass(frozen=True)
class Triple:
    """A stated triple named in a consistency report; the object is an IRI or a literal."""

    s: str
    p: str
    o: str | LiteralValue

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Triple:
        o = d["o"]
        return cls(s=d["s"], p=d["p"], o=LiteralValue.from_json(o) if isinstance(o, dict) else o)


@dataclass(frozen=True)
class Violation:
    """One broken rule: which rule, a sentence for a person, and the triples that break it."""

    rule: str
    message: str
    triples: tuple[Triple, ...]

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Violation:
        return cls(rule=d["rule"], message=d["message"],
                   triples=tuple(Triple.from_json(t) for t in d["triples"]))


@dataclass(frozen=True)
class DLAnswer:
    """The answer to a DL query: what was asked and the entities found."""

    query: str
    kind: str  # instances | subclasses | superclasses | equivalent
    direct: bool
    results: tuple[Entity, ...]
    #: with a page asked for (``limit``): how many answers there are in all, and where the
    #: page starts; without one, ``total`` is None and ``results`` is the whole answer
    total: int | None = None
    offset: int = 0

    def to_json(self) -> dict[str, Any]:
        out = {"query": self.query, "kind": self.kind, "direct": self.direct,
               "results": [asdict(e) for e in self.results]}
        if self.total is not None:
            out.update(total=self.total, offset=self.offset)
        return out


@dataclass(frozen=True)
class QueryAnswer:
    """The answer to a query of the KnowRob-style language: its variables (first appearance
    order, ``_``-prefixed left out), one row of values per solution in that order, and
    whether rows were left out past the limit."""

    vars: tuple[str, ...]
    rows: tuple[tuple[Value, ...], ...]
    truncated: bool = False

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> QueryAnswer:
        return cls(vars=tuple(str(v) for v in d["vars"]),
                   rows=tuple(tuple(_query_value(v) for v in row) for row in d["rows"]),
                   truncated=bool(d.get("truncated", False)))

    def bindings(self) -> list[dict[str, Value]]:
        """The rows as ``{variable: value}``, one per solution."""
        return [dict(zip(self.vars, row)) for row in self.rows]

    def to_json(self) -> dict[str, Any]:
        return {"vars": list(self.vars), "truncated": self.truncated,
                "rows": [[{"literal": asdict(v)} if isinstance(v, LiteralValue) else asdict(v) for v in row]
                         for row in self.rows]}


def _query_value(d: dict[str, Any]) -> Value:
    """A query answer's value: an entity, or ``{"literal": {"value", "datatype", "lang"}}``."""
    lit = d.get("literal")
    if isinstance(lit, dict):
        return LiteralValue(value=str(lit["value"]), datatype=lit.get("datatype"), lang=lit.get("lang"))
    return value_from_json(d)


@dataclass(frozen=True)
class PlaceCandidate:
    """A place where an object usually is, the room it is in, and the class axiom's filler."""

    place: Entity
    room: Entity | None
    because: Entity | None


@dataclass(frozen=True)
class Place:
    """A piece of furniture or a room, as the robot names it to a person: a place an answer
    to "where?" names, a room's furniture, where the KB believes an object is."""

    iri: str
    label: str
    is_room: bool
    room_label: str | None = None  # the room a piece of furniture is in (None for a room)

    def describe(self) -> str:
        """"the shelf in the bedroom", "the kitchen"."""
        if self.is_room or not self.room_label:
            return f"the {self.label}"
        return f"the {self.label} in the {self.room_label}"


@dataclass(frozen=True)
class Placement:
    """One stretch of an object's history: ``relation`` ``place`` from ``since`` (None: before
    memory began, e.g. the world file's place) to ``until`` (None: still believed), told by
    ``source`` (saw, said, imported, stated = the world file) and ``agent``. ``last_seen``:
    the last sighting that confirmed it; ``count`` > 1: a summary of that many placements
    (compaction); ``score``: its ranking as a belief now (None outside ``beliefs``)."""

    object: Entity
    relation: str
    place: Entity | None
    source: str
    agent: str | None
    confidence: float
    since: float | None
    until: float | None
    last_seen: float | None = None
    count: int = 1
    label: str | None = None
    score: float | None = None

    @property
    def is_open(self) -> bool:
        return self.until is None

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Placement:
        return cls(object=Entity.from_json(d["object"]), relation=d["relation"],
                   place=Entity.from_json(d["place"]) if d.get("place") else None,
                   source=d["source"], agent=d.get("agent"), confidence=float(d["confidence"]),
                   since=_num(d.get("since")), until=_num(d.get("until")), last_seen=_num(d.get("last_seen")),
                   count=int(d.get("count", 1)), label=d.get("label"), score=_num(d.get("score")))

    def to_json(self) -> dict[str, Any]:
        return {"object": self.object.__dict__, "relation": self.relation,
                "place": self.place.__dict__ if self.place else None, "source": self.source,
                "agent": self.agent, "confidence": self.confidence, "since": self.since, "until": self.until,
                "last_seen": self.last_seen, "count": self.count, "label": self.label, "score": self.score}


def _num(v: Any) -> float | None:
    return None if v is None else float(v)


@dataclass(frozen=True)
class Facts:
    """What the dialog needs to know of one thing, fetched in one call: its types
    (graspable / furniture / room), room, known places, default places (with rooms),
    colours and floor-plan position."""

    entity: Entity
    is_graspable: bool
    is_furniture: bool
    is_room: bool
    room: Entity | None
    known: tuple[Entity, ...]
    defaults: tuple[tuple[Entity, Entity | None], ...]
    colours: tuple[str, ...]
    x: float | None
    y: float | None
    #: what is believed of it now, best first (homekb.api.memory), and where else it has been
    beliefs: tuple[Placement, ...] = ()
    elsewhere: tuple[Entity, ...] = ()

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Facts:
        return cls(entity=Entity.from_json(d), is_graspable="graspable" in d["is"],
                   is_furniture="furniture" in d["is"], is_room="room" in d["is"],
                   room=Entity.from_json(d["room"]) if d["room"] else None,
                   known=tuple(Entity.from_json(k) for k in d["known"]),
                   defaults=tuple((Entity.from_json(p["place"]),
                                   Entity.from_json(p["room"]) if p["room"] else None)
                                  for p in d["defaults"]),
                   colours=tuple(c.lower() for c in d["colours"]),
                   x=d["x"], y=d["y"],
                   beliefs=tuple(Placement.from_json(b) for b in d.get("beliefs", ())),
                   elsewhere=tuple(Entity.from_json(e) for e in d.get("elsewhere", ())))


@dataclass(frozen=True)
class GraphInfo:
    """A named graph of the store and its size."""

    graph: str
    triples: int


@dataclass
class Stats:
    """Size of the store."""

    triples: int
    graphs: int
    data_dir: str | None
    sources: dict[str, Any] = field(default_factory=dict)
