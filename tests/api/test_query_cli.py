"""``homekb query`` and ``homekb tell`` as a user runs them: locally and with --server the
same table; a refused query is one line with the column (exit 2), never a traceback; a
refused write is exit 1 and writes nothing."""

from __future__ import annotations

import json

import pytest
from conftest import run_homekb

from homekb.api.types import Entity, LiteralValue, QueryAnswer
from homekb.cli.query import format_answer


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    return tmp_path_factory.mktemp("query-cli")


def test_the_table_of_bindings(data):
    done = run_homekb("query", "has_type(X, home:Mug), is_at(X, P)", data_dir=data)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].split() == ["X", "P"]
    assert "mug (hw:mug)" in lines[2] and "(hw:kitchen_cabinet)" in lines[2]
    assert lines[-1] == "1 row"


def test_local_and_server_print_the_same(data, server):
    for text in ('instance_of(X, "drink"), is_at(X, P)', 'has_type("salad bowl", C)',
                 "get_classes_name(N)"):
        here = run_homekb("query", text, "--limit", "5", data_dir=data)
        there = run_homekb("query", text, "--limit", "5", "--server", server.address, data_dir=data)
        assert here.returncode == there.returncode == 0, here.stderr + there.stderr
        assert there.stdout == here.stdout


def test_json(data):
    done = run_homekb("query", "label(hw:mug, L)", "--json", data_dir=data)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout) == {"vars": ["L"], "truncated": False,
                                       "rows": [[{"literal": {"value": "mug", "datatype": None, "lang": None}}]]}


@pytest.mark.parametrize("text, column", [("halt", 1), ("shell('rm -rf /')", 1), ("label(X, L); halt", 12),
                                          ("a :- b", 3), ("label(X, 1 + 2)", 12)])
def test_a_refused_query_is_one_line_with_its_column(data, text, column):
    done = run_homekb("query", text, data_dir=data)
    assert done.returncode == 2
    assert done.stdout == ""
    assert done.stderr.startswith(f"homekb: query refused at column {column}: ")
    assert len(done.stderr.strip().splitlines()) == 1 and "Traceback" not in done.stderr


def test_an_unknown_name_is_named(data):
    done = run_homekb("query", "has_type(durian, C)", data_dir=data)
    assert done.returncode == 1
    assert done.stderr.strip() == "homekb: goal 1, has_type/2: argument 1: unknown individual 'durian'"


def test_tell_writes_and_refuses(tmp_path):
    data = tmp_path / "data"
    refused = run_homekb("tell", "is_at(hw:hammer, hw:sofa), has_type(hw:mug, home:Sofa)", data_dir=data)
    assert refused.returncode == 1 and "inconsistent" in refused.stderr
    assert "sofa" not in run_homekb("query", "is_at(hammer, P)", data_dir=data).stdout
    done = run_homekb("tell", "is_at(hw:hammer, hw:sofa)", data_dir=data)
    assert (done.returncode, done.stdout) == (0, "asserted 1 triple\n")
    assert "sofa (hw:sofa)" in run_homekb("query", "is_at(hammer, P)", data_dir=data).stdout


def test_format_answer_without_variables_and_with_literals():
    assert format_answer(QueryAnswer((), ((),))) == "true"
    assert format_answer(QueryAnswer((), ())) == "false"
    table = format_answer(QueryAnswer(("V",), ((LiteralValue("5", "http://www.w3.org/2001/XMLSchema#integer"),),
                                               (Entity("https://w3id.org/homekb/world#mug", "mug", "mug"),))))
    assert table.splitlines() == ["V", "-" * len('"5"^^xsd:integer'), '"5"^^xsd:integer', "mug (hw:mug)", "2 rows"]
