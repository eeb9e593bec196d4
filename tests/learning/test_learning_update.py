"""The ontology update (thesis 3.3.2, 3.6) on the thesis house: which classes are made,
where they hang, the instance and its place, and refusals that change nothing."""

from __future__ import annotations

import pytest

from homekb.api import errors
from homekb.learning.senses import senses_of
from homekb.learning.update import HSO, LEARNED_GRAPH, apply_update, parse_where, plan_update, _triples

HOME = "https://w3id.org/homekb/ontology#"
KNOWROB = "http://knowrob.org/kb/knowrob.owl#"


def sense(word, synset):
    return next(s for s in senses_of(word) if s.synset == synset)


def test_four_new_classes_then_human_scale_object(fresh_kb):
    plan = plan_update(fresh_kb, "washer", sense("washer", "washer.n.02"))
    assert [(c.label, c.synset) for c in plan.classes] == [
        ("washer", "washer.n.02"), ("seal", "seal.n.08"), ("fastener", "fastener.n.02"),
        ("restraint", "restraint.n.06")]
    assert [c.parent for c in plan.classes] == [c.iri for c in plan.classes[1:]] + [HSO]
    assert plan.attached_to.iri == HSO
    # the washing machine's "washer" (washer.n.03) is a homonym, not this class
    assert plan.classes[0].iri == HOME + "Washer"
    assert plan.graspable


def test_stop_at_the_class_with_the_same_wordnet_sense(fresh_kb):
    plan = plan_update(fresh_kb, "drill", sense("drill", "drill.n.01"))
    assert [c.label for c in plan.classes] == ["drill"]
    assert plan.attached_to.iri == HOME + "Tool"   # home:Tool carries tool.n.01


def test_stop_at_a_class_with_the_label(fresh_kb):
    plan = plan_update(fresh_kb, "wrench", sense("wrench", "wrench.n.03"))
    assert [c.label for c in plan.classes] == ["wrench"]
    assert plan.attached_to.iri == KNOWROB + "HandTool"   # "hand tool", no sense of its own
    assert plan.classes[0].alt_labels == ("spanner",)


def test_a_known_word_in_a_known_sense_makes_no_class(fresh_kb):
    plan = plan_update(fresh_kb, "pen", sense("pen", "pen.n.01"))
    assert plan.classes == [] and plan.word_class == HOME + "Pen"
    machine = plan_update(fresh_kb, "washer", sense("washer", "washer.n.03"))
    assert machine.word_class == HOME + "WashingMachine"
    assert machine.graspable is False           # furniture is not picked up


def test_no_wordnet_sense_makes_a_plain_object(fresh_kb):
    plan = plan_update(fresh_kb, "gizmo", None)
    assert [(c.label, c.parent) for c in plan.classes] == [("gizmo", HSO)]


WHERE = [
    ("on the sideboard", "isOn", "sideboard"),
    ("It is on the sideboard.", "isOn", "sideboard"),
    ("in the bedroom", "inRoom", "bedroom"),
    ("inside the kitchen cabinet", "isInside", "kitchen_cabinet"),
    ("on the shelf in the bedroom", "isOn", "bedroom_shelf"),
]


def test_where_the_user_says(fresh_kb):
    for text, prop, place in WHERE:
        p = parse_where(fresh_kb, text)
        assert (p.property, p.place.name) == (HOME + prop, place), text
    assert parse_where(fresh_kb, "I don't know") is None
    with pytest.raises(errors.InvalidArgument, match="which shelf"):
        parse_where(fresh_kb, "on the shelf")
    with pytest.raises(errors.NotFound, match="moon"):
        parse_where(fresh_kb, "on the moon")
    with pytest.raises(errors.InvalidArgument):
        parse_where(fresh_kb, "x'), halt, ('")


def test_apply_is_one_journaled_change_that_survives_a_restart(tmp_path):
    from homekb.kb.knowledge import KnowledgeBase

    with KnowledgeBase(tmp_path / "data") as kb:
        plan = plan_update(kb, "washer", sense("washer", "washer.n.02"), parse_where(kb, "on the sofa"))
        assert apply_update(kb, plan) == len(plan.triples)
        assert not kb.check()
    with KnowledgeBase(tmp_path / "data") as kb:
        assert {g.graph for g in kb.graphs()} >= {LEARNED_GRAPH}
        assert {e.iri for e in kb.get_super_classes_of_class_expression("home:Washer")} >= {
            HOME + "Seal", HOME + "Fastener", HOME + "Restraint", HSO}
        assert [e.name for e in kb.get_object_property_of_individual("hw:washer", "home:isOn")] == ["sofa"]
        assert kb.individual_belongs_to_class("hw:washer", "home:GraspableObject")
        # a second washer gets its own instance, of the class now known by its sense
        again = plan_update(kb, "washer", sense("washer", "washer.n.02"))
        assert again.classes == [] and again.word_class == HOME + "Washer"
        assert again.instance == "https://w3id.org/homekb/world#washer_2"


def test_an_inconsistent_update_is_refused_and_writes_nothing(fresh_kb):
    plan = plan_update(fresh_kb, "washer", sense("washer", "washer.n.03"))
    plan.graspable = True                      # a graspable washing machine: Furniture says no
    plan.triples = _triples(plan)
    def sizes():
        return {g.graph: g.triples for g in fresh_kb.graphs() if g.triples}

    before = sizes()
    with pytest.raises(errors.Inconsistent, match="nothing was saved"):
        apply_update(fresh_kb, plan)
    assert sizes() == before
    assert not fresh_kb.check()
