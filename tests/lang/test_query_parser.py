"""The KnowRob-style query language: what a user types, the goal data the reasoner gets,
and every refusal with its column (nothing refused here ever reaches Prolog)."""

from __future__ import annotations

import pytest

from homekb.api.errors import InvalidArgument
from homekb.lang.query import (MAX_GOALS, MAX_QUERY_CHARS, MAX_TERM_CHARS, PREDICATES, TELL_PREDICATES, Goal, Iri,
                               Lit, Name, Prefixed, QuerySyntaxError, Var, parse, parse_statements)


def goals(text: str) -> list[dict]:
    return parse(text).to_json()


# ---- what is accepted --------------------------------------------------------------


def test_conjunction_with_prefixed_names_and_final_dot():
    q = parse("triple(X, rdf:type, home:'Mug'), has_type(X, C).")
    assert q.goals == (Goal("triple", (Var("X"), Prefixed("rdf", "type"), Prefixed("home", "Mug"))),
                       Goal("has_type", (Var("X"), Var("C"))))
    assert q.variables == ("X", "C")
    assert q.to_json() == [
        {"pred": "triple", "args": [{"var": "X"}, {"prefix": "rdf", "local": "type"},
                                    {"prefix": "home", "local": "Mug"}]},
        {"pred": "has_type", "args": [{"var": "X"}, {"var": "C"}]},
    ]


@pytest.mark.parametrize("written, term", [
    ('"salad bowl"', Name("salad bowl")),
    ("'salad bowl'", Name("salad bowl")),
    ("'Rubik''s cube'", Name("Rubik's cube")),
    ('"say \\"hi\\""', Name('say "hi"')),
    ("mug", Name("mug")),
    ("hw:salad_bowl", Prefixed("hw", "salad_bowl")),
    ("home:'Salad bowl'", Prefixed("home", "Salad bowl")),
    ("knowrob:Cabinet-PieceOfFurniture", Prefixed("knowrob", "Cabinet-PieceOfFurniture")),
    ("<https://w3id.org/homekb/world#mug>", Iri("https://w3id.org/homekb/world#mug")),
    ("5", Lit("5", "xsd:integer")),
    ("-3", Lit("-3", "xsd:integer")),
    ("2.5", Lit("2.5", "xsd:decimal")),
    ("1e3", Lit("1e3", "xsd:double")),
    ('"5"^^xsd:integer', Lit("5", "xsd:integer")),
    ('"5"^^<http://www.w3.org/2001/XMLSchema#int>', Lit("5", "http://www.w3.org/2001/XMLSchema#int")),
    ('"red"@en', Lit("red", None, "en")),
    ("Obj", Var("Obj")),
    ("_", Var("_")),
])
def test_terms(written, term):
    assert parse(f"label({written}, L)").goals[0].args[0] == term


def test_literal_json_as_the_design_says():
    assert goals('triple(X, home:size, "5"^^xsd:integer)')[0]["args"][2] == {
        "literal": {"value": "5", "datatype": "xsd:integer", "lang": None}}


def test_underscore_variables_are_not_reported():
    assert parse("triple(X, _, _Y), label(Z, L), label(X, L)").variables == ("X", "Z", "L")


def test_whitespace_and_lines_are_free():
    assert parse("  instance_of( X ,\n\t\"drink\" ) ,is_at(X,P)  .  ").variables == ("X", "P")


def test_every_predicate_parses_with_its_arity():
    for pred, arity in PREDICATES.items():
        args = ", ".join(f"A{i}" for i in range(arity))
        assert parse(f"{pred}({args})").goals[0].pred == pred


def test_tell_statements_are_ground_and_few():
    q = parse_statements('triple(hw:mug, home:isOn, hw:dining_table), has_type(hw:cup2, home:Cup), '
                         'is_at(hw:cup2, "kitchen")')
    assert [g.pred for g in q.goals] == ["triple", "has_type", "is_at"]
    assert set(TELL_PREDICATES) == {"triple", "has_type", "is_at"}


# ---- refusals, each with what and where ------------------------------------------------


def refused(text: str, parser=parse) -> QuerySyntaxError:
    with pytest.raises(QuerySyntaxError) as info:
        parser(text)
    assert isinstance(info.value, InvalidArgument)
    assert str(info.value).startswith(f"query refused at column {info.value.column}: ")
    return info.value


@pytest.mark.parametrize("text, column, words", [
    ("shell('rm -rf /')", 1, "'shell' is no predicate"),
    ("halt", 1, "'halt' is no predicate"),
    ("halt.", 1, "'halt' is no predicate"),
    ("assert(foo)", 1, "'assert' is no predicate"),
    ("label(X, L), retract(foo)", 14, "goal 2: 'retract' is no predicate"),
    ("X = Y", 1, "found the variable 'X'"),
    ("label(X, L), X = Y", 14, "found the variable 'X'"),
    ("a :- b", 3, "':-' (a rule or a directive)"),
    ("label(X, L) :- true", 13, "':-'"),
    ("\\+ label(X, L)", 1, "'\\+' (negation)"),
    ("label(X, L); label(Y, L)", 12, "';' (or)"),
    ("label(X, L) -> label(Y, L)", 13, "'->' (if-then)"),
    ("label(X, L) = Y", 13, "operators such as '='"),
    ("label(X, 1 + 2)", 12, "operators such as '+'"),
    ("label(X, [a, b])", 10, "lists are no part"),
    ("label(f(x), L)", 8, "nested terms"),
    ("label(X, L) label(Y, L)", 13, "expected ',', '.' or the end of the query, found 'label'"),
    ("label(X, L", 11, "expected ')' or ',', found the end of the query"),
    ("label(X, L),", 13, "expected a predicate name, found the end of the query"),
    ("label(X, 'open)", 10, "unterminated quoted name"),
    ('label(X, "open)', 10, "unterminated quoted name"),
    ("has_type(X)", 1, "goal 1, has_type/1: has_type takes 2 arguments, not 1"),
    ("label(X, L), triple(a, b)", 14, "goal 2, triple/2: triple takes 3 arguments, not 2"),
    ("", 1, "the query is empty"),
    ("   ", 1, "the query is empty"),
])
def test_refusals_name_what_and_where(text, column, words):
    e = refused(text)
    assert e.column == column, str(e)
    assert words in e.reason, str(e)


def test_a_megabyte_term_is_refused_by_length():
    e = refused("label(X, '" + "a" * 1_000_000 + "')")
    assert f"at most {MAX_QUERY_CHARS}" in e.reason
    assert len(str(e)) < 200   # the refusal does not echo the megabyte


def test_a_long_term_is_refused_with_its_column():
    e = refused("label(X, '" + "a" * (MAX_TERM_CHARS + 1) + "')")
    assert e.column == 10 and f"at most {MAX_TERM_CHARS}" in e.reason


def test_deeply_nested_terms_are_refused_at_the_first_nesting():
    e = refused("label(" * 1000 + "X" + ")" * 1000)
    assert e.column == 12 and "nested terms" in e.reason


def test_too_many_goals():
    e = refused(", ".join(["label(X, L)"] * (MAX_GOALS + 1)))
    assert f"at most {MAX_GOALS}" in e.reason
    assert e.column == 1 + 13 * MAX_GOALS


def test_tell_refuses_variables_and_query_predicates():
    assert "'X' is a variable" in refused("has_type(X, home:Cup)", parse_statements).reason
    e = refused("triple(hw:mug, home:isOn, hw:table), instance_of(hw:mug, home:Cup)", parse_statements)
    assert e.column == 38 and "'instance_of' is no predicate of tell" in e.reason


def test_not_a_string():
    with pytest.raises(TypeError):
        parse(b"label(X, L)")  # type: ignore[arg-type]


def test_the_grammar_has_no_conflicts():
    from lark import Lark

    from homekb.paths import GRAMMAR_DIR

    Lark((GRAMMAR_DIR / "query.lark").read_text(), parser="lalr", lexer="contextual", debug=True)
