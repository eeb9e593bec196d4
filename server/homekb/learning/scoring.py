"""Similarity of the shown image to each sense's images (thesis section 3.4.2).

The cosine similarity between the shown image's features and those of every image found
for a sense, averaged: one score per sense. Per hypernym set too, as Figure 3.12 shows
which hypernym found the look-alikes.

Centring (``background``): an ImageNet network maps every line drawing near every other
one, so raw cosines to clip-art are 0.3-0.5 whatever the sense, and the sense whose
queries found the most drawings wins. Subtracting the mean (unit) feature of all the
images found for the word -- what the senses' images share -- before the cosine leaves
what tells the senses apart. Scores are then centred cosines (around 0, may be negative).

Shared images: senses whose queries meet (two finches under one hypernym) find the same
pictures, which say nothing about which of them the photo is. An image found for ``k``
senses weighs 1/k in each one's mean, and in its evidence.

Evidence: how much a sense's score rests on, in images: each image counts by how close
its query was to the sense (the sense's own names and kinds 1, its first hypernym set 1,
the second 0.6, the third 0.4; a caption naming only a kind of the hypernym half) and by
1/k for sharing. A sense with little evidence has a score nobody should trust; choose.py
asks about it instead of letting it lose by a margin of 1.0.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from homekb.learning.classifier import ClassView
from homekb.learning.senses import HypernymSet, Sense
from homekb.learning.sources import ImageHit

__all__ = ["SetScore", "SenseScore", "cosine", "unit", "background_of", "score_sense",
           "SET_WEIGHTS", "TIER_WEIGHTS", "set_weight", "describe_evidence"]

#: What an image found by the n-th query set of a sense counts for (0: the sense's own
#: names and kinds, then its first three hypernym sets): broad hypernyms are weak evidence.
SET_WEIGHTS = (1.0, 1.0, 0.6, 0.4)
#: What a hit's tier counts for: a caption naming only a kind of the hypernym is a guess.
TIER_WEIGHTS = {"exact": 1.0, "hypernym": 1.0, "kind": 0.5}


def set_weight(index: int) -> float:
    return SET_WEIGHTS[min(index, len(SET_WEIGHTS) - 1)]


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
    evidence: float | None = None   # images, weighted (module docstring); None: not measured
    shared: int = 0                 # of its images, how many other senses found too
    view: ClassView | None = None   # the classifier's mass under the sense (classifier.py)

    @property
    def rank_score(self) -> float:
        """The score for ranking: a sense with no images ranks as 0."""
        return self.score if self.score is not None else 0.0

    @property
    def weight_of_evidence(self) -> float:
        """``evidence``, or the image count where it was not measured (scores made by hand)."""
        return self.evidence if self.evidence is not None else float(self.images)

    @property
    def mass(self) -> float | None:
        return self.view.mass if self.view is not None else None

    def to_json(self) -> dict:
        return {**self.sense.to_json(), "score": self.score, "images": self.images,
                "evidence": None if self.evidence is None else round(self.evidence, 2),
                "shared_images": self.shared,
                "classifier": self.view.to_json() if self.view is not None else None,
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
                background: np.ndarray | None = None,
                shared: Mapping[str, int] | None = None,
                view: ClassView | None = None) -> SenseScore:
    """The sense's score: mean cosine over its distinct images (each image once even when
    several queries found it); with ``background``, of the unit features minus it. With
    ``shared`` (image path -> how many senses found it) an image weighs 1/k and the
    evidence is measured (module docstring); ``view`` is the classifier's, carried along."""
    if background is not None:
        shown = unit(shown) - background
        vectors = {h.path: unit(vectors[h.path]) - background
                   for _hyp, _q, hits, _fb, _t in per_set for h in hits if h.path in vectors}
    sets = []
    all_paths: dict[str, ImageHit] = {}
    strength: dict[str, float] = {}
    for k, (hyp, queries, hits, fallback, tiers) in enumerate(per_set):
        paths = [h.path for h in hits if h.path in vectors]
        s = float(np.mean(cosine(shown, np.stack([vectors[p] for p in paths])))) if paths else None
        sets.append(SetScore(hyp, queries, len(paths), s, fallback, dict(tiers)))
        for h in hits:
            if h.path in vectors:
                all_paths.setdefault(h.path, h)
                w = set_weight(k) * TIER_WEIGHTS.get(h.tier, 0.5)
                strength[h.path] = max(strength.get(h.path, 0.0), w)
    evidence = None
    n_shared = 0
    if all_paths:
        sims = cosine(shown, np.stack([vectors[p] for p in all_paths]))
        if shared is None:
            score = float(np.mean(sims))
        else:
            share = np.array([1.0 / max(1, shared.get(p, 1)) for p in all_paths])
            score = float(np.sum(sims * share) / np.sum(share))
            evidence = float(sum(strength[p] * w for p, w in zip(all_paths, share)))
            n_shared = sum(shared.get(p, 1) > 1 for p in all_paths)
    else:
        score = None
        evidence = 0.0 if shared is not None else None
    return SenseScore(sense, score, len(all_paths), tuple(sets), tuple(all_paths.values()),
                      evidence, n_shared, view)


def describe_evidence(sc: SenseScore) -> str:
    """What a sense's score rests on, for a person: what was found (images per query set,
    by tier, how many shared with other senses, the weighted evidence) and what the
    network's classifier says -- or that nothing was found and the score is a guess."""
    parts = []
    if sc.images:
        sets = ", ".join(f"{st.hypernym.name} {st.images}" for st in sc.sets if st.images)
        tiers: dict[str, int] = {}
        for h in sc.hits:
            tiers[h.tier] = tiers.get(h.tier, 0) + 1
        tier_text = ", ".join(f"{t} {tiers[t]}" for t in ("exact", "hypernym", "kind") if t in tiers)
        found = f"found {sc.images} image(s) ({sets}; {tier_text})"
        if sc.shared:
            found += f", {sc.shared} shared with other senses"
        if sc.evidence is not None:
            found += f"; evidence {sc.evidence:.1f}"
        parts.append(found)
    else:
        parts.append("found no image: its score is a guess")
    if sc.view is not None:
        if sc.view.mass is None:
            parts.append("the network knows no class of it")
        else:
            parts.append(f"the network puts {sc.view.mass:.0%} on its {sc.view.covers} ImageNet class(es)")
    return "; ".join(parts)
