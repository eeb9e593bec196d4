"""How near a misspelt word is to a name the KB knows: by letters and by sound.

"Did you mean ...?" (``Grounder.suggest``) offers the KB's nearest name for a word it
does not know. Two measures, because people misspell two ways:

* **by letters** (a slip of the keys: "bottel", "dictionery"): the edit distance with
  transpositions (optimal string alignment), stopped as soon as it must exceed the limit,
  so that the whole lexicon is scanned in a few milliseconds;
* **by sound** (a word written as heard: "bokks" for book, "kup" for cup, "fone" for
  phone): a phonetic key, a small Metaphone of our own for English spelling (the
  consonants as they sound, vowels after the first letter dropped, doubles folded, a
  plural "s" left out), the same for every word of a phrase.

Neither corrects anything: they rank the names the user is then asked about.
"""

from __future__ import annotations

import functools
import re

_VOWELS = frozenset("aeiouy")

#: spellings of one sound, tried longest first at each position (after the word's start rules)
_GROUPS: tuple[tuple[str, str], ...] = (
    ("tch", "X"), ("sch", "SK"), ("ch", "X"), ("sh", "X"), ("ph", "F"), ("th", "0"), ("gh", ""),
    ("ck", "K"), ("dg", "J"), ("wh", "W"), ("qu", "KW"), ("x", "KS"),
)

#: a word's first letters that are not said ("knife", "write", "gnome", "psalm")
_SILENT_START = re.compile(r"^(?:kn|gn|pn|wr|ps)")

_SOUND = {"b": "B", "c": "K", "d": "T", "f": "F", "g": "K", "h": "", "j": "J", "k": "K", "l": "L", "m": "M",
          "n": "N", "p": "P", "q": "K", "r": "R", "s": "S", "t": "T", "v": "F", "w": "W", "z": "S"}


@functools.lru_cache(maxsize=65536)
def phonetic_key(words: str) -> str:
    """The sound of ``words`` as a key: "book" and "bokks" -> "BK", "cup" and "kup" -> "KP",
    "bottle of wine" and "botel of wyne" -> "BTL F WN". Words of the same key sound alike."""
    return " ".join(_word_key(w) for w in re.findall(r"[a-z]+", words.lower()))


def _word_key(word: str) -> str:
    if len(word) > 3 and word.endswith("s") and not word.endswith("ss"):
        word = word[:-1]  # a plural, or a misspelt one: "bokks" is said like "books"
    word = _SILENT_START.sub(lambda m: m.group(0)[1], word)
    out: list[str] = []
    i = 0
    while i < len(word):
        ch = word[i]
        if ch in _VOWELS:
            if i == 0:
                out.append("A")  # a word that starts with a vowel keeps one mark of it
            i += 1
            continue
        for spelling, sound in _GROUPS:
            if word.startswith(spelling, i):
                out.append(sound)
                i += len(spelling)
                break
        else:
            nxt = word[i + 1] if i + 1 < len(word) else ""
            if ch == "c" and nxt in ("e", "i", "y"):
                out.append("S")  # "cider", "cereal"
            elif ch == "g" and nxt in ("e", "i", "y"):
                out.append("J")  # "ginger" (but "get": too rare in names of things to matter)
            else:
                out.append(_SOUND.get(ch, ""))
            i += 1
    key = "".join(out)
    return re.sub(r"(.)\1+", r"\1", key)  # "kk" and "ck k" said once


def edit_distance(a: str, b: str, limit: int) -> int:
    """The optimal-string-alignment distance of ``a`` and ``b`` (insert, delete, substitute,
    swap two neighbours), or ``limit + 1`` as soon as it must exceed ``limit``. Only the
    cells within ``limit`` of the diagonal are computed (a longer detour costs more than
    the limit), so a scan of the whole lexicon stays within milliseconds."""
    if abs(len(a) - len(b)) > limit:
        return limit + 1
    if a == b:
        return 0
    over = limit + 1
    n = len(b)
    prev2: list[int] = []
    prev = [j if j <= limit else over for j in range(n + 1)]
    for i in range(1, len(a) + 1):
        row = [over] * (n + 1)
        if i <= limit:
            row[0] = i
        ai = a[i - 1]
        best = row[0]
        for j in range(max(1, i - limit), min(n, i + limit) + 1):
            d = prev[j - 1] + (ai != b[j - 1])
            if prev[j] + 1 < d:
                d = prev[j] + 1
            if row[j - 1] + 1 < d:
                d = row[j - 1] + 1
            if i > 1 and j > 1 and ai == b[j - 2] and a[i - 2] == b[j - 1] and prev2[j - 2] + 1 < d:
                d = prev2[j - 2] + 1
            row[j] = d if d < over else over
            if d < best:
                best = d
        if best > limit:
            return over
        prev2, prev = prev, row
    return prev[n] if prev[n] <= limit else over


def letter_limit(said: str) -> int:
    """How many slips of the keys a word may have and still be offered: one up to six
    letters, two above."""
    return 1 if len(said) <= 6 else 2


def nearness(said: str, name: str) -> tuple[int, int, int] | None:
    """How near ``name`` (a name of the KB's lexicon) is to what was ``said``, as a sort key
    (smaller is nearer: by letters within the limit first, then alike in sound, then the
    closer length), or None when it is near by neither measure. Alike in sound counts
    only within two edits by letters, for three letters or more and a key of two
    consonants or more, so that short keys do not make every short name alike ("tea" and
    "toy" are both T)."""
    if name == said:
        return None
    limit = letter_limit(said)
    d = edit_distance(said, name, max(limit, 2))
    if d <= limit and len(said) >= 4:
        return (0, d, abs(len(name) - len(said)))
    key = phonetic_key(said)
    if d <= 2 and len(said) >= 3 and len(key.replace(" ", "").replace("A", "")) >= 2 and key == phonetic_key(name):
        return (1, d, abs(len(name) - len(said)))
    return None


__all__ = ["edit_distance", "letter_limit", "nearness", "phonetic_key"]
