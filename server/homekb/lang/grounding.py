"""Grounding: from the words of a noun phrase to what they denote in the KB.

The grammar knows no house: it hands over phrases like "the bottle of water",
"a drink" or "the shelf in the bedroom". Here they are looked up in the KB's
lexicon (labels, alternative labels, local names), with WordNet lemmas for
plurals ("books" -> "book"), and typed as Listing 2.1 requires: an object must
be graspable, a furniture a Furniture, a room a Room. A phrase denotes an
individual ("the bottle of water") or a class ("a bottle", "the book" when no
individual is called that), and a class comes with the individuals it covers.
"""

from __future__ import annotations

import dataclasses
import re
from dataclasses import dataclass, field

from homekb.api import errors
from homekb.api.goals import Referent
from homekb.api.protocol import KnowledgeAPI
from homekb.api.questions import english
from homekb.api.types import Entity
from homekb.api.vocab import HOME_NS
from homekb.lang.commands import NounPhrase
from homekb.lang.factcache import FactCache
from homekb.lang.spelling import nearness

HOME = HOME_NS
GRASPABLE = HOME + "GraspableObject"
FURNITURE = HOME + "Furniture"
ROOM = HOME + "Room"
WAYPOINT = HOME + "Waypoint"

#: role -> (class IRIs the denoted things must fall under, how to say it)
ROLE_TYPES: dict[str, tuple[tuple[str, ...], str]] = {
    "object": ((GRASPABLE,), "something I can pick up"),
    "furniture": ((FURNITURE,), "a piece of furniture"),
    "room": ((ROOM,), "a room"),
    "location": ((FURNITURE, ROOM), "a room or a piece of furniture"),
    # where "go" may go: also a waypoint of the world file (the entrance, the dock)
    "goal": ((FURNITURE, ROOM, WAYPOINT), "a room, a piece of furniture or a waypoint"),
}


#: the roles whose phrases name places: a place the house has not is no word to teach
PLACE_ROLES = frozenset({"location", "furniture", "room", "goal"})


class GroundingError(errors.KBError):
    """A phrase that names nothing the robot knows, or something of the wrong type."""

    code = "not_found"


class UnknownWord(GroundingError):
    """The KB has no concept for the words; a thing can be taught from a picture.
    ``role`` is what the phrase had to name (the slot's role)."""

    def __init__(self, words: str, role: str = "object", message: str | None = None):
        what = f"'{words}' are" if english.is_plural(words) else f"{english.a(words).split()[0]} '{words}' is"
        if english.is_mass(words):
            what = f"'{words}' is"
        super().__init__(message or f"I don't know what {what}. You can teach me with "
                         f"'homekb learn --name {words.split()[-1]} --image PICTURE'.")
        self.words = words
        self.role = role


class UnknownPlace(UnknownWord):
    """A room or piece of furniture the house does not have: the house's places come from
    its world file, so this is not something to teach with a picture (learning makes
    objects, not rooms)."""


class CountedThings(UnknownWord):
    """ "two apples", "3 cups": the robot fetches one thing at a time and does not count out."""


#: a phrase that starts with a count: "two apples", "3 cups", "a couple of books"
_COUNTED = re.compile(r"^(?:\d+|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|a couple of|"
                      r"couple of|a few|few|several|both|all the|all)\s+(.+)$")


#: a serving of something, said by its vessel: "a glass of water", "a cup of tea", "a piece of
#: cake". When the KB has no name for the whole phrase (it has "bottle of wine"), the thing
#: meant is what is served: the robot fetches the water, it does not pour a glass.
_SERVING = re.compile(r"^(?:glass|cup|mug|bottle|can|carton|jug|bowl|plate|piece|slice|bit|box|bag|jar|packet|"
                      r"pack|tin|pot|spoonful|handful|bar|loaf|bunch) of (?:the |some )?(.+)$")


class UnknownUse(UnknownWord):
    """ "something to wear": no class of the ontology is named for that use."""


class WrongType(GroundingError):
    """The words name something, but not of the type the command needs."""

    code = "invalid_argument"





@dataclass
class Grounder:
    """Grounds noun phrases against one KB (the facade or a client: any KnowledgeAPI).
    Caches type checks for one interpretation."""

    kb: KnowledgeAPI
    facts: FactCache = None  # type: ignore[assignment]
    _type_cache: dict[tuple[str, str], bool] = field(default_factory=dict)
    _supers: dict[str, set[str]] = field(default_factory=dict)
    _plurals: dict[str, Entity] | None = None
    _lexicon: list[tuple[str, str, str]] | None = None
    #: words -> the individuals they name, as looked up by ``_one_named`` (not asked twice)
    _known_individuals: dict[str, list[Entity]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.facts is None:
            self.facts = FactCache(self.kb)

    def ground(self, np: NounPhrase, role: str) -> Referent:
        """The referent of ``np`` in ``role``; raises UnknownWord (UnknownPlace for a place,
        UnknownUse for "something to <verb>") or WrongType."""
        located = None
        if np.location is not None:
            located = self.ground(np.location.phrase, "location")
        words = np.text
        if np.use is None and np.determiner in (None, "the", "my", "this", "that"):
            one = self._one_named(np, role, located)
            if one is not None:
                return one
        entities, singular = self._lookup(words) if np.use is None else (self._candidates(words), None)
        said_plural = singular is not None
        if said_plural:
            words = singular
        if not entities:
            served = _SERVING.match(words) if np.use is None else None
            if served is not None:  # "a glass of water": the water is what is wanted
                return self.ground(dataclasses.replace(np, text=served.group(1)), role)
            raise self._unknown(np, role)
        if np.use is not None:  # said as the robot says the class: "a drink", not "a something to drink"
            words = entities[0][0].label or words
        allowed, what = ROLE_TYPES[role]
        individuals = [e for e, kind in entities if kind == "individual"]
        classes = [e for e, kind in entities if kind == "class"]
        definite = np.determiner in (None, "the", "my", "this", "that") and not said_plural
        self.facts.prefetch(individuals)
        typed_individuals = [e for e in individuals if self._fits(e, allowed)]
        typed_classes = [c for c in classes if self._class_fits(c, allowed)]
        if typed_individuals and (definite or not typed_classes):
            members = tuple(typed_individuals)
            if located is not None:
                members = self._filter_located(members, located) or members
            entity = members[0]
            kind = "individual" if len(members) == 1 else "class"
            if kind == "class":
                entity = typed_classes[0] if typed_classes else entity
            return Referent(words, kind, entity, members, role, located, definite)
        if typed_classes:
            cls = typed_classes[0]
            found = self.kb.ask(f"<{cls.iri}>").results
            self.facts.prefetch(found)
            members = tuple(m for m in found if self._fits(m, allowed))
            if not members and role in PLACE_ROLES:  # a kind of place this house has none of
                raise self._unknown(np, role, words)
            if located is not None:
                members = self._filter_located(members, located)
            return Referent(words, "class", cls, members, role, located, definite)
        for cls in classes:
            # A class that overlaps the role's type without being below or above it (a
            # learned "seal" whose one instance is a graspable washer) denotes its
            # members of that type; "things" (above every object) still do not.
            if self._overlaps(cls, allowed):
                found = self.kb.ask(f"<{cls.iri}>").results
                self.facts.prefetch(found)
                members = tuple(m for m in found if self._fits(m, allowed))
                if members:
                    if located is not None:
                        members = self._filter_located(members, located)
                    return Referent(words, "class", cls, members, role, located, definite)
        thing = (individuals or classes)[0]
        raise WrongType(f"the {words} {english.be(words)} not {what}" if individuals
                        else f"{plural(words)} are not {what}", details=thing)

    def _one_named(self, np: NounPhrase, role: str, located: Referent | None) -> Referent | None:
        """A definite phrase that names exactly one individual of the role's type ("the
        book", "the kitchen"): its referent, from the individuals' names and facts alone
        (two calls to the KB). The classes of the same name are not looked up: the full
        search would choose that individual anyway. None when it does not apply."""
        individuals = self.kb.candidates(np.text, kind="individual")
        if not individuals:
            return None
        self._known_individuals[np.text] = individuals
        self.facts.prefetch(individuals)
        allowed = ROLE_TYPES[role][0]
        members = tuple(e for e in individuals if self._fits(e, allowed))
        if located is not None:
            members = self._filter_located(members, located) or members
        if len(members) != 1:
            return None
        return Referent(np.text, "individual", members[0], members, role, located, True)

    # ------------------------------------------------------------------ unknown words

    def _unknown(self, np: NounPhrase, role: str, words: str | None = None) -> UnknownWord:
        """The error for words the KB has no name like: a use, a place or a thing (also
        for a kind of place the KB knows but this house has none of: "the sofa")."""
        words = words or np.text
        if np.use is not None:
            uses = sorted({key for key, _iri, kind in self.lexicon() if kind == "class"
                           and key.startswith("something to ") and " or " not in key})
            known = join_and([u.removeprefix("something ") for u in uses])
            return UnknownUse(words, role, f"I don't know anything {words.removeprefix('something ')}: "
                              f"no kind of thing in my ontology is for that. I know things {known}."
                              if known else f"I don't know anything {words.removeprefix('something ')}.")
        counted = _COUNTED.match(words)
        if counted and role not in PLACE_ROLES:
            found, singular = self._lookup(counted.group(1))
            if found:
                one = english.a(singular or counted.group(1))
                return CountedThings(words, role, f"I carry one thing at a time and do not count things "
                                     f"out: ask me for {one}, then for the next one.")
        if role in PLACE_ROLES:
            rooms = sorted({r.label for r in self.kb.ask(f"<{ROOM}>").results})
            what = "room or piece of furniture" if role != "room" else "room"
            return UnknownPlace(words, role, f"This house has no {words}: there is no {what} of "
                                f"that name here, and I learn things, not places, from pictures. "
                                f"Its rooms are {join_and(['the ' + r for r in rooms])}.")
        return UnknownWord(words, role)

    def lexicon(self) -> list[tuple[str, str, str]]:
        """The KB's names (normalised name, IRI, kind), read once per grounder."""
        if self._lexicon is None:
            self._lexicon = self.kb.lexicon()
        return self._lexicon

    def suggest(self, words: str, role: str) -> str | None:
        """The name of the KB's lexicon nearest to ``words`` (a misspelling, a near miss:
        "bottel of wine" -> "bottle of wine"; a word spelt as heard: "bokks" -> "book")
        that names something of the ``role``'s type, or None. Near by letters (edit
        distance with transpositions: one edit up to six letters, two above) or alike in
        sound (``homekb.lang.spelling``); by letters first, ties to the closer length."""
        said = " ".join(words.lower().split())
        if len(said) < 3:
            return None
        scored: list[tuple[tuple[int, int, int], str]] = []
        for key in {k for k, _iri, _kind in self.lexicon()}:
            near = nearness(said, key)
            if near is not None:
                scored.append((near, key))
        for _near, key in sorted(scored):
            try:
                self.ground(NounPhrase(key, "the"), role)
            except GroundingError:
                continue
            return key
        return None

    # ------------------------------------------------------------------ helpers

    def _lookup(self, words: str) -> tuple[list[tuple[Entity, str]], str | None]:
        """The entities the words name, and the singular if they were a plural ("books")."""
        found = self._candidates(words)
        if found:
            return found, None
        declared = self._declared_plural(words)
        if declared is not None:  # a world file's plural: for words WordNet does not know
            singular = declared.label or declared.name
            return self._candidates(singular), singular
        from homekb.lang.wordnet import lemma  # WordNet loads only when a word is not found as said

        parts = words.split()
        singular = " ".join(parts[:-1] + [lemma(parts[-1])]) if parts else words
        if singular != words:
            found = self._candidates(singular)
        return found, (singular if found else None)

    def _declared_plural(self, words: str) -> Entity | None:
        """The class whose ``home:plural`` (a world file's ``plural:``) the words are."""
        if self._plurals is None:
            self._plurals = {" ".join(v.value.lower().split()): e
                             for e, v in self.kb.annotation_values(HOME_NS + "plural")}
        return self._plurals.get(" ".join(words.lower().split()))

    def _candidates(self, words: str) -> list[tuple[Entity, str]]:
        individuals = self._known_individuals.get(words)
        if individuals is None:
            individuals = self.kb.candidates(words, kind="individual")
        return [(e, "individual") for e in individuals] + \
            [(e, "class") for e in self.kb.candidates(words, kind="class")]

    def _fits(self, e: Entity, allowed: tuple[str, ...]) -> bool:
        return any(self._member(e.iri, cls, e) for cls in allowed)

    def _member(self, iri: str, cls: str, e: Entity | None = None) -> bool:
        if cls == WAYPOINT:  # rare: asked of a go's destination only, so no fact flag for it
            key = (iri, cls)
            if key not in self._type_cache:
                self._type_cache[key] = self.kb.individual_belongs_to_class(iri, cls)
            return self._type_cache[key]
        f = self.facts.of(e or Entity(iri, "", ""))
        return {GRASPABLE: f.is_graspable, FURNITURE: f.is_furniture, ROOM: f.is_room}[cls]

    def _class_fits(self, c: Entity, allowed: tuple[str, ...]) -> bool:
        key = (c.iri, "class:" + "|".join(allowed))
        if key not in self._type_cache:
            supers = {s.iri for s in self.kb.get_super_classes_of_class_expression(f"<{c.iri}>")}
            supers.add(c.iri)
            self._type_cache[key] = bool(supers & set(allowed))
        return self._type_cache[key]

    def _overlaps(self, c: Entity, allowed: tuple[str, ...]) -> bool:
        """Whether no allowed class is below ``c`` (so ``c`` is not a mere ancestor)."""
        for a in allowed:
            if a not in self._supers:
                self._supers[a] = {s.iri for s in self.kb.get_super_classes_of_class_expression(f"<{a}>")}
            if c.iri in self._supers[a] or c.iri == a:
                return False
        return True

    def _filter_located(self, members: tuple[Entity, ...], where: Referent) -> tuple[Entity, ...]:
        """The members stated or observed to be at one of the places ``where`` denotes."""
        places = {p.iri for p in where.members}
        self.facts.prefetch(members)
        kept = []
        for m in members:
            f = self.facts.of(m)
            at = {k.iri for k in f.known} | ({f.room.iri} if f.room else set())
            if places & at:
                kept.append(m)
        return tuple(kept)


def join_and(items: list[str]) -> str:
    """ "a", "a and b", "a, b and c" """
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def plural(words: str) -> str:
    if words.endswith(("s", "x", "ch", "sh")):
        return words + "es"
    if words.endswith("y") and words[-2:-1] not in "aeiou":
        return words[:-1] + "ies"
    return words + "s"
