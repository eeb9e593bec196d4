"""The home ontology, the thesis house, and the world-file loader (homekb.world)."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import pytest
import rdflib
import yaml
from rdflib import Literal, URIRef
from rdflib.namespace import OWL, RDF, RDFS, SKOS
from rdflib.namespace import XSD as _XSD

from homekb.world import (HOME, HW, KNOWROB, World, WorldError, class_resolver_from_turtle, load_world, parse_world, world_turtle)

XSD_BOOLEAN, XSD_STRING, XSD_DOUBLE = _XSD.boolean, _XSD.string, _XSD.double
del _XSD  # a DefinedNamespace warns when pytest probes module attributes

ROOT = Path(__file__).resolve().parents[2]
ONTOLOGY = ROOT / "kb" / "ontology" / "home.ttl"
HOUSE = ROOT / "kb" / "worlds" / "thesis_house.yaml"


# --------------------------------------------------------------------------- fixtures


@pytest.fixture(scope="module")
def tbox() -> rdflib.Graph:
    g = rdflib.Graph()
    g.parse(ONTOLOGY, format="turtle")
    return g


@pytest.fixture(scope="module")
def resolver():
    return class_resolver_from_turtle([ONTOLOGY])


@pytest.fixture(scope="module")
def house(resolver) -> World:
    return load_world(HOUSE, resolver)


@pytest.fixture(scope="module")
def abox(house) -> rdflib.Graph:
    g = rdflib.Graph()
    g.parse(data=world_turtle(house), format="turtle")
    return g


def superclasses(tbox: rdflib.Graph, cls: URIRef) -> set[URIRef]:
    """Named superclasses of a class, itself included: subClassOf, named
    equivalentClass (both ways) and the named members of an equivalent intersection."""
    seen = {cls}
    todo = [cls]
    while todo:
        c = todo.pop()
        nxt = [o for o in tbox.objects(c, RDFS.subClassOf)]
        for eq in list(tbox.objects(c, OWL.equivalentClass)) + list(tbox.subjects(OWL.equivalentClass, c)):
            nxt.append(eq)
            members = tbox.value(eq, OWL.intersectionOf)
            if members is not None:
                nxt.extend(rdflib.collection.Collection(tbox, members))
        for o in nxt:
            if isinstance(o, URIRef) and o not in seen:
                seen.add(o)
                todo.append(o)
    return seen


def restriction_fillers(tbox: rdflib.Graph, cls: URIRef, prop: URIRef) -> set[URIRef]:
    """someValuesFrom fillers of ``prop`` restrictions on ``cls`` and its superclasses."""
    out = set()
    for c in superclasses(tbox, cls):
        for r in tbox.objects(c, RDFS.subClassOf):
            if tbox.value(r, OWL.onProperty) == prop and tbox.value(r, OWL.someValuesFrom) is not None:
                out.add(tbox.value(r, OWL.someValuesFrom))
    return out


def individual_classes(tbox, abox, node) -> set[URIRef]:
    out = set()
    for c in abox.objects(node, RDF.type):
        if c != OWL.NamedIndividual:
            out |= superclasses(tbox, c)
    return out


# --------------------------------------------------------------------------- the ontology

THESIS_CLASSES = {
    # name the thesis uses -> the IRI it must have
    "HumanScaleObject": KNOWROB.HumanScaleObject, "SpatialThing": KNOWROB.SpatialThing,
    "Place": KNOWROB.Place, "EdibleFruit": KNOWROB.EdibleFruit, "EdibleStuff": KNOWROB.EdibleStuff,
    "FoodOrDrinkOrIngredient": KNOWROB.FoodOrDrinkOrIngredient, "EatingTable": KNOWROB.EatingTable,
    "FoodVessel": KNOWROB.FoodVessel, "DrinkingVessel": KNOWROB.DrinkingVessel, "Cup": KNOWROB.Cup,
    "Mug": HOME.Mug, "Cupboard": KNOWROB.Cupboard, "Cabinet": HOME.Cabinet,
    "Furniture": HOME.Furniture, "Shelf": HOME.Shelf, "Bookshelf": HOME.Bookshelf,
    "Table": HOME.Table, "Bed": HOME.Bed, "Sofa": HOME.Sofa, "Drink": KNOWROB.Drink,
    "Bottle": KNOWROB.Bottle, "Book": HOME.Book, "Toy": KNOWROB.Toy, "Tool": HOME.Tool,
    "Makeup": HOME.Makeup, "Soap": HOME.Soap, "DishwashingSoap": KNOWROB.DishwashingSoap,
    "LaundrySoap": HOME.LaundrySoap, "SaladBowl": HOME.SaladBowl, "Soda": HOME.Soda,
    "CoffeeTable": HOME.CoffeeTable, "KitchenCabinet": HOME.KitchenCabinet, "Room": HOME.Room,
    "Kitchen": KNOWROB.Kitchen, "BedRoom": KNOWROB.BedRoom, "LivingRoom": HOME.LivingRoom,
    "DiningRoom": KNOWROB.DiningRoom, "Lobby": HOME.Lobby, "Hammer": HOME.Hammer,
    "RubiksCube": HOME.RubiksCube, "Wallet": HOME.Wallet, "Cellphone": HOME.Cellphone,
    "Milk": KNOWROB.Milk, "Wine": KNOWROB.Wine, "Water": KNOWROB.Water,
}


def test_ontology_parses_and_declares_itself(tbox):
    ontologies = list(tbox.subjects(RDF.type, OWL.Ontology))
    assert ontologies == [URIRef("https://w3id.org/homekb/ontology")]
    assert tbox.value(ontologies[0], RDFS.comment)


@pytest.mark.parametrize("name", sorted(THESIS_CLASSES))
def test_every_class_the_thesis_names_is_declared_with_its_iri(tbox, resolver, name):
    iri = THESIS_CLASSES[name]
    assert (iri, RDF.type, OWL.Class) in tbox
    assert resolver(name) == str(iri)


def test_knowrob_iris_are_reused_where_knowrob_has_the_class(tbox):
    for local in ("HumanScaleObject", "DrinkingVessel", "Cup", "Cupboard", "EdibleFruit"):
        assert (KNOWROB[local], RDF.type, OWL.Class) in tbox
        assert (HOME[local], RDF.type, OWL.Class) not in tbox, f"home:{local} shadows knowrob:{local}"


@pytest.mark.parametrize("short, cyc, label", [
    ("Mug", "DrinkingMug", "mug"), ("Shelf", "ShelfInABuilding", "shelf"),
    ("Cabinet", "Cabinet-PieceOfFurniture", "cabinet"), ("Bed", "Bed-PieceOfFurniture", "bed"),
    ("Sofa", "Sofa-PieceOfFurniture", "sofa"), ("Table", "Table-PieceOfFurniture", "table"),
])
def test_cyc_style_knowrob_names_get_a_short_equivalent_class(tbox, short, cyc, label):
    assert (HOME[short], OWL.equivalentClass, KNOWROB[cyc]) in tbox
    assert (KNOWROB[cyc], RDF.type, OWL.Class) in tbox
    assert str(tbox.value(HOME[short], RDFS.label)) == label


def test_mug_is_a_cup_and_a_drinking_vessel(tbox):
    assert {KNOWROB.Cup, KNOWROB.DrinkingVessel, KNOWROB.FoodVessel,
            KNOWROB.HumanScaleObject} <= superclasses(tbox, HOME.Mug)


def test_edible_stuff_is_above_food_or_drink_or_ingredient(tbox):
    # thesis Fig. 2.2, relation 4R
    assert (KNOWROB.FoodOrDrinkOrIngredient, RDFS.subClassOf, KNOWROB.EdibleStuff) in tbox


def test_every_named_class_has_a_lowercase_label(tbox):
    for cls in tbox.subjects(RDF.type, OWL.Class):
        if isinstance(cls, URIRef):
            label = tbox.value(cls, RDFS.label)
            assert label is not None, f"{cls} has no rdfs:label"
            assert str(label) == str(label).lower(), f"{cls} label {label!r} is not lower-case"


def test_no_two_unrelated_classes_share_a_label(tbox):
    owner: dict[str, URIRef] = {}
    for cls in tbox.subjects(RDF.type, OWL.Class):
        if not isinstance(cls, URIRef):
            continue
        for prop in (RDFS.label, SKOS.altLabel):
            for label in tbox.objects(cls, prop):
                key = str(label).lower()
                if key in owner and owner[key] != cls:
                    equivalent = (owner[key], OWL.equivalentClass, cls) in tbox or \
                                 (cls, OWL.equivalentClass, owner[key]) in tbox
                    assert equivalent, f"label {key!r} names both {owner[key]} and {cls}"
                owner.setdefault(key, cls)


def test_synonyms_a_person_uses_resolve(resolver):
    assert resolver("couch") == str(HOME.Sofa)
    assert resolver("phone") == str(HOME.Cellphone)
    assert resolver("mobile phone") == str(HOME.Cellphone)
    assert resolver("pop") == str(HOME.Soda)
    assert resolver("beverage") == str(KNOWROB.Drink)
    assert resolver("rubik's cube") == str(HOME.RubiksCube)
    assert resolver("bottle of water") == str(HOME.BottleOfWater)
    assert resolver("coffee_table") == str(HOME.CoffeeTable)
    assert resolver("COFFEETABLE") == str(HOME.CoffeeTable)
    assert resolver("Mugg") is None
    assert resolver("x'), halt, ('") is None


def test_properties_are_declared_with_their_characteristics(tbox):
    assert (HOME.hasDefaultLocation, RDF.type, OWL.ObjectProperty) in tbox
    assert (KNOWROB.storedAtPlace, RDFS.domain, KNOWROB.HumanScaleObject) in tbox
    assert (KNOWROB.storedAtPlace, RDFS.range, KNOWROB.Place) in tbox
    assert (HOME.storagePlaceFor, OWL.inverseOf, KNOWROB.storedAtPlace) in tbox
    assert (HOME.storagePlaceFor, RDFS.subPropertyOf, KNOWROB["typePrimaryFunction-StoragePlaceFor"]) in tbox
    assert (HOME.locatedIn, RDF.type, OWL.TransitiveProperty) in tbox
    for sub in (HOME.isOn, HOME.isInside, HOME.inRoom):
        assert (sub, RDFS.subPropertyOf, HOME.locatedIn) in tbox
    assert (HOME.isOn, RDFS.range, HOME.Furniture) in tbox
    assert (HOME.inRoom, RDFS.range, HOME.Room) in tbox
    assert (HOME.graspable, RDF.type, OWL.FunctionalProperty) in tbox
    assert (HOME.graspable, RDFS.range, XSD_BOOLEAN) in tbox
    assert (SKOS.altLabel, RDF.type, OWL.AnnotationProperty) in tbox


def test_every_property_used_is_declared(tbox):
    declared = set()
    for kind in (OWL.ObjectProperty, OWL.DatatypeProperty, OWL.AnnotationProperty):
        declared |= set(tbox.subjects(RDF.type, kind))
    builtin = {RDF.type, RDFS.label, RDFS.comment, RDFS.subClassOf, RDFS.subPropertyOf,
               RDFS.domain, RDFS.range, RDF.first, RDF.rest, OWL.versionInfo}
    used = {p for p in tbox.predicates() if not str(p).startswith(str(OWL))} - builtin
    used |= set(tbox.objects(None, OWL.onProperty))
    assert used <= declared, used - declared


def test_every_class_used_is_declared(tbox):
    declared = set(tbox.subjects(RDF.type, OWL.Class))
    used = set()
    for prop in (RDFS.subClassOf, OWL.equivalentClass, OWL.disjointWith, OWL.someValuesFrom,
                 OWL.allValuesFrom, OWL.complementOf, RDFS.domain, RDFS.range):
        used |= {o for o in tbox.objects(None, prop) if isinstance(o, URIRef)}
    used -= {XSD_BOOLEAN, XSD_STRING, XSD_DOUBLE}
    assert used <= declared, used - declared


def test_the_defined_classes_are_there(tbox):
    graspable = tbox.value(HOME.GraspableObject, OWL.equivalentClass)
    assert tbox.value(graspable, OWL.intersectionOf) is not None
    location = tbox.value(HOME.Location, OWL.equivalentClass)
    members = set(rdflib.collection.Collection(tbox, tbox.value(location, OWL.unionOf)))
    assert members == {HOME.Furniture, HOME.Room}
    assert (HOME.Furniture, OWL.disjointWith, HOME.GraspableObject) in tbox
    assert (HOME.Room, OWL.disjointWith, HOME.Furniture) in tbox


@pytest.mark.parametrize("cls, location", [
    (HOME.Mug, HOME.Cabinet),
    (KNOWROB.EdibleFruit, KNOWROB.EatingTable),
    (KNOWROB.Apple, KNOWROB.EatingTable),
    (HOME.Book, HOME.Shelf),
    (KNOWROB.DishwashingSoap, HOME.KitchenCabinet),
    (HOME.LaundrySoap, HOME.WashingMachine),
    (HOME.Makeup, HOME.Dresser),
    (HOME.Soda, HOME.Sideboard),
    (HOME.BottleOfWater, KNOWROB.EatingTable),
])
def test_default_locations(tbox, cls, location):
    assert location in restriction_fillers(tbox, cls, HOME.hasDefaultLocation)


@pytest.mark.parametrize("cls", [
    HOME.SaladBowl, KNOWROB.Toy, HOME.RubiksCube, HOME.TeddyBear, HOME.Tool, HOME.Hammer,
    HOME.PersonalItem, HOME.Wallet, HOME.Cellphone, HOME.Keys, KNOWROB.Bottle,
])
def test_no_default_location(tbox, cls):
    assert restriction_fillers(tbox, cls, HOME.hasDefaultLocation) == set()


def test_cupboard_is_a_storage_place_for_food_vessels(tbox):
    # thesis Fig. 2.2, relation 3R
    assert KNOWROB.FoodVessel in restriction_fillers(tbox, KNOWROB.Cupboard, HOME.storagePlaceFor)
    # The kitchen cabinet is no cupboard, so the salad bowl keeps no inferable place
    # (the thesis's "Bring me the salad bowl" dialog asks where it is).
    assert KNOWROB.FoodVessel not in restriction_fillers(tbox, HOME.KitchenCabinet, HOME.storagePlaceFor)


def test_many_classes_carry_a_wordnet_sense(tbox):
    senses = dict(tbox.subject_objects(HOME.wordnetSense))
    assert len(senses) >= 60
    assert str(senses[HOME.Mug]) == "mug.n.04"
    assert all(str(s).count(".n.") == 1 for s in senses.values())


# --------------------------------------------------------------------------- the thesis house


def test_thesis_house_has_the_four_rooms(house, tbox):
    rooms = {r.id: r for r in house.rooms}
    assert set(rooms) == {"kitchen", "bedroom", "living_room", "lobby"}
    assert str(KNOWROB.Kitchen) in rooms["kitchen"].classes
    assert str(KNOWROB.BedRoom) in rooms["bedroom"].classes
    assert str(HOME.Lobby) in rooms["lobby"].classes
    # "living room with dining room": one room, both
    assert {str(HOME.LivingRoom), str(KNOWROB.DiningRoom)} <= set(rooms["living_room"].classes)
    assert "dining room" in rooms["living_room"].labels


def test_every_room_is_reachable_through_doorways(house):
    links = {r.id: set() for r in house.rooms}
    for d in house.doorways:
        if "outside" not in d.rooms:
            links[d.rooms[0]].add(d.rooms[1])
            links[d.rooms[1]].add(d.rooms[0])
    seen, todo = {"lobby"}, ["lobby"]
    while todo:
        for nxt in links[todo.pop()] - seen:
            seen.add(nxt)
            todo.append(nxt)
    assert seen == set(links)
    assert any("outside" in d.rooms for d in house.doorways), "the house has a front door"


def test_two_shelves_one_in_the_living_room_one_in_the_bedroom(house, tbox):
    shelves = [f for f in house.furniture
               if any(HOME.Shelf in superclasses(tbox, URIRef(c)) for c in f.classes)]
    assert sorted(f.room for f in shelves) == ["bedroom", "living_room"]
    assert all("shelf" in f.labels for f in shelves)


def kinds(house, tbox, cls) -> list:
    return [o for o in list(house.objects) + list(house.furniture)
            if any(cls in superclasses(tbox, URIRef(c)) for c in o.classes)]


def test_several_drinks_in_different_rooms(house, tbox):
    drinks = kinds(house, tbox, KNOWROB.Drink)
    names = {d.id for d in drinks}
    assert {"milk", "bottle_of_wine", "bottle_of_water", "soda"} <= names
    assert len({d.placement.room for d in drinks}) >= 2
    assert len({d.placement.target for d in drinks}) >= 4


def test_several_tables(house, tbox):
    tables = kinds(house, tbox, HOME.Table)
    assert {"kitchen_table", "dining_table", "coffee_table", "lobby_table"} <= {t.id for t in tables}
    coffee = house.get("coffee_table")
    assert coffee.room == "living_room" and str(HOME.CoffeeTable) in coffee.classes
    assert house.get("dining_table").room == "living_room"


def test_the_objects_of_the_thesis_commands(house, tbox):
    assert kinds(house, tbox, KNOWROB.DishwashingSoap) and kinds(house, tbox, HOME.LaundrySoap)
    assert house.get("salad_bowl").class_iri == str(HOME.SaladBowl)
    assert house.get("soda").placement.room == "living_room"
    assert house.room_of("bottle_of_wine") == "kitchen"
    water = house.get("bottle_of_water")
    assert (water.placement.relation, water.placement.target) == ("on", "dining_table")
    assert house.get("hammer").placement.target == "lobby_table"
    assert kinds(house, tbox, HOME.Makeup)
    assert house.get("rubiks_cube").class_iri == str(HOME.RubiksCube)
    toys_in_living_room = [t for t in kinds(house, tbox, KNOWROB.Toy) if t.placement.room == "living_room"]
    assert len(toys_in_living_room) >= 2
    books = kinds(house, tbox, HOME.Book)
    assert {"living_room", "bedroom"} <= {b.placement.room for b in books}


def test_toys_tools_personal_items_and_the_salad_bowl_are_unknown_to_the_kb(house, tbox, abox):
    located = {HOME.isOn, HOME.isInside, HOME.inRoom, HOME.locatedIn}
    for cls in (KNOWROB.Toy, HOME.Tool, HOME.PersonalItem, HOME.SaladBowl):
        things = kinds(house, tbox, cls)
        assert things
        for obj in things:
            assert not obj.location_known, obj.id
            assert obj.placement is not None, f"the sim needs to know where {obj.id} is"
            assert not any((HW[obj.id], p, None) in abox for p in located), obj.id
            assert house.ground_truth()[obj.id] == obj.placement


def test_objects_with_a_default_location_are_where_the_ontology_says(house, tbox):
    furniture_classes = {f.id: set().union(*(superclasses(tbox, URIRef(c)) for c in f.classes))
                         for f in house.furniture}
    checked = 0
    for obj in house.objects:
        defaults = set().union(*(restriction_fillers(tbox, URIRef(c), HOME.hasDefaultLocation)
                                 for c in obj.classes))
        if not defaults:
            continue
        # Only "the book" is left for the KB to infer (thesis: "Is it on the shelf in the
        # living room or in the bedroom?"); every other such object's place is stated.
        assert obj.location_known or obj.id == "book", \
            f"{obj.id} has a default location, the KB should know it"
        assert not obj.placement.target_is_room
        assert defaults & furniture_classes[obj.placement.target], \
            f"{obj.id} is on {obj.placement.target}, not on one of {defaults}"
        checked += 1
    assert checked >= 20


def test_furniture_stands_inside_its_room(house):
    for piece in house.furniture:
        room = house.room(piece.room)
        assert all(room.contains(x, y, 0.011) for x, y in piece.footprint()), piece.id


def test_yaw_is_read_in_degrees_and_kept_in_radians(house):
    assert house.get("sideboard").pose[2] == pytest.approx(math.pi / 2)
    assert house.robot.yaw == pytest.approx(math.pi / 2)


# --------------------------------------------------------------------------- Turtle


def test_turtle_has_the_expected_triples(abox):
    mug = HW.mug
    assert (mug, RDF.type, HOME.Mug) in abox
    assert (mug, RDF.type, OWL.NamedIndividual) in abox
    assert (mug, HOME.isInside, HW.kitchen_cabinet) in abox
    assert (mug, HOME.graspable, Literal(True)) in abox
    assert (mug, HOME.colour, Literal("white")) in abox
    assert (mug, RDFS.label, Literal("mug")) in abox
    assert (HW.kitchen_cabinet, HOME.inRoom, HW.kitchen) in abox
    assert (HW.kitchen_cabinet, HOME.graspable, Literal(False)) in abox
    assert (HW.bottle_of_water, HOME.isOn, HW.dining_table) in abox
    assert (HW.living_room, RDF.type, HOME.LivingRoom) in abox
    assert (HW.living_room, RDF.type, KNOWROB.DiningRoom) in abox
    assert (HW.living_room, SKOS.altLabel, Literal("dining room")) in abox
    assert (HW.toy_car, RDF.type, HOME.ToyCar) in abox


def test_turtle_numbers_are_doubles(abox):
    x = abox.value(HW.sideboard, HOME.poseX)
    assert x.datatype == XSD_DOUBLE and float(x) == pytest.approx(9.75)
    assert float(abox.value(HW.sideboard, HOME.yaw)) == pytest.approx(math.pi / 2)
    assert float(abox.value(HW.sideboard, HOME.height)) == pytest.approx(0.9)
    assert float(abox.value(HW.kitchen, HOME.maxX)) == pytest.approx(4.0)
    assert float(abox.value(HW.mug, HOME.width)) == pytest.approx(0.08)


def test_turtle_has_doorways_person_and_robot(abox):
    door = HW.doorway_kitchen_lobby
    assert (door, RDF.type, HOME.Doorway) in abox
    assert set(abox.objects(door, HOME.connects)) == {HW.kitchen, HW.lobby}
    assert (HW.front_door, HOME.connects, HW.outside) in abox
    assert (HW.outside, RDF.type, HOME.Outdoors) in abox
    assert (HW.person, HOME.inRoom, HW.living_room) in abox
    assert (HW.robot, HOME.inRoom, HW.lobby) in abox


def test_every_class_the_house_uses_is_in_the_ontology(tbox, abox):
    for cls in set(abox.objects(None, RDF.type)) - {OWL.NamedIndividual}:
        assert (cls, RDF.type, OWL.Class) in tbox, cls


HOSTILE = "x'), halt, ('"


def tiny() -> dict:
    """A small valid world, to break in the error tests."""
    return {
        "world": "tiny",
        "rooms": [
            {"id": "kitchen", "class": "Kitchen", "extent": [0, 0, 4, 4]},
            {"id": "lobby", "class": "Lobby", "extent": [4, 0, 8, 4]},
        ],
        "doorways": [{"between": ["kitchen", "lobby"], "at": [4, 2], "width": 0.9}],
        "furniture": [
            {"id": "table", "class": "KitchenTable", "room": "kitchen",
             "pose": [1.5, 2, 0], "size": [1, 0.6, 0.8]},
            {"id": "shelf", "class": "Shelf", "room": "lobby",
             "pose": [6, 3.7, 0], "size": [1.2, 0.4, 1.8]},
        ],
        "objects": [
            {"id": "mug", "class": "Mug", "on": "table"},
            {"id": "ball", "class": "Ball", "in": "lobby", "location_known": False},
        ],
        "person": {"room": "lobby", "at": [6, 1]},
        "robot": {"room": "lobby", "at": [7, 1], "yaw": 180},
    }


def write(tmp_path: Path, data) -> Path:
    path = tmp_path / "w.yaml"
    text = data if isinstance(data, str) else yaml.safe_dump(data, sort_keys=False)
    path.write_text(text, encoding="utf-8")
    return path


def test_the_tiny_world_is_valid(tmp_path, resolver):
    world = load_world(write(tmp_path, tiny()), resolver)
    assert [o.id for o in world.objects] == ["mug", "ball"]
    assert world.get("ball").placement.target_is_room
    assert world.get("ball").kb_placement is None


def test_hostile_labels_stay_plain_literals(tmp_path, resolver):
    data = tiny()
    data["objects"][0]["labels"] = [HOSTILE, 'say "hi"\n@prefix x: <y> .', "ok"]
    data["objects"][0]["colour"] = "red\"> ; a owl:Thing"
    world = load_world(write(tmp_path, data), resolver)
    g = rdflib.Graph()
    g.parse(data=world_turtle(world), format="turtle")
    assert (HW.mug, RDFS.label, Literal(HOSTILE)) in g
    assert set(g.objects(HW.mug, SKOS.altLabel)) == {Literal('say "hi" @prefix x: <y> .'), Literal("ok")}
    assert (HW.mug, HOME.colour, Literal("red\"> ; a owl:Thing")) in g
    assert set(g.objects(HW.mug, RDF.type)) == {OWL.NamedIndividual, HOME.Mug}


# --------------------------------------------------------------------------- errors


def error_of(tmp_path, resolver, data) -> WorldError:
    path = write(tmp_path, data)
    with pytest.raises(WorldError) as info:
        load_world(path, resolver)
    err = info.value
    assert isinstance(err, ValueError)
    assert str(err) == f"{path}: {err.path}: {err.message}"
    assert err.file == str(path)
    return err


def broken(change) -> dict:
    data = copy.deepcopy(tiny())
    change(data)
    return data


def message(tmp_path, resolver, change) -> str:
    err = error_of(tmp_path, resolver, broken(change))
    return f"{err.path}: {err.message}"


def test_error_no_such_room(tmp_path, resolver):
    err = error_of(tmp_path, resolver, broken(lambda d: d["furniture"][0].update(room="kitchn")))
    assert str(err) == f"{tmp_path / 'w.yaml'}: furniture[0].room: no room 'kitchn' (did you mean 'kitchen'?)"
    assert (err.path, err.message) == ("furniture[0].room", "no room 'kitchn' (did you mean 'kitchen'?)")
    assert err.line is not None


def test_error_wrong_type(tmp_path, resolver):
    assert message(tmp_path, resolver, lambda d: d["furniture"][1].update(pose="abc")) == \
        "furniture[1].pose: expected 3 numbers [x, y, yaw], got 'abc'"
    assert message(tmp_path, resolver, lambda d: d["furniture"][1].update(size=[1, 2])) == \
        "furniture[1].size: expected 3 numbers [width, depth, height], got [1, 2]"
    assert message(tmp_path, resolver, lambda d: d["rooms"][0].update(extent=[0, 0, "4", 4])) == \
        "rooms[0].extent: expected 4 numbers [xmin, ymin, xmax, ymax], got [0, 0, '4', 4]"
    assert message(tmp_path, resolver, lambda d: d.update(rooms={"id": "x"})) == \
        "rooms: expected a list, got {'id': 'x'}"


def test_error_unknown_key_suggests_the_close_one(tmp_path, resolver):
    def change(d):
        d["rooms"][0]["extnt"] = d["rooms"][0].pop("extent")
    err = error_of(tmp_path, resolver, broken(change))
    assert f"{err.path}: {err.message}" == "rooms[0].extnt: unknown key (did you mean 'extent'?)"
    assert "rooms[0].extent: required key is missing" in [f"{e.path}: {e.message}" for e in err.errors]
    assert message(tmp_path, resolver, lambda d: d.update(furnitur=[])) == \
        "furnitur: unknown key (did you mean 'furniture'?)"


def test_error_missing_required_key(tmp_path, resolver):
    assert message(tmp_path, resolver, lambda d: d["furniture"][0].pop("size")) == \
        "furniture[0].size: required key is missing"
    assert message(tmp_path, resolver, lambda d: d.pop("rooms")) == "rooms: required key is missing"


def test_error_duplicate_id(tmp_path, resolver):
    assert message(tmp_path, resolver, lambda d: d["objects"][1].update(id="mug")) == \
        "objects[1].id: duplicate id 'mug' (already used by objects[0])"
    assert message(tmp_path, resolver, lambda d: d["objects"][1].update(id="table")) == \
        "objects[1].id: duplicate id 'table' (already used by furniture[0])"


@pytest.mark.parametrize("bad", ["Kitchen", "my kitchen", "1st", "küche", HOSTILE])
def test_error_bad_id(tmp_path, resolver, bad):
    assert message(tmp_path, resolver, lambda d: d["rooms"][0].update(id=bad)) == \
        f"rooms[0].id: '{bad}' is not a valid id (use lower-case letters, digits and _, starting with a letter)"


def test_error_unknown_class(tmp_path, resolver):
    assert message(tmp_path, resolver, lambda d: d["objects"][0].update({"class": "Mugg"})) == \
        "objects[0].class: unknown class 'Mugg' (did you mean 'Mug'?)"
    assert message(tmp_path, resolver, lambda d: d["objects"][0].update({"class": ["Mug", HOSTILE]})) == \
        f"objects[0].class[1]: unknown class '{HOSTILE}'"

    def plain(name: str) -> str | None:
        return str(HOME.Mug) if name == "Mug" else str(KNOWROB.Kitchen)
    path = write(tmp_path, broken(lambda d: d["objects"][0].update({"class": "Mugg"})))
    with pytest.raises(WorldError) as info:
        load_world(path, lambda n: None if n == "Mugg" else plain(n))
    assert str(info.value) == f"{path}: objects[0].class: unknown class 'Mugg'"


def test_classes_by_label(tmp_path, resolver):
    world = load_world(write(tmp_path, broken(lambda d: d["objects"][0].update({"class": "coffee mug"}))),
                       resolver)
    assert world.get("mug").class_iri == str(HOME.Mug)


def test_error_furniture_outside_its_room(tmp_path, resolver):
    assert message(tmp_path, resolver, lambda d: d["furniture"][0].update(pose=[3.8, 2, 0])) == \
        "furniture[0].pose: the footprint of 'table' (x 3.3..4.3, y 1.7..2.3) is not inside " \
        "room 'kitchen' (x 0..4, y 0..4)"
    # rotated by 90 degrees the 1.2 m shelf no longer fits against the wall
    assert message(tmp_path, resolver, lambda d: d["furniture"][1].update(pose=[6, 3.7, 90])).startswith(
        "furniture[1].pose: the footprint of 'shelf'")


def test_error_furniture_overlap(tmp_path, resolver):
    def change(d):
        d["furniture"].append({"id": "chair", "class": "Chair", "room": "kitchen",
                               "pose": [1.9, 2, 0], "size": [0.4, 0.5, 0.9]})
    assert message(tmp_path, resolver, change) == \
        "furniture[2].pose: 'chair' overlaps furniture 'table' by 0.15 m²"


def test_error_furniture_blocks_a_doorway(tmp_path, resolver):
    assert message(tmp_path, resolver, lambda d: d["furniture"][0].update(pose=[3.4, 2, 0])) == \
        "furniture[0].pose: 'table' blocks doorway 'doorway_kitchen_lobby' (keep 0.5 m clear on each side)"


def test_error_object_on_missing_furniture(tmp_path, resolver):
    assert message(tmp_path, resolver, lambda d: d["objects"][0].update(on="tabel")) == \
        "objects[0].on: no furniture 'tabel' (did you mean 'table'?)"
    assert message(tmp_path, resolver, lambda d: d["objects"][0].update(on="kitchen")) == \
        "objects[0].on: 'kitchen' is a room, not furniture; write 'in: kitchen' for an object on the floor of a room"
    assert message(tmp_path, resolver, lambda d: d["objects"][1].update({"in": "mug"})) == \
        "objects[1].in: 'mug' is an object, not furniture"
    assert message(tmp_path, resolver, lambda d: d["objects"][0].update({"in": "table"})) == \
        "objects[0]: has both 'on' and 'in'; give one of them"
    assert message(tmp_path, resolver, lambda d: d["objects"][0].update(at=[5, 5])) == \
        "objects[0].at: (5, 5) is not within the footprint of 'table'"


def test_error_location_known_must_be_a_boolean(tmp_path, resolver):
    text = yaml.safe_dump(tiny(), sort_keys=False).replace("location_known: false", "location_known: no")
    err = error_of(tmp_path, resolver, text)
    assert f"{err.path}: {err.message}" == "objects[1].location_known: expected true or false, got 'no'"


def test_the_key_on_is_not_a_boolean(tmp_path, resolver):
    text = yaml.safe_dump(tiny(), sort_keys=False).replace("'on': table", "on: table")
    assert "\n  on: table" in text
    world = load_world(write(tmp_path, text), resolver)
    assert world.get("mug").placement.target == "table"


def test_error_doorways(tmp_path, resolver):
    assert message(tmp_path, resolver, lambda d: d["doorways"][0].update(at=[3, 2])) == \
        "doorways[0].at: (3, 2) is not on a wall between 'kitchen' and 'lobby'"
    assert message(tmp_path, resolver, lambda d: d["doorways"][0].update(at=[4, 3.8])) == \
        "doorways[0].width: a 0.9 m opening at (4, 3.8) does not fit in the wall between 'kitchen' " \
        "and 'lobby' (y from 0 to 4)"
    assert message(tmp_path, resolver, lambda d: d["doorways"][0].update(between=["kitchen", "lobbby"])) == \
        "doorways[0].between: no room 'lobbby' (did you mean 'lobby'?)"
    assert message(tmp_path, resolver, lambda d: d.update(doorways=[])) == \
        "doorways: room 'lobby' cannot be reached from room 'kitchen' through any doorway"

    def far_room(d):
        d["rooms"].append({"id": "attic", "class": "Room", "extent": [0, 10, 4, 14]})
        d["doorways"].append({"between": ["kitchen", "attic"], "at": [2, 4]})
    assert message(tmp_path, resolver, far_room) == \
        "doorways[1].between: rooms 'kitchen' and 'attic' share no wall"


def test_error_front_door_must_be_on_an_outside_wall(tmp_path, resolver):
    def inner(d):
        d["doorways"].append({"id": "front", "between": ["lobby", "outside"], "at": [4, 1]})
    assert message(tmp_path, resolver, inner) == \
        "doorways[1].at: (4, 1) is not on a wall between 'lobby' and the outside"

    def outer(d):
        d["doorways"].append({"id": "front", "between": ["outside", "lobby"], "at": [8, 1]})
    world = load_world(write(tmp_path, broken(outer)), resolver)
    assert world.get("front").rooms == ("lobby", "outside")
    assert world.get("front").normal == (1.0, 0.0)


def test_error_rooms_overlap(tmp_path, resolver):
    assert message(tmp_path, resolver, lambda d: d["rooms"][1].update(extent=[3, 0, 8, 4])) == \
        "rooms[1].extent: overlaps room 'kitchen'"


def test_error_person_and_robot_positions(tmp_path, resolver):
    assert message(tmp_path, resolver, lambda d: d["person"].update(at=[1.5, 2])) == \
        "person.at: (1.5, 2) is not inside room 'lobby'"
    assert message(tmp_path, resolver, lambda d: d["robot"].update(room="kitchen", at=[1.5, 2])) == \
        "robot.at: (1.5, 2) is inside furniture 'table'"


def test_error_yaml_syntax_names_line_and_column(tmp_path, resolver):
    err = error_of(tmp_path, resolver, "world: tiny\nrooms:\n  - id: kitchen\n   class: Kitchen\n")
    assert err.path == "line 4, column 4"
    assert err.message.startswith("YAML syntax error: ")
    assert err.line == 4
    err = error_of(tmp_path, resolver, "world: tiny\nworld: other\n")
    assert f"{err.path}: {err.message}" == "line 2, column 1: YAML error: duplicate key 'world'"


def test_error_empty_or_missing_file(tmp_path, resolver):
    err = error_of(tmp_path, resolver, "")
    assert f"{err.path}: {err.message}" == "file: the file is empty; a world needs at least 'world' and 'rooms'"
    with pytest.raises(WorldError) as info:
        load_world(tmp_path / "nope.yaml", resolver)
    assert str(info.value) == f"{tmp_path / 'nope.yaml'}: file: no such file"


def test_all_errors_are_collected(tmp_path, resolver):
    def change(d):
        d["furniture"][0]["room"] = "kitchn"
        d["objects"][0]["class"] = "Mugg"
        d["rooms"][0]["id"] = "Kitchen"
    err = error_of(tmp_path, resolver, broken(change))
    paths = [e.path for e in err.errors]
    assert paths[0] == "rooms[0].id"
    assert {"furniture[0].room", "objects[0].class"} <= set(paths)


def test_parse_world_from_text_uses_the_project_ontology_by_default():
    world = parse_world(yaml.safe_dump(tiny(), sort_keys=False), file="inline.yaml")
    assert world.get("mug").class_iri == str(HOME.Mug)
    with pytest.raises(WorldError, match=r"^inline\.yaml: world: "):
        parse_world("world: Tiny\nrooms: []\n", file="inline.yaml")
