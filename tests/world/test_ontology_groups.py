"""The ontology's groups as people use them (issue 13): the dishes include the cutlery,
a tray is a container and a serving item; the kinds stay disjoint where they should,
and the KB, with these things in a house, is consistent."""

from __future__ import annotations

import textwrap

import pytest

from homekb.kb.knowledge import KnowledgeBase

KITCHEN = textwrap.dedent("""\
    version: 2
    world: crockery
    rooms: [{id: kitchen, class: Kitchen}]
    furniture:
      - {id: counter, class: Counter, room: kitchen}
      - {id: drawer, class: KitchenCabinet, labels: [drawer], room: kitchen}
    objects:
      - {id: fork, class: Fork, in: drawer}
      - {id: teaspoon, class: Spoon, labels: [teaspoon], in: drawer}
      - {id: plate, class: Plate, on: counter}
      - {id: mug, class: Mug, on: counter}
      - {id: tray, class: Tray, labels: [tea tray], on: counter}
      - {id: salad_bowl, class: SaladBowl, on: counter}
      - {id: water, class: BottleOfWater, labels: [water bottle], on: counter}
    """)


@pytest.fixture(scope="module")
def kb(tmp_path_factory):
    root = tmp_path_factory.mktemp("crockery")
    (root / "w.yaml").write_text(KITCHEN)
    with KnowledgeBase(root / "data", world=root / "w.yaml") as kb:
        yield kb


def names(answer) -> set[str]:
    return {e.name for e in answer.results}


def test_the_dishes_include_the_cutlery(kb):
    assert names(kb.ask("dishes")) == {"fork", "teaspoon", "plate", "mug", "salad_bowl"}
    assert names(kb.ask("tableware")) == names(kb.ask("dishes"))
    # a vessel is still no utensil: both kinds of dishes, disjoint
    assert names(kb.ask("FoodVessel and FoodUtensil")) == set()
    assert {"fork", "teaspoon"} == names(kb.ask("FoodUtensil"))


def test_a_tray_is_a_container_and_a_serving_item(kb):
    assert "tray" in names(kb.ask("Container and ServingItem"))
    assert names(kb.ask("ServingItem")) == {"tray", "salad_bowl"}
    assert {"tray", "mug", "plate", "salad_bowl", "water"} <= names(kb.ask("Container"))
    assert "tray" not in names(kb.ask("dishes"))   # served on, not eaten from
    supers = {e.name for e in kb.get_super_classes_of_class_expression("Tray")}
    assert {"Container", "ServingItem"} <= supers


def test_the_house_with_them_is_consistent(kb):
    assert kb.check() == []


def test_a_tray_that_is_also_a_plate_is_refused(kb):
    from homekb.api import errors

    with pytest.raises(errors.Inconsistent):
        kb.assert_triples([("hw:tray", "rdf:type", "home:Plate")])
    assert "tray" not in names(kb.ask("Plate"))
