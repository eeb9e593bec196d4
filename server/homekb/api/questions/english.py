"""The robot's English: number agreement, articles and mass nouns in every sentence it says.

"The keys are", not "the keys is"; "an apple", "some milk", "some keys", never "a milk";
"Are they on the shelf?" for keys. A label's number is read from its spelling: a head
word ending in -s is a plural ("keys", "chips", "glasses") unless it is one of the
singulars that end so ("glass", "news", "bus", "lens"; -ss, -us, -is). A mass noun is
one of the uncountable head nouns a home has (neither WordNet nor the ontology marks
countability); "bottle of wine" and "carton of milk" are counted by their container.
This module is below every layer that speaks (api), so it reads no KB and no WordNet.
"""

from __future__ import annotations

__all__ = ["MASS_NOUNS", "a", "be", "is_mass", "is_plural", "it", "them", "there_is_no", "was"]

#: uncountable head nouns of things found in a home ("some milk", never "a milk")
MASS_NOUNS = frozenset("""
    milk water juice wine beer coffee tea bread cereal rice pasta sugar salt pepper flour
    butter cheese meat fish soup oil vinegar honey jam yogurt yoghurt cream sauce ketchup mustard
    chocolate candy popcorn ice food fruit soap detergent shampoo toothpaste lotion makeup
    perfume paper money luggage baggage clothing laundry furniture equipment stuff garbage trash
    rubbish tape glue string wool cotton medicine stationery cutlery crockery
""".split())

#: singular nouns that end in -s (beside -ss, -us, -is)
_SINGULAR_S = frozenset("news lens bus gas series species chess atlas canvas bias iris".split())
#: plurals that do not end in -s
_PLURAL = frozenset("people children men women mice feet teeth geese clothes cattle".split())


def _head(label: str) -> str:
    words = label.lower().replace("'", " ").split()
    if "of" in words[1:]:  # "bottle of wine", "bag of chips": the container counts
        return words[words.index("of") - 1]
    return words[-1] if words else ""


def is_plural(label: str) -> bool:
    """ "keys", "chips", "the glasses": True; "glass", "news", "cup", "bottle of pills": False."""
    head = _head(label)
    if head in _PLURAL:
        return True
    return (head.endswith("s") and len(head) > 2 and not head.endswith(("ss", "us", "is"))
            and head not in _SINGULAR_S)


def is_mass(label: str) -> bool:
    """ "milk", "orange juice", "laundry soap": True; "bottle of wine", "cup": False."""
    return _head(label) in MASS_NOUNS and "of" not in label.lower().split()[1:]


def a(label: str, some: bool = True) -> str:
    """The label with its indefinite article: "a cup", "an apple", "some milk", "some keys".
    ``some=False`` leaves a mass noun or a plural bare, as in a list: "milk and an apple",
    "there are keys and a cup"."""
    if is_mass(label) or is_plural(label):
        return f"some {label}" if some else label
    first = label.lower()
    vowel = first[:1] in "aeiou" and not first.startswith(("uni", "use", "usu", "one", "eu"))
    return f"{'an' if vowel or first.startswith(('hour', 'honest')) else 'a'} {label}"


def be(label: str) -> str:
    """ "is" or "are", agreeing with the label."""
    return "are" if is_plural(label) else "is"


def was(label: str) -> str:
    return "were" if is_plural(label) else "was"


def it(label: str) -> str:
    """The subject pronoun for the label: "it" or "they"."""
    return "they" if is_plural(label) else "it"


def them(label: str) -> str:
    """The object pronoun for the label: "it" or "them"."""
    return "them" if is_plural(label) else "it"


def there_is_no(label: str) -> str:
    """ "there is no cup", "there are no keys", "there is no milk"."""
    return f"there {be(label)} no {label}"
