"""The KB survives restarts and ``kill -9``: acknowledged writes are all there, none half-written."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

from homekb.api.types import LiteralValue
from homekb.kb.knowledge import KnowledgeBase

WRITER = textwrap.dedent("""
    import sys
    from homekb.knowledge import KnowledgeBase
    from homekb.api.types import LiteralValue
    kb = KnowledgeBase(sys.argv[1]).open()
    print("ready", flush=True)
    i = 0
    while True:
        kb.assert_triples([
            (f"hw:seen_{i}", "rdf:type", "Toy"),
            (f"hw:seen_{i}", "rdfs:label", LiteralValue(f"seen toy {i}")),
            (f"hw:seen_{i}", "home:isOn", "hw:coffee_table"),
            (f"hw:seen_{i}", "home:colour", "red" + "x" * (i % 50)),
        ])
        print("ack", i, flush=True)
        i += 1
""")


def _seen(kb: KnowledgeBase) -> dict[int, set[str]]:
    """For each seen_<i> toy: which of its four facts are in the KB."""
    out: dict[int, set[str]] = {}
    for e in kb.ask("Toy or (isOn value coffee_table)").results:
        if e.name.startswith("seen_"):
            i = int(e.name.split("_")[1])
            facts = out.setdefault(i, set())
            if kb.individual_belongs_to_class(e.name, "Toy"):
                facts.add("type")
            if e.label == f"seen toy {i}":
                facts.add("label")
            if [p.name for p, _ in kb.known_locations(e.name)] == ["coffee_table"]:
                facts.add("on")
            if kb.get_data_prop_values_of_indiv(e.name, "colour"):
                facts.add("colour")
    return out


def test_writes_survive_restart(tmp_path):
    data = tmp_path / "data"
    with KnowledgeBase(data) as kb:
        kb.assert_triples([("hw:hammer", "home:isOn", "hw:lobby_table"),
                           ("hw:hammer", "home:colour", LiteralValue("black"))])
        triples = kb.stats().triples
    with KnowledgeBase(data) as kb:
        assert kb.stats().triples == triples
        assert [p.name for p, _ in kb.known_locations("hammer")] == ["lobby_table"]
        assert "black" in [v.value for v in kb.get_data_prop_values_of_indiv("hammer", "colour")]


def test_kill_9_during_writes_loses_no_acknowledged_change(tmp_path):
    data = tmp_path / "data"
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    child = subprocess.Popen([sys.executable, "-c", WRITER, str(data)], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=env)
    acked = -1
    try:
        assert child.stdout.readline().strip() == "ready", child.stderr.read()
        deadline = time.monotonic() + 120
        while acked < 25 and time.monotonic() < deadline:
            line = child.stdout.readline()
            assert line, child.stderr.read()
            acked = int(line.split()[1])
        os.kill(child.pid, signal.SIGKILL)  # in the middle of the next write
        child.wait(timeout=30)
        for line in child.stdout:  # acknowledgements printed before the kill
            acked = int(line.split()[1])
    finally:
        if child.poll() is None:
            child.kill()
    assert acked >= 25
    with KnowledgeBase(data) as kb:
        seen = _seen(kb)
        assert kb.check() == []
    full = {"type", "label", "on", "colour"}
    for i in range(acked + 1):
        assert seen.get(i) == full, f"acknowledged write {i} is incomplete: {seen.get(i)}"
    for i, facts in seen.items():
        assert facts == full, f"write {i} was half-written: {facts}"
    assert set(seen) - set(range(acked + 1)) <= {acked + 1}
