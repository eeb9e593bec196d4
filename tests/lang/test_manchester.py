"""Manchester-syntax DL queries: what a user types, what the KB receives, what an error says."""

from __future__ import annotations

import json
import pickle

import pytest

from homekb.lang.manchester import (MAX_DEPTH, MAX_QUERY_LENGTH, And, Cardinality, ClassRef, DLSyntaxError, IriRef, Literal, NameRef, Not, OneOf, Only, Or, PrefixedRef, Prop, Some, Value, parse)


def C(name: str) -> ClassRef:
    return ClassRef(NameRef(name))


def P(name: str, inverse: bool = False) -> Prop:
    return Prop(NameRef(name), inverse)


# ---- constructs ---------------------------------------------------------------------


def test_named_class():
    assert parse("Drink") == C("Drink")


def test_and_or_not():
    assert parse("Drink and Food") == And((C("Drink"), C("Food")))
    assert parse("Drink or Food") == Or((C("Drink"), C("Food")))
    assert parse("not Drink") == Not(C("Drink"))


def test_some_only():
    assert parse("hasDefaultLocation some Cupboard") == Some(P("hasDefaultLocation"), C("Cupboard"))
    assert parse("hasDefaultLocation only Cupboard") == Only(P("hasDefaultLocation"), C("Cupboard"))


def test_value_individual():
    assert parse("storedAtPlace value kitchen") == Value(P("storedAtPlace"), NameRef("kitchen"))
    assert parse("storedAtPlace value home:kitchen") == Value(
        P("storedAtPlace"), PrefixedRef("home", "kitchen")
    )


@pytest.mark.parametrize(
    "query, expected",
    [
        ("hasPart min 2 Leg", Cardinality("min", 2, P("hasPart"), C("Leg"))),
        ("hasPart max 4 Leg", Cardinality("max", 4, P("hasPart"), C("Leg"))),
        ("hasPart exactly 0 Leg", Cardinality("exactly", 0, P("hasPart"), C("Leg"))),
        ("hasPart min 2", Cardinality("min", 2, P("hasPart"), None)),
        ("hasPart exactly 1", Cardinality("exactly", 1, P("hasPart"), None)),
    ],
)
def test_cardinality_with_and_without_filler(query, expected):
    assert parse(query) == expected


def test_unqualified_cardinality_then_and():
    assert parse("hasPart min 2 and Chair") == And(
        (Cardinality("min", 2, P("hasPart"), None), C("Chair"))
    )


def test_inverse_both_spellings():
    want = Some(P("storagePlaceFor", inverse=True), C("Cup"))
    assert parse("inverse storagePlaceFor some Cup") == want
    assert parse("inverse(storagePlaceFor) some Cup") == want
    assert parse("inverse ( storagePlaceFor ) some Cup") == want


def test_one_of():
    assert parse("{kitchen, 'living room', home:bedroom}") == OneOf(
        (NameRef("kitchen"), NameRef("living room"), PrefixedRef("home", "bedroom"))
    )
    assert parse("{kitchen}") == OneOf((NameRef("kitchen"),))


def test_one_of_as_filler():
    assert parse("storedAtPlace some {kitchen, pantry}") == Some(
        P("storedAtPlace"), OneOf((NameRef("kitchen"), NameRef("pantry")))
    )


@pytest.mark.parametrize("query", ["Thing", "owl:Thing"])
def test_thing(query):
    e = parse(query)
    assert isinstance(e, ClassRef)
    assert str(e) == query


def test_datatype_filler_parses_as_class_ref():
    assert parse("height some xsd:double") == Some(P("height"), ClassRef(PrefixedRef("xsd", "double")))


# ---- precedence -----------------------------------------------------------------------


def test_not_binds_tighter_than_and_than_or():
    assert parse("not A and B or C") == Or((And((Not(C("A")), C("B"))), C("C")))


def test_or_of_ands():
    assert parse("A or B and C") == Or((C("A"), And((C("B"), C("C")))))


def test_restriction_binds_tighter_than_and():
    assert parse("P some C and D") == And((Some(P("P"), C("C")), C("D")))
    assert parse("P some C or D") == Or((Some(P("P"), C("C")), C("D")))


def test_not_applies_to_whole_restriction():
    assert parse("not P some C") == Not(Some(P("P"), C("C")))


def test_filler_is_a_primary():
    assert parse("P some not C") == Some(P("P"), Not(C("C")))
    assert parse("P some Q some C") == Some(P("P"), Some(P("Q"), C("C")))
    assert parse("P some (C or D)") == Some(P("P"), Or((C("C"), C("D"))))


def test_nested_parentheses():
    assert parse("((A))") == C("A")
    assert parse("(A or (B and (C or D)))") == Or((C("A"), And((C("B"), Or((C("C"), C("D")))))))
    assert parse("P some ((Q only (R value x)) and not (S min 1))") == Some(
        P("P"),
        And((Only(P("Q"), Value(P("R"), NameRef("x"))), Not(Cardinality("min", 1, P("S"))))),
    )


def test_and_or_flatten():
    three = And((C("A"), C("B"), C("C")))
    assert parse("A and (B and C)") == three
    assert parse("(A and B) and C") == three
    assert parse("A and B and C") == three
    assert parse("A or (B or C)") == Or((C("A"), C("B"), C("C")))
    # not flattened across operators
    assert parse("A and (B or C)") == And((C("A"), Or((C("B"), C("C")))))


@pytest.mark.parametrize(
    "query, lower",
    [
        ("A AND B", "A and B"),
        ("A And B", "A and B"),
        ("NOT A", "not A"),
        ("P SOME C", "P some C"),
        ("P Some C", "P some C"),
        ("P ONLY C", "P only C"),
        ("P VALUE x", "P value x"),
        ("P value TRUE", "P value true"),
        ("P MIN 2 C", "P min 2 C"),
        ("P Exactly 2 C", "P exactly 2 C"),
        ("INVERSE P some C", "inverse P some C"),
        ("A OR B", "A or B"),
    ],
)
def test_keywords_are_case_insensitive(query, lower):
    assert parse(query) == parse(lower)


def test_names_stay_case_sensitive():
    assert parse("drink") != parse("Drink")


def test_names_may_start_with_or_contain_a_keyword():
    assert parse("andiron and orange") == And((C("andiron"), C("orange")))
    assert parse("something or notebook") == Or((C("something"), C("notebook")))
    assert parse("P some some-thing") == Some(P("P"), C("some-thing"))


def test_keyword_as_name_needs_quotes():
    assert parse("'and'") == C("and")
    with pytest.raises(DLSyntaxError):
        parse("and")
    with pytest.raises(DLSyntaxError):
        parse("P some only")


# ---- names --------------------------------------------------------------------------


@pytest.mark.parametrize(
    "query, ref",
    [
        ("Drink", NameRef("Drink")),
        ("hasDefaultLocation", NameRef("hasDefaultLocation")),
        ("Cabinet-PieceOfFurniture", NameRef("Cabinet-PieceOfFurniture")),
        ("Room_2", NameRef("Room_2")),
        ("_hidden", NameRef("_hidden")),
        ("Café", NameRef("Café")),
        ("Küchenschrank", NameRef("Küchenschrank")),
        ("'salad bowl'", NameRef("salad bowl")),
        ("'Rubik''s cube'", NameRef("Rubik's cube")),
        ("'Drink'", NameRef("Drink")),
        ("home:Mug", PrefixedRef("home", "Mug")),
        ("knowrob:Cup", PrefixedRef("knowrob", "Cup")),
        ("knowrob:Cabinet-PieceOfFurniture", PrefixedRef("knowrob", "Cabinet-PieceOfFurniture")),
        (":Mug", PrefixedRef("", "Mug")),
        ("<http://knowrob.org/kb/knowrob.owl#Cup>", IriRef("http://knowrob.org/kb/knowrob.owl#Cup")),
    ],
)
def test_name_forms(query, ref):
    assert parse(query) == ClassRef(ref)


def test_backslash_is_not_an_escape_in_names():
    # the convention is '' for a quote; a backslash is just a character
    assert parse(r"'C:\tmp'") == C(r"C:\tmp")
    with pytest.raises(DLSyntaxError):
        parse(r"'Rubik\'s cube'")


def test_hostile_name_stays_a_name():
    hostile = "x'), halt, ('"
    query = "'" + hostile.replace("'", "''") + "'"
    assert query == "'x''), halt, ('''"
    e = parse(query)
    assert e == ClassRef(NameRef(hostile))
    assert e.to_json() == {"op": "class", "ref": {"name": hostile}}
    assert parse(str(e)) == e
    assert parse(f"storedAtPlace value {query}") == Value(P("storedAtPlace"), NameRef(hostile))


def test_hostile_name_missing_its_last_quote_is_an_error():
    with pytest.raises(DLSyntaxError) as info:
        parse("'x''), halt, (''")
    assert "unterminated quoted name" in str(info.value)


# ---- literals -------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, literal",
    [
        ("true", Literal(True, "xsd:boolean")),
        ("FALSE", Literal(False, "xsd:boolean")),
        ("42", Literal(42, "xsd:integer")),
        ("-7", Literal(-7, "xsd:integer")),
        ("+7", Literal(7, "xsd:integer")),
        ("1.5", Literal(1.5, "xsd:decimal")),
        ("-0.25", Literal(-0.25, "xsd:decimal")),
        ('"red"', Literal("red", "xsd:string")),
        ('""', Literal("", "xsd:string")),
        (r'"say \"hi\"\n"', Literal('say "hi"\n', "xsd:string")),
        ('"1.5"^^xsd:double', Literal("1.5", "xsd:double")),
        (
            '"1.5"^^<http://www.w3.org/2001/XMLSchema#double>',
            Literal("1.5", "http://www.w3.org/2001/XMLSchema#double"),
        ),
        ('"rot"@de', Literal("rot", "rdf:langString", "de")),
        ('"colour"@en-GB', Literal("colour", "rdf:langString", "en-GB")),
        ("1e3", Literal("1e3", "xsd:double")),
    ],
)
def test_literal_kinds(text, literal):
    assert parse(f"hasColor value {text}") == Value(P("hasColor"), literal)


def test_literal_default_datatype_matches_parse():
    assert Literal(42) == parse("p value 42").value
    assert Literal(True) == parse("p value true").value
    assert Literal("red") == parse('p value "red"').value
    assert Literal("rot", lang="de") == parse('p value "rot"@de').value


@pytest.mark.parametrize(
    "text, lexical, datatype, lang",
    [
        ("true", "true", "xsd:boolean", None),
        ("False", "false", "xsd:boolean", None),
        ("42", "42", "xsd:integer", None),
        ("1.5", "1.5", "xsd:decimal", None),
        ('"red"', "red", "xsd:string", None),
        ('"1.5"^^xsd:double', "1.5", "xsd:double", None),
        ('"rot"@de', "rot", "rdf:langString", "de"),
    ],
)
def test_literal_json_is_lexical_form(text, lexical, datatype, lang):
    assert parse(f"p value {text}").to_json()["value"] == {
        "literal": {"value": lexical, "datatype": datatype, "lang": lang}
    }


# ---- JSON contract --------------------------------------------------------------------


def test_json_some_and():
    assert parse("Drink and hasDefaultLocation some home:Cupboard").to_json() == {
        "op": "and",
        "args": [
            {"op": "class", "ref": {"name": "Drink"}},
            {
                "op": "some",
                "prop": {"ref": {"name": "hasDefaultLocation"}, "inverse": False},
                "filler": {"op": "class", "ref": {"prefix": "home", "local": "Cupboard"}},
            },
        ],
    }


def test_json_not_or_only_inverse_iri():
    assert parse("not (A or inverse P only <http://x.org/o#B>)").to_json() == {
        "op": "not",
        "arg": {
            "op": "or",
            "args": [
                {"op": "class", "ref": {"name": "A"}},
                {
                    "op": "only",
                    "prop": {"ref": {"name": "P"}, "inverse": True},
                    "filler": {"op": "class", "ref": {"iri": "http://x.org/o#B"}},
                },
            ],
        },
    }


def test_json_value_and_cardinality_and_oneof():
    assert parse("hasPart min 2").to_json() == {
        "op": "min",
        "n": 2,
        "prop": {"ref": {"name": "hasPart"}, "inverse": False},
        "filler": None,
    }
    assert parse("hasPart exactly 4 Leg").to_json() == {
        "op": "exactly",
        "n": 4,
        "prop": {"ref": {"name": "hasPart"}, "inverse": False},
        "filler": {"op": "class", "ref": {"name": "Leg"}},
    }
    assert parse("storedAtPlace value kitchen").to_json() == {
        "op": "value",
        "prop": {"ref": {"name": "storedAtPlace"}, "inverse": False},
        "value": {"ref": {"name": "kitchen"}},
    }
    assert parse("{a, home:b}").to_json() == {
        "op": "oneof",
        "items": [{"name": "a"}, {"prefix": "home", "local": "b"}],
    }


def test_json_is_plain_json():
    e = parse("A and P some (B or not C) and Q value 1.5 and R max 3 and {x}")
    assert json.loads(json.dumps(e.to_json())) == e.to_json()


# ---- canonical text -------------------------------------------------------------------

ROUND_TRIP = [
    "Drink",
    "owl:Thing",
    "not A and B or C",
    "A or B and C",
    "(A or B) and C",
    "not (A or B)",
    "not not A",
    "P some C and D",
    "P some (C and D)",
    "P some (C or D) or E",
    "P some Q some R only S",
    "not P some C",
    "P some not C",
    "inverse P some C",
    "inverse(P) only (A and B)",
    "hasPart min 2 Leg",
    "hasPart min 2",
    "hasPart min 2 and Chair",
    "hasPart max 3 (Leg or Wheel)",
    "hasPart exactly 0 not Leg",
    "{a, 'b c', home:d, <http://x.org/o#e>}",
    "P value x",
    "P value 'living room'",
    "P value true",
    "P value false",
    "P value -3",
    "P value 1.5",
    "P value 0.1",
    "P value 100000000000000000000.5",
    'P value "red"',
    'P value "say \\"hi\\"\\n\\ttab\\\\"',
    'P value "1.5"^^xsd:double',
    'P value "1.5"^^<http://www.w3.org/2001/XMLSchema#double>',
    'P value "rot"@de',
    'P value "42"^^xsd:integer',
    "P value 1e-3",
    "'salad bowl' and 'Rubik''s cube'",
    "'and' or 'some'",
    "'home:Mug'",
    "Café and Cabinet-PieceOfFurniture",
    "A and (B and C) and (D or (E or F))",
    "height some xsd:double",
    "((P some C) and (Q only D)) or (R value x and S min 1)",
]


@pytest.mark.parametrize("query", ROUND_TRIP)
def test_str_round_trips(query):
    e = parse(query)
    text = str(e)
    assert parse(text) == e
    assert str(parse(text)) == text  # canonical: rendering is a fixed point


def test_str_is_canonical():
    assert str(parse("( A  AND B )  OR  not(C)")) == "A and B or not C"
    assert str(parse("P some (A and B) and C")) == "P some (A and B) and C"
    assert str(parse("inverse(P) Some {a,b}")) == "inverse P some {a, b}"


def test_str_quotes_names_that_need_it():
    assert str(ClassRef(NameRef("salad bowl"))) == "'salad bowl'"
    assert str(ClassRef(NameRef("Rubik's cube"))) == "'Rubik''s cube'"
    assert str(ClassRef(NameRef("or"))) == "'or'"
    assert str(ClassRef(NameRef("2fast"))) == "'2fast'"


def test_constructed_and_is_flat_and_needs_two():
    assert And((C("A"), And((C("B"), C("C"))))) == And((C("A"), C("B"), C("C")))
    with pytest.raises(ValueError):
        And((C("A"),))


# ---- syntax errors --------------------------------------------------------------------


def _error(query: str) -> DLSyntaxError:
    with pytest.raises(DLSyntaxError) as info:
        parse(query)
    return info.value


def test_error_is_a_value_error_and_pickles():
    err = _error("Drink and")
    assert isinstance(err, ValueError)
    again = pickle.loads(pickle.dumps(err))
    assert (again.line, again.column, again.expected, again.found, str(again)) == (
        err.line, err.column, err.expected, err.found, str(err)
    )


def test_missing_filler():
    err = _error("hasDefaultLocation some")
    assert (err.line, err.column) == (1, 24)
    assert "a class name" in err.expected
    assert "'('" in err.expected
    assert err.found == "end of query"
    assert err.expected == sorted(err.expected)
    assert err.text == "hasDefaultLocation some"
    msg = str(err)
    first, query_line, caret_line = msg.splitlines()
    assert first.startswith("DL query syntax error at column 24: expected a class name")
    assert first.endswith("found end of query")
    assert query_line.strip() == "hasDefaultLocation some"
    assert caret_line.index("^") == len(query_line)  # just past the end: the filler is missing


def test_caret_sits_under_the_column():
    err = _error("Drink and )")
    _, query_line, caret_line = str(err).splitlines()
    assert query_line[caret_line.index("^")] == ")"
    assert err.column == 11
    assert err.found == ")"


def test_unclosed_parenthesis():
    err = _error("(Drink or Food")
    assert err.column == 15
    assert "')'" in err.expected and "'or'" in err.expected
    assert "end of query" not in err.expected
    assert err.found == "end of query"


def test_extra_closing_parenthesis():
    err = _error("Drink or Food)")
    assert err.column == 14
    assert err.found == ")"
    assert "end of query" in err.expected and "'and'" in err.expected
    assert "')'" not in err.expected


def test_unbalanced_inside_restriction():
    err = _error("P some (A and (B or C)")
    assert err.column == 23
    assert "')'" in err.expected
    assert "'and'" in err.expected


def test_stray_token():
    err = _error("Drink Food")
    assert err.column == 7
    assert err.found == "Food"
    assert "'and'" in err.expected and "'some'" in err.expected and "end of query" in err.expected
    # precise, not the LALR lookahead soup: no ')' without an open '('
    assert "')'" not in err.expected


def test_stray_character():
    err = _error("Drink; Food")
    assert err.column == 6
    assert err.found == ";"
    assert "'and'" in err.expected


def test_unterminated_quote():
    err = _error("Drink and 'salad bowl")
    assert err.column == 11
    assert err.found.startswith("'salad bowl")
    assert "a class name" in err.expected
    assert "unterminated quoted name" in str(err)


def test_unterminated_string():
    err = _error('hasColor value "red')
    assert err.column == 16
    assert "a literal" in err.expected
    assert "unterminated string" in str(err)


@pytest.mark.parametrize(
    "query, column",
    [
        ("<http://knowrob.org/kb/knowrob.owl#Cup", 1),
        ("Drink and <http://x.org/a b>", 11),
        ("P some <>", 8),
    ],
)
def test_bad_iri(query, column):
    err = _error(query)
    assert err.column == column
    assert err.found.startswith("<")
    assert "a class name" in err.expected
    assert "bad IRI" in str(err)


@pytest.mark.parametrize(
    "query, column, found",
    [
        ("hasPart min Leg", 13, "Leg"),
        ("hasPart max", 12, "end of query"),
        ("hasPart exactly and Leg", 17, "and"),
    ],
)
def test_cardinality_without_number(query, column, found):
    err = _error(query)
    assert err.column == column
    assert err.found == found
    assert err.expected == ["a non-negative integer"]


@pytest.mark.parametrize("query, found", [("hasPart min 1.5 Leg", "1.5"), ("hasPart max -1", "-1")])
def test_cardinality_must_be_non_negative_integer(query, found):
    err = _error(query)
    assert err.column == 13
    assert err.expected == ["a non-negative integer"]
    assert err.found == found


def test_value_without_value():
    err = _error("storedAtPlace value")
    assert err.expected == ["a literal", "an individual name"]
    assert err.column == 20


def test_inverse_without_property():
    err = _error("inverse some Cup")
    assert err.column == 9
    assert err.expected == ["'('", "a property name"]
    assert err.found == "some"


def test_property_without_restriction_keyword():
    err = _error("inverse P and C")
    assert err.column == 11
    assert err.expected == ["'exactly'", "'max'", "'min'", "'only'", "'some'", "'value'"]


def test_empty_one_of_item():
    err = _error("{a, }")
    assert err.column == 5
    assert err.expected == ["an individual name"]


def test_doubled_keyword():
    err = _error("Drink and and Food")
    assert err.column == 11
    assert err.found == "and"
    assert "a class name" in err.expected


def test_multiline_error_reports_line():
    err = _error("Drink and\n  Food or )")
    assert (err.line, err.column) == (2, 11)
    assert str(err).startswith("DL query syntax error at line 2, column 11:")
    assert "Food or )" in str(err)


@pytest.mark.parametrize("query", ["", "   ", "\n\t "])
def test_empty_and_whitespace_queries(query):
    err = _error(query)
    assert (err.line, err.column) == (1, 1)
    assert err.found == "end of query"
    assert "a class name" in err.expected
    assert "empty" in str(err) or "whitespace" in str(err)


def test_over_long_query():
    query = " or ".join(["Drink"] * 2500)
    assert len(query) > MAX_QUERY_LENGTH
    err = _error(query)
    assert str(MAX_QUERY_LENGTH) in str(err)
    assert len(str(err)) < 200  # does not echo 10 kB back


def test_query_at_the_length_limit_parses():
    query = "A" * (MAX_QUERY_LENGTH - 2) + " B"
    assert len(query) == MAX_QUERY_LENGTH
    with pytest.raises(DLSyntaxError):  # two names with no operator: a syntax error, not a length error
        parse(query)
    long_ok = " or ".join(f"C{i}" for i in range(1500))[:MAX_QUERY_LENGTH].rsplit(" or ", 1)[0]
    assert isinstance(parse(long_ok), Or)


def test_long_line_error_shows_a_window():
    query = "A or " * 500 + ")"
    err = _error(query)
    _, query_line, caret_line = str(err).splitlines()
    assert len(query_line) < 100
    assert query_line[caret_line.index("^")] == ")"


def test_too_deep_nesting():
    ok = "not " * (MAX_DEPTH - 1) + "A"
    assert isinstance(parse(ok), Not)
    err = _error("not " * (MAX_DEPTH + 5) + "A")
    assert "nests more than" in str(err)


def test_deep_parentheses_alone_are_fine():
    assert parse("(" * 1000 + "A" + ")" * 1000) == C("A")


def test_a_text_parsed_before_is_kept_and_an_error_is_not():
    text = "Drink and (hasDefaultLocation some Table)"
    first = parse(text)
    assert parse(text) is first          # kept: the same immutable expression
    assert parse(" " + text) == first    # another text, parsed anew, equal
    for _ in range(2):                              # an error is raised every time
        with pytest.raises(DLSyntaxError):
            parse("Drink and (")
    long_text = " or ".join(["Drink"] * 300)        # past what is kept: parsed each time
    assert parse(long_text) == parse(long_text)
    assert parse(long_text) is not parse(long_text)
