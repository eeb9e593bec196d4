"""The server's answer cache: identical reads answered from memory, never an answer older
than the last write."""

from __future__ import annotations

import threading

import pytest

from homekb.kb.answer_cache import READ_ONLY, CachingEngine
from homekb.kb.engine import get_engine
from homekb.kb.knowledge import KnowledgeBase


@pytest.fixture(scope="module")
def cached(tmp_path_factory):
    engine = CachingEngine(get_engine())
    with KnowledgeBase(tmp_path_factory.mktemp("cache"), engine=engine) as kb:
        yield kb, engine


def names(answer) -> set[str]:
    return {e.name for e in answer.results}


def test_identical_reads_come_from_memory_and_agree(cached):
    kb, engine = cached
    first = kb.ask("Drink and (hasDefaultLocation some Table)")
    hits = engine.stats.hits
    again = kb.ask("Drink and (hasDefaultLocation some Table)")
    assert again == first and engine.stats.hits == hits + 1
    other = kb.ask("Drink and (hasDefaultLocation some Table)", direct=True)
    assert engine.stats.hits == hits + 1  # other arguments: asked anew
    assert names(other) <= names(first)


def test_a_write_empties_the_cache_and_the_next_answer_sees_it(cached):
    kb, engine = cached
    query = "isOn value coffee_table"
    before = names(kb.ask(query))
    assert names(kb.ask(query)) == before
    kb.assert_triples([("hw:wallet", "home:isOn", "hw:coffee_table")])
    assert engine.stats.entries == 0
    assert names(kb.ask(query)) == before | {"wallet"}
    kb.retract_triples([("hw:wallet", "home:isOn", "hw:coffee_table")])
    assert names(kb.ask(query)) == before


def test_callers_get_copies(cached):
    kb, engine = cached
    found = engine.call("get_classes_name", {})
    found.clear()
    assert engine.call("get_classes_name", {}) != []


def test_writes_and_store_methods_are_not_cached():
    assert not {"assert_triples", "retract_triples", "load_text", "load_file", "drop_graph", "open",
                "close", "export", "sync"} & READ_ONLY


class _SlowReads:
    """An engine whose reads wait until released, so that a write can happen meanwhile."""

    def __init__(self) -> None:
        self.release = threading.Event()
        self.reading = threading.Event()
        self.value = "old"
        self.reads = 0

    def call(self, method, args=None, timeout=None):
        if method == "assert_triples":
            self.value = "new"
            return {"asserted": 1}
        self.reads += 1
        seen = self.value
        self.reading.set()
        self.release.wait(10)
        return [seen]


def test_an_answer_computed_across_a_write_is_not_kept():
    slow = _SlowReads()
    engine = CachingEngine(slow)
    got = []
    reader = threading.Thread(target=lambda: got.append(engine.call("instances", {"q": 1})))
    reader.start()
    assert slow.reading.wait(10)
    engine.call("assert_triples", {})  # lands while the read is under way
    slow.release.set()
    reader.join(10)
    assert got == [["old"]]  # that read began before the write
    assert engine.call("instances", {"q": 1}) == ["new"]  # and its answer was not kept
    assert slow.reads == 2


def test_the_response_memo_keeps_answers_only_for_their_generation():
    from homekb.kb.answer_cache import ResponseMemo

    slow = _SlowReads()
    slow.release.set()
    engine = CachingEngine(slow)
    memo = ResponseMemo(engine)
    assert memo.get("Query", b"q") == (None, engine.generation)
    _, generation = memo.get("Query", b"q")
    memo.put("Query", b"q", b"answer", generation)
    assert memo.get("Query", b"q")[0] == b"answer"
    _, generation = memo.get("Query", b"other")
    engine.call("assert_triples", {})  # a write while "other" was being answered
    memo.put("Query", b"other", b"stale", generation)
    assert memo.get("Query", b"other")[0] is None
    assert memo.get("Query", b"q")[0] is None  # and what was kept before the write is gone
