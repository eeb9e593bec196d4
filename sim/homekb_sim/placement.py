"""Where every object really is in one simulated episode: the truth, per seed.

The world file says where objects are; an object without an exact point gets a free
spot on its furniture chosen with the seed. Objects the knowledge base is not told
about (``location_known: false``: toys, tools, personal items) are moved, per seed,
to a random piece of furniture the robot can reach (thesis 2.4.1: "randomly located
around the house"), unless an episode pins them. So the KB's beliefs and the truth
differ the way they did in the thesis house, and the same seed always gives the
same house.
"""

from __future__ import annotations

import math
import random
from collections.abc import Mapping
from dataclasses import dataclass, replace

from homekb.world import Placement, World, WorldObject

from homekb_sim.layout import CLEARANCE, Layout, Piece, Surface, distance_to

#: How far into a furniture (from where the robot stands) the arm reaches, horizontally.
ARM_REACH = 0.85
#: Gap kept between objects on a surface (m).
GAP = 0.03
TRIES = 400


class PlacementError(ValueError):
    """An object cannot be put where the world file or the episode says."""


@dataclass(frozen=True)
class Spot:
    """Where an object starts: resting on ``surface`` of ``furniture`` (None: on the floor
    of ``room``), its centre at ``x, y`` and its bottom at ``z``, turned by ``yaw``."""

    object: str
    furniture: str | None
    surface: int
    room: str
    relation: str
    x: float
    y: float
    z: float
    yaw: float

    def placement(self) -> Placement:
        """The same place as the world file's data type (for the truthful user)."""
        if self.furniture is None:
            return Placement("in", self.room, True, self.room, (self.x, self.y))
        return Placement(self.relation, self.furniture, False, self.room, (self.x, self.y))


def place_objects(layout: Layout, seed: int, randomize: bool = True,
                  pins: Mapping[str, Placement] | None = None) -> dict[str, Spot]:
    """A spot for every object of the world. ``pins`` (object id -> placement) override the
    world file and the randomization; ``randomize`` moves the objects the KB does not know."""
    rng = random.Random(seed)
    pins = dict(pins or {})
    world = layout.world
    taken: dict[tuple[str, int], list[tuple[float, float, float, float]]] = {}
    spots: dict[str, Spot] = {}

    def wanted(obj: WorldObject) -> Placement | None:
        if obj.id in pins:
            return pins[obj.id]
        if randomize and not obj.location_known:
            return None
        return obj.placement

    # Exact points first, then the rest of the fixed ones, then the random ones.
    order = sorted(world.objects, key=lambda o: (
        0 if (wanted(o) and wanted(o).at) else 1 if wanted(o) else 2, world.objects.index(o)))
    for obj in order:
        place = wanted(obj)
        if place is None:
            spots[obj.id] = _random_spot(layout, obj, rng, taken)
        elif place.target_is_room:
            spots[obj.id] = _floor_spot(layout, obj, place, rng)
        else:
            spots[obj.id] = _furniture_spot(obj, layout.piece(place.target), place.relation,
                                            place.at, rng, taken)
    return {o.id: spots[o.id] for o in world.objects}


def truth_world(world: World, spots: Mapping[str, Spot]) -> World:
    """The world with every object's placement replaced by where it really is."""
    objects = tuple(replace(o, placement=spots[o.id].placement()) if o.id in spots else o
                    for o in world.objects)
    return replace(world, objects=objects)


# --------------------------------------------------------------------------- spots


def usable(surface: Surface, obj: WorldObject) -> bool:
    """Whether an object fits on a surface: its footprint, its height under the next board."""
    w, d, h = obj.size
    return (surface.half[0] * 2 >= w + 2 * GAP and surface.half[1] * 2 >= d + 2 * GAP
            and surface.headroom >= h + 0.03)


def reachable(piece: Piece, x: float, y: float) -> bool:
    """Whether the robot, standing at one of the furniture's stand points, reaches (x, y)."""
    return any(math.hypot(x - sx, y - sy) <= ARM_REACH - 0.05 for sx, sy, _ in piece.stands)


def _furniture_spot(obj: WorldObject, piece: Piece, relation: str, at: tuple[float, float] | None,
                    rng: random.Random, taken: dict) -> Spot:
    surfaces = [i for i, s in enumerate(piece.surfaces) if s.relation == relation and usable(s, obj)]
    if not surfaces:
        surfaces = [i for i, s in enumerate(piece.surfaces) if usable(s, obj)]
    if not surfaces:
        raise PlacementError(f"object '{obj.id}' ({_size(obj)}) does not fit {relation} '{piece.id}'")
    w, d, _ = obj.size
    if at is not None:
        index = surfaces[0]
        lx, ly = piece.to_local(*at)
        return _spot(piece, obj, index, lx, ly, taken)
    candidates = list(surfaces)
    rng.shuffle(candidates)
    for index in candidates:
        s = piece.surfaces[index]
        hx, hy = s.half[0] - w / 2 - GAP, s.half[1] - d / 2 - GAP
        for _ in range(TRIES // len(candidates)):
            lx, ly = rng.uniform(-hx, hx), rng.uniform(-hy, hy)
            wx, wy = piece.to_world(lx, ly)
            if not reachable(piece, wx, wy):
                continue
            box = (lx - w / 2 - GAP, ly - d / 2 - GAP, lx + w / 2 + GAP, ly + d / 2 + GAP)
            if s.inside:  # seen through the open front: side by side, none behind another
                box = _across(piece, box, s)
            others = taken.get((piece.id, index), [])
            if any(_overlap(box, other if not s.inside else _across(piece, other, s)) for other in others):
                continue
            return _spot(piece, obj, index, lx, ly, taken)
    raise PlacementError(f"no free spot the robot can reach for object '{obj.id}' "
                         f"({_size(obj)}) {relation} '{piece.id}'")


def _spot(piece: Piece, obj: WorldObject, index: int, lx: float, ly: float, taken: dict) -> Spot:
    w, d, _ = obj.size
    taken.setdefault((piece.id, index), []).append(
        (lx - w / 2 - GAP, ly - d / 2 - GAP, lx + w / 2 + GAP, ly + d / 2 + GAP))
    s = piece.surfaces[index]
    x, y = piece.to_world(lx, ly)
    return Spot(obj.id, piece.id, index, piece.furniture.room, s.relation, x, y, s.z,
                piece.furniture.pose[2])


def _random_spot(layout: Layout, obj: WorldObject, rng: random.Random, taken: dict) -> Spot:
    """A random reachable furniture top or shelf board ("on"), for a thing with no usual place."""
    choices = [p for p in layout.pieces if p.stands and any(
        s.relation == "on" and usable(s, obj) for s in p.surfaces)]
    rng.shuffle(choices)
    for piece in choices:
        try:
            return _furniture_spot(obj, piece, "on", None, rng, taken)
        except PlacementError:
            continue
    raise PlacementError(f"no furniture has room for object '{obj.id}' ({_size(obj)})")


def _floor_spot(layout: Layout, obj: WorldObject, place: Placement, rng: random.Random) -> Spot:
    room = layout.world.room(place.target)
    if place.at is not None:
        x, y = place.at
    else:
        xmin, ymin, xmax, ymax = room.extent
        for _ in range(TRIES):
            x, y = rng.uniform(xmin + 0.4, xmax - 0.4), rng.uniform(ymin + 0.4, ymax - 0.4)
            if all(distance_to(f, x, y) > CLEARANCE for f in layout.world.furniture):
                break
        else:
            raise PlacementError(f"no free floor in room '{room.id}' for object '{obj.id}'")
    return Spot(obj.id, None, -1, room.id, "in", x, y, 0.0, 0.0)


def _across(piece: Piece, box: tuple[float, float, float, float], s: Surface) -> tuple[float, float, float, float]:
    """A box stretched over the surface's whole depth, seen from the open side."""
    if piece.open_side in ("+x", "-x"):
        return (-s.half[0], box[1], s.half[0], box[3])
    return (box[0], -s.half[1], box[2], s.half[1])


def _overlap(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def _size(obj: WorldObject) -> str:
    return " x ".join(f"{v:g}" for v in obj.size) + " m"
