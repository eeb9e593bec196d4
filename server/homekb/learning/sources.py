"""Where the learner finds example images: the ImageSource interface and its results.

The thesis queried Google Images with "word + hypernym". Offline, a source is anything
with ``search(query, n)``: the caption index over Debian's clip-art and the user's own
folders (``captions.CaptionIndex``), a corpus whose file names carry WordNet IDs
(``imagenet.WordNetIdSource``), or several at once (``MultiSource``). A query carries
the words and, where it has one, the synset it is about, so a source may answer by
meaning as well as by words.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

__all__ = ["ImageQuery", "ImageHit", "SearchResult", "ImageSource", "MultiSource", "TIERS"]

#: How close a hit is to its query, best first: the caption has the word and the hypernym
#: ("washer seal"); it names the hypernym alone ("seal"); it names a kind of the hypernym
#: ("gasket" under seal) or the image's synset falls under it.
TIERS = ("exact", "hypernym", "kind")


@dataclass(frozen=True)
class ImageQuery:
    """One image query of section 3.4.1: ``word`` + ``term`` (a hypernym or its
    synonym), about hypernym synset ``synset`` (None for a plain text query)."""

    word: str
    term: str
    synset: str | None = None
    lemmas: tuple[str, ...] = ()    # all lemmas of the synset (the term among them)
    exact_only: bool = False        # only images matching word and term together

    @property
    def text(self) -> str:
        return f"{self.word} {self.term}".strip() if self.term else self.word

    @classmethod
    def plain(cls, text: str) -> ImageQuery:
        """A query of words only, as a person types it ("washer seal")."""
        return cls(word=" ".join(text.split()), term="")


@dataclass(frozen=True)
class ImageHit:
    """An image a source found: where it is, its caption, and how it matched."""

    path: str
    caption: str
    source: str                     # "openclipart", "tuxpaint", "user:<dir>", "wnid:<dir>"
    tier: str                       # one of TIERS
    synset: str | None = None       # the image's own synset, where the corpus says it

    def to_json(self) -> dict:
        return {"path": self.path, "caption": self.caption, "source": self.source,
                "tier": self.tier, "synset": self.synset}


@dataclass
class SearchResult:
    """What one query found, with how many hits each tier gave."""

    query: ImageQuery
    hits: list[ImageHit] = field(default_factory=list)
    tiers: dict[str, int] = field(default_factory=dict)
    note: str | None = None         # why a source found less than it might (a web failure)

    @property
    def fallback(self) -> str | None:
        """None when every hit matched the query's words; else what was used instead."""
        if not self.hits:
            return "nothing found"
        worst = max(TIERS.index(h.tier) for h in self.hits)
        if worst == 0:
            return None
        return {1: "hypernym alone", 2: "kinds of the hypernym"}[worst]


@runtime_checkable
class ImageSource(Protocol):
    """Anything that finds images for a query."""

    name: str

    def search(self, query: ImageQuery | str, n: int, *,
               exclude: Iterable[str] = ()) -> SearchResult:
        """Up to ``n`` images for ``query``, best first; none whose path is in ``exclude``."""
        ...


def as_query(query: ImageQuery | str) -> ImageQuery:
    return ImageQuery.plain(query) if isinstance(query, str) else query


@dataclass
class MultiSource:
    """Several sources as one: hits of a better tier first, the sources taking turns
    within a tier."""

    sources: Sequence[ImageSource]
    name: str = "multi"

    def search(self, query: ImageQuery | str, n: int, *,
               exclude: Iterable[str] = ()) -> SearchResult:
        query = as_query(query)
        exclude = set(exclude)
        results = [s.search(query, n, exclude=exclude) for s in self.sources]
        out = SearchResult(query)
        seen: set[str] = set()
        for tier in TIERS:
            queues = [[h for h in r.hits if h.tier == tier] for r in results]
            while len(out.hits) < n and any(queues):
                for q in queues:
                    if q and len(out.hits) < n:
                        h = q.pop(0)
                        if h.path not in seen:
                            seen.add(h.path)
                            out.hits.append(h)
        for h in out.hits:
            out.tiers[h.tier] = out.tiers.get(h.tier, 0) + 1
        notes = [r.note for r in results if r.note]
        out.note = "; ".join(notes) if notes else None
        return out
