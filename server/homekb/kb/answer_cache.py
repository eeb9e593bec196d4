"""A cache of the reasoner's answers to read-only requests, emptied by any other request.

Every call into Prolog costs a trip to the engine's thread (about half a
millisecond), which caps one process at well under 1,000 queries
a second. A server answers the same questions again and again (the robot's
dialogs, its clients' polls), so it wraps the engine in this cache: a request
whose method is on the read-only list and whose arguments are identical is
answered from memory, as long as nothing else reached the engine in between.

Correct because it sits where every access to the KB passes (the facade's one
engine): a write, an import, an open or close — any method not on the list —
moves the generation and empties the cache, and an answer computed while a
generation moved is never stored. Errors are never cached. Only one process
writes a data directory (rdf_persistency locks it), so no change goes unseen.

A few reads also depend on the clock (``clock`` in homekb.api.protocol: a belief's
score decays with its age): their key carries the current stretch of CLOCK_SECONDS, so
such an answer is kept that long at most, never until the next write.
"""

from __future__ import annotations

import json
import threading
import time
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from homekb.api.protocol import clock_prolog_methods, clock_rpcs, read_only_prolog_methods
from homekb.kb.engine import PrologEngine

#: methods of prolog/homekb_api.pl that only read the store: the declared reads of the
#: knowledge API (homekb.api.protocol) and the engine's own reads
READ_ONLY = read_only_prolog_methods()

#: reads whose answer also depends on when they are asked, kept for one stretch of
#: CLOCK_SECONDS at most (a score decays by 0.03% in 10 s at memory's 6 h half-life)
CLOCK = clock_prolog_methods()
CLOCK_SECONDS = 10.0


@dataclass
class CacheStats:
    """How the cache has done since it was made."""

    hits: int = 0
    misses: int = 0
    invalidations: int = 0
    entries: int = 0
    bytes: int = 0


class CachingEngine:
    """Wraps a PrologEngine with the same ``call``; give it to ``KnowledgeBase(engine=...)``."""

    def __init__(self, engine: PrologEngine, *, max_entries: int = 4096,
                 max_bytes: int = 32 * 1024 * 1024, clock: Callable[[], float] = time.time) -> None:
        """``clock``: what tells the time for the clock-dependent reads (tests move it)."""
        self._engine = engine
        self._clock = clock
        self._max_entries = max_entries
        self._max_bytes = max_bytes
        self._lock = threading.Lock()
        self._entries: OrderedDict[str, str] = OrderedDict()
        self._generation = 0
        self.stats = CacheStats()

    def call(self, method: str, args: dict[str, Any] | None = None, timeout: float | None = None) -> Any:
        """Run ``method`` with ``args``, from the cache when it is a read already answered."""
        if method not in READ_ONLY:
            self._invalidate()
            try:
                return self._engine.call(method, args, timeout)
            finally:
                self._invalidate()  # whatever ran in between saw the store before this change
        when = self.stretch() if method in CLOCK else None
        key = json.dumps([method, args or {}, when], sort_keys=True, ensure_ascii=True)
        with self._lock:
            blob = self._entries.get(key)
            if blob is not None:
                self._entries.move_to_end(key)
                self.stats.hits += 1
            else:
                self.stats.misses += 1
            generation = self._generation
        if blob is not None:
            return json.loads(blob)  # a fresh copy: callers may keep or change what they get
        result = self._engine.call(method, args, timeout)
        blob = json.dumps(result, ensure_ascii=True)
        with self._lock:
            if generation == self._generation and len(blob) <= self._max_bytes // 8:
                old = self._entries.pop(key, None)
                if old is not None:
                    self.stats.bytes -= len(old)
                self._entries[key] = blob
                self.stats.bytes += len(blob)
                while len(self._entries) > self._max_entries or self.stats.bytes > self._max_bytes:
                    _, dropped = self._entries.popitem(last=False)
                    self.stats.bytes -= len(dropped)
                self.stats.entries = len(self._entries)
        return result

    def stretch(self) -> int:
        """The stretch of CLOCK_SECONDS it is now: a clock-dependent answer is kept for one."""
        return int(self._clock() // CLOCK_SECONDS)

    @property
    def generation(self) -> int:
        """Moves whenever anything but a read reaches the engine."""
        return self._generation

    def _invalidate(self) -> None:
        with self._lock:
            self._generation += 1
            self._entries.clear()
            self.stats.invalidations += 1
            self.stats.entries = 0
            self.stats.bytes = 0

    def stop(self) -> None:
        self._engine.stop()


class ResponseMemo:
    """Serialized answers of read-only RPCs, valid for one generation of a CachingEngine.

    The engine's cache saves the trip to Prolog; this saves the rest of a repeated read
    (parsing the DL query, building dataclasses and messages): an RPC whose answer
    depends only on what the engine says is answered with the same bytes while the
    engine's generation stands still, by the same rule as the engine's cache.
    """

    def __init__(self, engine: CachingEngine, max_entries: int = 4096) -> None:
        self._engine = engine
        self._max_entries = max_entries
        self._lock = threading.Lock()
        self._entries: OrderedDict[tuple[str, bytes, int | None], bytes] = OrderedDict()
        self._generation = engine.generation
        self._clock_rpcs = clock_rpcs()
        self.hits = 0

    def get(self, method: str, request: bytes) -> tuple[bytes | None, int]:
        """The stored answer (or None) and the generation to pass to ``put``."""
        with self._lock:
            generation = self._engine.generation
            if generation != self._generation:
                self._entries.clear()
                self._generation = generation
            key = (method, request, self._engine.stretch() if method in self._clock_rpcs else None)
            answer = self._entries.get(key)
            if answer is not None:
                self._entries.move_to_end(key)
                self.hits += 1
            return answer, generation

    def put(self, method: str, request: bytes, answer: bytes, generation: int) -> None:
        """Keep ``answer`` if nothing moved the generation since ``get`` returned it."""
        with self._lock:
            if generation != self._engine.generation or generation != self._generation:
                return
            self._entries[(method, request, self._engine.stretch() if method in self._clock_rpcs else None)] = answer
            while len(self._entries) > self._max_entries:
                self._entries.popitem(last=False)
