"""The Command service (protos/homekb/v1/command.proto): dialogs over a bidirectional stream.

Each Converse stream is a session of its own, isolated from every other: its
interpreter runs in a thread of its own, and its "user" is this stream — asked a
question, it sends it to the client and blocks until the client's next message
arrives (a queue filled by a reader thread). Three things wake a blocked user:
an answer, the end of the call (cancelled, deadline passed: the dialog unwinds
and its thread ends; interpretation writes nothing to the KB, so nothing is left
half-done), and the server shutting down (the stream ends UNAVAILABLE). That machinery
is ``stream_session``'s, shared with the Learn service.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator

import grpc

from homekb.rpc import protoconv as pc
from homekb.api.goals import Interpretation
from homekb.api.questions import Question, User
from homekb.dialog.conversation import Conversation
from homekb.dialog.interpret import parse_goals
from homekb.kb.knowledge import KnowledgeBase
from homekb.rpc.errors import Abort, invalid
from homekb.rpc.handlers import Limits, checked_text
from homekb.rpc.stream_session import EOF, SessionSet, StreamSession, StreamUser
from homekb.v1 import command_pb2 as cmd
from homekb.voice.audio import MAX_SECONDS, RATE, Audio, AudioError, from_pcm
from homekb.voice.conversation import Listener, VoiceDialog, run_spoken
from homekb.voice.recognizer import Hearing, VoiceUnavailable
from homekb.voice.speech import SpeechError, synthesize

MAX_UTTERANCE_BYTES = int(MAX_SECONDS * RATE * 2)  # one utterance's raw audio, at most

class DialogSession(StreamSession):
    """One Converse call: commands in, plans and results out, questions in between."""

    rpc = "Converse"
    what = "dialog"
    shutdown_message = "the homekb server is shutting down: the dialog is closed, nothing of it was kept"

    def work(self) -> None:
        conversation = Conversation(self._service.kb)  # one stream, one conversation
        while True:
            message = self._next("command")
            if message is EOF:
                break
            if message.WhichOneof("turn") != "say":
                raise invalid("expected a Say with a command; an Answer is only for a question "
                              "the robot asked")
            text = (checked_text(message.say.text, "the command", self._limits.max_command_chars)
                    if not message.say.listen else "")
            policy = pc.POLICY_NAMES.get(message.say.policy)
            if policy is None:
                raise invalid(f"unknown policy {message.say.policy}; use one of "
                              + ", ".join(cmd.Policy.Name(v) for v in pc.POLICY_NAMES))
            plan_acts = message.say.plan_acts if message.say.HasField("plan_acts") else True
            if message.say.listen:
                if message.say.text:
                    raise invalid("a spoken Say (listen) has no text: its command follows as Audio")
                result = self._spoken(
                    lambda heard, user: conversation.say(heard, user, policy=policy, plan_acts=plan_acts),
                    message.say.speak)
            else:
                result = conversation.say(text, StreamUser(self), policy=policy, plan_acts=plan_acts)
            self._outbox.put(cmd.RobotTurn(plan=pc.plan_pb(result)))
            self._outbox.put(cmd.RobotTurn(result=pc.result_pb(result)))

    # ---------------------------------------------------------------- spoken dialogs

    def _spoken(self, interpret: Callable[[str, User], Interpretation], speak: bool):
        """The command and answers heard from Audio turns; Heard, Question (and Speech) out."""
        try:
            listener = self._service.listener()
        except VoiceUnavailable as exc:
            raise Abort(grpc.StatusCode.FAILED_PRECONDITION, str(exc)) from None
        dialog = VoiceDialog(listener, _StreamEars(self), _StreamSpeaker(self) if speak else None,
                             on_question=lambda q: self._outbox.put(cmd.RobotTurn(question=pc.question_pb(q))),
                             on_heard=lambda h: self._outbox.put(cmd.RobotTurn(heard=_heard_pb(h))))
        return run_spoken(interpret, dialog)

    def utterance(self) -> Audio | None:
        """The client's next utterance: Audio turns up to one whose end is set (None: the
        client sent an Answer without text, giving none, or half-closed)."""
        pcm = bytearray()
        while True:
            message = self._next("audio")
            if message is EOF:
                self._stop_if_ended()
                return None
            kind = message.WhichOneof("turn")
            if kind == "answer" and not message.answer.HasField("text") and not pcm:
                return None
            if kind != "audio":
                raise invalid("expected Audio (raw 16 kHz mono s16le) of what you say: this dialog is "
                              "spoken (Say.listen); an Answer without text gives no answer")
            pcm += message.audio.pcm
            if len(pcm) > MAX_UTTERANCE_BYTES:
                raise invalid(f"an utterance of more than {MAX_SECONDS:.0f} s of audio "
                              f"({MAX_UTTERANCE_BYTES} bytes): end each with Audio.end")
            if message.audio.end:
                break
        try:
            return from_pcm(bytes(pcm), "the streamed audio")
        except AudioError as exc:
            raise invalid(str(exc)) from None

    def ask(self, question: Question) -> str | None:
        """Send the question, wait for the client's answer (None: it gave none)."""
        self._outbox.put(cmd.RobotTurn(question=pc.question_pb(question)))
        return self._answer(question, f'expected an Answer to "{question.text}", not a new command: '
                                      "finish this dialog first (send an Answer without text to give none)")


class _StreamEars:
    """A spoken dialog's utterances: the Audio turns of its stream."""

    def __init__(self, session: DialogSession) -> None:
        self._session = session

    def next(self, listening_for: str) -> Audio | None:
        return self._session.utterance()


class _StreamSpeaker:
    """Says each robot sentence into the stream as Speech (espeak-ng's WAV)."""

    def __init__(self, session: DialogSession) -> None:
        self._session = session

    def say(self, text: str) -> bytes:
        try:
            wav = synthesize(text)
        except SpeechError as exc:
            raise Abort(grpc.StatusCode.FAILED_PRECONDITION, str(exc)) from None
        self._session._outbox.put(cmd.RobotTurn(speech=cmd.Speech(text=text, wav=wav)))
        return wav


def _heard_pb(h: Hearing) -> cmd.Heard:
    return cmd.Heard(text=h.text, confidence=h.confidence, source=h.source, grammar=h.grammar)


class CommandService:
    """Servicer of ``homekb.v1.Command``."""

    READ_ONLY = frozenset({"Parse"})  # answers that depend only on the KB and the request

    def __init__(self, kb: KnowledgeBase, limits: Limits = Limits()) -> None:
        self.kb = kb
        self.limits = limits
        self._sessions = SessionSet(limits.max_dialogs, f"at most {limits.max_dialogs} dialogs at once "
                                    "(--max-dialogs); try again when one has ended")
        self._listener: Listener | None = None
        self._listener_lock = threading.Lock()

    def listener(self) -> Listener:
        """The recognizer of every spoken dialog (made at the first: PocketSphinx loads its
        model once; its grammars follow the KB)."""
        with self._listener_lock:
            if self._listener is None:
                self._listener = Listener(self.kb)
            return self._listener

    def Converse(self, requests: Iterator, context: grpc.ServicerContext) -> Iterator[cmd.RobotTurn]:
        return self._sessions.admit(DialogSession(self, requests, context))

    def session_ended(self, session: DialogSession) -> None:
        self._sessions.ended(session)

    def Parse(self, req: cmd.ParseRequest, context) -> cmd.ParseResult:
        text = checked_text(req.text, "the command", self.limits.max_command_chars)
        return cmd.ParseResult(goals=[pc.goal_pb(g) for g in parse_goals(self.kb, text)])

    def Status(self, req, context) -> cmd.CommandStatus:
        return cmd.CommandStatus(active_dialogs=len(self._sessions), max_dialogs=self.limits.max_dialogs)

    def shutdown(self) -> None:
        """Refuse new dialogs and end the open ones with UNAVAILABLE."""
        self._sessions.shutdown()
