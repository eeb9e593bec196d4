"""House world files: load, validate, and turn into RDF.

A world file (``kb/worlds/*.yaml``, format in ``kb/worlds/README.md``) is what a user
writes to describe a home: rooms with their extents, the doorways between them, the
static furniture with poses and sizes, the graspable objects and where they are, and
where the person and the robot start. Two consumers are built from the same file:

* the knowledge base, which gets the ABox triples of :meth:`World.to_turtle` (rooms,
  furniture, objects, their labels, colours, poses, sizes and the locations the KB is
  meant to *know*), and
* the pybullet simulation, which gets the geometry and the *ground truth* of where
  every object really is (:meth:`World.ground_truth`), including the objects whose
  location the KB is not told (``location_known: false``), as in the thesis house
  where toys, tools and personal items have no default location.

Because a user writes the file by hand, everything is checked here, and an error says
which file, which entry and what is wrong (``WorldError``); nothing half-loaded leaks
out. The module has no state and no side effects: functions in, dataclasses out.
Class names in the file are resolved by a caller-supplied function, so this module
does not depend on the reasoner; :func:`class_resolver_from_turtle` builds one from
the ontology files by plain name look-up.
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml
from rdflib import Graph, Literal, Namespace, URIRef

from homekb.api.vocab import HOME_NS, HW_NS, KNOWROB_NS
from rdflib.namespace import OWL, RDF, RDFS, SKOS, XSD

KNOWROB = Namespace(KNOWROB_NS)
HOME = Namespace(HOME_NS)
HW = Namespace(HW_NS)

ClassResolverFn = Callable[[str], "str | None"]

#: Ids name individuals (``hw:<id>``): lower-case letters, digits and ``_``.
ID_PATTERN = re.compile(r"[a-z][a-z0-9_]*\Z")
#: ``between: [lobby, outside]``: the one room-like name that is not a room.
OUTSIDE = "outside"
#: Ids the loader gives to individuals of its own.
RESERVED_IDS = frozenset({OUTSIDE, "person", "robot"})

DEFAULT_DOOR_WIDTH = 0.9
DEFAULT_OBJECT_SIZE = (0.1, 0.1, 0.1)
#: How far (m) a doorway's ``at`` may be off the wall line, and rooms' walls apart.
WALL_TOLERANCE = 0.05
#: Footprints may stick out of their room by this much (m).
EXTENT_TOLERANCE = 0.01
#: Furniture footprints may overlap by at most this area (m^2).
MAX_FURNITURE_OVERLAP = 0.01
#: Free space kept clear on each side of a doorway (m), for the robot to pass.
DOOR_CLEARANCE = 0.5


# --------------------------------------------------------------------------- errors


class WorldError(ValueError):
    """A world file is broken. ``str`` is ``"<file>: <path>: <message>"``.

    ``path`` names the entry (``furniture[3].room``, or ``line 4, column 2`` for YAML
    syntax), ``line`` is its line in the file where known. ``errors`` lists every
    problem found, this one first.
    """

    def __init__(self, file: str, path: str, message: str, line: int | None = None) -> None:
        self.file = str(file)
        self.path = path
        self.message = message
        self.line = line
        self.errors: list[WorldError] = [self]
        super().__init__(f"{self.file}: {path}: {message}")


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
        return _rectangle(x, y, yaw, self.size[0], self.size[1])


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
class World:
    """A validated world file."""

    name: str
    label: str
    file: str
    rooms: tuple[Room, ...]
    doorways: tuple[Doorway, ...]
    furniture: tuple[Furniture, ...]
    objects: tuple[WorldObject, ...]
    person: Person | None = None
    robot: Robot | None = None

    # -- look-ups ---------------------------------------------------------------

    def get(self, entity_id: str) -> Room | Doorway | Furniture | WorldObject:
        """The room, doorway, furniture or object with this id (KeyError if none)."""
        for group in (self.rooms, self.doorways, self.furniture, self.objects):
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
        if isinstance(item, Furniture):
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

    # -- RDF ----------------------------------------------------------------------

    def to_graph(self) -> Graph:
        """The ABox of this world as an rdflib graph (labels are plain literals)."""
        g = Graph()
        g.bind("rdf", RDF)
        g.bind("rdfs", RDFS)
        g.bind("owl", OWL)
        g.bind("xsd", XSD)
        g.bind("skos", SKOS)
        g.bind("knowrob", KNOWROB)
        g.bind("home", HOME)
        g.bind("hw", HW)

        def dbl(value: float) -> Literal:
            return Literal(float(value), datatype=XSD.double)

        def individual(item_id: str, classes: Iterable[str], labels: Sequence[str]) -> URIRef:
            node = HW[item_id]
            g.add((node, RDF.type, OWL.NamedIndividual))
            for cls in classes:
                g.add((node, RDF.type, URIRef(cls)))
            if labels:
                g.add((node, RDFS.label, Literal(labels[0])))
                for alt in labels[1:]:
                    g.add((node, SKOS.altLabel, Literal(alt)))
            return node

        for room in self.rooms:
            node = individual(room.id, room.classes, room.labels)
            g.add((node, HOME.graspable, Literal(False)))
            for prop, value in zip((HOME.minX, HOME.minY, HOME.maxX, HOME.maxY), room.extent):
                g.add((node, prop, dbl(value)))

        labels_by_id = {room.id: room.label for room in self.rooms}
        labels_by_id[OUTSIDE] = OUTSIDE
        if any(OUTSIDE in d.rooms for d in self.doorways):
            individual(OUTSIDE, [str(HOME.Outdoors)], ["outside", "outdoors"])
        for door in self.doorways:
            a, b = door.rooms
            node = individual(door.id, [str(HOME.Doorway)],
                              [f"doorway between {labels_by_id[a]} and {labels_by_id[b]}"])
            g.add((node, HOME.connects, HW[a]))
            g.add((node, HOME.connects, HW[b]))
            g.add((node, HOME.poseX, dbl(door.at[0])))
            g.add((node, HOME.poseY, dbl(door.at[1])))
            g.add((node, HOME.width, dbl(door.width)))

        for item in self.furniture:
            node = individual(item.id, item.classes, item.labels)
            g.add((node, HOME.graspable, Literal(False)))
            g.add((node, HOME.inRoom, HW[item.room]))
            if item.colour:
                g.add((node, HOME.colour, Literal(item.colour)))
            x, y, yaw = item.pose
            g.add((node, HOME.poseX, dbl(x)))
            g.add((node, HOME.poseY, dbl(y)))
            g.add((node, HOME.poseZ, dbl(0.0)))
            g.add((node, HOME.yaw, dbl(yaw)))
            for prop, value in zip((HOME.width, HOME.depth, HOME.height), item.size):
                g.add((node, prop, dbl(value)))

        furniture_by_id = {f.id: f for f in self.furniture}
        for obj in self.objects:
            node = individual(obj.id, obj.classes, obj.labels)
            g.add((node, HOME.graspable, Literal(True)))
            if obj.colour:
                g.add((node, HOME.colour, Literal(obj.colour)))
            for prop, value in zip((HOME.width, HOME.depth, HOME.height), obj.size):
                g.add((node, prop, dbl(value)))
            place = obj.kb_placement
            if place is None:
                continue
            g.add((node, URIRef(place.kb_property), HW[place.target]))
            if place.at is not None:
                g.add((node, HOME.poseX, dbl(place.at[0])))
                g.add((node, HOME.poseY, dbl(place.at[1])))
                if place.target_is_room:
                    g.add((node, HOME.poseZ, dbl(0.0)))
                elif place.relation == "on":
                    g.add((node, HOME.poseZ, dbl(furniture_by_id[place.target].size[2])))

        if self.person is not None:
            node = individual("person", [str(KNOWROB.Person)], ["person", "user"])
            g.add((node, HOME.graspable, Literal(False)))
            g.add((node, HOME.inRoom, HW[self.person.room]))
            g.add((node, HOME.poseX, dbl(self.person.at[0])))
            g.add((node, HOME.poseY, dbl(self.person.at[1])))
        if self.robot is not None:
            node = individual("robot", [str(KNOWROB.Robot)], ["robot"])
            g.add((node, HOME.graspable, Literal(False)))
            g.add((node, HOME.inRoom, HW[self.robot.room]))
            g.add((node, HOME.poseX, dbl(self.robot.at[0])))
            g.add((node, HOME.poseY, dbl(self.robot.at[1])))
            g.add((node, HOME.yaw, dbl(self.robot.yaw)))
        return g

    def to_turtle(self) -> str:
        """The ABox of this world as Turtle text."""
        header = f"# homekb world '{self.name}': ABox generated from its world file by homekb.world\n"
        return header + self.to_graph().serialize(format="turtle")


# --------------------------------------------------------------------------- class resolution


class ClassResolver:
    """Maps a class name, as a user writes it, to a class IRI: by local name (exact,
    then case-insensitive), then rdfs:label, then skos:altLabel (case-insensitive,
    ``_``/``-``/spaces alike). Ties go to the home: namespace, then KnowRob's.
    A plain look-up: no inference."""

    def __init__(self, graph: Graph) -> None:
        self._exact: dict[str, list[str]] = {}
        self._local: dict[str, list[str]] = {}
        self._label: dict[str, list[str]] = {}
        self._alt: dict[str, list[str]] = {}
        self._names: set[str] = set()
        for cls in set(graph.subjects(RDF.type, OWL.Class)):
            if not isinstance(cls, URIRef):
                continue
            iri = str(cls)
            local = _local_name(iri)
            if local:
                self._exact.setdefault(local, []).append(iri)
                self._local.setdefault(local.lower(), []).append(iri)
                self._names.add(local)
            for label in graph.objects(cls, RDFS.label):
                self._label.setdefault(_norm(str(label)), []).append(iri)
                self._names.add(str(label))
            for label in graph.objects(cls, SKOS.altLabel):
                self._alt.setdefault(_norm(str(label)), []).append(iri)

    def __call__(self, name: str) -> str | None:
        if not isinstance(name, str) or not name.strip():
            return None
        name = name.strip()
        for table, key in ((self._exact, name), (self._local, name.lower()),
                           (self._label, _norm(name)), (self._alt, _norm(name))):
            found = table.get(key)
            if found:
                return min(found, key=_namespace_rank)
        return None

    def names(self) -> list[str]:
        """Local names and labels, for 'did you mean' suggestions."""
        return sorted(self._names)


def class_resolver_from_turtle(paths: Iterable[str | Path] | str | Path) -> ClassResolver:
    """A resolver over the owl:Class declarations of these Turtle files."""
    if isinstance(paths, (str, Path)):
        paths = [paths]
    graph = Graph()
    for path in paths:
        graph.parse(str(path), format="turtle")
    return ClassResolver(graph)


def default_class_resolver() -> ClassResolver:
    """A resolver over the project's ontology files (``kb/ontology/*.ttl``)."""
    from homekb.paths import ONTOLOGY_DIR

    return class_resolver_from_turtle(sorted(ONTOLOGY_DIR.glob("*.ttl")))


def _local_name(iri: str) -> str:
    for sep in ("#", "/"):
        if sep in iri:
            iri = iri.rsplit(sep, 1)[1]
    return iri


def _norm(text: str) -> str:
    return " ".join(re.sub(r"[_\-]", " ", text.lower()).split())


def _namespace_rank(iri: str) -> tuple[int, str]:
    if iri.startswith(str(HOME)):
        return (0, iri)
    if iri.startswith(str(KNOWROB)):
        return (1, iri)
    return (2, iri)


# --------------------------------------------------------------------------- loading


def load_world(path: str | Path, resolve_class: ClassResolverFn | None = None) -> World:
    """Read, validate and return the world file at ``path``.

    ``resolve_class`` maps a class name to its IRI (or ``None``); by default the
    project's ontology is used. Raises :class:`WorldError` on any problem.
    """
    path_text = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise WorldError(path_text, "file", "no such file") from None
    except UnicodeDecodeError as exc:
        raise WorldError(path_text, "file", f"not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    except OSError as exc:
        raise WorldError(path_text, "file", f"cannot read it: {exc.strerror or exc}") from None
    return parse_world(text, resolve_class, file=path_text)


def parse_world(text: str, resolve_class: ClassResolverFn | None = None,
                file: str = "<world>") -> World:
    """Validate world-file text (YAML) and return the world; ``file`` names it in errors."""
    if resolve_class is None:
        resolve_class = default_class_resolver()
    try:
        data = yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - a SafeLoader subclass
        node = yaml.compose(text, Loader=_StrictLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "YAML"
        problem = exc.problem or exc.context or "cannot be parsed"
        if exc.context and exc.problem:
            problem = f"{problem} ({exc.context})"
        kind = "YAML error" if isinstance(exc, yaml.constructor.ConstructorError) else "YAML syntax error"
        raise WorldError(file, where, f"{kind}: {problem}", mark.line + 1 if mark else None) from None
    except yaml.YAMLError as exc:
        raise WorldError(file, "YAML", f"YAML syntax error: {exc}") from None
    checker = _Checker(file, _line_index(node), resolve_class)
    world = checker.world(data)
    if checker.errors:
        first = checker.errors[0]
        first.errors = list(checker.errors)
        raise first
    assert world is not None
    return world


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate keys in a mapping, and reads booleans as YAML
    1.2 does: only true/false. (YAML 1.1 reads the key ``on:`` as ``True``, and ``no``
    as false.)"""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        seen: set[Any] = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            try:
                duplicate = key in seen
            except TypeError:
                duplicate = False
            if duplicate:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key!r}", key_node.start_mark)
            try:
                seen.add(key)
            except TypeError:
                pass
        return super().construct_mapping(node, deep=deep)


_StrictLoader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_StrictLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF"))


def _line_index(node: yaml.Node | None) -> dict[str, int]:
    """Maps entry paths (``rooms[0].extent``) to 1-based line numbers."""
    index: dict[str, int] = {}

    def walk(n: yaml.Node, path: str) -> None:
        if isinstance(n, yaml.MappingNode):
            for key, value in n.value:
                sub = f"{path}.{key.value}" if path else str(key.value)
                index[sub] = key.start_mark.line + 1
                walk(value, sub)
        elif isinstance(n, yaml.SequenceNode):
            for i, item in enumerate(n.value):
                sub = f"{path}[{i}]"
                index[sub] = item.start_mark.line + 1
                walk(item, sub)

    if node is not None:
        walk(node, "")
    return index


# --------------------------------------------------------------------------- validation

_TOP_KEYS = ("world", "label", "rooms", "doorways", "furniture", "objects", "person", "robot")
_ROOM_KEYS = ("id", "class", "labels", "extent")
_DOOR_KEYS = ("id", "between", "at", "width")
_FURNITURE_KEYS = ("id", "class", "labels", "room", "pose", "size", "colour")
_OBJECT_KEYS = ("id", "class", "labels", "colour", "on", "in", "at", "size", "location_known")
_PERSON_KEYS = ("room", "at")
_ROBOT_KEYS = ("room", "at", "yaw")


class _Checker:
    """Validates the parsed YAML, collecting every error with its path."""

    def __init__(self, file: str, lines: dict[str, int], resolve_class: ClassResolverFn) -> None:
        self.file = file
        self.lines = lines
        self.resolve_class = resolve_class
        self.errors: list[WorldError] = []
        self.ids: dict[str, str] = {}  # id -> path of the entry that defines it

    # -- reporting -------------------------------------------------------------------

    def err(self, path: str, message: str) -> None:
        self.errors.append(WorldError(self.file, path, message, self._line(path)))

    def _line(self, path: str) -> int | None:
        probe = path
        while probe:
            if probe in self.lines:
                return self.lines[probe]
            cut = max(probe.rfind("."), probe.rfind("["))
            probe = probe[:cut] if cut > 0 else ""
        return None

    # -- generic checks ----------------------------------------------------------------

    def mapping(self, path: str, value: Any, what: str) -> dict[str, Any] | None:
        if not isinstance(value, dict):
            self.err(path, f"expected {what}, got {_show(value)}")
            return None
        return value

    def keys(self, path: str, value: dict[str, Any], allowed: Sequence[str],
             required: Sequence[str]) -> bool:
        ok = True
        for key in value:
            if not isinstance(key, str) or key not in allowed:
                sub = f"{path}.{key}" if path else str(key)
                hint = difflib.get_close_matches(str(key), allowed, n=1)
                suffix = f" (did you mean '{hint[0]}'?)" if hint else \
                    f" (expected one of: {', '.join(allowed)})"
                self.err(sub, f"unknown key{suffix}")
                ok = False
        for key in required:
            if key not in value:
                self.err(f"{path}.{key}" if path else key, "required key is missing")
                ok = False
        return ok

    def numbers(self, path: str, value: Any, count: int, shape: str) -> tuple[float, ...] | None:
        if (not isinstance(value, (list, tuple)) or len(value) != count
                or not all(_is_number(v) for v in value)):
            self.err(path, f"expected {count} numbers {shape}, got {_show(value)}")
            return None
        return tuple(float(v) for v in value)

    def number(self, path: str, value: Any, what: str = "a number") -> float | None:
        if not _is_number(value):
            self.err(path, f"expected {what}, got {_show(value)}")
            return None
        return float(value)

    def text(self, path: str, value: Any, what: str) -> str | None:
        if not isinstance(value, str) or not value.strip():
            self.err(path, f"expected {what}, got {_show(value)}")
            return None
        return value.strip()

    def new_id(self, path: str, value: Any, implicit: bool = False) -> str | None:
        if not isinstance(value, str) or not ID_PATTERN.match(value):
            self.err(path, f"{_show(value)} is not a valid id (use lower-case letters, "
                           "digits and _, starting with a letter)")
            return None
        if value in RESERVED_IDS:
            self.err(path, f"'{value}' is reserved; choose another id")
            return None
        if value in self.ids:
            hint = "; give this doorway an 'id' of its own" if implicit else ""
            self.err(path, f"duplicate id '{value}' (already used by {self.ids[value]}){hint}")
            return None
        self.ids[value] = path.rsplit(".", 1)[0]
        return value

    def classes(self, path: str, value: Any) -> tuple[str, ...] | None:
        names = value if isinstance(value, list) else [value]
        if not names or not all(isinstance(n, str) and n.strip() for n in names):
            self.err(path, f"expected a class name or a list of class names, got {_show(value)}")
            return None
        out: list[str] = []
        unknown = False
        for i, name in enumerate(names):
            sub = f"{path}[{i}]" if isinstance(value, list) else path
            iri = self.resolve_class(name.strip())
            if iri is None:
                suggestions = getattr(self.resolve_class, "names", None)
                hint = difflib.get_close_matches(name, suggestions(), n=1) if callable(suggestions) else []
                suffix = f" (did you mean '{hint[0]}'?)" if hint else ""
                self.err(sub, f"unknown class '{name}'{suffix}")
                unknown = True
                continue
            if iri not in out:
                out.append(iri)
        return tuple(out) if out and not unknown else None

    def labels(self, path: str, value: Any, entity_id: str | None) -> tuple[str, ...]:
        default = (entity_id.replace("_", " "),) if entity_id else ("",)
        if value is None:
            return default
        items = [value] if isinstance(value, str) else value
        if (not isinstance(items, list) or not items
                or not all(isinstance(v, str) and v.strip() for v in items)):
            self.err(path, f"expected a label or a list of labels, got {_show(value)}")
            return default
        seen: list[str] = []
        for item in items:
            label = " ".join(item.split())
            if label not in seen:
                seen.append(label)
        return tuple(seen)

    def ref(self, path: str, value: Any, table: Mapping[str, Any], what: str) -> str | None:
        if not isinstance(value, str):
            self.err(path, f"expected the id of a {what}, got {_show(value)}")
            return None
        if value not in table:
            hint = difflib.get_close_matches(value, list(table), n=1)
            suffix = f" (did you mean '{hint[0]}'?)" if hint else ""
            self.err(path, f"no {what} '{value}'{suffix}")
            return None
        return value

    # -- the world ----------------------------------------------------------------------

    def world(self, data: Any) -> World | None:
        if data is None:
            self.err("file", "the file is empty; a world needs at least 'world' and 'rooms'")
            return None
        top = self.mapping("file", data, "a mapping with keys world, rooms, doorways, furniture, objects")
        if top is None:
            return None
        self.keys("", top, _TOP_KEYS, ("world", "rooms"))
        name = None
        if "world" in top:
            name = top["world"]
            if not isinstance(name, str) or not ID_PATTERN.match(name):
                self.err("world", f"{_show(name)} is not a valid world name (use lower-case "
                                  "letters, digits and _, starting with a letter)")
                name = None
        label = name.replace("_", " ") if name else ""
        if "label" in top:
            label = self.text("label", top["label"], "a text") or label

        rooms = self.rooms(top.get("rooms"), "rooms" in top)
        room_table = {r.id: r for r in rooms}
        furniture = self.furniture_list(top.get("furniture"), room_table)
        doorways = self.doorways(top.get("doorways"), room_table)
        self.check_furniture_vs_doorways(furniture, doorways)
        furniture_table = {f.id: f for f in furniture}
        objects = self.objects(top.get("objects"), room_table, furniture_table)
        person = self.person(top.get("person"), room_table, furniture) if "person" in top else None
        robot = self.robot(top.get("robot"), room_table, furniture) if "robot" in top else None
        if self.errors or name is None:
            return None
        return World(name=name, label=label, file=self.file, rooms=tuple(rooms),
                     doorways=tuple(doorways), furniture=tuple(furniture),
                     objects=tuple(objects), person=person, robot=robot)

    def section(self, key: str, value: Any, required: bool) -> list[Any]:
        if value is None:
            if required:
                self.err(key, "expected a non-empty list")
            return []
        if not isinstance(value, list):
            self.err(key, f"expected a list, got {_show(value)}")
            return []
        if required and not value:
            self.err(key, "expected a non-empty list")
        return value

    # -- rooms --------------------------------------------------------------------------

    def rooms(self, value: Any, present: bool) -> list[Room]:
        out: list[Room] = []
        if not present:
            return out
        for i, raw in enumerate(self.section("rooms", value, True)):
            path = f"rooms[{i}]"
            item = self.mapping(path, raw, "a room (a mapping with id, class, extent)")
            if item is None:
                continue
            self.keys(path, item, _ROOM_KEYS, ("id", "class", "extent"))
            rid = self.new_id(f"{path}.id", item["id"]) if "id" in item else None
            classes = self.classes(f"{path}.class", item["class"]) if "class" in item else None
            labels = self.labels(f"{path}.labels", item.get("labels"), rid)
            extent = None
            if "extent" in item:
                extent = self.numbers(f"{path}.extent", item["extent"], 4, "[xmin, ymin, xmax, ymax]")
                if extent and (extent[0] >= extent[2] or extent[1] >= extent[3]):
                    self.err(f"{path}.extent", "xmin must be less than xmax and ymin less than "
                                               f"ymax, got {_show(item['extent'])}")
                    extent = None
            if extent:
                for other in out:
                    if _interval_overlap(extent[0], extent[2], other.extent[0], other.extent[2]) > 1e-9 \
                            and _interval_overlap(extent[1], extent[3], other.extent[1], other.extent[3]) > 1e-9:
                        self.err(f"{path}.extent", f"overlaps room '{other.id}'")
                        extent = None
                        break
            if rid and classes and extent:
                out.append(Room(rid, classes, labels, extent))  # type: ignore[arg-type]
        return out

    # -- doorways -----------------------------------------------------------------------

    def doorways(self, value: Any, rooms: dict[str, Room]) -> list[Doorway]:
        out: list[Doorway] = []
        ok = True
        for i, raw in enumerate(self.section("doorways", value, False)):
            path = f"doorways[{i}]"
            item = self.mapping(path, raw, "a doorway (a mapping with between, at, width)")
            if item is None:
                ok = False
                continue
            ok &= self.keys(path, item, _DOOR_KEYS, ("between", "at"))
            between = self.between(f"{path}.between", item.get("between"), rooms) if "between" in item else None
            at = self.numbers(f"{path}.at", item["at"], 2, "[x, y]") if "at" in item else None
            width = DEFAULT_DOOR_WIDTH
            if "width" in item:
                w = self.number(f"{path}.width", item["width"], "a width in metres")
                if w is not None and w <= 0:
                    self.err(f"{path}.width", f"must be positive, got {_show(item['width'])}")
                    w = None
                width = w if w is not None else width
                ok &= w is not None
            did = None
            if "id" in item:
                did = self.new_id(f"{path}.id", item["id"])
            elif between:
                did = self.new_id(f"{path}.id", f"doorway_{between[0]}_{between[1]}", implicit=True)
            if not (between and at and did):
                ok = False
                continue
            normal = self.door_on_wall(path, between, at, width, rooms)  # type: ignore[arg-type]
            if normal is None:
                ok = False
                continue
            out.append(Doorway(did, between, (at[0], at[1]), width, normal))
        if ok and len(rooms) > 1 and not self.errors:
            self.connected(rooms, out)
        return out

    def between(self, path: str, value: Any, rooms: dict[str, Room]) -> tuple[str, str] | None:
        if (not isinstance(value, list) or len(value) != 2
                or not all(isinstance(v, str) for v in value)):
            self.err(path, f"expected two room ids [room, room] (or [room, outside]), got {_show(value)}")
            return None
        a, b = value
        if a == b:
            self.err(path, "a doorway must connect two different rooms")
            return None
        if a == OUTSIDE:
            a, b = b, a
        table = dict(rooms)
        if self.ref(path, a, table, "room") is None:
            return None
        if b != OUTSIDE and self.ref(path, b, table, "room") is None:
            return None
        return (a, b)

    def door_on_wall(self, path: str, between: tuple[str, str], at: tuple[float, ...],
                     width: float, rooms: dict[str, Room]) -> tuple[float, float] | None:
        a = rooms[between[0]]
        if between[1] == OUTSIDE:
            walls = [w for w in _walls(a) if not any(
                _wall_shared(w, other) for other in rooms.values() if other.id != a.id)]
            others = "the outside"
        else:
            walls = _shared_walls(a, rooms[between[1]])
            if not walls:
                self.err(f"{path}.between", f"rooms '{a.id}' and '{between[1]}' share no wall")
                return None
            others = f"'{between[1]}'"
        for axis, fixed, lo, hi, normal in walls:
            along, across = (at[0], at[1]) if axis == "x" else (at[1], at[0])
            if abs(across - fixed) <= WALL_TOLERANCE and lo - WALL_TOLERANCE <= along <= hi + WALL_TOLERANCE:
                if along - width / 2 < lo - WALL_TOLERANCE or along + width / 2 > hi + WALL_TOLERANCE:
                    coord = "x" if axis == "x" else "y"
                    self.err(f"{path}.width", f"a {_fmt(width)} m opening at {_pt(at)} does not fit "
                                              f"in the wall between '{a.id}' and {others} "
                                              f"({coord} from {_fmt(lo)} to {_fmt(hi)})")
                    return None
                return normal
        self.err(f"{path}.at", f"{_pt(at)} is not on a wall between '{a.id}' and {others}")
        return None

    def connected(self, rooms: dict[str, Room], doorways: list[Doorway]) -> None:
        links: dict[str, set[str]] = {rid: set() for rid in rooms}
        for door in doorways:
            a, b = door.rooms
            if b != OUTSIDE:
                links[a].add(b)
                links[b].add(a)
        start = next(iter(rooms))
        seen = {start}
        todo = [start]
        while todo:
            for nxt in links[todo.pop()]:
                if nxt not in seen:
                    seen.add(nxt)
                    todo.append(nxt)
        for rid in rooms:
            if rid not in seen:
                self.err("doorways", f"room '{rid}' cannot be reached from room '{start}' "
                                     "through any doorway")

    # -- furniture ----------------------------------------------------------------------

    def furniture_list(self, value: Any, rooms: dict[str, Room]) -> list[Furniture]:
        out: list[Furniture] = []
        for i, raw in enumerate(self.section("furniture", value, False)):
            path = f"furniture[{i}]"
            item = self.mapping(path, raw, "a piece of furniture (a mapping with id, class, room, pose, size)")
            if item is None:
                continue
            self.keys(path, item, _FURNITURE_KEYS, ("id", "class", "room", "pose", "size"))
            fid = self.new_id(f"{path}.id", item["id"]) if "id" in item else None
            classes = self.classes(f"{path}.class", item["class"]) if "class" in item else None
            labels = self.labels(f"{path}.labels", item.get("labels"), fid)
            room = self.ref(f"{path}.room", item["room"], rooms, "room") if "room" in item else None
            pose = self.numbers(f"{path}.pose", item["pose"], 3, "[x, y, yaw]") if "pose" in item else None
            size = self.size(f"{path}.size", item["size"]) if "size" in item else None
            colour = self.text(f"{path}.colour", item["colour"], "a colour name") if "colour" in item else None
            if not (fid and classes and room and pose and size):
                continue
            piece = Furniture(fid, classes, labels, room, (pose[0], pose[1], math.radians(pose[2])),
                              size, colour)  # type: ignore[arg-type]
            if self.furniture_fits(f"{path}.pose", piece, rooms[room], out):
                out.append(piece)
        return out

    def size(self, path: str, value: Any) -> tuple[float, float, float] | None:
        size = self.numbers(path, value, 3, "[width, depth, height]")
        if size and min(size) <= 0:
            self.err(path, f"sizes must be positive, got {_show(value)}")
            return None
        return size  # type: ignore[return-value]

    def furniture_fits(self, path: str, piece: Furniture, room: Room, placed: list[Furniture]) -> bool:
        corners = piece.footprint()
        if not all(room.contains(x, y, EXTENT_TOLERANCE) for x, y in corners):
            xs = [c[0] for c in corners]
            ys = [c[1] for c in corners]
            xmin, ymin, xmax, ymax = room.extent
            self.err(path, f"the footprint of '{piece.id}' (x {_fmt(min(xs))}..{_fmt(max(xs))}, "
                           f"y {_fmt(min(ys))}..{_fmt(max(ys))}) is not inside room '{room.id}' "
                           f"(x {_fmt(xmin)}..{_fmt(xmax)}, y {_fmt(ymin)}..{_fmt(ymax)})")
            return False
        for other in placed:
            if other.room != piece.room:
                continue
            area = _polygon_area(_clip(corners, other.footprint()))
            if area > MAX_FURNITURE_OVERLAP:
                self.err(path, f"'{piece.id}' overlaps furniture '{other.id}' by {area:.2f} m²")
                return False
        return True

    def check_furniture_vs_doorways(self, furniture: list[Furniture], doorways: list[Doorway]) -> None:
        index = {}
        for i, entry in enumerate(furniture):
            index[entry.id] = i
        for door in doorways:
            zone = _door_zone(door)
            for piece in furniture:
                if piece.room not in door.rooms:
                    continue
                if _polygon_area(_clip(piece.footprint(), zone)) > 1e-4:
                    path = self.ids.get(piece.id, f"furniture[{index[piece.id]}]")
                    self.err(f"{path}.pose", f"'{piece.id}' blocks doorway '{door.id}' (keep "
                                             f"{_fmt(DOOR_CLEARANCE)} m clear on each side)")

    # -- objects --------------------------------------------------------------------------

    def objects(self, value: Any, rooms: dict[str, Room],
                furniture: dict[str, Furniture]) -> list[WorldObject]:
        out: list[WorldObject] = []
        for i, raw in enumerate(self.section("objects", value, False)):
            path = f"objects[{i}]"
            item = self.mapping(path, raw, "an object (a mapping with id, class and on or in)")
            if item is None:
                continue
            self.keys(path, item, _OBJECT_KEYS, ("id", "class"))
            oid = self.new_id(f"{path}.id", item["id"]) if "id" in item else None
            classes = self.classes(f"{path}.class", item["class"]) if "class" in item else None
            labels = self.labels(f"{path}.labels", item.get("labels"), oid)
            colour = self.text(f"{path}.colour", item["colour"], "a colour name") if "colour" in item else None
            size: tuple[float, float, float] | None = DEFAULT_OBJECT_SIZE
            if "size" in item:
                size = self.size(f"{path}.size", item["size"])
            known = True
            if "location_known" in item:
                if not isinstance(item["location_known"], bool):
                    self.err(f"{path}.location_known", f"expected true or false, got {_show(item['location_known'])}")
                else:
                    known = item["location_known"]
            placement, placement_ok = self.placement(path, item, rooms, furniture)
            if oid and classes and size and placement_ok:
                out.append(WorldObject(oid, classes, labels, size, placement, known, colour))
        return out

    def placement(self, path: str, item: dict[str, Any], rooms: dict[str, Room],
                  furniture: dict[str, Furniture]) -> tuple[Placement | None, bool]:
        if "on" in item and "in" in item:
            self.err(path, "has both 'on' and 'in'; give one of them")
            return None, False
        at = None
        if "at" in item:
            at = self.numbers(f"{path}.at", item["at"], 2, "[x, y]")
            if at is None:
                return None, False
        if "on" in item:
            target = item["on"]
            if isinstance(target, str) and target in rooms:
                self.err(f"{path}.on", f"'{target}' is a room, not furniture; write 'in: {target}' "
                                       "for an object on the floor of a room")
                return None, False
            if self.is_object_id(f"{path}.on", target, furniture):
                return None, False
            fid = self.ref(f"{path}.on", target, furniture, "furniture")
            if fid is None:
                return None, False
            return self.at_on_furniture(path, "on", furniture[fid], at)
        if "in" in item:
            target = item["in"]
            if isinstance(target, str) and target in rooms:
                room = rooms[target]
                if at is not None and not room.contains(at[0], at[1]):
                    self.err(f"{path}.at", f"{_pt(at)} is not inside room '{room.id}'")
                    return None, False
                if at is not None:
                    for piece in furniture.values():
                        if piece.room == room.id and _inside(at, piece.footprint(), 0.0):
                            self.err(f"{path}.at", f"{_pt(at)} is under furniture '{piece.id}'; "
                                                   f"write 'on: {piece.id}' or 'in: {piece.id}'")
                            return None, False
                return Placement("in", room.id, True, room.id, _pair(at)), True
            if self.is_object_id(f"{path}.in", target, furniture):
                return None, False
            fid = self.ref(f"{path}.in", target, {**furniture, **rooms}, "furniture or room")
            if fid is None:
                return None, False
            return self.at_on_furniture(path, "in", furniture[fid], at)
        if at is not None:
            self.err(f"{path}.at", "'at' needs 'on' or 'in' to say what the object is on or in")
            return None, False
        return None, True

    def is_object_id(self, path: str, target: Any, furniture: dict[str, Furniture]) -> bool:
        owner = self.ids.get(target) if isinstance(target, str) else None
        if owner and owner.startswith("objects[") and target not in furniture:
            self.err(path, f"'{target}' is an object, not furniture")
            return True
        return False

    def at_on_furniture(self, path: str, relation: str, piece: Furniture,
                        at: tuple[float, ...] | None) -> tuple[Placement | None, bool]:
        if at is not None and not _inside(at, piece.footprint(), EXTENT_TOLERANCE):
            self.err(f"{path}.at", f"{_pt(at)} is not within the footprint of '{piece.id}'")
            return None, False
        return Placement(relation, piece.id, False, piece.room, _pair(at)), True

    # -- person and robot -------------------------------------------------------------------

    def agent_position(self, path: str, item: dict[str, Any], rooms: dict[str, Room],
                       furniture: list[Furniture]) -> tuple[str, tuple[float, float]] | None:
        room = self.ref(f"{path}.room", item["room"], rooms, "room") if "room" in item else None
        at = self.numbers(f"{path}.at", item["at"], 2, "[x, y]") if "at" in item else None
        if not (room and at):
            return None
        if not rooms[room].contains(at[0], at[1]):
            self.err(f"{path}.at", f"{_pt(at)} is not inside room '{room}'")
            return None
        for piece in furniture:
            if _inside(at, piece.footprint(), 0.0):
                self.err(f"{path}.at", f"{_pt(at)} is inside furniture '{piece.id}'")
                return None
        return room, (at[0], at[1])

    def person(self, value: Any, rooms: dict[str, Room], furniture: list[Furniture]) -> Person | None:
        item = self.mapping("person", value, "a mapping with room and at")
        if item is None:
            return None
        self.keys("person", item, _PERSON_KEYS, ("room", "at"))
        found = self.agent_position("person", item, rooms, furniture)
        return Person(*found) if found else None

    def robot(self, value: Any, rooms: dict[str, Room], furniture: list[Furniture]) -> Robot | None:
        item = self.mapping("robot", value, "a mapping with room, at and yaw")
        if item is None:
            return None
        self.keys("robot", item, _ROBOT_KEYS, ("room", "at"))
        yaw = 0.0
        if "yaw" in item:
            y = self.number("robot.yaw", item["yaw"], "a yaw in degrees")
            yaw = math.radians(y) if y is not None else 0.0
        found = self.agent_position("robot", item, rooms, furniture)
        return Robot(found[0], found[1], yaw) if found else None


# --------------------------------------------------------------------------- helpers


def _is_number(value: Any) -> bool:
    return (isinstance(value, (int, float)) and not isinstance(value, bool)
            and math.isfinite(value))


def _show(value: Any) -> str:
    if isinstance(value, str):
        text = f"'{value}'"
    elif value is None:
        text = "nothing"
    elif isinstance(value, bool):
        text = "true" if value else "false"
    else:
        text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _fmt(value: float) -> str:
    return f"{value:g}" if abs(value - round(value, 2)) < 1e-9 else f"{value:.2f}"


def _pt(at: Sequence[float]) -> str:
    return f"({_fmt(at[0])}, {_fmt(at[1])})"


def _pair(at: tuple[float, ...] | None) -> tuple[float, float] | None:
    return (at[0], at[1]) if at is not None else None


def _interval_overlap(a0: float, a1: float, b0: float, b1: float) -> float:
    return min(a1, b1) - max(a0, b0)


Wall = tuple[str, float, float, float, tuple[float, float]]  # axis, fixed, lo, hi, normal


def _walls(room: Room) -> list[Wall]:
    """The room's four walls: (axis the wall runs along, fixed coordinate, lo, hi,
    outward normal)."""
    xmin, ymin, xmax, ymax = room.extent
    return [("x", ymin, xmin, xmax, (0.0, -1.0)), ("x", ymax, xmin, xmax, (0.0, 1.0)),
            ("y", xmin, ymin, ymax, (-1.0, 0.0)), ("y", xmax, ymin, ymax, (1.0, 0.0))]


def _shared_walls(a: Room, b: Room) -> list[Wall]:
    """The stretches of wall that ``a`` and ``b`` share, normals pointing from a to b."""
    out: list[Wall] = []
    for axis, fixed, lo, hi, normal in _walls(a):
        for axis_b, fixed_b, lo_b, hi_b, normal_b in _walls(b):
            if (axis == axis_b and abs(fixed - fixed_b) <= WALL_TOLERANCE
                    and normal == (-normal_b[0], -normal_b[1])):
                s_lo, s_hi = max(lo, lo_b), min(hi, hi_b)
                if s_hi - s_lo > 1e-9:
                    out.append((axis, (fixed + fixed_b) / 2, s_lo, s_hi, normal))
    return out


def _wall_shared(wall: Wall, other: Room) -> bool:
    axis, fixed, lo, hi, normal = wall
    for axis_b, fixed_b, lo_b, hi_b, normal_b in _walls(other):
        if (axis == axis_b and abs(fixed - fixed_b) <= WALL_TOLERANCE
                and normal == (-normal_b[0], -normal_b[1]) and min(hi, hi_b) - max(lo, lo_b) > 1e-9):
            return True
    return False


def _rectangle(x: float, y: float, yaw: float, width: float, depth: float) -> list[tuple[float, float]]:
    c, s = math.cos(yaw), math.sin(yaw)
    hw, hd = width / 2, depth / 2
    return [(x + c * dx - s * dy, y + s * dx + c * dy)
            for dx, dy in ((-hw, -hd), (hw, -hd), (hw, hd), (-hw, hd))]


def _door_zone(door: Doorway) -> list[tuple[float, float]]:
    """The floor area that must stay free around a doorway."""
    nx, ny = door.normal
    yaw = math.atan2(ny, nx)  # local x across the wall, local y along it
    return _rectangle(door.at[0], door.at[1], yaw, 2 * DOOR_CLEARANCE, door.width)


def _polygon_area(points: list[tuple[float, float]]) -> float:
    if len(points) < 3:
        return 0.0
    area = 0.0
    for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1]):
        area += x0 * y1 - x1 * y0
    return abs(area) / 2


def _clip(subject: list[tuple[float, float]], clipper: list[tuple[float, float]]) -> list[tuple[float, float]]:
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


def _inside(point: Sequence[float], polygon: list[tuple[float, float]], tolerance: float) -> bool:
    """Whether a point lies in a convex counter-clockwise polygon (grown by ``tolerance``)."""
    px, py = point[0], point[1]
    for (x0, y0), (x1, y1) in zip(polygon, polygon[1:] + polygon[:1]):
        length = math.hypot(x1 - x0, y1 - y0)
        if length == 0:
            continue
        if ((x1 - x0) * (py - y0) - (y1 - y0) * (px - x0)) / length < -tolerance:
            return False
    return True
