"""Episode files: a scripted run of the robot in a simulated house (format: ``episodes/README.md``).

An episode names a world file and a seed, gives one or more commands, says who
answers the robot's questions (answers in order, answers keyed by question label, or
a truthful user who wants one object and knows where everything really is), and what
must hold afterwards (the object in the person's hand, an object on a furniture, the
robot in a room, what the KB believes). Loading checks everything, and an error names
the file, the entry and the problem, as the world loader's do.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import yaml

from homekb.api import errors
from homekb.api.questions import LABELS
from homekb import paths
from homekb.paths import DEFAULT_WORLD
from homekb.world import ID_PATTERN, Placement, World, WorldError, WorldObject, load_strict_yaml, load_world

USER_KINDS = ("answers", "keyed", "truthful")
EXPECT_KINDS = ("person_has", "object", "robot_in", "found", "believed", "fails")
_TOP = ("episode", "label", "world", "seed", "randomize", "place", "policy", "limits", "learn", "commands",
        "expect")
_LEARN = ("name", "image", "where", "answers", "sense", "ask", "truth", "size", "images")
#: The box a learned object gets in the simulation when the step gives no size (m).
LEARNED_SIZE = (0.2, 0.08, 0.04)
#: Image paths may start with one of these to name a corpus the setup installs.
IMAGE_ROOTS = {"tuxpaint:": "TUXPAINT_DIR", "openclipart:": "OPENCLIPART_DIR"}
_COMMAND = ("say", "user", "expect", "moves", "tell")
_LIMITS = ("sim_seconds", "max_steps")


class EpisodeError(ValueError):
    """A broken episode file: ``"<file>: <path>: <message>"``; ``errors`` lists all problems."""

    def __init__(self, file: str, path: str, message: str) -> None:
        self.file, self.path, self.message = file, path, message
        self.errors: list[EpisodeError] = [self]
        super().__init__(f"{file}: {path}: {message}")


@dataclass(frozen=True)
class UserSpec:
    """Who answers: ``none``, ``answers`` (in order), ``keyed`` (by question label) or
    ``truthful`` (wants ``target``, answers from the simulation's truth)."""

    kind: str = "none"
    answers: tuple[str, ...] = ()
    keyed: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    target: str | None = None


@dataclass(frozen=True)
class Expectation:
    """Something that must hold: ``person_has`` object; ``object`` ``relation`` place
    (on a furniture, in a furniture or a room); ``robot_in`` room; ``found`` object (the
    camera saw it for a find); ``believed`` object ``at`` place (the KB believes it);
    ``fails`` (the command must fail with ``text`` in its message)."""

    kind: str
    path: str
    object: str | None = None
    place: str | None = None
    relation: str | None = None
    text: str | None = None


@dataclass(frozen=True)
class Command:
    """One command, after ``moves`` (a person puts objects elsewhere while the robot does
    not look: (object id, furniture id) pairs) and ``tell`` (what the user says to the robot
    first, e.g. "I moved the soda to the coffee table")."""

    say: str
    user: UserSpec
    expect: tuple[Expectation, ...]
    path: str
    moves: tuple[tuple[str, str], ...] = ()
    tell: tuple[str, ...] = ()


@dataclass(frozen=True)
class LearnStep:
    """Learn ``name`` from ``image`` before the commands (``homekb learn``), at ``where``
    (what the user says, e.g. "on the sideboard"; None: the location stays unknown),
    answering the sense question with ``answers``, or, given ``sense`` (the true WordNet
    sense, "durian.n.02"), as a user who knows it would. The object ``object`` also exists in the
    simulation: a box of ``size`` placed ``truth`` (a pin), or where ``where`` says."""

    name: str
    object: str
    image: Path
    where: str | None
    answers: tuple[str, ...]
    truth: Placement | None
    size: tuple[float, float, float]
    images: int
    path: str
    ask: str = "close"
    sense: str | None = None


@dataclass(frozen=True)
class Limits:
    sim_seconds: float = 600.0      # simulated seconds for the whole episode
    max_steps: int = 60             # steps (ask / check / infer / act) per command


@dataclass(frozen=True)
class Episode:
    name: str
    label: str
    file: str
    world: World
    world_path: Path
    seed: int
    randomize: bool
    pins: Mapping[str, Placement]
    policy: str
    limits: Limits
    commands: tuple[Command, ...]
    expect: tuple[Expectation, ...]
    learn: tuple[LearnStep, ...] = ()


def load_episode(path: str | Path) -> Episode:
    """Read and check an episode file (and the world file it names). Raises EpisodeError."""
    file = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise EpisodeError(file, "file", "no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise EpisodeError(file, "file", f"cannot read it: {exc}") from None
    try:
        data = load_strict_yaml(text)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "YAML"
        raise EpisodeError(file, where, f"YAML error: {exc.problem or exc.context}") from None
    except yaml.YAMLError as exc:
        raise EpisodeError(file, "YAML", f"YAML error: {exc}") from None
    return _Checker(file, Path(path)).episode(data)


class _Checker:
    def __init__(self, file: str, path: Path) -> None:
        self.file = file
        self.dir = path.resolve().parent
        self.stem = path.stem
        self.errors: list[EpisodeError] = []
        self.world: World | None = None

    def err(self, path: str, message: str) -> None:
        self.errors.append(EpisodeError(self.file, path, message))

    def keys(self, path: str, item: dict, allowed: tuple[str, ...], required: tuple[str, ...] = ()) -> None:
        for key in item:
            if key not in allowed:
                hint = difflib.get_close_matches(str(key), allowed, n=1)
                sub = f"{path}.{key}" if path else str(key)
                self.err(sub, "unknown key" + (f" (did you mean '{hint[0]}'?)" if hint
                                               else f" (expected one of: {', '.join(allowed)})"))
        for key in required:
            if key not in item:
                self.err(f"{path}.{key}" if path else key, "required key is missing")

    def episode(self, data: Any) -> Episode:
        if not isinstance(data, dict):
            raise EpisodeError(self.file, "file", "expected a mapping with keys episode, world, seed, commands")
        self.keys("", data, _TOP, ("commands",))
        name = data.get("episode", self.stem.lower().replace("-", "_"))
        if not isinstance(name, str) or not ID_PATTERN.match(name):
            self.err("episode", f"{name!r} is not a valid name (lower-case letters, digits and _)")
        label = data.get("label", name)
        world_path = self.world_file(data.get("world"))
        if self.world is None:
            raise self.first()
        seed = data.get("seed", 0)
        if not isinstance(seed, int) or isinstance(seed, bool):
            self.err("seed", f"expected an integer, got {seed!r}")
            seed = 0
        randomize = data.get("randomize", True)
        if not isinstance(randomize, bool):
            self.err("randomize", f"expected true or false, got {randomize!r}")
            randomize = True
        policy = data.get("policy", "best")
        if policy not in ("best", "fixed"):
            self.err("policy", f"expected best or fixed, got {policy!r}")
        learn = self.learn_steps(data.get("learn"))
        pins = self.pins(data.get("place"))
        for step in learn:
            if step.truth is not None and step.object not in pins:
                pins[step.object] = step.truth
        limits = self.limits(data.get("limits"))
        commands = self.commands(data.get("commands"))
        expect = self.expectations("expect", data.get("expect"), per_command=False)
        if self.errors:
            raise self.first()
        return Episode(name, str(label), self.file, self.world, world_path, seed, randomize, pins,
                       policy, limits, commands, expect, learn)

    def first(self) -> EpisodeError:
        first = self.errors[0]
        first.errors = list(self.errors)
        return first

    # -- the world -------------------------------------------------------------------------

    def world_file(self, value: Any) -> Path:
        if value is None:
            path = DEFAULT_WORLD
        elif not isinstance(value, str) or not value.strip():
            self.err("world", f"expected a world file path or name, got {value!r}")
            return DEFAULT_WORLD
        elif "/" not in value and not value.endswith((".yaml", ".yml")):
            path = DEFAULT_WORLD.parent / f"{value}.yaml"
        else:
            path = (self.dir / value).resolve()
        try:
            # The simulation reads geometry only: class names are the KB's to check.
            self.world = load_world(path, resolve_class=lambda name: name)
        except WorldError as exc:
            self.err("world", f"the world file does not load: {exc}")
        return Path(path)

    def object_id(self, path: str, value: Any) -> str | None:
        ids = [o.id for o in self.world.objects]
        return self.ref(path, value, ids, "object")

    def place_id(self, path: str, value: Any, rooms: bool = True) -> str | None:
        ids = [f.id for f in self.world.furniture] + ([r.id for r in self.world.rooms] if rooms else [])
        return self.ref(path, value, ids, "furniture or room" if rooms else "furniture")

    def ref(self, path: str, value: Any, ids: list[str], what: str) -> str | None:
        if not isinstance(value, str):
            self.err(path, f"expected the id of a {what}, got {value!r}")
            return None
        if value not in ids:
            hint = difflib.get_close_matches(value, ids, n=1)
            self.err(path, f"no {what} '{value}' in world '{self.world.name}'"
                           + (f" (did you mean '{hint[0]}'?)" if hint else ""))
            return None
        return value

    # -- sections ----------------------------------------------------------------------------

    def pins(self, value: Any) -> dict[str, Placement]:
        out: dict[str, Placement] = {}
        if value is None:
            return out
        if not isinstance(value, dict):
            self.err("place", "expected a mapping: object id -> {on: furniture} or {in: furniture or room}")
            return out
        for key, spec in value.items():
            path = f"place.{key}"
            oid = self.object_id(path, key)
            placed = self.placement(path, spec)
            if oid and placed:
                out[oid] = placed
        return out

    def learn_steps(self, value: Any) -> tuple[LearnStep, ...]:
        """The ``learn:`` steps; each adds its object to the simulated world."""
        if value is None:
            return ()
        if not isinstance(value, list) or not value:
            self.err("learn", "expected a non-empty list of {name, image, where, answers, truth}")
            return ()
        out, added = [], []
        for i, item in enumerate(value):
            path = f"learn[{i}]"
            if not isinstance(item, dict):
                self.err(path, f"expected a mapping with name and image, got {item!r}")
                continue
            self.keys(path, item, _LEARN, ("name", "image"))
            name, image = item.get("name"), item.get("image")
            if not isinstance(name, str) or not re.fullmatch(r"[a-z][a-z ]*[a-z]|[a-z]", name.strip()):
                self.err(f"{path}.name", f"expected a noun (lower-case letters and spaces), got {name!r}")
                continue
            oid = re.sub(r"[^a-z0-9]+", "_", name.strip()).strip("_")
            if oid in [o.id for o in self.world.objects] + [f.id for f in self.world.furniture]:
                self.err(f"{path}.name", f"world '{self.world.name}' already has '{oid}'")
                continue
            file = None
            if not isinstance(image, str) or not image.strip():
                self.err(f"{path}.image", f"expected an image path, got {image!r}")
            else:
                for prefix, const in IMAGE_ROOTS.items():
                    if image.startswith(prefix):
                        file = getattr(paths, const) / image[len(prefix):]
                        break
                else:
                    file = (self.dir / image).resolve()
                if not file.is_file():
                    self.err(f"{path}.image", f"no such image file: {file}")
                    file = None
            where = item.get("where")
            if where is not None and (not isinstance(where, str) or not where.strip()):
                self.err(f"{path}.where", f"expected a place as the user says it, got {where!r}")
                where = None
            answers = item.get("answers", [])
            if isinstance(answers, str):
                answers = [answers]
            if not isinstance(answers, list) or not all(isinstance(a, str) for a in answers):
                self.err(f"{path}.answers", f"expected a list of answers (text), got {answers!r}")
                answers = []
            sense = item.get("sense")
            if sense is not None:
                sense = self.sense(f"{path}.sense", name, sense)
                if answers:
                    self.err(path, "give 'answers' or 'sense' (a user who knows the true sense), not both")
            size = item.get("size", list(LEARNED_SIZE))
            if not (isinstance(size, list) and len(size) == 3
                    and all(isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0 for v in size)):
                self.err(f"{path}.size", f"expected [width, depth, height] in metres, got {size!r}")
                size = list(LEARNED_SIZE)
            images = item.get("images", 3)
            if not isinstance(images, int) or isinstance(images, bool) or images <= 0:
                self.err(f"{path}.images", f"expected a positive number of images per query, got {images!r}")
                images = 3
            ask = item.get("ask", "close")
            if ask not in ("close", "always", "never"):
                self.err(f"{path}.ask", f"expected close, always or never, got {ask!r}")
                ask = "close"
            truth = None
            if "truth" in item:
                truth = self.placement(f"{path}.truth", item["truth"])
            elif where is None:
                self.err(path, "an object learned with no 'where' needs 'truth' (where it really is)")
            if file is None:
                continue
            obj = WorldObject(oid, (), (name.strip(),), tuple(float(v) for v in size), truth,
                              location_known=where is not None)
            added.append(obj)
            out.append(LearnStep(name.strip(), oid, file, where.strip() if where else None,
                                 tuple(answers), truth, obj.size, images, path, ask, sense))
        if added:
            self.world = replace(self.world, objects=self.world.objects + tuple(added))
        return tuple(out)

    def sense(self, path: str, name: Any, value: Any) -> str | None:
        """A noun sense of the learned word, as WordNet names it ("durian.n.02")."""
        from homekb.testing.senses import TruthfulSenseUser  # WordNet loads only for learn steps

        if not isinstance(value, str) or not re.fullmatch(r"[a-z_.'-]+\.n\.\d\d", value):
            self.err(path, f"expected a WordNet noun sense such as durian.n.02, got {value!r}")
            return None
        try:
            TruthfulSenseUser.of_word(value, str(name))   # the user the runner will make
        except errors.KBError as exc:
            self.err(path, str(exc))
            return None
        return value

    def placement(self, path: str, spec: Any) -> Placement | None:
        """``{on: furniture}`` or ``{in: furniture or room}``, optionally ``at: [x, y]``."""
        rooms = {r.id for r in self.world.rooms}
        if not isinstance(spec, dict) or len({"on", "in"} & set(spec)) != 1:
            self.err(path, "expected {on: furniture} or {in: furniture or room}, optionally with at: [x, y]")
            return None
        self.keys(path, spec, ("on", "in", "at"))
        relation = "on" if "on" in spec else "in"
        target = self.place_id(f"{path}.{relation}", spec[relation], rooms=relation == "in")
        at = spec.get("at")
        if at is not None and not (isinstance(at, list) and len(at) == 2
                                   and all(isinstance(v, (int, float)) for v in at)):
            self.err(f"{path}.at", f"expected [x, y], got {at!r}")
            at = None
        if not target:
            return None
        is_room = target in rooms
        room = target if is_room else self.world.room_of(target)
        return Placement(relation, target, is_room, room, (float(at[0]), float(at[1])) if at else None)

    def limits(self, value: Any) -> Limits:
        if value is None:
            return Limits()
        if not isinstance(value, dict):
            self.err("limits", "expected a mapping with sim_seconds and max_steps")
            return Limits()
        self.keys("limits", value, _LIMITS)
        seconds = value.get("sim_seconds", Limits.sim_seconds)
        steps = value.get("max_steps", Limits.max_steps)
        if not isinstance(seconds, (int, float)) or isinstance(seconds, bool) or seconds <= 0:
            self.err("limits.sim_seconds", f"expected a positive number of seconds, got {seconds!r}")
            seconds = Limits.sim_seconds
        if not isinstance(steps, int) or isinstance(steps, bool) or steps <= 0:
            self.err("limits.max_steps", f"expected a positive integer, got {steps!r}")
            steps = Limits.max_steps
        return Limits(float(seconds), steps)

    def commands(self, value: Any) -> tuple[Command, ...]:
        if not isinstance(value, list) or not value:
            self.err("commands", "expected a non-empty list of commands")
            return ()
        out = []
        for i, item in enumerate(value):
            path = f"commands[{i}]"
            if isinstance(item, str):
                item = {"say": item}
            if not isinstance(item, dict):
                self.err(path, f"expected a command (a mapping with say, user, expect), got {item!r}")
                continue
            self.keys(path, item, _COMMAND, ("say",))
            say = item.get("say")
            if "say" in item and (not isinstance(say, str) or not say.strip()):
                self.err(f"{path}.say", f"expected what the user says, got {say!r}")
            user = self.user(f"{path}.user", item.get("user"))
            expect = self.expectations(f"{path}.expect", item.get("expect"), per_command=True)
            moves = self.moves(f"{path}.moves", item.get("moves"))
            tell = item.get("tell") or []
            if isinstance(tell, str):
                tell = [tell]
            if not isinstance(tell, list) or not all(isinstance(t, str) and t.strip() for t in tell):
                self.err(f"{path}.tell", f"expected what the user tells the robot (a sentence or a list), got {tell!r}")
                tell = []
            if isinstance(say, str) and say.strip():
                out.append(Command(say.strip(), user, expect, path, moves, tuple(t.strip() for t in tell)))
        return tuple(out)

    def moves(self, path: str, value: Any) -> tuple[tuple[str, str], ...]:
        """``moves: [{soda: dining_table}, ...]``: objects a person puts on furniture."""
        if value is None:
            return ()
        if not isinstance(value, list):
            self.err(path, f"expected a list of {{object: furniture}}, got {value!r}")
            return ()
        out = []
        for i, m in enumerate(value):
            if not isinstance(m, dict) or len(m) != 1:
                self.err(f"{path}[{i}]", f"expected one {{object: furniture}}, got {m!r}")
                continue
            ((obj, to),) = m.items()
            oid = self.object_id(f"{path}[{i}]", obj)
            fid = self.place_id(f"{path}[{i}].{obj}", to, rooms=False)
            if oid and fid:
                out.append((oid, fid))
        return tuple(out)

    def user(self, path: str, value: Any) -> UserSpec:
        if value is None:
            return UserSpec()
        if not isinstance(value, dict) or len(value) != 1:
            self.err(path, "expected one of {answers: [...]}, {keyed: {label: [...]}}, {truthful: object}")
            return UserSpec()
        kind, spec = next(iter(value.items()))
        if kind not in USER_KINDS:
            hint = difflib.get_close_matches(str(kind), USER_KINDS, n=1)
            self.err(f"{path}.{kind}", "unknown user" + (f" (did you mean '{hint[0]}'?)" if hint
                                                          else f" (expected one of: {', '.join(USER_KINDS)})"))
            return UserSpec()
        if kind == "truthful":
            target = self.object_id(f"{path}.truthful", spec)
            return UserSpec("truthful", target=target)
        if kind == "answers":
            if not isinstance(spec, list) or not all(isinstance(a, str) for a in spec):
                self.err(f"{path}.answers", f"expected a list of answers (text), got {spec!r}")
                return UserSpec()
            return UserSpec("answers", answers=tuple(spec))
        if not isinstance(spec, dict):
            self.err(f"{path}.keyed", f"expected question label -> list of answers, got {spec!r}")
            return UserSpec()
        keyed = {}
        for label, answers in spec.items():
            if label not in LABELS:
                hint = difflib.get_close_matches(str(label), LABELS, n=1)
                self.err(f"{path}.keyed.{label}", "unknown question label"
                         + (f" (did you mean '{hint[0]}'?)" if hint else f" (expected one of: {', '.join(LABELS)})"))
                continue
            if isinstance(answers, str):
                answers = [answers]
            if not isinstance(answers, list) or not all(isinstance(a, str) for a in answers):
                self.err(f"{path}.keyed.{label}", f"expected a list of answers (text), got {answers!r}")
                continue
            keyed[label] = tuple(answers)
        return UserSpec("keyed", keyed=keyed)

    def expectations(self, path: str, value: Any, per_command: bool) -> tuple[Expectation, ...]:
        if value is None:
            return ()
        if not isinstance(value, list):
            self.err(path, "expected a list of expectations")
            return ()
        out = []
        for i, item in enumerate(value):
            sub = f"{path}[{i}]"
            if not isinstance(item, dict):
                self.err(sub, f"expected an expectation such as {{person_has: soda}}, got {item!r}")
                continue
            kinds = [k for k in EXPECT_KINDS if k in item]
            if len(kinds) != 1:
                self.err(sub, f"expected exactly one of {', '.join(EXPECT_KINDS)}")
                continue
            kind = kinds[0]
            e = self.expectation(sub, kind, item, per_command)
            if e is not None:
                out.append(e)
        return tuple(out)

    def expectation(self, path: str, kind: str, item: dict, per_command: bool) -> Expectation | None:
        if kind == "person_has" or kind == "found":
            self.keys(path, item, (kind,))
            oid = self.object_id(f"{path}.{kind}", item[kind])
            return Expectation(kind, path, object=oid) if oid else None
        if kind == "robot_in":
            self.keys(path, item, (kind,))
            rid = self.ref(f"{path}.robot_in", item[kind], [r.id for r in self.world.rooms], "room")
            return Expectation(kind, path, place=rid) if rid else None
        if kind == "object":
            self.keys(path, item, ("object", "on", "in"))
            oid = self.object_id(f"{path}.object", item["object"])
            rel = [r for r in ("on", "in") if r in item]
            if len(rel) != 1:
                self.err(path, "expected 'on: furniture' or 'in: furniture or room'")
                return None
            place = self.place_id(f"{path}.{rel[0]}", item[rel[0]], rooms=rel[0] == "in")
            return Expectation(kind, path, object=oid, place=place, relation=rel[0]) if oid and place else None
        if kind == "believed":
            self.keys(path, item, ("believed", "at"), ("at",))
            oid = self.object_id(f"{path}.believed", item["believed"])
            place = self.place_id(f"{path}.at", item.get("at")) if "at" in item else None
            return Expectation(kind, path, object=oid, place=place) if oid and place else None
        self.keys(path, item, ("fails",))
        if not per_command:
            self.err(f"{path}.fails", "'fails' belongs to a command's expect, not the episode's")
            return None
        if not isinstance(item["fails"], str):
            self.err(f"{path}.fails", f"expected a text the failure message contains, got {item['fails']!r}")
            return None
        return Expectation(kind, path, text=item["fails"])
