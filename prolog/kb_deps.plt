:- use_module(kb_deps).
:- use_module(kb_store).
:- use_module(owl_reasoner).
:- use_module(library(semweb/rdf_db)).

/** <test> kb_deps: a write of facts invalidates only the answers it can change

Inference counts (statistics/2), not times, show whether an answer was
computed again: a query kept warm costs what a second run of it costs.
*/

:- rdf_register_prefix(t, 'https://w3id.org/homekb/test#').

%   The question the tests ask: the drinks whose default place is a table.
drinks_for_tables(Is) :-
    kb_sync,
    rdf_global_id(t:'Drink', D), rdf_global_id(t:hasDefaultLocation, P), rdf_global_id(t:'Table', T),
    expr_instances(and([class(D), some(P, class(T))]), false, Is).

%   Is, and the inferences it took to get them.
counted(Goal, Is, N) :-
    statistics(inferences, I0),
    call(Goal, Is),
    statistics(inferences, I1),
    N is I1 - I0.

fresh :-
    kb_load_file('fixtures/mini.ttl', test_deps_schema, _),
    kb_drop_graph(test_deps).

done :-
    kb_drop_graph(test_deps),
    kb_drop_graph(test_deps_schema).

%   kb_write/1 of ops written with prefixes (t:book), expanded here.
w(Ops0) :-
    maplist(full_op, Ops0, Ops),
    kb_write(Ops).

w(Ops0, Check) :-
    maplist(full_op, Ops0, Ops),
    kb_write(Ops, Check).

full_op(Op0, Op) :-
    Op0 =.. [F|Args0],
    maplist(full, Args0, Args),
    Op =.. [F|Args].

full(X, X) :- var(X), !.
full(P:L, I) :- !, rdf_global_id(P:L, I).
full(X, X).

in_thread(Goal) :-
    thread_create(Goal, Id, []),
    thread_join(Id, Status),
    assertion(Status == true).

:- begin_tests(kb_deps, [setup(fresh), cleanup(done)]).

test(unrelated_write_keeps_the_answer_warm) :-
    counted(drinks_for_tables, Cold, CostCold),
    counted(drinks_for_tables, Warm, CostWarm),
    assertion(Warm == Cold),
    assertion(CostCold > 4 * CostWarm),          % the count tells a computed answer from a kept one
    % the book moves onto the table: no drink's answer can change
    w([a(t:book, t:isOn, t:table1, test_deps)]),
    counted(drinks_for_tables, After, CostAfter),
    assertion(After == Cold),
    assertion(CostAfter < 2 * CostWarm + 200).

test(related_write_changes_the_answer, [Before, With, Without] == [[M], [M, M2], [M]]) :-
    rdf_global_id(t:milk, M), rdf_global_id(t:milk2, M2),
    drinks_for_tables(Before),
    w([a(t:milk2, rdf:type, t:'Milk', test_deps)]),
    drinks_for_tables(With),
    w([d(t:milk2, rdf:type, t:'Milk', test_deps)]),
    drinks_for_tables(Without).

test(write_in_another_thread_is_caught_up_exactly) :-
    rdf_global_id(t:milk3, M3),
    drinks_for_tables(_),
    counted(drinks_for_tables, Before, CostWarm),
    in_thread(w([a(t:book, t:colour, literal(blue), test_deps)])),   % unrelated
    counted(drinks_for_tables, After, CostAfter),
    assertion(After == Before),
    assertion(CostAfter < 2 * CostWarm + 200),
    in_thread(w([a(t:milk3, rdf:type, t:'Milk', test_deps)])),       % related
    drinks_for_tables(With),
    assertion(memberchk(M3, With)),
    w([d(t:milk3, rdf:type, t:'Milk', test_deps)]).

test(a_change_no_write_logged_drops_the_fact_answers) :-
    rdf_global_id(t:milk4, M4),
    drinks_for_tables(_),
    rdf_assert(M4, rdf:type, t:'Milk', test_deps),              % raw, past kb_write
    drinks_for_tables(With),
    rdf_retractall(M4, _, _, test_deps),
    drinks_for_tables(Without),
    assertion(memberchk(M4, With)),
    assertion(\+ memberchk(M4, Without)).

test(a_write_too_long_to_list_drops_the_fact_answers) :-
    rdf_global_id(t:milk5, M5),
    drinks_for_tables(_),
    numlist(1, 2100, Ns),
    findall(a(t:book, t:colour, literal(N), test_deps), member(N, Ns), Colours),
    w([a(t:milk5, rdf:type, t:'Milk', test_deps)|Colours]),
    drinks_for_tables(With),
    assertion(memberchk(M5, With)),
    w([d(t:milk5, rdf:type, t:'Milk', test_deps), d(t:book, t:colour, _, test_deps)]).

test(refused_write_leaves_no_answer_behind) :-
    rdf_global_id(t:milk6, M6),
    drinks_for_tables(_),
    catch(w([a(t:milk6, rdf:type, t:'Milk', test_deps)],
                   ( drinks_for_tables(Inside),                  % the check sees the write
                     assertion(memberchk(M6, Inside)),
                     throw(refused) )),
          refused, true),
    drinks_for_tables(After),
    assertion(\+ memberchk(M6, After)).

test(names_move_with_types_and_labels_only) :-
    names_version(V0),
    w([a(t:book, t:isOn, t:shelf1, test_deps)]),
    names_version(V1),
    w([a(t:book, rdfs:label, literal("novel"), test_deps)]),
    names_version(V2),
    assertion(V1 == V0),
    assertion(V2 \== V1).

:- end_tests(kb_deps).
