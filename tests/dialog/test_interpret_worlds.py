"""Section 2.1.2.2: which question "Bring me the soap" needs depends on the world.

Each test builds a variant of the thesis house and opens its own KB on it.
"""

from __future__ import annotations

from pathlib import Path

from homekb.api.questions import ScriptedUser
from homekb.dialog.interpret import Interpreter
from homekb.kb.knowledge import KnowledgeBase
from homekb.paths import DEFAULT_WORLD


def run(kb, text, *answers, policy="best"):
    user = ScriptedUser(list(answers))
    result = Interpreter(kb, policy=policy).run(text, user)
    return result, [q.label for q in user.asked], user


def _world_variant(tmp_path: Path, old: str, new: str) -> Path:
    text = DEFAULT_WORLD.read_text()
    assert old in text
    path = tmp_path / "variant.yaml"
    path.write_text(text.replace(old, new))
    return path


def test_soap_without_a_usual_place_asks_where(tmp_path):
    # A plain soap, no kind, whose place nobody wrote down: no class axiom gives it a usual
    # place, so the robot asks where it is (thesis section 2.1.2.2).
    world = _world_variant(tmp_path, "    class: DishwashingSoap\n    labels: [dishwashing soap, dish soap]\n"
                           "    colour: green\n    on: kitchen_cabinet\n",
                           "    class: Soap\n    labels: [soap]\n"
                           "    colour: green\n    on: kitchen_cabinet\n    location_known: false\n")
    with KnowledgeBase(tmp_path / "d", world=world) as kb:
        result, asked, user = run(kb, "Bring me the soap", "on the kitchen cabinet")
    assert result.ok, result.message
    assert asked == ["general_pos"]
    assert user.asked[0].text == "Where can I find the soap?"
    assert result.plan[0].target.name == "kitchen_cabinet"


def test_soaps_in_one_place_ask_the_kind_only(tmp_path):
    # Both soaps kept in one place (the thesis's container in the laundry room):
    # only the kind of soap can tell them apart.
    world = _world_variant(tmp_path, "    colour: green\n    on: kitchen_cabinet\n",
                           "    colour: green\n    on: washing_machine\n")
    with KnowledgeBase(tmp_path / "d", world=world) as kb:
        fixed, asked_fixed, _ = run(kb, "Bring me the soap", "laundry soap", policy="fixed")
        best, asked_best, _ = run(kb, "Bring me the soap", "laundry soap")
    assert asked_fixed == asked_best == ["class"]
    assert best.plan[0].target.name == "washing_machine"




def test_bring_in_a_house_with_no_person_fails_with_a_message(tmp_path):
    # person: is optional in a world file; "bring" then has nobody to hand it to.
    world = _world_variant(tmp_path, "person:\n  room: living_room\n  at: [7.0, 4.5]\n", "")
    with KnowledgeBase(tmp_path / "d", world=world) as kb:
        brought, _, _ = run(kb, "Bring me the book", "in the bedroom")
        found, _, _ = run(kb, "Find the book", "in the bedroom")
    assert not brought.ok
    assert brought.message == "I don't know where you are: this house has no person (the world file's 'person:')"
    assert found.ok, found.message


FLURB_HOUSE = """\
version: 2
world: flurb_flat
classes:
  - {name: Flurb, parent: GraspableObject, labels: [flurb], plural: flurben}
rooms:
  - {id: den, class: LivingRoom}
furniture:
  - {id: den_table, class: Table, room: den, size: [1.0, 0.6, 0.7]}
objects:
  - {id: red_flurb, class: Flurb, on: den_table, colour: red}
  - {id: blue_flurb, class: Flurb, on: den_table, colour: blue}
person: {room: den}
robot: {room: den}
"""


def test_a_plural_declared_in_the_world_file_is_understood(tmp_path):
    # "flurben" is in no dictionary: only the world file's plural says it means flurbs
    world = tmp_path / "flurbs.yaml"
    world.write_text(FLURB_HOUSE)
    with KnowledgeBase(tmp_path / "d", world=world) as kb:
        result, asked, _ = run(kb, "Bring me the flurben")
    assert result.ok, result.message
    grasped = [s.obj.name for s in result.plan if s.action == "grasp"]
    assert grasped == ["Flurb"]  # any flurb will do: the class, its member chosen where it is seen
