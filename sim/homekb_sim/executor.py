"""Runs a plan's subtasks in the simulation, one by one, and reports as it goes.

Each physical action is recorded as an act step of the thesis's count (section 2.4.1)
and announced as progress events (started, finished, failed, seen, said) that a
command stream can forward. When the robot does not see an object where it expected
it, it says so and the dialog goes on with the same user ("Do you know where I can
find it?", as the subject of thesis Table 2.5 asked); the answer is understood by the
reasoner, and the robot goes and looks there. Everything it sees is written back to
the knowledge base as observations.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from homekb.api.questions import User, ask_where_else, join_or
from homekb.api.plan import Subtask
from homekb.api.steps import Exchange, Record
from homekb.world import HW as _HW

from homekb_sim.errors import ActionFailed, OutOfTime
from homekb_sim.reasoner import Observation, Place, PlaceNotUnderstood, Reasoner
from homekb_sim.simulation import Simulation

HW = str(_HW)

#: How often the robot asks "Do you know where I can find it?" for one find.
MAX_WHERE_ELSE = 2


@dataclass(frozen=True)
class Event:
    """Progress: a subtask ``started`` / ``finished`` / ``failed``, objects ``seen``, the
    robot ``said`` something or ``asked`` a question. ``index`` is the subtask's (0-based)."""

    kind: str
    index: int
    action: str
    text: str
    data: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        return {"kind": self.kind, "index": self.index, "action": self.action, "text": self.text,
                **({"data": self.data} if self.data else {})}


@dataclass(frozen=True)
class Done:
    """One subtask as executed: its description, whether it succeeded and how."""

    index: int
    action: str
    description: str
    ok: bool
    detail: str

    def to_json(self) -> dict[str, Any]:
        return {"index": self.index, "action": self.action, "description": self.description,
                "ok": self.ok, "detail": self.detail}


@dataclass
class Execution:
    """The outcome of running a plan."""

    ok: bool = True
    message: str = ""
    done: list[Done] = field(default_factory=list)
    events: list[Event] = field(default_factory=list)
    found: dict[str, str] = field(default_factory=dict)      # what a find asked for -> object id
    beliefs: list[str] = field(default_factory=list)          # what was written to the KB


class Executor:
    """Executes plans in one simulation, talking to one reasoner and one user.

    Each kind of subtask (``homekb.api.plan.SUBTASKS``) is run by the method ``_<kind>``
    below: it acts in the simulation, records its act steps, writes what it saw back as
    observations, and returns what happened in words (or raises ActionFailed)."""

    def __init__(self, sim: Simulation, reasoner: Reasoner, user: User, record: Record,
                 on_event: Callable[[Event], None] | None = None) -> None:
        self.sim = sim
        self.reasoner = reasoner
        self.user = user
        self.record = record
        self.on_event = on_event
        self.result = Execution()
        self._index = -1
        self._action = ""

    # ------------------------------------------------------------------ plumbing

    def emit(self, kind: str, text: str, **data: Any) -> None:
        event = Event(kind, self._index, self._action, text, data)
        self.result.events.append(event)
        if self.on_event is not None:
            self.on_event(event)

    def act(self, text: str) -> None:
        self.record.add("act", text)

    def run(self, plan: list[Subtask]) -> Execution:
        """Run every subtask in order; stop at the first that fails."""
        for i, sub in enumerate(plan):
            self._index, self._action = i, sub.action
            description = sub.describe()
            self.emit("started", description)
            try:
                detail = getattr(self, "_" + sub.action)(sub)
            except OutOfTime as exc:
                self._fail(i, sub, description, str(exc))
                break
            except ActionFailed as exc:
                self._fail(i, sub, description, str(exc))
                break
            self.result.done.append(Done(i, sub.action, description, True, detail))
            self.emit("finished", detail)
        return self.result

    def _fail(self, i: int, sub: Subtask, description: str, why: str) -> None:
        self.result.ok = False
        self.result.message = f"I could not {description[0].lower() + description[1:]}: {why}"
        self.result.done.append(Done(i, sub.action, description, False, why))
        self.emit("failed", why)

    # ------------------------------------------------------------------ the subtasks

    def _move_to(self, sub: Subtask) -> str:
        target = _local(sub.target.iri) if sub.target else None
        label = sub.target.label if sub.target else "there"
        if sub.room is not None and sub.target is not None and sub.room.iri != sub.target.iri:
            label += f" in the {sub.room.label}"
        try:
            if target in self.sim.house.furniture:
                moved = self.sim.go_to_furniture(target)
            elif target == "person":
                moved = self.sim.go_to_person()
            elif target in {r.id for r in self.sim.world.rooms}:
                moved = self.sim.go_to_room(target)
            elif sub.x is not None and sub.y is not None:
                moved = self.sim.go_to_point(sub.x, sub.y, f"the {label}")
            else:
                raise ActionFailed(f"I do not know where the {label} is")
        except ActionFailed as exc:
            self.act(f"Move to the {label}: failed, {exc}")
            raise ActionFailed(f"I cannot reach the {label}: {exc}") from None
        text = _arrived(label, moved)
        self.act(text)
        return text.split(": ", 1)[1]

    def _find(self, sub: Subtask) -> str:
        assert sub.obj is not None
        wanted = self.reasoner.members(sub.obj.iri)
        about = self._about(sub, wanted)
        ids = {_local(i) for i in wanted if _local(i) in self.sim.house.objects}
        place = _local(sub.target.iri) if sub.target else None
        looked: list[str] = []
        if place in self.sim.house.furniture:
            hit = self._look(place, ids, move=not self.sim.near(place))
            looked.append(place)
            if hit:
                return self._found(sub, hit, place)
            where = f"{self._relation(place)} the {sub.target.label}"
        elif place in {r.id for r in self.sim.world.rooms}:
            hit, place = self._search_room(place, sub.target.label, ids, looked)
            if hit:
                return self._found(sub, hit, place)
            where = f"in the {sub.target.label}"
        else:
            where = "where I looked"
        for alt in sub.fallback:  # not where the user said: where the KB believed, before asking
            aid = _local(alt.iri)
            if aid in self.sim.house.furniture and aid not in looked:
                self.emit("said", f"I do not see {about} {where}; I'll look at the {alt.label}, "
                                  "where I thought it was.")
                looked.append(aid)
                hit = self._look(aid, ids, move=True)
                if hit:
                    return self._found(sub, hit, aid)
                where = f"{self._relation(aid)} the {alt.label}"
        for _ in range(MAX_WHERE_ELSE):
            candidates = self._where_else(about, where)
            for cand in candidates:
                cid = _local(cand.iri)
                if cand.is_room:
                    hit, found_at = self._search_room(cid, cand.label, ids, looked)
                    if hit:
                        return self._found(sub, hit, found_at)
                    where = f"in the {cand.label}"
                elif cid in self.sim.house.furniture and cid not in looked:
                    looked.append(cid)
                    hit = self._look(cid, ids, move=True)
                    if hit:
                        return self._found(sub, hit, cid)
                    where = f"{self._relation(cid)} the {cand.label}"
        raise ActionFailed(f"I did not find {about}")

    def _grasp(self, sub: Subtask) -> str:
        oid = self._object_id(sub)
        label = self.sim.world.get(oid).label
        try:
            text = self.sim.grasp(oid)
        except ActionFailed as exc:
            self.act(f"Grasp the {label}: failed, {exc}")
            raise
        self.act(f"Grasp the {label}: {text}")
        return text

    def _place(self, sub: Subtask) -> str:
        oid = self._object_id(sub)
        target = _local(sub.target.iri) if sub.target else None
        if target not in self.sim.house.furniture:
            raise ActionFailed(f"I can only put things on furniture, not on the {sub.target.label}")
        label = self.sim.world.get(oid).label
        try:
            text = self.sim.place_on(target)
        except ActionFailed as exc:
            self.act(f"Place the {label} on the {sub.target.label}: failed, {exc}")
            raise
        self.act(f"Place the {label} on the {sub.target.label}: {text}")
        support = self.sim.support(oid)
        self._believe([Observation(HW + oid, HW + support.holder, support.relation)])
        return text

    def _hand_over(self, sub: Subtask) -> str:
        oid = self._object_id(sub)
        text = self.sim.hand_over()
        self.act(f"Hand the {self.sim.world.get(oid).label} over: {text}")
        self._believe([Observation(HW + oid, None)])
        return text

    # ------------------------------------------------------------------ looking

    def _look(self, furniture_id: str, wanted: set[str], move: bool) -> str | None:
        """Go to (if ``move``) and look at a piece of furniture; the wanted object seen, if any."""
        label = self.sim.world.get(furniture_id).label
        if move:
            try:
                moved = self.sim.go_to_furniture(furniture_id)
            except ActionFailed as exc:
                self.act(f"Move to the {label}: failed, {exc}")
                return None
            self.act(_arrived(label, moved))
        view = self.sim.look_at(furniture_id)
        seen = view.seen
        here = [o for o in seen if self.sim.support(o).holder == furniture_id]
        farther = [o for o in seen if o not in here]
        text = f"Look at the {label}: " + (f"I see {_and(self.sim, here)}" if here else "nothing I know is there")
        if farther:
            text += f" (farther away: {_and(self.sim, farther)})"
        self.act(text)
        self.emit("seen", f"at the {label}: " + (", ".join(here) or "nothing"),
                  furniture=furniture_id, objects=here, farther=farther)
        observations = []
        for oid in seen:
            s = self.sim.support(oid)
            if s.holder in self.sim.house.furniture:
                observations.append(Observation(HW + oid, HW + s.holder, s.relation))
            elif s.holder == "floor" and s.room:
                observations.append(Observation(HW + oid, HW + s.room, "room"))
        self._believe(observations)
        hits = [o for o in here if o in wanted]
        if not hits:
            return None
        return max(hits, key=lambda o: view.pixels[o])

    def _search_room(self, room_id: str, label: str, wanted: set[str],
                     looked: list[str]) -> tuple[str | None, str | None]:
        """Look at the room's furniture, nearest first, until the object is seen."""
        furniture = self.reasoner.furniture_in(HW + room_id)
        self.record.add("check", f"Check the furniture in the {label}: "
                        + (join_or([f"the {f.label}" for f in furniture]).replace(" or ", " and ") or "none"))
        pose = self.sim.robot.pose()
        ids = [_local(f.iri) for f in furniture if _local(f.iri) in self.sim.house.furniture]
        ids.sort(key=lambda f: math.hypot(self.sim.world.get(f).pose[0] - pose.x,
                                          self.sim.world.get(f).pose[1] - pose.y))
        for fid in ids:
            if fid in looked:
                continue
            looked.append(fid)
            hit = self._look(fid, wanted, move=True)
            if hit:
                return hit, fid
        return None, None

    def _where_else(self, about: str, where: str) -> list[Place]:
        """Say what was not seen, ask the user where else, and understand the answer."""
        said = f"I do not see {about} {where}."
        self.emit("said", said)
        question = ask_where_else(about, said)
        self.emit("asked", question.text)
        answer = self.user.answer(question)
        self.record.transcript.append(Exchange(question.label, question.text, answer))
        self.record.add("ask", f'Ask "{question.text}" Answer: "{answer}"' if answer is not None
                        else f'Ask "{question.text}" (no answer)')
        if answer is None:
            raise ActionFailed(f"I did not find {about}, and nobody told me where it is")
        try:
            places = self.reasoner.resolve_place(answer)
        except PlaceNotUnderstood as exc:
            raise ActionFailed(f"I did not find {about}: {exc}") from None
        return places

    def _found(self, sub: Subtask, object_id: str, furniture_id: str | None) -> str:
        self.result.found[sub.obj.iri] = object_id
        label = self.sim.world.get(object_id).label
        where = f" {self._relation(furniture_id)} the {self.sim.world.get(furniture_id).label}" \
            if furniture_id else ""
        return f"I found the {label}{where}"

    # ------------------------------------------------------------------ helpers

    def _believe(self, observations: list[Observation]) -> None:
        for change in self.reasoner.observe(observations):
            name = _label(self.sim, change.object)
            obj, be = f"the {name}", "are" if name.endswith("s") and not name.endswith("ss") else "is"
            if change.stated:
                text = f"{obj} {be} at the {_label(self.sim, change.stated)}"
            else:
                text = f"{obj} {be} no longer at " + ", ".join(f"the {_label(self.sim, f)}" for f in change.forgot)
            if change.stated and change.forgot:
                text += " (not at " + ", ".join(f"the {_label(self.sim, f)}" for f in change.forgot) + ")"
            self.result.beliefs.append(text)
            self.emit("observed", text)

    def _object_id(self, sub: Subtask) -> str:
        assert sub.obj is not None
        if sub.obj.iri in self.result.found:
            return self.result.found[sub.obj.iri]
        oid = _local(sub.obj.iri)
        if oid in self.sim.house.objects:
            return oid
        raise ActionFailed(f"I have not found the {sub.obj.label} yet")

    def _relation(self, furniture_id: str) -> str:
        piece = self.sim.layout.piece(furniture_id)
        return "in" if piece.open_side and any(s.relation == "in" for s in piece.surfaces) else "on"

    def _about(self, sub: Subtask, wanted: frozenset[str]) -> str:
        label = sub.obj.label
        if wanted == {sub.obj.iri}:
            return f"the {label}"
        return f"{'an' if label[:1] in 'aeiou' else 'a'} {label}"


def _local(iri: str) -> str:
    return iri[len(HW):] if iri.startswith(HW) else iri


def _arrived(label: str, moved) -> str:
    if moved.distance < 0.05:
        return f"Move to the {label}: I am already there"
    return f"Move to the {label}: arrived after {moved.distance:.1f} m ({moved.seconds:.1f} s)"


def _and(sim: Simulation, ids: list[str]) -> str:
    return join_or([f"the {sim.world.get(o).label}" for o in ids]).replace(" or ", " and ")


def _label(sim: Simulation, iri: str) -> str:
    try:
        return sim.world.get(_local(iri)).label
    except KeyError:
        return _local(iri)
