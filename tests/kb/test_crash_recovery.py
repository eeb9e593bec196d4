"""Acknowledged writes survive ``kill -9`` at any moment; partial writes never appear.

A Jepsen-style checker: client threads write to a real ``homekb serve`` (each write a
batch of facts about subjects of its own, some small, some of 800 facts so that the
kill often lands while the journal is written) and record every write the server
acknowledged; the server is killed with SIGKILL at a random moment, restarted on the
same data directory, and the checker demands that every acknowledged write is there
whole and every other write is there whole or not at all. The ordinary suite runs
``HOMEKB_KILL_CYCLES`` cycles (default 4); ``bash scripts/test_slow.sh`` runs 100.
"""

from __future__ import annotations

import os
import random
import threading
import time

from homekb.api.types import LiteralValue
from homekb_server import start_server

CYCLES = int(os.environ.get("HOMEKB_KILL_CYCLES", "4"))
HW = "https://w3id.org/homekb/world#"
COLOUR = "https://w3id.org/homekb/ontology#colour"


def _batch(tag: str, size: int) -> list[tuple]:
    return [(f"{HW}{tag}_{i}", COLOUR, LiteralValue(f"shade {i}")) for i in range(size)]


class Writer(threading.Thread):
    """Writes batches until the server dies; remembers what was acknowledged and what was sent."""

    def __init__(self, address: str, name: str, rng: random.Random) -> None:
        super().__init__(daemon=True)
        self.address, self.tag, self.rng = address, name, rng
        self.acked: dict[str, int] = {}
        self.sent: dict[str, int] = {}
        self.error: Exception | None = None

    def run(self) -> None:
        from homekb.rpc.client import HomekbClient

        try:
            with HomekbClient(self.address, timeout=30) as client:
                n = 0
                while True:
                    size = 800 if self.rng.random() < 0.3 else self.rng.randint(1, 5)
                    tag = f"{self.tag}_{n}"
                    n += 1
                    self.sent[tag] = size
                    client.assert_triples(_batch(tag, size))
                    self.acked[tag] = size
        except Exception as exc:  # the server was killed: the call fails, and that is the point
            self.error = exc


def _present(client, tags: dict[str, int]) -> dict[str, int]:
    """How many facts of each write are in the KB (one query for all)."""
    answer = client.query("triple(S, home:colour, V)", limit=100_000)
    counts: dict[str, int] = {}
    for s, _ in answer.rows:
        tag = s.iri[len(HW):].rsplit("_", 1)[0]
        if tag in tags:
            counts[tag] = counts.get(tag, 0) + 1
    return counts


def test_kill_9_loses_no_acknowledged_write_and_leaves_no_partial_one(tmp_path):
    rng = random.Random(int(os.environ.get("HOMEKB_KILL_SEED", "11")))
    data = tmp_path / "data"
    acked: dict[str, int] = {}
    sent: dict[str, int] = {}
    seen_errors: list[str] = []
    for cycle in range(CYCLES):
        srv = start_server(data)
        try:
            with srv.client() as client:  # one write acknowledged per cycle, whatever the timing
                tag = f"c{cycle}_first"
                sent[tag] = 3
                client.assert_triples(_batch(tag, 3))
                acked[tag] = 3
            writers = [Writer(srv.address, f"c{cycle}w{i}", rng) for i in range(3)]
            for w in writers:
                w.start()
            time.sleep(rng.uniform(1.0, 4.0))
        finally:
            srv.kill()
        for w in writers:
            w.join(30)
            acked.update(w.acked)
            sent.update(w.sent)
            seen_errors.append(repr(w.error))
    srv = start_server(data)
    try:
        with srv.client() as client:
            present = _present(client, sent)
            assert client.check() == []
    finally:
        srv.terminate()
    lost = {t: n for t, n in acked.items() if present.get(t, 0) != n}
    partial = {t: present[t] for t in present if present[t] not in (0, sent.get(t, -1))}
    assert acked, f"no write was acknowledged, so nothing was tested: {seen_errors[:3]}"
    assert lost == {}, f"acknowledged writes lost or cut: {lost}"
    assert partial == {}, f"writes present in part: {partial}"
    # some killed writes were in flight: they are there whole or not at all (checked above)
    assert len(sent) > len(acked)
