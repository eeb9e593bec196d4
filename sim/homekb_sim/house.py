"""The pybullet house: floor, walls, furniture, objects and the person, built from a layout.

Static things (floor, walls, furniture, the person) have mass 0; objects are rigid
boxes with mass that rest on their furniture under gravity, so physics decides
whether something put down stays put. Each body's owner is remembered, so a camera's
segmentation mask and a contact point can be turned back into world ids.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import pybullet as p

from homekb_sim.layout import BOARD, SIDES, Layout, Piece
from homekb_sim.placement import Spot

#: RGBA of the colour names world files use; anything else is drawn grey.
COLOURS: dict[str, tuple[float, float, float, float]] = {
    "white": (0.95, 0.95, 0.95, 1), "grey": (0.55, 0.55, 0.55, 1), "gray": (0.55, 0.55, 0.55, 1),
    "silver": (0.75, 0.75, 0.8, 1), "black": (0.1, 0.1, 0.1, 1), "brown": (0.55, 0.35, 0.2, 1),
    "red": (0.85, 0.1, 0.1, 1), "blue": (0.15, 0.3, 0.85, 1), "green": (0.15, 0.65, 0.25, 1),
    "yellow": (0.95, 0.85, 0.15, 1), "orange": (1.0, 0.55, 0.1, 1), "pink": (1.0, 0.55, 0.75, 1),
    "purple": (0.55, 0.25, 0.7, 1), "transparent": (0.7, 0.85, 0.95, 1),
    "multicoloured": (0.9, 0.4, 0.9, 1), "multicolored": (0.9, 0.4, 0.9, 1),
}
DEFAULT_RGBA = (0.6, 0.6, 0.6, 1)
DENSITY = 300.0            # kg/m^3 for objects (they are boxes)
PERSON_RADIUS = 0.22
PERSON_HEIGHT = 1.65


def rgba(colour: str | None) -> tuple[float, float, float, float]:
    return COLOURS.get((colour or "").lower(), DEFAULT_RGBA)


@dataclass
class House:
    """The bodies of one simulated house and who owns which body."""

    client: int
    layout: Layout
    floor: int
    walls: list[int]
    furniture: dict[str, int]                 # furniture id -> body
    objects: dict[str, int]                   # object id -> body
    person: int | None
    owner: dict[int, str] = field(default_factory=dict)  # body -> id ("floor", "wall", "person")

    def object_of(self, body: int) -> str | None:
        name = self.owner.get(body)
        return name if name in self.objects else None

    def position(self, object_id: str) -> tuple[float, float, float]:
        pos, _ = p.getBasePositionAndOrientation(self.objects[object_id], physicsClientId=self.client)
        return pos  # type: ignore[return-value]


def build_house(client: int, layout: Layout, spots: Mapping[str, Spot]) -> House:
    """Create every body of the house in the pybullet client ``client``."""
    world = layout.world
    xmin, ymin, xmax, ymax = layout.bounds
    floor = _box(client, ((xmin + xmax) / 2, (ymin + ymax) / 2, -0.05),
                 ((xmax - xmin) / 2 + 0.5, (ymax - ymin) / 2 + 0.5, 0.05), (0.85, 0.82, 0.75, 1))
    house = House(client, layout, floor, [], {}, {}, None)
    house.owner[floor] = "floor"
    for wall in layout.walls:
        body = _box(client, wall.centre, wall.half, (0.9, 0.9, 0.88, 1))
        house.walls.append(body)
        house.owner[body] = "wall"
    for piece in layout.pieces:
        body = _furniture(client, piece)
        house.furniture[piece.id] = body
        house.owner[body] = piece.id
    for obj in world.objects:
        spot = spots[obj.id]
        body = _object(client, obj.size, rgba(obj.colour), spot)
        house.objects[obj.id] = body
        house.owner[body] = obj.id
    if world.person is not None:
        house.person = _person(client, world.person.at)
        house.owner[house.person] = "person"
    return house


def _box(client: int, centre, half, colour, mass: float = 0.0, yaw: float = 0.0) -> int:
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=colour, physicsClientId=client)
    return p.createMultiBody(mass, col, vis, centre, p.getQuaternionFromEuler((0, 0, yaw)),
                             physicsClientId=client)


def furniture_parts(piece: Piece) -> list[tuple[tuple[float, float, float], tuple[float, float, float]]]:
    """The boxes of a piece of furniture, (centre, half extents) in its own frame (z from
    the floor): one box when solid; back, sides, boards and top when open."""
    w, d, h = piece.furniture.size
    if piece.open_side is None:
        return [((0.0, 0.0, h / 2), (w / 2, d / 2, h / 2))]
    nx, ny = SIDES[piece.open_side]
    t = BOARD / 2
    parts = []
    if nx:  # open along x: the back is at -nx, the sides at +-y
        parts.append(((-nx * (w / 2 - t), 0.0, h / 2), (t, d / 2, h / 2)))
        parts += [((0.0, sy * (d / 2 - t), h / 2), (w / 2, t, h / 2)) for sy in (-1, 1)]
    else:
        parts.append(((0.0, -ny * (d / 2 - t), h / 2), (w / 2, t, h / 2)))
        parts += [((sx * (w / 2 - t), 0.0, h / 2), (t, d / 2, h / 2)) for sx in (-1, 1)]
    for z in piece.boards:
        parts.append(((0.0, 0.0, z + t), (w / 2, d / 2, t)))
    parts.append(((0.0, 0.0, h - t), (w / 2, d / 2, t)))
    return parts


def _furniture(client: int, piece: Piece) -> int:
    x, y, yaw = piece.furniture.pose
    parts = furniture_parts(piece)
    colour = rgba(piece.furniture.colour)
    col = p.createCollisionShapeArray([p.GEOM_BOX] * len(parts), halfExtents=[h for _, h in parts],
                                      collisionFramePositions=[c for c, _ in parts], physicsClientId=client)
    vis = p.createVisualShapeArray([p.GEOM_BOX] * len(parts), halfExtents=[h for _, h in parts],
                                   visualFramePositions=[c for c, _ in parts],
                                   rgbaColors=[colour] * len(parts), physicsClientId=client)
    return p.createMultiBody(0, col, vis, (x, y, 0.0), p.getQuaternionFromEuler((0, 0, yaw)),
                             physicsClientId=client)


def _object(client: int, size, colour, spot: Spot) -> int:
    w, d, h = size
    mass = max(0.05, DENSITY * w * d * h)
    body = _box(client, (spot.x, spot.y, spot.z + h / 2 + 0.002), (w / 2, d / 2, h / 2), colour,
                mass=mass, yaw=spot.yaw)
    p.changeDynamics(body, -1, lateralFriction=0.9, rollingFriction=0.001, spinningFriction=0.001,
                     activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING, physicsClientId=client)
    return body


def _person(client: int, at: tuple[float, float]) -> int:
    col = p.createCollisionShape(p.GEOM_CYLINDER, radius=PERSON_RADIUS, height=PERSON_HEIGHT,
                                 physicsClientId=client)
    vis = p.createVisualShape(p.GEOM_CYLINDER, radius=PERSON_RADIUS, length=PERSON_HEIGHT,
                              rgbaColor=(0.95, 0.75, 0.6, 1), physicsClientId=client)
    return p.createMultiBody(0, col, vis, (at[0], at[1], PERSON_HEIGHT / 2), physicsClientId=client)

