"""The Command service (protos/homekb/v1/command.proto): dialogs over a bidirectional stream.

Each Converse stream is a session of its own, isolated from every other: its
interpreter runs in a thread of its own, and its "user" is this stream — asked a
question, it sends it to the client and blocks until the client's next message
arrives (a queue filled by a reader thread). Three things wake a blocked user:
an answer, the end of the call (cancelled, deadline passed: the dialog unwinds
and its thread ends; interpretation writes nothing to the KB, so nothing is left
half-done), and the server shutting down (the stream ends UNAVAILABLE).
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Iterator
from dataclasses import dataclass

import grpc

from . import protoconv as pc
from .dialog import Question
from .interpret import Interpreter, parse_goals
from .knowledge import KnowledgeBase
from .rpc_errors import Abort, invalid
from .rpc_handlers import Limits, Malformed, checked_text
from .v1 import command_pb2 as cmd

_EOF = object()        # the client half-closed: no more messages
_CANCELLED = object()  # the call is over: cancelled by the client, or its deadline passed
_SHUTDOWN = object()   # the server is stopping


class DialogCancelled(BaseException):
    """Unwinds an interpreter whose call has ended (a BaseException, so that no handler
    for ordinary errors on the way can swallow it)."""


@dataclass(frozen=True)
class _End:
    """The last item of a session's output: how the stream ends (None: OK, or nothing
    more to say because the call is already over)."""

    error: BaseException | None = None


class _StreamUser:
    """The user of one dialog: the client at the other end of the stream (a Converse or a
    Learn session: anything whose ``ask`` sends the question and waits for the answer)."""

    def __init__(self, session) -> None:
        self._session = session

    def answer(self, question: Question) -> str | None:
        return self._session.ask(question)


class DialogSession:
    """One Converse call: a reader thread, an interpreter thread, and the response stream."""

    def __init__(self, service: CommandService, requests: Iterator, context: grpc.ServicerContext) -> None:
        self._service = service
        self._requests = requests
        self._context = context
        self._limits = service.limits
        self._inbox: queue.Queue = queue.Queue()
        self._outbox: queue.Queue = queue.Queue()
        self._eof = False

    def wake(self, why: object) -> None:
        """Wake the interpreter if it waits for the client (``_CANCELLED`` or ``_SHUTDOWN``)."""
        self._inbox.put(why)

    # ---------------------------------------------------------------- the handler thread

    def responses(self) -> Iterator[cmd.RobotTurn]:
        self._context.add_callback(self._call_ended)
        threading.Thread(target=self._read, name="homekb-dialog-reader", daemon=True).start()
        threading.Thread(target=self._converse, name="homekb-dialog", daemon=True).start()
        while True:
            item = self._outbox.get()
            if isinstance(item, _End):
                if item.error is not None:
                    raise item.error
                return
            yield item

    def _call_ended(self) -> None:
        self._inbox.put(_CANCELLED)
        self._outbox.put(_End())

    # ---------------------------------------------------------------- the reader thread

    def _read(self) -> None:
        try:
            for message in self._requests:
                self._inbox.put(message)
            self._inbox.put(_EOF)
        except Exception:  # grpc raises RpcError here when the call is cancelled
            self._inbox.put(_CANCELLED)

    # ---------------------------------------------------------------- the interpreter thread

    def _converse(self) -> None:
        try:
            while True:
                message = self._next("command")
                if message is _EOF:
                    break
                if message.WhichOneof("turn") != "say":
                    raise invalid("expected a Say with a command; an Answer is only for a question "
                                  "the robot asked")
                text = checked_text(message.say.text, "the command", self._limits.max_command_chars)
                policy = pc.POLICY_NAMES.get(message.say.policy)
                if policy is None:
                    raise invalid(f"unknown policy {message.say.policy}; use one of "
                                  + ", ".join(cmd.Policy.Name(v) for v in pc.POLICY_NAMES))
                result = Interpreter(self._service.kb, policy=policy).run(text, _StreamUser(self))
                self._outbox.put(cmd.RobotTurn(plan=pc.plan_pb(result)))
                self._outbox.put(cmd.RobotTurn(result=pc.result_pb(result)))
            self._outbox.put(_End())
        except DialogCancelled:
            self._outbox.put(_End())
        except BaseException as exc:
            self._outbox.put(_End(exc))
        finally:
            self._service.session_ended(self)

    def ask(self, question: Question) -> str | None:
        """Send the question, wait for the client's answer (None: it gave none)."""
        self._outbox.put(cmd.RobotTurn(question=pc.question_pb(question)))
        message = self._next("answer")
        if message is _EOF:
            return None
        if message.WhichOneof("turn") != "answer":
            raise invalid(f'expected an Answer to "{question.text}", not a new command: '
                          "finish this dialog first (send an Answer without text to give none)")
        if not message.answer.HasField("text"):
            return None
        return checked_text(message.answer.text, "the answer", self._limits.max_answer_chars,
                            required=False)

    def _next(self, waiting_for: str):
        if self._eof:
            return _EOF
        timeout = self._limits.answer_timeout_s
        try:
            item = self._inbox.get(timeout=timeout)
        except queue.Empty:
            raise Abort(grpc.StatusCode.DEADLINE_EXCEEDED,
                        f"no {waiting_for} within {timeout:g} s: the dialog is closed") from None
        if item is _CANCELLED:
            raise DialogCancelled()
        if item is _SHUTDOWN:
            raise Abort(grpc.StatusCode.UNAVAILABLE, "the homekb server is shutting down: "
                        "the dialog is closed, nothing of it was kept")
        if item is _EOF:
            self._eof = True
        elif isinstance(item, Malformed):
            raise invalid(f"malformed Converse message: {item.error}")
        return item


class CommandService:
    """Servicer of ``homekb.v1.Command``."""

    READ_ONLY = frozenset({"Parse"})  # answers that depend only on the KB and the request

    def __init__(self, kb: KnowledgeBase, limits: Limits = Limits()) -> None:
        self.kb = kb
        self.limits = limits
        self._lock = threading.Lock()
        self._sessions: set[DialogSession] = set()
        self._stopping = False

    def Converse(self, requests: Iterator, context: grpc.ServicerContext) -> Iterator[cmd.RobotTurn]:
        session = DialogSession(self, requests, context)
        with self._lock:
            if self._stopping:
                raise Abort(grpc.StatusCode.UNAVAILABLE, "the homekb server is shutting down")
            if len(self._sessions) >= self.limits.max_dialogs:
                raise Abort(grpc.StatusCode.RESOURCE_EXHAUSTED,
                            f"at most {self.limits.max_dialogs} dialogs at once (--max-dialogs); "
                            "try again when one has ended")
            self._sessions.add(session)
        return session.responses()

    def session_ended(self, session: DialogSession) -> None:
        with self._lock:
            self._sessions.discard(session)

    def Parse(self, req: cmd.ParseRequest, context) -> cmd.ParseResult:
        text = checked_text(req.text, "the command", self.limits.max_command_chars)
        return cmd.ParseResult(goals=[pc.goal_pb(g) for g in parse_goals(self.kb, text)])

    def Status(self, req, context) -> cmd.CommandStatus:
        with self._lock:
            return cmd.CommandStatus(active_dialogs=len(self._sessions),
                                     max_dialogs=self.limits.max_dialogs)

    def shutdown(self) -> None:
        """Refuse new dialogs and end the open ones with UNAVAILABLE."""
        with self._lock:
            self._stopping = True
            sessions = list(self._sessions)
        for s in sessions:
            s.wake(_SHUTDOWN)
