"""One simulated episode's world: pybullet, the house, the robot, the planner and the clock.

The robot's physical skills live here, each a sequence of planned motions driven
through physics steps: go to a piece of furniture, a room, the person or a point;
look at a piece of furniture; grasp an object; place it on a furniture; hand it to
the person. Each returns what happened or raises ActionFailed with the reason. The
truth of the world (where each object is, who holds it) is read from the physics,
so it is what really happened, not what was planned.
"""

from __future__ import annotations

import math
import os
import random
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import pybullet as p

from homekb.world import Placement, World

from homekb_sim.errors import ActionFailed, OutOfTime, Unreachable
from homekb_sim.house import PERSON_RADIUS, House, build_house
from homekb_sim.layout import Layout, Piece, build_layout
from homekb_sim.navigation import Goal, Grid, Path, ring, room_goal
from homekb_sim.perception import View, look
from homekb_sim.placement import ARM_REACH, GAP, Spot, place_objects, reachable
from homekb_sim.robot import ARM_MAX, ARM_MIN, CARRY_HEIGHT, CARRY_REACH, LIFT_MAX, Pose, Robot

TIME_STEP = 1.0 / 240.0
PATH_EVERY = 0.25          # s between recorded path points
HANDOVER_DISTANCE = 0.62   # robot centre to the person's centre


@dataclass(frozen=True)
class Support:
    """What holds an object now: a furniture surface, the floor of a room, the robot or the person."""

    holder: str                  # furniture id, "floor", "robot", "person" or "none"
    room: str | None
    relation: str = "on"         # on | in
    surface: int = -1


@dataclass(frozen=True)
class Moved:
    """A finished drive: where to, how far and how long (simulated seconds)."""

    target: str
    goal: Goal
    distance: float
    seconds: float


@dataclass
class Simulation:
    """A simulated house with the robot in it. Use as a context manager."""

    world: World
    seed: int = 0
    randomize: bool = True
    pins: Mapping[str, Placement] = field(default_factory=dict)
    time_limit: float = 600.0
    gui: bool = False

    def __post_init__(self) -> None:
        self.layout: Layout = build_layout(self.world)
        self.spots: dict[str, Spot] = place_objects(self.layout, self.seed, self.randomize, self.pins)
        if self.gui and not os.environ.get("DISPLAY"):
            raise ValueError("--gui needs a display, and DISPLAY is not set (leave --gui out to run headless)")
        self.client = p.connect(p.GUI if self.gui else p.DIRECT)
        if self.client < 0:
            raise RuntimeError("pybullet could not start a physics server")
        p.setGravity(0, 0, -9.81, physicsClientId=self.client)
        p.setPhysicsEngineParameter(fixedTimeStep=TIME_STEP, physicsClientId=self.client)
        self.house: House = build_house(self.client, self.layout, self.spots)
        person = self.world.person.at if self.world.person else None
        self.grid = Grid(self.layout, person)
        start = self.world.robot
        if start is not None:
            pose = Pose(start.at[0], start.at[1], start.yaw)
        else:
            cx, cy = self.world.rooms[0].centre
            pose = Pose(cx, cy, 0.0)
        self.time = 0.0
        self.steps = 0
        self.path: list[tuple[float, float]] = [(pose.x, pose.y)]
        self._next_path = PATH_EVERY
        self.robot = Robot(self.client, pose, self._step)
        self.given: dict[str, int] = {}      # object id -> constraint: in the person's hand
        self.rng = random.Random(self.seed + 7919)
        self._settle(0.5)

    # ------------------------------------------------------------------ lifecycle

    def close(self) -> None:
        if self.client is not None and p.isConnected(self.client):
            p.disconnect(self.client)

    def __enter__(self) -> Simulation:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ------------------------------------------------------------------ the clock

    def _step(self) -> None:
        if self.time >= self.time_limit:
            raise OutOfTime(f"out of time: the episode's {self.time_limit:g} simulated seconds are used up")
        p.stepSimulation(physicsClientId=self.client)
        self.steps += 1
        self.time += TIME_STEP
        if self.time >= self._next_path:
            self._next_path += PATH_EVERY
            pose = self.robot.pose()
            self.path.append((pose.x, pose.y))

    def _settle(self, seconds: float) -> None:
        for _ in range(int(seconds / TIME_STEP)):
            self._step()

    # ------------------------------------------------------------------ the truth

    def support(self, object_id: str) -> Support:
        """What physically holds an object now (its AABB against the surfaces)."""
        body = self.house.objects[object_id]
        if self.robot.held and self.robot.held[0] == body:
            return Support("robot", self.robot_room())
        if object_id in self.given:
            return Support("person", self.world.person.room if self.world.person else None)
        (x0, y0, z0), (x1, y1, _) = p.getAABB(body, physicsClientId=self.client)
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        for piece in self.layout.pieces:
            for i, s in enumerate(piece.surfaces):
                if abs(z0 - s.z) > 0.03:
                    continue
                lx, ly = piece.to_local(cx, cy)
                if abs(lx) <= s.half[0] + 0.03 and abs(ly) <= s.half[1] + 0.03:
                    return Support(piece.id, piece.furniture.room, s.relation, i)
        room = self.room_at(cx, cy)
        if z0 < 0.03:
            return Support("floor", room, "in")
        return Support("none", room)

    def room_at(self, x: float, y: float) -> str | None:
        room = self.layout.room_at(x, y)
        return room.id if room else None

    def robot_room(self) -> str | None:
        pose = self.robot.pose()
        return self.room_at(pose.x, pose.y)

    def held(self) -> str | None:
        if self.robot.held is None:
            return None
        return self.house.object_of(self.robot.held[0])

    def truth_world(self) -> World:
        """The world file with each object's placement as the physics has it now (what a
        truthful user would tell)."""
        objects = []
        for obj in self.world.objects:
            s = self.support(obj.id)
            x, y, _ = self.house.position(obj.id)
            if s.holder in self.house.furniture:
                place = Placement(s.relation, s.holder, False, s.room or "", (x, y))
            elif s.room is not None:
                place = Placement("in", s.room, True, s.room, (x, y))
            else:
                place = obj.placement
            objects.append(replace(obj, placement=place))
        return replace(self.world, objects=tuple(objects))

    # ------------------------------------------------------------------ going places

    def _drive(self, target: str, goals: list[Goal]) -> Moved:
        pose = self.robot.pose()
        path: Path = self.grid.plan((pose.x, pose.y), goals, target)
        t0 = self.time
        distance = self.robot.drive(list(path.waypoints), path.goal.yaw)
        return Moved(target, path.goal, distance, self.time - t0)

    def go_to_furniture(self, furniture_id: str, near: tuple[float, float] | None = None) -> Moved:
        """Drive to stand in front of a piece of furniture (within reach of ``near``)."""
        piece = self.layout.piece(furniture_id)
        goals = [Goal(x, y, yaw) for x, y, yaw in piece.stands]
        if near is not None:
            goals = [g for g in goals if math.hypot(g.x - near[0], g.y - near[1]) <= ARM_REACH - 0.05]
        if not goals:
            raise Unreachable(f"there is no place where I can stand at the {piece.furniture.label}"
                              + (" within reach of it" if near else ""))
        return self._drive(f"the {piece.furniture.label}", goals)

    def go_to_room(self, room_id: str) -> Moved:
        room = self.world.room(room_id)
        return self._drive(f"the {room.label}", [room_goal(self.grid, self.layout, room_id)])

    def go_to_person(self) -> Moved:
        if self.world.person is None:
            raise Unreachable("there is no person in this house")
        px, py = self.world.person.at
        return self._drive("the person", ring(px, py, HANDOVER_DISTANCE))

    def go_to_point(self, x: float, y: float, label: str) -> Moved:
        spot = self.grid.nearest_free(x, y, within=1.0)
        if spot is None:
            raise Unreachable(f"there is no free spot for me near {label}")
        return self._drive(label, [Goal(spot[0], spot[1], None)])

    def near(self, furniture_id: str, within: float = 0.3) -> bool:
        """Whether the robot stands at one of the furniture's stand points."""
        pose = self.robot.pose()
        return any(math.hypot(pose.x - x, pose.y - y) <= within
                   for x, y, _ in self.layout.piece(furniture_id).stands)

    # ------------------------------------------------------------------ seeing

    def look_at(self, furniture_id: str) -> View:
        """Turn to a piece of furniture and look at it with the head camera."""
        piece = self.layout.piece(furniture_id)
        x, y, _ = piece.furniture.pose
        self.robot.face(x, y)
        return look(self.house, self.robot.head()[:2], piece)

    # ------------------------------------------------------------------ hands

    def grasp(self, object_id: str) -> str:
        """Pick an object up (moving closer first when it is out of reach)."""
        if self.robot.held is not None:
            raise ActionFailed(f"my hand is full: I am holding the {self.world.get(self.held()).label}")
        label = self.world.get(object_id).label
        support = self.support(object_id)
        x, y, z = self.house.position(object_id)
        pose = self.robot.pose()
        if math.hypot(x - pose.x, y - pose.y) > ARM_MAX - 0.02:
            if support.holder in self.house.furniture:
                try:
                    self.go_to_furniture(support.holder, near=(x, y))
                except Unreachable:
                    raise ActionFailed(f"the {label} is beyond my reach: I cannot stand "
                                       f"within {ARM_MAX:.2f} m of it") from None
            else:
                self._drive(f"the {label}", ring(x, y, 0.5))
        pose = self.robot.pose()
        self.robot.face(x, y)
        pose = self.robot.pose()
        d = math.hypot(x - pose.x, y - pose.y)
        if d > ARM_MAX or z > LIFT_MAX:
            raise ActionFailed(f"the {label} is beyond my reach ({d:.2f} m away, {z:.2f} m high; "
                               f"I reach {ARM_MAX:.2f} m and {LIFT_MAX:.2f} m high)")
        self.robot.move_arm(z, max(ARM_MIN, d))
        hx, hy, hz = self.robot.hand()
        x, y, z = self.house.position(object_id)
        if math.dist((hx, hy, hz), (x, y, z)) > 0.05:
            self.robot.move_arm(CARRY_HEIGHT, CARRY_REACH)
            raise ActionFailed(f"my hand did not get to the {label}")
        self.robot.attach(self.house.objects[object_id])
        headroom = self.layout.piece(support.holder).surfaces[support.surface].headroom \
            if support.holder in self.house.furniture else math.inf
        h = self.world.get(object_id).size[2]
        self.robot.move_arm(z + max(0.0, min(0.04, headroom - h - 0.01)), max(ARM_MIN, d))
        self.robot.move_arm(self.robot.arm()[0], CARRY_REACH)
        self.robot.move_arm(CARRY_HEIGHT, CARRY_REACH)
        return f"I picked up the {label}"

    def place_on(self, furniture_id: str, at: tuple[float, float] | None = None) -> str:
        """Put the held object down on a piece of furniture; physics says whether it stays."""
        object_id = self.held()
        if object_id is None:
            raise ActionFailed("I am not holding anything to put down")
        obj = self.world.get(object_id)
        piece = self.layout.piece(furniture_id)
        index, spot = (self._free_spot(piece, obj.size) if at is None
                       else (self._surface_for(piece), at))
        pose = self.robot.pose()
        if math.hypot(spot[0] - pose.x, spot[1] - pose.y) > ARM_MAX - 0.02:
            self.go_to_furniture(furniture_id, near=spot)
        self.robot.face(*spot)
        pose = self.robot.pose()
        d = math.hypot(spot[0] - pose.x, spot[1] - pose.y)
        surface = piece.surfaces[index]
        self.robot.move_arm(surface.z + obj.size[2] / 2 + 0.015, max(ARM_MIN, min(d, ARM_MAX)))
        body = self.robot.release()
        self._settle(0.3)
        self.robot.move_arm(self.robot.arm()[0], CARRY_REACH)
        self.robot.restore_collisions(body)
        self.robot.move_arm(CARRY_HEIGHT, CARRY_REACH)
        self._settle(1.0)
        now = self.support(object_id)
        where = piece.furniture.label
        if now.holder != furniture_id:
            fell = "to the floor" if now.holder == "floor" else f"onto the {now.holder}"
            raise ActionFailed(f"the {obj.label} did not stay on the {where}: it fell {fell}")
        return f"I put the {obj.label} {now.relation} the {where}"

    def move_object(self, object_id: str, furniture_id: str) -> str:
        """A person moves an object onto a piece of furniture while the robot is not looking
        (an episode's ``moves``): it is set on a free spot there and left to physics."""
        obj = self.world.get(object_id)
        piece = self.layout.piece(furniture_id)
        if self.held() == object_id:
            raise ActionFailed(f"the robot is holding the {obj.label}")
        index, (x, y) = self._free_spot(piece, obj.size)
        z = piece.surfaces[index].z + obj.size[2] / 2 + 0.01
        p.resetBasePositionAndOrientation(self.house.objects[object_id], (x, y, z), (0, 0, 0, 1),
                                          physicsClientId=self.house.client)
        self._settle(1.0)
        now = self.support(object_id)
        if now.holder != furniture_id:
            raise ActionFailed(f"the {obj.label} did not stay on the {piece.furniture.label}")
        return f"someone put the {obj.label} {now.relation} the {piece.furniture.label}"

    def hand_over(self) -> str:
        """Hold the object out to the person, who takes it."""
        object_id = self.held()
        if object_id is None:
            raise ActionFailed("I am not holding anything to hand over")
        if self.house.person is None or self.world.person is None:
            raise ActionFailed("there is nobody to hand it to")
        px, py = self.world.person.at
        pose = self.robot.pose()
        if math.hypot(px - pose.x, py - pose.y) > HANDOVER_DISTANCE + 0.25:
            self.go_to_person()
        self.robot.face(px, py)
        pose = self.robot.pose()
        w, dep, _ = self.world.get(object_id).size
        d = math.hypot(px - pose.x, py - pose.y) - PERSON_RADIUS - max(w, dep) / 2 - 0.05
        person = self.house.person
        body = self.house.objects[object_id]
        p.setCollisionFilterPair(person, body, -1, -1, 0, physicsClientId=self.client)
        self.robot.move_arm(0.95, max(ARM_MIN, min(d, ARM_MAX)))
        body = self.robot.release()
        pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=self.client)
        ppos, porn = p.getBasePositionAndOrientation(person, physicsClientId=self.client)
        inv = p.invertTransform(ppos, porn)
        rel_pos, rel_orn = p.multiplyTransforms(inv[0], inv[1], pos, orn)
        cid = p.createConstraint(person, -1, body, -1, p.JOINT_FIXED, (0, 0, 0), rel_pos, (0, 0, 0),
                                 rel_orn, physicsClientId=self.client)
        self.given[object_id] = cid
        self.robot.move_arm(CARRY_HEIGHT, CARRY_REACH)
        self.robot.restore_collisions(body)
        self._settle(0.3)
        return f"I handed the {self.world.get(object_id).label} to the person"

    def person_holds(self, object_id: str) -> bool:
        """Whether the person has the object in hand (and it is really at their hand)."""
        if object_id not in self.given or self.world.person is None:
            return False
        x, y, z = self.house.position(object_id)
        px, py = self.world.person.at
        return math.hypot(x - px, y - py) < 0.8 and z > 0.5

    # ------------------------------------------------------------------ spots

    def _surface_for(self, piece: Piece) -> int:
        tops = [i for i, s in enumerate(piece.surfaces) if not s.inside]
        return tops[0] if tops else 0

    def _free_spot(self, piece: Piece, size: tuple[float, float, float]) -> tuple[int, tuple[float, float]]:
        """A free, reachable spot on the furniture's top (or a shelf), nearest the robot."""
        w, d, h = size
        pose = self.robot.pose()
        order = sorted(range(len(piece.surfaces)), key=lambda i: (piece.surfaces[i].inside, i))
        for index in order:
            s = piece.surfaces[index]
            if s.headroom < h + 0.03 or 2 * s.half[0] < w + 2 * GAP or 2 * s.half[1] < d + 2 * GAP:
                continue
            boxes = self._boxes_on(piece, index)
            hx, hy = s.half[0] - w / 2 - GAP, s.half[1] - d / 2 - GAP
            found = []
            for _ in range(300):
                lx, ly = self.rng.uniform(-hx, hx), self.rng.uniform(-hy, hy)
                wx, wy = piece.to_world(lx, ly)
                r = math.hypot(w, d) / 2 + GAP
                if not reachable(piece, wx, wy) or any(
                        abs(lx - bx) < r + bh and abs(ly - by) < r + bh for bx, by, bh in boxes):
                    continue
                found.append((math.hypot(wx - pose.x, wy - pose.y), (wx, wy)))
            if found:
                return index, min(found)[1]
        raise ActionFailed(f"there is no free spot on the {piece.furniture.label} for it")

    def _boxes_on(self, piece: Piece, index: int) -> list[tuple[float, float, float]]:
        out = []
        for oid, body in self.house.objects.items():
            s = self.support(oid)
            if s.holder == piece.id and s.surface == index:
                x, y, _ = self.house.position(oid)
                lx, ly = piece.to_local(x, y)
                w, d, _ = self.world.get(oid).size
                out.append((lx, ly, math.hypot(w, d) / 2))
        return out
