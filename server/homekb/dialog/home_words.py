"""How the robot names things in its answers: counts, lists, "in" or "on" a piece of furniture.

An answer says "The keys are on the lobby table", "There is one cup", "There are 2 cups",
"There is milk in the fridge": the verb agrees with the noun, a mass noun takes no
article and no count. Whether a label is a plural or a mass noun is the robot's English
everywhere (``homekb.api.questions.english``: the head word's spelling, and a list of the
uncountable nouns of a home), so an answer and a question of the robot agree; here is
what answers need beside: counts, lists, bare nouns in a list ("milk and an apple"), and
whether a piece of furniture holds things in it or on it (for its default places, which
no isOn / isInside fact says). Number, articles and agreement are ``english``'s, not
rewritten here: ``a`` is ``english.a`` without its "some", ``are`` is ``english.be``.
"""

from __future__ import annotations

from homekb.api.questions import english
from homekb.lang.grounding import plural as plural_of

__all__ = ["CONTAINER_WORDS", "a", "are", "count_phrase", "is_container", "is_mass", "is_plural", "join_and",
           "join_or_words", "plural_of", "the", "upper_first"]


is_plural = english.is_plural
is_mass = english.is_mass
are = english.be


#: furniture one puts things in, not on ("in the fridge", "in the kitchen cabinet")
CONTAINER_WORDS = frozenset("""
    fridge refrigerator freezer cabinet cupboard drawer drawers wardrobe closet box basket bin
    oven microwave dishwasher machine chest pantry sink bag case locker trunk
""".split())


def is_container(label: str) -> bool:
    """Whether things go in a piece of furniture of this label rather than on it."""
    words = label.lower().split()
    return bool(words) and words[-1] in CONTAINER_WORDS


def the(label: str) -> str:
    return f"the {label}"


def a(label: str) -> str:
    """"a cup", "an apple"; in an answer's lists a mass noun or a plural is bare: "milk",
    "keys" (``english.a`` without its "some")."""
    return english.a(label, some=False)


def count_phrase(n: int, label: str) -> str:
    """"one cup", "2 cups", "no cups"; a mass noun is not counted ("milk")."""
    if is_mass(label):
        return label if n else f"no {label}"
    if is_plural(label):
        return label if n else f"no {label}"
    if n == 0:
        return f"no {plural_of(label)}"
    return f"one {label}" if n == 1 else f"{n} {plural_of(label)}"


def join_and(parts: list[str]) -> str:
    parts = [p for p in parts if p]
    if len(parts) <= 1:
        return "".join(parts)
    return ", ".join(parts[:-1]) + " and " + parts[-1]


def join_or_words(parts: list[str]) -> str:
    parts = [p for p in parts if p]
    if len(parts) <= 1:
        return "".join(parts)
    return ", ".join(parts[:-1]) + " or " + parts[-1]


def upper_first(text: str) -> str:
    return text[:1].upper() + text[1:]
