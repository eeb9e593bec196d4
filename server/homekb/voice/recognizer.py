"""Listening: PocketSphinx over one utterance, constrained by a grammar, with a confidence.

``Recognizer.hear(audio, grammar)`` decodes once with the grammar named ``grammar`` (the
commands, or the answers a question expects) and reads the decoder's lattice for its
``NBEST`` best distinct hearings. The first of them that is a sentence of the grammar (ends
where a sentence may, and the parser reads it) is what was heard: a best path left
mid-sentence gives way to the next. PocketSphinx always lands somewhere in a grammar, and
its own scores say little about how sure it may be (its posterior is near 0.1 for right
and wrong hearings alike), so the confidence is the lattice's other sentences: the share of
the best few that say the same thing (up to articles and "please"). Speech the grammar
covers clearly is heard one way with only a determiner in doubt; a near miss ("bring the
notebook" for "bring me the book"), noise, or words the grammar lacks leave sentences
that say other things close behind, and the dialog asks "Did you say ...?" instead of
acting on it.

When the grammar finds no sentence of its own, the general US English language model is
the fallback: slower and far less accurate on a robot's vocabulary, but it hears what was
said outside it.

Each utterance is decoded whole, with its own cepstral means (the model's batch
normalisation), so a hearing does not depend on what was heard before it. A word the
dictionary lacks (a learned one) gets a pronunciation from espeak-ng's phonemes
(``homekb.voice.pronounce``), so it is in the grammars.
"""

from __future__ import annotations

import itertools
import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from homekb.voice.audio import Audio
from homekb.voice.fsg import compile_jsgf
from homekb.voice.pronounce import PronunciationError, pronounce

__all__ = ["Hearing", "Recognizer", "agreement", "content", "word_errors", "VoiceUnavailable"]

NBEST = 10  # distinct hearings read from the lattice (the best first)
NBEST_READ = 30  # lattice paths read for them (several paths say the same words)
AGREE = 4  # the best hearings that are sentences, whose agreement is the confidence
# PocketSphinx options over its defaults. dither: synthetic speech (espeak-ng) and padded
# audio hold runs of exact zeros, whose log energy is far outside anything the acoustic
# model was trained on; the +-1 of dither keeps those frames ordinary silence.
# fsgusealtpron off: the dictionary's reduced forms ("that" as DH AH T, "to" as T AH) made
# "the" heard as "that" and one-syllable words appear in a pause.
DECODER: dict = {"dither": True, "fsgusealtpron": False}
PRIOR_WEIGHT = float(os.environ.get("HOMEKB_VOICE_PRIOR", "3"))  # see Recognizer._weighted


class VoiceUnavailable(RuntimeError):
    """PocketSphinx (the PyPI ``pocketsphinx`` wheel) or espeak-ng is not installed."""


@dataclass(frozen=True)
class Hearing:
    """What the recognizer heard in one utterance.

    ``text``: the words ("" for nothing); ``confidence`` in [0, 1]; ``source``: "grammar"
    (the constrained grammar found a sentence of its own), "general" (the fallback model) or
    "none"; ``grammar``: which grammar listened ("command", "answer:place", ...);
    ``alternative``: the next-best sentence that says something else ("" for none); ``seconds``: the recognition's time;
    ``audio_seconds``: the utterance's length; ``hypotheses``: the lattice's best distinct
    hearings, best first (sentences of the grammar or not: the confidence's evidence)."""

    text: str
    confidence: float
    source: str
    grammar: str
    alternative: str = ""
    seconds: float = 0.0
    audio_seconds: float = 0.0
    hypotheses: tuple[str, ...] = ()

    def to_json(self) -> dict:
        return {"text": self.text, "confidence": round(self.confidence, 3), "source": self.source,
                "grammar": self.grammar, "alternative": self.alternative,
                "seconds": round(self.seconds, 3), "audio_seconds": round(self.audio_seconds, 3),
                "hypotheses": list(self.hypotheses)}


def word_errors(ref: list[str], hyp: list[str]) -> int:
    """Substitutions, insertions and deletions between two word lists (Levenshtein)."""
    prev = list(range(len(hyp) + 1))
    for i, r in enumerate(ref, 1):
        cur = [i] + [0] * len(hyp)
        for j, h in enumerate(hyp, 1):
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (r != h))
        prev = cur
    return prev[-1]


NEUTRAL = frozenset({"a", "an", "the", "some", "any", "this", "that", "these", "those",
                     "my", "your", "our", "please", "can", "could", "would", "will",
                     "hey", "hi", "hello", "ok", "okay", "robot"})
"""Words two hearings may differ in and still ask for the same thing ("get me a ball",
"get me the ball"; "could you find ...", "would you find ..."): articles and determiners,
and the polite words a command may begin with. A demonstrative said alone ("put that on
the table") still differs from "put it ..." by the other word."""


def _content(text: str) -> tuple[str, ...]:
    return tuple(w for w in text.split() if w not in NEUTRAL)


@dataclass
class _Grammar:
    jsgf: str
    accepts: Callable[[str], bool]
    automaton: object = None  # fsg.Automaton: whether a hearing ended where a sentence may
    meaning: Callable[[str], object] = _content  # what two hearings must share to agree


@dataclass
class Recognizer:
    """One PocketSphinx decoder with named grammars (thread-safe: one hearing at a time).

    ``model_dir``: a PocketSphinx model folder (default: the US English model the wheel
    ships); ``threshold``: below this confidence a hearing is to be confirmed; ``options``:
    PocketSphinx decoder options over ``DECODER`` (the benchmark tries beams with them)."""

    model_dir: str | Path | None = None
    threshold: float = 0.75
    options: dict = field(default_factory=dict)
    _grammars: dict[str, _Grammar] = field(default_factory=dict)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def __post_init__(self) -> None:
        try:
            from pocketsphinx import Decoder, get_model_path
        except ImportError:
            raise VoiceUnavailable("listening needs PocketSphinx: pip install pocketsphinx "
                                   "(scripts/setup.sh installs it)") from None
        root = Path(self.model_dir) if self.model_dir else Path(get_model_path()) / "en-us"
        self._dict_path = root / "cmudict-en-us.dict"
        self._decoder = Decoder(hmm=str(root / "en-us"), lm=str(root / "en-us.lm.bin"),
                                dict=str(self._dict_path), loglevel="FATAL", **{**DECODER, **self.options})
        self._priors: dict[str, float] = {}
        self._made: dict[str, bool] = {}  # word -> whether espeak-ng's phonemes made it known

    # ------------------------------------------------------------------ grammars

    def known(self, word: str) -> bool:
        """Whether the decoder can listen for ``word``: in the acoustic model's dictionary, or
        given a pronunciation made from espeak-ng's phonemes (a learned word, a house's own
        name), added to the dictionary once."""
        word = word.lower()
        if word in self._made:
            return self._made[word]
        if self._decoder.lookup_word(word) is not None:
            return True
        try:
            phones = pronounce(word)
            with self._lock:
                self._decoder.add_word(word, phones, True)
            self._made[word] = True
        except (PronunciationError, RuntimeError, ValueError):
            self._made[word] = False  # left out of the grammars, as before
        return self._made[word]

    @property
    def made_pronunciations(self) -> dict[str, str]:
        """The words given a pronunciation from espeak-ng, with their phones."""
        return {w: self._decoder.lookup_word(w) or "" for w, ok in self._made.items() if ok}

    def has(self, name: str, jsgf: str) -> bool:
        """Whether ``name`` is loaded with exactly this grammar text."""
        g = self._grammars.get(name)
        return g is not None and g.jsgf == jsgf

    def load(self, name: str, jsgf: str, accepts: Callable[[str], bool],
             meaning: Callable[[str], object] | None = None) -> None:
        """Load (or replace) the grammar ``name``; ``accepts`` says whether a hearing is a
        sentence of it (the parser's verdict); ``meaning``, what two hearings must share to
        agree (default: their words up to articles; an answer's parse: "yep" is "yes").
        Raises ValueError for a grammar PocketSphinx refuses, naming the grammar."""
        meaning = meaning or _content
        if self.has(name, jsgf):
            self._grammars[name].accepts = accepts
            self._grammars[name].meaning = meaning
            return
        auto = compile_jsgf(jsgf)
        words = sorted({w for _a, _b, w in auto.arcs if w is not None})
        unknown = [w for w in words if not self.known(w)]
        if unknown:
            raise ValueError(f"the recognition grammar {name!r} has words the dictionary lacks: "
                             + ", ".join(unknown[:10]))
        with self._lock:
            try:
                d = self._decoder
                start, final, arcs = auto.transitions()
                fsg = d.create_fsg(name, start, final, self._weighted(arcs))
                # a pause between two words, as PocketSphinx's own JSGF reader allows
                fsg.add_silence("<sil>", -1, float(d.config["silprob"]))
                d.add_fsg(name, fsg)
            except (ValueError, RuntimeError) as exc:
                raise ValueError(f"PocketSphinx refused the recognition grammar {name!r}: {exc}") from None
        self._grammars[name] = _Grammar(jsgf, accepts, auto, meaning)

    def _prior(self, word: str) -> float:
        """How common ``word`` is in English: its unigram probability in the general model."""
        if word not in self._priors:
            lm = self._decoder.get_lm()
            self._priors[word] = self._decoder.get_logmath().exp(lm.prob([word])) if lm else 1.0
        return self._priors[word]

    def _weighted(self, arcs: list[tuple]) -> list[tuple]:
        """Each word arc weighted by how common its word is against the commonest word that
        may come at the same point, to the power ``PRIOR_WEIGHT``: where the grammar allows
        "the", "that" and "our" alike, or "book" and "notebook", the usual word wins a close
        call, while what the grammar allows stays what it allows."""
        best: dict[int, float] = {}
        for arc in arcs:
            if len(arc) == 4:
                best[arc[0]] = max(best.get(arc[0], 0.0), self._prior(arc[3]))
        out = []
        for arc in arcs:
            if len(arc) == 4 and best[arc[0]] > 0:
                out.append((arc[0], arc[1], (self._prior(arc[3]) / best[arc[0]]) ** PRIOR_WEIGHT, arc[3]))
            else:
                out.append(arc)
        return out

    # ------------------------------------------------------------------ hearing

    def hear(self, audio: Audio, grammar: str, *, fallback: bool = True) -> Hearing:
        """What ``audio`` says, listened for with the grammar ``grammar`` (loaded first);
        with ``fallback``, the general model's hearing when the grammar finds nothing of its own."""
        g = self._grammars.get(grammar)
        if g is None:
            raise KeyError(f"no recognition grammar {grammar!r} is loaded")
        started = time.perf_counter()
        x = audio.padded()
        with self._lock:
            hypotheses = self._decode(x, grammar, nbest=NBEST)
            # the hearings that are sentences of the grammar, best first: a best path that
            # PocketSphinx left mid-sentence ("deliver the bottle of water to the side" for
            # "... sideboard", "give me the cup at") gives way to the next that ends where a
            # sentence may and that the parser reads
            sentences = [h for h in hypotheses if g.automaton.accepts(h.split()) and g.accepts(h)]
            heard, source = (sentences[0], "grammar") if sentences else ("", "none")
            if not sentences and fallback:
                general = self._decode(x, None)
                if general:
                    heard, source = general[0], "general"
        # the general model's hearing (outside every sentence the robot reads) has no
        # confidence of its own here: 0, so it is never acted on unconfirmed
        confidence = 0.0
        other = ""
        if source == "grammar":
            said = g.meaning(heard)
            votes = [(g.meaning(h) == said) if h in sentences else _prefix_of(_content(h), _content(heard))
                     for h in hypotheses[:AGREE]]
            confidence = sum(votes) / len(votes)
            other = next((h for h in sentences[1:] if g.meaning(h) != said), "")
        return Hearing(heard, confidence, source, grammar, other,
                       time.perf_counter() - started, audio.seconds, tuple(hypotheses))

    def _decode(self, x: Audio, search: str | None, nbest: int = 1) -> list[str]:
        """The distinct hearings of ``x`` with ``search`` (None: the general model), best
        first, at most ``nbest``. The whole utterance goes in at once, so its cepstral means
        are its own (the model's batch normalisation): a hearing does not depend on the one
        before it, and a new voice or microphone is heard right from its first word."""
        d = self._decoder
        d.activate_search(search)
        d.start_utt()
        d.process_raw(x.samples.tobytes(), full_utt=True)
        d.end_utt()
        h = d.hyp()
        best = " ".join(h.hypstr.split()) if h is not None else ""
        out = [best] if best else []
        if nbest > 1 and best:
            for n in itertools.islice(d.nbest(), NBEST_READ):
                text = " ".join(n.hypstr.split())
                if text and text not in out:
                    out.append(text)
                if len(out) >= nbest:
                    break
        return out


def _prefix_of(a: tuple[str, ...], b: tuple[str, ...]) -> bool:
    """Whether one word sequence begins the other: a path left mid-sentence ("put the bowl
    on the") or run on past its end ("give me the cup at") says what the sentence says."""
    n = min(len(a), len(b))
    return n > 0 and a[:n] == b[:n]


def content(text: str) -> tuple[str, ...]:
    """What a hearing asks for, up to articles and "please": the default meaning by which
    the confidence compares two hearings of one utterance."""
    return _content(text)


def agreement(sentences: list[str], meaning: Callable[[str], object] = content) -> float:
    """The share of ``sentences`` (hearings of one utterance, best first) that mean what the
    first means. ``Recognizer.hear``'s confidence is this over the lattice's best few
    hearings (a path that is no sentence counts as agreeing when it begins, or is begun by,
    the heard one): where the sound was clear, they differ from the best only in a
    determiner or a pause; where it was not ("find the soap" or "i need the soap"; "bottle
    of water" or "bottle and water"), they say other things, and the robot asks "Did you
    say ...?"."""
    if not sentences:
        return 0.0
    best = meaning(sentences[0])
    return sum(meaning(s) == best for s in sentences) / len(sentences)
