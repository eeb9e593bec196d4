"""Command refinement: from goals with unclear objects and places to one object, one place.

The searches every action class's refinement (``homekb.dialog.actions``) is built on:
which object is meant and where it is (``locate``, thesis Algorithm 5 lines 1-24), and
which place a destination is (``choose_place``). The KB is asked first (check: stated
and observed facts; infer: default places from class axioms), the user only when the
KB cannot decide. The cases after Algorithm 5 are covered: a unique object and place;
several objects (one or several places); no object matching the whole description,
then an alternative place from the KB; several alternative places. The questions
come from their types' modules (``homekb.api.questions``).

Which question to ask is a policy. ``fixed`` follows the thesis's order (class,
then general_pos / options_pos / specific_pos). ``best`` asks the question that
splits the remaining hypotheses best (fewest expected left), closed questions
before open ones, so it needs fewer questions on average (bench/bench_dialog.py).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from homekb.api.questions.english import be, it, there_is_no, was
from homekb.api.questions import (Question, User, aspect, class_, general_pos, join_or, numbered, options_pos,
                                  restate, specific_pos)
import dataclasses

from homekb.lang.answers import Answer, AnswerSyntaxError, parse_answer
from homekb.lang.phrases import NounPhrase
from homekb.lang.grounding import Grounder, GroundingError, plural
from homekb.api.goals import Referent
from homekb.api.types import Entity
from homekb.kb.knowledge import KnowledgeBase
from homekb.dialog.memory_plans import settle
from homekb.api.steps import Exchange, Record

MAX_REASKS = 2
MAX_QUESTIONS = 8
POLICIES = ("best", "fixed")


class TaskFailed(Exception):
    """The robot cannot complete the task; the message says why, for the user."""


@dataclass(frozen=True)
class Hyp:
    """One hypothesis about the target: this object, at this place (or unknown), in this room."""

    obj: Entity
    place: Entity | None
    room: Entity | None
    how: str  # known | default | told | named (a room the command named: search it) | unknown


@dataclass
class Refiner:
    """Runs the refinement algorithms against one KB and one user, recording every step."""

    kb: KnowledgeBase
    user: User
    record: Record
    policy: str = "best"
    grounder: Grounder = None  # type: ignore[assignment]

    #: what one command has settled, for its later clauses: the phrases resolved (members
    #: -> hypothesis), the answers given (question text -> answer), the places to look
    #: after the one the user named (object -> the KB's places)
    memory: dict[frozenset[str], Hyp] = field(default_factory=dict)
    answered: dict[str, str] = field(default_factory=dict)
    fallbacks: dict[str, tuple[Entity, ...]] = field(default_factory=dict)
    #: "the other one" after a plan: the (object, place) pairs that plan chose, not meant
    excluded: frozenset[tuple[str, str]] = frozenset()

    def __post_init__(self) -> None:
        if self.policy not in POLICIES:
            raise ValueError(f"policy must be one of {POLICIES}")
        if self.grounder is None:
            self.grounder = Grounder(self.kb)

    def remembered(self, ref: Referent) -> Hyp | None:
        """The hypothesis an earlier clause of this command settled for the same phrase."""
        return self.memory.get(_key(ref))

    def remember(self, ref: Referent, hyp: Hyp) -> None:
        """Settle ``ref`` as ``hyp`` before the search: what an earlier sentence of the
        conversation found out ("Find the book" / "the bedroom one" / "Bring it to me")."""
        self.memory[_key(ref)] = hyp

    def fallback_for(self, hyp: Hyp) -> tuple[Entity, ...]:
        """Where to look when the object is not where the user said: the KB's places."""
        return self.fallbacks.get(hyp.obj.iri, ())

    # ------------------------------------------------------------------ object search

    def locate(self, ref: Referent, source: Referent | None = None,
               here: Entity | None = None) -> Hyp:
        """Which individual ``ref`` means and where it is (thesis Algorithm 5, lines 1-24).
        ``here`` is the room an earlier clause went to: places there come first."""
        about = ref.describe()
        if not ref.members:
            raise TaskFailed(f"I cannot complete the task: {there_is_no(ref.words)} in this house.")
        if ref.kind == "class":
            self.record.add("check", f"Check which objects are {plural(ref.words)}: "
                            + _labels(ref.members))
        else:
            self.record.add("check", f"Check that the {ref.words} {be(ref.words)} in the KB: {ref.entity.label}")
        hyps = self._hypotheses(ref)
        if self.excluded:
            hyps = self._not_the_one_before(hyps, ref)
        if source is not None:
            hyps = self._restrict_to_source(hyps, ref, source)
        elif here is not None:
            local = [h for h in hyps if h.room is not None and h.room.iri == here.iri]
            if local and len(local) < len(hyps):
                self.record.add("infer", f"I am in the {here.label}: look here first, at "
                                + _places(local))
                hyps = local
            elif not local and all(h.how in ("default", "unknown") for h in hyps):
                # "Go to the bedroom and find my keys": nothing seen or told elsewhere, so
                # the room the user sent me to is searched before anything is asked; the
                # usual places, if any, are where to look after it.
                self.record.add("infer", f"No sighting of {about}: I am in the "
                                f"{here.label}, so I search it first")
                for obj in _unique_objs(hyps):
                    places = tuple(dict.fromkeys(h.place for h in hyps
                                                 if h.obj.iri == obj.iri and h.place is not None))
                    if places:
                        self.fallbacks[obj.iri] = places
                hyps = _dedupe([Hyp(h.obj, None, here, "named") for h in hyps])
        hyp = self._disambiguate(hyps, about, ref)
        self.memory[_key(ref)] = hyp
        return hyp

    def _not_the_one_before(self, hyps: list[Hyp], ref: Referent) -> list[Hyp]:
        """ "The other one": all but what the plan before chose (its object at its place);
        of two options, the remaining one. Nothing else left: there is no other one."""
        def chosen(h: Hyp) -> bool:
            where = {e.iri for e in (h.place, h.room) if e is not None} | {""}
            return any((h.obj.iri, w) in self.excluded for w in where) or \
                (h.place is None and any(o == h.obj.iri for o, _w in self.excluded))
        rest = [h for h in hyps if not chosen(h)]
        if not rest:
            raise TaskFailed(f"I know of no other {ref.words}: I chose "
                             f"{_places([h for h in hyps if chosen(h)]).replace('nowhere', 'it')} already.")
        self.record.add("infer", f"Not the one I chose before: {_places([h for h in hyps if chosen(h)])}; "
                        f"the other {'one' if len(rest) == 1 else 'ones'}: {_places(rest)}")
        return rest

    def _hypotheses(self, ref: Referent) -> list[Hyp]:
        hyps: list[Hyp] = []
        known_any, default_any = [], []
        facts = self.grounder.facts
        facts.prefetch(ref.members)
        # the places every member is known at, in one call (not one per member)
        facts.prefetch([p for obj in ref.members for p in facts.of(obj).known])
        for obj in ref.members:
            f = facts.of(obj)
            if f.known:
                places, after = settle(self, obj, f)   # memory: a claim against a sighting asks
                facts.prefetch(places)
                for place in places:
                    hyps.append(Hyp(obj, place, self._room(place), "known"))
                if after and obj.iri not in self.fallbacks:
                    self.fallbacks[obj.iri] = after
                known_any.append(obj)
            elif f.defaults:
                for place, room in f.defaults:
                    hyps.append(Hyp(obj, place, room, "default"))
                default_any.append(obj)
            else:
                hyps.append(Hyp(obj, None, None, "unknown"))
        if known_any:
            self.record.add("check", "Check where " + _labels(known_any) + " " +
                            (be(known_any[0].label) if len(known_any) == 1 else "are") + ": "
                            + _places([h for h in hyps if h.how == "known"]))
        if default_any:
            self.record.add("infer", "Infer where " + _labels(default_any) + " usually "
                            + (be(default_any[0].label) if len(default_any) == 1 else "are") + ": "
                            + _places([h for h in hyps if h.how == "default"]))
        unknown = [h.obj for h in hyps if h.how == "unknown"]
        if unknown:
            self.record.add("infer", "No known or usual place for " + _labels(unknown))
        # every place a hypothesis names, in one call: the plan moves to one of them and the
        # questions name their rooms (one call each, else)
        facts.prefetch([h.place for h in hyps if h.place is not None])
        return hyps

    def _restrict_to_source(self, hyps: list[Hyp], ref: Referent, source: Referent) -> list[Hyp]:
        places = {p.iri for p in source.members}
        is_room = all(self._is_room(p) for p in source.members)
        matching = [h for h in hyps if h.place is not None and
                    (h.place.iri in places or (h.room is not None and h.room.iri in places))]
        unknown = [h for h in hyps if h.place is None]
        where = source.describe()
        if matching:
            self.record.add("infer", f"Keep the places {('in' if is_room else 'at')} {where}: "
                            + _places(matching))
            return matching
        if unknown:
            # The user says where it is: believe them.
            told = self._at_source(unknown, source, is_room)
            self.record.add("infer", f"Take the user's word: {ref.describe()} {be(ref.words)} {_prep(is_room)} {where}")
            return told
        # The KB believes it is elsewhere, but the user's word is fresher than a default
        # place and often than an old sighting: look where the user said first; the KB's
        # places (Algorithm 5 line 16's alternatives) are where to look after that.
        self.record.add("check", f"No {ref.words} {be(ref.words)} {_prep(is_room)} {where} by what I know")
        objs = _unique_objs(hyps)
        if not is_room and source.unique and not any(self._fits(o, source.members[0]) for o in objs):
            # The named place cannot hold it at all: the alternative places stay first.
            self.record.add("infer", f"The {source.members[0].label} cannot hold {ref.describe()}: look for "
                            "alternative places: " + _places(hyps))
            return hyps
        beliefs = _places(hyps)
        prep = "in" if is_room else "on"
        said = source.entity.label if source.unique else source.words
        if len(objs) == 1:
            self.record.add("infer", f'Say "I thought the {objs[0].label} {was(objs[0].label)} {self._on(hyps)}; '
                            f"I'll look {prep} the {said} first\"")
        else:
            self.record.add("infer", f'Say "I thought the {plural(ref.words)} were {self._on(hyps)}; '
                            f"I'll look {prep} the {said} first\"")
        self.record.add("infer", f"If {ref.describe()} {be(ref.words)} not there, look at {beliefs}")
        for obj in objs:
            self.fallbacks[obj.iri] = tuple(dict.fromkeys(
                h.place for h in hyps if h.obj.iri == obj.iri and h.place is not None))
        return self._at_source(hyps, source, is_room, room_how="named")

    def _fits(self, obj: Entity, place: Entity) -> bool:
        """Whether ``obj``'s footprint fits on ``place``'s (either way round); true when a
        size is not known (a class of objects, a size the world file leaves out)."""
        obj_size, place_size = self._footprint(obj), self._footprint(place)
        if obj_size is None or place_size is None:
            return True
        (ow, od), (pw, pd) = obj_size, place_size
        return (ow <= pw and od <= pd) or (ow <= pd and od <= pw)

    def _footprint(self, e: Entity) -> tuple[float, float] | None:
        rows = self.kb.query(f"triple(<{e.iri}>, home:width, W), triple(<{e.iri}>, home:depth, D)").rows
        try:
            return (float(rows[0][0].value), float(rows[0][1].value)) if rows else None
        except (AttributeError, ValueError):
            return None

    def _on(self, hyps: list[Hyp]) -> str:
        """Where the KB believes: "on the storage table", "in the fridge", "in the kitchen"."""
        parts = []
        labels = [p.label for p in _unique_places(hyps)]
        for h in hyps:
            if h.place is not None and not self._is_room(h.place):
                inside = h.how == "known" and self.kb.query(
                    f"triple(<{h.obj.iri}>, home:isInside, <{h.place.iri}>)").rows
                same_name = labels.count(h.place.label) > 1 and h.room is not None
                parts.append(f"{'in' if inside else 'on'} the {h.place.label}"
                             + (f" in the {h.room.label}" if same_name else ""))
            elif h.place is not None or h.room is not None:
                parts.append(f"in the {(h.place or h.room).label}")
        return join_or(list(dict.fromkeys(parts))) or "somewhere else"

    def _at_source(self, hyps: list[Hyp], source: Referent, is_room: bool,
                   room_how: str = "told") -> list[Hyp]:
        """The objects of ``hyps`` where the user said they are. A room is searched whole
        (``room_how`` "named") when the KB believed them elsewhere; for things of no known
        place the thesis's follow-up asks which furniture in it ("told")."""
        told: list[Hyp] = []
        for h in _dedupe([Hyp(h.obj, None, None, "told") for h in hyps]):
            if is_room:
                told.append(Hyp(h.obj, None, source.members[0] if source.unique else None,
                                room_how if source.unique else "told"))
            elif source.unique:
                told.append(Hyp(h.obj, source.members[0], self._room(source.members[0]), "told"))
            else:
                told.extend(Hyp(h.obj, p, self._room(p), "told") for p in source.members)
        return told

    # ------------------------------------------------------------------ dialog

    def _disambiguate(self, hyps: list[Hyp], about: str, ref: Referent) -> Hyp:
        asked = 0
        while True:
            hyps = _dedupe(hyps)
            objs = _unique_objs(hyps)
            if len(hyps) == 1 and hyps[0].place is not None:
                return hyps[0]
            if hyps and all(h.how == "named" and h.place is None and h.room is not None for h in hyps) \
                    and len({h.room.iri for h in hyps}) == 1:
                # "find my keys in the bedroom": search the room the user named first.
                room = hyps[0].room
                obj = objs[0] if len(objs) == 1 else ref.entity
                self.record.add("infer", f"Search the {room.label} for {about}")
                return Hyp(obj, None, room, "named")
            places = _unique_places(hyps)
            # The thesis's Algorithm 5 always asks which object when there are several;
            # the best-split policy knows that for "a toy" any one will do.
            indefinite = ref.kind == "class" and not ref.definite and self.policy == "best"
            if indefinite and len(objs) > 1 and all(h.place is None for h in hyps) and \
                    len({h.room.iri if h.room else None for h in hyps}) == 1:
                # "a toy in the living room": which toy does not matter, only where one is.
                hyps = [Hyp(ref.entity, None, hyps[0].room, hyps[0].how)]
                continue
            if (indefinite and len(places) == 1
                    and all(h.place is not None for h in hyps)):
                # "a book": any of them will do, and they are all at one place.
                self.record.add("infer", f"Any {ref.words} will do: all of them are at "
                                + _places(hyps[:1]))
                return Hyp(objs[0] if len(objs) == 1 else ref.entity, places[0], hyps[0].room, hyps[0].how)
            if asked >= MAX_QUESTIONS:
                raise TaskFailed(f"I cannot complete the task: after {asked} questions I still "
                                 f"do not know which {ref.words} or where {it(ref.words)} {be(ref.words)}.")
            about_now = f"the {objs[0].label}" if len(objs) == 1 else about
            question = self._choose_question(hyps, ref, about_now)
            hyps = self._ask_and_apply(question, hyps, ref, about_now)
            asked += 1

    def _choose_question(self, hyps: list[Hyp], ref: Referent, about: str) -> Question:
        objs = _unique_objs(hyps)
        placed = [h for h in hyps if h.place is not None]
        options: list[tuple[float, int, Question]] = []
        n = len(hyps)
        if len(objs) > 1:
            q = class_.ask(ref.words if ref.kind == "class" else ref.entity.label)
            # A name splits only what the user can tell apart by name.
            options.append((_split(hyps, lambda h: h.obj.label.lower()), 0, q))
            colours = {o.iri: self._colour(o) for o in objs}
            if len({c for c in colours.values()}) > 1 and all(colours.values()):
                q = aspect.ask("colour", about)
                options.append((_split(hyps, lambda h: colours[h.obj.iri]), 1, q))
        if placed and len(placed) == n:
            places = _unique_places(hyps)
            if 1 < len(places) <= 4:
                q = options_pos.ask([(p.label, self._room_label(p)) for p in places], about)
                options.append((_split(hyps, lambda h: h.place.iri), 2, q))
            elif len(places) > 4:
                options.append((1.5, 4, general_pos.ask(about)))
        elif not placed:
            rooms = {h.room.iri for h in hyps if h.room is not None}
            if len(rooms) == 1 and all(h.room is not None for h in hyps):
                room = hyps[0].room
                q = specific_pos.ask(about, room.label)
                options.append((1.2, 3, q))
            else:
                options.append((1.5, 4, general_pos.ask(about)))
        else:  # some placed, some not
            options.append((1.5, 4, general_pos.ask(about)))
        if self.policy == "fixed":
            return self._thesis_order(hyps, ref, about, options)
        options.sort(key=lambda o: (o[0], o[1]))
        return options[0][2]

    def _thesis_order(self, hyps, ref, about, options) -> Question:
        """The thesis's fixed order: the class first; then for the place, an open question
        when several places remain (Algorithm 5 line 13), specific_pos within a room."""
        objs = _unique_objs(hyps)
        if len(objs) > 1:
            return class_.ask(ref.words if ref.kind == "class" else ref.entity.label)
        rooms = {h.room.iri for h in hyps if h.room is not None}
        if all(h.place is None for h in hyps) and len(rooms) == 1 and all(h.room for h in hyps):
            return specific_pos.ask(about, hyps[0].room.label)
        places = _unique_places(hyps)
        if len(places) == 2 and len({p.label for p in places}) == 1 and ref.kind == "class" \
                and not any(h.how == "known" for h in hyps):
            return options_pos.ask([(p.label, self._room_label(p)) for p in places], about)
        return general_pos.ask(about)

    def _ask_and_apply(self, question: Question, hyps: list[Hyp], ref: Referent, about: str) -> list[Hyp]:
        current = question
        for attempt in range(MAX_REASKS + 1):
            if current.text in self.answered:  # asked before in this command: the answer holds
                text = self.answered.pop(current.text)
                self.record.add("check", f'I asked "{current.text}" already: "{text}"')
            else:
                text = self.user.answer(current)
                self.record.transcript.append(Exchange(current.label, current.text, text))
                self.record.add("ask", f'Ask "{current.text}" Answer: "{text}"' if text is not None
                                else f'Ask "{current.text}" (no answer)')
            if text is None:
                raise TaskFailed(f"I cannot complete the task: I asked \"{current.text}\" "
                                 "and got no answer.")
            try:
                answer = parse_answer(text, expects=current.expects)
                new = self._apply(current, answer, hyps, ref, about)
                if _dedupe(new) == _dedupe(hyps):   # the same question would come again
                    raise _NoFit("that does not narrow it down")
            except (AnswerSyntaxError, GroundingError, _NoFit) as exc:
                if attempt == MAX_REASKS:
                    raise TaskFailed(f"I cannot complete the task: I could not understand "
                                     f"{_wanted(question)} ({exc}).") from None
                current = self._restructure(current, hyps, about)
                continue
            self.answered[current.text] = text
            return new
        raise AssertionError("unreachable")

    def _apply(self, q: Question, a: Answer, hyps: list[Hyp], ref: Referent, about: str) -> list[Hyp]:
        if a.negated:  # "not the bedroom one", "not in the kitchen": all but those
            meant = _dedupe(self._apply(q, dataclasses.replace(a, negated=False, polarity=None),
                                        hyps, ref, about))
            rest = [h for h in hyps if h not in meant]
            if not rest:
                raise _NoFit("that leaves nothing")
            return rest
        if a.kind == "other":
            raise _NoFit("you did not say which one you mean")
        if a.kind == "neither" and q.options and q.label in ("options_pos", "class"):
            # None of the offered: ask openly where it is (a different question).
            offered = {h.place.iri for h in hyps if h.place is not None}
            self.record.add("infer", f"Not at {_places(hyps)}: I need to ask where {about} {be(about)}")
            return _dedupe([Hyp(h.obj, None, None, "unknown") for h in hyps
                            if h.place is None or h.place.iri in offered]) if q.label == "options_pos" \
                else self._neither_thing(hyps)
        if a.kind == "unknown":
            placed = [h for h in hyps if h.place is not None]
            if q.label in ("general_pos", "options_pos", "specific_pos", "where_else") and placed:
                first = placed[0]
                self.record.add("infer", f"Nobody knows: try {_places([first])} first")
                return [first]
            raise _NoFit("the user does not know either")
        if a.kind == "any":
            first = hyps[0]
            self.record.add("infer", f"Any will do: choose the {first.obj.label}")
            return [h for h in hyps if h.obj.iri == first.obj.iri]
        if a.kind == "ordinal" and q.options:
            i = len(q.options) - 1 if int(a.value) == -1 else int(a.value) - 1
            if not 0 <= i < len(q.options):
                raise _NoFit(f"there is no option {a.value}")
            return self._apply(q, parse_answer(q.options[i], expects=q.expects), hyps, ref, about)
        if a.kind == "property" or (a.kind == "thing" and a.value and a.phrase is None):
            colour = (a.value or "").lower()
            kept = [h for h in hyps if colour in self._colour(h.obj)]
            if not kept:
                # "the bedroom one", "the kitchen one": the words name a place
                return self._one_by_words(colour, q, hyps, ref, about)
            return kept
        if a.kind in ("yes", "no", "neither"):
            raise _NoFit(f"'{a.text}' does not answer it")
        if a.phrase is None:
            raise _NoFit("no object or place in the answer")
        if a.kind == "thing" and q.expects == "thing":
            try:
                return self._apply_thing(a, hyps)
            except GroundingError:
                colour = a.phrase.text  # "blue" to "Which cup do you want?"
                kept = [h for h in hyps if colour in self._colour(h.obj)]
                if not kept:
                    raise
                return kept
        try:
            return self._apply_place(a, hyps, q, about, ref)
        except GroundingError:
            if a.preposition is not None or len(_unique_objs(hyps)) < 2:
                raise
            return self._apply_thing(a, hyps)  # "the novel" to "Is it on the shelf ...?"

    def _one_by_words(self, words: str, q: Question, hyps: list[Hyp], ref: Referent, about: str) -> list[Hyp]:
        """ "the bedroom one": the one at the place (or of the name) the words say."""
        phrase = NounPhrase(words, "the")
        try:
            return self._apply_place(Answer("place", phrase, None, None, words), hyps, q, about, ref)
        except (GroundingError, _NoFit):
            pass
        try:
            return self._apply_thing(Answer("thing", phrase, None, None, words), hyps)
        except GroundingError:
            raise _NoFit(f"nothing here is {words}") from None

    def _neither_thing(self, hyps: list[Hyp]) -> list[Hyp]:
        raise _NoFit("none of them is the one you want")

    def _apply_thing(self, a: Answer, hyps: list[Hyp]) -> list[Hyp]:
        said = self.grounder.ground(a.phrase, "object")
        wanted = {m.iri for m in said.members}
        kept = [h for h in hyps if h.obj.iri in wanted]
        if not kept:
            raise _NoFit(f"the {said.words} {be(said.words)} not one of them")
        if a.value:  # "the red one"
            kept = [h for h in kept if a.value.lower() in self._colour(h.obj)] or kept
        return kept

    def _apply_place(self, a: Answer, hyps: list[Hyp], q: Question, about: str,
                     ref: Referent) -> list[Hyp]:
        where = self.grounder.ground(a.phrase, "location")
        rooms = [m for m in where.members if self._is_room(m)]
        furniture = [m for m in where.members if not self._is_room(m)]
        objs = _unique_objs(hyps)
        known_rooms = {h.room.iri for h in hyps if h.room is not None and h.place is None}
        if furniture and known_rooms:  # "on the table", after "in the lobby"
            furniture = [f for f in furniture if (self._room(f) or f).iri in known_rooms] or furniture
        indefinite = ref.kind == "class" and not ref.definite
        if furniture:
            ids = {f.iri for f in furniture}
            kept = [h for h in hyps if h.place is not None and h.place.iri in ids]
            if kept:
                return kept
            if len(objs) == 1 or indefinite:  # the user knows better than the KB
                obj = objs[0] if len(objs) == 1 else ref.entity
                return [Hyp(obj, f, self._room(f), "told") for f in furniture]
            raise _NoFit(f"none of them is on the {where.words}")
        if rooms:
            ids = {r.iri for r in rooms}
            kept = [h for h in hyps if h.room is not None and h.room.iri in ids]
            if kept:
                return kept
            if (len(objs) == 1 or indefinite) and len(rooms) == 1:
                # A room where a furniture is needed: the follow-up asks which furniture.
                self.record.add("infer", f"{about} {be(about)} in the {rooms[0].label}: "
                                "I still need the piece of furniture")
                return [Hyp(objs[0] if len(objs) == 1 else ref.entity, None, rooms[0], "told")]
            raise _NoFit(f"none of them is in the {where.words}")
        raise _NoFit("that is not a place")

    def _restructure(self, q: Question, hyps: list[Hyp], about: str) -> Question:
        """The question again, with the options spelled out; by number when they were
        spelled out already (the follow-up never repeats the question that failed)."""
        new = self._spelled_out(q, hyps, about)
        if new.text == q.text or (new.options and new.options == q.options):
            if not new.options:
                return restate(q)
            # numbered, or numbered again in other words when the failed one was numbered
            return numbered(dataclasses.replace(new, text=q.text) if q.options == new.options else new)
        return new

    def _spelled_out(self, q: Question, hyps: list[Hyp], about: str) -> Question:
        if q.label == "class":
            return class_.ask(q.about, [o.label for o in _unique_objs(hyps)])
        if q.label == "aspect":
            return aspect.ask("colour", about, sorted({c for h in hyps for c in self._colour(h.obj)}))
        room = next((h.room for h in hyps if h.room is not None and h.place is None), None)
        if room is not None:
            return specific_pos.ask(about, room.label, [f.label for f in self.furniture_in(room)])
        places = _unique_places(hyps)
        if places:
            return options_pos.ask([(p.label, self._room_label(p)) for p in places], about)
        return restate(q)

    # ------------------------------------------------------------------ places

    def choose_place(self, ref: Referent, what: str) -> Entity:
        """One furniture or room for ``ref`` (a destination); asks when several fit."""
        if not ref.members:
            raise TaskFailed(f"I cannot complete the task: {there_is_no(ref.words)} in this house.")
        if ref.unique:
            self.record.add("check", f"Check {what}: the {ref.members[0].label}"
                            + self._in_room(ref.members[0]))
            return ref.members[0]
        self.record.add("check", f"Check which are {plural(ref.words)}: " + _labels(ref.members))
        self.grounder.facts.prefetch(ref.members)
        hyps = [Hyp(m, m, self._room(m), "known") for m in ref.members]
        return self._disambiguate_places(hyps, ref, what)

    def _disambiguate_places(self, hyps: list[Hyp], ref: Referent, what: str) -> Entity:
        rooms = [h.room for h in hyps]
        one_name = len({h.obj.label for h in hyps}) == 1  # "the shelf": told apart by room
        if one_name and len({r.iri for r in rooms if r}) == len(hyps):
            q = options_pos.ask_which_place(ref.words, [r.label for r in rooms], ref.describe())
        else:
            q = class_.ask_which_place(ref.words, [h.obj.label for h in hyps])
        kept = self._ask_and_apply(q, hyps, ref, ref.describe())
        kept = _dedupe(kept)
        if len(kept) != 1:
            return self._disambiguate_places(kept, ref, what)
        return kept[0].obj

    def furniture_in(self, room: Entity) -> list[Entity]:
        return list(self.kb.ask(f"Furniture and (locatedIn value <{room.iri}>)").results)

    def _room(self, place: Entity) -> Entity | None:
        f = self.grounder.facts.of(place)
        return place if f.is_room else f.room

    def _room_label(self, place: Entity) -> str:
        room = self._room(place)
        return room.label if room else "house"

    def _in_room(self, place: Entity) -> str:
        room = self._room(place)
        return f" in the {room.label}" if room and room.iri != place.iri else ""

    def _is_room(self, e: Entity) -> bool:
        return self.grounder.facts.of(e).is_room

    def _colour(self, obj: Entity) -> tuple[str, ...]:
        return self.grounder.facts.of(obj).colours


class _NoFit(Exception):
    """An answer that does not fit the question."""


def _split(hyps: list[Hyp], key: Callable[[Hyp], object]) -> float:
    """Expected hypotheses left after the answer (sum of squared part sizes over total)."""
    parts: dict[object, int] = {}
    for h in hyps:
        parts[key(h)] = parts.get(key(h), 0) + 1
    return sum(n * n for n in parts.values()) / len(hyps)


def _dedupe(hyps: list[Hyp]) -> list[Hyp]:
    seen, out = set(), []
    for h in hyps:
        k = (h.obj.iri, h.place.iri if h.place else None, h.room.iri if h.room else None)
        if k not in seen:
            seen.add(k)
            out.append(h)
    return out


def _unique_objs(hyps: list[Hyp]) -> list[Entity]:
    seen, out = set(), []
    for h in hyps:
        if h.obj.iri not in seen:
            seen.add(h.obj.iri)
            out.append(h.obj)
    return out


def _unique_places(hyps: list[Hyp]) -> list[Entity]:
    seen, out = set(), []
    for h in hyps:
        if h.place is not None and h.place.iri not in seen:
            seen.add(h.place.iri)
            out.append(h.place)
    return out


def _labels(entities) -> str:
    return join_or([f"the {e.label}" for e in entities]).replace(" or ", " and ")


def _places(hyps: list[Hyp]) -> str:
    parts = []
    for h in hyps:
        if h.place is None:
            continue
        room = f" in the {h.room.label}" if h.room and h.room.iri != h.place.iri else ""
        parts.append(f"the {h.place.label}{room}")
    return join_or(list(dict.fromkeys(parts))).replace(" or ", " and ") or "nowhere"



def _key(ref: Referent) -> frozenset[str]:
    return frozenset(m.iri for m in ref.members) | {ref.entity.iri}


def _prep(is_room: bool) -> str:
    return "in" if is_room else "at"


def _wanted(q: Question) -> str:
    return {"class": f"which {q.about} you want", "aspect": "the colour"}.get(
        q.label, f"where {q.about} {be(q.about)}")
