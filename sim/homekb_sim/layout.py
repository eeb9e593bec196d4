"""The house's geometry, computed once from a world file: walls, furniture shapes, surfaces.

Everything the simulation builds and the planner avoids comes from here, so the
pybullet bodies, the occupancy grid and the map picture agree. Pure geometry: no
pybullet, no ontology (a piece of furniture is a box with a height; whether it is a
"table" is the knowledge base's business).

Furniture is a solid box, or an *open* box (back, sides, top and bottom, the front
open, with shelf boards inside) when objects are put ``in`` it or it is too tall for
the robot to reach its top (a bookshelf, a fridge). The open side is the one that
faces the middle of its room with free floor in front of it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from homekb.world import Furniture, Room, World

WALL_THICKNESS = 0.1
WALL_HEIGHT = 2.2
BOARD = 0.03                 # thickness of the boards of open furniture (m)
SHELF_SPACING = 0.42         # vertical distance between shelf boards (m)
#: The robot reaches surfaces up to this height; taller furniture gets shelves inside.
REACH_HEIGHT = 1.2
#: The robot stands this far from a furniture's side (its centre, m), and keeps this far
#: (its centre) from walls and other furniture.
STANDOFF = 0.38
CLEARANCE = 0.30
#: Sides, in the furniture's own frame: outward normal (local x, local y).
SIDES = {"+x": (1.0, 0.0), "-x": (-1.0, 0.0), "+y": (0.0, 1.0), "-y": (0.0, -1.0)}


@dataclass(frozen=True)
class Box:
    """An axis-aligned (in the house frame) box: centre and half extents."""

    centre: tuple[float, float, float]
    half: tuple[float, float, float]


@dataclass(frozen=True)
class Surface:
    """A flat area objects rest on: a furniture's top, a shelf board or an open box's floor.

    ``half`` are half extents in the furniture's own frame around its centre; ``z`` is
    the height of the surface; ``relation`` is how an object on it is described
    ("on" the top or a shelf board, "in" the inside of a cabinet).
    """

    furniture: str
    z: float
    half: tuple[float, float]
    relation: str
    inside: bool
    headroom: float = math.inf     # free height above it (inside open furniture)


@dataclass(frozen=True)
class Piece:
    """One piece of furniture as the simulation shapes it."""

    furniture: Furniture
    open_side: str | None          # "+x" | "-x" | "+y" | "-y" | None for a solid box
    surfaces: tuple[Surface, ...]
    boards: tuple[float, ...]      # z of the inner boards' bottoms (open furniture)
    stands: tuple[tuple[float, float, float], ...] = ()  # (x, y, yaw): where the robot can stand to use it

    @property
    def id(self) -> str:
        return self.furniture.id

    def to_world(self, lx: float, ly: float) -> tuple[float, float]:
        """A point in the furniture's frame, in house coordinates."""
        x, y, yaw = self.furniture.pose
        c, s = math.cos(yaw), math.sin(yaw)
        return (x + c * lx - s * ly, y + s * lx + c * ly)

    def to_local(self, wx: float, wy: float) -> tuple[float, float]:
        x, y, yaw = self.furniture.pose
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy = wx - x, wy - y
        return (c * dx + s * dy, -s * dx + c * dy)

    def side_normal(self, side: str) -> tuple[float, float]:
        """The outward normal of a side, in house coordinates."""
        nx, ny = SIDES[side]
        yaw = self.furniture.pose[2]
        c, s = math.cos(yaw), math.sin(yaw)
        return (c * nx - s * ny, s * nx + c * ny)

    def side_points(self, side: str, offset: float, spacing: float = 0.2) -> list[tuple[float, float]]:
        """Points ``offset`` metres out from a side, every ``spacing`` metres along it."""
        w, d = self.furniture.size[0] / 2, self.furniture.size[1] / 2
        nx, ny = SIDES[side]
        length = 2 * (d if nx else w)
        n = max(1, int(length / spacing))
        out = []
        for i in range(n):
            t = -length / 2 + (i + 0.5) * length / n
            lx, ly = (nx * (w + offset), t) if nx else (t, ny * (d + offset))
            out.append(self.to_world(lx, ly))
        return out


@dataclass(frozen=True)
class Layout:
    """The geometry of a whole house."""

    world: World
    walls: tuple[Box, ...]
    pieces: tuple[Piece, ...]
    bounds: tuple[float, float, float, float]  # xmin, ymin, xmax, ymax of all rooms

    def piece(self, furniture_id: str) -> Piece:
        for p in self.pieces:
            if p.id == furniture_id:
                return p
        raise KeyError(furniture_id)

    def room_at(self, x: float, y: float) -> Room | None:
        for room in self.world.rooms:
            if room.contains(x, y):
                return room
        return None


def build_layout(world: World) -> Layout:
    """The walls (with their doorway openings) and the furniture shapes of a world."""
    xs = [v for r in world.rooms for v in (r.extent[0], r.extent[2])]
    ys = [v for r in world.rooms for v in (r.extent[1], r.extent[3])]
    bounds = (min(xs), min(ys), max(xs), max(ys))
    held_inside = {o.placement.target for o in world.objects
                   if o.placement and o.placement.relation == "in" and not o.placement.target_is_room}
    pieces = []
    for f in world.furniture:
        piece = _piece(world, f, f.id in held_inside)
        sides = (piece.open_side,) if piece.open_side else tuple(SIDES)
        stands = [st for side in sides for st in _stands(world, piece, side)]
        pieces.append(replace(piece, stands=tuple(stands)))
    pieces = tuple(pieces)
    return Layout(world, tuple(_walls(world)), pieces, bounds)


# --------------------------------------------------------------------------- walls


def _walls(world: World) -> list[Box]:
    """Wall boxes along every room edge, edges shared by two rooms built once, with the
    doorways cut out."""
    lines: dict[tuple[str, float], list[tuple[float, float]]] = {}

    def add(axis: str, fixed: float, lo: float, hi: float) -> None:
        for key in lines:
            if key[0] == axis and abs(key[1] - fixed) <= 0.05:
                lines[key].append((lo, hi))
                return
        lines[(axis, fixed)] = [(lo, hi)]

    for room in world.rooms:
        xmin, ymin, xmax, ymax = room.extent
        add("x", ymin, xmin, xmax)   # a wall running along x, at y = fixed
        add("x", ymax, xmin, xmax)
        add("y", xmin, ymin, ymax)
        add("y", xmax, ymin, ymax)
    boxes = []
    for (axis, fixed), spans in lines.items():
        merged = _merge(spans)
        cuts = []
        for door in world.doorways:
            along, across = (door.at[0], door.at[1]) if axis == "x" else (door.at[1], door.at[0])
            runs_along = (abs(door.normal[1]) > 0.5) if axis == "x" else (abs(door.normal[0]) > 0.5)
            if runs_along and abs(across - fixed) <= 0.05:
                cuts.append((along - door.width / 2, along + door.width / 2))
        t = WALL_THICKNESS / 2
        for lo, hi in _subtract(merged, cuts):
            if hi - lo < 1e-3:
                continue
            # Walls overlap at the corners by half their thickness, so no gap is left.
            lo_e, hi_e = lo - t, hi + t
            if axis == "x":
                boxes.append(Box(((lo_e + hi_e) / 2, fixed, WALL_HEIGHT / 2),
                                 ((hi_e - lo_e) / 2, t, WALL_HEIGHT / 2)))
            else:
                boxes.append(Box((fixed, (lo_e + hi_e) / 2, WALL_HEIGHT / 2),
                                 (t, (hi_e - lo_e) / 2, WALL_HEIGHT / 2)))
    return boxes


def _merge(spans: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out: list[tuple[float, float]] = []
    for lo, hi in sorted(spans):
        if out and lo <= out[-1][1] + 1e-6:
            out[-1] = (out[-1][0], max(out[-1][1], hi))
        else:
            out.append((lo, hi))
    return out


def _subtract(spans: list[tuple[float, float]], cuts: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out = list(spans)
    for c0, c1 in cuts:
        nxt = []
        for lo, hi in out:
            if c1 <= lo or c0 >= hi:
                nxt.append((lo, hi))
                continue
            if c0 > lo:
                nxt.append((lo, c0))
            if c1 < hi:
                nxt.append((c1, hi))
        out = nxt
    return out


# --------------------------------------------------------------------------- furniture


def _piece(world: World, f: Furniture, holds_inside: bool) -> Piece:
    w, d, h = f.size
    tall = h > REACH_HEIGHT
    if not (holds_inside or tall):
        top = Surface(f.id, h, (w / 2 - 0.03, d / 2 - 0.03), "on", False)
        return Piece(f, None, (top,), ())
    side = _open_side(world, f)
    inner = (w / 2 - BOARD - 0.02, d / 2 - BOARD - 0.02)  # inside the back and the side walls
    boards = [0.0]
    while boards[-1] + SHELF_SPACING < min(h - BOARD - 0.25, REACH_HEIGHT):
        boards.append(boards[-1] + SHELF_SPACING)
    surfaces = []
    for i, z in enumerate(boards):
        above = (boards[i + 1] if i + 1 < len(boards) else h - BOARD) - (z + BOARD)
        # A board of a tall shelf is "on"; the inside of a cabinet or fridge is "in".
        relation = "in" if holds_inside else "on"
        surfaces.append(Surface(f.id, z + BOARD, inner, relation, True, above))
    if not tall:
        surfaces.append(Surface(f.id, h, (w / 2 - 0.03, d / 2 - 0.03), "on", False))
    return Piece(f, side, tuple(surfaces), tuple(boards))


def _open_side(world: World, f: Furniture) -> str:
    """The side facing the middle of the room, among those with floor in front of them."""
    cx, cy = world.room(f.room).centre
    probe = Piece(f, None, (), ())
    best, best_score = "-y", -math.inf
    for side in SIDES:
        nx, ny = probe.side_normal(side)
        vx, vy = cx - f.pose[0], cy - f.pose[1]
        facing = (nx * vx + ny * vy) / (math.hypot(vx, vy) or 1.0)
        score = len(_stands(world, probe, side)) / len(probe.side_points(side, STANDOFF)) * 2 + facing
        if score > best_score + 1e-9:
            best, best_score = side, score
    return best


def _stands(world: World, piece: Piece, side: str) -> list[tuple[float, float, float]]:
    """Points in front of a side where the robot fits, facing the furniture."""
    room = world.room(piece.furniture.room)
    nx, ny = piece.side_normal(side)
    yaw = math.atan2(-ny, -nx)
    margin = CLEARANCE + WALL_THICKNESS / 2
    return [(x, y, yaw) for x, y in piece.side_points(side, STANDOFF)
            if room.contains(x, y, -margin)
            and all(distance_to(o, x, y) >= CLEARANCE for o in world.furniture if o.id != piece.id)]


def distance_to(f: Furniture, x: float, y: float) -> float:
    """Distance from a floor point to a furniture's footprint (0 inside it)."""
    fx, fy, yaw = f.pose
    c, s = math.cos(yaw), math.sin(yaw)
    lx, ly = c * (x - fx) + s * (y - fy), -s * (x - fx) + c * (y - fy)
    return math.hypot(max(abs(lx) - f.size[0] / 2, 0.0), max(abs(ly) - f.size[1] / 2, 0.0))
