"""The simulated house's geometry without physics: walls and doorways, the occupancy grid,
A* paths, unreachable targets, and where objects are put for a seed."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from homekb.paths import DEFAULT_WORLD
from homekb.world import Placement, load_world
from homekb_sim.errors import Unreachable
from homekb_sim.layout import build_layout
from homekb_sim.navigation import Grid, room_goal
from homekb_sim.placement import PlacementError, place_objects, reachable


def geometry_world(path: Path | str = DEFAULT_WORLD):
    return load_world(path, resolve_class=lambda name: name)


@pytest.fixture(scope="module")
def layout():
    return build_layout(geometry_world())


def test_walls_leave_the_doorways_open(layout):
    grid = Grid(layout)
    # The middle of each doorway is free for the robot; the walls beside it are not.
    for door in layout.world.doorways:
        if "outside" in door.rooms:
            continue
        assert grid.free(*door.at), door.id
        nx, ny = door.normal
        beside = (door.at[0] + ny * (door.width / 2 + 0.3), door.at[1] - nx * (door.width / 2 + 0.3))
        assert not grid.free(*beside), door.id


def test_a_star_finds_a_path_through_the_doorways(layout):
    grid = Grid(layout, person=layout.world.person.at)
    goal = room_goal(grid, layout, "bedroom")
    path = grid.plan((6.0, 1.5), [goal], "the bedroom")
    points = [(6.0, 1.5)] + list(path.waypoints)
    assert all(grid.line_free(a, b) for a, b in zip(points, points[1:]))
    assert layout.room_at(*points[-1]).id == "bedroom"
    # From the lobby the bedroom is only reached through the living room: the straight
    # line is 6 m, the path through two doorways is longer.
    assert path.length > math.dist((6.0, 1.5), points[-1]) + 0.5


def test_a_target_behind_a_too_narrow_doorway_is_unreachable(tmp_path):
    text = DEFAULT_WORLD.read_text().replace("at: [4, 6.5]\n    width: 0.9", "at: [4, 6.5]\n    width: 0.5")
    assert "width: 0.5" in text
    world_file = tmp_path / "narrow.yaml"
    world_file.write_text(text)
    layout = build_layout(geometry_world(world_file))
    grid = Grid(layout)
    goal = room_goal(grid, layout, "bedroom")
    with pytest.raises(Unreachable, match="no path for me to the bedroom"):
        grid.plan((6.0, 1.5), [goal], "the bedroom")
    # The living room is still reachable.
    assert grid.plan((6.0, 1.5), [room_goal(grid, layout, "living_room")], "the living room").waypoints


def test_every_furniture_has_somewhere_to_stand(layout):
    grid = Grid(layout, person=layout.world.person.at)
    for piece in layout.pieces:
        assert any(grid.free(x, y) for x, y, _ in piece.stands), piece.id


def test_the_same_seed_gives_the_same_house_and_another_seed_moves_the_unknown_objects(layout):
    a, b, c = place_objects(layout, 4), place_objects(layout, 4), place_objects(layout, 5)
    assert a == b
    unknown = [o.id for o in layout.world.objects if not o.location_known]
    assert any(a[i].furniture != c[i].furniture for i in unknown)
    # What the KB knows stays where the world file says, whatever the seed.
    for obj in layout.world.objects:
        if obj.location_known:
            assert a[obj.id].furniture == c[obj.id].furniture == obj.placement.target


def test_random_spots_are_within_the_robots_reach_and_pins_are_kept(layout):
    pins = {"hammer": Placement("on", "lobby_table", False, "lobby")}
    spots = place_objects(layout, 11, pins=pins)
    assert spots["hammer"].furniture == "lobby_table"
    for oid, spot in spots.items():
        if spot.furniture is not None:
            assert reachable(layout.piece(spot.furniture), spot.x, spot.y), oid


def test_an_object_too_big_for_its_furniture_is_refused(tmp_path):
    text = DEFAULT_WORLD.read_text().replace(
        "    on: desk\n    size: [0.33, 0.23, 0.02]", "    on: desk\n    size: [3.0, 0.23, 0.02]")
    world_file = tmp_path / "big.yaml"
    world_file.write_text(text)
    with pytest.raises(PlacementError, match="'laptop'.*does not fit on 'desk'"):
        place_objects(build_layout(geometry_world(world_file)), 1)
