"""WordNet 3.0 through NLTK, from the copy that ``scripts/setup.sh`` installs.

Language uses it for noun lemmas (the user says "books", the KB knows "book"), and
concept learning for a word's noun senses and hypernym chains (thesis Algorithm 6).
The data is Debian's WordNet 3.0, copied into ``.venv/nltk_data/corpora/wordnet/``
(NLTK refuses symlinks and files another account could write); nothing is downloaded.
"""

from __future__ import annotations

import functools
import io
import marshal
import os
import re
import warnings
from pathlib import Path

from homekb.paths import NLTK_DATA_DIR

__all__ = ["lemma", "wordnet"]


class _Lines:
    """A WordNet data file read by byte offset, as NLTK's reader uses it (seek, tell,
    readline, discard_line), without NLTK's pure-Python seekable decoder: WordNet 3.0's
    files are ASCII, so a byte offset is a character offset. Loading the reader through
    NLTK's stream took 13-17 s on the shared cores; through this, about 3 s."""

    def __init__(self, path: str) -> None:
        self.name = path
        self._f = io.open(path, "rb")

    def readline(self) -> str:
        return self._f.readline().decode("utf-8")

    def discard_line(self) -> None:
        self._f.readline()

    def read(self, size: int = -1) -> str:
        return self._f.read(size).decode("utf-8")

    def seek(self, offset: int, whence: int = 0) -> int:
        return self._f.seek(offset, whence)

    def tell(self) -> int:
        return self._f.tell()

    def __iter__(self):
        for line in self._f:
            yield line.decode("utf-8")

    def close(self) -> None:
        self._f.close()

    def __enter__(self) -> "_Lines":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class _TrustedRegex:
    """What NLTK's WordNet reader calls its ``redos`` module for, by the standard ``re``.
    The reader runs those patterns only on WordNet's own files (a synset's gloss, its
    lemma names, the licence line), never on a user's text; NLTK's ReDoS guard puts each
    call under a timer, 1 ms a synset, which made reading the 15,000 kinds of "organism"
    take 17 s."""

    sub = staticmethod(re.sub)
    findall = staticmethod(re.findall)
    match = staticmethod(re.match)
    search = staticmethod(re.search)


_INDEX_COPY = "homekb-lemma-index.v1.marshal"


def _reader_class():
    import nltk
    import nltk.corpus.reader.wordnet as nltk_wordnet
    from nltk.corpus.reader.wordnet import WordNetCorpusReader

    nltk_wordnet.redos = _TrustedRegex  # see _TrustedRegex: WordNet's data only

    class _Reader(WordNetCorpusReader):
        """NLTK's reader with plain byte-offset files (``_Lines``), and no mapping of the
        data onto WordNet 3.0 for the Open Multilingual Wordnet: it is 3.0, and no OMW is
        installed, but NLTK builds the map anyway (index.sense read twice, 4-8 s)."""

        def open(self, file):
            return _Lines(self._root.join(file).path)

        def map_wn(self, version="wordnet"):
            return None

        def _load_lemma_pos_offset_map(self):
            """The lemma index (which synsets each lemma has), from a copy kept beside the
            data once built: parsing the four index files takes 3-4 s; the copy loads in
            a tenth of that. Rebuilt when a file changes; kept only where it can be written."""
            keep = Path(self._root.path) / _INDEX_COPY
            stamp = [nltk.__version__] + [list(os.stat(self._root.join(f"index.{x}").path)[6:9:2])
                                          for x in sorted(self._FILEMAP.values())]
            try:
                with open(keep, "rb") as f:
                    saved = marshal.load(f)
                if saved["stamp"] == stamp:
                    self._lemma_pos_offset_map.update(saved["map"])
                    return
            except (OSError, EOFError, ValueError, TypeError, KeyError):
                pass
            super()._load_lemma_pos_offset_map()
            tmp = keep.with_name(f".{keep.name}.{os.getpid()}.tmp")
            try:
                with open(tmp, "wb") as f:
                    marshal.dump({"stamp": stamp, "map": dict(self._lemma_pos_offset_map)}, f)
                os.replace(tmp, keep)
            except OSError:
                tmp.unlink(missing_ok=True)

    return _Reader


@functools.cache
def wordnet():
    """NLTK's WordNet corpus reader over the installed WordNet 3.0 (built once: loading costs ~1 s).

    Raises RuntimeError, naming the folder looked in, when setup has not installed the data.
    """
    import nltk

    root = NLTK_DATA_DIR / "corpora" / "wordnet"
    if not (root / "lexnames").is_file() or not (root / "data.noun").is_file():
        raise RuntimeError(f"WordNet data not found in {root}: run scripts/setup.sh")
    # NLTK only reads corpora below a directory on its data path.
    if str(NLTK_DATA_DIR) not in nltk.data.path:
        nltk.data.path.insert(0, str(NLTK_DATA_DIR))
    try:
        pointer = nltk.data.find("corpora/wordnet", paths=[str(NLTK_DATA_DIR)])
        with warnings.catch_warnings():
            # No Open Multilingual Wordnet is installed: English only, which is what we want.
            warnings.filterwarnings("ignore", message=".*multilingual functions are not available.*")
            return _reader_class()(pointer, None)
    except (LookupError, OSError) as exc:
        raise RuntimeError(
            f"WordNet data not found in {root} ({exc.__class__.__name__}: "
            f"{str(exc).strip().splitlines()[0] if str(exc).strip() else ''}): run scripts/setup.sh"
        ) from exc


def lemma(word: str) -> str:
    """The noun lemma of ``word`` by WordNet's morphy ("books" -> "book", "knives" -> "knife").

    A word WordNet does not know comes back as itself, lowercased, so a new name a user
    teaches the robot still matches itself. Multi-word names use underscores or spaces.
    """
    w = word.strip().lower()
    if not w:
        return w
    found = wordnet().morphy(w.replace(" ", "_"), "n")
    if found is None:
        return w
    return found.replace("_", " ") if " " in w else found
