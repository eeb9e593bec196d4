"""The knowledge API is declared once (homekb.api.protocol) and every layer agrees with it.

The facade and the client have each declared method with the declared signature and no
public method beyond their allow-lists; the Knowledge service in the proto has exactly the
declared RPCs; the servicer has a handler for each; ``call_method/3`` in
prolog/homekb_api.pl has exactly the declared Prolog names and the engine's own; the
read-only sets are the declared reads. Each check is a function that lists the problems,
and each is shown to find a method one layer gained and the others lack.
"""

from __future__ import annotations

import dataclasses
import inspect
from collections.abc import Iterable, Mapping

import pytest

from homekb.api.protocol import (CLIENT_ONLY, ENGINE_METHODS, EXTRA_RPCS, FACADE_ONLY, Declared, KnowledgeAPI,
                                 declared, declared_methods, fill_uniform)
from homekb.api.types import Entity
from homekb.kb import answer_cache
from homekb.kb.engine import get_engine
from homekb.kb.knowledge import KnowledgeBase
from homekb.rpc import protoconv as pc
from homekb.rpc.client import HomekbClient
from homekb.rpc.handlers import generic_handler
from homekb.rpc.service_knowledge import KnowledgeService
from homekb.v1 import knowledge_pb2 as kn

SERVICE = kn.DESCRIPTOR.services_by_name["Knowledge"]


def public_members(cls: type) -> set[str]:
    """The public methods and properties of a class (its own and inherited)."""
    return {n for n in dir(cls) if not n.startswith("_")
            and (callable(getattr(cls, n)) or isinstance(inspect.getattr_static(cls, n), property))}


def implementation_problems(cls: type, allowed: Mapping[str, str],
                            declarations: Iterable[Declared] = ()) -> list[str]:
    """What keeps ``cls`` from implementing the declaration exactly (empty: nothing)."""
    declarations = list(declarations) or list(declared_methods())
    problems = []
    for d in declarations:
        member = getattr(cls, d.name, None)
        if member is None:
            problems.append(f"{cls.__name__} lacks the declared {d.name}")
            continue
        signature = inspect.signature(member, eval_str=True)
        if signature != d.signature:
            problems.append(f"{cls.__name__}.{d.name}{signature} is not the declared {d.name}{d.signature}")
    names = {d.name for d in declarations}
    members = public_members(cls)
    problems += [f"{cls.__name__}.{n} is public but neither declared nor allowed" for n in sorted(members - names - set(allowed))]
    problems += [f"the allow-list names {n}, which {cls.__name__} lacks" for n in sorted(set(allowed) - members)]
    problems += [f"{n} is declared and allowed at once" for n in sorted(set(allowed) & names)]
    return problems


def rpc_problems(rpcs: Iterable[str], declarations: Iterable[Declared] = ()) -> list[str]:
    """What keeps a service's RPCs from being exactly the declared ones (and the extras)."""
    declarations = list(declarations) or list(declared_methods())
    rpcs = set(rpcs)
    carried = [d.rpc for d in declarations]
    problems = [f"two declared methods travel as {r}" for r in sorted({r for r in carried if carried.count(r) > 1})]
    problems += [f"the service lacks {r}" for r in sorted(set(carried) - rpcs)]
    problems += [f"the service has {r}, which no declared method carries" for r in sorted(rpcs - set(carried) - EXTRA_RPCS)]
    return problems


def prolog_problems(methods: Iterable[str], declarations: Iterable[Declared] = ()) -> list[str]:
    """What keeps call_method/3's methods from being the declared ones and the engine's own."""
    declarations = list(declarations) or list(declared_methods())
    methods = set(methods)
    named = {d.prolog for d in declarations if d.prolog is not None}
    problems = [f"call_method/3 lacks the declared {m}" for m in sorted(named - methods)]
    problems += [f"call_method/3 lacks the engine's {m}" for m in sorted(set(ENGINE_METHODS) - methods)]
    problems += [f"call_method/3 has {m}, neither declared nor the engine's own"
                 for m in sorted(methods - named - set(ENGINE_METHODS))]
    problems += [f"{m} is declared and the engine's own at once" for m in sorted(named & set(ENGINE_METHODS))]
    return problems


def an_extra_declaration() -> Declared:
    """A declared method no layer has, as one would be when it is added to the Protocol first."""
    return dataclasses.replace(declared("room_of"), name="teleport", rpc="Teleport", prolog="teleport")


# ---------------------------------------------------------------- the declaration itself


def test_every_public_method_of_the_protocol_is_declared():
    assert {d.name for d in declared_methods()} == public_members(KnowledgeAPI)
    for d in declared_methods():
        assert d.doc, f"{d.name} has no docstring"
        assert d.returns is not inspect.Signature.empty, f"{d.name} has no result type"
        for p in d.parameters:
            assert p.annotation is not inspect.Parameter.empty, f"{d.name}({p.name}) has no type"


def test_both_implementations_satisfy_the_protocol_at_runtime(tmp_path):
    assert isinstance(KnowledgeBase(tmp_path), KnowledgeAPI)
    client = HomekbClient("127.0.0.1:9")  # no call is made: a channel connects lazily
    try:
        assert isinstance(client, KnowledgeAPI)
    finally:
        client.close()


# ---------------------------------------------------------------- facade and client


@pytest.mark.parametrize("cls,allowed", [(KnowledgeBase, FACADE_ONLY), (HomekbClient, CLIENT_ONLY)],
                         ids=["facade", "client"])
def test_implementation_has_the_declared_methods_and_no_others(cls, allowed):
    assert implementation_problems(cls, allowed) == []


@pytest.mark.parametrize("cls,allowed", [(KnowledgeBase, FACADE_ONLY), (HomekbClient, CLIENT_ONLY)],
                         ids=["facade", "client"])
def test_a_method_one_layer_gains_is_found(cls, allowed):
    class Gained(cls):  # type: ignore[valid-type, misc]
        def teleport(self, thing: str) -> Entity | None:
            return None

    class Changed(cls):  # type: ignore[valid-type, misc]
        def room_of(self, thing: str, deep: bool = False) -> Entity | None:
            return None

    assert implementation_problems(Gained, allowed) == [
        "Gained.teleport is public but neither declared nor allowed"]
    (problem,) = implementation_problems(Changed, allowed)
    assert problem.startswith("Changed.room_of(self, thing: str, deep: bool = False)")
    assert implementation_problems(cls, allowed, [*declared_methods(), an_extra_declaration()]) == [
        f"{cls.__name__} lacks the declared teleport"]


# ---------------------------------------------------------------- the proto and the servicer


def test_the_knowledge_service_has_exactly_the_declared_rpcs():
    assert rpc_problems(m.name for m in SERVICE.methods) == []


def test_an_rpc_the_proto_gains_or_lacks_is_found():
    rpcs = [m.name for m in SERVICE.methods]
    assert rpc_problems([*rpcs, "Teleport"]) == ["the service has Teleport, which no declared method carries"]
    assert rpc_problems(rpcs, [*declared_methods(), an_extra_declaration()]) == ["the service lacks Teleport"]


def test_the_servicer_has_a_handler_for_every_rpc():
    missing = [m.name for m in SERVICE.methods if not callable(getattr(KnowledgeService, m.name, None))]
    assert missing == []
    generic_handler(SERVICE, KnowledgeService(None))  # type: ignore[arg-type]  # raises if one lacks


@pytest.mark.parametrize("d", [d for d in declared_methods() if not d.custom], ids=lambda d: d.name)
def test_a_uniform_method_travels_as_its_rpc_says(d):
    """The declared result type's reply message is the RPC's, and the request has a field
    for every argument (what the client and the servicer are built from)."""
    assert pc.reply_codec(d).message.DESCRIPTOR is pc.rpc_of(d).output_type
    pc.check_request(d)


def test_a_custom_method_must_be_written_by_hand_and_a_uniform_one_must_not():
    from homekb.rpc import client, service_knowledge

    class Bare:
        pass

    with pytest.raises(TypeError, match="must write Query by hand"):
        fill_uniform(Bare, service_knowledge._uniform, by_rpc=True)
    with pytest.raises(TypeError, match="must write ask by hand"):
        fill_uniform(Bare, client._uniform)

    custom = {d.name: getattr(HomekbClient, d.name) for d in declared_methods() if d.custom}
    doubled = type("Doubled", (), {**custom, "room_of": lambda self, thing: None})
    with pytest.raises(TypeError, match="Doubled.room_of is written by hand but declared uniform"):
        fill_uniform(doubled, client._uniform)
    driven = type("Driven", (), custom)
    fill_uniform(driven, client._uniform)
    assert inspect.signature(driven.room_of, eval_str=True) == declared("room_of").signature


# ---------------------------------------------------------------- the Prolog dispatch


def test_call_method_has_the_declared_prolog_methods_and_the_engines_own():
    methods = get_engine().call("methods")
    assert prolog_problems(methods) == []


def test_a_prolog_method_the_dispatch_gains_or_lacks_is_found():
    methods = get_engine().call("methods")
    assert prolog_problems([*methods, "teleport"]) == ["call_method/3 has teleport, neither declared nor the engine's own"]
    assert prolog_problems(methods, [*declared_methods(), an_extra_declaration()]) == [
        "call_method/3 lacks the declared teleport"]


# ---------------------------------------------------------------- the read-only sets


def test_the_read_only_sets_are_the_declared_reads():
    reads = [d for d in declared_methods() if d.read_only]
    writes = [d for d in declared_methods() if not d.read_only]
    assert answer_cache.READ_ONLY == {d.prolog for d in reads if d.prolog} | {
        m for m, only_reads in ENGINE_METHODS.items() if only_reads}
    assert KnowledgeService.READ_ONLY == {d.rpc for d in reads}
    assert not {d.prolog for d in writes} & answer_cache.READ_ONLY
    assert not {d.rpc for d in writes} & KnowledgeService.READ_ONLY
    assert {"assert_triples", "retract_triples", "export", "load_text", "open"}.isdisjoint(answer_cache.READ_ONLY)
