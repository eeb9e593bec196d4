"""A hostile client's writes over gRPC, and kill -9 during an import: the reproducers, as tests.

Each used to break a real server: a literal where a class belongs bricked the KB for
every later query and restart; a graph name too long for a file name was acknowledged
and gone after a restart (names are checked now, and no name becomes a file name); an escape naming no character came back INTERNAL; a
``kill -9`` during ``homekb kb import`` left the import half there.
"""

from __future__ import annotations

import random
import subprocess
import time

import grpc
import pytest

from homekb.api import errors
from homekb.api.types import LiteralValue
from homekb.knowledge import KnowledgeBase
from homekb_server import homekb_command

RDFS = "http://www.w3.org/2000/01/rdf-schema#"
HW = "https://w3id.org/homekb/world#"


def test_a_literal_subclass_is_refused_and_the_server_restarts(serve, tmp_path):
    srv = serve(data_dir=tmp_path / "data")
    with srv.client() as c:
        with pytest.raises(errors.InvalidArgument, match="not a literal"):
            c.assert_facts([(f"{HW}x", f"{RDFS}subClassOf", LiteralValue("x"))])
        assert c.ask("Drink").results
    assert srv.terminate() == 0
    again = serve(data_dir=tmp_path / "data")
    with again.client() as c:
        assert c.ask("Drink").results


def test_graph_names_are_checked_and_the_longest_allowed_is_kept(serve, tmp_path):
    graph = "urn:" + "g" * 196  # 200 characters: the most a graph name may have
    srv = serve(data_dir=tmp_path / "data")
    with srv.client() as c:
        with pytest.raises(errors.InvalidArgument, match="bad graph name"):
            c.assert_facts([(f"{HW}too_long_mug", "home:colour", LiteralValue("red"))], graph=graph + "g")
        assert c.assert_facts([(f"{HW}long_graph_mug", "home:colour", LiteralValue("teal"))], graph=graph).accepted
    assert srv.terminate() == 0
    again = serve(data_dir=tmp_path / "data")
    with again.client() as c:
        (row,) = c.query(f"triple(<{HW}long_graph_mug>, home:colour, V)").rows
        assert row[0].value == "teal"


@pytest.mark.parametrize("query", ['colour value "\\uD800"', 'colour value "\\U00110000"'])
def test_an_escape_naming_no_character_is_invalid_argument(remote, query):
    with pytest.raises(errors.InvalidArgument) as info:
        remote.ask(query)
    assert "not a Unicode character" in str(info.value)


def test_an_escape_naming_no_character_is_invalid_argument_on_the_wire(server):
    from homekb.v1 import knowledge_pb2, knowledge_pb2_grpc

    with grpc.insecure_channel(server.address) as channel:
        stub = knowledge_pb2_grpc.KnowledgeStub(channel)
        with pytest.raises(grpc.RpcError) as info:
            stub.Query(knowledge_pb2.DLQuery(query='colour value "\\uD800"'), timeout=30)
    assert info.value.code() == grpc.StatusCode.INVALID_ARGUMENT


def _big_turtle(path, n: int) -> None:
    lines = ["@prefix x: <urn:bulk#> ."]
    lines += [f'x:s{i} x:p "value {i}" ; x:q x:o{i % 97} .' for i in range(n)]
    path.write_text("\n".join(lines) + "\n")


def test_kill_9_during_an_import_leaves_it_whole_or_absent(tmp_path):
    data = tmp_path / "data"
    with KnowledgeBase(data):
        pass
    bulk = tmp_path / "bulk.ttl"
    _big_turtle(bulk, 30_000)  # 60,000 triples
    rng = random.Random(5)
    outcomes = []
    for _ in range(3):
        proc = subprocess.Popen(homekb_command() + ["kb", "import", str(bulk), "--graph", "bulk",
                                                    "--data-dir", str(data)],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(rng.uniform(2.0, 8.0))
        proc.kill()
        proc.wait(60)
        with KnowledgeBase(data) as kb:
            n = next((g.triples for g in kb.graphs() if g.graph == "bulk"), 0)
            outcomes.append(n)
            kb.drop_graph("bulk")
    assert all(n in (0, 60_000) for n in outcomes), outcomes
