"""The Knowledge service, through a real server on 127.0.0.1 and the Python client.

The facade's own tests (test_knowledge.py, test_kb_writes.py) run again here with
the client in the KB's place: the same questions must get the same answers and
the same errors over gRPC. Then what only a service has: every RPC, writes with
their ARMOR-style answer, export, limits, malformed bytes, and many clients at once.
"""

from __future__ import annotations

import importlib.util
import threading
import time
from collections import Counter
from pathlib import Path
from types import ModuleType

import grpc
import pytest
import rdflib
from google.protobuf import empty_pb2

from homekb.api import errors
from homekb.rpc.client import HomekbClient
from homekb.api.types import LiteralValue
from homekb.api.vocab import HOME_NS, HW_NS
from homekb.rpc.errors import ERROR_KEY, ServiceError
from homekb.v1 import knowledge_pb2 as kn
from homekb.v1 import knowledge_pb2_grpc, types_pb2
from homekb_server import start_server


def _facade_tests(name: str) -> ModuleType:
    """A test module of tests/kb, loaded by its path (the folders are no packages) under a
    name of its own, so that pytest does not collect its tests twice."""
    path = Path(__file__).resolve().parents[1] / "kb" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"facade_{name}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


local_tests = _facade_tests("test_knowledge")
local_write_tests = _facade_tests("test_kb_writes")

READ_TESTS = [
    "test_mug_default_places_are_the_cabinets_with_their_rooms",
    "test_books_are_kept_on_the_two_shelves",
    "test_toys_tools_and_personal_items_have_no_known_place",
    "test_a_located_object_is_in_the_room_of_its_furniture",
    "test_dl_query_with_restriction",
    "test_dl_query_forms_agree",
    "test_dl_answers_come_in_pages",
    "test_union_negation_and_value",
    "test_subclasses_superclasses_equivalents_and_direct",
    "test_direct_instances_exclude_those_of_subclasses",
    "test_table_2_1_methods",
    "test_table_2_2_methods",
    "test_unknown_names_are_named",
    "test_dl_syntax_error_has_column",
    "test_hostile_names_are_just_names",
    "test_house_is_consistent",
]
WRITE_TESTS = [
    "test_new_concept_is_understood_at_once",
    "test_inconsistent_write_is_refused_and_nothing_is_lost",
    "test_observation_write_and_retract",
    "test_functional_property_violation_names_the_triples",
]


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    srv = start_server(tmp_path_factory.mktemp("kn-data"))
    yield srv
    assert srv.terminate() == 0, srv.output()


@pytest.fixture(scope="module")
def remote(server):
    with server.client() as client:
        yield client


@pytest.fixture(scope="module")
def writes_remote(tmp_path_factory):
    """A server of its own for tests that write."""
    srv = start_server(tmp_path_factory.mktemp("kn-writes"))
    with srv.client() as client:
        yield client
    assert srv.terminate() == 0, srv.output()


@pytest.fixture(scope="module")
def stub(server):
    channel = grpc.insecure_channel(server.address)
    yield knowledge_pb2_grpc.KnowledgeStub(channel)
    channel.close()


def names(entities) -> set[str]:
    return {e.name for e in entities}


# ---------------------------------------------------------------- the facade's tests, remotely


@pytest.mark.parametrize("name", READ_TESTS)
def test_facade_read_tests_pass_over_grpc(remote, name):
    getattr(local_tests, name)(remote)


@pytest.mark.parametrize("name", WRITE_TESTS)
def test_facade_write_tests_pass_over_grpc(writes_remote, name):
    getattr(local_write_tests, name)(writes_remote)


# ---------------------------------------------------------------- every RPC


def test_every_knowledge_rpc_answers(remote, stub):
    """One call of each RPC of the service, with a checked answer (the facade tests above
    check most of them in depth)."""
    called = set()

    def call(method, request):
        called.add(method)
        return getattr(stub, method)(request, timeout=30)

    ind, cls, prop = kn.IndividualRequest, kn.ClassRequest, kn.PropertyOfIndividualRequest
    expr = kn.ClassExpressionRequest
    a = call("Query", kn.DLQuery(query="Drink and (hasDefaultLocation some Table)"))
    assert a.kind == kn.DL_KIND_INSTANCES and [e.name for e in a.results] == ["bottle_of_water"]
    assert "Cup" in {e.name for e in call("GetAllClassesOfIndividual", ind(individual="mug")).entities}
    (lit,) = call("GetDataPropValuesOfIndiv", prop(individual="milk", property="graspable")).literals
    assert lit.value == "true" and lit.datatype.endswith("boolean")
    assert "DrinkingMug" in {e.name for e in call("GetEquivalentClassesOfClassExpression",
                                                  expr(expression="Mug")).entities}
    first = call("GetFirstTypeOfIndividual", ind(individual="mug"))
    assert first.HasField("entity") and first.entity.name in {"Mug", "DrinkingMug"}
    assert "mug" in {e.name for e in call("GetIndividualsOfClass", cls(class_name="Cup")).entities}
    assert "mug" in {e.name for e in call("GetInstancesOfClassExpression",
                                          expr(expression="Cup")).entities}
    assert [e.name for e in call("GetObjectPropertyOfIndividual",
                                 prop(individual="bottle of water", property="isOn")).entities] == ["dining_table"]
    values = call("GetPropValuesOfIndiv", prop(individual="bottle of water", property="isOn")).values
    assert [v.entity.name for v in values] == ["dining_table"]
    assert "Cup" in {e.name for e in call("GetSuperClassesOfClassExpression",
                                          expr(expression="Mug", direct=True)).entities}
    assert "Mug" in {e.name for e in call("GetSubClassesOfClassExpression",
                                          expr(expression="Cup")).entities}
    assert call("IndividualBelongsToClass", kn.IndividualClassRequest(individual="mug",
                                                                       class_name="Cup")).value
    yes = {"CheckExistsClass": "Mug", "CheckIndividualExists": "milk", "ContainsADataProperty": "graspable",
           "ContainsADataType": "xsd:boolean", "ContainsAnIndividual": "sofa",
           "ContainsAnObjectProperty": "isOn", "EntityExists": "hasDefaultLocation"}
    for method, name in yes.items():
        assert call(method, kn.NameRequest(name=name)).value, method
        assert not call(method, kn.NameRequest(name="nothing_called_this")).value, method
    assert "SaladBowl" in call("GetClassesName", empty_pb2.Empty()).names
    assert "salad_bowl" in call("GetIndividualsName", empty_pb2.Empty()).names
    assert call("GetFirstInstanceOfClass", cls(class_name="Sofa")).entity.name == "sofa"
    assert call("GetImmediateSuperClassOf", cls(class_name="Mug")).HasField("entity")
    assert call("GetNameOfClassAsOntology", cls(class_name="salad bowl")).name == "SaladBowl"
    ones = {"GetOneClass": ("couch", "Sofa"), "GetOneDataProperty": ("graspable", "graspable"),
            "GetOneDataType": ("boolean", "boolean"), "GetOneIndividual": ("bottle of water", "bottle_of_water"),
            "GetOneObjectProperty": ("has default location", "hasDefaultLocation"),
            "GetOwlDatatype": ("xsd:double", "double")}
    for method, (name, local) in ones.items():
        assert call(method, kn.NameRequest(name=name)).name == local, method
    lit = call("GetOwlLiteralOfDatatype", kn.LiteralRequest(value="0.5", datatype="xsd:double"))
    assert lit.value == "0.5" and lit.datatype.endswith("double")
    assert "boolean" in {e.name for e in call("GetRangeOfDataProperty",
                                              kn.PropertyRequest(property="graspable")).entities}
    assert call("GetSuperClassesOfClass", cls(class_name="Mug")).entities
    places = call("DefaultLocations", ind(individual="novel")).places
    assert {(p.place.name, p.room.name) for p in places} == {("living_room_shelf", "living_room"),
                                                             ("bedroom_shelf", "bedroom")}
    (known,) = call("KnownLocations", ind(individual="bottle of water")).locations
    assert (known.place.name, known.property.name) == ("dining_table", "isOn")
    assert call("RoomOf", ind(individual="bottle of water")).entity.name == "living_room"
    assert not call("RoomOf", ind(individual="hammer")).HasField("entity")
    (mug,) = call("Facts", kn.IrisRequest(iris=[HW_NS + "mug"])).facts
    assert mug.entity.name == "mug" and mug.is_graspable and not mug.is_room and mug.defaults
    at = call("Position", ind(individual="kitchen"))
    assert at.HasField("x") and at.HasField("y")
    assert call("Resolve", kn.ResolveRequest(name="sofa", kind="individual")).name == "sofa"
    assert {e.name for e in call("Candidates", kn.ResolveRequest(name="sofa")).entities} == {"sofa", "Sofa"}
    assert any(e.key == "salad bowl" for e in call("Lexicon", empty_pb2.Empty()).entries)
    senses = call("AnnotationValues", kn.PropertyRequest(
        property=HOME_NS + "wordnetSense")).annotations
    assert any(a.subject.name == "Mug" for a in senses)
    (shelf,) = call("ResolvePlace", kn.PlaceTextRequest(text="on the shelf in the bedroom")).places
    assert (shelf.label, shelf.is_room, shelf.room_label) == ("shelf", False, "bedroom")
    assert "fridge" in {p.label for p in call("FurnitureIn", ind(individual="kitchen")).places}
    (table,) = call("KnownPlaces", ind(individual="hw:bottle_of_water")).places
    assert table.label == "dining table"
    report = call("Check", empty_pb2.Empty())
    assert report.is_consistent and not report.violations
    chunks = list(call("Export", kn.ExportRequest()))
    assert chunks[0].triples > 1000
    info = call("Info", empty_pb2.Empty())
    assert info.triples == chunks[0].triples and {"ontology", "world"} <= {g.graph for g in info.graphs}
    assert list(call("Graphs", empty_pb2.Empty()).graphs) == list(info.graphs)
    fact = kn.Fact(subject="hw:hammer", predicate="home:isOn", entity="hw:lobby_table")
    added = call("AssertFacts", kn.AssertRequest(facts=[fact]))
    assert added.accepted and added.count == 1 and added.is_consistent
    assert call("KnownLocations", ind(individual="hammer")).locations[0].place.name == "lobby_table"
    removed = call("RetractFacts", kn.RetractRequest(facts=[fact]))
    assert removed.accepted and removed.count == 1
    assert not call("KnownLocations", ind(individual="hammer")).locations
    asked = call("Ask", kn.AskRequest(query='has_type("salad bowl", C)'))
    assert list(asked.vars) == ["C"] and asked.rows[0].values[0].entity.name == "SaladBowl"
    assert call("Tell", kn.TellRequest(statements="is_at(hw:hammer, hw:lobby_table)")).asserted == 1
    assert call("RetractFacts", kn.RetractRequest(facts=[fact])).count == 1
    # memory: a sighting ten minutes ago, then what each memory read makes of it
    seen = time.time() - 600
    event = kn.PlaceEvent(object="hw:hammer", place="hw:lobby_table", at=seen)
    assert call("Remember", kn.RememberRequest(events=[event])).recorded == 1
    assert call("Beliefs", ind(individual="hammer")).placements[0].place.name == "lobby_table"
    was = call("WhereWas", kn.WhereWasRequest(individual="hammer", at=seen + 60)).placements
    assert [p.place.name for p in was] == ["lobby_table"]
    assert call("LastSeen", ind(individual="hammer")).placements[0].place.name == "lobby_table"
    assert "hammer" in {p.object.name for p in call("SeenAt", kn.SeenAtRequest(individual="lobby_table")).placements}
    assert "lobby_table" in {p.place.name for p in call("History", kn.HistoryRequest(individual="hammer")).placements
                             if p.HasField("place")}
    service = kn.DESCRIPTOR.services_by_name["Knowledge"]
    assert called == {m.name for m in service.methods}


def test_optional_direct_defaults_follow_the_facade(remote, stub):
    """Unset ``direct`` means what the facade's default means: most specific first type,
    stated superclasses; set, it is honoured."""
    stated = stub.GetSuperClassesOfClass(kn.ClassRequest(class_name="Mug"), timeout=30).entities
    closure = stub.GetSuperClassesOfClass(kn.ClassRequest(class_name="Mug", direct=False), timeout=30).entities
    assert {e.name for e in stated} == names(remote.get_super_classes_of_class("Mug", direct=True))
    assert {e.name for e in stated} < {e.name for e in closure}


def test_export_is_turtle_that_rdflib_reads(remote, tmp_path):
    target = tmp_path / "kb.ttl"
    n = remote.export(target)
    g = rdflib.Graph().parse(target, format="turtle")
    assert len(g) == n == remote.stats().triples
    mug = rdflib.URIRef(HW_NS + "mug")
    assert (mug, rdflib.RDF.type, rdflib.URIRef(HOME_NS + "Mug")) in g


def test_export_of_a_big_kb_comes_in_chunks(writes_remote):
    """More than one chunk of Turtle: the chunks join into one document (UTF-8 split safely)."""
    facts = [(f"hw:thing_{i}", "rdfs:label", LiteralValue(f"ding {i} – ünïcödé " + "x" * 2000, lang="de"))
             for i in range(300)]
    assert writes_remote.assert_facts(facts, graph="bulk").accepted
    text, n = writes_remote.export_turtle()
    assert len(text.encode()) > 2 * 256 * 1024
    g = rdflib.Graph().parse(data=text, format="turtle")
    assert len(g) == n
    assert (rdflib.URIRef(HW_NS + "thing_7"), rdflib.RDFS.label,
            rdflib.Literal("ding 7 – ünïcödé " + "x" * 2000, lang="de")) in g
    assert writes_remote.retract_facts(facts, graph="bulk").accepted


# ---------------------------------------------------------------- writes


def test_writes_answer_like_armor(writes_remote):
    kb = writes_remote
    ok = kb.assert_facts([("hw:hammer", "home:isOn", "hw:lobby_table"),
                          ("hw:hammer", "home:colour", LiteralValue("black"))])
    assert (ok.accepted, ok.count, ok.refusal, ok.is_consistent, ok.violations) == (True, 2, "", True, ())
    assert [p.name for p, _ in kb.known_locations("hammer")] == ["lobby_table"]
    before = kb.stats().triples
    refused = kb.assert_facts([("hw:mug", "rdf:type", "Sofa")])
    assert not refused.accepted and refused.count == 0
    assert "inconsistent" in refused.refusal and "disjoint" in refused.refusal
    assert refused.is_consistent and refused.violations == ()  # nothing was written
    assert kb.stats().triples == before
    assert not kb.individual_belongs_to_class("mug", "Sofa")
    gone = kb.retract_facts([("hw:hammer", "home:isOn", "hw:lobby_table"),
                             ("hw:hammer", "home:colour", LiteralValue("black"))])
    assert gone.accepted and gone.count == 2
    assert kb.known_locations("hammer") == []


def test_python_values_become_typed_literals(writes_remote):
    kb = writes_remote
    kb.assert_facts([("hw:hammer", "home:poseX", 1.25), ("hw:hammer", "home:poseY", 2)])
    x, = kb.get_data_prop_values_of_indiv("hammer", "home:poseX")
    assert x.to_python() == 1.25 and x.datatype.endswith("double")
    kb.retract_facts([("hw:hammer", "home:poseX", 1.25), ("hw:hammer", "home:poseY", 2)])
    assert kb.get_data_prop_values_of_indiv("hammer", "home:poseX") == []


def test_answers_follow_writes_at_once(writes_remote):
    """The server's answer cache never serves an answer older than the last write."""
    kb = writes_remote
    query = "isOn value coffee_table"
    before = names(kb.ask(query).results)
    assert "cellphone" not in before and names(kb.ask(query).results) == before
    kb.assert_facts([("hw:cellphone", "home:isOn", "hw:coffee_table")])
    assert names(kb.ask(query).results) == before | {"cellphone"}
    kb.retract_facts([("hw:cellphone", "home:isOn", "hw:coffee_table")])
    assert names(kb.ask(query).results) == before


def test_bad_writes_are_refused_with_what_was_wrong(writes_remote, server):
    kb = writes_remote
    before = kb.stats().triples
    with pytest.raises(errors.InvalidArgument, match="no facts given"):
        kb.assert_facts([])
    with pytest.raises(errors.InvalidArgument, match="reloaded from its source file"):
        kb.assert_facts([("hw:hammer", "home:isOn", "hw:sofa")], graph="world")
    with pytest.raises(errors.InvalidArgument, match="bad graph name"):
        kb.assert_facts([("hw:hammer", "home:isOn", "hw:sofa")], graph="my graph; drop")
    with pytest.raises(errors.InvalidArgument, match="fact 2: subject is empty"):
        kb.assert_facts([("hw:hammer", "home:isOn", "hw:sofa"), ("", "home:isOn", "hw:sofa")])
    with pytest.raises(errors.NotFound, match="durian"):
        kb.assert_facts([("hw:hammer", "home:isOn", "hw:sofa"), ("hw:hammer", "home:isOn", "durian")])
    stub = knowledge_pb2_grpc.KnowledgeStub(kb.channel)
    with pytest.raises(grpc.RpcError) as info:
        stub.AssertFacts(kn.AssertRequest(facts=[kn.Fact(subject="hw:hammer", predicate="home:isOn")]))
    assert info.value.code() == grpc.StatusCode.INVALID_ARGUMENT and "has no object" in info.value.details()
    assert kb.stats().triples == before  # all-or-nothing: nothing of any of them was written


# ---------------------------------------------------------------- errors and limits


def status_of(fn, *args):
    with pytest.raises(grpc.RpcError) as info:
        fn(*args, timeout=30)
    return info.value


def test_errors_map_to_status_codes(stub):
    syntax = status_of(stub.Query, kn.DLQuery(query="Drink and (hasDefaultLocation some"))
    assert syntax.code() == grpc.StatusCode.INVALID_ARGUMENT
    assert "column 35" in syntax.details()
    assert dict(syntax.trailing_metadata())[ERROR_KEY] == "dl_syntax"
    unknown = status_of(stub.GetOneIndividual, kn.NameRequest(name="durian"))
    assert unknown.code() == grpc.StatusCode.NOT_FOUND and "durian" in unknown.details()
    kind = status_of(stub.Query, kn.DLQuery(query="Drink", kind=99))
    assert kind.code() == grpc.StatusCode.INVALID_ARGUMENT and "DL_KIND_INSTANCES" in kind.details()
    empty = status_of(stub.GetOneClass, kn.NameRequest(name="  "))
    assert empty.code() == grpc.StatusCode.INVALID_ARGUMENT and empty.details() == "name is empty"
    long = status_of(stub.GetOneClass, kn.NameRequest(name="x" * 5000))
    assert long.code() == grpc.StatusCode.INVALID_ARGUMENT
    assert "5000 characters long; at most 1000" in long.details()
    huge_query = status_of(stub.Query, kn.DLQuery(query="Drink or " * 2000 + "Drink"))
    assert huge_query.code() == grpc.StatusCode.INVALID_ARGUMENT and "at most 10000" in huge_query.details()
    literal = status_of(stub.GetOwlLiteralOfDatatype, kn.LiteralRequest(value="abc", datatype="xsd:integer"))
    assert literal.code() == grpc.StatusCode.INVALID_ARGUMENT and "not a valid" in literal.details()


def test_ambiguous_names_say_so(writes_remote):
    kb = writes_remote
    kb.assert_facts([("home:GizmoA", "rdf:type", "owl:Class"),
                     ("home:GizmoA", "rdfs:label", LiteralValue("gizmo", lang="en")),
                     ("home:GizmoB", "rdf:type", "owl:Class"),
                     ("home:GizmoB", "rdfs:label", LiteralValue("gizmo", lang="en"))], graph="gizmos")
    with pytest.raises(errors.Ambiguous, match="gizmo"):
        kb.ask("gizmo")
    assert kb.ask("home:GizmoA").results == ()


def test_malformed_bytes_are_invalid_argument_not_internal(server):
    channel = grpc.insecure_channel(server.address)
    try:
        for method in ("/homekb.v1.Knowledge/Query", "/homekb.v1.Knowledge/AssertFacts",
                       "/homekb.v1.Knowledge/Export"):
            raw = (channel.unary_stream if method.endswith("Export") else channel.unary_unary)(method)
            payloads = [b"\xff\xff\xff\xff"]  # corrupt wire format
            if not method.endswith("Export"):  # a field 1 string with bad UTF-8
                payloads.append(b"\x0a\x05\xff\xfe\xfd\xfc\xfb")
            for payload in payloads:
                with pytest.raises(grpc.RpcError) as info:
                    result = raw(payload, timeout=30)
                    list(result) if method.endswith("Export") else result
                assert info.value.code() == grpc.StatusCode.INVALID_ARGUMENT, (method, payload)
                assert "malformed" in info.value.details()
    finally:
        channel.close()


def test_oversized_message_is_resource_exhausted_with_the_limit(server):
    channel = grpc.insecure_channel(server.address, options=[("grpc.max_send_message_length", -1)])
    try:
        stub = knowledge_pb2_grpc.KnowledgeStub(channel)
        big = status_of(stub.Query, kn.DLQuery(query="x" * (5 * 1024 * 1024)))
        assert big.code() == grpc.StatusCode.RESOURCE_EXHAUSTED
        assert str(4 * 1024 * 1024) in big.details()
    finally:
        channel.close()


def test_nothing_a_client_sends_is_internal(stub, remote):
    """A spread of odd requests to every kind of RPC: each gets a client error, or an answer."""
    odd = ["", " ", "\x00", "x'), halt, ('", "<>", "<not an iri", "a:b:c", ":", "home:", "'", "\"",
           "((", "some", "Drink and", "é" * 50, "\U0001F600", "inverse inverse isOn some Room",
           "isOn min -1 Room", "{}", "hasDefaultLocation value 1.5e999"]
    requests = []
    for text in odd:
        requests += [(stub.Query, kn.DLQuery(query=text, kind=k)) for k in range(5)]
        requests += [(stub.GetOneClass, kn.NameRequest(name=text)),
                     (stub.GetIndividualsOfClass, kn.ClassRequest(class_name=text)),
                     (stub.GetPropValuesOfIndiv, kn.PropertyOfIndividualRequest(individual="mug", property=text)),
                     (stub.GetOwlLiteralOfDatatype, kn.LiteralRequest(value=text, datatype="xsd:integer")),
                     (stub.GetOwlLiteralOfDatatype, kn.LiteralRequest(value="1", datatype=text)),
                     (stub.DefaultLocations, kn.IndividualRequest(individual=text)),
                     (stub.RetractFacts, kn.RetractRequest(facts=[kn.Fact(subject=text, predicate="isOn",
                                                                          entity="sofa")])),
                     (stub.AssertFacts, kn.AssertRequest(facts=[kn.Fact(
                         subject="hw:odd_thing", predicate="rdfs:label",
                         literal=types_pb2.Literal(value=text, lang=text or "en"))]))]
    before = remote.stats().triples
    codes = Counter()
    for fn, req in requests:
        try:
            reply = fn(req, timeout=30)
            codes["OK"] += 1
            if isinstance(reply, kn.WriteResult) and isinstance(req, kn.AssertRequest) and reply.accepted:
                assert stub.RetractFacts(kn.RetractRequest(facts=req.facts), timeout=30).accepted
        except grpc.RpcError as exc:
            assert exc.code() != grpc.StatusCode.INTERNAL, (req, exc.details())
            assert exc.code() != grpc.StatusCode.UNKNOWN, (req, exc.details())
            codes[exc.code().name] += 1
    assert codes["INVALID_ARGUMENT"] and codes["NOT_FOUND"]
    assert remote.stats().triples == before
    assert remote.ask("Drink").results  # still serving


# ---------------------------------------------------------------- many clients


def test_twenty_clients_fifty_queries_each_all_answers_right(server, remote):
    queries = [("Drink and (hasDefaultLocation some Table)", "instances", False),
               ("Mug", "superclasses", True), ("Drink", "subclasses", False),
               ("Table", "instances", True), ("locatedIn value kitchen", "instances", False),
               ("Mug", "equivalent", False), ("Cabinet", "instances", False)]
    expected = {q: names(remote.ask(*q).results) for q in queries}
    assert len({frozenset(v) for v in expected.values()}) == len(queries)  # all tell apart
    failures: list[str] = []
    counts = Counter()
    lock = threading.Lock()

    def client(i: int) -> None:
        with HomekbClient(server.address) as c:
            for j in range(50):
                q = queries[(i + j) % len(queries)]
                try:
                    got = names(c.ask(*q).results)
                except Exception as exc:  # noqa: BLE001 - recorded and asserted below
                    got = {f"error: {exc!r}"}
                with lock:
                    counts["answers"] += 1
                    if got != expected[q]:
                        failures.append(f"client {i} query {q}: {got} != {expected[q]}")

    threads = [threading.Thread(target=client, args=(i,)) for i in range(20)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(300)
    assert not any(t.is_alive() for t in threads)
    assert counts["answers"] == 1000
    assert failures == []


def test_service_errors_name_the_server(tmp_path):
    with HomekbClient("127.0.0.1:1", timeout=10) as c:
        with pytest.raises(ServiceError, match="cannot reach the homekb server at 127.0.0.1:1") as info:
            c.ask("Drink")
    assert info.value.status == grpc.StatusCode.UNAVAILABLE


def test_writes_on_an_inconsistent_kb_report_its_violations(tmp_path):
    """A KB made inconsistent by an import (before the server started): writes say so, and
    say it no more once the offending fact is retracted."""
    from conftest import run_homekb

    data = tmp_path / "data"
    bad = tmp_path / "bad.ttl"
    bad.write_text(f"@prefix home: <{HOME_NS}> .\n"
                   f"@prefix hw: <{HW_NS}> .\n"
                   "hw:mug a home:Sofa .\n")
    assert run_homekb("kb", "import", str(bad), data_dir=data).returncode == 0
    srv = start_server(data)
    try:
        with srv.client() as kb:
            assert any("disjoint" in v.message for v in kb.check())
            w = kb.assert_facts([("hw:hammer", "home:isOn", "hw:lobby_table")])
            assert w.accepted and not w.is_consistent
            assert any("mug" in t.s for v in w.violations for t in v.triples)
            fixed = kb.retract_facts([("hw:mug", "rdf:type", "home:Sofa")])
            assert fixed.accepted and fixed.is_consistent and fixed.violations == ()
            assert kb.check() == []
    finally:
        assert srv.terminate() == 0, srv.output()
