"""An image source over corpora whose file names carry WordNet IDs (ImageNet style).

A file ``n03481172_1234_hammer.jpg`` (or any image under a folder ``n03481172/``) shows
synset noun offset 03481172, hammer.n.02. Such a corpus answers a query about a hypernym
synset by the images whose synset falls under it: "wrench hand tool" gets the hammers,
screwdrivers and wrenches. The photo's true sense is known, which is what the real-photo
benchmark scores against.
"""

from __future__ import annotations

import functools
import os
import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from homekb.api import errors
from homekb.lang.wordnet import wordnet
from homekb.learning.images import IMAGE_SUFFIXES
from homekb.learning.sources import ImageHit, ImageQuery, SearchResult, as_query

__all__ = ["WordNetIdSource", "WnidImage", "wnid_synset", "synset_wnid"]

_WNID = re.compile(r"n(\d{8})\Z")
_FILE = re.compile(r"(n\d{8})[_-]")


def wnid_synset(wnid: str) -> str:
    """NLTK's name of the synset with this WordNet ID ("n03481172" -> "hammer.n.02")."""
    m = _WNID.match(wnid)
    if not m:
        raise errors.InvalidArgument(f"not a WordNet noun ID: {wnid!r}")
    try:
        return wordnet().synset_from_pos_and_offset("n", int(m.group(1))).name()
    except Exception as exc:  # noqa: BLE001 - nltk raises WordNetError or ValueError
        raise errors.NotFound(f"WordNet 3.0 has no noun with ID {wnid}") from exc


def synset_wnid(synset: str) -> str:
    return "n%08d" % wordnet().synset(synset).offset()


@dataclass(frozen=True)
class WnidImage:
    path: str
    wnid: str
    synset: str
    label: str


@functools.lru_cache(maxsize=8192)
def _ancestors(synset: str) -> frozenset[str]:
    s = wordnet().synset(synset)
    return frozenset(x.name() for x in s.closure(lambda x: x.hypernyms() + x.instance_hypernyms()))


@functools.lru_cache(maxsize=8192)
def _depth_below(general: str, specific: str) -> int:
    """Hypernym steps from ``specific`` up to ``general`` (0 when equal)."""
    if general == specific:
        return 0
    s = wordnet().synset(specific)
    frontier, depth, seen = [s], 0, {s.name()}
    while frontier:
        depth += 1
        nxt = []
        for x in frontier:
            for p in x.hypernyms() + x.instance_hypernyms():
                if p.name() == general:
                    return depth
                if p.name() not in seen:
                    seen.add(p.name())
                    nxt.append(p)
        frontier = nxt
    return 99


class WordNetIdSource:
    """Images named by WordNet ID under ``root``, found by meaning (an ImageSource)."""

    def __init__(self, root: str | Path, name: str | None = None) -> None:
        self.root = Path(root)
        if not self.root.is_dir():
            raise errors.NotFound(f"no such image folder: {root}")
        self.name = name or f"wnid:{self.root}"
        self._images: list[WnidImage] | None = None

    def images(self) -> list[WnidImage]:
        if self._images is None:
            found = []
            for dirpath, dirs, files in os.walk(self.root):
                dirs.sort()
                folder = os.path.basename(dirpath)
                for f in sorted(files):
                    if not f.lower().endswith(IMAGE_SUFFIXES):
                        continue
                    m = _FILE.match(f)
                    wnid = m.group(1) if m else (folder if _WNID.match(folder) else None)
                    if wnid is None:
                        continue
                    try:
                        syn = wnid_synset(wnid)
                    except errors.KBError:
                        continue
                    label = os.path.splitext(f)[0].split("_", 2)[-1] if m else folder
                    found.append(WnidImage(os.path.join(dirpath, f), wnid, syn, label))
            self._images = found
        return self._images

    def search(self, query: ImageQuery | str, n: int, *, exclude: Iterable[str] = ()) -> SearchResult:
        """Images whose synset is the query's synset (tier "hypernym") or below it
        ("kind"), nearest first; a plain text query matches the label in the file name."""
        q = as_query(query)
        exclude = set(exclude)
        result = SearchResult(q)
        if q.exact_only and not q.synset:   # words together: file names have no captions
            return result
        cands: list[tuple[int, int, WnidImage]] = []
        for i, im in enumerate(self.images()):
            if im.path in exclude:
                continue
            if q.synset:
                if im.synset == q.synset:
                    cands.append((0, i, im))
                elif q.synset in _ancestors(im.synset):
                    cands.append((_depth_below(q.synset, im.synset), i, im))
            else:
                words = q.word.lower().replace(" ", "_")
                if words and (im.label.lower() == words or im.synset.split(".")[0] == words):
                    cands.append((0, i, im))
        # Round-robin over synsets at each depth: variety before more of the same kind.
        cands.sort(key=lambda c: (c[0], c[1]))
        by_syn: dict[tuple[int, str], list[WnidImage]] = {}
        order: list[tuple[int, str]] = []
        for depth, _i, im in cands:
            key = (depth, im.synset)
            if key not in by_syn:
                by_syn[key] = []
                order.append(key)
            by_syn[key].append(im)
        depths = sorted({k[0] for k in order})
        for d in depths:
            queues = [by_syn[k] for k in order if k[0] == d]
            while queues and len(result.hits) < n:
                for qu in queues:
                    if qu and len(result.hits) < n:
                        im = qu.pop(0)
                        tier = "exact" if not q.synset else ("hypernym" if d == 0 else "kind")
                        result.hits.append(ImageHit(im.path, im.label.replace("_", " "), self.name,
                                                    tier, im.synset))
                        result.tiers[tier] = result.tiers.get(tier, 0) + 1
                queues = [qu for qu in queues if qu]
            if len(result.hits) >= n:
                break
        return result
