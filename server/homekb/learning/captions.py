"""The default image source: a local search index over captioned image corpora.

Offline there is no Google Images, but Debian ships captioned pictures:
``openclipart-svg`` (about 7,500 public-domain clip-arts, each with a title and keywords
in its SVG metadata) and ``tuxpaint-stamps-default`` (about 800 stamps, many real photo
cut-outs, each with an English caption in a ``.txt`` beside it). Users add their own
folders of captioned or named pictures (``homekb images add DIR``).

Captions become terms (WordNet noun lemmas, and word pairs and triples joined by "_" so
"hand tool" is one term). A query "washer seal" is answered in tiers (sources.TIERS):
captions with both the word and the hypernym; then captions naming the hypernym or one
of its synonyms; then captions naming a kind of the hypernym (a hyponym: "hammer",
"saw" for "hand tool") -- the offline stand-in for a search engine that knows what words
mean. The index is built once and kept in the data directory; it is rebuilt when a
corpus changes.
"""

from __future__ import annotations

import functools
import html
import json
import os
import re
import shutil
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from homekb.api import errors
from homekb.paths import OPENCLIPART_DIR, TUXPAINT_DIR
from homekb.lang.wordnet import wordnet
from homekb.learning.images import IMAGE_SUFFIXES, SVG_SUFFIXES
from homekb.learning.senses import hyponym_lemmas, is_dominant
from homekb.learning.sources import ImageHit, ImageQuery, SearchResult, as_query

__all__ = ["Corpus", "CaptionEntry", "CaptionIndex", "OPENCLIPART_DIR", "TUXPAINT_DIR",
           "default_corpora", "user_corpus", "caption_terms", "caption_head_terms", "FolderRegistry"]

INDEX_VERSION = 2
KIND_DEPTH = 4          # how far below a hypernym the kind tier looks

_STOP = frozenset("""a an the of and or with in on at to for from by is are it its this that
these those his her their your my our as be was were very some any one two three four five
six seven eight nine ten new old big small little large""".split())
# Folder names that say nothing about what a picture shows.
_NOISE_DIRS = frozenset({"svg", "unsorted", "special", "misc", "other", "others", "images",
                         "stamps", "cartoon", "photo", "photos", "00_symbols", "clipart"})
_TOKEN = re.compile(r"[a-z]+")


@dataclass(frozen=True)
class CaptionEntry:
    """One captioned image: where it is, its caption, its terms, which corpus."""

    path: str
    caption: str
    terms: tuple[str, ...]          # the caption's own (title) terms first
    source: str
    head: int = 0                   # how many of ``terms`` come from the title


@functools.lru_cache(maxsize=65536)
def caption_lemma(token: str) -> str:
    """A caption's or a query's word as the index keeps it: its WordNet noun lemma."""
    return wordnet().morphy(token, "n") or token


def caption_terms(text: str) -> tuple[str, ...]:
    """The search terms of a caption: noun lemmas, and runs of two or three joined by "_"."""
    return _segment_terms(text, set())


def caption_head_terms(text: str) -> tuple[tuple[str, ...], int]:
    """Terms of "title; keyword; keyword; folders": the title's first, and how many."""
    title, _, rest = text.partition(";")
    seen: set[str] = set()
    head = _segment_terms(title, seen)
    tail = tuple(t for seg in rest.split(";") for t in _segment_terms(seg, seen))
    return head + tail, len(head)


def _segment_terms(text: str, seen: set[str]) -> tuple[str, ...]:
    words = [caption_lemma(t) for t in _TOKEN.findall(text.lower().replace("’", "'"))]
    terms: list[str] = []

    def add(t: str) -> None:
        if t not in seen:
            seen.add(t)
            terms.append(t)

    for w in words:
        if w not in _STOP and len(w) > 1:
            add(w)
    for k in (2, 3):
        for i in range(len(words) - k + 1):
            run = words[i:i + k]
            if run[0] in _STOP or run[-1] in _STOP:
                continue
            add("_".join(run))
    return tuple(terms)


def query_term(words: str) -> str:
    """A word or phrase as one index term ("hand tool" -> "hand_tool", "wrenches" -> "wrench")."""
    return "_".join(caption_lemma(t) for t in _TOKEN.findall(words.lower()))


# ------------------------------------------------------------------ corpora


@dataclass(frozen=True)
class Corpus:
    """A folder of captioned images and how to read its captions."""

    name: str
    root: Path
    reader: Callable[[Path], Iterable[tuple[Path, str]]]

    def signature(self) -> list:
        """Changes when the corpus does (its folder's and files' mtimes, count)."""
        if not self.root.is_dir():
            return [str(self.root), None]
        count, latest = 0, 0.0
        for dirpath, _dirs, files in os.walk(self.root):
            latest = max(latest, os.stat(dirpath).st_mtime)
            count += len(files)
        return [str(self.root), count, latest]


def _folder_words(path: Path, root: Path) -> str:
    rel = path.parent.relative_to(root).parts if path.parent != root else ()
    return " ".join(p.replace("_", " ").replace("-", " ") for p in rel if p.lower() not in _NOISE_DIRS)


_TITLE = re.compile(r"<dc:title>(.*?)</dc:title>", re.S)
_SUBJECT = re.compile(r"<dc:subject>(.*?)</dc:subject>", re.S)
_LI = re.compile(r"<rdf:li>(.*?)</rdf:li>", re.S)


def read_openclipart(root: Path) -> Iterable[tuple[Path, str]]:
    """SVG files with their title, keywords and folder names (symlinked duplicates once)."""
    seen: set[str] = set()
    for dirpath, dirs, files in os.walk(root):
        dirs.sort()
        for f in sorted(files):
            p = Path(dirpath) / f
            if p.suffix.lower() not in SVG_SUFFIXES or p.is_symlink():
                continue
            real = os.path.realpath(p)
            if real in seen:
                continue
            seen.add(real)
            try:
                with open(p, "rb") as fh:
                    head = fh.read(65536).decode("utf-8", "replace")
            except OSError:
                continue
            m = _TITLE.search(head)
            title = html.unescape(m.group(1)).strip() if m else ""
            keywords = []
            s = _SUBJECT.search(head)
            if s:
                keywords = [html.unescape(k).strip() for k in _LI.findall(s.group(1))]
            if not title:
                title = re.sub(r"_[a-z]+_[a-z]+_?\d*$", "", p.stem).replace("_", " ")
            text = "; ".join([title] + [k for k in keywords if k]) + "; " + _folder_words(p, root)
            yield p, text


def read_tuxpaint(root: Path) -> Iterable[tuple[Path, str]]:
    """Stamps: the image beside each caption file (its first line is English)."""
    for dirpath, dirs, files in os.walk(root):
        dirs.sort()
        names = set(files)
        for f in sorted(files):
            if not f.endswith(".txt"):
                continue
            stem = f[:-4]
            image = next((stem + ext for ext in (".png", ".svg") if stem + ext in names), None)
            if image is None:
                continue
            try:
                first = (Path(dirpath) / f).read_text("utf-8", "replace").splitlines()
            except OSError:
                continue
            caption = first[0].strip() if first else stem.replace("_", " ")
            p = Path(dirpath) / image
            yield p, caption + "; " + _folder_words(p, root)


def read_user_folder(root: Path) -> Iterable[tuple[Path, str]]:
    """A user's pictures: caption from ``<name>.txt`` beside the image (first line), else
    the file name ("red_mug-2.jpg" -> "red mug"); folder names are added."""
    for dirpath, dirs, files in os.walk(root):
        dirs.sort()
        names = set(files)
        for f in sorted(files):
            p = Path(dirpath) / f
            if p.suffix.lower() not in IMAGE_SUFFIXES:
                continue
            caption = ""
            if p.stem + ".txt" in names:
                try:
                    lines = (Path(dirpath) / (p.stem + ".txt")).read_text("utf-8", "replace").splitlines()
                    caption = lines[0].strip() if lines else ""
                except OSError:
                    caption = ""
            if not caption:
                caption = re.sub(r"[\d_\-.]+", " ", p.stem).strip()
            yield p, caption + "; " + _folder_words(p, root)


def default_corpora() -> list[Corpus]:
    """Debian's captioned corpora that setup installs (those present on this machine)."""
    return [Corpus("openclipart", OPENCLIPART_DIR, read_openclipart),
            Corpus("tuxpaint", TUXPAINT_DIR, read_tuxpaint)]


def user_corpus(root: str | Path) -> Corpus:
    root = Path(root).resolve()
    return Corpus(f"user:{root}", root, read_user_folder)


class FolderRegistry:
    """The user's image folders (``homekb images add DIR``), kept in the data directory."""

    def __init__(self, learning_dir: Path) -> None:
        self.file = Path(learning_dir) / "folders.json"

    def folders(self) -> list[Path]:
        try:
            return [Path(p) for p in json.loads(self.file.read_text())]
        except (OSError, ValueError):
            return []

    def add(self, folder: str | Path) -> tuple[Path, int]:
        """Register a folder; returns it and how many images it holds. Raises
        InvalidArgument for a missing folder or one with no images."""
        root = Path(folder).expanduser()
        if not root.is_dir():
            raise errors.InvalidArgument(f"no such folder: {folder}")
        root = root.resolve()
        count = sum(1 for _ in read_user_folder(root))
        if count == 0:
            raise errors.InvalidArgument(
                f"no images in {root} (looked for {', '.join(IMAGE_SUFFIXES)})")
        found = self.folders()
        if root not in found:
            found.append(root)
            self.file.parent.mkdir(parents=True, exist_ok=True)
            tmp = self.file.with_suffix(".tmp")
            tmp.write_text(json.dumps([str(p) for p in found], indent=1))
            os.replace(tmp, self.file)
        return root, count


# ------------------------------------------------------------------ the index


class CaptionIndex:
    """A search index over captioned corpora (an ImageSource).

    ``cache_file``: where the built index is kept (rebuilt when a corpus changes).
    ``seed_file``: an index built ahead (pack.py keeps the default corpora's beside the
    feature packs), taken instead of building when its corpora are the same.
    """

    def __init__(self, corpora: Sequence[Corpus], cache_file: str | Path | None = None,
                 name: str = "captions", seed_file: str | Path | None = None) -> None:
        self.name = name
        self.corpora = [c for c in corpora]
        self.cache_file = Path(cache_file) if cache_file else None
        self.seed_file = Path(seed_file) if seed_file else None
        self._entries: list[CaptionEntry] | None = None
        self._postings: dict[str, list[int]] = {}

    # building

    def entries(self) -> list[CaptionEntry]:
        if self._entries is None:
            self._load()
        return self._entries  # type: ignore[return-value]

    def _signature(self) -> list:
        return [INDEX_VERSION] + [c.signature() for c in self.corpora]

    def _load(self) -> None:
        sig = self._signature()
        entries = None
        for f in (self.cache_file, self.seed_file):
            if entries is None and f and f.exists():
                entries = _read_index(f, sig)
                if entries is not None and f == self.seed_file and self.cache_file:
                    self.cache_file.parent.mkdir(parents=True, exist_ok=True)
                    tmp = self.cache_file.with_name(self.cache_file.name + f".{os.getpid()}.tmp")
                    shutil.copyfile(f, tmp)
                    os.replace(tmp, self.cache_file)
        if entries is None:
            entries = []
            for corpus in self.corpora:
                if not corpus.root.is_dir():
                    continue
                for path, text in corpus.reader(corpus.root):
                    terms, head = caption_head_terms(text)
                    entries.append(CaptionEntry(str(path), text, terms, corpus.name, head))
            if self.cache_file:
                self.cache_file.parent.mkdir(parents=True, exist_ok=True)
                tmp = self.cache_file.with_name(self.cache_file.name + f".{os.getpid()}.tmp")
                tmp.write_text(json.dumps({"signature": sig, "entries": [
                    [e.path, e.caption, list(e.terms), e.source, e.head] for e in entries]}))
                os.replace(tmp, self.cache_file)
        self._entries = entries
        # Images whose title names the term come before those that only have it as a
        # keyword or folder name ("wrench" before "tools; wrench; ...").
        head: dict[str, list[int]] = {}
        tail: dict[str, list[int]] = {}
        for i, e in enumerate(entries):
            for k, t in enumerate(e.terms):
                (head if k < e.head else tail).setdefault(t, []).append(i)
        self._postings = {t: head.get(t, []) + tail.get(t, []) for t in set(head) | set(tail)}

    def __len__(self) -> int:
        return len(self.entries())

    def counts(self) -> dict[str, int]:
        """Images per corpus."""
        out: dict[str, int] = {}
        for e in self.entries():
            out[e.source] = out.get(e.source, 0) + 1
        return out

    # searching

    def _with(self, term: str) -> list[int]:
        self.entries()
        return self._postings.get(term, [])

    def search(self, query: ImageQuery | str, n: int, *, exclude: Iterable[str] = ()) -> SearchResult:
        """Up to ``n`` images for the query, by tier (exact, hypernym, kind)."""
        q = as_query(query)
        exclude = set(exclude)
        entries = self.entries()
        result = SearchResult(q)
        taken: set[int] = set()

        def take(ids: Iterable[int], tier: str) -> None:
            for i in ids:
                if len(result.hits) >= n:
                    return
                e = entries[i]
                if i in taken or e.path in exclude:
                    continue
                taken.add(i)
                result.hits.append(ImageHit(e.path, e.caption, e.source, tier))
                result.tiers[tier] = result.tiers.get(tier, 0) + 1

        word = query_term(q.word)
        if not q.term:  # plain words: captions with all of them
            parts = [query_term(w) for w in q.word.split()]
            sets = [set(self._with(p)) for p in parts if p]
            both = set.intersection(*sets) if sets else set()
            ids = [i for i in self._with(parts[0]) if i in both] if parts else []
            take(ids, "exact")
            return result
        term = query_term(q.term)
        with_term = set(self._with(term))
        if term != word:   # the word alone is every sense's caption: no evidence for one
            take([i for i in self._with(word) if i in with_term], "exact")
        if q.exact_only:
            return result
        lemmas = [query_term(lem) for lem in (q.lemmas or (q.term,))]
        if term not in lemmas:
            lemmas.insert(0, term)
        take(_round_robin([self._with(t) for t in lemmas if t != word]), "hypernym")
        if q.synset and len(result.hits) < n:
            # Kinds whose lemma most often means that kind come first, nearest first;
            # then the rest ("hand truck" for a caption "truck" only at the end).
            levels: dict[tuple[bool, int], list[list[int]]] = {}
            for lem, depth, kind in _kinds(q.synset):
                t = query_term(lem)
                if t == word or t in lemmas:
                    continue
                ids = self._with(t)
                if ids:
                    levels.setdefault((not is_dominant(lem, kind), depth), []).append(ids)
            for key in sorted(levels):
                take(_round_robin(levels[key]), "kind")
                if len(result.hits) >= n:
                    break
        return result


def _read_index(file: Path, signature: list) -> list[CaptionEntry] | None:
    """A kept index's entries, or None when it is unreadable or of other corpora."""
    try:
        data = json.loads(file.read_text())
        if data.get("signature") == json.loads(json.dumps(signature)):
            return [CaptionEntry(e[0], e[1], tuple(e[2]), e[3], e[4]) for e in data["entries"]]
    except (OSError, ValueError, KeyError, IndexError, TypeError):
        pass
    return None


@functools.lru_cache(maxsize=4096)
def _kinds(synset: str) -> tuple[tuple[str, int, str], ...]:
    return tuple(hyponym_lemmas(synset, max_depth=KIND_DEPTH))


def _round_robin(lists: Sequence[Sequence[int]]) -> list[int]:
    """Items of several lists taking turns, each once: variety before depth."""
    out, seen = [], set()
    iters = [list(x) for x in lists]
    i = 0
    while any(iters):
        for lst in iters:
            while lst:
                x = lst.pop(0)
                if x not in seen:
                    seen.add(x)
                    out.append(x)
                    break
        i += 1
    return out
