"""Image queries as thesis section 3.4.1 forms them.

For each sense, the first three hypernym sets of its chain; for each hypernym or synonym
in a set that differs from the word, one query "word + hypernym" ("washer seal",
"washer fastener", "washer fastening", ...). Each query asks for 10 images (the
"small" setting) or 50 ("large"), as in Table 3.3.

Hypernym queries alone cannot tell apart senses that share their hypernyms (two finches,
two frogs get the same pictures and tie). So each sense first gets queries of its own
(``own=True``, the default): its synset with its synonyms and kinds (a source answers
"frog anuran" about frog.n.01 itself, by captions naming a synonym or a hyponym, or by
images whose synset is under it), and up to two nouns of its gloss that no hypernym set
names, as word + noun with the words only ("washer disk").
"""

from __future__ import annotations

from dataclasses import dataclass

from homekb.api import errors
from homekb.learning.senses import HypernymSet, Sense, gloss_nouns
from homekb.learning.sources import ImageQuery

__all__ = ["SETTINGS", "HYPERNYM_SETS", "GLOSS_NOUNS", "SetQueries", "queries_for", "own_queries",
           "images_per_query"]

SETTINGS = {"small": 10, "large": 50}
HYPERNYM_SETS = 3
GLOSS_NOUNS = 2


@dataclass(frozen=True)
class SetQueries:
    """The queries for one hypernym set of one sense."""

    hypernym: HypernymSet
    queries: tuple[ImageQuery, ...]


def images_per_query(setting: str | int) -> int:
    """10 for "small", 50 for "large", or a number given directly (1 to 200)."""
    if isinstance(setting, int) and not isinstance(setting, bool):
        n = setting
    elif setting in SETTINGS:
        n = SETTINGS[setting]
    else:
        raise errors.InvalidArgument(f"images per query: 'small', 'large' or a number, not {setting!r}")
    if not 1 <= n <= 200:
        raise errors.InvalidArgument(f"images per query must be 1 to 200, not {n}")
    return n


def own_queries(sense: Sense) -> SetQueries:
    """The sense's own set: its synset (by a synonym, else the word) and gloss nouns."""
    own = HypernymSet(sense.synset, sense.lemmas, sense.gloss)
    term = sense.synonyms[0] if sense.synonyms else sense.word
    qs = [ImageQuery(sense.word, term, sense.synset, sense.lemmas)]
    named = {lem.lower() for h in sense.chain[:HYPERNYM_SETS] for lem in h.lemmas}
    named |= {lem.lower() for lem in sense.lemmas}
    for noun in [n for n in gloss_nouns(sense) if n not in named][:GLOSS_NOUNS]:
        qs.append(ImageQuery(sense.word, noun, None, (), exact_only=True))
    return SetQueries(own, tuple(qs))


def queries_for(sense: Sense, sets: int = HYPERNYM_SETS, own: bool = True) -> list[SetQueries]:
    """The queries of one sense: its own set (``own``), then word + each hypernym or
    synonym of the first ``sets`` hypernym sets."""
    out = [own_queries(sense)] if own else []
    word = sense.word.lower()
    for h in sense.chain[:sets]:
        terms = [lem for lem in h.lemmas if lem.lower() != word]
        if not terms:
            continue
        out.append(SetQueries(h, tuple(ImageQuery(sense.word, t, h.synset, h.lemmas) for t in terms)))
    return out
