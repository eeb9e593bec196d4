"""The Knowledge service (protos/homekb/v1/knowledge.proto) over the knowledge facade.

Every RPC carries one method of the knowledge API (``homekb.api.protocol``). The uniform
ones are not written here: :func:`_uniform` builds each from its declaration (check the
request's strings by their declared kind, call the facade, turn the declared result type
into the reply). Only the RPCs declared ``custom`` are methods below: the DL query with its
kind enum, the writes with their ARMOR-style answer, the consistency report, the export
stream, the store's info. Errors are raised, never handled here: the handlers
(rpc/handlers.py) map every one to its status code.
"""

from __future__ import annotations

import re
import tempfile
import threading
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import grpc
from google.protobuf.message import Message

from homekb.api import errors
from homekb.api.protocol import Declared, Text, fill_uniform, read_only_rpcs
from homekb.api.types import LiteralValue, Violation
from homekb.api.vocab import OBSERVATIONS_GRAPH, ONTOLOGY_GRAPH, WORLD_GRAPH
from homekb.kb.knowledge import KnowledgeBase
from homekb.rpc import protoconv as pc
from homekb.rpc.errors import invalid
from homekb.rpc.handlers import Limits, check_plane, checked_text
from homekb.v1 import knowledge_pb2 as kn

EXPORT_CHUNK_BYTES = 256 * 1024
_GRAPH_NAME = re.compile(r"[\w.:/#@+-]{1,200}\Z")


_PROLOG_PREFIX_ERROR = re.compile(r"rdf_prefix `([^']*)' does not exist")


def _unknown_subject_prefix(exc: errors.EngineError) -> errors.NotFound | None:
    """A write whose subject has an unknown prefix is a client's mistake, but the reasoner
    reports it as an internal error (prolog/homekb_api.pl resolve_or_new/2 calls
    rdf_global_id/2 unguarded; its predicate and object paths say "unknown prefix").
    Until that is fixed there, it is reported here as what it is."""
    m = _PROLOG_PREFIX_ERROR.search(str(exc))
    return errors.NotFound(f"unknown prefix '{m.group(1)}' in a fact's subject") if m else None


class KnowledgeService:
    """Servicer of ``homekb.v1.Knowledge``: one method per RPC, named as in the .proto (the
    uniform ones added from the declaration by :func:`_uniform`)."""

    #: RPCs whose answer depends only on the KB's triples and the request (the server may
    #: answer repeats from its ResponseMemo until the next write): the declared reads
    READ_ONLY = read_only_rpcs()

    def __init__(self, kb: KnowledgeBase, limits: Limits = Limits()) -> None:
        self.kb = kb
        self.limits = limits
        self._report_lock = threading.Lock()
        self._violations: list[Violation] | None = None  # the last full check's, while valid

    # ------------------------------------------------------------------ checks

    def _name(self, value: str, what: str) -> str:
        return checked_text(value, what, self.limits.max_name_chars)

    @staticmethod
    def _expr(value: str, what: str = "the class expression") -> str:
        """Class expressions are passed on as sent: the Manchester parser names its own
        length limit and the column of any syntax error."""
        check_plane(value, what)
        return value

    def _text(self, value: str, what: str, kind: Text) -> str:
        """A string argument, checked as its declaration says."""
        if kind is Text.NAME:
            return self._name(value, what)
        if kind is Text.EXPRESSION:
            return self._expr(value)
        limit = self.limits.max_name_chars if kind is Text.LEXICAL else self.limits.max_answer_chars
        checked_text(value, what, limit, required=False)
        return value  # passed on exactly as sent

    def _arguments(self, d: Declared, req: Message) -> dict[str, Any]:
        """The facade's arguments for a uniform RPC's request, each string checked."""
        args = pc.request_arguments(d, req)
        for name, value in args.items():
            what, kind = d.field_of(name), d.text_of(name)
            if isinstance(value, str):
                args[name] = self._text(value, what, kind)
            elif isinstance(value, list):
                if len(value) > self.limits.max_facts:
                    raise invalid(f"{len(value)} {what} in one request; at most {self.limits.max_facts} "
                                  "are accepted")
                args[name] = [self._text(v, f"{what} {i}", kind) for i, v in enumerate(value, 1)]
        return args

    # ------------------------------------------------------------------ DL queries

    def Query(self, req: kn.DLQuery, ctx: grpc.ServicerContext) -> kn.DLAnswer:
        kind = pc.DL_KIND_NAMES.get(req.kind)
        if kind is None:
            raise invalid(f"unknown DL query kind {req.kind}; use one of "
                          + ", ".join(kn.DLKind.Name(v) for v in pc.DL_KIND_NAMES))
        return pc.dl_answer_pb(self.kb.ask(self._expr(req.query, "the query"), kind=kind, direct=req.direct,
                                           limit=req.limit or None, offset=req.offset,
                                           labels=not req.no_labels))

    # ------------------------------------------------------------------ the query language

    def Tell(self, req: kn.TellRequest, ctx: grpc.ServicerContext) -> kn.TellResult:
        """A refused tell is an error (FAILED_PRECONDITION), as ``KnowledgeBase.tell`` raises it;
        an accepted one may have ended a violation, so the kept report is dropped."""
        text = self._expr(req.statements, "the statements")
        try:
            count = self.kb.tell(text)
        except errors.EngineError as exc:
            raise _unknown_subject_prefix(exc) or exc
        with self._report_lock:
            if self._violations:
                self._violations = None
        return kn.TellResult(asserted=count)

    # ------------------------------------------------------------------ the store

    def _facts(self, facts) -> list[tuple[str, str, str | LiteralValue]]:
        if not facts:
            raise invalid("no facts given")
        if len(facts) > self.limits.max_facts:
            raise invalid(f"{len(facts)} facts in one request; at most {self.limits.max_facts} "
                          "are accepted")
        out = []
        for i, f in enumerate(facts, 1):
            s = self._name(f.subject, f"fact {i}: subject")
            p = self._name(f.predicate, f"fact {i}: predicate")
            which = f.WhichOneof("object")
            if which == "entity":
                o: str | LiteralValue = self._name(f.entity, f"fact {i}: object")
            elif which == "literal":
                checked_text(f.literal.value, f"fact {i}: literal value", self.limits.max_literal_chars,
                             required=False)
                for part in ("datatype", "lang"):
                    checked_text(getattr(f.literal, part), f"fact {i}: literal {part}",
                                 self.limits.max_name_chars, required=False)
                o = pc.literal(f.literal)
            else:
                raise invalid(f"fact {i} ({s} {p}) has no object: set entity or literal")
            out.append((s, p, o))
        return out

    def _graph(self, graph: str, *, default: str | None) -> str | None:
        if not graph:
            return default
        if not _GRAPH_NAME.match(graph):
            raise invalid(f"bad graph name {graph[:80]!r}: use 1 to 200 letters, digits and _.:/#@+-")
        return graph

    def _report(self, *, after_write: bool = False, fresh: bool = False) -> list[Violation]:
        """The KB's violations. A full check takes hundreds of milliseconds after a write,
        so it is not repeated when it cannot have changed: an accepted write never adds
        a violation (the reasoner refuses it), so a consistent KB stays consistent. Only
        while the KB has violations does each write check again (they may be gone)."""
        with self._report_lock:
            if fresh or self._violations is None or (after_write and self._violations):
                self._violations = self.kb.check()
            return self._violations

    def _written(self, do) -> kn.WriteResult:
        try:
            count, refusal = do(), ""
        except errors.Inconsistent as exc:
            count, refusal = None, str(exc)
        except errors.EngineError as exc:
            raise _unknown_subject_prefix(exc) or exc
        report = self._report(after_write=count is not None)
        return kn.WriteResult(accepted=count is not None, count=count or 0, refusal=refusal,
                              is_consistent=not report,
                              violations=[pc.violation_pb(v) for v in report])

    def AssertFacts(self, req: kn.AssertRequest, ctx) -> kn.WriteResult:
        graph = self._graph(req.graph, default=OBSERVATIONS_GRAPH)
        if graph in (ONTOLOGY_GRAPH, WORLD_GRAPH):
            raise invalid(f"graph {graph!r} is reloaded from its source file, so writes into it "
                          "would be lost: write into another graph (default: observations)")
        facts = self._facts(req.facts)
        return self._written(lambda: self.kb.assert_triples(facts, graph=graph))

    def Remember(self, req: kn.RememberRequest, ctx) -> kn.RememberResult:
        """Sightings and claims, each name checked; the reasoner checks the rest (source,
        relation, confidence, time) and names the event it refuses."""
        if len(req.events) > self.limits.max_facts:
            raise invalid(f"{len(req.events)} memory events in one request; at most {self.limits.max_facts} "
                          "are accepted")
        events = []
        for i, m in enumerate(req.events, 1):
            e = pc.place_event(m)
            self._name(e.object, f"event {i}: object")
            if e.place is not None:
                self._name(e.place, f"event {i}: place")
            for what in ("agent", "label"):
                if getattr(e, what) is not None:
                    checked_text(getattr(e, what), f"event {i}: {what}", self.limits.max_name_chars,
                                 required=False)
            events.append(e)
        count = self.kb.remember(events)
        with self._report_lock:
            if self._violations:
                self._violations = None
        return kn.RememberResult(recorded=count)

    def RetractFacts(self, req: kn.RetractRequest, ctx) -> kn.WriteResult:
        graph = self._graph(req.graph, default=None)
        facts = self._facts(req.facts)
        return self._written(lambda: self.kb.retract_triples(facts, graph=graph))

    def Check(self, req, ctx) -> kn.ConsistencyReport:
        report = self._report(fresh=True)
        return kn.ConsistencyReport(is_consistent=not report,
                                    violations=[pc.violation_pb(v) for v in report])

    def Export(self, req: kn.ExportRequest, ctx) -> Iterator[kn.TurtleChunk]:
        with tempfile.TemporaryDirectory(prefix="homekb-export-") as tmp:
            path = Path(tmp) / "kb.ttl"
            triples = self.kb.export(path)
            data = path.read_bytes()
        yield kn.TurtleChunk(data=data[:EXPORT_CHUNK_BYTES], triples=triples)
        for start in range(EXPORT_CHUNK_BYTES, len(data), EXPORT_CHUNK_BYTES):
            yield kn.TurtleChunk(data=data[start:start + EXPORT_CHUNK_BYTES])

    def Info(self, req, ctx) -> kn.KBInfo:
        stats = self.kb.stats()
        return kn.KBInfo(triples=stats.triples, data_dir=stats.data_dir or "",
                         graphs=[kn.GraphInfo(graph=g.graph, triples=g.triples)
                                 for g in self.kb.graphs()])


def _uniform(d: Declared) -> Callable[[KnowledgeService, Message, grpc.ServicerContext], Message]:
    """The handler of a uniform RPC: the request's fields as the facade method's arguments,
    its result as the reply the declared result type travels as."""
    codec = pc.reply_codec(d)
    pc.check_request(d)

    def handler(self: KnowledgeService, req: Message, ctx: grpc.ServicerContext) -> Message:
        return codec.to_pb(getattr(self.kb, d.name)(**self._arguments(d, req)))

    handler.__name__ = handler.__qualname__ = d.rpc
    handler.__doc__ = f"``KnowledgeBase.{d.name}``: {d.doc}"
    return handler


fill_uniform(KnowledgeService, _uniform, by_rpc=True)
