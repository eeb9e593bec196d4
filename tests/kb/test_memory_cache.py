"""Memory through the server's answer cache (issue 16): a belief's score decays with its age,
so the engine's cache and the server's response memo keep a clock-dependent answer (beliefs,
facts, known places) for one stretch of CLOCK_SECONDS only, never until the next write; an
answer that does not depend on the clock (history) stays cached as before."""

from __future__ import annotations

import time

import pytest

from homekb.api.memory import PlaceEvent
from homekb.kb.answer_cache import CLOCK_SECONDS, CachingEngine, ResponseMemo
from homekb.kb.engine import get_engine
from homekb.kb.knowledge import KnowledgeBase

SODA = "https://w3id.org/homekb/world#soda"


class Clock:
    """The cache's clock, moved by the test (Prolog's own clock runs on: scores still decay)."""

    def __init__(self) -> None:
        self.now = 1_800_000_000.0

    def __call__(self) -> float:
        return self.now


@pytest.fixture(scope="module")
def cached(tmp_path_factory):
    clock = Clock()
    engine = CachingEngine(get_engine(), clock=clock)
    with KnowledgeBase(tmp_path_factory.mktemp("memory-cache"), engine=engine) as kb:
        kb.remember([PlaceEvent("soda", "dining table", at=time.time() - 3 * 3600)])
        yield kb, engine, clock


def test_a_cached_belief_is_asked_anew_once_its_stretch_of_time_is_over(cached):
    kb, engine, clock = cached
    first = kb.beliefs("soda")[0]
    hits = engine.stats.hits
    assert kb.beliefs("soda")[0] == first and engine.stats.hits == hits + 1     # the same stretch
    clock.now += CLOCK_SECONDS
    later = kb.beliefs("soda")[0]
    assert engine.stats.hits == hits + 1 and later.score < first.score          # asked anew: older


def test_the_facts_plans_read_are_kept_one_stretch_only(cached):
    kb, engine, clock = cached
    first = kb.facts([SODA])[SODA].beliefs[0].score
    assert kb.facts([SODA])[SODA].beliefs[0].score == first
    clock.now += CLOCK_SECONDS
    assert kb.facts([SODA])[SODA].beliefs[0].score < first


def test_an_answer_that_does_not_depend_on_the_clock_stays_cached(cached):
    kb, engine, clock = cached
    history = kb.history("soda")
    hits = engine.stats.hits
    clock.now += 100 * CLOCK_SECONDS
    assert kb.history("soda") == history and engine.stats.hits == hits + 1


def test_the_response_memo_keeps_a_belief_one_stretch_and_a_history_until_a_write(cached):
    _, engine, clock = cached
    memo = ResponseMemo(engine)
    for rpc in ("Beliefs", "History"):
        _, generation = memo.get(rpc, b"soda")
        memo.put(rpc, b"soda", b"answer", generation)
        assert memo.get(rpc, b"soda")[0] == b"answer"
    clock.now += CLOCK_SECONDS
    assert memo.get("Beliefs", b"soda")[0] is None
    assert memo.get("History", b"soda")[0] == b"answer"
