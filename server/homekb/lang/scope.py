"""What the robot cannot do, told from the words: people, and doing things with people.

The robot fetches, finds, carries and puts away things, and goes to places; it cannot
take a person somewhere, follow or guide anyone, or count people (thesis 2.1.2: the
commands are about household objects). A sentence about people must be refused saying
so, not answered with "I don't know what a 'michael' is, teach me with a picture".

Two checks, both on words only (nothing here reads the KB):

* ``sentence_reason(text)``: a verb of accompanying people ("follow me", "guide the guest
  to the door") or counting people ("how many people are in the kitchen?");
* ``is_person(words, said)``: a phrase that names a person, by WordNet (the noun's senses
  fall under person.n.01: "guest", "grandma", "kids"; or a name whose sense is an
  instance of one: "Mary") or, for a name, a capital letter where it was said in the
  middle of the sentence, on a word WordNet does not know as a thing ("Take Michael to
  the exit"; not "Find the Durian").
"""

from __future__ import annotations

import functools
import re

from homekb.lang.wordnet import wordnet

__all__ = ["PEOPLE", "sentence_reason", "is_person", "only_person"]

PEOPLE = ("I can't do things with people (take, follow, guide or count people): "
          "I fetch, find, carry and put away things, and go to places.")
"""The refusal for a sentence about people."""

#: verbs of going along with someone: never a verb of the command grammar
_ACCOMPANY = re.compile(
    r"(?:^\W*|\b(?:please|you|to|and|then|robot|now)\W+|[,;.!]\s*)(?:follow|following|guide|guiding|escort|escorting|accompany|accompanying|lead|leading"
    r"|show\s+(?:\w+\s+){0,3}the\s+way|walk\s+(?:me|him|her|them|us)|come\s+with\s+me"
    r"|greet|greeting|welcome|introduce|call|carry\s+(?:me|him|her|us))\b", re.I)
_COUNT = re.compile(r"\bhow\s+many\s+(\w+)", re.I)
_WORD = re.compile(r"[^\W\d_]+(?:['’-][^\W\d_]+)*")
_PERSON_PRONOUNS = frozenset("him her us everyone everybody someone somebody anyone anybody "
                             "people persons person".split())


def sentence_reason(text: str) -> str | None:
    """The reason to refuse a sentence about people (following, guiding, counting), or None."""
    if _ACCOMPANY.search(text):
        return PEOPLE
    m = _COUNT.search(text)
    if m and (m.group(1).lower() in _PERSON_PRONOUNS or _names_person(m.group(1).lower())):
        return PEOPLE
    return None


def is_person(words: str, said: str = "", first: bool = False, article: bool = True) -> bool:
    """Whether the phrase ``words`` (lower-cased) names a person; ``said`` is the phrase as
    typed (its case), ``first`` whether it began the sentence (a capital there proves
    nothing), ``article`` whether it was said with one ("the unicorn", not "michael")."""
    last = words.split()[-1] if words.split() else ""
    if last in _PERSON_PRONOUNS or _names_person(last):
        return True
    if not article and len(words.split()) == 1 and only_person(last):
        # a person's name said in lower case, with no article ("take michael to the exit";
        # "the unicorn" is a thing asked for): every WordNet sense of it is filed under
        # people (noun.person), none under things
        return True
    said_words = _WORD.findall(said)
    if said_words and not first:
        # A name WordNet does not know, said with a capital: "Michael", "Dr Smith".
        return all(w[:1].isupper() for w in said_words) and (_a_name(last) or not _names_thing(last))
    return False


@functools.lru_cache(maxsize=4096)
def _names_person(word: str) -> bool:
    """WordNet: the word's first (most frequent) noun sense is a person ("guest", "kids",
    "mom"; not "dog", whose person senses are rare slang) or a named one ("Mary")."""
    wn = wordnet()
    senses = wn.synsets(word, pos="n")
    return bool(senses) and _under_person(senses[0])


def _under_person(sense) -> bool:
    person = wordnet().synset("person.n.01")
    return sense == person or person in set(sense.closure(lambda s: s.hypernyms() + s.instance_hypernyms()))


@functools.lru_cache(maxsize=4096)
def only_person(words: str) -> bool:
    """Whether every noun sense WordNet has of the phrase's last word is in its people file
    (noun.person): "michael", "plumber"; not "dog" or "book"."""
    word = words.split()[-1] if words.split() else ""
    senses = wordnet().synsets(word, pos="n")
    return bool(senses) and all(s.lexname() == "noun.person" for s in senses)


@functools.lru_cache(maxsize=4096)
def _a_name(word: str) -> bool:
    """Whether some sense of ``word`` is a named person ("John": an apostle), said with a capital."""
    return any(s.instance_hypernyms() and _under_person(s) for s in wordnet().synsets(word, pos="n"))


_THINGS = frozenset({"noun.artifact", "noun.food", "noun.object", "noun.substance", "noun.plant",
                     "noun.animal", "noun.location"})


@functools.lru_cache(maxsize=4096)
def _names_thing(word: str) -> bool:
    """Whether WordNet knows ``word`` as a thing, a food, a plant, an animal or a place
    ("Durian" said with a capital is still a fruit; "Michael" is not a thing)."""
    return any(s.lexname() in _THINGS for s in wordnet().synsets(word, pos="n"))
