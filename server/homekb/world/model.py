"""What a world is: the dataclasses a checked world file becomes.

A world file (``kb/worlds/*.yaml``, format in ``kb/worlds/README.md``) describes a home:
rooms with their extents, the doorways between them, the static furniture with poses
and sizes, the graspable objects and where they are, and where the person and the
robot start. These frozen dataclasses are that home once ``loader`` has read it and
``checks`` has found nothing wrong, so whoever holds a :class:`World` may trust it:
the KB (through ``rdf``) and the simulator read the same objects. The ids, the
namespaces of the individuals and :class:`WorldError` live here because every other
module of the layer names them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from rdflib import Namespace

from homekb.api.vocab import HOME_NS, HW_NS, KNOWROB_NS
from homekb.world import geometry

KNOWROB = Namespace(KNOWROB_NS)
HOME = Namespace(HOME_NS)
HW = Namespace(HW_NS)

#: Ids name individuals (``hw:<id>``): lower-case letters, digits and ``_``.
ID_PATTERN = re.compile(r"[a-z][a-z0-9_]*\Z")
#: ``between: [lobby, outside]``: the one room-like name that is not a room.
OUTSIDE = "outside"
#: Ids the loader gives to individuals of its own.
RESERVED_IDS = frozenset({OUTSIDE, "person", "robot"})


# --------------------------------------------------------------------------- errors


class WorldError(ValueError):
    """A world file is broken. ``str`` is ``"<file>: <path>: <message>"``.

    ``path`` names the entry (``furniture[3].room``, or ``line 4, column 2`` for YAML
    syntax), ``line`` is its line in the file where known. ``errors`` lists every
    problem found, this one first.
    """

    def __init__(self, file: str, path: str, message: str, line: int | None = None,
                 column: int | None = None) -> None:
        self.file = str(file)
        self.path = path
        self.message = message
        self.line = line
        self.column = column
        self.errors: list[WorldError] = [self]
        super().__init__(f"{self.file}: {path}: {message}")

    def located(self) -> str:
        """``file:line:column: path: message``, as compilers say it (line and column
        where YAML gave them)."""
        where = self.file
        if self.line is not None:
            where += f":{self.line}" + (f":{self.column}" if self.column is not None else "")
        if self.path.startswith("line ") and self.line is not None:  # a YAML error: the path is the place
            return f"{where}: {self.message}"
        return f"{where}: {self.path}: {self.message}"


# --------------------------------------------------------------------------- data


class _Named:
    """The main class and the main label of a world entity: the first of each."""

    classes: tuple[str, ...]
    labels: tuple[str, ...]

    @property
    def class_iri(self) -> str:
        return self.classes[0]

    @property
    def label(self) -> str:
        return self.labels[0]


@dataclass(frozen=True)
class Room(_Named):
    """A room: a rectangle on the floor plane (metres), typed with ontology classes."""

    id: str
    classes: tuple[str, ...]  # class IRIs, the first is the main one
    labels: tuple[str, ...]  # the first is the main label
    extent: tuple[float, float, float, float]  # xmin, ymin, xmax, ymax


    @property
    def centre(self) -> tuple[float, float]:
        xmin, ymin, xmax, ymax = self.extent
        return ((xmin + xmax) / 2, (ymin + ymax) / 2)

    def contains(self, x: float, y: float, tolerance: float = 0.0) -> bool:
        xmin, ymin, xmax, ymax = self.extent
        return (xmin - tolerance <= x <= xmax + tolerance
                and ymin - tolerance <= y <= ymax + tolerance)


@dataclass(frozen=True)
class Doorway:
    """An opening in the wall between two rooms (``rooms[1]`` may be ``"outside"``).

    ``normal`` is the unit vector across the wall from ``rooms[0]`` into ``rooms[1]``:
    a robot passes from ``at - 0.5*normal`` to ``at + 0.5*normal``.
    """

    id: str
    rooms: tuple[str, str]
    at: tuple[float, float]
    width: float
    normal: tuple[float, float]


@dataclass(frozen=True)
class Furniture(_Named):
    """Static furniture. ``pose`` is the footprint centre and yaw (radians, CCW)."""

    id: str
    classes: tuple[str, ...]
    labels: tuple[str, ...]
    room: str
    pose: tuple[float, float, float]  # x, y, yaw (radians)
    size: tuple[float, float, float]  # width (local x), depth (local y), height
    colour: str | None = None


    def footprint(self) -> list[tuple[float, float]]:
        """The four floor corners, counter-clockwise."""
        x, y, yaw = self.pose
        return geometry.rectangle(x, y, yaw, self.size[0], self.size[1])


@dataclass(frozen=True)
class Placement:
    """Where an object really is: ``on`` or ``in`` a piece of furniture, or ``in`` a room
    (on its floor). ``at`` is the optional exact floor-plane point."""

    relation: str  # "on" | "in"
    target: str  # a furniture id or a room id
    target_is_room: bool
    room: str  # the room the object is in
    at: tuple[float, float] | None = None

    @property
    def kb_property(self) -> str:
        """The ontology property the KB asserts for it (home:isOn / isInside / inRoom)."""
        if self.target_is_room:
            return str(HOME.inRoom)
        return str(HOME.isOn if self.relation == "on" else HOME.isInside)


@dataclass(frozen=True)
class WorldObject(_Named):
    """A graspable object. ``placement`` is the ground truth (``None``: the file does not
    say, the simulator chooses). ``location_known`` says whether the KB is told it."""

    id: str
    classes: tuple[str, ...]
    labels: tuple[str, ...]
    size: tuple[float, float, float]
    placement: Placement | None = None
    location_known: bool = True
    colour: str | None = None


    @property
    def kb_placement(self) -> Placement | None:
        """The placement the KB believes: the ground truth if known, else ``None``."""
        return self.placement if self.location_known else None


@dataclass(frozen=True)
class Person:
    """Where the person who gives commands starts."""

    room: str
    at: tuple[float, float]


@dataclass(frozen=True)
class Robot:
    """Where the robot starts; ``yaw`` in radians."""

    room: str
    at: tuple[float, float]
    yaw: float = 0.0


@dataclass(frozen=True)
class WorldClass:
    """A class the world file declares (format v2): the home has a kind of thing the
    ontology lacks. ``parents`` are class IRIs; a category (``members`` non-empty) is a
    class its member classes are declared subclasses of ("cleaning supplies")."""

    name: str  # the local name, as in the IRI
    iri: str
    parents: tuple[str, ...]
    labels: tuple[str, ...]  # the first is rdfs:label, the rest synonyms
    plural: str | None = None
    wordnet: str | None = None
    members: tuple[str, ...] = ()  # class IRIs, for a category


@dataclass(frozen=True)
class DefaultLocation:
    """Where things of a class usually are in this home (format v2). ``places`` are the
    ids of the world's rooms and furniture, ``place_classes`` furniture or room classes
    (IRIs). ``mode``: ``extend`` adds to the ontology's defaults, ``replace`` sets them
    aside for this class."""

    class_iri: str
    places: tuple[str, ...]
    place_classes: tuple[str, ...]
    mode: str = "extend"


@dataclass(frozen=True)
class Waypoint(_Named):
    """A spot in a room that ``go`` reaches but that is no room or furniture: an
    entrance, an exit, the charging dock (format v2)."""

    id: str
    classes: tuple[str, ...]
    labels: tuple[str, ...]
    room: str
    at: tuple[float, float]


@dataclass(frozen=True)
class World:
    """A validated world file. ``generated`` says its geometry was laid out by
    ``homekb.world.layout`` because the file gives none."""

    name: str
    label: str
    file: str
    rooms: tuple[Room, ...]
    doorways: tuple[Doorway, ...]
    furniture: tuple[Furniture, ...]
    objects: tuple[WorldObject, ...]
    person: Person | None = None
    robot: Robot | None = None
    version: int = 1
    classes: tuple[WorldClass, ...] = ()
    defaults: tuple[DefaultLocation, ...] = ()
    waypoints: tuple[Waypoint, ...] = ()
    generated: bool = False

    # -- look-ups ---------------------------------------------------------------

    def get(self, entity_id: str) -> Room | Doorway | Furniture | WorldObject | Waypoint:
        """The room, doorway, furniture or object with this id (KeyError if none)."""
        for group in (self.rooms, self.doorways, self.furniture, self.objects, self.waypoints):
            for item in group:
                if item.id == entity_id:
                    return item
        raise KeyError(entity_id)

    def room(self, room_id: str) -> Room:
        for room in self.rooms:
            if room.id == room_id:
                return room
        raise KeyError(room_id)

    def room_of(self, entity_id: str) -> str | None:
        """The room a room, furniture or object is really in (ground truth)."""
        item = self.get(entity_id)
        if isinstance(item, Room):
            return item.id
        if isinstance(item, (Furniture, Waypoint)):
            return item.room
        if isinstance(item, WorldObject):
            return item.placement.room if item.placement else None
        return None

    def ground_truth(self) -> dict[str, Placement | None]:
        """Every object's real placement, the ones unknown to the KB included."""
        return {obj.id: obj.placement for obj in self.objects}

    @staticmethod
    def iri(entity_id: str) -> str:
        """The IRI of an individual of the world: ``hw:<id>``."""
        return str(HW[entity_id])
