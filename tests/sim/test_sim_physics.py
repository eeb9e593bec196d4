"""The robot and the house in real pybullet physics (p.DIRECT): objects rest on their
furniture, the base collides, the arm has a reach limit, physics decides whether a
placed object stays, the camera sees what is in front of it."""

from __future__ import annotations

import math

import pytest

from homekb.paths import DEFAULT_WORLD
from homekb.world import load_world
from homekb_sim.errors import ActionFailed, MotionFailed
from homekb_sim.simulation import Simulation

BIG_TABLE_WORLD = """
world: big_table_room
rooms:
  - id: hall
    class: Lobby
    extent: [0, 0, 6, 6]
furniture:
  - id: big_table
    class: DiningTable
    room: hall
    pose: [3, 3, 0]
    size: [3.0, 3.0, 0.75]
objects:
  - id: cup
    class: Cup
    on: big_table
    at: [3, 3]
  - id: apple
    class: Apple
    on: big_table
    at: [4.3, 3.0]
robot:
  room: hall
  at: [0.8, 0.8]
"""


def geometry_world(path):
    return load_world(path, resolve_class=lambda name: name)


@pytest.fixture(scope="module")
def sim():
    with Simulation(geometry_world(DEFAULT_WORLD), seed=3) as s:
        yield s


def test_every_object_rests_where_it_was_put(sim):
    for oid, spot in sim.spots.items():
        support = sim.support(oid)
        assert support.holder == (spot.furniture or "floor"), oid
        x, y, _ = sim.house.position(oid)
        assert math.hypot(x - spot.x, y - spot.y) < 0.01, oid


def test_the_base_stops_at_the_person_instead_of_passing_through(sim):
    sim.go_to_room("lobby")
    pose = sim.robot.pose()
    px, py = sim.world.person.at
    with pytest.raises(MotionFailed, match="blocked"):
        sim.robot.drive([(px, pose.y), (px, py + 1.0)], None)
    x, y = sim.robot.pose().x, sim.robot.pose().y
    assert math.hypot(x - px, y - py) >= 0.4  # two radii: the bodies touched, no more
    sim.go_to_room("lobby")


def test_the_camera_sees_what_is_on_the_furniture_and_not_what_is_elsewhere(sim):
    sim.go_to_furniture("dresser")
    seen = sim.look_at("dresser").seen
    assert {"makeup", "lipstick"} <= set(seen)
    assert "bottle_of_wine" not in seen and "milk" not in seen


def test_an_object_put_on_a_table_stays_there_and_one_put_over_the_edge_falls(sim):
    sim.go_to_furniture("kitchen_counter")
    sim.look_at("kitchen_counter")
    assert sim.grasp("bottle_of_wine") == "I picked up the bottle of wine"
    assert sim.support("bottle_of_wine").holder == "robot"
    sim.go_to_furniture("kitchen_table")
    assert sim.place_on("kitchen_table") == "I put the bottle of wine on the kitchen table"
    assert sim.support("bottle_of_wine").holder == "kitchen_table"
    # Over the edge: the centre of the bread 6 cm beyond the table's side.
    sim.go_to_furniture("kitchen_counter")
    sim.grasp("bread")
    sim.go_to_furniture("kitchen_table")
    table = sim.layout.piece("kitchen_table")
    edge = table.to_world(0.0, -(0.4 + 0.06))
    with pytest.raises(ActionFailed, match="did not stay on the kitchen table: it fell to the floor"):
        sim.place_on("kitchen_table", at=edge)
    assert sim.support("bread").holder == "floor"


def test_handing_over_puts_the_object_in_the_persons_hand(sim):
    sim.go_to_furniture("dresser")
    sim.grasp("makeup")
    sim.go_to_person()
    sim.hand_over()
    assert sim.person_holds("makeup")
    assert sim.support("makeup").holder == "person"


def test_a_grasp_beyond_the_arms_reach_fails(tmp_path):
    world_file = tmp_path / "big_table.yaml"
    world_file.write_text(BIG_TABLE_WORLD)
    with Simulation(geometry_world(world_file), seed=1) as sim:
        with pytest.raises(ActionFailed, match="the cup is beyond my reach"):
            sim.grasp("cup")  # 1.5 m from every side of the table
        assert sim.robot.held is None
        assert sim.grasp("apple") == "I picked up the apple"  # 0.2 m from the edge
