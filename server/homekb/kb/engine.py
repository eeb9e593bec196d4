"""The one thread that owns the SWI-Prolog engine, and the one that makes writes durable.

pyswip is not thread-safe (pyswip #3, #120, #126, #140), so every call into
Prolog goes through a single owner thread that serves a queue; callers on any
thread get the answer through a future. Requests and answers cross as JSON
text, which Prolog parses as data (prolog/homekb_api.pl): no text ever becomes
Prolog source. The crossing itself is SWI-Prolog's C interface, text in and
text out (kb/prolog_door.py), not pyswip's term objects.

A write comes back from Prolog with the journal file it appended to; its
caller is answered only after that file is fsync'd. The fsync runs on a second
thread, so the engine goes on serving other calls meanwhile, and one fsync
covers every write that finished while the previous one ran (group commit).
If an fsync fails, the writes it covered are reported failed and the store is
made read-only: what reached the disk can no longer be known.

Reads and writes run on two Prolog threads: the owner thread answers reads
itself and hands every other call, in order, to a Prolog writer thread
(prolog/api_writer.pl), whose answers it collects between reads. A large write
is checked and journaled there while reads go on, against the store as it was
before the write (rdf_db transactions are isolated) until it commits.
"""

from __future__ import annotations

import atexit
import itertools
import json
import os
import queue
import threading
import time
from concurrent.futures import Future
from typing import Any

from homekb.api import errors
from homekb.api.protocol import read_only_prolog_methods
from homekb.kb.prolog_door import Args, PrologDoor, not_unicode
from homekb.paths import PROLOG_DIR

_STOP = object()

#: answered on the owner thread; every other method goes to the Prolog writer thread, in order
_READS = read_only_prolog_methods()


class PrologEngine:
    """Owns SWI-Prolog with the homekb rules loaded; ``call`` runs an API method."""

    def __init__(self) -> None:
        self._queue: queue.Queue = queue.Queue()
        self._ready: Future = Future()
        self._durable = _Durability(self._fsync_failed)
        self._thread = threading.Thread(target=self._serve, name="homekb-prolog", daemon=True)
        self._thread.start()
        self._ready.result()
        # Registered after pyswip's own exit handler, so it runs first: the owner
        # thread detaches from Prolog before Prolog is cleaned up.
        atexit.register(self.stop)

    def stop(self) -> None:
        """Close the store and end the owner thread (at exit; the engine is unusable after)."""
        if self._thread.is_alive():
            self._queue.put(_STOP)
            self._thread.join(timeout=10)
        self._durable.stop()

    def _fsync_failed(self, why: str) -> None:
        """No later write may be acknowledged on a journal whose fsync failed."""
        request = json.dumps({"m": "mark_read_only", "a": {"why": why}}).encode("utf-8")
        self._queue.put((request, Future(), False))

    def call(self, method: str, args: dict[str, Any] | None = None, timeout: float | None = None,
             *, as_json: bool = False) -> Any:
        """Run ``method`` with ``args`` in Prolog; raise a KBError subclass on error.
        ``as_json``: a read's arguments as JSON text too (the tests compare the doors)."""
        future: Future = Future()
        term = Args.of(args or {}, method) if method in _READS and not as_json else None
        if term is not None:  # a read: its arguments go in as a term, no JSON for Prolog to read
            self._queue.put(((method.encode("utf-8"), term), future, True))
        else:
            text = json.dumps({"m": method, "a": args or {}}, ensure_ascii=False)
            try:
                request = text.encode("utf-8")  # once, here: the engine thread passes these bytes on
            except UnicodeEncodeError as exc:
                raise not_unicode(exc, method) from None
            self._queue.put((request, future, method in _READS))
        response = future.result(timeout)
        answer = json.loads(response)
        if "error" in answer:
            err = answer["error"]
            raise errors.from_code(err.get("code", "internal"), err.get("message", "unknown error"))
        return answer["ok"]

    def _serve(self) -> None:
        try:
            from pyswip import Prolog

            prolog = Prolog()
            for _ in prolog.query("set_prolog_flag(verbose_load, silent)"):
                pass
            prolog.consult(str(PROLOG_DIR / "homekb.pl"))
            api = PrologDoor("homekb_api", "api", 3)
            api_term = PrologDoor("homekb_api", "api_term", 4)
            submit = PrologDoor("api_writer", "writer_submit", 2)
            next_done = PrologDoor("api_writer", "writer_next", 3)
            stop_writer = PrologDoor("api_writer", "writer_stop", 0)
        except BaseException as exc:  # the engine cannot start: tell the constructor
            self._ready.set_exception(exc)
            return
        self._ready.set_result(True)
        writes: dict[int, Future] = {}
        ids = itertools.count(1)

        def answer(future: Future, response: str, journal: str) -> None:
            if journal == "none":
                future.set_result(response)
            else:
                self._durable.submit(journal, future, response)

        def collect() -> None:
            while (done := next_done()) is not None:
                ident, response, journal = done
                answer(writes.pop(int(ident)), str(response), str(journal))

        while True:
            try:  # while writes are out, look for their answers between reads
                item = self._queue.get(timeout=0.0005 if writes else None)
            except queue.Empty:
                item = None
            if item is _STOP:
                while writes:
                    collect()
                    time.sleep(0.001)
                stop_writer()
                self._shutdown(api)
                break
            if item is not None:
                request, future, is_read = item
                if future.set_running_or_notify_cancel():
                    ident = next(ids)
                    try:
                        if is_read:
                            out = api_term(*request) if isinstance(request, tuple) else api(request)
                            if out is None:
                                raise errors.EngineError("the reasoner found no answer")
                            answer(future, str(out[0]), str(out[1]))
                        else:
                            writes[ident] = future
                            if submit(ident, request) is None:
                                raise errors.EngineError("the writer thread did not take the request")
                    except BaseException as exc:
                        writes.pop(ident, None)
                        future.set_exception(exc)
            if writes:
                try:
                    collect()
                except BaseException as exc:  # the writer thread is gone: fail what it had
                    for future in writes.values():
                        future.set_exception(errors.EngineError(f"the writer thread failed: {exc}"))
                    writes.clear()

    @staticmethod
    def _shutdown(api: PrologDoor) -> None:
        """Detach the data directory and shut Prolog down from the thread that started it."""
        from pyswip.core import _lib

        try:
            api(b'{"m": "close", "a": {}}')
        finally:
            _lib.PL_cleanup(0)  # this thread initialised Prolog, so it must clean it up


class _Durability:
    """fsyncs journal files before answering the writes that appended to them."""

    def __init__(self, on_failure) -> None:
        self._pending: queue.Queue = queue.Queue()
        self._on_failure = on_failure
        self._fds: dict[str, int] = {}
        self._thread = threading.Thread(target=self._run, name="homekb-fsync", daemon=True)
        self._thread.start()

    def submit(self, journal: str, future: Future, answer: str) -> None:
        self._pending.put((journal, future, answer))

    def stop(self) -> None:
        if self._thread.is_alive():
            self._pending.put(_STOP)
            self._thread.join(timeout=10)

    def _run(self) -> None:
        while True:
            batch = [self._pending.get()]
            while True:  # every write that finished meanwhile rides on the same fsync
                try:
                    batch.append(self._pending.get_nowait())
                except queue.Empty:
                    break
            stop = _STOP in batch
            writes = [item for item in batch if item is not _STOP]
            failed: dict[str, str] = {}
            for journal in dict.fromkeys(j for j, _, _ in writes):
                try:
                    self._fsync(journal)
                except OSError as exc:
                    failed[journal] = f"fsync of {journal} failed: {exc.strerror or exc}"
            for journal, future, answer in writes:
                if journal in failed:
                    future.set_exception(errors.Unavailable(
                        f"{failed[journal]}; the write may not be on disk, and the store is read-only "
                        f"until the server restarts"))
                else:
                    future.set_result(answer)
            for why in failed.values():
                self._on_failure(why)
            if stop:
                for fd in self._fds.values():
                    os.close(fd)
                return

    def _fsync(self, journal: str) -> None:
        fd = self._fds.get(journal)
        if fd is None:
            for old in self._fds.values():  # a compaction moved the journal on
                os.close(old)
            self._fds.clear()
            fd = self._fds[journal] = os.open(journal, os.O_RDONLY)
        os.fsync(fd)


_engine: PrologEngine | None = None
_engine_lock = threading.Lock()


def get_engine() -> PrologEngine:
    """The process's Prolog engine, started on first use (SWI-Prolog allows one per process)."""
    global _engine
    with _engine_lock:
        if _engine is None:
            _engine = PrologEngine()
        return _engine
