"""A word's noun senses and their hypernym chains, from WordNet 3.0 (thesis Algorithm 6).

The robot learns objects, so only noun senses count. Each sense comes with its synset's
members (its synonyms) and the chain of hypernym sets above it, each set with its own
synonyms ("instrumentality", "instrumentation"). Where WordNet gives a synset several
hypernyms, the chain follows the most specific one, as an ontology's subClassOf chain
must be a line; ``all_hypernyms`` keeps Algorithm 6's whole depth-first list.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field

from homekb.api import errors
from homekb.lang.wordnet import wordnet
from homekb.paths import NLTK_DATA_DIR

__all__ = ["HypernymSet", "Sense", "UnknownWord", "senses_of", "synset_info", "is_ancestor",
           "hyponym_lemmas", "is_dominant", "normalise_word", "gloss_nouns", "PHYSICAL"]

#: What a picture can show: a physical entity (an object, a substance, a living thing),
#: not an abstraction ("a jerky pulling movement", "a sharp strain on muscles").
PHYSICAL = "physical_entity.n.01"

MAX_WORD_LENGTH = 60
_WORD = re.compile(r"[A-Za-z][A-Za-z0-9'’.-]*(?:[ _-][A-Za-z0-9'’.-]+)*\Z")


class UnknownWord(errors.NotFound):
    """A word with no noun sense in WordNet (or not a word at all)."""


@dataclass(frozen=True)
class HypernymSet:
    """One synset on a chain: its NLTK name ("seal.n.08"), its lemmas as said
    ("seal"; "hand tool"), and its gloss."""

    synset: str
    lemmas: tuple[str, ...]
    gloss: str

    @property
    def name(self) -> str:
        return self.lemmas[0]

    def to_json(self) -> dict:
        return {"synset": self.synset, "lemmas": list(self.lemmas), "gloss": self.gloss}


@dataclass(frozen=True)
class Sense:
    """Noun sense ``number`` (1-based, WordNet's order) of ``word``."""

    word: str
    number: int
    synset: str
    lemmas: tuple[str, ...]
    gloss: str
    chain: tuple[HypernymSet, ...]              # nearest first, to the root
    all_hypernyms: tuple[HypernymSet, ...] = field(default=(), repr=False)

    @property
    def synonyms(self) -> tuple[str, ...]:
        """The synset's members other than the word itself ("spanner" for wrench.n.03)."""
        return tuple(lem for lem in self.lemmas if lem.lower() != self.word.lower())

    @property
    def short_name(self) -> str:
        """What the robot calls this sense in a question: the first synonym other than
        the word, else the nearest hypernym ("Is it a spanner or a twist?")."""
        if self.synonyms:
            return self.synonyms[0]
        return self.chain[0].name if self.chain else self.word

    @property
    def physical(self) -> bool:
        """Whether the sense is a thing a picture can show (under physical_entity)."""
        return any(h.synset == PHYSICAL for h in self.all_hypernyms) or is_ancestor(PHYSICAL, self.synset)

    def to_json(self) -> dict:
        return {"number": self.number, "synset": self.synset, "lemmas": list(self.lemmas),
                "gloss": self.gloss, "chain": [h.to_json() for h in self.chain]}


def normalise_word(name: str) -> str:
    """The name as WordNet looks it up: trimmed, single spaces, lower case.
    Raises InvalidArgument for something that cannot be a name."""
    if not isinstance(name, str):
        raise errors.InvalidArgument(f"a name must be text, not {type(name).__name__}")
    text = " ".join(name.strip().split())
    if not text:
        raise errors.InvalidArgument("the name is empty: say what the object is called")
    if len(text) > MAX_WORD_LENGTH:
        raise errors.InvalidArgument(f"the name is {len(text)} characters long; at most "
                                     f"{MAX_WORD_LENGTH} are accepted")
    if not _WORD.match(text):
        raise UnknownWord(f"'{text}' is not a word I can look up: use letters, digits, spaces "
                          "or hyphens")
    return text.lower().replace("_", " ")


def _lemma_text(name: str) -> str:
    return name.replace("_", " ")


def synset_info(name: str) -> HypernymSet:
    """The synset called ``name`` ("tool.n.01") as a HypernymSet."""
    s = wordnet().synset(name)
    return HypernymSet(s.name(), tuple(_lemma_text(lem.name()) for lem in s.lemmas()), s.definition())


def _parents(s):
    """Hypernyms, most specific first (NLTK keeps them in a set, so its order varies
    between runs): "person" goes up to "organism" before "causal agent", as the thesis's
    washer example does."""
    return sorted(s.hypernyms() + s.instance_hypernyms(), key=lambda p: (-p.min_depth(), p.name()))


def _children(s):
    return sorted(s.hyponyms() + s.instance_hyponyms(), key=lambda c: c.name())


def _chain(s) -> tuple[HypernymSet, ...]:
    out, seen = [], set()
    cur = s
    while True:
        ps = _parents(cur)
        if not ps or ps[0].name() in seen:
            return tuple(out)
        cur = ps[0]
        seen.add(cur.name())
        out.append(HypernymSet(cur.name(), tuple(_lemma_text(lem.name()) for lem in cur.lemmas()),
                               cur.definition()))


def _algorithm6(s) -> tuple[HypernymSet, ...]:
    """GETHYPERNYMSOFSYNSET of Algorithm 6 without the synset itself: depth first over
    every hypernym, each synset once."""
    out: list[HypernymSet] = []
    seen: set[str] = set()

    def visit(x) -> None:
        for p in _parents(x):
            if p.name() in seen:
                continue
            seen.add(p.name())
            out.append(HypernymSet(p.name(), tuple(_lemma_text(lem.name()) for lem in p.lemmas()),
                                   p.definition()))
            visit(p)

    visit(s)
    return tuple(out)


def senses_of(name: str) -> list[Sense]:
    """The noun senses of ``name`` in WordNet's order (thesis Algorithm 6).

    Plurals and inflections are reduced by morphy ("wrenches" -> "wrench"). Raises
    UnknownWord when WordNet has no noun by that name.
    """
    word = normalise_word(name)
    wn = wordnet()
    key = word.replace(" ", "_")
    synsets = wn.synsets(key, pos="n")
    if not synsets:
        raise UnknownWord(f"WordNet has no noun '{word}': I cannot tell what kind of thing it "
                          "is (check the spelling, or use the singular)")
    base = wn.morphy(key, "n") or key
    word = _lemma_text(base)
    out = []
    for i, s in enumerate(synsets, 1):
        out.append(Sense(word=word, number=i, synset=s.name(),
                         lemmas=tuple(_lemma_text(lem.name()) for lem in s.lemmas()),
                         gloss=s.definition(), chain=_chain(s), all_hypernyms=_algorithm6(s)))
    return out


@functools.lru_cache(maxsize=65536)
def is_ancestor(general: str, specific: str) -> bool:
    """Whether synset ``general`` is ``specific`` or above it (hypernym closure)."""
    if general == specific:
        return True
    wn = wordnet()
    try:
        g, s = wn.synset(general), wn.synset(specific)
    except Exception:  # noqa: BLE001 - a malformed name in a KB annotation matches nothing
        return False
    return g in set(s.closure(_parents))


def hyponym_lemmas(synset: str, max_depth: int = 6) -> list[tuple[str, int, str]]:
    """(lemma, depth, synset) for the synsets below ``synset``, nearest first; each lemma
    once. Lets a captioned corpus answer "kinds of hand tool" (hammer, saw, ...)."""
    wn = wordnet()
    root = wn.synset(synset)
    seen_syn = {root.name()}
    frontier = [root]
    out: list[tuple[str, int, str]] = []
    seen_lemma: set[str] = set()
    for depth in range(1, max_depth + 1):
        nxt = []
        for s in frontier:
            for h in _children(s):
                if h.name() in seen_syn:
                    continue
                seen_syn.add(h.name())
                nxt.append(h)
                for lem in h.lemmas():
                    t = lem.name().lower()
                    if t not in seen_lemma:
                        seen_lemma.add(t)
                        out.append((t, depth, h.name()))
        frontier = nxt
        if not frontier:
            break
    return out


@functools.lru_cache(maxsize=1)
def _sense_counts() -> dict[str, int]:
    """WordNet's sense counts (``cntlist.rev``) by sense key, read once: NLTK finds each
    by a binary search of the file, and one cold learning's "kinds of" walks ask for
    thousands (2-3 s of it on the shared cores)."""
    out: dict[str, int] = {}
    with open(NLTK_DATA_DIR / "corpora" / "wordnet" / "cntlist.rev", encoding="utf-8") as f:
        for line in f:
            parts = line.split()
            if len(parts) == 3:
                out[parts[0]] = int(parts[2])
    return out


@functools.lru_cache(maxsize=200_000)
def _counts(lemma: str) -> tuple[tuple[str, int], ...]:
    wn = wordnet()
    counts = _sense_counts()
    out = []
    for s in wn.synsets(lemma, pos="n"):
        c = sum(counts.get(lem.key(), 0) for lem in s.lemmas() if lem.name().lower() == lemma)
        out.append((s.name(), c))
    return tuple(out)


def is_dominant(lemma: str, synset: str) -> bool:
    """Whether ``synset`` is the most frequent noun sense of ``lemma`` (WordNet's sense
    counts; ties count), so a caption saying the lemma most likely means it: "hammer" the
    tool, but "truck" not the hand truck."""
    counts = _counts(lemma)
    mine = next((c for s, c in counts if s == synset), 0)
    return not any(c > mine for _s, c in counts)


_GLOSS_STOP = frozenset("""something someone thing things kind sort type part use used one
ones way form act state quality usually especially often etc who whom whose which that what
where when with from into onto than then there this these those have has having many much
more most other such very being""".split())


def gloss_nouns(sense: Sense) -> list[str]:
    """Nouns of the sense's gloss, in order, each once, not the word: what the sense is
    described by ("disk", "leakage" for washer.n.02), to search for with the word."""
    wn = wordnet()
    out: list[str] = []
    word = sense.word.lower()
    for tok in re.findall(r"[a-z]+", sense.gloss.lower()):
        if len(tok) < 3 or tok in _GLOSS_STOP or tok == word:
            continue
        base = wn.morphy(tok, "n")
        if base is None or base in out or base == word:
            continue
        # a word that is mostly an adjective or a verb ("flat", "cut", "hold") says little
        nouns = len(wn.synsets(base, pos="n"))
        if nouns and nouns >= max(len(wn.synsets(tok, pos="a")), len(wn.synsets(tok, pos="v"))):
            out.append(base)
    return out
