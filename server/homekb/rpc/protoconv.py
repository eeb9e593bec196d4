"""Between homekb's dataclasses and the ``homekb.v1`` protobuf messages, both ways.

The servicers turn the facade's answers into messages; the client library turns
messages back into the very same dataclasses (Entity, DLAnswer, Violation,
Question, Subtask, Interpretation, ...), so code written against a local
KnowledgeBase reads a remote answer the same way and the CLI prints it the same.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from google.protobuf import empty_pb2, message_factory
from google.protobuf.descriptor import FieldDescriptor, MethodDescriptor
from google.protobuf.message import Message

from homekb.api.goals import Goal, Interpretation, Keyword, Referent
from homekb.api.home_answer import AnswerItem, HomeAnswer
from homekb.api.plan import Subtask
from homekb.api.protocol import Declared
from homekb.api.questions import Question
from homekb.api.steps import Exchange, Record, Step
from homekb.api.memory import MemoryAnswer, PlaceEvent
from homekb.api.types import (DLAnswer, Entity, Facts, GraphInfo, LiteralValue, Place, PlaceCandidate, Placement,
                              QueryAnswer, Triple, Value, Violation)
from homekb.v1 import command_pb2 as cmd
from homekb.v1 import knowledge_pb2 as kn
from homekb.v1 import types_pb2 as ty

DL_KINDS = {"instances": kn.DL_KIND_INSTANCES, "subclasses": kn.DL_KIND_SUBCLASSES,
            "superclasses": kn.DL_KIND_SUPERCLASSES, "equivalent": kn.DL_KIND_EQUIVALENT}
DL_KIND_NAMES = {v: k for k, v in DL_KINDS.items()} | {kn.DL_KIND_UNSPECIFIED: "instances"}
POLICIES = {"best": cmd.POLICY_BEST, "fixed": cmd.POLICY_FIXED}
POLICY_NAMES = {v: k for k, v in POLICIES.items()} | {cmd.POLICY_UNSPECIFIED: "best"}


# ---------------------------------------------------------------- values

def entity_pb(e: Entity) -> ty.Entity:
    return ty.Entity(iri=e.iri, name=e.name, label=e.label)


def entity(m: ty.Entity) -> Entity:
    return Entity(iri=m.iri, name=m.name, label=m.label)


def maybe_entity(holder, field: str) -> Entity | None:
    """The entity in a message field with presence, or None when it is unset."""
    return entity(getattr(holder, field)) if holder.HasField(field) else None


def literal_pb(v: LiteralValue) -> ty.Literal:
    m = ty.Literal(value=v.value)
    if v.datatype is not None:
        m.datatype = v.datatype
    if v.lang is not None:
        m.lang = v.lang
    return m


def literal(m: ty.Literal) -> LiteralValue:
    return LiteralValue(value=m.value, datatype=m.datatype if m.HasField("datatype") else None,
                        lang=m.lang if m.HasField("lang") else None)


def value_pb(v: Value) -> ty.Value:
    return ty.Value(literal=literal_pb(v)) if isinstance(v, LiteralValue) else ty.Value(entity=entity_pb(v))


def value(m: ty.Value) -> Value:
    return literal(m.literal) if m.WhichOneof("value") == "literal" else entity(m.entity)


def violation_pb(v: Violation) -> ty.Violation:
    triples = []
    for t in v.triples:
        m = ty.Triple(subject=t.s, predicate=t.p)
        if isinstance(t.o, LiteralValue):
            m.literal.CopyFrom(literal_pb(t.o))
        else:
            m.iri = t.o
        triples.append(m)
    return ty.Violation(rule=v.rule, message=v.message, triples=triples)


def violation(m: ty.Violation) -> Violation:
    return Violation(rule=m.rule, message=m.message, triples=tuple(
        Triple(s=t.subject, p=t.predicate,
               o=literal(t.literal) if t.WhichOneof("object") == "literal" else t.iri)
        for t in m.triples))


def dl_answer_pb(a: DLAnswer) -> kn.DLAnswer:
    return kn.DLAnswer(query=a.query, kind=DL_KINDS[a.kind], direct=a.direct,
                       results=[entity_pb(e) for e in a.results], paged=a.total is not None,
                       total=a.total or 0, offset=a.offset)


def dl_answer(m: kn.DLAnswer) -> DLAnswer:
    return DLAnswer(query=m.query, kind=DL_KIND_NAMES[m.kind], direct=m.direct,
                    results=tuple(entity(e) for e in m.results),
                    total=m.total if m.paged else None, offset=m.offset)


def query_answer_pb(a: QueryAnswer) -> kn.QueryAnswer:
    return kn.QueryAnswer(vars=list(a.vars), truncated=a.truncated,
                          rows=[kn.QueryRow(values=[value_pb(v) for v in row]) for row in a.rows])


def query_answer(m: kn.QueryAnswer) -> QueryAnswer:
    return QueryAnswer(vars=tuple(m.vars), truncated=m.truncated,
                       rows=tuple(tuple(value(v) for v in row.values) for row in m.rows))


def place_pb(p: PlaceCandidate) -> kn.Place:
    m = kn.Place(place=entity_pb(p.place))
    if p.room is not None:
        m.room.CopyFrom(entity_pb(p.room))
    if p.because is not None:
        m.because.CopyFrom(entity_pb(p.because))
    return m


def place(m: kn.Place) -> PlaceCandidate:
    return PlaceCandidate(place=entity(m.place), room=maybe_entity(m, "room"),
                          because=maybe_entity(m, "because"))


def placement_pb(p: Placement) -> kn.Placement:
    m = kn.Placement(object=entity_pb(p.object), relation=p.relation, source=p.source,
                     confidence=p.confidence, count=p.count)
    if p.place is not None:
        m.place.CopyFrom(entity_pb(p.place))
    for name in ("agent", "since", "until", "last_seen", "label", "score"):
        if getattr(p, name) is not None:
            setattr(m, name, getattr(p, name))
    return m


def placement(m: kn.Placement) -> Placement:
    def opt(name: str) -> Any:
        return getattr(m, name) if m.HasField(name) else None

    return Placement(object=entity(m.object), relation=m.relation, place=maybe_entity(m, "place"),
                     source=m.source, agent=opt("agent"), confidence=m.confidence, since=opt("since"),
                     until=opt("until"), last_seen=opt("last_seen"), count=m.count or 1, label=opt("label"),
                     score=opt("score"))


def place_event_pb(e: PlaceEvent) -> kn.PlaceEvent:
    m = kn.PlaceEvent(object=e.object, relation=e.relation, source=e.source)
    for name in ("place", "agent", "confidence", "at", "label"):
        if getattr(e, name) is not None:
            setattr(m, name, getattr(e, name))
    return m


def place_event(m: kn.PlaceEvent) -> PlaceEvent:
    def opt(name: str) -> Any:
        return getattr(m, name) if m.HasField(name) else None

    return PlaceEvent(object=m.object, place=opt("place"), relation=m.relation or "on", source=m.source or "saw",
                      agent=opt("agent"), confidence=opt("confidence"), at=opt("at"), label=opt("label"))


def facts_pb(f: Facts) -> kn.ThingFacts:
    m = kn.ThingFacts(entity=entity_pb(f.entity), is_graspable=f.is_graspable, is_furniture=f.is_furniture,
                      is_room=f.is_room, known=[entity_pb(k) for k in f.known],
                      defaults=[place_pb(PlaceCandidate(p, r, None)) for p, r in f.defaults],
                      colours=list(f.colours), beliefs=[placement_pb(b) for b in f.beliefs],
                      elsewhere=[entity_pb(e) for e in f.elsewhere])
    if f.room is not None:
        m.room.CopyFrom(entity_pb(f.room))
    if f.x is not None:
        m.x = f.x
    if f.y is not None:
        m.y = f.y
    return m


def facts(m: kn.ThingFacts) -> Facts:
    return Facts(entity=entity(m.entity), is_graspable=m.is_graspable, is_furniture=m.is_furniture,
                 is_room=m.is_room, room=maybe_entity(m, "room"), known=tuple(entity(k) for k in m.known),
                 defaults=tuple((entity(p.place), maybe_entity(p, "room")) for p in m.defaults),
                 colours=tuple(m.colours), x=m.x if m.HasField("x") else None,
                 y=m.y if m.HasField("y") else None, beliefs=tuple(placement(b) for b in m.beliefs),
                 elsewhere=tuple(entity(e) for e in m.elsewhere))


def place_info_pb(p: Place) -> kn.PlaceInfo:
    m = kn.PlaceInfo(iri=p.iri, label=p.label, is_room=p.is_room)
    if p.room_label is not None:
        m.room_label = p.room_label
    return m


def place_info(m: kn.PlaceInfo) -> Place:
    return Place(iri=m.iri, label=m.label, is_room=m.is_room,
                 room_label=m.room_label if m.HasField("room_label") else None)


def _position_pb(p: dict[str, float]) -> kn.FloorPosition:
    m = kn.FloorPosition()
    if "x" in p and "y" in p:
        m.x, m.y = p["x"], p["y"]
    return m


def _position(m: kn.FloorPosition) -> dict[str, float]:
    return {"x": m.x, "y": m.y} if m.HasField("x") and m.HasField("y") else {}


# ---------------------------------------------------------------- the knowledge API's uniform RPCs

KNOWLEDGE = kn.DESCRIPTOR.services_by_name["Knowledge"]


@dataclass(frozen=True)
class Codec:
    """A declared result type as a reply message, both ways."""

    message: type[Message]
    to_pb: Callable[[Any], Message]
    from_pb: Callable[[Any], Any]


#: declared result type -> its reply message; a new result type of the API gets a line here
REPLIES: Mapping[Any, Codec] = {
    list[Entity]: Codec(kn.Entities, lambda v: kn.Entities(entities=[entity_pb(e) for e in v]),
                        lambda m: [entity(e) for e in m.entities]),
    Entity | None: Codec(kn.MaybeEntity,
                         lambda v: kn.MaybeEntity(entity=entity_pb(v)) if v is not None else kn.MaybeEntity(),
                         lambda m: maybe_entity(m, "entity")),
    Entity: Codec(ty.Entity, entity_pb, entity),
    bool: Codec(kn.Truth, lambda v: kn.Truth(value=v), lambda m: m.value),
    str: Codec(kn.ClassName, lambda v: kn.ClassName(name=v), lambda m: m.name),
    list[str]: Codec(kn.Names, lambda v: kn.Names(names=v), lambda m: list(m.names)),
    LiteralValue: Codec(ty.Literal, literal_pb, literal),
    list[LiteralValue]: Codec(kn.Literals, lambda v: kn.Literals(literals=[literal_pb(x) for x in v]),
                              lambda m: [literal(x) for x in m.literals]),
    list[Value]: Codec(kn.Values, lambda v: kn.Values(values=[value_pb(x) for x in v]),
                       lambda m: [value(x) for x in m.values]),
    list[PlaceCandidate]: Codec(kn.Places, lambda v: kn.Places(places=[place_pb(p) for p in v]),
                                lambda m: [place(p) for p in m.places]),
    list[tuple[Entity, Entity]]: Codec(
        kn.KnownLocationList,
        lambda v: kn.KnownLocationList(locations=[kn.KnownLocation(place=entity_pb(p), property=entity_pb(q))
                                                  for p, q in v]),
        lambda m: [(entity(k.place), entity(k.property)) for k in m.locations]),
    dict[str, Facts]: Codec(kn.FactsList, lambda v: kn.FactsList(facts=[facts_pb(f) for f in v.values()]),
                            lambda m: {f.entity.iri: facts(f) for f in m.facts}),
    dict[str, float]: Codec(kn.FloorPosition, _position_pb, _position),
    list[tuple[str, str, str]]: Codec(
        kn.LexiconEntries,
        lambda v: kn.LexiconEntries(entries=[kn.LexiconEntry(key=k, iri=i, kind=c) for k, i, c in v]),
        lambda m: [(e.key, e.iri, e.kind) for e in m.entries]),
    list[tuple[Entity, LiteralValue]]: Codec(
        kn.Annotations,
        lambda v: kn.Annotations(annotations=[kn.Annotation(subject=entity_pb(e), value=literal_pb(x))
                                              for e, x in v]),
        lambda m: [(entity(a.subject), literal(a.value)) for a in m.annotations]),
    list[Place]: Codec(kn.PlaceInfos, lambda v: kn.PlaceInfos(places=[place_info_pb(p) for p in v]),
                       lambda m: [place_info(p) for p in m.places]),
    QueryAnswer: Codec(kn.QueryAnswer, query_answer_pb, query_answer),
    list[Placement]: Codec(kn.Placements, lambda v: kn.Placements(placements=[placement_pb(p) for p in v]),
                           lambda m: [placement(p) for p in m.placements]),
    list[GraphInfo]: Codec(kn.GraphList,
                           lambda v: kn.GraphList(graphs=[kn.GraphInfo(graph=g.graph, triples=g.triples) for g in v]),
                           lambda m: [GraphInfo(graph=g.graph, triples=g.triples) for g in m.graphs]),
}


def rpc_of(d: Declared) -> MethodDescriptor:
    """The Knowledge RPC that carries a declared method (TypeError: the .proto lacks it)."""
    try:
        return KNOWLEDGE.methods_by_name[d.rpc]
    except KeyError:
        raise TypeError(f"{d.name} is declared to travel as {d.rpc}, which homekb.v1.Knowledge lacks: add it "
                        "to protos/homekb/v1/knowledge.proto and run scripts/gen_protos.py") from None


def reply_codec(d: Declared) -> Codec:
    """The codec of a uniform method's result; TypeError when it is not the RPC's reply."""
    codec = REPLIES.get(d.returns)
    if codec is None:
        raise TypeError(f"{d.name}: no reply codec for {d.returns} (add one to protoconv.REPLIES, "
                        "or declare the method custom)")
    if codec.message.DESCRIPTOR is not rpc_of(d).output_type:
        raise TypeError(f"{d.name}: {d.returns} travels as {codec.message.DESCRIPTOR.name}, "
                        f"but {d.rpc} returns {rpc_of(d).output_type.name}")
    return codec


def request_class(d: Declared) -> type[Message]:
    """The request message of a declared method's RPC."""
    return message_factory.GetMessageClass(rpc_of(d).input_type)


def _request_field(d: Declared, cls: type[Message], param: str) -> FieldDescriptor:
    try:
        return cls.DESCRIPTOR.fields_by_name[d.field_of(param)]
    except KeyError:
        raise TypeError(f"{d.name}: {cls.DESCRIPTOR.name} has no field {d.field_of(param)!r} "
                        f"for the argument {param!r}") from None


def check_request(d: Declared) -> None:
    """TypeError unless the RPC's request has a field for every argument of ``d``."""
    cls = request_class(d)
    if cls is empty_pb2.Empty and d.parameters:
        raise TypeError(f"{d.name} takes arguments, but {d.rpc} takes google.protobuf.Empty")
    for p in d.parameters:
        _request_field(d, cls, p.name)


def request_pb(d: Declared, arguments: Mapping[str, Any]) -> Message:
    """The request of a uniform method's RPC, from the caller's arguments (each into the field
    the declaration names; None leaves a field unset)."""
    cls = request_class(d)
    m = cls()
    for name, v in arguments.items():
        f = _request_field(d, cls, name)
        if f.is_repeated:
            getattr(m, f.name).extend(str(x) for x in v)
        elif v is not None:
            setattr(m, f.name, str(v) if f.type == FieldDescriptor.TYPE_STRING else v)
    return m


def request_arguments(d: Declared, m: Message) -> dict[str, Any]:
    """The arguments a uniform method's request carries, by parameter name. A field left unset
    (where the field has presence) means the parameter's declared default."""
    cls = type(m)
    out: dict[str, Any] = {}
    for p in d.parameters:
        f = _request_field(d, cls, p.name)
        if f.is_repeated:
            out[p.name] = list(getattr(m, f.name))
        elif f.has_presence and not m.HasField(f.name) and p.default is not p.empty:
            out[p.name] = p.default
        else:
            out[p.name] = getattr(m, f.name)
    return out


# ---------------------------------------------------------------- dialog

def question_pb(q: Question) -> cmd.Question:
    return cmd.Question(label=q.label, text=q.text, expects=q.expects, options=list(q.options),
                        about=q.about)


def question(m: cmd.Question) -> Question:
    return Question(label=m.label, text=m.text, expects=m.expects, options=tuple(m.options),
                    about=m.about)


def subtask_pb(s: Subtask) -> cmd.Subtask:
    m = cmd.Subtask(action=s.action, description=s.describe())
    for field, e in (("target", s.target), ("object", s.obj), ("room", s.room)):
        if e is not None:
            getattr(m, field).CopyFrom(entity_pb(e))
    if s.x is not None:
        m.x = s.x
    if s.y is not None:
        m.y = s.y
    m.fallback.extend(entity_pb(e) for e in s.fallback)
    return m


def subtask(m: cmd.Subtask) -> Subtask:
    return Subtask(action=m.action, target=maybe_entity(m, "target"), obj=maybe_entity(m, "object"),
                   x=m.x if m.HasField("x") else None, y=m.y if m.HasField("y") else None,
                   room=maybe_entity(m, "room"), fallback=tuple(entity(e) for e in m.fallback))


def _keyword_pb(k: Keyword) -> cmd.Keyword:
    r = k.referent
    return cmd.Keyword(said=k.said, words=r.words, kind=r.kind, role=r.role,
                       grounded=entity_pb(r.entity), candidates=[entity_pb(e) for e in r.members],
                       definite=r.definite)


def _keyword(m: cmd.Keyword) -> Keyword:
    return Keyword(said=m.said, referent=Referent(
        words=m.words, kind=m.kind, entity=entity(m.grounded),
        members=tuple(entity(e) for e in m.candidates), role=m.role, definite=m.definite))


def goal_pb(g: Goal) -> cmd.Goal:
    m = cmd.Goal(action=g.action, verb=g.verb, text=g.text, pronoun=g.pronoun)
    for slot in ("object", "source", "destination"):
        k = getattr(g, slot)
        if k is not None:
            getattr(m, slot).CopyFrom(_keyword_pb(k))
    return m


def goal(m: cmd.Goal) -> Goal:
    slots = {s: _keyword(getattr(m, s)) for s in ("object", "source", "destination") if m.HasField(s)}
    return Goal(action=m.action, verb=m.verb, text=m.text, pronoun=m.pronoun, **slots)


_CHOICE_FIELDS = ("object", "place", "room", "destination")


def _choice_pb(c: dict) -> cmd.Choice:
    m = cmd.Choice(action=str(c.get("action", "")))
    for k in _CHOICE_FIELDS:
        if c.get(k) is not None:
            setattr(m, k, str(c[k]))
    return m


def _choice(m: cmd.Choice) -> dict:
    """The interpreter's choice dict, with its keys: a choice of where to go or put something
    has a destination; a choice of which object and where to look has object, place and room
    (None where the robot did not settle one)."""
    out: dict = {"action": m.action}
    if m.HasField("destination"):
        if m.HasField("object"):
            out["object"] = m.object
        out["destination"] = m.destination
        return out
    for k in ("object", "place", "room"):
        out[k] = getattr(m, k) if m.HasField(k) else None
    return out


def plan_pb(result: Interpretation) -> cmd.Plan:
    return cmd.Plan(subtasks=[subtask_pb(s) for s in result.plan])


def result_pb(result: Interpretation) -> cmd.Result:
    counts = result.record.counts()
    return cmd.Result(
        command=result.command, ok=result.ok, message=result.message,
        goals=[goal_pb(g) for g in result.goals], chosen=[_choice_pb(c) for c in result.chosen],
        steps=[cmd.Step(kind=s.kind, description=s.description) for s in result.record.steps],
        transcript=[_exchange_pb(e) for e in result.record.transcript],
        counts=cmd.StepCounts(**counts), kind=result.kind,
        answer=home_answer_pb(result.answer) if isinstance(result.answer, HomeAnswer) else None,
        memory=memory_answer_pb(result.answer) if isinstance(result.answer, MemoryAnswer) else None)


def _set_entity(m, field: str, e: Entity | None) -> None:
    if e is not None:
        getattr(m, field).CopyFrom(entity_pb(e))


def home_answer_pb(a: HomeAnswer) -> cmd.HomeAnswer:
    """A question's answer as its message (every field: the client's HomeAnswer equals the server's)."""
    m = cmd.HomeAnswer(kind=a.kind, subject=a.subject, text=a.text, count=a.count)
    _set_entity(m, "subject_entity", a.subject_entity)
    _set_entity(m, "place", a.place)
    for i in a.items:
        im = m.items.add(relation=i.relation, status=i.status, count=i.count, because=i.because, gloss=i.gloss,
                         classes=[entity_pb(c) for c in i.classes])
        for f in ("entity", "place", "room"):
            _set_entity(im, f, getattr(i, f))
    return m


def home_answer(m: cmd.HomeAnswer) -> HomeAnswer:
    items = tuple(AnswerItem(entity=maybe_entity(i, "entity"), place=maybe_entity(i, "place"),
                             room=maybe_entity(i, "room"), relation=i.relation, status=i.status, count=i.count,
                             because=i.because, classes=tuple(entity(c) for c in i.classes), gloss=i.gloss)
                  for i in m.items)
    return HomeAnswer(kind=m.kind, subject=m.subject, text=m.text, items=items,
                      subject_entity=maybe_entity(m, "subject_entity"), place=maybe_entity(m, "place"),
                      count=m.count)


def memory_answer_pb(a: MemoryAnswer) -> cmd.MemoryAnswer:
    """A reply from memory as its message (every field: the client's equals the server's)."""
    m = cmd.MemoryAnswer(kind=a.kind, text=a.text, placements=[placement_pb(p) for p in a.placements])
    _set_entity(m, "about", a.about)
    _set_entity(m, "place", a.place)
    if a.at is not None:
        m.at = a.at
    return m


def memory_answer(m: cmd.MemoryAnswer) -> MemoryAnswer:
    return MemoryAnswer(kind=m.kind, text=m.text, about=maybe_entity(m, "about"), place=maybe_entity(m, "place"),
                        at=m.at if m.HasField("at") else None,
                        placements=tuple(placement(p) for p in m.placements))


def _reply(result: cmd.Result) -> HomeAnswer | MemoryAnswer | None:
    if result.HasField("answer"):
        return home_answer(result.answer)
    if result.HasField("memory"):
        return memory_answer(result.memory)
    return None


def _exchange_pb(e: Exchange) -> cmd.Exchange:
    m = cmd.Exchange(label=e.label, question=e.question)
    if e.answer is not None:
        m.answer = e.answer
    return m


def interpretation(plan: cmd.Plan, result: cmd.Result) -> Interpretation:
    """The Interpretation a local ``Interpreter.run`` would have returned."""
    record = Record(
        steps=[Step(s.kind, s.description) for s in result.steps],
        transcript=[Exchange(e.label, e.question, e.answer if e.HasField("answer") else None)
                    for e in result.transcript])
    return Interpretation(command=result.command, goals=[goal(g) for g in result.goals],
                          plan=[subtask(s) for s in plan.subtasks], record=record, ok=result.ok,
                          message=result.message, chosen=[_choice(c) for c in result.chosen],
                          kind=result.kind or "command", answer=_reply(result))
