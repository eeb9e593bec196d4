"""The knowledge facade on the thesis house: what the robot can ask and what it gets.

Every answer here is inferred by the Prolog reasoner from kb/ontology/home.ttl and
kb/worlds/thesis_house.yaml; the tests assert what a user of the robot would notice.
"""

from __future__ import annotations

import pytest

from homekb.api import errors
from homekb.api.types import Entity, LiteralValue
from homekb.api.errors import DLSyntaxError
from homekb.api.vocab import HOME_NS as HOME
from homekb.api.vocab import HW_NS as HW
from homekb.api.vocab import KNOWROB_NS as KNOWROB


def names(entities) -> set[str]:
    return {e.name for e in entities}


# ---------------------------------------------------------------- inherited knowledge


def test_mug_default_places_are_the_cabinets_with_their_rooms(house_kb):
    cands = house_kb.default_locations("mug")
    assert cands, "Mug hasDefaultLocation some Cabinet gives the cabinets"
    for c in cands:
        assert house_kb.individual_belongs_to_class(c.place.name, "Cabinet")
        assert c.room is not None
        assert house_kb.individual_belongs_to_class(c.room.name, "Room")
    cabinets = names(house_kb.ask("Cabinet").results)
    assert {c.place.name for c in cands} <= cabinets
    assert "kitchen_cabinet" in {c.place.name for c in cands}
    assert {c.place.name: c.room.name for c in cands}["kitchen_cabinet"] == "kitchen"


def test_books_are_kept_on_the_two_shelves(house_kb):
    cands = house_kb.default_locations("novel")
    assert {(c.place.name, c.room.name) for c in cands} == {
        ("living_room_shelf", "living_room"), ("bedroom_shelf", "bedroom")}


def test_toys_tools_and_personal_items_have_no_known_place(house_kb):
    for obj in ("rubiks cube", "hammer", "wallet", "cellphone"):
        assert house_kb.default_locations(obj) == [], obj
        assert house_kb.known_locations(obj) == [], obj


def test_a_located_object_is_in_the_room_of_its_furniture(house_kb):
    (place, prop), = house_kb.known_locations("bottle of water")
    assert place.name == "dining_table" and prop.name == "isOn"
    room = house_kb.room_of("bottle of water")
    assert room is not None and room == house_kb.room_of("dining table")


def test_dl_query_with_restriction(house_kb):
    answer = house_kb.ask("Drink and (hasDefaultLocation some Table)")
    assert answer.kind == "instances"
    drinks = names(house_kb.ask("Drink").results)
    assert names(answer.results) and names(answer.results) <= drinks
    for e in answer.results:
        assert any(house_kb.individual_belongs_to_class(c.place.name, "Table")
                   for c in house_kb.default_locations(e.name))


def test_dl_query_forms_agree(house_kb):
    by_label = names(house_kb.ask("Drink").results)
    by_prefixed = names(house_kb.ask("knowrob:Drink").results)
    by_iri = names(house_kb.ask(f"<{KNOWROB}Drink>").results)
    by_altlabel = names(house_kb.ask("beverage").results)
    assert by_label == by_prefixed == by_iri == by_altlabel
    assert {"milk", "bottle_of_wine", "bottle_of_water"} <= by_label


def test_union_negation_and_value(house_kb):
    located = names(house_kb.ask("Furniture or Room").results)
    assert "kitchen" in located and "sofa" in located and "mug" not in located
    not_furniture = names(house_kb.ask("HumanScaleObject and not Furniture").results)
    assert "mug" in not_furniture and "sofa" not in not_furniture
    in_kitchen = names(house_kb.ask("locatedIn value kitchen").results)
    assert "kitchen_cabinet" in in_kitchen and "sofa" not in in_kitchen


def test_subclasses_superclasses_equivalents_and_direct(house_kb):
    direct = names(house_kb.ask("Mug", kind="superclasses", direct=True).results)
    all_supers = names(house_kb.ask("Mug", kind="superclasses").results)
    assert direct < all_supers
    assert "Cup" in direct and "HumanScaleObject" in all_supers and "HumanScaleObject" not in direct
    assert "DrinkingMug" in names(house_kb.ask("Mug", kind="equivalent").results)
    subs = names(house_kb.ask("Drink", kind="subclasses").results)
    assert {"Milk", "Wine", "Water"} <= subs
    assert "Drink" not in subs


def test_direct_instances_exclude_those_of_subclasses(house_kb):
    all_tables = names(house_kb.ask("Table").results)
    direct = names(house_kb.ask("Table", direct=True).results)
    assert direct <= all_tables
    assert "coffee_table" in all_tables
    assert "coffee_table" not in direct  # it is a CoffeeTable, a strict subclass


# ---------------------------------------------------------------- Table 2.1 and 2.2


def test_table_2_1_methods(house_kb):
    kb = house_kb
    classes = names(kb.get_all_classes_of_individual("mug"))
    assert {"Mug", "Cup", "DrinkingVessel", "HumanScaleObject"} <= classes
    (graspable,) = kb.get_data_prop_values_of_indiv("milk", "graspable")
    assert isinstance(graspable, LiteralValue) and graspable.to_python() is True
    assert "DrinkingMug" in names(kb.get_equivalent_classes_of_class_expression("Mug"))
    assert kb.get_first_type_of_individual("mug").name in {"Mug", "DrinkingMug"}
    assert "mug" in names(kb.get_individuals_of_class("Cup"))
    assert "mug" in names(kb.get_instances_of_class_expression("Cup and (hasDefaultLocation some Cabinet)"))
    assert names(kb.get_object_property_of_individual("bottle of water", "isOn")) == {"dining_table"}
    assert "living_room" in names(kb.get_object_property_of_individual("bottle of water", "locatedIn"))
    values = kb.get_prop_values_of_indiv("mug", "colour")
    assert values and all(isinstance(v, LiteralValue) for v in values)
    assert all(isinstance(v, Entity) for v in kb.get_prop_values_of_indiv("bottle of water", "isOn"))
    assert "Cup" in names(kb.get_super_classes_of_class_expression("Mug", direct=True))
    assert "Mug" in names(kb.get_sub_classes_of_class_expression("Cup"))
    assert kb.individual_belongs_to_class("mug", "DrinkingVessel")
    assert not kb.individual_belongs_to_class("mug", "Furniture")


def test_table_2_2_methods(house_kb):
    kb = house_kb
    assert kb.check_exists_class("Mug") and not kb.check_exists_class("Durian")
    assert kb.check_individual_exists("milk") and not kb.check_individual_exists("DrinkingVessel")
    assert kb.contains_a_data_property("graspable") and not kb.contains_a_data_property("isOn")
    assert kb.contains_an_object_property("isOn") and not kb.contains_an_object_property("graspable")
    assert kb.contains_a_data_type("xsd:boolean") and kb.contains_an_individual("sofa")
    assert kb.entity_exists("hasDefaultLocation") and not kb.entity_exists("nothing_called_this")
    assert "SaladBowl" in kb.get_classes_name()
    assert "salad_bowl" in kb.get_individuals_name()
    assert kb.get_first_instance_of_class("Sofa").name == "sofa"
    assert kb.get_immediate_super_class_of("Mug") is not None
    assert kb.get_name_of_class_as_ontology("salad bowl") == "SaladBowl"
    assert kb.get_one_class("couch").name == "Sofa"
    assert kb.get_one_data_property("graspable").iri == HOME + "graspable"
    assert kb.get_one_object_property("has default location").iri == HOME + "hasDefaultLocation"
    assert kb.get_one_individual("bottle of water").iri == HW + "bottle_of_water"
    assert kb.get_one_data_type("boolean").name == "boolean"
    assert kb.get_owl_datatype("xsd:double").name == "double"
    lit = kb.get_owl_literal_of_datatype("0.5", "xsd:double")
    assert lit.to_python() == 0.5
    with pytest.raises(errors.InvalidArgument, match="not a valid"):
        kb.get_owl_literal_of_datatype("abc", "xsd:integer")
    assert "boolean" in names(kb.get_range_of_data_property("graspable"))
    stated = names(kb.get_super_classes_of_class("Mug", direct=True))
    closure = names(kb.get_super_classes_of_class("Mug", direct=False))
    assert stated and stated <= closure


# ---------------------------------------------------------------- errors


def test_unknown_names_are_named(house_kb):
    with pytest.raises(errors.NotFound, match="unknown class 'Drnk'"):
        house_kb.ask("Drnk")
    with pytest.raises(errors.NotFound, match="unknown individual"):
        house_kb.get_all_classes_of_individual("durian")
    with pytest.raises(errors.NotFound, match="unknown prefix"):
        house_kb.ask("nope:Thing")


def test_ambiguous_name_is_reported(house_kb):
    with pytest.raises(errors.Ambiguous, match="sofa"):
        house_kb.resolve("sofa")
    assert house_kb.resolve("sofa", kind="individual").name == "sofa"


def test_dl_syntax_error_has_column(house_kb):
    with pytest.raises(DLSyntaxError) as info:
        house_kb.ask("Drink and (hasDefaultLocation some")
    assert info.value.column == 35


def test_hostile_names_are_just_names(house_kb):
    before = house_kb.stats().triples
    for text in ["x'), halt, ('", "'x''), halt, ('''", "a\"), halt. %"]:
        with pytest.raises((errors.NotFound, DLSyntaxError)):
            house_kb.ask(text)
        with pytest.raises(errors.NotFound):
            house_kb.get_one_individual(text)
    assert house_kb.stats().triples == before
    assert house_kb.ask("Drink").results  # the engine is still alive


def test_bad_kind_is_invalid_argument(house_kb):
    with pytest.raises(errors.InvalidArgument):
        house_kb.ask("Drink", kind="siblings")


def test_dl_answers_come_in_pages(house_kb):
    whole = house_kb.ask("GraspableObject")
    assert whole.total is None and len(whole.results) > 20
    in_order = sorted(whole.results, key=lambda e: e.iri)
    pages, offset = [], 0
    while True:
        page = house_kb.ask("GraspableObject", limit=7, offset=offset)
        assert (page.total, page.offset) == (len(whole.results), offset)
        if not page.results:
            break
        assert len(page.results) <= 7
        pages.extend(page.results)
        offset += 7
    assert pages == in_order                         # every answer once, in IRI order
    bare = house_kb.ask("GraspableObject", limit=5, offset=2, labels=False)
    assert [e.iri for e in bare.results] == [e.iri for e in in_order[2:7]]
    assert {e.label for e in bare.results} == {""} and all(e.name for e in bare.results)
    rest = house_kb.ask("GraspableObject", offset=len(whole.results) - 3)  # no limit: to the end
    assert rest.results == tuple(in_order[-3:])
    subs = house_kb.ask("Furniture", kind="subclasses", limit=4)
    assert subs.results == tuple(sorted(house_kb.ask("Furniture", kind="subclasses").results,
                                        key=lambda e: e.iri)[:4])


@pytest.mark.parametrize("page", [{"limit": 0}, {"limit": 100_001}, {"offset": -1}, {"limit": True}])
def test_bad_page_is_invalid_argument(house_kb, page):
    with pytest.raises(errors.InvalidArgument, match="limit|offset"):
        house_kb.ask("Drink", **page)


# ---------------------------------------------------------------- writes and consistency


def test_house_is_consistent(house_kb):
    assert house_kb.check() == []


def test_graphs_are_listed_by_name(house_kb):
    """The same KB lists its graphs in the same order in every process (the store's own
    order follows its hash table, so a server and a local KB disagreed)."""
    names = [g.graph for g in house_kb.graphs()]
    assert {"ontology", "world"} <= set(names)
    assert names == sorted(names)
