"""Memory's history is durable: after a restart and after ``kill -9`` every acknowledged
sighting and claim is there, and every placement but the last is closed where the next began."""

from __future__ import annotations

import datetime as dt
import threading
import time

from homekb.api.memory import PlaceEvent
from homekb.kb.knowledge import KnowledgeBase
from homekb_server import start_server


def day_at(hour: int, minute: int = 0) -> float:
    """A time of yesterday (always in the past, whenever the test runs)."""
    return dt.datetime.combine(dt.date.today() - dt.timedelta(days=1), dt.time(hour, minute)).timestamp()


def places(placements) -> list[str | None]:
    return [p.place.label if p.place else None for p in placements]


def test_history_survives_a_restart(tmp_path):
    data = tmp_path / "data"
    with KnowledgeBase(data) as kb:
        kb.remember([PlaceEvent("soda", "dining table", at=day_at(9)),
                     PlaceEvent("soda", "coffee table", source="said", agent="Ana", at=day_at(9, 10))])
        before = kb.history("soda")
    with KnowledgeBase(data) as kb:
        assert kb.history("soda") == before
        assert places(kb.where_was("soda", day_at(9, 5))) == ["dining table"]
        assert [b.source for b in kb.beliefs("soda")] == ["saw", "said"]


def test_history_survives_kill_9(tmp_path):
    """Sightings acknowledged before a SIGKILL are all in the history after a restart."""
    data = tmp_path / "data"
    base = day_at(8)
    acked: list[float] = []
    srv = start_server(data)
    stop = threading.Event()

    def write() -> None:
        try:
            with srv.client() as client:
                i = 0
                while not stop.is_set():
                    t = base + i
                    client.remember([PlaceEvent("soda", ["dining table", "coffee table"][i % 2], at=t)])
                    acked.append(t)
                    i += 1
        except Exception:  # the server was killed mid-call: that is the point
            pass

    writer = threading.Thread(target=write, daemon=True)
    try:
        writer.start()
        deadline = time.time() + 60
        while len(acked) < 20 and time.time() < deadline:
            time.sleep(0.05)
    finally:
        srv.kill()
        stop.set()
    writer.join(30)
    assert len(acked) >= 20, "too few writes were acknowledged to test anything"
    srv = start_server(data)
    try:
        with srv.client() as client:
            history = client.history("soda", limit=100_000)
            assert client.check() == []
    finally:
        srv.terminate()
    since = {p.since for p in history if p.source == "saw"}
    assert set(acked) <= since, f"acknowledged sightings lost: {sorted(set(acked) - since)[:5]}"
    # every placement but the last is closed exactly when the next began: no torn write
    saw = [p for p in history if p.source == "saw"]
    assert all(a.until == b.since for a, b in zip(saw, saw[1:]))
    assert saw[-1].until is None
