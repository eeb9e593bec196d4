"""Two data directories opened one after the other in one process answer each for itself.

rdf_db's generation starts again after a reset, so answers tabled and names indexed
for the first store were taken for the second one's (its names resolved to the first
world's individuals).
"""

from __future__ import annotations

from homekb.knowledge import KnowledgeBase

SMALL_WORLD = """\
version: 2
world: den_only
rooms:
  - {id: den, class: LivingRoom}
furniture:
  - {id: reading_table, class: Table, room: den, size: [1.0, 0.6, 0.7]}
objects:
  - {id: teacup, class: Cup, on: reading_table}
person: {room: den}
robot: {room: den}
"""


def test_a_second_store_is_not_answered_from_the_first(tmp_path):
    with KnowledgeBase(tmp_path / "thesis") as kb:
        assert kb.check_individual_exists("soda")
        assert any(e.name == "soda" for e in kb.ask("Drink").results)
    world = tmp_path / "small.yaml"
    world.write_text(SMALL_WORLD)
    with KnowledgeBase(tmp_path / "small", world=world) as kb:
        assert not kb.check_individual_exists("soda")
        assert not kb.ask("Drink").results
        assert [e.name for e in kb.get_individuals_of_class("Cup")] == ["teacup"]


def test_names_are_not_taken_from_a_store_at_the_same_generation(tmp_path):
    # the same number of changes in both stores: the second reaches the generation at
    # which the first one's names were indexed
    with KnowledgeBase(tmp_path / "first", world=None) as kb:
        kb.tell("has_type(hw:alpha_mug, home:'Mug')")
        assert kb.check_individual_exists("alpha_mug")
    with KnowledgeBase(tmp_path / "second", world=None) as kb:
        kb.tell("has_type(hw:beta_mug, home:'Mug')")
        assert not kb.check_individual_exists("alpha_mug")
        assert kb.check_individual_exists("beta_mug")
        assert [e.name for e in kb.get_individuals_of_class("Mug")] == ["beta_mug"]
