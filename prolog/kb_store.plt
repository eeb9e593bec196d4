:- use_module(kb_store).
:- use_module(owl_reasoner).
:- use_module(library(semweb/rdf_db)).
:- use_module(library(readutil)).
:- use_module(library(filesex)).

/** <test> kb_store: graphs, prefixes, export, journaled persistence

The persistence unit runs last: kb_close/0 empties the in-memory store.
*/

:- rdf_register_prefix(t, 'https://w3id.org/homekb/test#').

turtle_ab("@prefix : <https://w3id.org/homekb/test#> .\n:a :p :b .\n:a :q \"x\" .\n").
turtle_c("@prefix : <https://w3id.org/homekb/test#> .\n:c :p :d .\n").

graph_count(G, N) :-
    aggregate_all(count, rdf(_, _, _, G), N).

% An RDF load error: a syntax_error, or the module's own invalid_argument.
load_error(error(syntax_error(_), _)).
load_error(homekb_error(invalid_argument, _)).

		 /*******************************
		 *      GRAPHS AND PREFIXES     *
		 *******************************/

:- begin_tests(kb_store_graphs).

test(prefixes_registered, [H, K] == ['https://w3id.org/homekb/ontology#',
                                     'http://knowrob.org/kb/knowrob.owl#']) :-
    rdf_current_prefix(home, H),
    rdf_current_prefix(knowrob, K).
test(kb_prefix_table, Ps == [home, hw, knowrob, skos]) :-
    findall(P, kb_prefix(P, _), Ps0), sort(Ps0, Ps).

test(load_file_counts_triples, [cleanup(kb_drop_graph(test_store))]) :-
    kb_load_file('fixtures/mini.ttl', test_store, N),
    graph_count(test_store, M),
    assertion(N > 100),
    assertion(N == M),
    kb_graph_triples(test_store, K),
    assertion(K == N).
test(load_file_replaces_graph, [cleanup(kb_drop_graph(test_store)), N2 == N1]) :-
    kb_load_file('fixtures/mini.ttl', test_store, N1),
    kb_load_file('fixtures/mini.ttl', test_store, N2).
test(load_file_missing, [throws(error(existence_error(file, 'fixtures/no_such_file.ttl'), _))]) :-
    kb_load_file('fixtures/no_such_file.ttl', test_store, _).
test(load_file_sniffs_format, [ setup(tmp_file(kbsniff, F)),
                                cleanup(( kb_drop_graph(test_sniff),
                                          catch(delete_file(F), _, true) )),
                                N == 2 ]) :-
    % no extension: RDF/XML recognised by its first line
    setup_call_cleanup(open(F, write, Out),
        format(Out, '<?xml version="1.0"?>~n\c
                     <rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#"~n\c
                     \x20        xmlns:t="https://w3id.org/homekb/test#">~n\c
                     \x20 <rdf:Description rdf:about="https://w3id.org/homekb/test#a">~n\c
                     \x20   <t:p rdf:resource="https://w3id.org/homekb/test#b"/>~n\c
                     \x20   <t:q>x</t:q>~n\c
                     \x20 </rdf:Description>~n\c
                     </rdf:RDF>~n', []),
        close(Out)),
    kb_load_file(F, test_sniff, N).

test(load_text, [cleanup(kb_drop_graph(test_text)), N == 2]) :-
    turtle_ab(T),
    kb_load_text(T, turtle, test_text, N),
    rdf(t:a, t:p, t:b, test_text),
    rdf(t:a, t:q, literal(x), test_text).
test(load_text_replaces_graph, [cleanup(kb_drop_graph(test_text))]) :-
    turtle_ab(AB), turtle_c(C),
    kb_load_text(AB, turtle, test_text, 2),
    kb_load_text(C, turtle, test_text, N),
    assertion(N == 1),
    \+ rdf(t:a, _, _, test_text),
    rdf(t:c, t:p, t:d, test_text).
test(load_text_syntax_error_keeps_graph, [cleanup(kb_drop_graph(test_text))]) :-
    turtle_ab(AB),
    kb_load_text(AB, turtle, test_text, 2),
    catch(kb_load_text("@prefix : <https://w3id.org/homekb/test#> .\n:a :p", turtle, test_text, _),
          E, true),
    assertion(load_error(E)),
    graph_count(test_text, N),
    assertion(N == 2).
test(load_file_syntax_error_keeps_graph, [ setup(( tmp_file(kbbroken, F0),
                                                   file_name_extension(F0, ttl, F) )),
                                           cleanup(( kb_drop_graph(test_text),
                                                     catch(delete_file(F), _, true) )) ]) :-
    turtle_ab(AB),
    kb_load_text(AB, turtle, test_text, 2),
    setup_call_cleanup(open(F, write, Out),
                       format(Out, "@prefix : <https://w3id.org/homekb/test#> .~n:z :p :q ;~n:oops", []),
                       close(Out)),
    catch(kb_load_file(F, test_text, _), E, true),
    assertion(load_error(E)),
    graph_count(test_text, N),
    assertion(N == 2).
test(load_text_other_graphs_untouched, [cleanup(( kb_drop_graph(test_text),
                                                  kb_drop_graph(test_text2) ))]) :-
    turtle_ab(AB), turtle_c(C),
    kb_load_text(AB, turtle, test_text, _),
    kb_load_text(C, turtle, test_text2, _),
    graph_count(test_text, N),
    assertion(N == 2).

test(drop_graph, [N == 0]) :-
    turtle_ab(AB),
    kb_load_text(AB, turtle, test_drop, 2),
    kb_drop_graph(test_drop),
    graph_count(test_drop, N),
    \+ rdf(t:a, t:p, t:b),
    kb_graph_triples(test_drop, 0).
test(drop_unknown_graph) :-
    kb_drop_graph(test_never_loaded).
test(graph_triples_enumerates, [cleanup(kb_drop_graph(test_text))]) :-
    turtle_ab(AB),
    kb_load_text(AB, turtle, test_text, _),
    findall(G-N, kb_graph_triples(G, N), GNs),
    assertion(memberchk(test_text-2, GNs)).

test(write_is_all_or_nothing_on_failure, [fail]) :-
    rdf_global_id(t:w1, W1), rdf_global_id(t:p, P), rdf_global_id(t:w2, W2),
    kb_write([a(W1, P, W2, test_write)], fail).
test(write_failure_left_nothing, [N == 0]) :-
    rdf_global_id(t:w1, W1), rdf_global_id(t:p, P), rdf_global_id(t:w2, W2),
    ignore(kb_write([a(W1, P, W2, test_write)], fail)),
    graph_count(test_write, N).
test(write_is_all_or_nothing_on_error, [N == 0]) :-
    rdf_global_id(t:w1, W1), rdf_global_id(t:p, P), rdf_global_id(t:w2, W2),
    catch(kb_write([a(W1, P, W2, test_write)], throw(oops)), oops, true),
    graph_count(test_write, N).
test(write_commits, [cleanup(kb_drop_graph(test_write))]) :-
    rdf_global_id(t:w1, W1), rdf_global_id(t:p, P), rdf_global_id(t:w2, W2),
    rdf_global_id(t:w3, W3),
    kb_write([a(W1, P, W2, test_write), a(W2, P, W3, test_write)]),
    graph_count(test_write, 2).

test(export_and_reload_same_count,
     [ setup(( tmp_file(kbexport, F0), file_name_extension(F0, ttl, F),
               kb_load_file('fixtures/mini.ttl', test_mini, _) )),
       cleanup(( kb_drop_graph(test_mini), kb_drop_graph(test_reload),
                 catch(delete_file(F), _, true) ))
     ]) :-
    rdf_statistics(triples(Total)),
    kb_export_turtle(F, N),
    assertion(N == Total),
    kb_drop_graph(test_mini),
    kb_load_file(F, test_reload, M),
    assertion(M == N),
    rdf(t:milk, t:isOn, t:table1, test_reload),
    read_file_to_string(F, Text, []),
    assertion(sub_string(Text, _, _, _, "owl: <http://www.w3.org/2002/07/owl#>")),
    assertion(sub_string(Text, _, _, _, "home: <https://w3id.org/homekb/ontology#>")).

test(sync_refreshes_tables,
     [ setup(kb_load_file('fixtures/mini.ttl', test_mini, _)),
       cleanup(kb_drop_graph(test_mini)),
       [Before, After] == [false, true] ]) :-
    rdf_global_id(t:thing1, I), rdf_global_id(t:'Cup', C),
    kb_sync,
    ( instance_of(I, C) -> Before = true ; Before = false ),
    rdf_assert(I, rdf:type, C, test_mini),
    kb_sync,
    ( instance_of(I, C) -> After = true ; After = false ).

:- end_tests(kb_store_graphs).

		 /*******************************
		 *          PERSISTENCE         *
		 *******************************/

:- begin_tests(kb_store_persistence,
               [ setup(( tmp_file(kbstore, Dir), nb_setval(kb_store_test_dir, Dir) )),
                 cleanup(( kb_close,
                           nb_getval(kb_store_test_dir, Dir),
                           catch(delete_directory_and_contents(Dir), _, true) ))
               ]).

test_dir(Dir) :- nb_getval(kb_store_test_dir, Dir).

test(open_creates_directory) :-
    test_dir(Dir),
    kb_open(Dir),
    assertion(exists_directory(Dir)),
    assertion(kb_is_open(Dir)).
test(open_same_directory_again) :-
    test_dir(Dir),
    kb_open(Dir),
    kb_open(Dir),
    assertion(kb_is_open(Dir)).
test(open_other_directory_refused, [ setup(tmp_file(kbother, Other)),
                                     cleanup(catch(delete_directory_and_contents(Other), _, true)) ]) :-
    test_dir(Dir),
    kb_open(Dir),
    catch(kb_open(Other), E, true),
    assertion(nonvar(E)),
    assertion(kb_is_open(Dir)).
test(write_survives_close_and_reopen) :-
    test_dir(Dir),
    kb_open(Dir),
    turtle_c(C),
    rdf_global_id(t:s1, S1), rdf_global_id(t:p, P),
    kb_write([a(S1, P, literal(kept), test_persist)]),
    kb_load_text(C, turtle, test_persist_text, 1),
    kb_close,
    assertion(\+ kb_is_open(_)),
    \+ rdf(t:s1, t:p, literal(kept)),              % the in-memory copy is gone
    kb_open(Dir),
    rdf(t:s1, t:p, literal(kept), test_persist),
    rdf(t:c, t:p, t:d, test_persist_text).
test(drop_survives_close_and_reopen) :-
    test_dir(Dir),
    kb_open(Dir),
    kb_drop_graph(test_persist_text),
    kb_close,
    kb_open(Dir),
    \+ rdf(t:c, t:p, t:d),
    rdf(t:s1, t:p, literal(kept), test_persist).
test(failed_write_not_journaled) :-
    test_dir(Dir),
    kb_open(Dir),
    rdf_global_id(t:s2, S2), rdf_global_id(t:p, P),
    catch(kb_write([a(S2, P, literal(lost), test_persist)], throw(oops)), oops, true),
    kb_close,
    kb_open(Dir),
    \+ rdf(t:s2, _, _).
test(close_when_closed) :-
    kb_close,
    kb_close,
    assertion(\+ kb_is_open(_)).

:- end_tests(kb_store_persistence).
