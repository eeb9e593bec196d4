"""A place the user names that cannot hold the object at all (issue 13): there the
thesis's alternative place (Algorithm 5) stays the first choice; a place that can hold
it is looked at first, the KB's place its fallback."""

from __future__ import annotations

from homekb.api.questions import ScriptedUser
from homekb.dialog.interpret import Interpreter
from homekb.kb.knowledge import KnowledgeBase


def say(kb, text):
    user = ScriptedUser([])
    return Interpreter(kb).run(text, user), user


def moves(result) -> list[str]:
    return [s.target.name for s in result.plan if s.action == "move_to"]

STOOL = """\
version: 2
world: stool_house
classes:
  - {name: YogaMat, labels: [yoga mat, exercise mat]}
  - {name: Stool, parent: Furniture, labels: [stool]}
rooms:
  - {id: gym, class: Room, labels: [gym, exercise room]}
furniture:
  - {id: stool, class: Stool, room: gym, size: [0.35, 0.35, 0.45]}
  - {id: bench, class: Table, labels: [bench], room: gym, size: [1.6, 0.5, 0.45]}
  - {id: table, class: Table, labels: [side table], room: gym, size: [0.6, 0.6, 0.7]}
objects:
  - {id: mat, class: YogaMat, on: bench, size: [1.5, 0.45, 0.05]}
  - {id: bottle, class: BottleOfWater, labels: [water bottle], on: bench}
"""


def test_a_named_place_that_cannot_hold_the_object_comes_after_the_kb_place(tmp_path):
    """The thesis's alternative place stays first only when the named place cannot hold
    the object at all: a 1.5 m mat is not on a 35 cm stool; a water bottle may be."""
    world = tmp_path / "stool.yaml"
    world.write_text(STOOL)
    with KnowledgeBase(tmp_path / "data", world=world) as kb:
        mat, user = say(kb, "Pick up the yoga mat from the stool")
        bottle, _ = say(kb, "Pick up the water bottle from the stool")
    assert mat.ok and user.asked == []
    steps = [s.description for s in mat.record.steps]
    assert moves(mat) == ["bench"] and not any(d.startswith('Say "') for d in steps)
    assert any(d.startswith("The stool cannot hold the yoga mat") for d in steps)
    find = next(s for s in bottle.plan if s.action == "find")
    assert moves(bottle) == ["stool"] and [p.name for p in find.fallback] == ["bench"]
