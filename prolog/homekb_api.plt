:- use_module(homekb_api).
:- use_module(kb_store).
:- use_module(library(semweb/rdf_db)).
:- use_module(library(http/json)).
:- use_module(library(lists)).
:- use_module(library(apply)).

/** <test> homekb_api: JSON text in, JSON text out

Round trips through api/2 over fixtures/mini.ttl (prefix t), the way
Python calls it: requests are JSON text, responses are parsed back.
*/

:- rdf_register_prefix(t, 'https://w3id.org/homekb/test#').

:- begin_tests(homekb_api,
               [ setup(kb_load_file('fixtures/mini.ttl', test_mini, _)),
                 cleanup(kb_drop_graph(test_mini))
               ]).

:- rdf_meta
    g(t, -).

g(X, X).

% json(+RequestText, -Response): api/2, response parsed into a dict.
json(Text, Resp) :-
    api(Text, Out),
    assertion(string(Out)),
    atom_json_dict(Out, Resp, []).

% req(+Method, +Args, -Response): the request built from a dict, so that any
% text in Args travels as JSON data.
req(M, Args, Resp) :-
    with_output_to(string(Text), json_write_dict(current_output, _{m: M, a: Args}, [width(0)])),
    json(Text, Resp).

ok(Resp, R) :-
    (   get_dict(ok, Resp, R) -> true
    ;   format(user_error, "expected ok, got ~q~n", [Resp]), fail
    ).
error_code(Resp, Code) :-
    get_dict(error, Resp, E),
    get_dict(code, E, C), atom_string(Code, C),
    get_dict(message, E, Msg),
    assertion(string(Msg)).
error_message(Resp, Msg) :-
    get_dict(error, Resp, E),
    get_dict(message, E, Msg).

iris(Entities, IRIs) :-
    maplist(entity_iri, Entities, IRIs0),
    sort(IRIs0, IRIs).

entity_iri(E, I) :-
    get_dict(iri, E, S),
    atom_string(I, S).

triple_strings(T, s(S, P, O)) :-
    get_dict(s, T, S), get_dict(p, T, P), get_dict(o, T, O).

% same_dict(+Dict, +Pairs): Dict has exactly these keys and values.
same_dict(D, Pairs) :-
    dict_pairs(D, _, P0),
    msort(Pairs, P1),
    P0 == P1.

triple_count(N) :-
    rdf_statistics(triples(N)).

test(instances_of_named_class, Is == Exp) :-
    json('{"m": "instances", "a": {"expr": {"op": "class", "ref": {"name": "cup"}}, "direct": false}}', R),
    ok(R, Es), iris(Es, Is),
    g([t:cup1, t:mug], Exp).
test(instances_direct, Is == Exp) :-
    json('{"m": "instances", "a": {"expr": {"op": "class", "ref": {"name": "cup"}}, "direct": true}}', R),
    ok(R, Es), iris(Es, Is),
    g([t:cup1], Exp).
test(instances_entity_fields) :-
    json('{"m": "instances", "a": {"expr": {"op": "class", "ref": {"name": "mug"}}}}', R),
    ok(R, [E]),
    rdf_global_id(t:mug, I), atom_string(I, Iri),
    assertion(same_dict(E, [iri-Iri, label-"mug", name-"mug"])).
test(instances_of_restriction, Is == Exp) :-
    json('{"m": "instances", "a": {"expr": {"op": "some",
            "prop": {"ref": {"name": "is on"}, "inverse": false},
            "filler": {"op": "class", "ref": {"name": "table"}}}}}', R),
    ok(R, Es), iris(Es, Is),
    g([t:cup1, t:milk], Exp).
test(instances_of_intersection_with_literal, Is == Exp) :-
    json('{"m": "instances", "a": {"expr": {"op": "and", "args": [
            {"op": "class", "ref": {"name": "object"}},
            {"op": "value", "prop": {"ref": {"name": "graspable"}, "inverse": false},
             "value": {"literal": {"value": "true", "datatype": "xsd:boolean", "lang": null}}}]}}}', R),
    ok(R, Es), iris(Es, Is),
    g([t:milk, t:mug], Exp).
test(instances_by_prefixed_and_iri_refs, [A, B] == [Exp, Exp]) :-
    json('{"m": "instances", "a": {"expr": {"op": "class", "ref": {"prefix": "t", "local": "Drink"}}}}', RA),
    json('{"m": "instances", "a": {"expr": {"op": "class", "ref": {"iri": "https://w3id.org/homekb/test#Drink"}}}}', RB),
    ok(RA, EA), iris(EA, A),
    ok(RB, EB), iris(EB, B),
    g([t:milk], Exp).
test(instances_of_unqualified_cardinality, Is == Exp) :-
    json('{"m": "instances", "a": {"expr": {"op": "exactly", "n": 2,
            "prop": {"ref": {"name": "holds item"}, "inverse": false}, "filler": null}}}', R),
    ok(R, Es), iris(Es, Is),
    g([t:table1], Exp).
test(subclasses_and_superclasses, [Subs, Supers] == [ExpSub, ExpSup]) :-
    json('{"m": "subclasses", "a": {"expr": {"op": "class", "ref": {"name": "location"}}, "direct": true}}', R1),
    json('{"m": "superclasses", "a": {"expr": {"op": "class", "ref": {"name": "milk"}}, "direct": true}}', R2),
    ok(R1, E1), iris(E1, Subs),
    ok(R2, E2), iris(E2, Supers),
    g([t:'Furniture', t:'Room'], ExpSub),
    g([t:'Drink'], ExpSup).
test(equivalents, Is == Exp) :-
    json('{"m": "equivalents", "a": {"expr": {"op": "class", "ref": {"name": "mug"}}, "direct": true}}', R),
    ok(R, Es), iris(Es, Is),
    g([t:'DrinkingMug'], Exp).

test(unknown_name, Code == not_found) :-
    json('{"m": "instances", "a": {"expr": {"op": "class", "ref": {"name": "spaceship"}}}}', R),
    error_code(R, Code),
    error_message(R, Msg),
    assertion(sub_string(Msg, _, _, _, "spaceship")).
test(ambiguous_name, Code == ambiguous) :-
    req(resolve, _{name: "kitchen"}, R),
    error_code(R, Code).
test(hostile_name_is_not_found, Code == not_found) :-
    req(resolve, _{name: "x'), halt, ('"}, R),
    error_code(R, Code).
test(hostile_name_in_raw_json, Code == not_found) :-
    json('{"m": "resolve", "a": {"name": "x\'), halt, (\'"}}', R),
    error_code(R, Code).
test(unknown_method, Code == invalid_argument) :-
    json('{"m": "halt", "a": {}}', R),
    error_code(R, Code),
    error_message(R, Msg),
    assertion(sub_string(Msg, _, _, _, "halt")).
test(methods_lists_what_api_reaches, [HasSelf, HasQuery, Internal, Sorted] == [true, true, false, true]) :-
    req(methods, _{}, R), ok(R, Ms),
    ( memberchk("methods", Ms) -> HasSelf = true ; HasSelf = false ),
    ( memberchk("get_one_class", Ms) -> HasQuery = true ; HasQuery = false ),
    ( memberchk("guarded_write", Ms) -> Internal = true ; Internal = false ),
    ( msort(Ms, Ms), sort(Ms, Ms) -> Sorted = true ; Sorted = false ).
test(internal_predicate_is_not_a_method, Code == invalid_argument) :-
    json('{"m": "guarded_write", "a": {}}', R),
    error_code(R, Code).
test(invalid_json, Code == invalid_argument) :-
    json('{"m": "instances", "a": ', R),
    error_code(R, Code).
test(json_not_an_object, Code == invalid_argument) :-
    json('[1, 2, 3]', R),
    error_code(R, Code).
test(missing_argument, Code == invalid_argument) :-
    json('{"m": "instances", "a": {}}', R),
    error_code(R, Code).
test(unknown_operator, Code == invalid_argument) :-
    json('{"m": "instances", "a": {"expr": {"op": "xor", "args": []}}}', R),
    error_code(R, Code).

test(resolve, [Iri, Name, Label] == [ExpIri, "Drink", "drink"]) :-
    req(resolve, _{name: "beverage", kind: "class"}, R),
    ok(R, E),
    get_dict(iri, E, Iri), get_dict(name, E, Name), get_dict(label, E, Label),
    rdf_global_id(t:'Drink', D), atom_string(D, ExpIri).
test(individual_belongs_to_class, [Yes, No] == [true, false]) :-
    req(individual_belongs_to_class, _{individual: "milk", class: "graspable"}, R1),
    req(individual_belongs_to_class, _{individual: "thing1", class: "graspable"}, R2),
    ok(R1, Yes), ok(R2, No).
test(data_values_as_literals) :-
    req(get_data_prop_values_of_indiv, _{individual: "milk", property: "graspable"}, R),
    ok(R, [V]),
    rdf_global_id(xsd:boolean, B), atom_string(B, DT),
    assertion(same_dict(V, [datatype-DT, lang-null, literal-"true"])).
test(check_names_rule_and_triples, [Rule, Ts] == ["unsatisfiable_class", ExpTs]) :-
    req(check, _{}, R),
    ok(R, [V]),                             % Broken ⊑ Furniture, Object
    get_dict(rule, V, Rule),
    get_dict(triples, V, VTs),
    maplist(triple_strings, VTs, Ts0),
    msort(Ts0, Ts),
    maplist([L, S]>>(rdf_global_id(L, A), atom_string(A, S)),
            [t:'Broken', rdfs:subClassOf, t:'Furniture', t:'Object'], [B, Sub, F, Obj]),
    msort([s(B, Sub, F), s(B, Sub, Obj)], ExpTs).

test(assert_consistent_triple, [Asserted, After] == [1, Expected]) :-
    triple_count(Before), Expected is Before + 1,
    rdf_global_id(t:thing1, I), rdf_global_id(t:'Cup', C),
    atom_string(I, IS), atom_string(C, CS),
    req(assert_triples,
         _{graph: "test_mini",
           triples: [_{s: _{iri: IS}, p: _{prefix: "rdf", local: "type"}, o: _{iri: CS}}]}, R),
    ok(R, Res), get_dict(asserted, Res, Asserted),
    triple_count(After),
    req(individual_belongs_to_class, _{individual: "thing1", class: "cup"}, R2),
    assertion(ok(R2, true)),
    req(retract_triples,
         _{graph: "test_mini",
           triples: [_{s: _{iri: IS}, p: _{prefix: "rdf", local: "type"}, o: _{iri: CS}}]}, R3),
    assertion(ok(R3, _)),
    triple_count(Final),
    assertion(Final == Before).
test(assert_inconsistent_triple_is_refused, [Code, After, Belongs] == [failed_precondition, Before, false]) :-
    triple_count(Before),
    % milk is a Milk (an Object); Table is Furniture, disjoint with Object
    json('{"m": "assert_triples", "a": {"graph": "test_mini", "triples": [
            {"s": {"iri": "https://w3id.org/homekb/test#milk"},
             "p": {"prefix": "rdf", "local": "type"},
             "o": {"iri": "https://w3id.org/homekb/test#Table"}}]}}', R),
    error_code(R, Code),
    error_message(R, Msg),
    assertion(sub_string(Msg, _, _, _, "disjoint")),
    triple_count(After),
    rdf_global_id(t:milk, M), rdf_global_id(t:'Table', T),
    assertion(\+ rdf(M, rdf:type, T)),
    req(individual_belongs_to_class, _{individual: "milk", class: "table"}, R2),
    ok(R2, Belongs).
test(assert_refused_literal_leaves_store, [Code, After] == [failed_precondition, Before]) :-
    triple_count(Before),
    % graspable is functional and milk already has true
    json('{"m": "assert_triples", "a": {"graph": "test_mini", "triples": [
            {"s": {"name": "milk"}, "p": {"name": "graspable"},
             "o": {"literal": {"value": "false", "datatype": "xsd:boolean", "lang": null}}}]}}', R),
    error_code(R, Code),
    triple_count(After).

test(load_text_round_trip, [Loaded, Is] == [2, Exp]) :-
    req(load_text, _{graph: "test_api_text", format: "turtle",
                      text: "@prefix : <https://w3id.org/homekb/test#> .\n:cup7 a :Cup ; :colour \"blue\" ."}, R),
    ok(R, Res), get_dict(triples, Res, Loaded),
    json('{"m": "instances", "a": {"expr": {"op": "class", "ref": {"name": "cup"}}, "direct": true}}', R2),
    ok(R2, Es), iris(Es, Is),
    g([t:cup1, t:cup7], Exp),
    req(drop_graph, _{graph: "test_api_text"}, R3),
    assertion(ok(R3, true)).
test(load_text_syntax_error, [Code, After] == [invalid_argument, Before]) :-
    triple_count(Before),
    req(load_text, _{graph: "test_mini", format: "turtle", text: "this is not turtle"}, R),
    error_code(R, Code),
    triple_count(After).
test(load_file_missing, Code == not_found) :-
    req(load_file, _{graph: "test_api_file", path: "fixtures/no_such_file.ttl"}, R),
    error_code(R, Code).

test(api_call_with_dict, Is == Exp) :-
    kb_sync,
    api_call(instances, _{expr: _{op: "class", ref: "drink"}}, Es),
    iris(Es, Is),
    g([t:milk], Exp).


		 /*******************************
		 *     QUERY AND TELL (JSON)    *
		 *******************************/

% The rows of a query, each row's values by IRI (entities) or value (literals).
row_values(Res, Vars, Rows) :-
    get_dict(vars, Res, Vars),
    get_dict(rows, Res, Rows0),
    maplist(maplist(row_value), Rows0, Rows1),
    msort(Rows1, Rows).

row_value(V, I) :- get_dict(iri, V, S), !, atom_string(I, S).
row_value(V, lit(X)) :- get_dict(literal, V, L), get_dict(value, L, X).

test(query_conjunction, [Vars, Rows] == [["X", "C"], [[M, D], [M, Mk]]]) :-
    g(t:milk, M), g(t:'Drink', D), g(t:'Milk', Mk),
    req(query, _{goals: [_{pred: "instance_of", args: [_{var: "X"}, _{name: "beverage"}]},
                         _{pred: "subclass_of", args: [_{var: "C"}, _{prefix: "t", local: "Object"}]},
                         _{pred: "has_type", args: [_{var: "X"}, _{var: "_T"}]},
                         _{pred: "subclass_of", args: [_{var: "_T"}, _{var: "C"}]},
                         _{pred: "subclass_of", args: [_{var: "C"}, _{name: "drink"}]}]}, R),
    ok(R, Res), row_values(Res, Vars, Rows).

test(query_literal_and_truncation, [Rows, T] == [[[lit("red")]], false]) :-
    req(query, _{goals: [_{pred: "triple", args: [_{name: "mug"}, _{name: "colour"}, _{var: "V"}]}],
                 limit: 5}, R),
    ok(R, Res), row_values(Res, _, Rows), get_dict(truncated, Res, T).

test(query_limit, [N, T] == [1, true]) :-
    req(query, _{goals: [_{pred: "instance_of", args: [_{var: "X"}, _{name: "object"}]}], limit: 1}, R),
    ok(R, Res), get_dict(rows, Res, Rows), length(Rows, N), get_dict(truncated, Res, T).

test(query_method_predicate, Rows == [[lit("true")]]) :-
    req(query, _{goals: [_{pred: "individual_belongs_to_class",
                           args: [_{name: "milk"}, _{name: "drink"}, _{var: "B"}]}]}, R),
    ok(R, Res), row_values(Res, _, Rows).

test(query_unknown_name, [Code, Msg] == [not_found, "goal 1, has_type/2: argument 1: unknown individual 'unicorn'"]) :-
    req(query, _{goals: [_{pred: "has_type", args: [_{name: "unicorn"}, _{var: "C"}]}]}, R),
    error_code(R, Code), error_message(R, Msg).

test(query_var_where_name_needed, Code == invalid_argument) :-
    req(query, _{goals: [_{pred: "default_location", args: [_{var: "X"}, _{var: "P"}]}]}, R),
    error_code(R, Code).

% Hostile goals: nothing outside the table can be reached, whatever its name.
test(query_hostile_predicates, Codes == [invalid_argument, invalid_argument, invalid_argument,
                                         invalid_argument, invalid_argument, invalid_argument]) :-
    maplist([P-Args, C]>>( req(query, _{goals: [_{pred: P, args: Args}]}, R), error_code(R, C) ),
            [ "shell"-[_{name: "rm -rf /"}], "halt"-[], "assert"-[_{name: "x"}],
              ":-"-[_{name: "a"}, _{name: "b"}], "call"-[_{var: "G"}], "consult"-[_{name: "/etc/passwd"}] ],
            Codes).

test(query_hostile_terms, Codes == [invalid_argument, invalid_argument, invalid_argument, invalid_argument]) :-
    numlist(1, 65, Ns),
    length(Cs, 5000), maplist(=(0'a), Cs), string_codes(Long, Cs),
    findall(_{pred: "label", args: [_{name: "milk"}, _{var: "L"}]}, member(_, Ns), Many),
    maplist([Goals, C]>>( req(query, _{goals: Goals}, R), error_code(R, C) ),
            [ Many,
              [_{pred: "label", args: [_{name: _{nested: "term"}}, _{var: "L"}]}],
              [_{pred: "label", args: [_{name: "milk", var: "L"}, _{var: "L"}]}],
              [_{pred: "label", args: [_{name: Long}, _{var: "L"}]}] ],
            Codes).

test(query_raw_json_operator, Code == invalid_argument) :-
    json('{"m": "query", "a": {"goals": [{"pred": "halt", "args": []}]}}', R),
    error_code(R, Code).

test(tell_writes_through_the_check, [N, Belongs, After] == [1, true, Before]) :-
    triple_count(Before),
    req(tell, _{graph: "test_tell", statements: [_{pred: "has_type", args: [_{name: "thing1"}, _{name: "cup"}]}]}, R),
    ok(R, Res), get_dict(asserted, Res, N),
    req(individual_belongs_to_class, _{individual: "thing1", class: "cup"}, R2),
    ok(R2, Belongs),
    kb_drop_graph(test_tell), kb_sync,
    triple_count(After).

test(tell_inconsistent_is_refused_and_nothing_written, [Code, After] == [failed_precondition, Before]) :-
    triple_count(Before),
    req(tell, _{graph: "test_tell",
                statements: [_{pred: "has_type", args: [_{prefix: "t", local: "new_one"}, _{name: "cup"}]},
                             _{pred: "has_type", args: [_{name: "milk"}, _{name: "table"}]}]}, R),
    error_code(R, Code),
    triple_count(After).

test(tell_refuses_a_query_predicate, Code == invalid_argument) :-
    req(tell, _{statements: [_{pred: "instance_of", args: [_{name: "milk"}, _{name: "drink"}]}]}, R),
    error_code(R, Code).

test(write_budget_grows_with_its_size) :-
    numlist(1, 2000, L),
    homekb_api:budget(assert_triples, _{triples: L}, WriteS, WriteI),
    homekb_api:budget(instances, _{}, QueryS, QueryI),
    assertion(WriteS =:= 3 * QueryS),
    assertion(WriteI =:= 3 * QueryI).

% api_term/4: the request as the term JSON reading makes, answered as api/3 answers it
test(api_term_answers_as_api, Term == Text) :-
    Args = _{individual: "milk", class: "graspable"},
    api_term(individual_belongs_to_class, Args, Term, _),
    with_output_to(string(J), json_write_dict(current_output, _{m: individual_belongs_to_class, a: Args}, [width(0)])),
    api(J, Text).
test(api_term_takes_the_name_as_text, V == true) :-
    api_term("individual_belongs_to_class", _{individual: "milk", class: "graspable"}, Out, _),
    atom_json_dict(Out, R, []), get_dict(ok, R, V).
test(api_term_unknown_method, Code == invalid_argument) :-
    api_term(halt, _{}, Out, _),
    atom_json_dict(Out, R, []), error_code(R, Code).
% a value of the wrong type is shown as the client sent it, the same on every call
test(type_error_shows_the_value_as_json, [M1, Code] == [M2, invalid_argument]) :-
    req(resolve, _{name: _{x: [1, "a"]}}, R1), error_message(R1, M1), error_code(R1, Code),
    req(resolve, _{name: _{x: [1, "a"]}}, R2), error_message(R2, M2),
    assertion(sub_string(M1, _, _, _, "got {\"x\"")).

% The time budget: a goal past it stops with time_limit_exceeded, however often,
% and a goal within it leaves no alarm behind to stop a later one.
test(within_seconds_stops_and_comes_back, Es == [time_limit_exceeded, time_limit_exceeded, ok, ok]) :-
    findall(E, ( member(G, [sleep(2), (repeat, fail), true, sleep(0.3)]),
                 catch(( homekb_api:within_seconds(0.2, G) -> E = ok ; E = failed ), time_limit_exceeded,
                       E = time_limit_exceeded ) ),
            Es0),
    Es0 = [A, B, C, _],
    sleep(0.3),      % the alarm of the third, had it stayed, would stop this one
    catch(( sleep(0.1), D = ok ), time_limit_exceeded, D = time_limit_exceeded),
    Es = [A, B, C, D].
test(within_seconds_nested, E == time_limit_exceeded) :-
    catch(homekb_api:within_seconds(0.2, homekb_api:within_seconds(5, sleep(2))), E, true).

% json_text/1 writes what json_write_dict/3 writes, as far as a JSON reader can tell,
% and fails (for the fallback) on what JSON cannot carry
test(json_text_reads_back_as_the_library_writes, Mine =@= Lib) :-
    V = _{a: "x\"y\\z\n\u0001é🙂", b: [1, -2.5, 1.0e10, true, false, null, atom, []], c: _{}, d: [_{e: 0}]},
    with_output_to(string(S1), json_text:json_text(V)),
    with_output_to(string(S2), json_write_dict(current_output, V, [width(0)])),
    atom_json_dict(S1, Mine, [value_string_as(string)]),
    atom_json_dict(S2, Lib, [value_string_as(string)]).
test(json_text_fails_on_what_json_cannot_carry, Fs == [f, f, f]) :-
    findall(F, ( member(V, [f(x), [1, _], _{x: nan}]),
                 ( V = _{x: _} -> NaN is nan, V2 = _{x: NaN} ; V2 = V ),
                 \+ with_output_to(string(_), json_text:json_text(V2)), F = f ), Fs).

:- end_tests(homekb_api).
