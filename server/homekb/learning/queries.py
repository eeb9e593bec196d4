"""Image queries as thesis section 3.4.1 forms them.

For each sense, the first three hypernym sets of its chain; for each hypernym or synonym
in a set that differs from the word, one query "word + hypernym" ("washer seal",
"washer fastener", "washer fastening", ...). Each query asks for 10 images (the
"small" setting) or 50 ("large"), as in Table 3.3.
"""

from __future__ import annotations

from dataclasses import dataclass

from homekb.api import errors
from homekb.learning.senses import HypernymSet, Sense
from homekb.learning.sources import ImageQuery

__all__ = ["SETTINGS", "HYPERNYM_SETS", "SetQueries", "queries_for", "images_per_query"]

SETTINGS = {"small": 10, "large": 50}
HYPERNYM_SETS = 3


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


def queries_for(sense: Sense, sets: int = HYPERNYM_SETS) -> list[SetQueries]:
    """The queries of one sense: word + each hypernym or synonym, first ``sets`` sets."""
    out = []
    word = sense.word.lower()
    for h in sense.chain[:sets]:
        terms = [lem for lem in h.lemmas if lem.lower() != word]
        if not terms:
            continue
        out.append(SetQueries(h, tuple(ImageQuery(sense.word, t, h.synset, h.lemmas) for t in terms)))
    return out
