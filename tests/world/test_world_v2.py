"""World format v2: a home's own classes, categories, default locations, waypoints and a
generated floor plan; bad files get every error at once and change no data directory."""

from __future__ import annotations

import hashlib
import textwrap
from pathlib import Path

import pytest
import rdflib
from rdflib import Literal, URIRef
from rdflib.namespace import OWL, RDF, RDFS, SKOS

from homekb.world import HOME, HW, WorldError, class_resolver_from_turtle, load_world, parse_world, world_turtle
from homekb.world import geometry

ROOT = Path(__file__).resolve().parents[2]
ONTOLOGY = ROOT / "kb" / "ontology" / "home.ttl"
WORLDS = ROOT / "kb" / "worlds"


@pytest.fixture(scope="module")
def resolver():
    return class_resolver_from_turtle([ONTOLOGY])


def parse(text: str, resolver):
    return parse_world(textwrap.dedent(text), resolver, file="home.yaml")


def errors_of(text: str, resolver) -> list[WorldError]:
    with pytest.raises(WorldError) as info:
        parse(text, resolver)
    return info.value.errors


# A knowledge-only studio, written the way someone new to the format might: flow style,
# class names as words, no coordinates anywhere.
STUDIO = """\
version: 2
world: studio
classes:
  - name: hallway
    parent: room
  - name: Microwave
    parent: furniture
    labels: [microwave, microwave oven]
  - name: sponge
    labels: [sponge, scrubber]
    plural: sponges
    wordnet: sponge.n.01
  - {name: Cloth, labels: [cloth, rag, dish towel]}
categories:
  - name: cleaning supplies
    labels: [cleaning supplies, cleaning stuff]
    members: [sponge, cloth, dishwashing soap]
defaults:
  - {class: sponge, at: [sink]}
  - class: cleaning supplies
    at: [Cabinet]
  - {class: fruit, at: [worktop], mode: replace}
rooms:
  - {id: hall, class: hallway, labels: [hall, corridor]}
  - {id: main_room, class: [Kitchen, LivingRoom], labels: [main room, kitchen]}
furniture:
  - {id: sink, class: Sink, room: main_room}
  - {id: worktop, class: Counter, labels: [worktop, counter], room: main_room}
  - {id: micro, class: microwave oven, room: main_room, size: [0.6, 0.4, 0.4]}
  - {id: hall_cupboard, class: Cabinet, labels: [cupboard], room: hall}
  - {id: couch, class: Sofa, room: main_room, size: [2.0, 0.9, 0.8]}
objects:
  - {id: blue_sponge, class: sponge, colour: blue, on: sink}
  - {id: rag, class: cloth, in: hall_cupboard, location_known: false}
  - {id: banana, class: Banana, on: worktop, location_known: false}
waypoints:
  - {id: door_spot, class: EntryPoint, labels: [entrance, front door], room: hall}
  - {id: dock, class: charging dock, room: main_room}
person: {room: main_room}
robot: {room: hall}
"""


def test_a_knowledge_only_house_loads_with_a_generated_plan(resolver):
    world = parse(STUDIO, resolver)
    assert world.version == 2 and world.generated
    hall, main = world.rooms
    assert hall.classes == (str(HOME.Hallway),)
    # rooms side by side, joined by a doorway on their shared wall, a front door outside
    assert hall.extent[2] == main.extent[0]
    assert {d.rooms for d in world.doorways} == {("hall", "outside"), ("hall", "main_room")}
    for piece in world.furniture:
        room = world.room(piece.room)
        assert all(room.contains(x, y, 0.01) for x, y in piece.footprint()), piece.id
        for door in world.doorways:
            assert geometry.polygon_area(geometry.clip(piece.footprint(), geometry.door_zone(door))) < 1e-4
    assert world.get("micro").size == (0.6, 0.4, 0.4)
    assert world.get("micro").classes == (str(HOME.Microwave),)
    dock = world.get("dock")
    assert dock.classes == (str(HOME.ChargingDock),) and main.contains(*dock.at)
    assert hall.contains(*world.robot.at) and main.contains(*world.person.at)


def test_the_homes_classes_categories_and_defaults_become_rdf(resolver):
    world = parse(STUDIO, resolver)
    g = rdflib.Graph()
    g.parse(data=world_turtle(world), format="turtle")
    assert (HOME.Hallway, RDFS.subClassOf, HOME.Room) in g
    assert (HOME.Microwave, RDFS.subClassOf, HOME.Furniture) in g
    assert (HOME.Microwave, SKOS.altLabel, Literal("microwave oven")) in g
    assert (HOME.Sponge, RDFS.subClassOf, HOME.GraspableObject) in g
    assert (HOME.Sponge, HOME.plural, Literal("sponges")) in g
    assert (HOME.Sponge, HOME.wordnetSense, Literal("sponge.n.01")) in g
    # a category: its members are its subclasses, a built-in class among them
    for member in (HOME.Sponge, HOME.Cloth, URIRef(resolver("dishwashing soap"))):
        assert (member, RDFS.subClassOf, HOME.CleaningSupplies) in g
    # defaults: some {hw:sink}; some Cabinet; the fruit's replaced
    fillers = {}
    for cls, restriction in g.subject_objects(RDFS.subClassOf):
        if (restriction, OWL.onProperty, HOME.hasDefaultLocation) in g:
            fillers.setdefault(cls, []).append(g.value(restriction, OWL.someValuesFrom))
    (sponge_filler,) = fillers[HOME.Sponge]
    assert list(g.items(g.value(sponge_filler, OWL.oneOf))) == [HW.sink]
    assert fillers[HOME.CleaningSupplies] == [HOME.Cabinet]
    fruit = URIRef(resolver("fruit"))
    assert (fruit, HOME.replacesDefaults, Literal(True)) in g
    assert (HW.door_spot, RDF.type, HOME.EntryPoint) in g
    assert (HW.door_spot, HOME.inRoom, HW.hall) in g


def test_old_files_keep_loading_and_v2_sections_need_the_version(resolver):
    world = load_world(WORLDS / "thesis_house.yaml", resolver)
    assert world.version == 1 and not world.generated and not world.classes
    errs = errors_of("""\
        world: old
        classes: [{name: Lamp, parent: Furniture}]
        rooms: [{id: k, class: Kitchen, extent: [0, 0, 3, 3]}]
        """, resolver)
    assert [(e.path, e.line) for e in errs] == [("classes", 2)]
    assert "version: 2" in errs[0].message
    errs = errors_of("version: 3\nworld: w\nrooms: [{id: k, class: Kitchen}]\n", resolver)
    assert errs[0].path == "version" and "1, 2" in errs[0].message


def test_every_unknown_name_at_once_with_line_and_column(resolver):
    errs = errors_of("""\
        version: 2
        world: bad_names
        classes:
          - name: Lamp
            parent: Furnitur
          - name: Candle
            parent: Ornament
        categories:
          - name: decorations
            members: [Candle, Vase, Figurine]
        rooms:
          - {id: den, class: Study}
        """, resolver)
    got = [(e.path, e.line, e.column, e.message) for e in errs]
    assert got[0] == ("classes[0].parent", 5, 5, "unknown class 'Furnitur' (did you mean 'Furniture'?)")
    assert got[1][:3] == ("classes[1].parent", 7, 5) and "'Ornament'" in got[1][3]
    assert [g[:2] for g in got[2:4]] == [("categories[0].members[1]", 10), ("categories[0].members[2]", 10)]
    assert "category 'Decorations' names no class 'Vase'" in got[2][3]
    assert "'Figurine'" in got[3][3]
    assert got[4][0] == "rooms[0].class" and "'Study'" in got[4][3]
    assert len(errs) == 5
    assert errs[0].located() == "home.yaml:5:5: classes[0].parent: " + got[0][3]


def test_a_cycle_of_classes_is_named(resolver):
    errs = errors_of("""\
        version: 2
        world: cyclic
        classes:
          - {name: Thingamajig, parent: Whatsit}
          - {name: Whatsit, parent: Doohickey}
          - {name: Doohickey, parent: Thingamajig}
        rooms: [{id: k, class: Kitchen}]
        """, resolver)
    assert len(errs) == 1
    assert errs[0].message == "a cycle of classes: home:Thingamajig -> home:Whatsit -> home:Doohickey -> home:Thingamajig"
    # a category whose member is its own parent is a cycle too
    errs = errors_of("""\
        version: 2
        world: cyclic
        classes: [{name: Knickknack, parent: trinkets}]
        categories: [{name: trinkets, parent: Knickknack, members: [Knickknack]}]
        rooms: [{id: k, class: Kitchen}]
        """, resolver)
    assert errs and all("cycle" in e.message for e in errs)


def test_duplicate_names_in_the_file_and_against_the_ontology(resolver):
    errs = errors_of("""\
        version: 2
        world: dupes
        classes:
          - {name: Lamp, parent: Furniture, labels: [lamp, light]}
          - {name: Light, parent: Furniture}
          - {name: Mug, parent: GraspableObject}
          - {name: Beaker, labels: [beaker, cup]}
        rooms: [{id: k, class: Kitchen}]
        """, resolver)
    messages = [(e.path, e.message) for e in errs]
    assert messages[0] == ("classes[1].name", "duplicate name 'Light' (already declared by classes[0])")
    assert messages[1][0] == "classes[2].name" and "already has the class home:Mug" in messages[1][1]
    assert messages[2][0] == "classes[3].labels" and "'cup'" in messages[2][1]
    assert len(errs) == 3


def test_a_default_location_must_be_a_room_or_furniture(resolver):
    errs = errors_of("""\
        version: 2
        world: bad_defaults
        defaults:
          - {class: Mug, at: [apple]}
          - {class: Mug, at: [dock]}
          - {class: Mug, at: [Banana]}
          - {class: Mug, at: [garage]}
          - {class: Mug, at: [kitchen, Shelf, table], mode: sometimes}
        rooms: [{id: kitchen, class: Kitchen}]
        furniture: [{id: table, class: KitchenTable, room: kitchen}]
        objects: [{id: apple, class: Apple, on: table}]
        waypoints: [{id: dock, class: ChargingDock, room: kitchen}]
        """, resolver)
    got = [(e.path, e.message) for e in errs]
    assert got[0] == ("defaults[0].at[0]", "'apple' is an object, not a room or a piece of furniture")
    assert got[1] == ("defaults[1].at[0]", "'dock' is a waypoint, not a room or a piece of furniture")
    assert got[2][0] == "defaults[2].at[0]" and "is not a kind of room or furniture" in got[2][1]
    assert got[3][0] == "defaults[3].at[0]" and "no room or furniture 'garage'" in got[3][1]
    assert got[4][0] == "defaults[4].mode" and "extend, replace" in got[4][1]
    assert len(errs) == 5


def test_some_rooms_with_an_extent_and_some_without_is_an_error(resolver):
    errs = errors_of("""\
        version: 2
        world: half
        rooms:
          - {id: a, class: Kitchen, extent: [0, 0, 3, 3]}
          - {id: b, class: Bedroom}
        """, resolver)
    assert errs[0].path == "rooms[1].extent" and "every room an extent, or none" in errs[0].message


def test_the_shipped_v2_houses_load_from_their_files_alone(resolver):
    found = [p for p in sorted(WORLDS.glob("*.yaml")) if p.name != "thesis_house.yaml"]
    for path in found:
        world = load_world(path, resolver)
        assert world.version == 2, path


def _snapshot(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


BROKEN = [  # (what is wrong, [(the text, replaced by)], a word of the first error)
    ("unknown parent", [("parent: furniture", "parent: Lighting")], "unknown class 'Lighting'"),
    ("category naming no class", [("dishwashing soap]", "vase]")], "names no class 'vase'"),
    ("default not a place", [("at: [sink]", "at: [banana]")], "'banana' is an object"),
    ("cycle", [("parent: room", "parent: microwave"), ("parent: furniture", "parent: hallway")],
     "a cycle of classes"),
    ("duplicate", [("name: Microwave", "name: Sofa")], "duplicate name 'Sofa'"),
]


def test_a_bad_file_changes_nothing_in_an_existing_data_directory(tmp_path):
    from homekb.knowledge import KnowledgeBase

    good = tmp_path / "flat.yaml"
    good.write_text(STUDIO)
    data = tmp_path / "data"
    with KnowledgeBase(data, world=good) as kb:
        before_defaults = kb.default_locations("blue_sponge")
    before = _snapshot(data)
    for name, edits, expected in BROKEN:
        text = STUDIO
        for old, new in edits:
            assert old in text, name
            text = text.replace(old, new, 1)
        bad = tmp_path / f"bad_{name.replace(' ', '_')}.yaml"
        bad.write_text(text)
        with pytest.raises(WorldError) as info:
            KnowledgeBase(data, world=bad).open()
        assert expected in info.value.errors[0].message, name
        assert _snapshot(data) == before, name
    with KnowledgeBase(data, world=good) as kb:
        assert kb.default_locations("blue_sponge") == before_defaults


def test_the_kb_answers_the_homes_defaults(tmp_path):
    from homekb.knowledge import KnowledgeBase

    good = tmp_path / "flat.yaml"
    good.write_text(STUDIO)
    with KnowledgeBase(tmp_path / "data", world=good) as kb:
        # extend: the sponge's own default, the sink
        # (and its category's: cleaning supplies are usually in a cabinet)
        assert {c.place.name for c in kb.default_locations("blue_sponge")} == {"sink", "hall_cupboard"}
        # a category's default reaches its members: the rag usually is in a cabinet
        assert "hall_cupboard" in {c.place.name for c in kb.default_locations("rag")}
        # replace: the banana is a fruit, whose built-in eating-table default is set aside
        assert [c.place.name for c in kb.default_locations("banana")] == ["worktop"]
        assert {e.name for e in kb.ask("CleaningSupplies").results} == {"blue_sponge", "rag"}
        assert {e.name for e in kb.ask("Waypoint").results} == {"door_spot", "dock"}
        # a waypoint is where "go" may go, by its labels or its class's
        from homekb.api.questions import ScriptedUser
        from homekb.dialog.interpret import Interpreter

        world = kb.world
        for said, target in (("Go to the front door", "door_spot"), ("go to the charging dock", "dock"),
                             ("Navigate to the entrance and then go to the charging station", "dock")):
            result = Interpreter(kb).run(said, ScriptedUser([]))
            assert result.ok, (said, result.message)
            move = result.plan[-1]
            assert move.action == "move_to" and move.target.name == target, said
            assert (move.x, move.y) == world.get(target).at
        refused = Interpreter(kb).run("Pick up the dock", ScriptedUser([]))
        assert not refused.ok and "pick up" in refused.message


def test_the_docs_small_house_is_complete_in_under_30_lines(resolver, tmp_path):
    from conftest import run_homekb

    readme = (WORLDS / "README.md").read_text()
    section = readme[readme.index("## Format version 2"):]
    block = section[section.index("```yaml\n") + 8:]
    block = block[:block.index("```")]
    assert len(block.splitlines()) < 30
    world = parse(block, resolver)
    assert world.generated and world.classes and world.defaults and world.waypoints
    path = tmp_path / "small.yaml"
    path.write_text(block)
    # a process of its own: the store's caches follow one data directory per process
    shown = run_homekb("world", "show", str(path), data_dir=tmp_path / "data")
    assert shown.returncode == 0, shown.stderr
    objects = shown.stdout[shown.stdout.index("Objects"):shown.stdout.index("Consistency:")].splitlines()[1:]
    assert "Consistency: no violations" in shown.stdout
    assert {line.split(None, 1)[0]: line.split(None, 1)[1] for line in objects} == {
        "banana": "usually: the counter", "charger": "on the desk", "milk": "in the fridge"}


@pytest.mark.parametrize("seed", range(12))
def test_generated_plans_pass_every_geometry_rule(resolver, seed):
    """Houses of 1-6 rooms with 0-7 pieces of furniture each, of random sizes (fixed
    seeds): the generated plan keeps every rule a written one must (the checker's)."""
    import random

    rng = random.Random(seed)
    kinds = ["Table", "Shelf", "Cabinet", "Sofa", "Bed", "Desk", "Counter"]
    lines = ["version: 2", f"world: random_{seed}", "rooms:"]
    rooms = [f"room_{i}" for i in range(rng.randint(1, 6))]
    lines += [f"  - {{id: {r}, class: Room}}" for r in rooms]
    lines.append("furniture:")
    n = 0
    for r in rooms:
        for _ in range(rng.randint(0, 7)):
            size = [round(rng.uniform(0.3, 2.2), 2), round(rng.uniform(0.3, 2.0), 2), round(rng.uniform(0.3, 2.0), 2)]
            lines.append(f"  - {{id: f{n}, class: {rng.choice(kinds)}, room: {r}, size: {size}}}")
            n += 1
    if n == 0:
        lines.pop()
    lines += ["waypoints:", f"  - {{id: dock, class: ChargingDock, room: {rooms[-1]}}}",
              f"person: {{room: {rooms[0]}}}", f"robot: {{room: {rooms[-1]}}}"]
    world = parse("\n".join(lines) + "\n", resolver)     # raises WorldError on any broken rule
    assert world.generated and len(world.furniture) == n
    assert len(world.doorways) == len(rooms)             # a front door, then one per shared wall
