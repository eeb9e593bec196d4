"""A large write does not stop reads, and reads never see part of it.

Writes run on a Prolog thread of their own (prolog/api_writer.pl): while 3,000 facts
are checked and journaled there, reads on the engine thread go on against the store
as it was, and see all of the write or none of it. A mixed load of writes, reads and
refused writes from several threads ends with every acknowledged write readable by
the thread that made it, right after it was acknowledged.
"""

from __future__ import annotations

import threading

import pytest

from homekb.api import errors
from homekb.api.types import LiteralValue
from homekb.knowledge import KnowledgeBase

HW = "https://w3id.org/homekb/world#"
HOME = "https://w3id.org/homekb/ontology#"


@pytest.fixture(scope="module")
def kb(tmp_path_factory):
    with KnowledgeBase(tmp_path_factory.mktemp("concurrent") / "data") as kb:
        yield kb


def _bulk_seen(kb) -> int:
    rows = kb.query("triple(S, home:colour, V)", limit=10_000).rows
    return sum(1 for _, v in rows if v.value == "bulk")


def test_reads_go_on_during_a_large_write_and_see_all_of_it_or_none(kb):
    facts = [(f"{HW}bulk_{i}", f"{HOME}colour", LiteralValue("bulk")) for i in range(3000)]
    finished = threading.Event()
    failure: list[BaseException] = []

    def write() -> None:
        try:
            kb.assert_triples(facts)
        except BaseException as exc:  # reported below
            failure.append(exc)
        finally:
            finished.set()

    writer = threading.Thread(target=write)
    writer.start()
    during = []
    while not finished.is_set():
        seen = _bulk_seen(kb)
        if not finished.is_set():
            during.append(seen)
    writer.join()
    assert not failure, failure
    assert during, "no read was answered while the write was in progress"
    assert set(during) <= {0, 3000}, f"a read saw part of the write: {sorted(set(during))}"
    assert _bulk_seen(kb) == 3000


def test_mixed_threads_read_their_own_acknowledged_writes(kb):
    problems: list[str] = []

    def client(k: int) -> None:
        for n in range(15):
            iri = f"{HW}mixed_{k}_{n}"
            try:
                if n % 5 == 4:  # a refused write changes nothing
                    with pytest.raises(errors.InvalidArgument):
                        kb.assert_triples([(iri, "http://www.w3.org/2000/01/rdf-schema#subClassOf",
                                            LiteralValue("x"))])
                    continue
                kb.assert_triples([(iri, f"{HOME}colour", LiteralValue(f"c{n}"))])
                rows = kb.query(f"triple(<{iri}>, home:colour, V)").rows
                if [r[0].value for r in rows] != [f"c{n}"]:
                    problems.append(f"{iri}: read {rows} after the write was acknowledged")
                kb.ask("Drink")
            except BaseException as exc:
                problems.append(f"{iri}: {type(exc).__name__}: {exc}")

    threads = [threading.Thread(target=client, args=(k,)) for k in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert problems == []
    assert kb.check() == []
