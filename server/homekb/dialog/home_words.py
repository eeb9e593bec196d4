"""How the robot names things in its answers: articles, number agreement, mass nouns.

An answer says "The keys are on the lobby table", "There is one cup", "There are 2 cups",
"There is milk in the fridge": the verb agrees with the noun, a mass noun takes no
article and no count. Whether a label is a plural ("keys", "chips") is
read from its spelling; whether it is a mass noun, a list of the uncountable
head nouns a home has (WordNet does not mark countability), checked on the label's head
word ("orange juice", "laundry soap"); "bottle of wine", "carton of milk" are counted by
their container.
"""

from __future__ import annotations

import functools

from homekb.lang.grounding import plural as plural_of

__all__ = ["CONTAINER_WORDS", "MASS_NOUNS", "a", "are", "count_phrase", "is_container", "is_mass", "is_plural", "join_and", "join_or_words",
           "plural_of", "the", "upper_first"]

#: uncountable head nouns of things found in a home ("There is milk", not "a milk")
MASS_NOUNS = frozenset("""
    milk water juice wine beer soda coffee tea bread cereal rice pasta sugar salt pepper flour
    butter cheese meat fish soup oil vinegar honey jam yogurt yoghurt cream sauce ketchup mustard
    chocolate candy popcorn cake ice food fruit soap detergent shampoo toothpaste lotion makeup
    perfume paper money luggage baggage clothing laundry furniture equipment stuff garbage trash
    rubbish toilet-paper tape glue string wool cotton medicine
""".split())


@functools.lru_cache(maxsize=4096)
def is_plural(label: str) -> bool:
    """Whether a label is a plural noun ("keys", "chips"; not "glass", "news", "durian")."""
    words = label.lower().split()
    if not words or " of " in f" {label.lower()} ":
        # "bag of chips", "box of cereal": the container is the noun
        return bool(words) and _plural_word(words[0])
    return _plural_word(words[-1])


def _plural_word(word: str) -> bool:
    """By the spelling: a noun a home's names end in "s" is a plural unless its singular ends
    so ("glass", "bus", "chassis", "news"). WordNet's morphy would say the same for the
    names of a home, but loading it costs seconds, too much to say "is" or "are"."""
    if word in SINGULAR_IN_S or not word.endswith("s") or word.endswith(("ss", "us", "is", "ous")):
        return False
    return len(word) > 3


def is_mass(label: str) -> bool:
    """Whether a label is a mass noun ("milk", "orange juice"; not "bottle of wine")."""
    words = label.lower().split()
    if not words or "of" in words:
        return False
    return words[-1] in MASS_NOUNS


#: nouns that end in "s" and are not plurals
SINGULAR_IN_S = frozenset("news lens series species chess gas canvas atlas iris bias".split())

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
    """"a cup", "an apple", "milk" (a mass noun), "keys" (a plural)."""
    if is_mass(label) or is_plural(label):
        return label
    return f"{'an' if label[:1].lower() in 'aeiou' else 'a'} {label}"


def are(label: str) -> str:
    """The verb that agrees with a label: "is" or "are"."""
    return "are" if is_plural(label) else "is"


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
