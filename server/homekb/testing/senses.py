"""A simulated user who knows what the shown object really is (its WordNet sense).

The benchmarks and the episodes need someone to answer the sense dialog of section 3.5
without a script written for one run's scores: this user answers whatever the robot asks
from the truth alone -- the name it offers for the true sense ("a spanner"), "neither"
when the true sense is not offered, the number of the true gloss, yes or no to a
confirmation. Like the truthful user of the simulation, it never lies and never guesses.
"""

from __future__ import annotations

from collections.abc import Sequence

from homekb.api import errors
from homekb.api.questions import Question
from homekb.learning.choose import with_article
from homekb.learning.senses import Sense, senses_of

__all__ = ["TruthfulSenseUser"]

_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth")


class TruthfulSenseUser:
    """Answers the sense, gloss and confirm questions about ``senses`` (the word's noun
    senses) as someone who knows the object is ``truth`` (a synset name, "wrench.n.03").
    ``asked`` keeps every question, as :class:`homekb.api.questions.ScriptedUser` does."""

    def __init__(self, truth: str, senses: Sequence[Sense]) -> None:
        self.senses = list(senses)
        found = [s for s in self.senses if s.synset == truth]
        if not found:
            offered = ", ".join(s.synset for s in self.senses)
            word = self.senses[0].word if self.senses else "?"
            raise errors.InvalidArgument(f"'{truth}' is not a noun sense of '{word}'"
                                         f" (its senses: {offered})")
        self.truth = found[0]
        self.asked: list[Question] = []

    @classmethod
    def of_word(cls, truth: str, word: str) -> TruthfulSenseUser:
        """The user for ``word``'s noun senses in WordNet (the senses learning will offer)."""
        return cls(truth, senses_of(word))

    def answer(self, q: Question) -> str:
        self.asked.append(q)
        if q.label == "sense":
            names = [o.lower() for o in q.options]
            mine = self.truth.short_name.lower()
            if mine not in names:
                return "neither"
            if names.count(mine) > 1:       # both go by one name: the question tells them by gloss
                first = q.text.find(f"({self.truth.gloss})") == q.text.find("(")
                return self._ordinal(0 if first else 1)
            return with_article(self.truth.short_name)
        if q.label == "gloss":
            if self.truth.gloss in q.options:
                return self._ordinal(list(q.options).index(self.truth.gloss))
            return "none of them"
        if q.label == "confirm":
            return "yes" if q.options and q.options[0].lower() == self.truth.short_name.lower() else "no"
        return "I don't know"

    @staticmethod
    def _ordinal(i: int) -> str:
        return f"the {_ORDINALS[i]} one" if i < len(_ORDINALS) else f"number {i + 1}"

