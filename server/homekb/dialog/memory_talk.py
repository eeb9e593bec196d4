"""The conversation's memory reader: what the user tells the robot about where things are,
and what they ask of its history (issue 16).

Statements ("I put the keys in the drawer", "The soda is on the dining table now", "The
milk is finished", "I moved the book to the shelf at 9:30") are stored as the user's
claims with their time (``KnowledgeAPI.remember``, source "said"): kept apart from what
the robot saw, and used by the plans (``dialog.memory_plans``). History questions ("Where
was the soda at 10:00?", "When did you last see the keys?", "Where did you see the book
last?", "What did you see on the table?", "What happened to the soda?") are answered from
the KB's memory, in words and as a :class:`homekb.api.memory.MemoryAnswer`.

The grammar is ``grammar/memory.lark`` (Earley: the object and place phrases are free runs
of words); the phrases are grounded as the command reader grounds them (``lang.grounding``,
``KnowledgeBase.resolve_place``). Anything the grammar does not take is left to the next
reader (None). A time "at 10:00" is the latest 10:00 that is not in the future.
"""

from __future__ import annotations

import datetime as dt
import functools
import re
import time
from dataclasses import dataclass
from typing import Any, Protocol

from lark import Lark, Token, Tree
from lark.exceptions import LarkError

from homekb.api import errors
from homekb.api.goals import Interpretation
from homekb.api.memory import MemoryAnswer, PlaceEvent, step_label
from homekb.api.questions.memory_conflict import ago
from homekb.api.types import Entity, Placement
from homekb.lang.answers import AnswerSyntaxError, parse_answer
from homekb.lang.grounding import Grounder, GroundingError
from homekb.paths import GRAMMAR_DIR



class Said(Protocol):
    """What the reader needs of a conversation's turn (``dialog.conversation.Turn``; not
    imported: the conversation imports this module to register the reader)."""

    text: str


class Talk(Protocol):
    """What the reader needs of the conversation: its KB."""

    kb: Any

#: longest sentence the reader parses (longer ones are no memory talk: left to the others)
MAX_CHARS = 300

#: how far back in an object's history "at step 3" looks (its last placements)
HISTORY_FOR_STEPS = 1000

STATEMENTS = ("put", "moved", "is_at", "gone")
QUESTIONS = ("was_at", "last_seen", "where_seen", "seen_at", "happened")

_NUMBERS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9,
            "ten": 10, "eleven": 11, "twelve": 12, "fifteen": 15, "twenty": 20, "thirty": 30, "forty": 40,
            "forty-five": 45, "a": 1, "an": 1}
_UNIT_SECONDS = {"min": 60, "minute": 60, "hour": 3600, "day": 86400}


@dataclass(frozen=True)
class MemoryTalk:
    """One sentence as the grammar read it: its ``kind`` (a statement or a question of
    ``STATEMENTS`` / ``QUESTIONS``), the object and place phrases as said, the place's
    preposition, and the time it names (seconds since the epoch; None: now / any time) or the
    episode step ("at step 3": a named time point, ``step``)."""

    kind: str
    thing: str
    place: str | None = None
    prep: str | None = None
    at: float | None = None
    step: int | None = None


@functools.cache
def _parser() -> Lark:
    return Lark((GRAMMAR_DIR / "memory.lark").read_text(encoding="utf-8"), parser="earley", lexer="dynamic")


def _normalise(text: str) -> str:
    """Apostrophes made plain and contractions split ("soda's" -> "soda 's"), for the grammar."""
    text = text.replace("\u2019", "'")
    return re.sub(r"(\w)'(s|re|ve)\b", r"\1 '\2", text)


def _anchors() -> re.Pattern:
    """Words every sentence of grammar/memory.lark has: a history question starts with where /
    when / what; a statement has a form of "be", "we", "there", or "I [have] [just]" and one of
    the grammar's own PUT / MOVE / FINISH verbs (read from the grammar, so the two agree).
    The Earley parse costs 10-15 ms and every sentence of a conversation is offered to this
    reader first: one without such a word is not parsed at all."""
    grammar = (GRAMMAR_DIR / "memory.lark").read_text(encoding="utf-8")
    verbs = []
    for token in ("PUT", "MOVE", "FINISH"):
        found = re.search(rf"^{token}: /\(\?:([^)]*)\)", grammar, re.MULTILINE)
        verbs += found.group(1).split("|") if found else []
    return re.compile(r"\b(?:where|when|what|is|are|was|we|there|gone)\b|'(?:s|re)\b"
                      r"|\bi(?:\s*'ve|\s+have)?\s+(?:just\s+)?(?:" + "|".join(map(re.escape, verbs)) + r")\b",
                      re.IGNORECASE)


_ANCHORS = _anchors()


def may_be_memory(text: str) -> bool:
    """Whether ``text`` has a word that every memory sentence has (else it cannot be one)."""
    return _ANCHORS.search(text.replace("\u2019", "'")) is not None


def parse_memory(text: str, now: float | None = None) -> MemoryTalk | None:
    """The memory sentence ``text`` is, or None when the grammar does not take it."""
    if not text or len(text) > MAX_CHARS or not may_be_memory(text):
        return None
    try:
        tree = _parser().parse(_normalise(text.strip()))
    except LarkError:
        return None
    (node,) = [c for c in tree.children if isinstance(c, Tree)]
    thing = _words(_child(node, "thing"))
    place_tree = _child(node, "place")
    prep = _child(node, "prep")
    when = _child(node, "when")
    kind = node.data
    if kind == "moved" and prep is None:
        prep_word = "to"
    else:
        prep_word = " ".join(str(t) for t in prep.children).lower() if prep is not None else None
    step = _step(when) if when is not None else None
    at = _time(when, time.time() if now is None else now) if when is not None and step is None else None
    return MemoryTalk(kind=str(kind), thing=thing, place=_words(place_tree) if place_tree is not None else None,
                      prep=prep_word, at=at, step=step)


def _child(node: Tree, name: str) -> Tree | None:
    return next((c for c in node.children if isinstance(c, Tree) and c.data == name), None)


def _words(node: Tree | None) -> str:
    if node is None:
        return ""
    return " ".join(str(t) for t in node.scan_values(lambda v: isinstance(v, Token)))


def _step(when: Tree) -> int | None:
    """The step a ``when`` names ("at step 3"), or None."""
    words = [str(t).lower() for t in when.scan_values(lambda v: isinstance(v, Token))]
    if "step" not in words:
        return None
    n = words[-1]
    return int(n) if n.isdigit() else _NUMBERS.get(n, 1)


def _time(when: Tree, now: float) -> float:
    """The time a ``when`` names: "at 10:00" the latest 10:00 not after ``now``; "ten minutes
    ago"; "this morning" 9:00."""
    words = [str(t).lower() for t in when.scan_values(lambda v: isinstance(v, Token))]
    if words[-1] == "ago":
        n = _NUMBERS.get(words[0], None) if not words[0].isdigit() else int(words[0])
        if words[0].startswith("half"):
            n = 0.5
        unit = words[-2].rstrip("s")
        return now - (n or 1) * _UNIT_SECONDS[unit]
    if words[:2] == ["this", "morning"]:
        hour, minute = 9, 0
    else:
        clock = words[1]
        if re.fullmatch(r"\d{1,2}[:.]\d{2}", clock):
            hour, minute = (int(x) for x in re.split(r"[:.]", clock))
        else:
            hour, minute = (int(clock) if clock.isdigit() else _NUMBERS.get(clock, 0)), 0
        if len(words) > 2 and words[2].startswith("p") and hour < 12:
            hour += 12
        if len(words) > 2 and words[2].startswith("a") and hour == 12:
            hour = 0
    hour, minute = min(hour, 23), min(minute, 59)
    today = dt.datetime.fromtimestamp(now)
    moment = today.replace(hour=hour, minute=minute, second=0, microsecond=0)
    if moment.timestamp() > now:
        moment -= dt.timedelta(days=1)
    return moment.timestamp()


# ---------------------------------------------------------------- the reader


def read_memory(conversation: Talk, turn: Said) -> Interpretation | None:
    """The conversation's first reader: a statement stored or a history question answered
    (ok False, saying why, for a thing or place it cannot tell), None for anything else."""
    talk = parse_memory(turn.text)
    if talk is None:
        return None
    kind = "statement" if talk.kind in STATEMENTS else "question"
    result = Interpretation(command=turn.text, kind=kind)
    try:
        answer = MemoryTalker(conversation.kb).answer(talk)
    except _Refused as exc:
        result.message = str(exc)
        return result
    result.ok, result.message, result.answer = True, answer.text, answer
    result.record.add("check" if kind == "question" else "act", answer.text)
    return result


class _Refused(Exception):
    """A memory sentence the robot cannot take: the message says why, for the user."""


@dataclass
class MemoryTalker:
    """Stores statements and answers history questions over one KB."""

    kb: object  # a KnowledgeAPI

    def answer(self, talk: MemoryTalk) -> MemoryAnswer:
        if talk.kind == "seen_at":        # "What did you see on the table?" names a place, no thing
            return self._seen_at(talk)
        obj = self._object(talk.thing)
        return getattr(self, "_" + talk.kind)(talk, obj)

    # ---- grounding

    def _object(self, words: str) -> Entity:
        try:
            phrase = parse_answer(words, expects="thing").phrase
        except AnswerSyntaxError:
            phrase = None
        if phrase is None:
            raise _Refused(f"I did not understand '{words}' as a thing.")
        try:
            ref = Grounder(self.kb).ground(phrase, "object")  # type: ignore[arg-type]
        except GroundingError as exc:
            raise _Refused(str(exc)) from None
        if not ref.members:
            raise _Refused(f"There is no {ref.words} in this house that I know of.")
        if len(ref.members) > 1:
            names = ", ".join(m.label for m in ref.members[:6])
            raise _Refused(f"Which {ref.words} do you mean? I know of {names}.")
        return ref.members[0]

    def _place(self, talk: MemoryTalk) -> tuple[Entity, str]:
        """The one furniture or room ``talk`` names, and the relation ("on", "in", "room")."""
        said = f"{talk.prep} {talk.place}" if talk.prep and talk.prep not in ("to", "into", "onto") else \
            f"{'in' if talk.prep == 'into' else 'on'} {talk.place}"
        try:
            places = self.kb.resolve_place(said)  # type: ignore[attr-defined]
        except errors.PlaceNotUnderstood as exc:
            raise _Refused(str(exc)) from None
        if len(places) != 1:
            words = re.sub(r"^(the|a|an|my|our|your)\s+", "", talk.place or "", flags=re.I)
            raise _Refused(f"Which {words} do you mean: " + " or ".join(p.describe() for p in places) + "?")
        p = places[0]
        if p.is_room:
            relation = "room"
        elif talk.prep in ("in", "inside", "into"):
            relation = "in"
        else:
            relation = "on"
        return Entity(p.iri, p.iri.rsplit("#", 1)[-1], p.label), relation

    # ---- statements

    def _remember(self, talk: MemoryTalk, event: PlaceEvent, text: str, obj: Entity,
                  place: Entity | None) -> MemoryAnswer:
        try:
            self.kb.remember([event])  # type: ignore[attr-defined]
        except (errors.InvalidArgument, errors.Inconsistent) as exc:
            raise _Refused(f"I could not keep that: {exc}") from None
        return MemoryAnswer("statement", text, about=obj, place=place, at=event.at)

    def _put(self, talk: MemoryTalk, obj: Entity) -> MemoryAnswer:
        place, relation = self._place(talk)
        words = {"on": "on", "in": "in", "room": "in"}[relation]
        when = f" at {_clock(talk.at)}" if talk.at is not None else ""
        if talk.kind == "put":
            said = f"you put the {obj.label} {words} the {place.label}{when}"
        elif talk.kind == "moved":
            said = f"you moved the {obj.label} to the {place.label}{when}"
        else:
            be = "was" if talk.at is not None else ("are" if _plural(obj) else "is")
            said = f"the {obj.label} {be} {words} the {place.label}{when}"
        text = f"OK: {said}. I'll remember that you told me."
        return self._remember(talk, PlaceEvent(f"<{obj.iri}>", f"<{place.iri}>", relation, "said", at=talk.at),
                              text, obj, place)

    _moved = _put
    _is_at = _put

    def _gone(self, talk: MemoryTalk, obj: Entity) -> MemoryAnswer:
        text = f"OK: the {obj.label} is finished. I'll remember that you told me."
        return self._remember(talk, PlaceEvent(f"<{obj.iri}>", None, "gone", "said", at=talk.at), text, obj, None)

    # ---- history questions

    def _was_at(self, talk: MemoryTalk, obj: Entity) -> MemoryAnswer:
        if talk.step is not None:
            return self._was_at_step(talk.step, obj)
        at = talk.at if talk.at is not None else time.time()
        found = self.kb.where_was(f"<{obj.iri}>", at)  # type: ignore[attr-defined]
        when = _clock(at)
        if not found:
            return MemoryAnswer("was_at", f"I don't know where the {obj.label} was at {when}.", about=obj, at=at)
        best = max(found, key=lambda p: (p.since or 0.0, p.source == "saw"))
        others = [p for p in found if p is not best and p.place is not None
                  and (best.place is None or p.place.iri != best.place.iri) and p.since == best.since]
        text = f"At {when} the {obj.label} was {_where(best)}: {_how(best)}."
        if others:
            text += " It may also have been " + " or ".join(_where(p) for p in others) + "."
        return MemoryAnswer("was_at", text, about=obj, place=best.place, at=at, placements=tuple(found))

    def _was_at_step(self, step: int, obj: Entity) -> MemoryAnswer:
        """Where the robot saw the object at a named time point: its placements labelled so
        (a sighting at another time point starts a placement of its own, prolog/kb_memory.pl),
        among the last HISTORY_FOR_STEPS of its history."""
        label = step_label(step)
        history = self.kb.history(f"<{obj.iri}>", limit=HISTORY_FOR_STEPS)  # type: ignore[attr-defined]
        seen = [p for p in history if p.label == label]
        if not seen:
            return MemoryAnswer("was_at", f"I did not see the {obj.label} at {label}.", about=obj)
        last = seen[-1]
        text = f"At {label} the {obj.label} was {_where(last)}: {_how(last)}."
        return MemoryAnswer("was_at", text, about=obj, place=last.place, at=last.last_seen or last.since,
                            placements=tuple(seen))

    def _last_seen(self, talk: MemoryTalk, obj: Entity) -> MemoryAnswer:
        seen = self.kb.last_seen(f"<{obj.iri}>")  # type: ignore[attr-defined]
        if not seen:
            return MemoryAnswer(talk.kind, f"I have not seen the {obj.label} since my memory began.", about=obj)
        p = seen[0]
        t = p.last_seen or p.until or p.since
        text = f"I last saw the {obj.label} {_where(p)} {_moment(t)}."
        return MemoryAnswer(talk.kind, text, about=obj, place=p.place, at=t, placements=tuple(seen))

    _where_seen = _last_seen

    def _seen_at(self, talk: MemoryTalk) -> MemoryAnswer:
        place, _ = self._place(talk)
        since = until = None
        if talk.at is not None:
            since, until = talk.at - 1800, talk.at + 1800
        found = self.kb.seen_at(f"<{place.iri}>", since, until)  # type: ignore[attr-defined]
        if talk.step is not None:                  # "What did you see on the table at step 3?"
            found = [p for p in found if p.label == step_label(talk.step)]
        latest: dict[str, Placement] = {}
        for p in found:
            latest[p.object.iri] = p
        word = "in" if talk.prep in ("in", "inside") else "on"
        if not latest:
            when = f" around {_clock(talk.at)}" if talk.at is not None else \
                f" at {step_label(talk.step)}" if talk.step is not None else ""
            return MemoryAnswer("seen_at", f"I have not seen anything {word} the {place.label}{when}.", place=place,
                                at=talk.at)
        items = [f"the {p.object.label} ({_moment(p.last_seen or p.since)})" for p in latest.values()]
        text = f"{word.capitalize()} the {place.label} I saw " + _and(items) + "."
        return MemoryAnswer("seen_at", text, place=place, at=talk.at, placements=tuple(found))

    def _happened(self, talk: MemoryTalk, obj: Entity) -> MemoryAnswer:
        history = self.kb.history(f"<{obj.iri}>", limit=6)  # type: ignore[attr-defined]
        if not history:
            return MemoryAnswer("happened", f"I know nothing of where the {obj.label} has been.", about=obj)
        parts = [_story(p) for p in history]
        now = [p for p in history if p.until is None]
        text = f"The {obj.label}: " + "; ".join(parts) + "."
        if not now:
            text += f" I don't know where the {obj.label} is now."
        return MemoryAnswer("happened", text, about=obj, placements=tuple(history))


# ---------------------------------------------------------------- words


def _plural(e: Entity) -> bool:
    return e.label.endswith("s") and not e.label.endswith("ss")


def _where(p: Placement) -> str:
    if p.place is None:
        return "finished (gone)"
    word = {"on": "on", "in": "in", "room": "in"}.get(p.relation, "on")
    return f"{word} the {p.place.label}"


def _how(p: Placement) -> str:
    if p.count > 1:
        return f"from a summary of {p.count} older placements"
    if p.source == "saw":
        return "I saw it there"
    if p.source == "said":
        return "you told me so" if p.agent in (None, "user") else f"{p.agent} told me so"
    if p.source == "stated":
        return "that is where the house's description puts it"
    return "another system told me so"


def _story(p: Placement) -> str:
    when = f"at {_clock(p.since)}" if p.since is not None else "at first"
    if p.source == "saw":
        return f"{when} I saw it {_where(p)}"
    if p.source == "said":
        who = "you" if p.agent in (None, "user") else p.agent
        return f"{when} {who} said it was {_where(p)}"
    if p.source == "stated":
        return f"{when} it was {_where(p)} (the house's description)"
    return f"{when} it was {_where(p)} ({p.source})"


def _clock(t: float | None) -> str:
    if t is None:
        return "now"
    moment = dt.datetime.fromtimestamp(t)
    today = dt.date.today()
    hhmm = moment.strftime("%H:%M")
    if moment.date() == today:
        return hhmm
    if moment.date() == today - dt.timedelta(days=1):
        return f"{hhmm} yesterday"
    return f"{hhmm} on {moment.strftime('%d %b')}"


def _moment(t: float | None) -> str:
    """ "ten minutes ago, at 09:30" """
    if t is None:
        return "some time ago"
    return f"{ago(time.time() - t)}, at {_clock(t)}"


def _and(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


__all__ = ["MemoryTalk", "MemoryTalker", "parse_memory", "read_memory"]
