"""The one thread that owns the SWI-Prolog engine.

pyswip is not thread-safe (pyswip #3, #120, #126, #140), so every call into
Prolog goes through a single owner thread that serves a queue; callers on any
thread get the answer through a future. Requests and answers cross as JSON
text, which Prolog parses as data (prolog/homekb_api.pl): no text ever becomes
Prolog source.
"""

from __future__ import annotations

import atexit
import json
import queue
import threading
from concurrent.futures import Future
from typing import Any

from homekb.api import errors
from homekb.paths import PROLOG_DIR

_STOP = object()


class PrologEngine:
    """Owns SWI-Prolog with the homekb rules loaded; ``call`` runs an API method."""

    def __init__(self) -> None:
        self._queue: queue.Queue = queue.Queue()
        self._ready: Future = Future()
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

    def call(self, method: str, args: dict[str, Any] | None = None, timeout: float | None = None) -> Any:
        """Run ``method`` with ``args`` in Prolog; raise a KBError subclass on error."""
        request = json.dumps({"m": method, "a": args or {}}, ensure_ascii=False)
        future: Future = Future()
        self._queue.put((request, future))
        response = future.result(timeout)
        answer = json.loads(response)
        if "error" in answer:
            err = answer["error"]
            raise errors.from_code(err.get("code", "internal"), err.get("message", "unknown error"))
        return answer["ok"]

    def _serve(self) -> None:
        try:
            from pyswip import Atom, Functor, Prolog, Query, Variable

            prolog = Prolog()
            for _ in prolog.query("set_prolog_flag(verbose_load, silent)"):
                pass
            prolog.consult(str(PROLOG_DIR / "homekb.pl"))
            colon = Functor(":", 2)
            call = Functor("call", 1)  # Query needs a plain goal, not Module:Goal
            api = Functor("api", 2)
            module = "homekb_api"
        except BaseException as exc:  # the engine cannot start: tell the constructor
            self._ready.set_exception(exc)
            return
        self._ready.set_result(True)
        while True:
            item = self._queue.get()
            if item is _STOP:
                self._shutdown(Query, Functor, call, colon, module, api, Variable)
                break
            request, future = item
            if not future.set_running_or_notify_cancel():
                continue
            try:
                result = Variable()
                q = Query(call(colon(module, api(_utf8_string(request), result))))
                try:
                    if not q.nextSolution():
                        raise errors.EngineError(f"the reasoner found no answer to {request[:200]}")
                    value = result.value
                finally:
                    q.closeQuery()
                future.set_result(value.value if isinstance(value, Atom) else str(value))
            except BaseException as exc:
                future.set_exception(exc)


    @staticmethod
    def _shutdown(Query, Functor, call, colon, module, api, Variable) -> None:
        """Detach the data directory and shut Prolog down from the thread that started it."""
        from pyswip.core import _lib

        try:
            q = Query(call(colon(module, api('{"m": "close", "a": {}}', Variable()))))
            try:
                q.nextSolution()
            finally:
                q.closeQuery()
        finally:
            _lib.PL_cleanup(0)  # this thread initialised Prolog, so it must clean it up


def _utf8_string(text: str):
    """``text`` as a Prolog string term, passed as UTF-8 (pyswip's own conversion of a
    Python str is Latin-1, which cannot carry every character a user may type)."""
    from pyswip.core import PL_new_term_ref, PL_put_chars
    from pyswip.easy import Term

    data = text.encode("utf-8")
    ref = PL_new_term_ref()
    if not PL_put_chars(ref, _PL_STRING | _REP_UTF8, len(data), data):
        raise errors.EngineError("could not pass the request to Prolog")
    return Term(ref)


_PL_STRING = 6          # SWI-Prolog.h: PL_STRING
_REP_UTF8 = 0x00100000  # SWI-Prolog.h: REP_UTF8

_engine: PrologEngine | None = None
_engine_lock = threading.Lock()


def get_engine() -> PrologEngine:
    """The process's Prolog engine, started on first use (SWI-Prolog allows one per process)."""
    global _engine
    with _engine_lock:
        if _engine is None:
            _engine = PrologEngine()
        return _engine
