"""Listening: PocketSphinx over one utterance, constrained by a grammar, with a confidence.

``Recognizer.hear(audio, grammar)`` decodes with the grammar named ``grammar`` (the
commands, or the answers a question expects). PocketSphinx always lands somewhere in a
grammar, and its own scores say little about how sure it may be (its lattice posterior is
near 0.1 for right and wrong hearings alike), so the confidence is asked another way: the
audio is decoded a second time shifted by half a frame (5 ms), and the confidence is how
far the two hearings agree (1 minus their word error rate). Speech the grammar covers
clearly is heard the same both times; a near miss ("bring the notebook" for "bring me the
book"), noise, or words the grammar lacks land on a knife's edge between two paths and
tip differently, and the confidence drops, so that the dialog asks "Did you say ...?"
instead of acting on it.

When the grammar finds no sentence of its own (nothing, or a path that did not end in the
grammar), the general US English language model is the fallback: slower (a second or two)
and far less accurate on a robot's vocabulary, but it hears what was said outside it.

The front end, as measured on espeak-ng's speech (``bench/README.md``, "Issue 17, third
pass"): a faint noise floor is added first (``FLOOR``: Gaussian, seeded by the utterance,
so a hearing is repeatable), because runs of exact-zero samples (espeak-ng's pauses and
stop closures, a digital source's silence) are nothing a microphone gives and throw the
log energies and the noise estimate far off; each utterance is decoded whole
(``full_utt``), so its cepstral means are its own (batch normalisation) and a hearing does
not depend on what was heard before it; and each word is listened for in its dictionary
pronunciation only (``fsgusealtpron`` off: the reduced "that" DH AH T took the place of
"the" all over).

A word the dictionary lacks (a learned one, or "sideboard") gets a pronunciation from
espeak-ng's phonemes (``homekb.voice.pronounce``), so it is in the grammars.
"""

from __future__ import annotations

import itertools
import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from homekb.voice.audio import Audio
from homekb.voice.fsg import compile_jsgf
from homekb.voice.pronounce import PronunciationError, pronounce

__all__ = ["Hearing", "Recognizer", "word_errors", "VoiceUnavailable"]

SHIFT = 80  # samples (5 ms, half a frame) the second decode starts later
FLOOR = float(os.environ.get("HOMEKB_VOICE_FLOOR", "120"))  # noise floor's standard deviation (of 32768)
NBEST = int(os.environ.get("HOMEKB_VOICE_NBEST", "20"))  # lattice paths read where the best is no sentence
DECODER: dict = {"fsgusealtpron": False}  # PocketSphinx options over its defaults
PRIOR_WEIGHT = float(os.environ.get("HOMEKB_VOICE_PRIOR", "3"))  # see Recognizer._weighted


class VoiceUnavailable(RuntimeError):
    """PocketSphinx (the PyPI ``pocketsphinx`` wheel) or espeak-ng is not installed."""


@dataclass(frozen=True)
class Hearing:
    """What the recognizer heard in one utterance.

    ``text``: the words ("" for nothing); ``confidence`` in [0, 1]; ``source``: "grammar"
    (the constrained grammar found a sentence of its own), "general" (the fallback model) or
    "none"; ``grammar``: which grammar listened ("command", "answer:place", ...);
    ``alternative``: what the shifted decode heard; ``seconds``: the recognition's time;
    ``audio_seconds``: the utterance's length."""

    text: str
    confidence: float
    source: str
    grammar: str
    alternative: str = ""
    seconds: float = 0.0
    audio_seconds: float = 0.0

    def to_json(self) -> dict:
        return {"text": self.text, "confidence": round(self.confidence, 3), "source": self.source,
                "grammar": self.grammar, "alternative": self.alternative,
                "seconds": round(self.seconds, 3), "audio_seconds": round(self.audio_seconds, 3)}


def word_errors(ref: list[str], hyp: list[str]) -> int:
    """Substitutions, insertions and deletions between two word lists (Levenshtein)."""
    prev = list(range(len(hyp) + 1))
    for i, r in enumerate(ref, 1):
        cur = [i] + [0] * len(hyp)
        for j, h in enumerate(hyp, 1):
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (r != h))
        prev = cur
    return prev[-1]


@dataclass
class _Grammar:
    jsgf: str
    accepts: Callable[[str], bool]
    automaton: object = None  # fsg.Automaton: whether a hearing ended where a sentence may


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
        name: "sideboard" is not in cmudict), added to the dictionary once."""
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

    def load(self, name: str, jsgf: str, accepts: Callable[[str], bool]) -> None:
        """Load (or replace) the grammar ``name``; ``accepts`` says whether a hearing is a
        sentence of it (the parser's verdict). Raises ValueError for a grammar PocketSphinx
        refuses, naming the grammar."""
        if self.has(name, jsgf):
            self._grammars[name].accepts = accepts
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
        self._grammars[name] = _Grammar(jsgf, accepts, auto)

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
        x = floored(audio.padded())
        with self._lock:
            def sentence(text: str) -> bool:
                return bool(text) and g.automaton.accepts(text.split()) and g.accepts(text)
            strict = self._decode(x, grammar, sentence)
            shifted = self._decode(Audio(x.samples[SHIFT:]), grammar, sentence)
            heard, source = strict, "grammar"
            # a path PocketSphinx left mid-sentence ("deliver the bottle of water to the side"
            # for "... sideboard") is no sentence of the grammar, even where the parser, which
            # takes any word for a name, would read it
            if not sentence(strict):
                heard, source = "", "none"
                if fallback:
                    general = self._decode(x, None)
                    if general:
                        heard, source = general, "general"
        confidence = 0.0
        if source == "grammar":
            ref = heard.split()
            confidence = max(0.0, 1.0 - word_errors(ref, shifted.split()) / len(ref))
        # the general model's hearing (outside every sentence the robot reads) has no
        # confidence of its own here: 0, so it is never acted on unconfirmed
        return Hearing(heard, confidence, source, grammar, shifted,
                       time.perf_counter() - started, audio.seconds)

    def _decode(self, x: Audio, search: str | None,
                sentence: Callable[[str], bool] | None = None) -> str:
        """One decode of the whole utterance (its own cepstral means: batch normalisation).
        With ``sentence``: where the best path is none (it stopped mid-sentence: a final stop's
        release heard as "at", a last word cut short), the best of the lattice's next
        ``NBEST`` paths that is one."""
        d = self._decoder
        d.activate_search(search)
        d.start_utt()
        d.process_raw(x.samples.tobytes(), full_utt=True)
        d.end_utt()
        h = d.hyp()
        best = " ".join(h.hypstr.split()) if h is not None else ""
        if sentence is None or not best or sentence(best) or NBEST <= 0:
            return best
        for n in itertools.islice(d.nbest(), NBEST):
            text = " ".join(n.hypstr.split())
            if sentence(text):
                return text
        return best


def floored(x: Audio, level: float | None = None) -> Audio:
    """``x`` with a faint Gaussian noise floor (standard deviation ``level``, default
    ``FLOOR``), seeded by the utterance's length so the same audio is heard the same way:
    exact-zero runs have no log energy a model was trained on."""
    level = FLOOR if level is None else level
    if level <= 0:
        return x
    noise = np.random.default_rng(len(x.samples)).normal(0.0, level, len(x.samples))
    return Audio(np.clip(x.samples + noise, -32768, 32767).astype(np.int16))
