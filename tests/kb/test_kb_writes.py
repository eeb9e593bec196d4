"""Writes to the KB: new concepts, observations, refused inconsistent changes.

Each test has its own data directory (``fresh_kb``), so writes never leak between tests.
"""

from __future__ import annotations

import pytest

from homekb.api import errors
from homekb.api.types import LiteralValue


def names(entities) -> set[str]:
    return {e.name for e in entities}


def test_new_concept_is_understood_at_once(fresh_kb):
    kb = fresh_kb
    assert not kb.check_exists_class("Wrench")
    kb.assert_triples([
        ("home:Wrench", "rdf:type", "owl:Class"),
        ("home:Wrench", "rdfs:subClassOf", "Tool"),
        ("home:Wrench", "rdfs:label", LiteralValue("wrench", lang="en")),
        ("home:Wrench", "skos:altLabel", LiteralValue("spanner", lang="en")),
        ("hw:wrench1", "rdf:type", "home:Wrench"),
    ], graph="learned")
    assert kb.get_one_class("spanner").name == "Wrench"
    assert "wrench1" in names(kb.ask("Tool").results)


def test_inconsistent_write_is_refused_and_nothing_is_lost(fresh_kb):
    kb = fresh_kb
    before = kb.stats().triples
    with pytest.raises(errors.Inconsistent, match="disjoint"):
        kb.assert_triples([("hw:mug", "rdf:type", "Sofa")])
    assert kb.stats().triples == before
    assert not kb.individual_belongs_to_class("mug", "Sofa")
    assert kb.check() == []


def test_observation_write_and_retract(fresh_kb):
    kb = fresh_kb
    assert kb.known_locations("hammer") == []
    kb.assert_triples([("hw:hammer", "home:isOn", "hw:lobby_table")])
    (place, _), = kb.known_locations("hammer")
    assert place.name == "lobby_table"
    assert kb.room_of("hammer").name == "lobby"
    kb.retract_triples([("hw:hammer", "home:isOn", "hw:lobby_table")])
    assert kb.known_locations("hammer") == []


def test_functional_property_violation_names_the_triples(fresh_kb):
    kb = fresh_kb
    with pytest.raises(errors.Inconsistent, match="functional"):
        kb.assert_triples([("hw:milk", "home:graspable", False)])
    assert kb.check() == []


@pytest.mark.parametrize("predicate", ["rdfs:subClassOf", "rdf:type", "owl:disjointWith", "home:isOn"])
def test_a_literal_where_a_resource_goes_is_refused_and_the_kb_still_answers(fresh_kb, predicate):
    """A literal object of a schema predicate or an object property used to be stored, and
    every query after it failed ("expected atomic, got literal(...)"), restart included."""
    before = fresh_kb.stats().triples
    with pytest.raises(errors.InvalidArgument, match="takes a class, property or individual, not a literal"):
        fresh_kb.assert_triples([("hw:mug", predicate, LiteralValue("x", "xsd:string"))])
    with pytest.raises(errors.InvalidArgument, match="not a literal"):
        fresh_kb.tell(f'triple(hw:mug, {predicate}, "x"^^xsd:string)')
    assert fresh_kb.stats().triples == before
    assert "milk" in names(fresh_kb.ask("Drink").results)


def test_a_literal_of_an_annotation_or_data_property_is_still_written(fresh_kb):
    written = fresh_kb.assert_triples([("hw:mug", "rdfs:comment", LiteralValue("a note", "xsd:string")),
                                       ("hw:mug", "home:colour", LiteralValue("red"))])
    assert written == 2
    assert "red" in {v.value for v in fresh_kb.get_data_prop_values_of_indiv("mug", "home:colour")}
