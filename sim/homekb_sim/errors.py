"""What can go wrong when the robot acts, as exceptions whose message says it for a person."""

from __future__ import annotations


class ActionFailed(Exception):
    """A physical action did not succeed; ``str`` says why, in the robot's words."""


class Unreachable(ActionFailed):
    """No free path to the target (or no free spot at it)."""


class MotionFailed(ActionFailed):
    """The base or the arm could not do it: blocked, or out of reach."""


class OutOfTime(ActionFailed):
    """The episode's simulated time is used up."""
