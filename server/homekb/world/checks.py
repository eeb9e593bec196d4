"""The world-file checker: every rule a hand-written world file must keep.

A user writes the file by hand, so everything is checked before a :class:`World`
exists: keys, ids, class names, numbers, that rooms do not overlap and are all
reachable through doorways on shared walls, that furniture stands inside its room,
overlaps no other furniture and keeps doorways clear, that objects are on or in
something that exists. Every problem is collected with the path of its entry and
its line, so one run names all of them (``WorldError.errors``); nothing half-checked
leaks out. ``loader`` reads the YAML and hands the data to :class:`Checker`.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Mapping, Sequence
from typing import Any

from homekb.world import geometry, layout
from homekb.world.geometry import DOOR_CLEARANCE, WALL_TOLERANCE
from homekb.world.model import (HOME, ID_PATTERN, OUTSIDE, RESERVED_IDS, Doorway, Furniture, Person, Placement, Robot,
                                Room, Waypoint, World, WorldError, WorldObject)
from homekb.world.rdf import ClassResolverFn
from homekb.world.vocabulary import Vocabulary

HOME_WAYPOINT = HOME.Waypoint

DEFAULT_DOOR_WIDTH = 0.9
DEFAULT_OBJECT_SIZE = (0.1, 0.1, 0.1)
#: Footprints may stick out of their room by this much (m).
EXTENT_TOLERANCE = 0.01
#: Furniture footprints may overlap by at most this area (m^2).
MAX_FURNITURE_OVERLAP = 0.01

_TOP_KEYS = ("version", "world", "label", "classes", "categories", "defaults", "rooms", "doorways", "furniture",
             "objects", "waypoints", "person", "robot")
#: The sections only format version 2 has.
_V2_KEYS = ("classes", "categories", "defaults", "waypoints")
VERSIONS = (1, 2)
_WAYPOINT_KEYS = ("id", "class", "labels", "room", "at")
_ROOM_KEYS = ("id", "class", "labels", "extent")
_DOOR_KEYS = ("id", "between", "at", "width")
_FURNITURE_KEYS = ("id", "class", "labels", "room", "pose", "size", "colour")
_OBJECT_KEYS = ("id", "class", "labels", "colour", "on", "in", "at", "size", "location_known")
_PERSON_KEYS = ("room", "at")
_ROBOT_KEYS = ("room", "at", "yaw")


class Checker:
    """Validates the parsed YAML, collecting every error with its path."""

    def __init__(self, file: str, lines: dict[str, tuple[int, int]], resolve_class: ClassResolverFn) -> None:
        self.file = file
        self.lines = lines
        self.resolve_class = resolve_class
        self.errors: list[WorldError] = []
        self.ids: dict[str, str] = {}  # id -> path of the entry that defines it

    # -- reporting -------------------------------------------------------------------

    def err(self, path: str, message: str) -> None:
        line, column = self._line(path)
        self.errors.append(WorldError(self.file, path, message, line, column))

    def _line(self, path: str) -> tuple[int | None, int | None]:
        """The line and column of the entry (of the nearest enclosing one written)."""
        probe = path
        while probe:
            if probe in self.lines:
                return self.lines[probe]
            cut = max(probe.rfind("."), probe.rfind("["))
            probe = probe[:cut] if cut > 0 else ""
        return None, None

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
            owner = self.ids.get(value, "")
            if (owner.startswith("rooms[") and "room" in what) or \
                    (owner.startswith("furniture[") and "furniture" in what):
                return None  # declared, but broken: its own entry has the error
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
        version = self.version(top)
        generated = False
        if version == 2:
            with_extent = [isinstance(r, dict) and "extent" in r for r in top.get("rooms") or []
                           if isinstance(top.get("rooms"), list)]
            if layout.needs_layout(top):
                top = layout.generate(top)
                generated = True
            elif with_extent and not all(with_extent):
                missing = [f"rooms[{i}]" for i, has in enumerate(with_extent) if not has]
                self.err(f"{missing[0]}.extent", "give every room an extent, or none (the plan is then "
                                                 f"generated); missing in {', '.join(missing)}")
        vocab = Vocabulary(self)
        vocab.declare(top)
        self.resolve_class = vocab.resolver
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
        waypoints = self.waypoints(top.get("waypoints"), room_table, furniture)
        places = {**{r: "room" for r in room_table}, **{f: "furniture" for f in furniture_table}}
        others = {**{o.id: "an object" for o in objects}, **{w.id: "a waypoint" for w in waypoints}}
        for i, entry in enumerate(top.get("objects") or [] if isinstance(top.get("objects"), list) else []):
            if isinstance(entry, dict) and isinstance(entry.get("id"), str):
                others.setdefault(entry["id"], "an object")
        defaults = vocab.defaults(top.get("defaults"), places, others)
        if self.errors or name is None:
            return None
        return World(name=name, label=label, file=self.file, rooms=tuple(rooms),
                     doorways=tuple(doorways), furniture=tuple(furniture),
                     objects=tuple(objects), person=person, robot=robot, version=version,
                     classes=tuple(vocab.classes), defaults=tuple(defaults),
                     waypoints=tuple(waypoints), generated=generated)

    def version(self, top: dict[str, Any]) -> int:
        """The format version (1 when not given); v2 sections in a v1 file are errors."""
        version = top.get("version", 1)
        if version not in VERSIONS or isinstance(version, bool):
            self.err("version", f"expected one of: {', '.join(map(str, VERSIONS))}, got {_show(version)}")
            return 2
        if version == 1:
            for key in _V2_KEYS:
                if key in top:
                    self.err(key, "needs 'version: 2' at the top of the file (format version 2)")
        return int(version)

    def waypoints(self, value: Any, rooms: dict[str, Room], furniture: list[Furniture]) -> list[Waypoint]:
        """Spots ``go`` reaches that are no room or furniture (the entrance, the dock)."""
        out: list[Waypoint] = []
        for i, raw in enumerate(self.section("waypoints", value, False)):
            path = f"waypoints[{i}]"
            item = self.mapping(path, raw, "a waypoint (a mapping with id, room and at)")
            if item is None:
                continue
            self.keys(path, item, _WAYPOINT_KEYS, ("id", "room", "at"))
            wid = self.new_id(f"{path}.id", item["id"]) if "id" in item else None
            classes = self.classes(f"{path}.class", item["class"]) if "class" in item else (str(HOME_WAYPOINT),)
            labels = self.labels(f"{path}.labels", item.get("labels"), wid)
            found = self.agent_position(path, item, rooms, furniture)
            if wid and classes and found:
                out.append(Waypoint(wid, classes, labels, found[0], found[1]))
        return out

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
                    x_overlap = geometry.interval_overlap(extent[0], extent[2], other.extent[0], other.extent[2])
                    y_overlap = geometry.interval_overlap(extent[1], extent[3], other.extent[1], other.extent[3])
                    if x_overlap > 1e-9 and y_overlap > 1e-9:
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
            walls = [w for w in geometry.walls(a) if not any(
                geometry.wall_shared(w, other) for other in rooms.values() if other.id != a.id)]
            others = "the outside"
        else:
            walls = geometry.shared_walls(a, rooms[between[1]])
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
            area = geometry.polygon_area(geometry.clip(corners, other.footprint()))
            if area > MAX_FURNITURE_OVERLAP:
                self.err(path, f"'{piece.id}' overlaps furniture '{other.id}' by {area:.2f} m²")
                return False
        return True

    def check_furniture_vs_doorways(self, furniture: list[Furniture], doorways: list[Doorway]) -> None:
        index = {}
        for i, entry in enumerate(furniture):
            index[entry.id] = i
        for door in doorways:
            zone = geometry.door_zone(door)
            for piece in furniture:
                if piece.room not in door.rooms:
                    continue
                if geometry.polygon_area(geometry.clip(piece.footprint(), zone)) > 1e-4:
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
                        if piece.room == room.id and geometry.inside(at, piece.footprint(), 0.0):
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
        if at is not None and not geometry.inside(at, piece.footprint(), EXTENT_TOLERANCE):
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
            if geometry.inside(at, piece.footprint(), 0.0):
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
