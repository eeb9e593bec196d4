"""Similarity of the shown image to each sense's images (thesis section 3.4.2).

The cosine similarity between the shown image's features and those of every image found
for a sense, averaged: one score per sense. Per hypernym set too, as Figure 3.12 shows
which hypernym found the look-alikes.

Centring (``background``): an ImageNet network maps every line drawing near every other
one, so raw cosines to clip-art are 0.3-0.5 whatever the sense, and the sense whose
queries found the most drawings wins. Subtracting the mean (unit) feature of all the
images found for the word -- what the senses' images share -- before the cosine leaves
what tells the senses apart. Scores are then centred cosines (around 0, may be negative).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from homekb.learning.senses import HypernymSet, Sense
from homekb.learning.sources import ImageHit

__all__ = ["SetScore", "SenseScore", "cosine", "unit", "background_of", "score_sense"]


@dataclass(frozen=True)
class SetScore:
    """One hypernym set: the queries asked, the images used, their mean similarity."""

    hypernym: HypernymSet
    queries: tuple[str, ...]
    images: int
    score: float | None
    fallback: str | None            # None: every image matched the words of its query
    tiers: dict[str, int] = field(default_factory=dict)

    def to_json(self) -> dict:
        return {"hypernym": self.hypernym.synset, "name": self.hypernym.name,
                "queries": list(self.queries), "images": self.images,
                "score": self.score, "fallback": self.fallback, "tiers": self.tiers}


@dataclass(frozen=True)
class SenseScore:
    """A sense and its similarity score (None when no image was found for it)."""

    sense: Sense
    score: float | None
    images: int
    sets: tuple[SetScore, ...]
    hits: tuple[ImageHit, ...] = field(default=(), repr=False)

    @property
    def rank_score(self) -> float:
        """The score for ranking: a sense with no images ranks as 0."""
        return self.score if self.score is not None else 0.0

    def to_json(self) -> dict:
        return {**self.sense.to_json(), "score": self.score, "images": self.images,
                "sets": [s.to_json() for s in self.sets]}


def cosine(v: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """Cosine similarity of ``v`` to each row."""
    v = np.asarray(v, np.float64)
    rows = np.asarray(rows, np.float64)
    nv = np.linalg.norm(v)
    nr = np.linalg.norm(rows, axis=1)
    denom = np.where(nr * nv > 0, nr * nv, 1.0)
    return (rows @ v) / denom


def unit(v: np.ndarray) -> np.ndarray:
    """``v`` scaled to length 1 (a zero vector stays zero)."""
    v = np.asarray(v, np.float64)
    n = np.linalg.norm(v)
    return v / n if n > 0 else v


def background_of(vectors: Sequence[np.ndarray]) -> np.ndarray | None:
    """The mean unit feature of the images found for a word: what all its senses share."""
    if not vectors:
        return None
    return np.mean(np.stack([unit(v) for v in vectors]), axis=0)


def score_sense(sense: Sense, shown: np.ndarray,
                per_set: Sequence[tuple[HypernymSet, tuple[str, ...], list[ImageHit], str | None,
                                        dict[str, int]]],
                vectors: Mapping[str, np.ndarray],
                background: np.ndarray | None = None) -> SenseScore:
    """The sense's score: mean cosine over its distinct images (each image once even when
    several queries found it); with ``background``, of the unit features minus it."""
    if background is not None:
        shown = unit(shown) - background
        vectors = {h.path: unit(vectors[h.path]) - background
                   for _hyp, _q, hits, _fb, _t in per_set for h in hits if h.path in vectors}
    sets = []
    all_paths: dict[str, ImageHit] = {}
    for hyp, queries, hits, fallback, tiers in per_set:
        paths = [h.path for h in hits if h.path in vectors]
        s = float(np.mean(cosine(shown, np.stack([vectors[p] for p in paths])))) if paths else None
        sets.append(SetScore(hyp, queries, len(paths), s, fallback, dict(tiers)))
        for h in hits:
            if h.path in vectors:
                all_paths.setdefault(h.path, h)
    if all_paths:
        sims = cosine(shown, np.stack([vectors[p] for p in all_paths]))
        score = float(np.mean(sims))
    else:
        score = None
    return SenseScore(sense, score, len(all_paths), tuple(sets), tuple(all_paths.values()))

