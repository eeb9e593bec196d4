"""Questions about the home, answered from the KB: the conversation's question reader.

``read_question(conversation, turn)`` is the conversation's first reader
(``homekb.dialog.conversation.READERS``): it takes a sentence the question grammar parses
(``homekb.lang.questions``) and leaves any other (a command: "Can you bring me the book?",
a statement, a question of the memory reader: "Where was the soda at 10:00?") to the next
reader (None). ``read_unparsed_question``, the last reader before commands, takes a
sentence that opens like a question ("where ...", "how many ...") that no reader took, and
says where it did not understand it.

The answer's things are grounded exactly as a command's (``homekb.lang.grounding``), and
everything it says comes from the reasoner, through the facade: the facts of each thing
(``KnowledgeBase.facts``: stated and observed places, default places by the class axioms),
the things on or in a place, the class chain and the gloss. Each item of the answer says
whether it is known (a fact), believed from a default rule, or unknown, and so does the
sentence ("I don't know where the salad bowl is"), so nothing is invented. A subject that
names several things ("Where is the cup?" with two cups) is answered for each, told
apart by colour when their names are the same: an answer costs nothing to give whole,
where a question back costs the user a turn.

"Why the shelf?" is answered from the last plan of the same conversation: which subtask
went where, and why that place: the fact the KB holds, the default-location rule of the
object's class (and which class axiom's filler the place is), or the user's answer.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field
from typing import Protocol

from homekb.api.goals import Interpretation, Referent
from homekb.api.home_answer import AnswerItem, HomeAnswer
from homekb.api.questions import User
from homekb.api.questions.memory_conflict import ago
from homekb.api.types import Entity, Facts
from homekb.api.vocab import HOME_NS
from homekb.dialog.confirm import confirm_word
from homekb.dialog.home_words import (a, are, count_phrase, is_container, is_mass, is_plural, join_and, join_or_words, plural_of,
                                      upper_first)
from homekb.kb.knowledge import KnowledgeBase
from homekb.lang import scope
from homekb.lang.grounding import Grounder, GroundingError, UnknownWord, WrongType
from homekb.lang.phrases import NounPhrase
from homekb.lang.query import MAX_ROWS
from homekb.lang.questions import ParsedQuestion, QuestionSyntaxError, looks_like_question, parse_question



class Turns(Protocol):
    """What a reader needs of a conversation's context (``dialog.conversation.Context``)."""

    turns: list[Interpretation]


class Conversation(Protocol):
    """What a reader needs of the conversation (``dialog.conversation.Conversation``, which
    imports this module to register its readers: named here, not imported)."""

    kb: KnowledgeBase
    context: Turns


class Turn(Protocol):
    """What a reader needs of one sentence (``dialog.conversation.Turn``)."""

    text: str
    user: User

__all__ = ["HomeQuestions", "QuestionRefused", "read_question", "read_unparsed_question"]

RDFS_COMMENT = "http://www.w3.org/2000/01/rdf-schema#comment"
SENSE = HOME_NS + "wordnetSense"
PERSON = "http://knowrob.org/kb/knowrob.owl#Person"
TOP_CLASSES = {"http://www.w3.org/2002/07/owl#Thing", "http://knowrob.org/kb/knowrob.owl#SpatialThing"}
PEOPLE_WORDS = frozenset("people person persons someone somebody anyone anybody everyone everybody "
                         "man woman men women child children kid kids guest guests".split())
#: at most this many things are named one by one in an answer
MAX_NAMED = 8
#: at most this many classes of the chain above a class are said
MAX_CHAIN = 4


class QuestionRefused(Exception):
    """A question the robot understood but will not answer (people), with the reason."""


def read_question(conversation: Conversation, turn: Turn) -> Interpretation | None:
    """The conversation's question reader: a question the grammar parses, answered (or
    declined with the reason: people); None for any other sentence."""
    try:
        parsed = parse_question(turn.text, explain=False)
    except QuestionSyntaxError:
        return None
    result = Interpretation(command=turn.text, kind="question")
    try:
        answer = HomeQuestions(conversation.kb, conversation.context.turns, result, turn.user).answer(parsed)
    except QuestionRefused as exc:
        result.message = str(exc)
        return result
    result.answer = answer
    result.ok = True
    result.message = answer.text
    return result


def read_unparsed_question(conversation: Conversation, turn: Turn) -> Interpretation | None:
    """The reader after every other but commands: a sentence that opens like a question
    about the home ("where ...", "how many ...") that no reader took is a question not
    understood, said with where (not a command refused for its verb "where")."""
    if not turn.text.strip() or not looks_like_question(turn.text):
        return None
    try:
        parse_question(turn.text)
    except QuestionSyntaxError as exc:
        return Interpretation(command=turn.text, kind="question", message=str(exc))
    return None  # it parses: read_question answers it when it comes first


@dataclass
class HomeQuestions:
    """Answers parsed questions over one KB, with the earlier turns of the conversation
    ("where is it?", "why the shelf?") and the interpretation whose steps it records."""

    kb: KnowledgeBase
    turns: list[Interpretation] = field(default_factory=list)
    result: Interpretation | None = None
    user: User | None = None
    grounder: Grounder = None  # type: ignore[assignment]
    _inside_pairs: set[tuple[str, str]] | None = None
    _many: bool = False
    _fillers: dict[tuple[str, ...], dict[str, str]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.grounder is None:
            self.grounder = Grounder(self.kb)
        if self.result is None:
            self.result = Interpretation(command="", kind="question")

    def answer(self, q: ParsedQuestion) -> HomeAnswer:
        answer = {"where": self._where, "place_check": self._where, "usual_place": self._usual,
                  "contents": self._contents, "exists": self._exists, "count": self._exists,
                  "definition": self._definition, "why": self._why}[q.kind](q)
        return dataclasses.replace(answer, text=self._possessives(answer))

    def _possessives(self, answer: HomeAnswer) -> str:
        """"Anna's mug is on the mug rack", not "The anna's mug": a name that starts with
        a possessive ("anna's mug", "ben's room") takes no article, unless it is the name
        of a kind of thing ("rubik's cube": the KB has a class by that name)."""
        text = answer.text
        labels = {e.label for i in answer.items for e in (i.entity, i.place, i.room) if e is not None}
        labels |= {e.label for e in (answer.place, answer.subject_entity) if e is not None}
        for label in sorted(labels, key=len, reverse=True):
            first = label.split()[0] if label.split() else ""
            if not first.endswith("'s") or len(label.split()) < 2 or self.kb.candidates(label, kind="class"):
                continue
            for article in ("the", "a", "an"):
                text = text.replace(f"{article} {label}", label)
                text = text.replace(f"{article.capitalize()} {label}", upper_first(label))
        return text

    # ------------------------------------------------------------------ grounding

    def _step(self, kind: str, text: str) -> None:
        self.result.record.add(kind, text)

    def _subject(self, q: ParsedQuestion, kind: str) -> tuple[Referent | None, HomeAnswer | None]:
        """The subject's referent (its own place, if said, left out: the question's place
        is filtered here, not by the grounder, which keeps a named thing said elsewhere),
        or the answer that says the word is unknown."""
        np = q.subject
        assert np is not None
        if np.pronoun:
            ref = self._antecedent()
            if ref is None:
                raise QuestionRefused(f"'{np.text}' has nothing to refer to: say which thing, "
                                      'for example "Where is the book?"')
            return ref, None
        if np.text in PEOPLE_WORDS:
            raise QuestionRefused(_PEOPLE)
        bare = dataclasses.replace(np, location=None)
        try:
            ref = self._ground(bare, "object")
        except UnknownWord as exc:
            said = q.text[np.span[0]:np.span[1]]
            named = said.split()[-1][:1].isupper() if said.split() else False
            bare_name = np.determiner is None and scope.only_person(exc.words)
            if (named or bare_name) and scope.is_person(exc.words, said, first=q.text[:np.span[0]].strip() == "",
                                                        article=np.determiner is not None):
                # "where is Michael?": a name, no word to teach. A capitalised word, or one
                # WordNet files only under people ("where is michael"): its senses make a
                # person of "dog" (a frump) too, so not any word with a person sense.
                raise QuestionRefused(_PEOPLE) from None
            meant = self._did_you_mean(exc.words, "object")
            if meant is None:
                return None, self._unknown(kind, exc.words)
            ref = self._ground(dataclasses.replace(bare, text=meant), "object")
        except WrongType:
            try:
                ref = self._ground(bare, "location")
            except GroundingError as exc:
                if self._is_person(bare):
                    raise QuestionRefused(_PEOPLE) from None
                other = self.kb.candidates(bare.text, kind="individual")
                if not other:
                    return None, HomeAnswer(kind, np.text, f"{upper_first(str(exc))}.",
                                            (AnswerItem(status="unknown"),))
                # "where is the robot?": neither a thing to pick up nor a place, still somewhere
                ref = Referent(bare.text, "individual" if len(other) == 1 else "class", other[0],
                               tuple(other), "object")
        self._step("check", f"Ground '{np.text}': " + (ref.entity.label if ref.kind == "individual"
                                                        else f"{len(ref.members)} {plural_of(ref.words)}"))
        return ref, None

    def _ground(self, np: NounPhrase, role: str) -> Referent:
        """The grounder's referent. Its refusal of a class of the wrong type ("the sofa" as
        a thing to pick up, in a house with no sofa) raised TypeError (a local name
        shadowed its ``plural``), reported to the grounder's owner: here it is WrongType."""
        try:
            return self.grounder.ground(np, role)
        except TypeError:
            raise WrongType(f"{np.text} is not {role}") from None

    def _did_you_mean(self, words: str, role: str) -> str | None:
        """The KB's name nearest to a word it does not know ("bottel of wine"), if the user
        says yes to "Did you mean the bottle of wine?" (asked twice at most, the second time
        asking for yes or no); None without a near name or for anything but yes."""
        suggestion = self.grounder.suggest(words, role)
        if suggestion is None or self.user is None:
            return None
        return suggestion if confirm_word(self.user, self.result.record, words, suggestion) else None

    def _is_person(self, np: NounPhrase) -> bool:
        return any(self.kb.individual_belongs_to_class(e.iri, PERSON)
                   for e in self.kb.candidates(np.text, kind="individual"))

    def _place(self, np: NounPhrase) -> Referent | HomeAnswer:
        if np.pronoun:
            return HomeAnswer("contents", np.text, f"Which place do you mean by '{np.text}'? Say it, for "
                              'example "What is on the dining table?".', (AnswerItem(status="unknown"),))
        try:
            return self._ground(np, "location")
        except UnknownWord as exc:
            meant = self._did_you_mean(exc.words, "location")
            if meant is not None:
                return self._ground(dataclasses.replace(np, text=meant), "location")
            return HomeAnswer("contents", np.text, f"I don't know a place called the '{exc.words}'.",
                              (AnswerItem(status="unknown"),))
        except GroundingError as exc:
            return HomeAnswer("contents", np.text, f"{upper_first(str(exc))}.", (AnswerItem(status="unknown"),))

    def _antecedent(self) -> Referent | None:
        """What "it" means: the subject of the last question, or the object of the last command."""
        for turn in reversed(self.turns):
            if turn.answer is not None and getattr(turn.answer, "subject_entity", None) is not None:
                e = turn.answer.subject_entity
                return self.grounder.ground(NounPhrase(e.label or e.name), "object") \
                    if e.label else None
            for goal in reversed(turn.goals):
                if goal.object is not None:
                    return goal.object.referent
        return None

    def _unknown(self, kind: str, words: str) -> HomeAnswer:
        self._step("check", f"No concept for '{words}' in the KB")
        text = (f"I don't know what {a(words)} {are(words)}. You can teach me with a picture: "
                f"'homekb learn --name {words.split()[-1]} --image PICTURE'.")
        return HomeAnswer(kind, words, text, (AnswerItem(status="unknown"),))

    # ------------------------------------------------------------------ naming things

    def _names(self, members: tuple[Entity, ...]) -> dict[str, str]:
        """How to name each thing: its label, with its colour where two share a label."""
        labels = [m.label or m.name for m in members]
        if len(set(labels)) < len(labels):
            self.grounder.facts.prefetch(members)
        out = {}
        for m, label in zip(members, labels):
            if labels.count(label) > 1:
                colours = self.grounder.facts.of(m).colours
                out[m.iri] = f"{colours[0]} {label}" if colours else label
            else:
                out[m.iri] = label
        return out

    def _where_text(self, item: AnswerItem, said_room: bool = True) -> str:
        """"on the kitchen table in the kitchen", "in the fridge", "in the living room"."""
        if item.place is None:
            return ""
        prep = {"isInside": "in", "locatedIn": "in", "inRoom": "in"}.get(item.relation, "on")
        if item.relation == "hasDefaultLocation" and is_container(item.place.label):
            prep = "in"
        if item.room is not None and item.place.iri == item.room.iri:
            prep = "in"  # a room: "in the kitchen", whatever the fact's property
        text = f"{prep} the {item.place.label}"
        if said_room and item.room is not None and item.room.iri != item.place.iri \
                and item.room.label not in item.place.label:
            text += f" in the {item.room.label}"
        return text

    # ------------------------------------------------------------------ where

    def _located(self, obj: Entity, f: Facts) -> list[AnswerItem]:
        """Where the KB knows ``obj`` is (one item per place), else where it usually is
        (status default), else one unknown item."""
        if f.known:
            self.grounder.facts.prefetch(f.known)
            inside = self._inside(obj)
            return [AnswerItem(obj, p, self._room_of(p), "isInside" if (obj.iri, p.iri) in inside else "isOn",
                               "known", 1) for p in f.known]
        if f.room is not None:
            return [AnswerItem(obj, f.room, f.room, "locatedIn", "known", 1)]
        if f.defaults:
            because = self._because(obj, f)
            return [AnswerItem(obj, p, room, "hasDefaultLocation", "default", 1, because.get(p.iri, ""))
                    for p, room in f.defaults]
        return [AnswerItem(obj, status="unknown", count=1)]

    def _prefetch(self, members: tuple[Entity, ...]) -> None:
        """The facts of the things and of their known places, in two calls (not one per
        thing); with several things known somewhere, their isInside pairs in one more."""
        facts = self.grounder.facts
        facts.prefetch(members)
        facts.prefetch([p for m in members for p in facts.of(m).known])
        self._many = sum(1 for m in members if facts.of(m).known) > 3

    def _inside(self, obj: Entity) -> set[tuple[str, str]]:
        """(thing, place) pairs of known isInside facts (the facts' other known places are
        isOn): for one thing, its own known locations; for many, one query for the house."""
        if not self._many:
            return {(obj.iri, p.iri) for p, prop in self.kb.known_locations(obj.iri) if prop.name == "isInside"}
        if self._inside_pairs is None:
            rows = self.kb.query("triple(X, home:isInside, P)", limit=MAX_ROWS).rows
            self._inside_pairs = {(r[0].iri, r[1].iri) for r in rows
                                  if isinstance(r[0], Entity) and isinstance(r[1], Entity)}
        return self._inside_pairs

    def _because(self, obj: Entity, f: Facts) -> dict[str, str]:
        """Each default place's class-axiom filler (what makes it a default place), asked
        once per set of default places (things of one kind share them)."""
        key = tuple(p.iri for p, _ in f.defaults)
        if key not in self._fillers:
            self._fillers[key] = {c.place.iri: c.because.label if c.because else ""
                                  for c in self.kb.default_locations(obj.iri)}
        return self._fillers[key]

    def _room_of(self, place: Entity) -> Entity | None:
        f = self.grounder.facts.of(place)
        return place if f.is_room else f.room

    def _where(self, q: ParsedQuestion) -> HomeAnswer:
        kind = "where"
        ref, unknown = self._subject(q, kind)
        if unknown is not None:
            return unknown
        assert ref is not None
        if q.kind == "place_check" and q.place is not None:
            return self._check_place(q, ref)
        members = ref.members
        if not members:
            return HomeAnswer(kind, ref.words, f"I know of no {ref.words} in this house.",
                              (AnswerItem(ref.entity, status="unknown"),), ref.entity)
        facts = self.grounder.facts
        self._prefetch(members)
        if all(facts.of(m).is_room or facts.of(m).is_furniture for m in members):
            return self._where_place(ref)
        names = self._names(members)
        items: list[AnswerItem] = []
        sentences = []
        for m in members[:MAX_NAMED]:
            found = self._located(m, facts.of(m))
            sentence = self._where_sentence(names[m.iri], found)
            if len(members) <= 3 and found[0].status == "known":
                found, how = self._told_or_seen(m, found)
                sentence = sentence[:-1] + how + "." if how else sentence
            items.extend(found)
            sentences.append(sentence)
        self._step("check", "Check where " + join_and([f"the {names[m.iri]}" for m in members[:MAX_NAMED]])
                   + f" {'is' if len(members) == 1 else 'are'}")
        if len(members) > MAX_NAMED:
            sentences.append(f"and {len(members) - MAX_NAMED} more.")
        text = " ".join(sentences)
        if len(members) > 1:
            lead = f"There are {len(members)} {plural_of(ref.words)}" if not is_mass(ref.words) \
                else f"There is {ref.words} in {len(members)} places"
            text = lead + ": " + "; ".join(x[0].lower() + x[1:].rstrip(".") for x in sentences) + "."
        return HomeAnswer(kind, ref.words, text, tuple(items), ref.entity)

    def _told_or_seen(self, obj: Entity, found: list[AnswerItem]) -> tuple[list[AnswerItem], str]:
        """Who says the thing is where the KB believes it now: the user ("you told me so ten
        minutes ago") or the robot ("I saw it there just now"), from the memory's best
        belief (``KnowledgeBase.beliefs``); nothing for the house's description as given."""
        beliefs = self.grounder.facts.of(obj).beliefs  # the facts carry the memory's beliefs, best first
        best = next((b for b in beliefs if b.place is not None and b.is_open), None)
        if best is None or best.source not in ("said", "saw"):
            return found, ""
        when = f" {ago(time.time() - best.since)}" if best.since else ""
        how = f": you told me so{when}" if best.source == "said" else f": I saw {_it(obj.label)} there{when}"
        because = "you said so" if best.source == "said" else "I saw it"
        return [dataclasses.replace(i, because=because) if i.place is not None and i.place.iri == best.place.iri
                else i for i in found], how

    def _where_sentence(self, name: str, items: list[AnswerItem]) -> str:
        subject = f"The {name}"
        if items[0].status == "known":
            return f"{subject} {are(name)} " + join_and([self._where_text(i) for i in items]) + "."
        if items[0].status == "default":
            because = items[0].because
            rule = (f" ({plural_of(name) if not is_plural(name) and not is_mass(name) else name} usually go"
                    f" {'in' if is_container(because) else 'on'} {a(because)})") if because else ""
            return (f"I don't know where the {name} {are(name)} now; it {'is' if not is_plural(name) else 'are'} "
                    "usually " + join_or_words([self._where_text(i) for i in items]) + rule + ".") \
                .replace(" it are ", " they are ")
        return f"I don't know where the {name} {are(name)}: nobody has told me and I have not seen {_it(name)}."

    def _where_place(self, ref: Referent) -> HomeAnswer:
        """"Where is the sofa?": a piece of furniture is in a room; a room is a room."""
        items, parts = [], []
        for m in ref.members[:MAX_NAMED]:
            f = self.grounder.facts.of(m)
            if f.is_room:
                items.append(AnswerItem(m, m, m, "", "known", 1))
                parts.append(f"The {m.label} is a room of this house.")
            elif f.room is not None:
                items.append(AnswerItem(m, f.room, f.room, "locatedIn", "known", 1))
                parts.append(f"The {m.label} {are(m.label)} in the {f.room.label}.")
            else:
                items.append(AnswerItem(m, status="unknown", count=1))
                parts.append(f"I don't know which room the {m.label} is in.")
        return HomeAnswer("where", ref.words, " ".join(dict.fromkeys(parts)), tuple(items), ref.entity)

    def _check_place(self, q: ParsedQuestion, ref: Referent) -> HomeAnswer:
        """"Is the milk in the fridge?": yes (known), probably (its default place), no (it is
        known elsewhere: where), or I don't know."""
        where = self._place(q.place.phrase)
        if isinstance(where, HomeAnswer):
            return dataclasses.replace(where, kind="where", subject=ref.words)
        places = {p.iri for p in where.members}
        facts = self.grounder.facts
        self._prefetch(ref.members)
        items, yes, maybe = [], [], []
        names = self._names(ref.members)
        for m in ref.members:
            found = self._located(m, facts.of(m))
            items.extend(found)
            at = [i for i in found if i.place is not None and (i.place.iri in places or
                                                               (i.room is not None and i.room.iri in places))]
            if at and at[0].status == "known":
                yes.append(m)
            elif at:
                maybe.append(m)
        said = where.describe() if where.kind == "individual" else f"the {where.words}"
        prep = q.place.preposition
        if yes:
            text = f"Yes, the {names[yes[0].iri]} {are(names[yes[0].iri])} {prep} {said}."
        elif maybe:
            text = (f"Probably: I have not seen the {names[maybe[0].iri]} there, but "
                    f"{'they are' if is_plural(names[maybe[0].iri]) else 'it is'} usually {prep} {said}.")
        else:
            known = [i for i in items if i.status == "known"]
            if known:
                text = f"No, as far as I know the {names[known[0].entity.iri]} {are(names[known[0].entity.iri])} " \
                       + self._where_text(known[0]) + "."
            else:
                text = f"I don't know: I don't know where the {ref.words} {are(ref.words)}."
        return HomeAnswer("where", ref.words, text, tuple(items), ref.entity, where.entity)

    # ------------------------------------------------------------------ usual place

    def _usual(self, q: ParsedQuestion) -> HomeAnswer:
        kind = "usual_place"
        ref, unknown = self._subject(q, kind)
        if unknown is not None:
            return unknown
        assert ref is not None
        facts = self.grounder.facts
        self._prefetch(ref.members)
        items: list[AnswerItem] = []
        for m in ref.members:
            f = facts.of(m)
            if f.defaults:
                because = self._because(m, f)
                items.extend(AnswerItem(m, p, room, "hasDefaultLocation", "default", 1, because.get(p.iri, ""))
                             for p, room in f.defaults)
        if not ref.members and ref.kind == "class":
            items = self._class_usual(ref.entity)
        self._step("infer", f"Infer where {ref.describe()} usually {'is' if ref.unique else 'are'}")
        label = ref.entity.label or ref.words
        if ref.kind == "individual":
            subject, verb = f"The {label}", ("go" if is_plural(label) else "goes")
        else:
            label = ref.words
            subject, verb = upper_first(label if is_mass(label) else plural_of(label)), \
                ("goes" if is_mass(label) else "go")
        if not items:
            known = [i for m in ref.members[:MAX_NAMED] for i in self._located(m, facts.of(m)) if i.status == "known"]
            text = f"I don't know of a usual place for {subject[0].lower() + subject[1:]}."
            if known:
                text += " Right now: " + join_and([f"the {self._names(ref.members)[i.entity.iri]} "
                                                   f"{are(i.entity.label)} " + self._where_text(i) for i in known[:MAX_NAMED]]) + "."
            return HomeAnswer(kind, ref.words, text, tuple(known) or (AnswerItem(ref.entity, status="unknown"),),
                              ref.entity)
        places = list(dict.fromkeys(self._where_text(i) for i in items))
        because = list(dict.fromkeys(i.because for i in items if i.because))
        text = f"{subject} usually {verb} " + join_or_words(places) + "."
        if because:
            text = text[:-1] + f" ({'its' if ref.kind == 'individual' and not is_plural(label) else 'their'} " \
                "default location: " + join_or_words([a(b) for b in because]) + ")."
        if ref.kind == "individual" and facts.of(ref.entity).known:
            now = self._located(ref.entity, facts.of(ref.entity))
            text += f" Right now it is {self._where_text(now[0])}."
        return HomeAnswer(kind, ref.words, text, tuple(items), ref.entity)

    def _class_usual(self, cls: Entity) -> list[AnswerItem]:
        """Where things of a class usually go when the house has none of them ("Where do
        mugs go?" with no mug): the class axioms' places, read from the class itself
        (home_knowledge:class_default_location/3), each a default, never a thing's place."""
        found = self.kb.default_locations(cls.iri)
        if found:
            self._step("infer", f"No {cls.label or cls.name} in this house: the usual places of the class "
                       + join_or_words([f"the {c.place.label}" for c in found]))
        return [AnswerItem(cls, c.place, c.room, "hasDefaultLocation", "default", 1,
                           c.because.label if c.because else "") for c in found]

    # ------------------------------------------------------------------ contents

    def _contents(self, q: ParsedQuestion) -> HomeAnswer:
        assert q.place is not None
        where = self._place(q.place.phrase)
        if isinstance(where, HomeAnswer):
            return where
        items: list[AnswerItem] = []
        parts = []
        if not where.members:
            return HomeAnswer("contents", where.words, f"I know of no {where.words} in this house.",
                              (AnswerItem(where.entity, status="unknown"),), None, where.entity)
        for p in where.members[:MAX_NAMED]:
            f = self.grounder.facts.of(p)
            things = self._things_at(p, f.is_room)
            self._step("check", f"Check what is known to be {'in' if f.is_room else q.place.preposition} "
                       f"the {p.label}: {len(things)} things")
            room = p if f.is_room else f.room
            for thing, rel in things:
                items.append(AnswerItem(thing, p, room, rel, "known", 1))
            usual_kinds = [] if f.is_room else self._usually_at(p, {t.iri for t, _ in things})
            usual = [t for t, _ in usual_kinds]
            # what a default puts here is a belief about a kind of thing: one item per class
            # (status default), its things of unknown place named in ``because``
            by_class: dict[str, tuple[Entity, list[Entity]]] = {}
            for thing, cls in usual_kinds:
                by_class.setdefault(cls.iri, (cls, []))[1].append(thing)
            for cls, members in by_class.values():
                items.append(AnswerItem(cls, p, room, "hasDefaultLocation", "default", len(members),
                                        join_and([m.label or m.name for m in members])))
            names = self._names(tuple(t for t, _ in things) + tuple(usual))
            prep = "in" if f.is_room or all(r == "isInside" for _, r in things) and things else q.place.preposition
            if not things and usual and is_container(p.label):
                prep = "in"
            said = f"the {p.label}" + (f" in the {room.label}" if len(where.members) > 1 and room is not None
                                       and room.iri != p.iri and room.label not in p.label else "")
            also = ""
            if usual:
                listed_usual = [names[t.iri] if _owned(names[t.iri]) else a(names[t.iri]) for t in usual[:MAX_NAMED]]
                if len(usual) > MAX_NAMED:
                    listed_usual.append(f"{len(usual) - MAX_NAMED} more things")
                go = "goes" if len(usual) == 1 and not is_plural(names[usual[0].iri]) else "go"
                also = (f" {upper_first(join_and(listed_usual))} usually {go} there"
                        + (" too" if things else "") + ", but I don't know where "
                        + ("it is" if len(usual) == 1 and not is_plural(names[usual[0].iri]) else "they are")
                        + " now.")
            if not things:
                parts.append(f"I know of nothing {prep} {said}." + also)
                continue
            listed = [a(names[t.iri]) for t, _ in things[:MAX_NAMED * 2]]
            if len(things) > MAX_NAMED * 2:
                listed.append(f"{len(things) - MAX_NAMED * 2} more things")
            first = names[things[0][0].iri]
            # "there is milk and orange juice", "there are a cup and an orange"
            verb = "are" if is_plural(first) or (len(things) > 1 and not is_mass(first)) else "is"
            parts.append(f"{upper_first(prep)} {said} there {verb} " + join_and(listed) + "." + also)
        return HomeAnswer("contents", q.place.phrase.text, " ".join(parts), tuple(items), None, where.entity,
                          sum(1 for i in items if i.status == "known"))  # what is known there, not what usually is

    def _usually_at(self, place: Entity, known_here: set[str]) -> list[tuple[Entity, Entity]]:
        """(thing, its class) for the things a default puts at a piece of furniture (the
        class axioms read backwards by the reasoner: ``usual_at/2``) whose place now nobody
        knows: said as usually there, never as there. A thing known elsewhere is not
        usually here now."""
        rows = self.kb.query(f"usual_at(<{place.iri}>, X), has_type(X, C)").rows
        kinds: dict[str, tuple[Entity, Entity]] = {}
        for thing, cls in rows:  # one class per thing: the one its name ends with ("cookbook": Book)
            if not (isinstance(thing, Entity) and isinstance(cls, Entity)) or thing.iri in known_here:
                continue
            if thing.iri not in kinds or _named_for(thing, cls) and not _named_for(*kinds[thing.iri]):
                kinds[thing.iri] = (thing, cls)
        facts = self.grounder.facts
        facts.prefetch([t for t, _ in kinds.values()])
        usual = [(t, c) for t, c in kinds.values() if not facts.of(t).known and facts.of(t).room is None]
        if usual:
            self._step("infer", f"Infer what usually is at the {place.label} (its default location): "
                       + join_and([t.label or t.name for t, _ in usual]))
        return sorted(usual, key=lambda tc: tc[0].label or tc[0].name)

    def _things_at(self, place: Entity, is_room: bool) -> list[tuple[Entity, str]]:
        """The things the KB knows to be on or in a piece of furniture, or in a room."""
        if is_room:
            found = self.kb.ask(f"GraspableObject and (locatedIn value <{place.iri}>)").results
            return [(e, "locatedIn") for e in found]
        out: list[tuple[Entity, str]] = []
        for prop in ("isOn", "isInside"):
            rows = self.kb.query(f"triple(X, home:{prop}, <{place.iri}>)").rows
            out.extend((r[0], prop) for r in rows if isinstance(r[0], Entity))
        seen: dict[str, tuple[Entity, str]] = {}
        for e, prop in out:
            seen.setdefault(e.iri, (e, prop))
        return sorted(seen.values(), key=lambda t: t[0].label)

    # ------------------------------------------------------------------ exists / how many

    def _exists(self, q: ParsedQuestion) -> HomeAnswer:
        """"Is there any milk?", "How many cups are in the kitchen?": the things of the
        subject's kind the KB knows, at the place asked about when one is; those believed
        there by default are "probably"; those of unknown place are said to be unknown."""
        kind = "exists" if q.kind == "exists" else "count"
        if q.subject is None:  # "how many things are in the fridge": what is known there
            answer = self._contents(q)
            n = answer.count or 0
            text = answer.text if not n else \
                f"{'There is one thing' if n == 1 else f'There are {n} things'}: " + answer.text[:1].lower() + answer.text[1:]
            return dataclasses.replace(answer, kind="count", text=text, count=n)
        ref, unknown = self._subject(q, kind)
        if unknown is not None:
            return unknown
        assert ref is not None
        located = q.place or (q.subject.location if q.subject is not None else None)
        where = self._place(located.phrase) if located is not None else None
        if isinstance(where, HomeAnswer):
            return dataclasses.replace(where, kind=kind, subject=ref.words)
        facts = self.grounder.facts
        self._prefetch(ref.members)
        label = ref.words if ref.kind == "class" else (ref.entity.label or ref.words)
        names = self._names(ref.members)
        per = {m.iri: self._located(m, facts.of(m)) for m in ref.members}
        first = {iri: found[0] for iri, found in per.items()}
        if where is None:
            said = ""
            counted = list(ref.members)
            maybe: list[Entity] = []
        else:
            places = {p.iri for p in where.members}

            def at(i: AnswerItem) -> bool:
                return i.place is not None and (i.place.iri in places or (i.room is not None and i.room.iri in places))
            counted = [m for m in ref.members if per[m.iri][0].status == "known" and any(at(i) for i in per[m.iri])]
            maybe = [m for m in ref.members if per[m.iri][0].status == "default" and any(at(i) for i in per[m.iri])]
            said = f" {located.preposition} " + (where.describe() if where.kind == "individual" else f"the {where.words}")
        n = len(counted)
        self._step("check", f"Count {plural_of(ref.words)}{said}: {n}"
                   + (f", {len(maybe)} more by their default place" if maybe else ""))
        mass, many = is_mass(label), is_plural(label)

        def described(m: Entity) -> str:
            i = first[m.iri]
            if i.status == "known":
                return f"the {names[m.iri]} " + self._where_text(i, said_room=not said)
            if i.status == "default":
                return f"the {names[m.iri]}, whose place I don't know (usually " + self._where_text(i) + ")"
            return f"the {names[m.iri]}, whose place I don't know"

        if n:
            items = tuple(i for m in counted for i in per[m.iri])
            listing = join_and([described(m) for m in counted[:MAX_NAMED]])
            if len(counted) > MAX_NAMED:
                listing += f" and {len(counted) - MAX_NAMED} more"
            if mass or many or n == 1:
                thing = label if mass or many else (a(label) if kind == "exists" else count_phrase(1, label))
                i = first[counted[0].iri]
                where_said = said or (" " + self._where_text(i) if i.status == "known" else "")
                head = f"there {'are' if many else 'is'} {thing}{where_said}"
                text = ("Yes, " if kind == "exists" else "") + head
                text = upper_first(text) + ("" if i.status == "known" or said else
                                            ", but I don't know where" + (f" (usually {self._where_text(i)})"
                                                                          if i.status == "default" else ""))
                text += "."
            else:
                head = f"there are {count_phrase(n, label)}{said}"
                text = upper_first(("Yes, " if kind == "exists" else "") + head) + f": {listing}."
            return HomeAnswer(kind, ref.words, text, items, ref.entity,
                              where.entity if where is not None else None, n)
        if maybe:
            places_said = join_or_words(list(dict.fromkeys(self._where_text(first[m.iri]) for m in maybe)))
            what = label if mass or many else (a(label) if len(maybe) == 1 else count_phrase(len(maybe), label))
            text = (f"Probably: I have not seen {what}{said}, but "
                    f"{'it is' if len(maybe) == 1 and not many else 'they are'} usually {places_said}.")
            items = tuple(i for m in maybe for i in per[m.iri])
            return HomeAnswer(kind, ref.words, text, items, ref.entity, where.entity if where else None, 0)
        none = f"there {'is' if mass else 'are'} {count_phrase(0, label)}{said}"
        if not ref.members:
            none += " in this house" if not said else ""
        text = ("No, as far as I know " if kind == "exists" else "As far as I know ") + none + "."
        elsewhere = [m for m in ref.members if first[m.iri].status == "known"]
        if elsewhere:
            text += " " + upper_first(join_and([f"the {names[m.iri]} {are(names[m.iri])} "
                                                + self._where_text(first[m.iri]) for m in elsewhere[:MAX_NAMED]])) + "."
        lost = [m for m in ref.members if first[m.iri].status != "known"]
        if lost:
            text += f" I don't know where the {names[lost[0].iri] if len(lost) == 1 else plural_of(label)} " \
                    f"{are(names[lost[0].iri]) if len(lost) == 1 else 'are'}, though."
        items = tuple(i for m in ref.members for i in per[m.iri]) or (AnswerItem(ref.entity, status="unknown"),)
        return HomeAnswer(kind, ref.words, text, items, ref.entity, where.entity if where else None, 0)

    # ------------------------------------------------------------------ what is a X

    def _definition(self, q: ParsedQuestion) -> HomeAnswer:
        kind = "definition"
        np = q.subject
        assert np is not None
        if np.pronoun:
            ref = self._antecedent()
            if ref is None:
                raise QuestionRefused(f"'{np.text}' has nothing to refer to: say which thing.")
            words = ref.words
        else:
            words = np.text
        found, singular = self.grounder._lookup(words)
        if singular is not None:
            words = singular
        if not found:
            if words in PEOPLE_WORDS:
                raise QuestionRefused(_PEOPLE)
            return self._unknown(kind, words)
        classes = [e for e, k in found if k == "class"]
        individuals = [e for e, k in found if k == "individual"]
        definite = np.determiner in ("the", "my", "this", "that", "your", "our")
        if individuals and (definite or not classes):
            return self._what_individual(words, individuals)
        cls = classes[0]
        chain = self._chain(cls)
        gloss, source = self._gloss(cls)
        self._step("check", f"Look up the class {cls.label}: " + " < ".join(c.label for c in chain))
        members = self.kb.ask(f"<{cls.iri}>").results
        kinds = ", ".join(a(c.label) for c in chain[:MAX_CHAIN])
        text = f"{upper_first(a(words))} {are(words)} " + (f"a kind of {chain[0].label}" if chain else "a thing I know")
        if len(chain) > 1:
            text += " (" + ", ".join(c.label for c in chain[1:MAX_CHAIN]) + ")"
        text += "."
        if gloss:
            text += f" {source}: {gloss}."
        if members:
            text += f" I know of {count_phrase(len(members), cls.label or words)} in this house." \
                if not is_mass(cls.label or words) else " There is some in this house."
        item = AnswerItem(cls, status="known", count=len(members), classes=tuple(chain), gloss=gloss,
                          because=kinds)
        return HomeAnswer(kind, words, text, (item,), cls, count=len(members))

    def _what_individual(self, words: str, individuals: list[Entity]) -> HomeAnswer:
        parts, items = [], []
        for e in individuals[:MAX_NAMED]:
            cls = self.kb.get_first_type_of_individual(e.iri, True) if hasattr(self.kb, "get_first_type_of_individual") else None
            chain = ([cls] + self._chain(cls)) if cls is not None else []
            gloss, source = self._gloss(cls) if cls is not None else ("", "")
            what = a(cls.label) if cls is not None else "a thing"
            parts.append(f"The {e.label} is {what}" + (f" ({source}: {gloss})" if gloss else "") + ".")
            items.append(AnswerItem(e, status="known", count=1, classes=tuple(chain[:MAX_CHAIN + 1]), gloss=gloss))
        return HomeAnswer("definition", words, " ".join(parts), tuple(items), individuals[0], count=len(individuals))

    def _chain(self, cls: Entity) -> list[Entity]:
        """The classes above ``cls``, nearest first (the first stated superclass each time),
        up to a top class."""
        chain: list[Entity] = []
        seen = {cls.iri}
        current = cls
        for _ in range(MAX_CHAIN + 2):
            ups = [s for s in self.kb.get_super_classes_of_class(f"<{current.iri}>", direct=True)
                   if s.iri not in seen and s.iri not in TOP_CLASSES]
            if not ups:
                break
            current = ups[0]
            seen.add(current.iri)
            chain.append(current)
        return chain

    def _gloss(self, cls: Entity) -> tuple[str, str]:
        """The class's gloss and where it comes from: its rdfs:comment (a learned class keeps
        its sense's gloss there), its WordNet sense, else WordNet's first sense of its label."""
        rows = self.kb.query(f"triple(<{cls.iri}>, rdfs:comment, G)").rows
        for row in rows:
            value = getattr(row[0], "value", None)
            if value:
                return str(value), "WordNet" if self._sense(cls) else "In the ontology"
        try:
            # WordNet loads (seconds) only when a class has no gloss of its own
            from homekb.lang.wordnet import wordnet
            wn = wordnet()
            sense = self._sense(cls)
            if sense:
                return wn.synset(sense).definition(), "WordNet"
            synsets = wn.synsets((cls.label or cls.name).replace(" ", "_"), pos="n")
            if synsets:
                return synsets[0].definition(), f"WordNet's first sense of '{cls.label}'"
        except (RuntimeError, ValueError, LookupError):
            pass
        return "", ""

    def _sense(self, cls: Entity) -> str | None:
        rows = self.kb.query(f"triple(<{cls.iri}>, <{SENSE}>, S)").rows
        for row in rows:
            value = getattr(row[0], "value", None)
            if value:
                return str(value)
        return None

    # ------------------------------------------------------------------ why

    def _why(self, q: ParsedQuestion) -> HomeAnswer:
        kind = "why"
        plan_turn = next((t for t in reversed(self.turns) if t.kind == "command" and t.plan), None)
        if plan_turn is None:
            return HomeAnswer(kind, q.subject.text if q.subject else "there",
                              "I have not chosen any place in this conversation yet: ask me why after "
                              "a command, for example \"Bring me the book\" and then \"Why the shelf?\".",
                              (AnswerItem(status="unknown"),))
        subs = [s for s in plan_turn.plan if s.action in ("find", "place") and s.target is not None]
        if not subs:
            subs = [s for s in plan_turn.plan if s.target is not None]
        chosen = subs[-1:] if subs else []
        said = "there"
        np = q.subject
        if np is not None and not np.pronoun and np.text not in ("one", "place", "that one"):
            where = self._place(np)
            if isinstance(where, HomeAnswer):
                return dataclasses.replace(where, kind=kind)
            places = {p.iri for p in where.members}
            matching = [s for s in subs if s.target.iri in places or (s.room is not None and s.room.iri in places)]
            said = f"the {where.words}"
            if not matching:
                went = join_and([f"the {s.target.label}" for s in subs]) or "nowhere"
                return HomeAnswer(kind, where.words, f"I did not choose {said} for \"{plan_turn.command}\": "
                                  f"I chose {went}.", (AnswerItem(where.entity, status="unknown"),))
            chosen = matching[:1]
        if not chosen:
            return HomeAnswer(kind, said, f"The plan for \"{plan_turn.command}\" goes to no place I chose.",
                              (AnswerItem(status="unknown"),))
        sub = chosen[0]
        return self._why_subtask(plan_turn, sub)

    def _why_subtask(self, turn: Interpretation, sub) -> HomeAnswer:
        place, obj = sub.target, sub.obj
        room = sub.room
        steps = [s.description for s in turn.record.steps if s.kind in ("check", "infer")
                 and (obj is None or obj.label in s.description or place.label in s.description)]
        told = [ex for ex in turn.record.transcript if ex.answer]
        at = f"the {place.label}" + (f" in the {room.label}" if room is not None and room.iri != place.iri
                                     and room.label not in place.label else "")
        if sub.action == "place" or obj is None:
            text = f"You asked me to go to {at}: \"{turn.command}\"."
            if sub.action == "place" and obj is not None:
                text = f"You asked me to put the {obj.label} on {at}: \"{turn.command}\"."
            item = AnswerItem(obj, place, room, "", "known", 1, "your command")
            return HomeAnswer("why", place.label, text, (item,), place)
        f = self.grounder.facts.of(obj)
        rels = {p.iri: prop.name for p, prop in self.kb.known_locations(obj.iri)} if f.known else {}
        if place.iri in rels:
            rel = rels[place.iri]
            text = (f"Because I know the {obj.label} {are(obj.label)} {'in' if rel == 'isInside' else 'on'} {at}: "
                    "it is a fact in my knowledge base (stated or seen).")
            item = AnswerItem(obj, place, room, rel, "known", 1, f"{obj.name} {rel} {place.name}")
        elif any(p.iri == place.iri for p, _ in f.defaults):
            cands = [c for c in self.kb.default_locations(obj.iri) if c.place.iri == place.iri]
            filler = cands[0].because.label if cands and cands[0].because else ""
            cls = self.kb.get_first_type_of_individual(obj.iri, True)
            kind_label = cls.label if cls is not None else obj.label
            kinds = plural_of(kind_label)
            if filler:
                text = (f"Because I don't know where the {obj.label} {are(obj.label)} now, but {kinds} usually go "
                        f"{'in' if is_container(filler) else 'on'} {a(filler)} (the default location of {kinds}), "
                        f"and {at} is {a(filler)}.")
            else:
                text = (f"Because I don't know where the {obj.label} {are(obj.label)} now, but {at} is one of "
                        f"the usual places of {kinds} in this house.")
            if told:
                text += f" You told me: \"{told[-1].answer}\"."
            item = AnswerItem(obj, place, room, "hasDefaultLocation", "default", 1,
                              f"{kind_label} hasDefaultLocation some {filler}" if filler else "default location")
        elif told:
            text = f"Because you told me: \"{told[-1].answer}\" (to \"{told[-1].question}\")."
            item = AnswerItem(obj, place, room, "", "known", 1, f"you said: {told[-1].answer}")
        else:
            text = f"Because you asked me to look there: \"{turn.command}\"."
            item = AnswerItem(obj, place, room, "", "known", 1, "your command")
        if steps:
            item = dataclasses.replace(item, because=item.because + " | steps: " + " / ".join(steps[:4]))
        return HomeAnswer("why", place.label, text, (item,), place)


def _it(name: str) -> str:
    return "them" if is_plural(name) else "it"


_PEOPLE = ("I can't answer questions about people: I only know the things in the house, their places "
           "and what they are.")


def _owned(label: str) -> bool:
    """ "ben's mug": a name that says whose, said with no article."""
    words = label.split()
    return len(words) > 1 and words[0].endswith("'s")


def _named_for(thing: Entity, cls: Entity) -> bool:
    """Whether the thing's name ends with the class's ("cookbook", Book): the class to say."""
    return bool(cls.label) and (thing.label or thing.name).lower().endswith(cls.label.lower())
