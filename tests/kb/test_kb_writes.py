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
