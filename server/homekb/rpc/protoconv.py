"""Between homekb's dataclasses and the ``homekb.v1`` protobuf messages, both ways.

The servicers turn the facade's answers into messages; the client library turns
messages back into the very same dataclasses (Entity, DLAnswer, Violation,
Question, Subtask, Interpretation, ...), so code written against a local
KnowledgeBase reads a remote answer the same way and the CLI prints it the same.
"""

from __future__ import annotations

from homekb.api.questions import Question
from homekb.api.goals import Referent
from homekb.api.goals import Goal, Interpretation, Keyword
from homekb.api.types import DLAnswer, Entity, LiteralValue, PlaceCandidate, Triple, Value, Violation
from homekb.api.plan import Subtask
from homekb.api.steps import Exchange, Record, Step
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
                       results=[entity_pb(e) for e in a.results])


def dl_answer(m: kn.DLAnswer) -> DLAnswer:
    return DLAnswer(query=m.query, kind=DL_KIND_NAMES[m.kind], direct=m.direct,
                    results=tuple(entity(e) for e in m.results))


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
    return m


def subtask(m: cmd.Subtask) -> Subtask:
    return Subtask(action=m.action, target=maybe_entity(m, "target"), obj=maybe_entity(m, "object"),
                   x=m.x if m.HasField("x") else None, y=m.y if m.HasField("y") else None,
                   room=maybe_entity(m, "room"))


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
        counts=cmd.StepCounts(**counts))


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
                          message=result.message, chosen=[_choice(c) for c in result.chosen])
