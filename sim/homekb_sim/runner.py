"""Runs an episode end to end: the KB interprets each command, the robot executes it in
pybullet, and the expectations are checked against the simulated world.

Each episode gets a knowledge base of its own (a fresh data directory on the
episode's world) unless a reasoner is passed in, so episodes do not leak
observations into each other and the same seed always gives the same run.
"""

from __future__ import annotations

import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from homekb.api.memory import step_label
from homekb.api.questions import KeyedUser, Question, ScriptedUser, User
from homekb.testing.users import TruthfulUser
from homekb.api.goals import Interpretation
from homekb.world import HW as _HW
from homekb.world import World

from homekb.world import Placement

from homekb_sim.episode import Command, Episode, Expectation, LearnStep, UserSpec
from homekb_sim.executor import Event, Execution, Executor
from homekb_sim.reasoner import Learned, Reasoner
from homekb_sim.simulation import Simulation

HW = str(_HW)


@dataclass(frozen=True)
class Check:
    """One expectation and whether it held."""

    expectation: str
    ok: bool
    detail: str

    def to_json(self) -> dict[str, Any]:
        return {"expectation": self.expectation, "ok": self.ok, "detail": self.detail}


@dataclass
class CommandRun:
    """One command of an episode: what the robot understood, did, and whether it held."""

    say: str
    interpretation: Interpretation
    execution: Execution
    ok: bool
    message: str
    checks: list[Check]
    wall_seconds: float
    sim_seconds: float
    moved: list[str] = field(default_factory=list)   # what a person did before the command
    told: list[str] = field(default_factory=list)    # the robot's replies to what the user told it

    def counts(self) -> dict[str, int]:
        return self.interpretation.record.counts()

    def to_json(self) -> dict[str, Any]:
        rec = self.interpretation.record
        return {"say": self.say, "ok": self.ok, "message": self.message,
                "understood": self.interpretation.ok,
                "understanding": self.interpretation.message,
                "plan": [s.to_json() for s in self.interpretation.plan],
                "executed": [d.to_json() for d in self.execution.done],
                "events": [e.to_json() for e in self.execution.events],
                "learned": self.execution.beliefs,
                "checks": [c.to_json() for c in self.checks],
                "moved": self.moved, "told": self.told,
                "wall_seconds": round(self.wall_seconds, 3),
                "sim_seconds": round(self.sim_seconds, 2),
                **rec.to_json()}


@dataclass
class LearnRun:
    """One ``learn:`` step: what the robot said and asked, and where the object really is."""

    step: LearnStep
    learned: Learned
    asked: list[str]
    placed: Placement | None
    wall_seconds: float
    answers: list[str | None] = field(default_factory=list)   # the user's, one per question

    def to_json(self) -> dict[str, Any]:
        lr = self.learned
        return {"name": self.step.name, "image": str(self.step.image), "where": self.step.where,
                "message": lr.message, "sense": lr.sense, "instance": lr.instance,
                "believed": lr.place, "asked": self.asked, "answers": self.answers,
                "placed": {self.placed.relation: self.placed.target} if self.placed else None,
                "wall_seconds": round(self.wall_seconds, 3)}


class LearnError(ValueError):
    """A learn step that cannot make its object exist in the simulation."""


@dataclass
class EpisodeRun:
    """A whole episode's outcome, with what the map needs."""

    episode: Episode
    commands: list[CommandRun] = field(default_factory=list)
    learned: list[LearnRun] = field(default_factory=list)
    checks: list[Check] = field(default_factory=list)
    ok: bool = False
    wall_seconds: float = 0.0
    sim_seconds: float = 0.0
    physics_steps: int = 0
    path: list[tuple[float, float]] = field(default_factory=list)
    objects: dict[str, tuple[float, float]] = field(default_factory=dict)
    moved: dict[str, str] = field(default_factory=dict)   # objects not where they started -> now

    def to_json(self) -> dict[str, Any]:
        ep = self.episode
        return {"episode": ep.name, "label": ep.label, "file": ep.file, "world": ep.world.name,
                "seed": ep.seed, "ok": self.ok,
                "learned": [r.to_json() for r in self.learned],
                "commands": [c.to_json() for c in self.commands],
                "checks": [c.to_json() for c in self.checks],
                "wall_seconds": round(self.wall_seconds, 3), "sim_seconds": round(self.sim_seconds, 2),
                "physics_steps": self.physics_steps,
                "path": [[round(x, 3), round(y, 3)] for x, y in self.path]}


def make_user(spec: UserSpec, sim: Simulation) -> User:
    """The episode's user for one command; a truthful one answers from the world as it is now."""
    if spec.kind == "answers":
        return ScriptedUser(list(spec.answers))
    if spec.kind == "keyed":
        return KeyedUser({k: list(v) for k, v in spec.keyed.items()})
    if spec.kind == "truthful":
        return TruthfulUser(sim.truth_world(), spec.target)
    return ScriptedUser([])


def run_episode(episode: Episode, reasoner: Reasoner | None = None, *, gui: bool = False,
                on_event: Callable[[Event], None] | None = None,
                learning_data: str | Path | None = None, memory: bool = True) -> EpisodeRun:
    """Run the episode's learn steps, then every command, and check its expectations.
    ``learning_data``: the data directory whose learning caches (image features, the
    caption index) learn steps use; default ``$HOMEKB_DATA`` or ``~/.local/share/homekb``."""
    start = time.perf_counter()
    if reasoner is not None:
        return _run(episode, reasoner, gui, on_event, start)
    # The composition root: only an episode run without a reasoner opens a KB in this process.
    from homekb.brain import open_brain
    from homekb.paths import default_data_dir

    cache = str(learning_data) if learning_data is not None else str(default_data_dir())
    with tempfile.TemporaryDirectory(prefix="homekb-episode-") as data:
        with open_brain(data, world=episode.world_path, learning_data=cache) as brain:
            return _run(episode, Reasoner(brain, episode.policy, memory=memory), gui, on_event, start)


def learn_steps(episode: Episode, reasoner: Reasoner) -> tuple[list[LearnRun], dict[str, Placement]]:
    """Learn each object, and where each one really is: its ``truth``, or where the user said."""
    runs, pins = [], dict(episode.pins)
    furniture = {f.id for f in episode.world.furniture}
    rooms = {r.id for r in episode.world.rooms}
    if episode.learn:
        from homekb.testing.senses import TruthfulSenseUser  # WordNet loads only for learn steps
    for step in episode.learn:
        t0 = time.perf_counter()
        user = _Recording(TruthfulSenseUser.of_word(step.sense, step.name) if step.sense
                          else ScriptedUser(list(step.answers)))
        learned = reasoner.learn(step.name, str(step.image), step.where, user, step.images, step.ask)
        if learned.instance != HW + step.object:
            raise LearnError(f"{episode.file}: {step.path}: the KB named the new {step.name} "
                             f"'{learned.instance}', not '{HW + step.object}'")
        placed = step.truth
        if placed is None and learned.place is not None:
            local = learned.place[len(HW):] if learned.place.startswith(HW) else learned.place
            if local in furniture:
                placed = Placement(learned.relation if learned.relation in ("on", "in") else "on", local,
                                   False, episode.world.room_of(local))
            elif local in rooms:
                placed = Placement("in", local, True, local)
        if placed is None:
            raise LearnError(f"{episode.file}: {step.path}: no place for the {step.name} in the simulation")
        pins.setdefault(step.object, placed)
        runs.append(LearnRun(step, learned, [q for q, _a in user.dialog], placed, time.perf_counter() - t0,
                             [a for _q, a in user.dialog]))
    return runs, pins


class _Recording:
    """A user whose every question and answer is kept, for the report."""

    def __init__(self, user: User) -> None:
        self.user = user
        self.dialog: list[tuple[str, str | None]] = []

    def answer(self, question: Question) -> str | None:
        said = self.user.answer(question)
        self.dialog.append((question.text, said))
        return said


def _run(episode: Episode, reasoner: Reasoner, gui: bool,
         on_event: Callable[[Event], None] | None, start: float) -> EpisodeRun:
    run = EpisodeRun(episode)
    run.learned, pins = learn_steps(episode, reasoner)
    with Simulation(episode.world, episode.seed, episode.randomize, pins,
                    time_limit=episode.limits.sim_seconds, gui=gui) as sim:
        initial = {oid: sim.support(oid).holder for oid in sim.house.objects}
        for step, command in enumerate(episode.commands, 1):
            reasoner.time_label = step_label(step)         # what the robot sees now is "step N"
            run.commands.append(_command(command, episode, sim, reasoner, on_event))
        reasoner.time_label = None
        found = {oid for c in run.commands for oid in c.execution.found.values()}
        run.checks = [check(e, sim, reasoner, found, None) for e in episode.expect]
        run.ok = all(c.ok for c in run.commands) and all(c.ok for c in run.checks)
        run.sim_seconds = sim.time
        run.physics_steps = sim.steps
        run.path = list(sim.path)
        for oid in sim.house.objects:
            x, y, _ = sim.house.position(oid)
            run.objects[oid] = (x, y)
            now = sim.support(oid).holder
            if now != initial[oid]:
                run.moved[oid] = now
    run.wall_seconds = time.perf_counter() - start
    return run


def _command(command: Command, episode: Episode, sim: Simulation, reasoner: Reasoner,
             on_event: Callable[[Event], None] | None) -> CommandRun:
    t0, s0 = time.perf_counter(), sim.time
    moved = [sim.move_object(obj, to) for obj, to in command.moves]   # while the robot does not look
    user = make_user(command.user, sim)
    told = [reasoner.tell(text, user) for text in command.tell]
    interp = reasoner.interpret(command.say, user)
    execution = Execution()
    if interp.ok:
        execution = Executor(sim, reasoner, user, interp.record, on_event).run(interp.plan)
    ok = interp.ok and execution.ok
    message = execution.message if interp.ok and not execution.ok else interp.message
    if ok:
        message = "Done: " + command.say
    steps = sum(interp.record.counts().values())
    if ok and steps > episode.limits.max_steps:
        ok, message = False, f"took {steps} steps, more than the limit of {episode.limits.max_steps}"
    expects_failure = [e for e in command.expect if e.kind == "fails"]
    checks = [check(e, sim, reasoner, set(execution.found.values()), (ok, message)) for e in command.expect]
    if expects_failure:
        ok = all(c.ok for c in checks)
    else:
        ok = ok and all(c.ok for c in checks)
    return CommandRun(command.say, interp, execution, ok, message, checks,
                      time.perf_counter() - t0, sim.time - s0, moved,
                      [t.message for t in told if t is not None])


def check(e: Expectation, sim: Simulation, reasoner: Reasoner, found: set[str],
          outcome: tuple[bool, str] | None) -> Check:
    """Whether an expectation holds in the simulation (or the KB, for ``believed``)."""
    world = sim.world
    label = describe(e, world)
    if e.kind == "person_has":
        ok = sim.person_holds(e.object)
        return Check(label, ok, "in the person's hand" if ok else f"it is {_where(sim, e.object)}")
    if e.kind == "object":
        s = sim.support(e.object)
        is_room = e.place in {r.id for r in world.rooms}
        ok = (s.room == e.place) if is_room else (s.holder == e.place)
        return Check(label, ok, f"it is {_where(sim, e.object)}")
    if e.kind == "robot_in":
        room = sim.robot_room()
        where = f"the {world.room(room).label}" if room else "no room"
        return Check(label, room == e.place, f"the robot is in {where}")
    if e.kind == "found":
        ok = e.object in found
        return Check(label, ok, "seen by the camera" if ok else "not found")
    if e.kind == "believed":
        places = reasoner.known_places(HW + e.object)
        ok = any(p.iri == HW + e.place for p in places)
        return Check(label, ok, "the KB believes " + (", ".join(p.describe() for p in places) or "nothing"))
    failed_ok = outcome is not None and not outcome[0] and e.text.lower() in outcome[1].lower()
    return Check(label, failed_ok, outcome[1] if outcome else "")


def describe(e: Expectation, world: World) -> str:
    """The expectation in words, with the world's names for things."""
    def name(entity_id: str | None) -> str:
        try:
            return "the " + world.get(entity_id).label
        except KeyError:
            return str(entity_id)

    return {
        "person_has": f"the person has {name(e.object)}",
        "object": f"{name(e.object)} is {e.relation} {name(e.place)}",
        "robot_in": f"the robot is in {name(e.place)}",
        "found": f"the robot found {name(e.object)}",
        "believed": f"the KB believes {name(e.object)} is at {name(e.place)}",
        "fails": f"the command fails with '{e.text}'",
    }[e.kind]


def _where(sim: Simulation, object_id: str) -> str:
    s = sim.support(object_id)
    if s.holder == "robot":
        return "in the robot's hand"
    if s.holder == "person":
        return "in the person's hand"
    if s.holder == "floor":
        return f"on the floor of the {s.room}"
    if s.holder == "none":
        return "nowhere I can tell"
    return f"{s.relation} the {sim.world.get(s.holder).label}"
