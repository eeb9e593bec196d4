"""One contract, two implementations: the facade in this process and the client over a real
``homekb serve`` (127.0.0.1, a free port), both on the thesis house.

Every declared read method is called with real arguments on both and must give equal
answers (a declared read without a case here fails the coverage test); errors come back as
the same exception types with the same message; and the behaviour the sim and the dialog
rely on holds on either (``impl`` runs each such test on both).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from homekb.api import errors
from homekb.api.protocol import KnowledgeAPI, declared_methods
from homekb.api.types import Place
from homekb.api.vocab import HOME_NS, HW_NS
from homekb.kb.knowledge import KnowledgeBase
from homekb.lang.answers import parse_answer
from homekb.lang.grounding import Grounder
from homekb.rpc.client import HomekbClient
from homekb_server import start_server

HOME, HW = HOME_NS, HW_NS

#: declared read method -> calls (args, kwargs) with real arguments on the thesis house
READS: dict[str, list[tuple[tuple[Any, ...], dict[str, Any]]]] = {
    "ask": [(("Drink and (hasDefaultLocation some Table)",), {}), (("Mug", "superclasses", True), {}),
            (("Drink",), {"kind": "subclasses"}), (("Mug",), {"kind": "equivalent"}),
            (("Table",), {"direct": True})],
    "query": [(('instance_of(X, "drink"), is_at(X, P)',), {}), (('has_type("salad bowl", C)',), {}),
              (("get_classes_name(N)",), {"limit": 3}), (("triple(hw:mug, P, O)",), {})],
    "get_all_classes_of_individual": [(("mug",), {})],
    "get_data_prop_values_of_indiv": [(("milk", "graspable"), {}), (("hammer", "home:poseX"), {})],
    "get_equivalent_classes_of_class_expression": [(("Mug",), {}), (("Mug",), {"direct": True})],
    "get_first_type_of_individual": [(("mug",), {}), (("mug", False), {})],
    "get_individuals_of_class": [(("Cup",), {}), (("Table",), {"direct": True})],
    "get_instances_of_class_expression": [(("Cup and (hasDefaultLocation some Cabinet)",), {})],
    "get_object_property_of_individual": [(("bottle of water", "locatedIn"), {})],
    "get_prop_values_of_indiv": [(("mug", "colour"), {}), (("bottle of water", "isOn"), {})],
    "get_super_classes_of_class_expression": [(("Mug",), {"direct": True}), (("Mug",), {})],
    "get_sub_classes_of_class_expression": [(("Cup",), {})],
    "individual_belongs_to_class": [(("mug", "DrinkingVessel"), {}), (("mug", "Furniture"), {})],
    "check_exists_class": [(("Mug",), {}), (("Durian",), {})],
    "check_individual_exists": [(("milk",), {}), (("DrinkingVessel",), {})],
    "contains_a_data_property": [(("graspable",), {}), (("isOn",), {})],
    "contains_a_data_type": [(("xsd:boolean",), {})],
    "contains_an_individual": [(("sofa",), {})],
    "contains_an_object_property": [(("isOn",), {}), (("graspable",), {})],
    "entity_exists": [(("hasDefaultLocation",), {}), (("nothing_called_this",), {})],
    "get_classes_name": [((), {})],
    "get_first_instance_of_class": [(("Sofa",), {})],
    "get_immediate_super_class_of": [(("Mug",), {})],
    "get_individuals_name": [((), {})],
    "get_name_of_class_as_ontology": [(("salad bowl",), {})],
    "get_one_class": [(("couch",), {})],
    "get_one_data_property": [(("graspable",), {})],
    "get_one_data_type": [(("boolean",), {})],
    "get_one_individual": [(("bottle of water",), {})],
    "get_one_object_property": [(("has default location",), {})],
    "get_owl_datatype": [(("xsd:double",), {})],
    "get_owl_literal_of_datatype": [(("0.5", "xsd:double"), {}), (("42", "xsd:integer"), {})],
    "get_range_of_data_property": [(("graspable",), {})],
    "get_super_classes_of_class": [(("Mug",), {}), (("Mug",), {"direct": False})],
    "default_locations": [(("mug",), {}), (("novel",), {}), (("hammer",), {})],
    "room_of": [(("bottle of water",), {}), (("hammer",), {})],
    "known_locations": [(("bottle of water",), {}), (("hammer",), {})],
    "facts": [(([HW + "mug", HW + "kitchen", HW + "bottle_of_water", HW + "sofa", HW + "hammer"],), {}),
              (([],), {})],
    "position": [(("sofa",), {}), (("kitchen",), {}), (("mug",), {})],
    "resolve": [(("sofa",), {"kind": "individual"}), (("Mug",), {"kind": "class"}), (("hw:kitchen",), {})],
    "candidates": [(("sofa",), {}), (("sofa",), {"kind": "class"}), (("durian",), {})],
    "lexicon": [((), {})],
    "annotation_values": [((HOME + "wordnetSense",), {})],
    "resolve_place": [(("in the kitchen",), {}), (("on the shelf in the bedroom",), {}), (("the shelf",), {}),
                      (("the sofa",), {})],
    "furniture_in": [(("kitchen",), {}), ((HW + "bedroom",), {})],
    "known_places": [(("bottle of water",), {}), ((HW + "mug",), {})],
    "check": [((), {})],
    "graphs": [((), {})],
    "beliefs": [(("bottle of water",), {}), (("hammer",), {})],
    "where_was": [(("bottle of water", 1.0e9), {})],
    "last_seen": [(("bottle of water",), {})],
    "seen_at": [(("kitchen",), {}), (("dining table",), {"since": 1.0e9, "until": 2.0e9})],
    "history": [(("bottle of water",), {}), (("bottle of water",), {"limit": 1})],
}

#: read methods whose answer names the machine it runs on: compared on the rest
PARTIAL = {"stats": lambda s: (s.triples, s.graphs)}

#: calls that must fail the same way on both: the exception type and its message
ERRORS: list[tuple[str, tuple[Any, ...], type[Exception]]] = [
    ("get_one_individual", ("durian",), errors.NotFound),
    ("ask", ("Drnk",), errors.NotFound),
    ("ask", ("nope:Thing",), errors.NotFound),
    ("get_all_classes_of_individual", ("durian",), errors.NotFound),
    ("ask", ("Drink and (hasDefaultLocation some",), errors.DLSyntaxError),
    ("get_instances_of_class_expression", ("Drink and (hasDefaultLocation some",), errors.DLSyntaxError),
    ("resolve", ("sofa",), errors.Ambiguous),
    ("get_owl_literal_of_datatype", ("abc", "xsd:integer"), errors.InvalidArgument),
    ("ask", ("Drink", "siblings"), errors.InvalidArgument),
    ("resolve_place", ("I don't know",), errors.PlaceNotUnderstood),
    ("resolve_place", ("purple monkey dishwasher",), errors.PlaceNotUnderstood),
    ("resolve_place", ("in the durian",), errors.PlaceNotUnderstood),
    ("resolve_place", ("the mug",), errors.PlaceNotUnderstood),
    ("furniture_in", ("durian",), errors.NotFound),
    ("known_places", ("durian",), errors.NotFound),
    ("query", ("has_type(durian, C)",), errors.NotFound),
    ("query", ("resolve(sofa, any, E)",), errors.Ambiguous),
    ("query", ("shell('rm -rf /')",), errors.InvalidArgument),
    ("query", ("label(X, L); halt",), errors.InvalidArgument),
    ("tell", ("has_type(X, home:Mug)",), errors.InvalidArgument),
]


@pytest.fixture(scope="module")
def facade(tmp_path_factory) -> Iterator[KnowledgeBase]:
    with KnowledgeBase(tmp_path_factory.mktemp("contract-local")) as kb:
        yield kb


@pytest.fixture(scope="module")
def client(tmp_path_factory) -> Iterator[HomekbClient]:
    server = start_server(tmp_path_factory.mktemp("contract-server"))
    try:
        with server.client() as c:
            yield c
    finally:
        assert server.terminate() == 0, server.output()


@pytest.fixture(params=["facade", "client"])
def impl(request) -> KnowledgeAPI:
    return request.getfixturevalue(request.param)


def _cases():
    for name, calls in READS.items():
        for i, (args, kwargs) in enumerate(calls):
            yield pytest.param(name, args, kwargs, id=f"{name}-{i}")


# ---------------------------------------------------------------- equal answers


def test_every_declared_read_has_a_case():
    reads = {d.name for d in declared_methods() if d.read_only}
    assert set(READS) | set(PARTIAL) == reads


@pytest.mark.parametrize("name,args,kwargs", list(_cases()))
def test_both_give_equal_answers(facade, client, name, args, kwargs):
    local = getattr(facade, name)(*args, **kwargs)
    remote = getattr(client, name)(*args, **kwargs)
    assert remote == local
    assert type(remote) is type(local)


@pytest.mark.parametrize("name", sorted(PARTIAL))
def test_both_give_equal_answers_where_the_machine_does_not_show(facade, client, name):
    part = PARTIAL[name]
    assert part(getattr(client, name)()) == part(getattr(facade, name)())


@pytest.mark.parametrize("name,args,error", ERRORS, ids=[f"{n}-{a[0][:20]}" for n, a, _ in ERRORS])
def test_both_fail_alike(facade, client, name, args, error):
    with pytest.raises(error) as local:
        getattr(facade, name)(*args)
    with pytest.raises(error) as remote:
        getattr(client, name)(*args)
    assert type(remote.value) is type(local.value)
    assert str(remote.value) == str(local.value)


# ---------------------------------------------------------------- what callers rely on, on either


def test_implements_the_protocol(impl):
    assert isinstance(impl, KnowledgeAPI)


def test_a_dl_syntax_error_says_its_column(impl):
    with pytest.raises(errors.DLSyntaxError) as info:
        impl.ask("Drink and (hasDefaultLocation some")
    assert info.value.column == 35


def test_a_spoken_place_is_grounded_as_furniture_or_room(impl):
    (shelf,) = impl.resolve_place("on the shelf in the bedroom")
    assert shelf == Place(HW + "bedroom_shelf", "shelf", False, "bedroom")
    assert shelf.describe() == "the shelf in the bedroom"
    (kitchen,) = impl.resolve_place("in the kitchen")
    assert kitchen.is_room and kitchen.room_label is None and kitchen.describe() == "the kitchen"
    shelves = impl.resolve_place("the shelf")
    assert {p.iri for p in shelves} == {HW + "bedroom_shelf", HW + "living_room_shelf"}


def test_an_answer_that_names_no_place_is_not_understood(impl):
    for text in ("I don't know", "", "the mug"):
        with pytest.raises(errors.PlaceNotUnderstood):
            impl.resolve_place(text)
    assert issubclass(errors.PlaceNotUnderstood, errors.InvalidArgument)


def test_a_rooms_furniture_and_where_an_object_is_believed(impl):
    kitchen = impl.furniture_in("kitchen")
    assert kitchen and all(not p.is_room and p.room_label == "kitchen" for p in kitchen)
    assert {p.iri for p in kitchen} == {p.iri for p in impl.furniture_in(HW + "kitchen")}
    assert HW + "fridge" in {p.iri for p in kitchen}
    (table,) = impl.known_places("bottle of water")
    assert table.iri == HW + "dining_table" and table.room_label == "living room"
    assert impl.known_places("hammer") == []


def test_facts_and_names_for_grounding(impl):
    facts = impl.facts([HW + "mug", HW + "kitchen"])
    assert set(facts) == {HW + "mug", HW + "kitchen"}
    assert facts[HW + "mug"].is_graspable and not facts[HW + "mug"].is_room
    assert facts[HW + "kitchen"].is_room and facts[HW + "kitchen"].x is not None
    assert impl.resolve("sofa", kind="individual").iri == HW + "sofa"
    assert {e.iri for e in impl.candidates("sofa")} == {HW + "sofa", HOME + "Sofa"}
    assert ("sofa", HW + "sofa", "individual") in impl.lexicon()
    senses = impl.annotation_values(HOME + "wordnetSense")
    assert senses and all(".n." in sense.value for _, sense in senses)  # WordNet synsets, e.g. mug.n.04
    position = impl.position("kitchen")
    assert set(position) == {"x", "y"} and impl.position("mug") == {}


@pytest.mark.parametrize("text,expects,role", [("on the shelf in the bedroom", "place", "location"),
                                               ("a drink", "thing", "object"),
                                               ("the books", "thing", "object")])
def test_grounding_runs_over_either_and_finds_the_same(facade, client, text, expects, role):
    """Grounding takes any KnowledgeAPI: over the client it finds what it finds in-process."""
    phrase = parse_answer(text, expects=expects).phrase
    local = Grounder(facade).ground(phrase, role)
    assert local.members
    assert Grounder(client).ground(phrase, role) == local
