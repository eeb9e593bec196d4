"""Every string entry point, fuzzed: only the documented errors, and the KB still works after.

Hypothesis generates text for each door a user or a client has into the store (DL
queries, the query language, tell, names, writes of triples with any IRI and literal,
RDF files, world files, commands, answers), weighted towards what breaks parsers:
brackets, quotes, escapes, prefixes, control characters, surrogates, the last code
point. Each call must end in an answer or in one of the errors a user is told about
(never an internal error), and at the end the KB still answers, reports on its
consistency, and reopens writable. The budget is fixed per run
(``HOMEKB_FUZZ_EXAMPLES``, default 200 per door) and the generation derandomized, so
CI is repeatable; raise the variable to search longer.
"""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from homekb.api import errors
from homekb.api.errors import DLSyntaxError
from homekb.api.types import LiteralValue
from homekb.knowledge import KnowledgeBase
from homekb.lang.answers import AnswerSyntaxError, parse_answer
from homekb.lang.commands import CommandSyntaxError, parse_command
from homekb.world.loader import parse_world
from homekb.world.model import WorldError

EXAMPLES = int(os.environ.get("HOMEKB_FUZZ_EXAMPLES", "200"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])

HOME = "https://w3id.org/homekb/ontology#"
HW = "https://w3id.org/homekb/world#"

_PIECES = ["(", ")", "[", "]", "{", "}", ",", ".", ";", ":", "\"", "'", "\\", "\\u", "\\uD800", "\\U00110000",
           "\\n", "<", ">", "^^", "@", "_", "-", " ", "and", "or", "not", "some", "only", "value", "min", "max",
           "exactly", "that", "inverse", "triple", "has_type", "is_at", "instance_of", "X", "Y", "home:", "hw:",
           "rdf:type", "owl:Thing", "Mug", "drink", "salad bowl", "mug", "milk", "kitchen", "shelf", "1", "-0",
           "1e9", "\x00", "\x1b", "\U0010ffff", "\ud800", "é", "🙂", "bring", "me", "the", "find", "a", "in",
           "on", "to", "and then", "it", "yes", "no", "the bedroom one"]

#: text made of the pieces parsers care about, and of any characters at all
texts = st.one_of(
    st.lists(st.sampled_from(_PIECES), max_size=14).map(" ".join),
    st.lists(st.sampled_from(_PIECES), max_size=14).map("".join),
    st.text(max_size=60),
)
iris = st.one_of(st.sampled_from([f"{HOME}Mug", f"{HOME}isOn", f"{HW}mug", f"{HW}kitchen", f"{HOME}colour",
                                  "http://www.w3.org/2000/01/rdf-schema#subClassOf",
                                  "http://www.w3.org/1999/02/22-rdf-syntax-ns#type",
                                  "http://www.w3.org/2002/07/owl#disjointWith"]),
                 texts.map(lambda t: f"{HW}fuzz_{t}"), texts)
objects = st.one_of(iris, texts.map(LiteralValue), st.booleans(), st.integers(), st.floats(allow_nan=False))

#: what a user of each door may be told; anything else (an EngineError is "internal") fails
USER_ERRORS = (errors.NotFound, errors.Ambiguous, errors.InvalidArgument, errors.Inconsistent,
               errors.ResourceExhausted, DLSyntaxError, CommandSyntaxError, AnswerSyntaxError, WorldError)


def _user_error_or_answer(call) -> None:
    try:
        call()
    except USER_ERRORS:
        pass


@pytest.fixture(scope="module")
def kb(tmp_path_factory):
    data = tmp_path_factory.mktemp("fuzz") / "data"
    with KnowledgeBase(data) as kb:
        yield kb
    # the store that all this left behind opens, writable, and answers
    with KnowledgeBase(data) as again:
        assert again.store_report.read_only is False
        assert again.ask("Drink").results


#: the text doors of the KB: DL queries, the query language, tell, names
TEXT_DOORS = {
    "ask": lambda kb, text: kb.ask(text),
    "query": lambda kb, text: kb.query(text),
    "tell": lambda kb, text: kb.tell(text),
    "class name": lambda kb, text: kb.check_exists_class(text),
    "individual name": lambda kb, text: kb.get_all_classes_of_individual(text),
}


@pytest.mark.parametrize("door", sorted(TEXT_DOORS))
def test_text_doors(kb, door):
    @FUZZ
    @given(text=texts)
    def fuzz(text):
        _user_error_or_answer(lambda: TEXT_DOORS[door](kb, text))

    fuzz()


@FUZZ
@given(triples=st.lists(st.tuples(iris, iris, objects), min_size=1, max_size=4), graph=st.one_of(
    st.just("observations"), texts))
def test_writes_of_any_triples(kb, triples, graph):
    _user_error_or_answer(lambda: kb.assert_triples(triples, graph=graph or "observations"))
    _user_error_or_answer(lambda: kb.retract_triples(triples[:1]))


@FUZZ
@given(text=texts)
def test_rdf_files(kb, text, tmp_path_factory):
    path = tmp_path_factory.mktemp("rdf") / "fuzz.ttl"
    path.write_text("@prefix x: <urn:x#> .\n" + text, encoding="utf-8", errors="surrogatepass")
    _user_error_or_answer(lambda: kb.import_file(path, graph="import:fuzz"))


@FUZZ
@given(text=texts)
def test_world_files(text):
    _user_error_or_answer(lambda: parse_world("rooms:\n  - id: " + text, lambda name: None))
    _user_error_or_answer(lambda: parse_world(text, lambda name: None))


@FUZZ
@given(text=texts)
def test_commands_and_answers(text):
    _user_error_or_answer(lambda: parse_command(text))
    _user_error_or_answer(lambda: parse_answer(text))


def test_the_kb_still_answers_after_the_fuzzing(kb):
    assert kb.ask("Drink").results
    # the checked writes kept it consistent; what random imports added may not be (an
    # import is not refused for that, it is reported): the report itself must come back
    problems = kb.check()
    assert all(v.rule for v in problems)
