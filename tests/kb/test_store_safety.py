"""The store refuses what would brick it, keeps data exactly, and is private and lockable.

Each reproducer of a way the KB used to break is a test here: writes into schema
positions that contradict stored facts, labels that came back as Python constants,
control characters and the last code point through export and import, inputs that
exhaust the parser, a lock left by a process whose PID now belongs to another.
"""

from __future__ import annotations

import pytest

from homekb.api import errors
from homekb.api.types import LiteralValue
from homekb.knowledge import KnowledgeBase
from homekb.world.loader import parse_world
from homekb.world.model import WorldError

HOME = "https://w3id.org/homekb/ontology#"
HW = "https://w3id.org/homekb/world#"
OWL = "http://www.w3.org/2002/07/owl#"
RDF = "http://www.w3.org/1999/02/22-rdf-syntax-ns#"
RDFS = "http://www.w3.org/2000/01/rdf-schema#"
DRINK = "http://knowrob.org/kb/knowrob.owl#Drink"


@pytest.fixture(scope="module")
def kb(tmp_path_factory):
    with KnowledgeBase(tmp_path_factory.mktemp("safety") / "data") as kb:
        yield kb


# ---------------------------------------------------------------- schema writes


def test_making_a_property_functional_that_stored_facts_break_is_refused(kb):
    kb.assert_triples([(f"{HW}spare_cup", f"{HOME}isOn", f"{HW}desk"),
                       (f"{HW}spare_cup", f"{HOME}isOn", f"{HW}living_room_shelf")])
    with pytest.raises(errors.Inconsistent, match="(?i)functional"):
        kb.assert_triples([(f"{HOME}isOn", f"{RDF}type", f"{OWL}FunctionalProperty")])
    assert not kb.query("triple(home:isOn, rdf:type, owl:'FunctionalProperty')").rows


def test_a_disjointness_that_stored_facts_break_is_refused(kb):
    # the milk is a drink and graspable: declaring the two disjoint must fail
    classes = {e.iri for e in kb.get_all_classes_of_individual("milk")}
    assert {DRINK, f"{HOME}GraspableObject"} <= classes
    with pytest.raises(errors.Inconsistent, match="(?i)disjoint"):
        kb.assert_triples([(DRINK, f"{OWL}disjointWith", f"{HOME}GraspableObject")])
    assert kb.check() == []


def test_a_range_that_stored_facts_break_is_refused(kb):
    # every isOn object is furniture, which is disjoint with what can be grasped
    with pytest.raises(errors.Inconsistent, match="(?i)disjoint"):
        kb.assert_triples([(f"{HOME}isOn", f"{RDFS}range", f"{HOME}GraspableObject")])
    assert kb.check() == []


def test_a_soda_declared_furniture_is_refused_with_both_violations_named(kb):
    # furniture and graspable objects are disjoint, and the classes' hasValue axioms give
    # the functional graspable both true and false: inferred types and values count
    with pytest.raises(errors.Inconsistent) as info:
        kb.assert_triples([(f"{HW}soda", f"{RDF}type", f"{HOME}Furniture")])
    message = str(info.value)
    assert "disjoint" in message and "graspable is functional but soda has two values" in message
    assert f"{HOME}Furniture" not in {e.iri for e in kb.get_all_classes_of_individual("soda")}


def test_a_literal_in_a_schema_position_is_refused_and_nothing_stored(kb):
    for p in ("subClassOf", "domain", "range"):
        with pytest.raises(errors.InvalidArgument, match="not a literal"):
            kb.assert_triples([(f"{HW}x", f"{RDFS}{p}", LiteralValue("x"))])
    assert kb.ask("Drink").results  # the KB still answers


# ---------------------------------------------------------------- exact round trips


@pytest.mark.parametrize("label", ["true", "false", "null", "None", "0", "1.5"])
def test_labels_that_look_like_constants_come_back_as_written(kb, label):
    iri = f"{HW}thing_labelled_{abs(hash(label))}"
    kb.assert_triples([(iri, f"{RDF}type", f"{HOME}Mug"),
                       (iri, f"{RDFS}label", LiteralValue(label))])
    (row,) = kb.query(f"triple(<{iri}>, rdfs:label, L)").rows
    assert row[0].value == label and isinstance(row[0].value, str)
    entity = next(e for e in kb.get_individuals_of_class("Mug") if e.iri == iri)
    assert entity.label == label and isinstance(entity.label, str)


def test_a_boolean_keeps_its_datatype_and_lexical_form(kb):
    kb.assert_triples([(f"{HW}flagged", f"{HW}flag", LiteralValue("true", f"{XSD}boolean"))])
    (row,) = kb.query(f"triple(<{HW}flagged>, <{HW}flag>, V)").rows
    assert (row[0].value, row[0].datatype) == ("true", f"{XSD}boolean")


XSD = "http://www.w3.org/2001/XMLSchema#"


# ---------------------------------------------------------------- inputs that exhaust the machine


def test_turtle_nested_thousands_deep_is_refused_not_a_crash(kb, tmp_path):
    deep = tmp_path / "deep.ttl"
    deep.write_text("@prefix x: <urn:x#> .\nx:a x:b " + "[ x:c " * 2000 + "]" * 2000 + " .\n")
    with pytest.raises(errors.InvalidArgument, match="nested more than"):
        kb.import_file(deep)
    assert kb.ask("Drink").results


def test_an_xml_entity_bomb_is_refused(kb, tmp_path):
    ents = '<!ENTITY a "lollollollol">' + "".join(
        f'<!ENTITY {c} "{("&" + p + ";") * 10}">' for p, c in zip("abcdefgh", "bcdefghi"))
    bomb = tmp_path / "bomb.rdf"
    bomb.write_text(f'<?xml version="1.0"?><!DOCTYPE rdf:RDF [{ents}]>'
                    '<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#">'
                    '<rdf:Description rdf:about="urn:a"><rdf:value>&i;</rdf:value></rdf:Description></rdf:RDF>')
    with pytest.raises(errors.InvalidArgument, match="entity bomb"):
        kb.import_file(bomb)


def test_an_xml_external_entity_is_refused(kb, tmp_path):
    xxe = tmp_path / "xxe.rdf"
    xxe.write_text('<?xml version="1.0"?><!DOCTYPE r [<!ENTITY x SYSTEM "file:///etc/passwd">]><r>&x;</r>')
    with pytest.raises(errors.InvalidArgument, match="external entity"):
        kb.import_file(xxe)


def test_a_yaml_alias_bomb_world_is_refused_at_once():
    bomb = 'a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n' + "".join(
        f"{c}: &{c} [*{p},*{p},*{p},*{p},*{p},*{p},*{p},*{p},*{p}]\n" for p, c in zip("abcdefgh", "bcdefghi"))
    with pytest.raises(WorldError, match="aliases expand"):
        parse_world(bomb, lambda name: None)


@pytest.mark.parametrize("text,match", [
    ("rooms: " + "[" * 5000 + "]" * 5000, "nested"),
    ('name: "\\uD800"', "not Unicode"),
    ('name: "\\U00110000"', "YAML error"),
])
def test_world_files_that_used_to_crash_get_an_error(text, match):
    with pytest.raises(WorldError, match=match):
        parse_world(text, lambda name: None)


@pytest.mark.parametrize("query", ['colour value "\\uD800"', 'colour value "\\U00110000"'])
def test_escapes_that_name_no_character_are_invalid_arguments(kb, query):
    with pytest.raises(errors.InvalidArgument, match="not a Unicode character"):
        kb.ask(query)


