"""``ask`` in the REPL and ``Ask`` over gRPC give the same answers: one evaluator, two doors.

The REPL takes the query as Prolog terms the user types; the server takes the query text,
parses it in Python into goal data, and runs the same evaluator. For each query the REPL
prints every row (``forall(ask(...), ...)``) and the client's rows must be the same set.
"""

from __future__ import annotations

import pytest

from conftest import run_homekb
from homekb.api.vocab import short_iri

#: (the REPL's goal, the same query as text for Ask, its variables in order)
QUERIES = [
    ("instance_of(X, knowrob:'Cup'), is_at(X, P)", "instance_of(X, knowrob:Cup), is_at(X, P)", "X-P"),
    ("triple(X, rdf:type, home:'Mug')", "triple(X, rdf:type, home:Mug)", "X"),
    ("instance_of(X, \"drink\"), default_location(X, P)", "instance_of(X, \"drink\"), default_location(X, P)",
     "X-P"),
    ("has_type(hw:sofa, C)", "has_type(hw:sofa, C)", "C"),
    ("is_at(O, hw:kitchen_counter)", "is_at(O, hw:kitchen_counter)", "O"),
    ("subclass_of(C, home:'Furniture'), instance_of(F, C), room_of(F, hw:bedroom)",
     "subclass_of(C, home:Furniture), instance_of(F, C), room_of(F, hw:bedroom)", "C-F"),
]


def _repl_rows(out: str, marker: str) -> set[str]:
    """The rows after ``marker``, each name as short_iri writes it (Prolog quotes home:'Cup')."""
    return {line[len(marker):].strip().replace("'", "") for line in out.splitlines() if line.startswith(marker)}


@pytest.fixture(scope="module")
def repl_answers(tmp_path_factory) -> list[set[str]]:
    """Every query's rows as the REPL prints them, from one session."""
    lines = []
    for i, (goal, _text, shape) in enumerate(QUERIES):
        lines.append(f"forall(ask(({goal})), (write('row{i} '), print({shape}), nl)).")
    out = run_homekb("repl", data_dir=tmp_path_factory.mktemp("repl"), stdin="\n".join(lines) + "\nhalt.\n")
    assert out.returncode == 0, out.stderr
    assert "ERROR" not in out.stdout + out.stderr, out.stdout + out.stderr
    return [_repl_rows(out.stdout, f"row{i} ") for i in range(len(QUERIES))]


@pytest.mark.parametrize("i", range(len(QUERIES)), ids=[q[1] for q in QUERIES])
def test_ask_over_grpc_answers_as_the_repl(remote, repl_answers, i):
    _goal, text, _shape = QUERIES[i]
    answer = remote.query(text)
    rows = {"-".join(short_iri(v.iri) for v in row) for row in answer.rows}
    assert rows == repl_answers[i]
    assert rows, "a query with no answer compares nothing"
