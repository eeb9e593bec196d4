"""The KnowRob-style query language through the API: in-process and over gRPC alike.

``query`` over a real ``homekb serve`` gives the in-process answers on the thesis house;
hostile text is INVALID_ARGUMENT over the wire and never reaches Prolog; ``tell`` writes
through the checked, journaled path (it survives a restart, and an inconsistent change
writes nothing); the Python list of predicates is the reasoner's table.
"""

from __future__ import annotations

import subprocess
from collections.abc import Iterator

import grpc
import pytest

from homekb.api import errors
from homekb.api.types import Entity, LiteralValue, QueryAnswer
from homekb.api.vocab import HOME_NS, HW_NS, KNOWROB_NS
from homekb.kb.knowledge import KnowledgeBase
from homekb.lang.query import MAX_QUERY_CHARS, PREDICATES
from homekb.paths import PROLOG_DIR
from homekb.rpc.client import HomekbClient
from homekb.v1 import knowledge_pb2 as kn
from homekb.v1 import knowledge_pb2_grpc

HOME, HW = HOME_NS, HW_NS

QUERIES = [
    'instance_of(X, "drink"), is_at(X, P)',
    "triple(X, rdf:type, home:'Mug'), has_type(X, C)",
    'has_type("salad bowl", C)',
    "subclass_of(home:Mug, C).",
    "default_location(mug, P)",
    "label(hw:mug, L)",
    "get_all_classes_of_individual(mug, Cs)",
    "individual_belongs_to_class(mug, home:Mug, B)",
    'room_of("bottle of water", R)',
    "triple(hw:mug, P, O)",
    "get_data_prop_values_of_indiv(milk, graspable, V)",
    "has_type(X, home:Mug), room_of(X, R)",
]

HOSTILE = [
    "shell('rm -rf /')",
    "halt",
    "halt.",
    "assert(foo)",
    "X = Y",
    "a :- b",
    "\\+ label(X, L)",
    "label(X, L); halt",
    "label(X, 1 + 2)",
    "label(shell(ls), L)",
    "label(" * 2000 + "X" + ")" * 2000,
    "label(X, '" + "a" * 1_000_000 + "')",
    "label(X, L), " * 40 + "label(X, L)",
    "call(halt)",
]


@pytest.fixture(scope="module")
def local(house_kb) -> KnowledgeBase:
    return house_kb


def rows(answer: QueryAnswer) -> set[tuple[str, ...]]:
    """The rows as IRIs (entities) and lexical forms (literals)."""
    return {tuple(v.iri if isinstance(v, Entity) else v.value for v in row) for row in answer.rows}


# ---------------------------------------------------------------- answers

@pytest.mark.parametrize("text", QUERIES)
def test_over_grpc_the_same_answer_as_in_process(local, remote, text):
    here = local.query(text)
    there = remote.query(text)
    assert there == here  # rows sorted by value: the same order in every process
    assert here.vars and here.rows and not here.truncated


def test_answers_on_the_thesis_house(local):
    drinks = local.query('instance_of(X, "drink"), is_at(X, P)')
    assert drinks.vars == ("X", "P")
    assert (HW + "milk", HW + "fridge") in rows(drinks)
    assert rows(local.query('has_type("salad bowl", C)')) == {(HOME + "SaladBowl",)}
    assert (KNOWROB_NS + "Cup",) in rows(local.query("subclass_of(home:Mug, C)"))
    truth = local.query("individual_belongs_to_class(mug, home:Mug, B)").rows
    assert truth == ((LiteralValue("true", "http://www.w3.org/2001/XMLSchema#boolean"),),)


def test_the_limit_cuts_and_says_so(local, remote):
    for kb in (local, remote):
        answer = kb.query("get_classes_name(N)", limit=3)
        assert len(answer.rows) == 3 and answer.truncated
    with pytest.raises(errors.InvalidArgument):
        local.query("get_classes_name(N)", limit=0)
    with pytest.raises(errors.InvalidArgument):
        remote.query("get_classes_name(N)", limit=0)


@pytest.mark.parametrize("text, error", [
    ("has_type(durian, C)", errors.NotFound),
    ("resolve(sofa, any, E)", errors.Ambiguous),
    ("default_location(X, P)", errors.InvalidArgument),
    ("has_type(X)", errors.InvalidArgument),
    ("label(X, L", errors.InvalidArgument),
])
def test_mistakes_fail_alike(local, remote, text, error):
    with pytest.raises(error) as here:
        local.query(text)
    with pytest.raises(error) as there:
        remote.query(text)
    assert type(there.value) is type(here.value)
    assert str(there.value) == str(here.value)


# ---------------------------------------------------------------- hostile text

@pytest.fixture(scope="module")
def stub(server) -> Iterator[knowledge_pb2_grpc.KnowledgeStub]:
    channel = grpc.insecure_channel(server.address, options=[("grpc.max_send_message_length", 8 << 20)])
    yield knowledge_pb2_grpc.KnowledgeStub(channel)
    channel.close()


@pytest.mark.parametrize("text", HOSTILE, ids=lambda t: t[:24])
def test_hostile_text_is_refused_as_invalid_argument(stub, text):
    for call, request in ((stub.Ask, kn.AskRequest(query=text)), (stub.Tell, kn.TellRequest(statements=text))):
        with pytest.raises(grpc.RpcError) as info:
            call(request, timeout=30)
        assert info.value.code() == grpc.StatusCode.INVALID_ARGUMENT, info.value.details()
        assert "query refused at column" in info.value.details() or f"at most {MAX_QUERY_CHARS}" in info.value.details()
    assert stub.Ask(kn.AskRequest(query="label(hw:mug, L)"), timeout=30).rows  # still serving


# ---------------------------------------------------------------- tell

def test_tell_is_journaled_over_grpc_and_survives_a_restart(serve, tmp_path):
    data = tmp_path / "data"
    first = serve(data_dir=data)
    with first.client() as kb:
        assert (HW + "lobby_table",) not in rows(kb.query("is_at(hammer, P)"))  # asked, so kept by the server
        assert kb.tell("is_at(hw:hammer, hw:lobby_table), has_type(hw:cup7, home:Mug)") == 2
        assert (HW + "lobby_table",) in rows(kb.query("is_at(hammer, P)"))
    assert first.terminate() == 0, first.output()
    second = serve(data_dir=data)
    with second.client() as kb:
        assert (HW + "lobby_table",) in rows(kb.query("is_at(hammer, P)"))
        assert (HOME + "Mug",) in rows(kb.query("has_type(hw:cup7, C)"))


def test_an_inconsistent_tell_writes_nothing(serve):
    srv = serve()
    with srv.client() as kb:
        before = rows(kb.query("is_at(hammer, P)")), rows(kb.query("has_type(hw:mug, C)"))
        with pytest.raises(errors.Inconsistent) as info:
            kb.tell("is_at(hw:hammer, hw:sofa), has_type(hw:mug, home:Sofa)")
        assert "disjoint" in str(info.value)
        assert (rows(kb.query("is_at(hammer, P)")), rows(kb.query("has_type(hw:mug, C)"))) == before
        assert kb.check() == []
        with pytest.raises(errors.InvalidArgument, match="'X' is a variable"):
            kb.tell("has_type(X, home:Mug)")
        with pytest.raises(errors.InvalidArgument, match="'instance_of' is no predicate of tell"):
            kb.tell("instance_of(hw:mug, home:Mug)")


# ---------------------------------------------------------------- one list of predicates

def test_the_predicates_are_the_reasoners_table():
    """lang/query.py's list is the one prolog/kb_query.pl evaluates (asked of SWI-Prolog)."""
    goal = ("forall(kb_query_predicate(P, Ms, _), (length(Ms, N), format('~w ~w~n', [P, N]))),"
            "forall(kb_query_method(P, Rs, _), (length(Rs, N0), N is N0 + 1, format('~w ~w~n', [P, N])))")
    out = subprocess.run(["swipl", "-q", "-g", goal, "-t", "halt", str(PROLOG_DIR / "kb_query.pl")],
                         capture_output=True, text=True, timeout=120, check=True).stdout
    table = {name: int(n) for name, n in (line.split() for line in out.splitlines() if line.strip())}
    assert table == dict(PREDICATES)


def test_the_client_implements_query_and_tell():
    assert HomekbClient.query.__name__ == "query" and HomekbClient.tell.__doc__


def test_tell_in_process_is_the_same_checked_write(local):
    """Last in the module: it writes into the KB the other tests compare."""
    with pytest.raises(errors.Inconsistent):
        local.tell("has_type(hw:mug, home:Sofa)")
    assert local.tell('triple(hw:cup9, home:colour, "blue"^^xsd:string), has_type(hw:cup9, home:Mug)') == 2
    assert rows(local.query("triple(hw:cup9, home:colour, C)")) == {("blue",)}
