"""A generated floor plan for a world file that gives no geometry (format v2).

A user who only wants the robot to *know* the home writes rooms, furniture and objects
and no coordinates. The simulator still needs walls, doorways and poses, so this module
lays the rooms out in a row (in file order, each joined to the next by a doorway in the
middle of their shared wall, a front door on the first room's west wall), stands the
furniture along the north and south walls of its room, and puts the person, the robot
and the waypoints in the free middle of their rooms (off its very centre, where a robot sent to the room stops). It works on the parsed YAML
(plain dicts) before the checker sees it, so the generated plan is checked by the same
rules as a hand-written one.
"""

from __future__ import annotations

import copy
from typing import Any

#: The size of a piece of furniture the file gives none for: [width, depth, height] (m).
DEFAULT_FURNITURE_SIZE = (1.0, 0.6, 0.8)
#: Free wall at each end of a wall row, so that doorways stay clear (m).
END_MARGIN = 0.7
#: Space between two pieces of furniture along a wall, room for the robot's hand (m).
GAP = 0.4
#: The smallest generated room (m) and the free corridor kept between the wall rows.
MIN_WIDTH, MIN_DEPTH, CORRIDOR = 3.5, 4.5, 2.8
#: Distance of a piece of furniture from its wall (m), inside the wall's thickness.
WALL_OFFSET = 0.08


def needs_layout(data: Any) -> bool:
    """True when a v2 file's rooms give no ``extent`` at all (the plan is generated)."""
    if not isinstance(data, dict) or data.get("version") != 2:
        return False
    rooms = data.get("rooms")
    if not isinstance(rooms, list) or not rooms:
        return False
    return all(isinstance(r, dict) and "extent" not in r for r in rooms)


def generate(data: dict[str, Any]) -> dict[str, Any]:
    """A copy of ``data`` with extents, doorways, furniture poses and sizes, and the
    positions of the person, the robot and the waypoints filled in. Entries it cannot
    read are left as they are, for the checker to report."""
    out = copy.deepcopy(data)
    rooms = [r for r in out["rooms"] if isinstance(r, dict) and isinstance(r.get("id"), str)]
    furniture = out.get("furniture") if isinstance(out.get("furniture"), list) else []
    by_room: dict[str, list[dict[str, Any]]] = {r["id"]: [] for r in rooms}
    for piece in furniture:
        if isinstance(piece, dict) and piece.get("room") in by_room:
            if "size" not in piece:
                piece["size"] = list(DEFAULT_FURNITURE_SIZE)
            by_room[piece["room"]].append(piece)

    rows = {rid: _split_rows(pieces) for rid, pieces in by_room.items()}
    depth = MIN_DEPTH
    for north, south in rows.values():
        depth = max(depth, _row_depth(north) + _row_depth(south) + CORRIDOR)
    x = 0.0
    for room in rooms:
        north, south = rows[room["id"]]
        width = max(MIN_WIDTH, _row_length(north), _row_length(south))
        room["extent"] = [round(x, 3), 0.0, round(x + width, 3), round(depth, 3)]
        _place_row(north, x, depth, north_wall=True)
        _place_row(south, x, depth, north_wall=False)
        x += width

    if "doorways" not in out:
        doors: list[dict[str, Any]] = [{"between": [rooms[0]["id"], "outside"], "at": [0.0, depth / 2]}] \
            if rooms else []
        for a, b in zip(rooms, rooms[1:]):
            doors.append({"between": [a["id"], b["id"]], "at": [b["extent"][0], depth / 2]})
        out["doorways"] = doors

    centres = {}  # the middle of each room's free corridor, between its two rows of furniture
    for r in rooms:
        north, south = rows[r["id"]]
        low, high = _row_depth(south), depth - _row_depth(north)
        centres[r["id"]] = ((r["extent"][0] + r["extent"][2]) / 2, (low + high) / 2)
    used: dict[str, int] = {}
    for key in ("person", "robot"):
        agent = out.get(key)
        if isinstance(agent, dict) and "at" not in agent and agent.get("room") in centres:
            agent["at"] = _free_spot(centres[agent["room"]], used, agent["room"])
    waypoints = out.get("waypoints") if isinstance(out.get("waypoints"), list) else []
    for point in waypoints:
        if isinstance(point, dict) and "at" not in point and point.get("room") in centres:
            point["at"] = _free_spot(centres[point["room"]], used, point["room"])
    return out


def _size(piece: dict[str, Any]) -> tuple[float, float]:
    size = piece.get("size")
    if (isinstance(size, list) and len(size) == 3
            and all(isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0 for v in size)):
        return float(size[0]), float(size[1])
    return DEFAULT_FURNITURE_SIZE[0], DEFAULT_FURNITURE_SIZE[1]


def _split_rows(pieces: list[dict[str, Any]]) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """Pieces to the north and south walls, the longer row never more than one piece longer."""
    north: list[dict[str, Any]] = []
    south: list[dict[str, Any]] = []
    for piece in pieces:
        (north if _row_length(north) <= _row_length(south) else south).append(piece)
    return north, south


def _row_length(row: list[dict[str, Any]]) -> float:
    if not row:
        return 0.0
    return sum(_size(p)[0] for p in row) + GAP * (len(row) - 1) + 2 * END_MARGIN


def _row_depth(row: list[dict[str, Any]]) -> float:
    return max((_size(p)[1] for p in row), default=0.0) + WALL_OFFSET


def _place_row(row: list[dict[str, Any]], x0: float, depth: float, north_wall: bool) -> None:
    x = x0 + END_MARGIN
    for piece in row:
        width, d = _size(piece)
        if "pose" not in piece:
            y = depth - WALL_OFFSET - d / 2 if north_wall else WALL_OFFSET + d / 2
            piece["pose"] = [round(x + width / 2, 3), round(y, 3), 0 if north_wall else 180]
        x += width + GAP


def _free_spot(centre: tuple[float, float], used: dict[str, int], room: str) -> list[float]:
    """Spots off the room's middle (where a robot sent to the room drives) and off the axis
    of its doorways, one per agent or waypoint: 0.6 m north, then south, then 0.9 m aside."""
    n = used.get(room, 0)
    used[room] = n + 1
    dx = 0.9 * ((n // 2 + 1) // 2) * (1 if (n // 2) % 2 else -1)
    dy = 0.6 if n % 2 == 0 else -0.6
    return [round(centre[0] + dx, 3), round(centre[1] + dy, 3)]
