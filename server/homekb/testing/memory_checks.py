"""The sentence set's checker for what the user tells the robot (kind ``statement``), issue 16.

A case is a statement ("I put the keys on the lobby table"), or a conversation that starts
with statements and ends with a history question ("Where was the teddy bear at 9:00?"), a
question about now, or a command that the statement should change ("Bring me the laptop"
after "I put the laptop on the bed"). ``expect`` keys, all optional:

``kind``      what the last sentence is taken as: statement (default), question, command
``ok``        whether it was taken (default true; false: refused, with ``says``)
``object``    the world id the reply is about (MemoryAnswer.about)
``place``     the world id of the place: the statement's or the answer's; for a command, the
              first place the plan looks at
``gone``      true: stored as finished (no place)
``answer``    the MemoryAnswer's kind (was_at, last_seen, where_seen, seen_at, happened)
``fallback``  for a command: the first place to look after ``place``
``asks``      for a command: the labels of the questions asked, in order
``says``      words the reply must contain (any case); ``never``: words it must not
"""

from __future__ import annotations

from homekb.api.goals import Interpretation
from homekb.testing.verdicts import Verdict


def _local(iri: str | None) -> str | None:
    return iri.rsplit("#", 1)[-1] if iri else None


def check_statement(case, result: Interpretation):
    """The verdict on the last sentence of a statement case (see the module docstring)."""

    want = case.expect
    kind = want.get("kind", "statement")
    want_ok = want.get("ok", True)
    message = result.message.lower()
    if result.kind != kind:
        status = "misread" if (result.ok or result.plan) else "refused"
        return Verdict(status, f"taken as {result.kind} (expected {kind}): {result.message}")
    if want_ok and not result.ok:
        return Verdict("refused", result.message)
    if not want_ok and result.ok:
        return Verdict("misread", f"taken, though it should be refused: {result.message}")
    errors = []
    answer = result.answer
    if kind == "command":
        finds = [s for s in result.plan if s.action == "find"]
        first = finds[0] if finds else None
        if "place" in want and (first is None or _local(first.target.iri if first.target else None) != want["place"]):
            errors.append(f"looks first at {_local(first.target.iri) if first and first.target else None} "
                          f"(expected {want['place']})")
        if "fallback" in want:
            after = [_local(e.iri) for e in first.fallback] if first else []
            if not after or after[0] != want["fallback"]:
                errors.append(f"then looks at {after} (expected {want['fallback']} first)")
        if "asks" in want:
            asked = [e.label for e in result.record.transcript]
            if asked != list(want["asks"]):
                errors.append(f"asked {asked} (expected {want['asks']})")
    else:
        about = getattr(answer, "about", None)
        place = getattr(answer, "place", None)
        if "object" in want and _local(about.iri if about else None) != want["object"]:
            errors.append(f"about {_local(about.iri) if about else None} (expected {want['object']})")
        if "place" in want and kind != "question" or ("place" in want and hasattr(answer, "placements")):
            if _local(place.iri if place else None) != want["place"]:
                errors.append(f"place {_local(place.iri) if place else None} (expected {want['place']})")
        if want.get("gone") and place is not None:
            errors.append(f"stored at {_local(place.iri)}, not as finished")
        if "answer" in want and getattr(answer, "kind", None) != want["answer"]:
            errors.append(f"answered as {getattr(answer, 'kind', None)} (expected {want['answer']})")
    missing = [w for w in want.get("says", ()) if w.lower() not in message]
    present = [w for w in want.get("never", ()) if w.lower() in message]
    if missing:
        errors.append(f"missing {missing}")
    if present:
        errors.append(f"has {present}")
    if errors:
        return Verdict("wrong", "; ".join(errors) + f" in: {result.message}")
    return Verdict("right")


__all__ = ["check_statement"]
