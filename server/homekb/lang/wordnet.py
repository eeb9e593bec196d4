"""WordNet 3.0 through NLTK, from the copy that ``scripts/setup.sh`` installs.

Language uses it for noun lemmas (the user says "books", the KB knows "book"), and
concept learning for a word's noun senses and hypernym chains (thesis Algorithm 6).
The data is Debian's WordNet 3.0, copied into ``.venv/nltk_data/corpora/wordnet/``
(NLTK refuses symlinks and files another account could write); nothing is downloaded.
"""

from __future__ import annotations

import functools
import warnings

from homekb.paths import NLTK_DATA_DIR

__all__ = ["lemma", "wordnet"]


@functools.cache
def wordnet():
    """NLTK's WordNet corpus reader over the installed WordNet 3.0 (built once: loading costs ~1 s).

    Raises RuntimeError, naming the folder looked in, when setup has not installed the data.
    """
    import nltk
    from nltk.corpus.reader.wordnet import WordNetCorpusReader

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
            return WordNetCorpusReader(pointer, None)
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
