"""Path planning: an occupancy grid built from the layout, A* to a set of goal poses.

The grid marks walls, furniture footprints, the person and everything outside the
rooms, grown by the robot's clearance, so a path through free cells keeps the robot's
body off every obstacle. Goals are sets of poses (the stand points in front of a
piece of furniture, a spot inside a room, a ring around the person): A* runs to the
nearest reachable one. When none is reachable the target is reported unreachable,
never silently approximated.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from homekb_sim.errors import Unreachable
from homekb_sim.layout import CLEARANCE, WALL_THICKNESS, Layout

RESOLUTION = 0.05  # m per cell


@dataclass(frozen=True)
class Goal:
    """A pose to drive to; ``yaw`` None keeps the heading the robot arrives with."""

    x: float
    y: float
    yaw: float | None = None


@dataclass(frozen=True)
class Path:
    """A planned path: the goal reached, the waypoints (smoothed) and its length."""

    goal: Goal
    waypoints: tuple[tuple[float, float], ...]
    length: float


class Grid:
    """The occupancy grid of a layout (True = blocked for the robot's centre)."""

    def __init__(self, layout: Layout, person: tuple[float, float] | None = None,
                 person_radius: float = 0.22, clearance: float = CLEARANCE) -> None:
        xmin, ymin, xmax, ymax = layout.bounds
        self.origin = (xmin - 0.2, ymin - 0.2)
        self.shape = (int(math.ceil((ymax - ymin + 0.4) / RESOLUTION)),
                      int(math.ceil((xmax - xmin + 0.4) / RESOLUTION)))
        rows, cols = self.shape
        ys = self.origin[1] + (np.arange(rows) + 0.5) * RESOLUTION
        xs = self.origin[0] + (np.arange(cols) + 0.5) * RESOLUTION
        X, Y = np.meshgrid(xs, ys)
        inside = np.zeros(self.shape, bool)
        for room in layout.world.rooms:
            rx0, ry0, rx1, ry1 = room.extent
            inside |= (X >= rx0) & (X <= rx1) & (Y >= ry0) & (Y <= ry1)
        blocked = ~inside
        for wall in layout.walls:
            (cx, cy, _), (hx, hy, _) = wall.centre, wall.half
            blocked |= (np.abs(X - cx) <= hx) & (np.abs(Y - cy) <= hy)
        for piece in layout.pieces:
            fx, fy, yaw = piece.furniture.pose
            c, s = math.cos(yaw), math.sin(yaw)
            lx, ly = c * (X - fx) + s * (Y - fy), -s * (X - fx) + c * (Y - fy)
            blocked |= (np.abs(lx) <= piece.furniture.size[0] / 2) & (np.abs(ly) <= piece.furniture.size[1] / 2)
        if person is not None:
            blocked |= np.hypot(X - person[0], Y - person[1]) <= person_radius
        self.obstacles = blocked
        self.blocked = _grow(blocked, clearance)
        self._free = bytearray((~self.blocked).ravel().astype(np.uint8).tobytes())

    # ------------------------------------------------------------------ cells

    def cell(self, x: float, y: float) -> tuple[int, int]:
        return (int((y - self.origin[1]) / RESOLUTION), int((x - self.origin[0]) / RESOLUTION))

    def centre(self, r: int, c: int) -> tuple[float, float]:
        return (self.origin[0] + (c + 0.5) * RESOLUTION, self.origin[1] + (r + 0.5) * RESOLUTION)

    def free(self, x: float, y: float) -> bool:
        r, c = self.cell(x, y)
        rows, cols = self.shape
        return 0 <= r < rows and 0 <= c < cols and bool(self._free[r * cols + c])

    def nearest_free(self, x: float, y: float, within: float = 0.6) -> tuple[float, float] | None:
        """The free cell nearest to a point, within ``within`` metres."""
        r0, c0 = self.cell(x, y)
        n = int(within / RESOLUTION)
        best = None
        rows, cols = self.shape
        for r in range(max(0, r0 - n), min(rows, r0 + n + 1)):
            for c in range(max(0, c0 - n), min(cols, c0 + n + 1)):
                if self._free[r * cols + c]:
                    d = (r - r0) ** 2 + (c - c0) ** 2
                    if best is None or d < best[0]:
                        best = (d, r, c)
        if best is None or best[0] > n * n:
            return None
        return self.centre(best[1], best[2])

    def line_free(self, a: tuple[float, float], b: tuple[float, float]) -> bool:
        """Whether the straight segment a-b crosses only free cells."""
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        n = max(1, int(length / (RESOLUTION / 2)))
        return all(self.free(a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n)
                   for i in range(n + 1))

    # ------------------------------------------------------------------ A*

    def plan(self, start: tuple[float, float], goals: Iterable[Goal], target: str) -> Path:
        """The shortest path from ``start`` to the nearest reachable goal (A*, 8-connected,
        heuristic: distance to the nearest goal). Raises Unreachable."""
        goals = [g for g in goals if self.free(g.x, g.y)]
        if not goals:
            raise Unreachable(f"there is no free spot for me at {target}")
        if not self.free(*start):
            moved = self.nearest_free(*start)
            if moved is None:
                raise Unreachable(f"I am stuck at ({start[0]:.2f}, {start[1]:.2f})")
            start = moved
        rows, cols = self.shape
        goal_cells: dict[int, Goal] = {}
        for g in goals:
            r, c = self.cell(g.x, g.y)
            goal_cells.setdefault(r * cols + c, g)
        gxy = [(c, r) for r, c in (divmod(i, cols) for i in goal_cells)]
        sr, sc = self.cell(*start)
        s = sr * cols + sc

        def h(i: int) -> float:
            r, c = divmod(i, cols)
            return min(math.hypot(c - gc, r - gr) for gc, gr in gxy)

        free = self._free
        steps = ((-1, 0, 1.0), (1, 0, 1.0), (0, -1, 1.0), (0, 1, 1.0),
                 (-1, -1, math.sqrt(2)), (-1, 1, math.sqrt(2)), (1, -1, math.sqrt(2)), (1, 1, math.sqrt(2)))
        cost = {s: 0.0}
        parent = {s: -1}
        heap = [(h(s), 0.0, s)]
        reached = None
        while heap:
            _, g, i = heapq.heappop(heap)
            if g > cost[i]:
                continue
            if i in goal_cells:
                reached = i
                break
            r, c = divmod(i, cols)
            for dr, dc, w in steps:
                nr, nc = r + dr, c + dc
                if not (0 <= nr < rows and 0 <= nc < cols):
                    continue
                j = nr * cols + nc
                if not free[j]:
                    continue
                if dr and dc and not (free[r * cols + nc] and free[nr * cols + c]):
                    continue  # no squeezing between two blocked cells
                ng = g + w
                if ng < cost.get(j, math.inf):
                    cost[j] = ng
                    parent[j] = i
                    heapq.heappush(heap, (ng + h(j), ng, j))
        if reached is None:
            raise Unreachable(f"there is no path for me to {target}")
        cells = []
        i = reached
        while i != -1:
            cells.append(self.centre(*divmod(i, cols)))
            i = parent[i]
        cells.reverse()
        goal = goal_cells[reached]
        raw = [start] + cells[1:-1] + [(goal.x, goal.y)]
        points = self.smooth(raw)
        length = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(points, points[1:]))
        return Path(goal, tuple(points[1:]), length)

    def smooth(self, points: Sequence[tuple[float, float]]) -> list[tuple[float, float]]:
        """Drop the waypoints that a straight free line can skip."""
        out = [points[0]]
        i = 0
        while i < len(points) - 1:
            j = len(points) - 1
            while j > i + 1 and not self.line_free(points[i], points[j]):
                j -= 1
            out.append(points[j])
            i = j
        return out


def _grow(blocked: np.ndarray, radius: float) -> np.ndarray:
    """Dilate the blocked cells by a disc of ``radius`` metres."""
    n = int(math.ceil(radius / RESOLUTION))
    out = blocked.copy()
    rows, cols = blocked.shape
    for dr in range(-n, n + 1):
        for dc in range(-n, n + 1):
            if dr * dr + dc * dc > (radius / RESOLUTION) ** 2 or (dr == 0 and dc == 0):
                continue
            src = blocked[max(0, -dr):rows - max(0, dr), max(0, -dc):cols - max(0, dc)]
            out[max(0, dr):rows - max(0, -dr), max(0, dc):cols - max(0, -dc)] |= src
    return out


def room_goal(grid: Grid, layout: Layout, room_id: str) -> Goal:
    """A free spot inside a room, as near its middle as the furniture allows."""
    room = layout.world.room(room_id)
    cx, cy = room.centre
    xmin, ymin, xmax, ymax = room.extent
    margin = WALL_THICKNESS + CLEARANCE
    best = None
    step = RESOLUTION * 2
    y = ymin + margin
    while y <= ymax - margin:
        x = xmin + margin
        while x <= xmax - margin:
            if grid.free(x, y):
                d = math.hypot(x - cx, y - cy)
                if best is None or d < best[0]:
                    best = (d, x, y)
            x += step
        y += step
    if best is None:
        raise Unreachable(f"there is no free spot for me in the {room.label}")
    return Goal(best[1], best[2], None)


def ring(x: float, y: float, radius: float, n: int = 16) -> list[Goal]:
    """Poses on a circle around a point, facing it."""
    out = []
    for k in range(n):
        a = 2 * math.pi * k / n
        px, py = x + radius * math.cos(a), y + radius * math.sin(a)
        out.append(Goal(px, py, math.atan2(y - py, x - px)))
    return out
