"""Plans that use memory: where to look first when what the robot saw and what it was told
disagree, and where to look next when the object is not there.

The KB ranks an object's beliefs (``Facts.beliefs``: the robot's last sighting, each user's
last claim, decayed by age; ``prolog/kb_memory.pl``) and lists them in that order as its
known places; it also says where else the object has been (``Facts.elsewhere``, from the
history). The refinement (``dialog.refine``) asks :func:`settle` for the places to look:

* a sighting and a claim at different places: the robot asks the ``memory_conflict``
  question ("You said the soda is on the coffee table; I saw it on the dining table ten
  minutes ago. Shall I look on the dining table first?"), looks where the answer says and
  keeps the other place as the first fallback;
* otherwise the known places as ranked;

and in both cases the places of its history are the fallbacks after those, looked at
before the robot asks "where else?".
"""

from __future__ import annotations

import time
from typing import Protocol

from homekb.api.questions import Question, User
from homekb.api.questions import memory_conflict
from homekb.api.steps import Exchange, Record
from homekb.api.types import Entity, Facts, Placement
from homekb.lang.answers import AnswerSyntaxError, parse_answer

#: how a placement's relation is said
RELATION_WORDS = {"on": "on", "in": "in", "room": "in"}


class Asking(Protocol):
    """What :func:`settle` needs of the refiner: the user to ask and the record to keep."""

    user: User
    record: Record


def conflict(facts: Facts) -> tuple[Placement, Placement] | None:
    """The robot's sighting and a user's claim that put the object at different places, as
    (better ranked, other), or None when they agree or one is missing."""
    placed = [b for b in facts.beliefs if b.place is not None and b.relation != "gone"]
    seen = next((b for b in placed if b.source == "saw"), None)
    said = next((b for b in placed if b.source in ("said", "imported")), None)
    if seen is None or said is None or seen.place.iri == said.place.iri:  # type: ignore[union-attr]
        return None
    return (seen, said) if placed.index(seen) < placed.index(said) else (said, seen)


def settle(asking: Asking, obj: Entity, facts: Facts, now: float | None = None) -> tuple[list[Entity], tuple[Entity, ...]]:
    """The places to look for ``obj`` (its known places, or the one the user chose when
    memory disagrees) and where to look after them (the other belief, the history)."""
    known = list(facts.known)
    elsewhere = tuple(e for e in facts.elsewhere if e.iri not in {k.iri for k in known})
    pair = conflict(facts)
    if pair is None:
        return known, elsewhere
    first, second = pair
    seen, said = (first, second) if first.source == "saw" else (second, first)
    now = time.time() if now is None else now
    q = memory_conflict.ask(obj.label, said.place.label, RELATION_WORDS.get(said.relation, "on"),  # type: ignore[union-attr]
                            said.agent or "", seen.place.label, RELATION_WORDS.get(seen.relation, "on"),  # type: ignore[union-attr]
                            now - (seen.last_seen or seen.since or now),
                            "seen" if first is seen else "said")
    chosen, other = _ask(asking, q, first.place, second.place)  # type: ignore[arg-type]
    rest = [other] + [k for k in known if k.iri not in (chosen.iri, other.iri)]
    return [chosen], tuple(rest) + tuple(e for e in elsewhere if e.iri not in {r.iri for r in rest})


def _ask(asking: Asking, q: Question, offered: Entity, other: Entity) -> tuple[Entity, Entity]:
    """Ask ``q``; a yes looks at ``offered`` first, a no at ``other``. No answer, or one that
    is neither, keeps the KB's ranking (``offered`` first), and says so."""
    text = asking.user.answer(q)
    asking.record.transcript.append(Exchange(q.label, q.text, text))
    asking.record.add("ask", f'Ask "{q.text}" Answer: "{text}"' if text is not None else f'Ask "{q.text}" (no answer)')
    try:
        kind = parse_answer(text, expects="yes_no").kind if text is not None else None
    except AnswerSyntaxError:
        kind = None
    if kind not in ("yes", "no") and text:         # "no, look on the coffee table", "the dining table"
        said = " ".join(text.lower().split())
        named = [p for p in (offered, other) if p.label.lower() in said]
        if len(named) == 1:
            kind = "yes" if named[0] is offered else "no"
    if kind == "no":
        asking.record.add("infer", f"Look at the {other.label} first, then the {offered.label}")
        return other, offered
    if kind != "yes":
        asking.record.add("infer", f"No yes or no: look at the {offered.label} first, as I believe")
    else:
        asking.record.add("infer", f"Look at the {offered.label} first, then the {other.label}")
    return offered, other


__all__ = ["Asking", "conflict", "settle"]
