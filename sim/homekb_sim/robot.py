"""A mobile manipulator in the spirit of the Toyota HSR, driven through physics steps.

One multibody: an omnidirectional base (two prismatic joints on the floor plane and a
yaw joint; the chassis is a collision cylinder, so it stops at walls and furniture),
an arm lift (prismatic, up) and an arm extension (prismatic, forward) that carry the
hand. Every motion is a motor command followed by physics steps, never a teleport.
A grasp attaches a fixed constraint when the hand is at the object; the arm reaches
``ARM_MAX`` metres from the base centre and ``LIFT_MAX`` metres up.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import pybullet as p

from homekb_sim.errors import MotionFailed

BASE_RADIUS = 0.22
BODY_HEIGHT = 1.0
HEAD_HEIGHT = 1.15           # camera height (m)
ARM_MIN, ARM_MAX = 0.12, 0.85     # hand distance from the base centre (m)
LIFT_MIN, LIFT_MAX = 0.03, 1.35   # hand height (m)
MAX_SPEED = 0.5              # m/s on the floor
MAX_TURN = 1.5               # rad/s
BASE_FORCE = 800.0
ARM_SPEED = 0.6              # m/s for lift and extension
CARRY_HEIGHT = 0.9
CARRY_REACH = 0.15           # the hand, carrying: over the base

J_X, J_Y, J_YAW, J_LIFT, J_ARM = range(5)


@dataclass(frozen=True)
class Pose:
    x: float
    y: float
    yaw: float


def wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


class Robot:
    """The robot in one pybullet client. ``step`` advances physics one step (it is the
    simulation's clock, which also records the path and enforces time limits)."""

    def __init__(self, client: int, start: Pose, step: Callable[[], None]) -> None:
        self.client = client
        self._step = step
        self.body = _build(client)
        for joint, value in ((J_X, start.x), (J_Y, start.y), (J_YAW, start.yaw),
                             (J_LIFT, CARRY_HEIGHT), (J_ARM, CARRY_REACH)):
            p.resetJointState(self.body, joint, value, physicsClientId=client)
        self._hold_arm(CARRY_HEIGHT, CARRY_REACH)
        self.stop()
        self.held: tuple[int, int] | None = None   # (object body, constraint)

    # ------------------------------------------------------------------ state

    def pose(self) -> Pose:
        s = p.getJointStates(self.body, [J_X, J_Y, J_YAW], physicsClientId=self.client)
        return Pose(s[0][0], s[1][0], wrap(s[2][0]))

    def hand(self) -> tuple[float, float, float]:
        state = p.getLinkState(self.body, J_ARM, computeForwardKinematics=True, physicsClientId=self.client)
        return state[4]  # type: ignore[return-value]

    def head(self) -> tuple[float, float, float]:
        pose = self.pose()
        return (pose.x + 0.08 * math.cos(pose.yaw), pose.y + 0.08 * math.sin(pose.yaw), HEAD_HEIGHT)

    def links(self) -> list[int]:
        return [-1, J_X, J_Y, J_YAW, J_LIFT, J_ARM]

    # ------------------------------------------------------------------ base

    def stop(self) -> None:
        p.setJointMotorControlArray(self.body, [J_X, J_Y, J_YAW], p.VELOCITY_CONTROL,
                                    targetVelocities=[0, 0, 0], forces=[BASE_FORCE] * 3,
                                    physicsClientId=self.client)

    def drive(self, waypoints: list[tuple[float, float]], final_yaw: float | None,
              stuck_after: float = 3.0) -> float:
        """Drive through the waypoints, then turn to ``final_yaw``. Returns the distance
        driven; raises MotionFailed when the base makes no progress (blocked)."""
        dt = p.getPhysicsEngineParameters(physicsClientId=self.client)["fixedTimeStep"]
        travelled, last = 0.0, self.pose()
        i = 0
        best, since = math.inf, 0.0
        while True:
            pose = self.pose()
            travelled += math.hypot(pose.x - last.x, pose.y - last.y)
            last = pose
            if i < len(waypoints):
                wx, wy = waypoints[i]
                ex, ey = wx - pose.x, wy - pose.y
                dist = math.hypot(ex, ey)
                final = i == len(waypoints) - 1
                if dist < (0.03 if final else 0.12):
                    i += 1
                    best, since = math.inf, 0.0
                    continue
                remaining = dist + sum(math.hypot(b[0] - a[0], b[1] - a[1])
                                       for a, b in zip(waypoints[i:], waypoints[i + 1:]))
                speed = min(MAX_SPEED, 1.2 * remaining + 0.04)
                vx, vy = ex / dist * speed, ey / dist * speed
                want = math.atan2(ey, ex) if remaining > 0.4 or final_yaw is None else final_yaw
                if dist < best - 0.01:
                    best, since = dist, 0.0
                else:
                    since += dt
                    if since > stuck_after:
                        self.stop()
                        raise MotionFailed(f"blocked at ({pose.x:.2f}, {pose.y:.2f})")
            else:
                if final_yaw is None or abs(wrap(final_yaw - pose.yaw)) < 0.03:
                    break
                vx = vy = 0.0
                want = final_yaw
                since += dt
                if since > stuck_after:
                    self.stop()
                    raise MotionFailed(f"cannot turn at ({pose.x:.2f}, {pose.y:.2f})")
            turn = max(-MAX_TURN, min(MAX_TURN, 3.0 * wrap(want - pose.yaw)))
            p.setJointMotorControlArray(self.body, [J_X, J_Y, J_YAW], p.VELOCITY_CONTROL,
                                        targetVelocities=[vx, vy, turn], forces=[BASE_FORCE] * 3,
                                        physicsClientId=self.client)
            self._step()
        self.stop()
        for _ in range(12):
            self._step()
        return travelled

    def face(self, x: float, y: float) -> None:
        """Turn on the spot towards a point."""
        pose = self.pose()
        self.drive([], math.atan2(y - pose.y, x - pose.x))

    # ------------------------------------------------------------------ arm

    def _hold_arm(self, lift: float, reach: float) -> None:
        for joint, target in ((J_LIFT, lift), (J_ARM, reach)):
            p.setJointMotorControl2(self.body, joint, p.POSITION_CONTROL, targetPosition=target,
                                    force=400, maxVelocity=ARM_SPEED, physicsClientId=self.client)

    def move_arm(self, lift: float, reach: float, timeout: float = 5.0) -> None:
        """Move the hand to ``lift`` metres up, ``reach`` metres in front of the base centre."""
        if not (ARM_MIN - 1e-6 <= reach <= ARM_MAX + 1e-6):
            raise MotionFailed(f"{reach:.2f} m is beyond my reach (my arm reaches "
                               f"{ARM_MIN:.2f} to {ARM_MAX:.2f} m from my centre)")
        if not (LIFT_MIN - 1e-6 <= lift <= LIFT_MAX + 1e-6):
            raise MotionFailed(f"{lift:.2f} m is beyond my reach (my hand goes from "
                               f"{LIFT_MIN:.2f} to {LIFT_MAX:.2f} m high)")
        self._hold_arm(lift, reach)
        dt = p.getPhysicsEngineParameters(physicsClientId=self.client)["fixedTimeStep"]
        waited = 0.0
        while waited < timeout:
            s = p.getJointStates(self.body, [J_LIFT, J_ARM], physicsClientId=self.client)
            if abs(s[0][0] - lift) < 0.005 and abs(s[1][0] - reach) < 0.005:
                return
            self._step()
            waited += dt
        raise MotionFailed("the arm did not get there")

    def arm(self) -> tuple[float, float]:
        s = p.getJointStates(self.body, [J_LIFT, J_ARM], physicsClientId=self.client)
        return s[0][0], s[1][0]

    def attach(self, body: int) -> None:
        """Close the gripper on a body at the hand: a fixed constraint from the hand."""
        hand_pos, hand_orn = p.getLinkState(self.body, J_ARM, physicsClientId=self.client)[4:6]
        pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=self.client)
        inv_pos, inv_orn = p.invertTransform(hand_pos, hand_orn)
        rel_pos, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, pos, orn)
        for link in self.links():
            p.setCollisionFilterPair(self.body, body, link, -1, 0, physicsClientId=self.client)
        cid = p.createConstraint(self.body, J_ARM, body, -1, p.JOINT_FIXED, (0, 0, 0), rel_pos, (0, 0, 0),
                                 rel_orn, physicsClientId=self.client)
        p.changeConstraint(cid, maxForce=500, physicsClientId=self.client)
        self.held = (body, cid)

    def release(self) -> int:
        """Open the gripper: the held body is free (collisions with the robot come back
        once it is clear of the hand)."""
        if self.held is None:
            raise MotionFailed("I am not holding anything")
        body, cid = self.held
        p.removeConstraint(cid, physicsClientId=self.client)
        self.held = None
        return body

    def restore_collisions(self, body: int) -> None:
        for link in self.links():
            p.setCollisionFilterPair(self.body, body, link, -1, 1, physicsClientId=self.client)


def _build(client: int) -> int:
    """The multibody: a fixed anchor, x and y sliders, the chassis (yaw), lift and arm."""
    chassis = p.createCollisionShape(p.GEOM_CYLINDER, radius=BASE_RADIUS, height=BODY_HEIGHT - 0.02,
                                     collisionFramePosition=(0, 0, BODY_HEIGHT / 2 + 0.01),
                                     physicsClientId=client)
    chassis_vis = p.createVisualShapeArray(
        [p.GEOM_CYLINDER, p.GEOM_BOX],
        radii=[BASE_RADIUS, 0], lengths=[BODY_HEIGHT - 0.02, 0],
        halfExtents=[(0, 0, 0), (0.08, 0.12, 0.06)],
        visualFramePositions=[(0, 0, BODY_HEIGHT / 2 + 0.01), (0.02, 0, HEAD_HEIGHT)],
        rgbaColors=[(0.92, 0.92, 0.95, 1), (0.2, 0.2, 0.25, 1)], physicsClientId=client)
    hand_vis = p.createVisualShape(p.GEOM_BOX, halfExtents=(0.03, 0.05, 0.02),
                                   rgbaColor=(0.2, 0.2, 0.25, 1), physicsClientId=client)
    none = -1
    return p.createMultiBody(
        baseMass=0, baseCollisionShapeIndex=none, baseVisualShapeIndex=none, basePosition=(0, 0, 0),
        linkMasses=[1.0, 1.0, 30.0, 0.5, 0.5],
        linkCollisionShapeIndices=[none, none, chassis, none, none],
        linkVisualShapeIndices=[none, none, chassis_vis, none, hand_vis],
        linkPositions=[(0, 0, 0)] * 5,
        linkOrientations=[(0, 0, 0, 1)] * 5,
        linkInertialFramePositions=[(0, 0, 0)] * 5,
        linkInertialFrameOrientations=[(0, 0, 0, 1)] * 5,
        linkParentIndices=[0, 1, 2, 3, 4],
        linkJointTypes=[p.JOINT_PRISMATIC, p.JOINT_PRISMATIC, p.JOINT_REVOLUTE,
                        p.JOINT_PRISMATIC, p.JOINT_PRISMATIC],
        linkJointAxis=[(1, 0, 0), (0, 1, 0), (0, 0, 1), (0, 0, 1), (1, 0, 0)],
        physicsClientId=client)
