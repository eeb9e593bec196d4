"""A read's arguments cross into Prolog as a term built through the C interface, not as
JSON text (kb/prolog_door.py ``Args``). The two doors must be one: for any arguments a
client can send, the same answer or the same error, word for word."""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from homekb.api import errors
from homekb.kb.engine import get_engine

EXAMPLES = int(os.environ.get("HOMEKB_FUZZ_EXAMPLES", "200"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])

HOME = "https://w3id.org/homekb/ontology#"
HW = "https://w3id.org/homekb/world#"

texts = st.one_of(st.sampled_from(["mug", "Mug", "the cup", "home:Mug", f"{HOME}Mug", f"{HW}blue_cup", "",
                                   "\\u00e9", "é", "🙂", "\U0010ffff", "\x00", "\x1b", "a\"b", "1e9"]),
                  st.text(max_size=30))
scalars = st.one_of(texts, st.booleans(), st.none(), st.integers(), st.integers(min_value=2**63),
                    st.floats(), st.sampled_from([0.0, -0.0, 1e308, 2**63 - 1, -(2**63)]))
values = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(st.sampled_from(["iri", "name", "kind", "x", "é"]), inner,
                                                 max_size=3)), max_leaves=8)
#: read methods and the argument each is fuzzed in (the others given as a client would)
CALLS = [("resolve", "name", {"kind": "any"}), ("resolve", "kind", {"name": "mug"}),
         ("individual_belongs_to_class", "individual", {"class": {"iri": f"{HOME}Mug"}}),
         ("individual_belongs_to_class", "class", {"individual": {"iri": f"{HW}blue_cup"}}),
         ("get_individuals_of_class", "direct", {"class": {"iri": f"{HOME}Mug"}}),
         ("facts", "things", {}), ("candidates", "name", {})]


def outcome(method: str, args: dict, as_json: bool):
    try:
        return "ok", get_engine().call(method, args, as_json=as_json)
    except errors.KBError as exc:
        return type(exc).__name__, str(exc)


@pytest.fixture(scope="module")
def kb(house_kb):
    return house_kb


@pytest.mark.parametrize("method,key,rest", CALLS, ids=[f"{m}.{k}" for m, k, _ in CALLS])
@FUZZ
@given(value=values)
def test_the_term_door_answers_as_the_json_door(kb, method, key, rest, value):
    args = {**rest, key: value}
    assert outcome(method, args, as_json=False) == outcome(method, args, as_json=True)


def test_typical_reads_go_as_terms_and_agree(kb):
    """The reads a dialog makes, with real arguments: same answers both ways."""
    blue = {"iri": f"{HW}blue_cup"}
    for method, args in [("resolve", {"name": "kitchen", "kind": "individual"}),
                         ("facts", {"things": [blue, {"iri": f"{HW}kitchen"}]}),
                         ("candidates", {"name": "cup", "kind": "any"}),
                         ("get_individuals_of_class", {"class": {"iri": f"{HOME}Mug"}, "direct": False})]:
        term, text = outcome(method, args, False), outcome(method, args, True)
        assert term[0] == "ok" and term == text


def test_a_lone_surrogate_is_refused_by_both_doors(kb):
    for as_json in (False, True):
        with pytest.raises(errors.InvalidArgument, match="lone surrogate"):
            get_engine().call("resolve", {"name": "x\ud800", "kind": "any"}, as_json=as_json)
