"""The Knowledge service (protos/homekb/v1/knowledge.proto) over the knowledge facade.

Each method checks what the client sent (names non-empty and within the limits,
facts complete, graphs writable), asks the one open KnowledgeBase, and turns the
dataclasses it gets into messages. Errors are raised, never handled here: the
handlers (rpc_handlers.py) map every one to its status code.
"""

from __future__ import annotations

import re
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path

import grpc

from homekb.api import errors
from homekb.rpc import protoconv as pc
from homekb.api.types import LiteralValue, Violation
from homekb.kb.knowledge import OBSERVATIONS_GRAPH, ONTOLOGY_GRAPH, WORLD_GRAPH, KnowledgeBase
from homekb.rpc.handlers import Limits, check_plane, checked_text
from homekb.rpc.errors import invalid
from homekb.v1 import knowledge_pb2 as kn
from homekb.v1 import types_pb2 as ty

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
    """Servicer of ``homekb.v1.Knowledge``: one method per RPC, named as in the .proto."""

    #: RPCs whose answer depends only on the KB's triples and the request (the server may
    #: answer repeats from its ResponseMemo until the next write)
    READ_ONLY = frozenset({
        "Query", "GetAllClassesOfIndividual", "GetDataPropValuesOfIndiv",
        "GetEquivalentClassesOfClassExpression", "GetFirstTypeOfIndividual", "GetIndividualsOfClass",
        "GetInstancesOfClassExpression", "GetObjectPropertyOfIndividual", "GetPropValuesOfIndiv",
        "GetSuperClassesOfClassExpression", "GetSubClassesOfClassExpression", "IndividualBelongsToClass",
        "CheckExistsClass", "CheckIndividualExists", "ContainsADataProperty", "ContainsADataType",
        "ContainsAnIndividual", "ContainsAnObjectProperty", "EntityExists", "GetClassesName",
        "GetFirstInstanceOfClass", "GetImmediateSuperClassOf", "GetIndividualsName",
        "GetNameOfClassAsOntology", "GetOneClass", "GetOneDataProperty", "GetOneDataType",
        "GetOneIndividual", "GetOneObjectProperty", "GetOwlDatatype", "GetOwlLiteralOfDatatype",
        "GetRangeOfDataProperty", "GetSuperClassesOfClass", "DefaultLocations", "KnownLocations",
        "RoomOf", "Info"})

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

    # ------------------------------------------------------------------ DL queries

    def Query(self, req: kn.DLQuery, ctx: grpc.ServicerContext) -> kn.DLAnswer:
        kind = pc.DL_KIND_NAMES.get(req.kind)
        if kind is None:
            raise invalid(f"unknown DL query kind {req.kind}; use one of "
                          + ", ".join(kn.DLKind.Name(v) for v in pc.DL_KIND_NAMES))
        return pc.dl_answer_pb(self.kb.ask(self._expr(req.query, "the query"), kind=kind, direct=req.direct))

    # ------------------------------------------------------------------ Table 2.1

    def _entities(self, found) -> kn.Entities:
        return kn.Entities(entities=[pc.entity_pb(e) for e in found])

    def _maybe(self, found) -> kn.MaybeEntity:
        return kn.MaybeEntity(entity=pc.entity_pb(found)) if found is not None else kn.MaybeEntity()

    def GetAllClassesOfIndividual(self, req: kn.IndividualRequest, ctx) -> kn.Entities:
        return self._entities(self.kb.get_all_classes_of_individual(self._name(req.individual, "individual")))

    def GetDataPropValuesOfIndiv(self, req: kn.PropertyOfIndividualRequest, ctx) -> kn.Literals:
        found = self.kb.get_data_prop_values_of_indiv(self._name(req.individual, "individual"),
                                                      self._name(req.property, "property"))
        return kn.Literals(literals=[pc.literal_pb(v) for v in found])

    def GetEquivalentClassesOfClassExpression(self, req: kn.ClassExpressionRequest, ctx) -> kn.Entities:
        return self._entities(self.kb.get_equivalent_classes_of_class_expression(
            self._expr(req.expression), direct=req.direct))

    def GetFirstTypeOfIndividual(self, req: kn.IndividualRequest, ctx) -> kn.MaybeEntity:
        direct = req.direct if req.HasField("direct") else True
        return self._maybe(self.kb.get_first_type_of_individual(
            self._name(req.individual, "individual"), direct=direct))

    def GetIndividualsOfClass(self, req: kn.ClassRequest, ctx) -> kn.Entities:
        direct = req.direct if req.HasField("direct") else False
        return self._entities(self.kb.get_individuals_of_class(self._name(req.class_name, "class_name"),
                                                               direct=direct))

    def GetInstancesOfClassExpression(self, req: kn.ClassExpressionRequest, ctx) -> kn.Entities:
        return self._entities(self.kb.get_instances_of_class_expression(self._expr(req.expression),
                                                                        direct=req.direct))

    def GetObjectPropertyOfIndividual(self, req: kn.PropertyOfIndividualRequest, ctx) -> kn.Entities:
        return self._entities(self.kb.get_object_property_of_individual(
            self._name(req.individual, "individual"), self._name(req.property, "property")))

    def GetPropValuesOfIndiv(self, req: kn.PropertyOfIndividualRequest, ctx) -> kn.Values:
        found = self.kb.get_prop_values_of_indiv(self._name(req.individual, "individual"),
                                                 self._name(req.property, "property"))
        return kn.Values(values=[pc.value_pb(v) for v in found])

    def GetSuperClassesOfClassExpression(self, req: kn.ClassExpressionRequest, ctx) -> kn.Entities:
        return self._entities(self.kb.get_super_classes_of_class_expression(self._expr(req.expression),
                                                                            direct=req.direct))

    def GetSubClassesOfClassExpression(self, req: kn.ClassExpressionRequest, ctx) -> kn.Entities:
        return self._entities(self.kb.get_sub_classes_of_class_expression(self._expr(req.expression),
                                                                          direct=req.direct))

    def IndividualBelongsToClass(self, req: kn.IndividualClassRequest, ctx) -> kn.Truth:
        return kn.Truth(value=self.kb.individual_belongs_to_class(
            self._name(req.individual, "individual"), self._name(req.class_name, "class_name")))

    # ------------------------------------------------------------------ Table 2.2

    def _truth(self, method: str, req: kn.NameRequest) -> kn.Truth:
        return kn.Truth(value=getattr(self.kb, method)(self._name(req.name, "name")))

    def CheckExistsClass(self, req, ctx):
        return self._truth("check_exists_class", req)

    def CheckIndividualExists(self, req, ctx):
        return self._truth("check_individual_exists", req)

    def ContainsADataProperty(self, req, ctx):
        return self._truth("contains_a_data_property", req)

    def ContainsADataType(self, req, ctx):
        return self._truth("contains_a_data_type", req)

    def ContainsAnIndividual(self, req, ctx):
        return self._truth("contains_an_individual", req)

    def ContainsAnObjectProperty(self, req, ctx):
        return self._truth("contains_an_object_property", req)

    def EntityExists(self, req, ctx):
        return self._truth("entity_exists", req)

    def GetClassesName(self, req, ctx) -> kn.Names:
        return kn.Names(names=self.kb.get_classes_name())

    def GetIndividualsName(self, req, ctx) -> kn.Names:
        return kn.Names(names=self.kb.get_individuals_name())

    def GetFirstInstanceOfClass(self, req: kn.ClassRequest, ctx) -> kn.MaybeEntity:
        return self._maybe(self.kb.get_first_instance_of_class(self._name(req.class_name, "class_name")))

    def GetImmediateSuperClassOf(self, req: kn.ClassRequest, ctx) -> kn.MaybeEntity:
        return self._maybe(self.kb.get_immediate_super_class_of(self._name(req.class_name, "class_name")))

    def GetNameOfClassAsOntology(self, req: kn.ClassRequest, ctx) -> kn.ClassName:
        return kn.ClassName(name=self.kb.get_name_of_class_as_ontology(
            self._name(req.class_name, "class_name")))

    def _one(self, method: str, req: kn.NameRequest) -> ty.Entity:
        return pc.entity_pb(getattr(self.kb, method)(self._name(req.name, "name")))

    def GetOneClass(self, req, ctx):
        return self._one("get_one_class", req)

    def GetOneDataProperty(self, req, ctx):
        return self._one("get_one_data_property", req)

    def GetOneDataType(self, req, ctx):
        return self._one("get_one_data_type", req)

    def GetOneIndividual(self, req, ctx):
        return self._one("get_one_individual", req)

    def GetOneObjectProperty(self, req, ctx):
        return self._one("get_one_object_property", req)

    def GetOwlDatatype(self, req, ctx):
        return self._one("get_owl_datatype", req)

    def GetOwlLiteralOfDatatype(self, req: kn.LiteralRequest, ctx) -> ty.Literal:
        # the lexical form is checked for size only, and passed on exactly as sent
        checked_text(req.value, "value", self.limits.max_name_chars, required=False)
        return pc.literal_pb(self.kb.get_owl_literal_of_datatype(
            req.value, self._name(req.datatype, "datatype")))

    def GetRangeOfDataProperty(self, req: kn.PropertyRequest, ctx) -> kn.Entities:
        return self._entities(self.kb.get_range_of_data_property(self._name(req.property, "property")))

    def GetSuperClassesOfClass(self, req: kn.ClassRequest, ctx) -> kn.Entities:
        direct = req.direct if req.HasField("direct") else True
        return self._entities(self.kb.get_super_classes_of_class(self._name(req.class_name, "class_name"),
                                                                 direct=direct))

    # ------------------------------------------------------------------ home knowledge

    def DefaultLocations(self, req: kn.IndividualRequest, ctx) -> kn.Places:
        found = self.kb.default_locations(self._name(req.individual, "individual"))
        return kn.Places(places=[pc.place_pb(p) for p in found])

    def KnownLocations(self, req: kn.IndividualRequest, ctx) -> kn.KnownLocationList:
        found = self.kb.known_locations(self._name(req.individual, "individual"))
        return kn.KnownLocationList(locations=[
            kn.KnownLocation(place=pc.entity_pb(p), property=pc.entity_pb(prop)) for p, prop in found])

    def RoomOf(self, req: kn.IndividualRequest, ctx) -> kn.MaybeEntity:
        return self._maybe(self.kb.room_of(self._name(req.individual, "individual")))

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
