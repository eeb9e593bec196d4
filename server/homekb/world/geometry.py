"""Floor-plane geometry of a world: rotated rectangles, room walls, doorway clearance.

The checker needs it to tell whether furniture fits its room, overlaps other furniture
or blocks a doorway, and which wall a doorway is on; ``Furniture.footprint`` needs it
for its corners. Plain functions over floor points (metres, radians), no state; kept
apart so the rules in ``checks`` read as rules, not as arithmetic.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Protocol


class Room(Protocol):
    """What the wall functions read of a room (``model.Room`` has it; model.py imports this module)."""

    @property
    def extent(self) -> tuple[float, float, float, float]: ...


class Doorway(Protocol):
    """What ``door_zone`` reads of a doorway (``model.Doorway`` has it)."""

    @property
    def at(self) -> tuple[float, float]: ...
    @property
    def normal(self) -> tuple[float, float]: ...
    @property
    def width(self) -> float: ...

#: How far (m) a doorway's ``at`` may be off the wall line, and rooms' walls apart.
WALL_TOLERANCE = 0.05
#: Free space kept clear on each side of a doorway (m), for the robot to pass.
DOOR_CLEARANCE = 0.5


def interval_overlap(a0: float, a1: float, b0: float, b1: float) -> float:
    """How far the intervals a0..a1 and b0..b1 overlap (negative: the gap between them)."""
    return min(a1, b1) - max(a0, b0)


Wall = tuple[str, float, float, float, tuple[float, float]]  # axis, fixed, lo, hi, normal


def walls(room: Room) -> list[Wall]:
    """The room's four walls: (axis the wall runs along, fixed coordinate, lo, hi,
    outward normal)."""
    xmin, ymin, xmax, ymax = room.extent
    return [("x", ymin, xmin, xmax, (0.0, -1.0)), ("x", ymax, xmin, xmax, (0.0, 1.0)),
            ("y", xmin, ymin, ymax, (-1.0, 0.0)), ("y", xmax, ymin, ymax, (1.0, 0.0))]


def shared_walls(a: Room, b: Room) -> list[Wall]:
    """The stretches of wall that ``a`` and ``b`` share, normals pointing from a to b."""
    out: list[Wall] = []
    for axis, fixed, lo, hi, normal in walls(a):
        for axis_b, fixed_b, lo_b, hi_b, normal_b in walls(b):
            if (axis == axis_b and abs(fixed - fixed_b) <= WALL_TOLERANCE
                    and normal == (-normal_b[0], -normal_b[1])):
                s_lo, s_hi = max(lo, lo_b), min(hi, hi_b)
                if s_hi - s_lo > 1e-9:
                    out.append((axis, (fixed + fixed_b) / 2, s_lo, s_hi, normal))
    return out


def wall_shared(wall: Wall, other: Room) -> bool:
    """Whether some of ``wall`` is also a wall of ``other`` (so it does not face the outside)."""
    axis, fixed, lo, hi, normal = wall
    for axis_b, fixed_b, lo_b, hi_b, normal_b in walls(other):
        if (axis == axis_b and abs(fixed - fixed_b) <= WALL_TOLERANCE
                and normal == (-normal_b[0], -normal_b[1]) and min(hi, hi_b) - max(lo, lo_b) > 1e-9):
            return True
    return False


def rectangle(x: float, y: float, yaw: float, width: float, depth: float) -> list[tuple[float, float]]:
    """The four corners, counter-clockwise, of a rectangle centred at (x, y) and turned by ``yaw``."""
    c, s = math.cos(yaw), math.sin(yaw)
    hw, hd = width / 2, depth / 2
    return [(x + c * dx - s * dy, y + s * dx + c * dy)
            for dx, dy in ((-hw, -hd), (hw, -hd), (hw, hd), (-hw, hd))]


def door_zone(door: Doorway) -> list[tuple[float, float]]:
    """The floor area that must stay free around a doorway."""
    nx, ny = door.normal
    yaw = math.atan2(ny, nx)  # local x across the wall, local y along it
    return rectangle(door.at[0], door.at[1], yaw, 2 * DOOR_CLEARANCE, door.width)


def polygon_area(points: list[tuple[float, float]]) -> float:
    """The area of a simple polygon (the shoelace formula); 0 for fewer than three points."""
    if len(points) < 3:
        return 0.0
    area = 0.0
    for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1]):
        area += x0 * y1 - x1 * y0
    return abs(area) / 2


def clip(subject: list[tuple[float, float]], clipper: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Sutherland-Hodgman: the intersection of two convex counter-clockwise polygons."""
    output = list(subject)
    for c0, c1 in zip(clipper, clipper[1:] + clipper[:1]):
        if not output:
            break
        ex, ey = c1[0] - c0[0], c1[1] - c0[1]

        def side(p: tuple[float, float]) -> float:
            return ex * (p[1] - c0[1]) - ey * (p[0] - c0[0])

        points, output = output, []
        for p, q in zip(points, points[1:] + points[:1]):
            sp, sq = side(p), side(q)
            if sq >= 0:
                if sp < 0:
                    t = sp / (sp - sq)
                    output.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
                output.append(q)
            elif sp >= 0:
                t = sp / (sp - sq)
                output.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return output


def inside(point: Sequence[float], polygon: list[tuple[float, float]], tolerance: float) -> bool:
    """Whether a point lies in a convex counter-clockwise polygon (grown by ``tolerance``)."""
    px, py = point[0], point[1]
    for (x0, y0), (x1, y1) in zip(polygon, polygon[1:] + polygon[:1]):
        length = math.hypot(x1 - x0, y1 - y0)
        if length == 0:
            continue
        if ((x1 - x0) * (py - y0) - (y1 - y0) * (px - x0)) / length < -tolerance:
            return False
    return True
