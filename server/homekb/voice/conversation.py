"""A spoken dialog: the robot listens for a command, asks by voice, confirms what it is unsure of.

``Listener`` keeps the recognition grammars in step with the KB: the command grammar and one
per answer type, generated from the Lark grammars and the KB's names, generated again when
the lexicon changes (a word learned, a world loaded). ``VoiceDialog`` is the dialog's user
(``answer(question)``, as the interpreter asks it): it says each question through the
speaker, listens for the answer with the grammar of the type the question expects (a room,
a piece of furniture, a thing, yes or no), and when a hearing's confidence is low (or only
the general model heard something) it asks "Did you say: ...?" and listens for yes or no; a
"no" is answered "Please say it again." and the next utterance is heard. ``run_spoken``
puts it together with an interpreter: the command heard, interpreted, the confirmations in
the transcript, the result said.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Protocol

from homekb.api.goals import Interpretation
from homekb.api.protocol import KnowledgeAPI
from homekb.api.questions import Question, User
from homekb.api.steps import Exchange
from homekb.lang.answers import AnswerSyntaxError, parse_answer
from homekb.lang.commands import CommandSyntaxError, parse_command
from homekb.voice.audio import Audio
from homekb.voice.jsgf import ANSWER_STARTS, answer_jsgf, command_jsgf
from homekb.voice.recognizer import Hearing, Recognizer
from homekb.voice.speech import Speaker
from homekb.voice.vocabulary import fingerprint, vocabulary_of

__all__ = ["Ears", "Utterances", "Listener", "VoiceDialog", "run_spoken", "COMMAND", "MAX_TRIES"]

COMMAND = "command"
MAX_TRIES = 2  # hearings of one command or answer before the robot gives up on it


class Ears(Protocol):
    """Where utterances come from: ``next(listening_for)`` is the next one (None: no more)."""

    def next(self, listening_for: str) -> Audio | None: ...


@dataclass
class Utterances:
    """Utterances given in advance, heard in order (WAV files, ``--listen -``, a test)."""

    items: list[Audio]

    def next(self, listening_for: str) -> Audio | None:
        return self.items.pop(0) if self.items else None


def _parses_command(text: str) -> bool:
    try:
        parse_command(text)
        return True
    except CommandSyntaxError:
        return False


def _parses_answer(expects: str) -> Callable[[str], bool]:
    def accepts(text: str) -> bool:
        try:
            parse_answer(text, expects)
            return True
        except AnswerSyntaxError:
            return False
    return accepts


class Listener:
    """The recognizer with grammars generated from one KB (any KnowledgeAPI), kept current."""

    def __init__(self, kb: KnowledgeAPI, recognizer: Recognizer | None = None) -> None:
        self.kb = kb
        self.recognizer = recognizer or Recognizer()
        self._stamp: str | None = None
        self._vocab = None
        self._lock = threading.Lock()

    def grammar(self, listening_for: str) -> str:
        """The name of the loaded grammar for ``listening_for`` ("command", or an answer type
        such as "room"), generated first when the KB's names changed since it was made."""
        if listening_for != COMMAND and listening_for not in ANSWER_STARTS:
            raise ValueError(f"cannot listen for {listening_for!r}: a command or an answer of type "
                             + ", ".join(ANSWER_STARTS))
        with self._lock:
            lexicon = self.kb.lexicon()
            stamp = fingerprint(lexicon)
            if stamp != self._stamp:
                self._vocab = vocabulary_of(self.kb, lexicon)
                self._stamp = stamp
            r = self.recognizer
            if listening_for == COMMAND:
                name, jsgf, accepts = COMMAND, command_jsgf(self._vocab, r.known), _parses_command
            else:
                name = f"answer:{listening_for}"
                jsgf, accepts = answer_jsgf(listening_for, self._vocab, r.known), _parses_answer(listening_for)
            r.load(name, jsgf, accepts)  # a no-op when the text is the same
            return name

    def hear(self, audio: Audio, listening_for: str, *, fallback: bool = True) -> Hearing:
        """What ``audio`` says, heard with the grammar for ``listening_for`` (and the general
        model when the grammar finds nothing, with ``fallback``)."""
        return self.recognizer.hear(audio, self.grammar(listening_for), fallback=fallback)


@dataclass
class VoiceDialog:
    """The user of a spoken dialog: questions said, answers heard, unsure hearings confirmed.

    ``hearings``: every hearing, in order; ``confirmations``: each "Did you say" exchange with
    the number of the robot's questions answered before it (where it goes in the transcript)."""

    listener: Listener
    ears: Ears
    speaker: Speaker | None = None
    threshold: float | None = None
    on_question: Callable[[Question], None] | None = None  # each question, before it is heard
    on_heard: Callable[[Hearing], None] | None = None      # each hearing, as it is made
    hearings: list[Hearing] = field(default_factory=list)
    confirmations: list[tuple[int, Exchange]] = field(default_factory=list)
    _answered: int = 0

    @property
    def _threshold(self) -> float:
        return self.listener.recognizer.threshold if self.threshold is None else self.threshold

    def say(self, text: str) -> None:
        if self.speaker is not None:
            self.speaker.say(text)

    def command(self) -> str | None:
        """The command heard (confirmed when unsure), or None when nothing usable was heard."""
        return self._listen(COMMAND)

    def answer(self, question: Question) -> str | None:
        """Say ``question``, hear the answer with the grammar of what it expects."""
        if self.on_question is not None:
            self.on_question(question)
        self.say(question.text)
        expects = question.expects if question.expects in ANSWER_STARTS else "choice"
        text = self._listen(expects)
        self._answered += 1
        return text

    def _listen(self, listening_for: str) -> str | None:
        for attempt in range(MAX_TRIES):
            audio = self.ears.next(listening_for)
            if audio is None:
                return None
            heard = self._heard(self.listener.hear(audio, listening_for))
            if heard.text and heard.source == "grammar" and heard.confidence >= self._threshold:
                return heard.text
            if heard.text:
                confirmed = self._confirm(heard.text)
                if confirmed is None:
                    return None
                if confirmed:
                    return heard.text
            if attempt + 1 < MAX_TRIES:
                self.say("Please say it again.")
        return None

    def _heard(self, heard: Hearing) -> Hearing:
        self.hearings.append(heard)
        if self.on_heard is not None:
            self.on_heard(heard)
        return heard

    def _confirm(self, text: str) -> bool | None:
        """Ask "Did you say: ...?"; True for yes, False for no, None when no answer came."""
        question = f"Did you say: {text}?"
        if self.on_question is not None:
            self.on_question(Question("confirm", question, "yes_no", ("yes", "no"), text))
        self.say(question)
        audio = self.ears.next("yes_no")
        if audio is None:
            self.confirmations.append((self._answered, Exchange("confirm", question, None)))
            return None
        heard = self._heard(self.listener.hear(audio, "yes_no"))
        self.confirmations.append((self._answered, Exchange("confirm", question, heard.text or None)))
        try:
            polar = parse_answer(heard.text, "yes_no").kind if heard.text else None
        except AnswerSyntaxError:
            polar = None
        return polar == "yes"


def merged_transcript(transcript: list[Exchange], confirmations: list[tuple[int, Exchange]]) -> list[Exchange]:
    """The interpreter's transcript with each confirmation before the answer it confirmed."""
    out: list[Exchange] = []
    pending = list(confirmations)
    for i, ex in enumerate([*transcript, None]):
        while pending and pending[0][0] <= i:
            out.append(pending.pop(0)[1])
        if ex is not None:
            out.append(ex)
    return out


def run_spoken(interpret: Callable[[str, User], Interpretation], dialog: VoiceDialog) -> Interpretation:
    """Hear a command, interpret it with ``dialog`` as the user, say the result.

    ``interpret(text, user)`` is the interpreter (``Interpreter(kb).run``, a client's
    ``say``). A command that was not heard gives ok False and "I did not hear a command"."""
    text = dialog.command()
    if text is None:
        result = Interpretation(command="")
        result.message = "I did not hear a command I understand. " + _heard_what(dialog.hearings)
    else:
        result = interpret(text, dialog)
    result.record.transcript[:] = merged_transcript(result.record.transcript, dialog.confirmations)
    dialog.say(result.message if result.message else ("Done." if result.ok else "I cannot do that."))
    return result


def _heard_what(hearings: list[Hearing]) -> str:
    said = [h.text for h in hearings if h.text]
    return f'I heard: "{said[-1]}".' if said else "I heard nothing I could make out."


def chunks(data: bytes, size: int = 32_000) -> Iterator[bytes]:
    """Raw audio cut into pieces of ``size`` bytes (1 s at 16 kHz s16le), as a stream sends it."""
    for i in range(0, len(data), size):
        yield data[i:i + size]
