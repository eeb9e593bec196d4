"""memory_conflict: "You said the soda is on the coffee table; I saw it on the dining table ten
minutes ago. Shall I look on the dining table first?": asked when what a user told the robot
and what the robot saw disagree (issue 16; the beliefs come from the KB's memory,
``prolog/kb_memory.pl``). A yes looks at the first place offered first, a no at the other;
the place not chosen is where the robot looks next.
"""

from __future__ import annotations

from homekb.api.questions.base import Question, QuestionType, Truth
from homekb.api.questions.english import be, them


def ago(seconds: float) -> str:
    """ "just now", "ten minutes ago", "2 hours ago", "3 days ago" """
    words = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven", 8: "eight",
             9: "nine", 10: "ten", 15: "fifteen", 20: "twenty", 30: "thirty"}
    s = max(0.0, seconds)
    for size, unit in ((86400, "day"), (3600, "hour"), (60, "minute")):
        if s >= size:
            n = int(round(s / size)) if unit != "minute" else int(s // size)
            return f"{words.get(n, str(n))} {unit}{'s' if n != 1 else ''} ago"
    return "just now"


def ask(about: str, said_place: str, said_relation: str, who: str, seen_place: str, seen_relation: str,
        seen_ago: float, first: str) -> Question:
    """``first``: "seen" or "said", the place offered first (the better-ranked belief).
    The options are the two places, the one offered first first."""
    you = "You said" if who in ("", "user", "you") else f"{who} said"
    text = (f"{you} the {about} {be(about)} {said_relation} the {said_place}; I saw {them(about)} {seen_relation} the "
            f"{seen_place} {ago(seen_ago)}. Shall I look {seen_relation if first == 'seen' else said_relation} "
            f"the {seen_place if first == 'seen' else said_place} first?")
    options = (seen_place, said_place) if first == "seen" else (said_place, seen_place)
    return Question("memory_conflict", text, "yes_no", options, about)


def truthful(question: Question, truth: Truth) -> str:
    """Yes when the place offered first is where the object is; no otherwise."""
    return "yes" if question.options and question.options[0] == truth.place else "no"


TYPE = QuestionType("memory_conflict", ("yes_no",), ask, truthful)
