"""A dialog over one bidirectional gRPC stream, and the set of such dialogs a service has open.

The Command service's Converse and the Learn service's Learn work alike: a reader thread
puts the client's messages in an inbox, a worker thread does the work and, when it needs
the user, sends a question and blocks on the inbox; the handler thread yields what the
worker puts in the outbox. Three things wake a blocked worker: a message, the end of the
call (cancelled, deadline passed: the work unwinds by ``DialogCancelled``) and the server
shutting down (the stream ends UNAVAILABLE). ``StreamSession`` is that machinery;
each service's session says only what its work is and how its messages look.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Iterator
from dataclasses import dataclass

import grpc

from homekb.api.questions import Question
from homekb.rpc.errors import Abort, invalid
from homekb.rpc.handlers import Malformed, checked_text

__all__ = ["StreamSession", "SessionSet", "StreamUser", "DialogCancelled", "EOF", "CANCELLED", "SHUTDOWN"]

EOF = object()        # the client half-closed: no more messages
CANCELLED = object()  # the call is over: cancelled by the client, or its deadline passed
SHUTDOWN = object()   # the server is stopping


class DialogCancelled(BaseException):
    """Unwinds a worker whose call has ended (a BaseException, so that no handler for
    ordinary errors on the way can swallow it)."""


@dataclass(frozen=True)
class _End:
    """The last item of a session's output: how the stream ends (None: OK, or nothing
    more to say because the call is already over)."""

    error: BaseException | None = None


class StreamUser:
    """The user of one session: the client at the other end of the stream (anything whose
    ``ask`` sends the question and waits for the answer)."""

    def __init__(self, session) -> None:
        self._session = session

    def answer(self, question: Question) -> str | None:
        return self._session.ask(question)


class StreamSession:
    """One call: a reader thread, a worker thread running ``work()``, and the response
    stream. Subclasses set ``rpc`` and ``what`` (for messages: "malformed Learn message",
    "the learn is closed"), ``shutdown_message``, and implement ``work`` and ``ask``."""

    rpc = "?"
    what = "session"
    shutdown_message = "the homekb server is shutting down"

    def __init__(self, service, requests: Iterator, context: grpc.ServicerContext) -> None:
        self._service = service
        self._requests = requests
        self._context = context
        self._limits = service.limits
        self._inbox: queue.Queue = queue.Queue()
        self._outbox: queue.Queue = queue.Queue()
        self._eof = False
        self._ended: object | None = None  # CANCELLED or SHUTDOWN once the call must stop

    def wake(self, why: object) -> None:
        """Stop the worker: at once if it waits for the client, else at its next check."""
        self._ended = self._ended or why
        self._inbox.put(why)

    def work(self) -> None:
        """The session's work, in the worker thread; puts its messages in ``_outbox``."""
        raise NotImplementedError

    # ---------------------------------------------------------------- the handler thread

    def responses(self) -> Iterator:
        self._context.add_callback(self._call_ended)
        threading.Thread(target=self._read, name=f"homekb-{self.what}-reader", daemon=True).start()
        threading.Thread(target=self._work, name=f"homekb-{self.what}", daemon=True).start()
        while True:
            item = self._outbox.get()
            if isinstance(item, _End):
                if item.error is not None:
                    raise item.error
                return
            yield item

    def _call_ended(self) -> None:
        self.wake(CANCELLED)
        self._outbox.put(_End())

    # ---------------------------------------------------------------- the reader thread

    def _read(self) -> None:
        try:
            for message in self._requests:
                self._inbox.put(message)
            self._inbox.put(EOF)
        except Exception:  # grpc raises RpcError here when the call is cancelled
            self.wake(CANCELLED)

    # ---------------------------------------------------------------- the worker thread

    def _work(self) -> None:
        try:
            self.work()
            self._outbox.put(_End())
        except DialogCancelled:
            self._outbox.put(_End())
        except BaseException as exc:
            self._outbox.put(_End(exc))
        finally:
            self._service.session_ended(self)

    def _stop_if_ended(self) -> None:
        """Raise if the call has ended (is_active: the cancel may not have called back
        yet) or the server is stopping."""
        if self._ended is CANCELLED or (self._ended is None and not self._context.is_active()):
            raise DialogCancelled()
        if self._ended is SHUTDOWN:
            raise Abort(grpc.StatusCode.UNAVAILABLE, self.shutdown_message)

    def _answer(self, question: Question, not_an_answer: str) -> str | None:
        """The client's answer to ``question``, already sent (None: it gave none);
        ``not_an_answer``: the error when another kind of message comes instead."""
        message = self._next("answer")
        if message is EOF:
            self._stop_if_ended()     # a cancelled call ends its request stream too
            return None
        if message.WhichOneof("turn") != "answer":
            raise invalid(not_an_answer)
        if not message.answer.HasField("text"):
            return None
        return checked_text(message.answer.text, "the answer", self._limits.max_answer_chars,
                            required=False)

    def _next(self, waiting_for: str):
        if self._eof:
            return EOF
        timeout = self._limits.answer_timeout_s
        try:
            item = self._inbox.get(timeout=timeout)
        except queue.Empty:
            raise Abort(grpc.StatusCode.DEADLINE_EXCEEDED,
                        f"no {waiting_for} within {timeout:g} s: the {self.what} is closed") from None
        if item is CANCELLED:
            raise DialogCancelled()
        if item is SHUTDOWN:
            raise Abort(grpc.StatusCode.UNAVAILABLE, self.shutdown_message)
        if item is EOF:
            self._eof = True
        elif isinstance(item, Malformed):
            raise invalid(f"malformed {self.rpc} message: {item.error}")
        return item


class SessionSet:
    """The sessions a service has open: at most ``limit`` at once, none once stopping."""

    def __init__(self, limit: int, too_many: str) -> None:
        self.limit = limit
        self._too_many = too_many
        self._lock = threading.Lock()
        self._sessions: set[StreamSession] = set()
        self._stopping = False

    def admit(self, session: StreamSession) -> Iterator:
        """The session's response stream, or UNAVAILABLE / RESOURCE_EXHAUSTED."""
        with self._lock:
            if self._stopping:
                raise Abort(grpc.StatusCode.UNAVAILABLE, "the homekb server is shutting down")
            if len(self._sessions) >= self.limit:
                raise Abort(grpc.StatusCode.RESOURCE_EXHAUSTED, self._too_many)
            self._sessions.add(session)
        return session.responses()

    def ended(self, session: StreamSession) -> None:
        with self._lock:
            self._sessions.discard(session)

    def __len__(self) -> int:
        with self._lock:
            return len(self._sessions)

    def shutdown(self) -> None:
        """Refuse new sessions and stop the open ones with UNAVAILABLE."""
        with self._lock:
            self._stopping = True
            sessions = list(self._sessions)
        for s in sessions:
            s.wake(SHUTDOWN)
