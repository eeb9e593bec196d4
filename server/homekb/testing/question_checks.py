"""The sentence set's checker for questions about the home (kind ``question``).

``expect`` (all keys optional; names are world ids or class local names):

    answer    the answer's kind: where | usual_place | contents | exists | count |
              definition | why
    about     what the question was grounded to (the answer's subject_entity); an answer
              about another thing is a misread
    places    places every one of which the answer's items must name (their place or room)
    things    things every one of which the answer's items must name
    not_places / not_things   ... that they must not name
    status    the status of the items: known | default | unknown (every item has it)
    count     the answer's count
    says      words the answer's sentence must contain (any case)
    never     words it must not contain
    ok        false for a question the robot must decline (people), with says for the reason

A question read as a command, or one whose answer is about another thing, is "misread";
one not understood is "refused"; any other miss is "wrong". The checker returns the
verdict's (status, why); ``homekb.testing.sentences`` (which this module must not import:
it imports this one) makes its Verdict of them.
"""

from __future__ import annotations

from typing import Any


def local(iri: str | None) -> str | None:
    """An IRI's local name (the world file's id)."""
    return None if iri is None else iri.rsplit("#", 1)[-1].rsplit("/", 1)[-1]


def Verdict(status: str, why: str = "") -> tuple[str, str]:  # noqa: N802 - reads as the Verdict it becomes
    return (status, why)


def check_question(case: Any, result: Any) -> tuple[str, str]:
    """The verdict on ``result`` for the question ``case``, as (status, why)."""
    want = case.expect
    if not want.get("ok", True):
        if result.ok or result.plan:
            return Verdict("misread", f"answered or planned: {result.message}")
        missing = [w for w in want.get("says", ()) if str(w).lower() not in result.message.lower()]
        return Verdict("wrong", f"missing {missing} in: {result.message}") if missing else Verdict("right")
    if result.kind != "question" or result.plan:
        return Verdict("misread" if result.plan or result.goals else "refused",
                       f"read as a {result.kind}: {result.message}")
    answer = result.answer
    if not result.ok or answer is None:
        return Verdict("refused", result.message)
    if "answer" in want and answer.kind != want["answer"]:
        return Verdict("misread", f"answered as {answer.kind} (expected {want['answer']}): {answer.text}")
    if "about" in want:
        got = local(answer.subject_entity.iri) if answer.subject_entity is not None else None
        members = {local(i.entity.iri) for i in answer.items if i.entity is not None}
        # "any milk" is the class Milk, whose one member is the milk: either is the milk
        if got != want["about"] and members != {want["about"]}:
            return Verdict("misread", f"answered about {got} (expected {want['about']}): {answer.text}")
    places = {local(e.iri) for i in answer.items for e in (i.place, i.room) if e is not None}
    things = {local(i.entity.iri) for i in answer.items if i.entity is not None}
    errs = []
    for key, have in (("places", places), ("things", things)):
        missing = [w for w in want.get(key, ()) if w not in have]
        if missing:
            errs.append(f"{key} lack {missing} (have {sorted(have)})")
        present = [w for w in want.get("not_" + key, ()) if w in have]
        if present:
            errs.append(f"{key} have {present}")
    if "status" in want:
        statuses = {i.status for i in answer.items}
        if statuses != {want["status"]}:
            errs.append(f"status {sorted(statuses)} (expected {want['status']})")
    if "count" in want and answer.count != want["count"]:
        errs.append(f"count {answer.count} (expected {want['count']})")
    text = answer.text.lower()
    errs += [f"text lacks {w!r}" for w in want.get("says", ()) if str(w).lower() not in text]
    errs += [f"text has {w!r}" for w in want.get("never", ()) if str(w).lower() in text]
    if errs:
        return Verdict("wrong", "; ".join(errs) + f": {answer.text}")
    return Verdict("right")


__all__ = ["check_question"]
