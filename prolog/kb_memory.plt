:- use_module(kb_memory).
:- use_module(kb_store).
:- use_module(library(semweb/rdf_db)).
:- use_module(library(lists)).

/** <test> kb_memory: placements written, closed, ranked, asked about, compacted

fixtures/home_layout.ttl: hw:mug1 isOn hw:table1 (the fixture's now place), a
cabinet, a shelf. Each test writes through memory_write_ops/3 and kb_write/1
(no data directory is open: the journal is not written), and the memory graph
is dropped after each.
*/

:- begin_tests(kb_memory,
               [ setup(kb_load_file('fixtures/home_layout.ttl', test_memory_home, _)),
                 cleanup(( kb_drop_graph(test_memory_home), kb_drop_graph(memory),
                           kb_drop_graph(observations) ))
               ]).

:- rdf_meta
    saw(r, r, +, -),
    said(r, r, +, +, -),
    remember_all(t).

on(P) :- rdf_global_id(home:isOn, P).

saw(O, Place, T, ev(O, P, Place, saw, robot, 1.0, T, none)) :- on(P).
said(O, Place, Who, T, ev(O, P, Place, said, Who, 0.8, T, none)) :- on(P).

remember_all(Evs) :-
    memory_write_ops(Evs, Ops, _),
    kb_write(Ops),
    memory_written(Ops),
    kb_sync.

places(Ps, Places) :- findall(P, member(pl(_, _, _, P, _, _, _, _, _, _, _, _), Ps), Places).
sources(Ps, Ss) :- findall(S, member(pl(_, _, _, _, S, _, _, _, _, _, _, _), Ps), Ss).

reset :- kb_drop_graph(memory), kb_drop_graph(observations),
         rdf_global_id(hw:mug1, M), rdf_global_id(home:isOn, P), rdf_global_id(hw:table1, T),
         ( rdf(M, P, T) -> true ; kb_write([a(M, P, T, test_memory_home)]) ).

test(sighting_keeps_the_old_place, [setup(reset)]) :-
    rdf_global_id(hw:mug1, M), rdf_global_id(hw:shelf1, S), rdf_global_id(hw:table1, T),
    saw(M, S, 100.0, E), remember_all([E]),
    memory_history(M, 10, H),
    places(H, [T, S]), sources(H, [stated, saw]),
    H = [pl(_, _, _, _, _, _, _, none, 100.0, _, _, _)|_],
    rdf_global_id(home:isOn, On),
    assertion(rdf(M, On, S)), assertion(\+ rdf(M, On, T)).

test(where_was, [setup(reset)]) :-
    rdf_global_id(hw:mug1, M), rdf_global_id(hw:shelf1, S), rdf_global_id(hw:cabinet1, C),
    saw(M, S, 100.0, E1), saw(M, C, 200.0, E2), remember_all([E1, E2]),
    memory_at(M, 150.0, At150), places(At150, [S]),
    memory_at(M, 250.0, At250), places(At250, [C]).

test(claim_kept_apart_and_ranked, [setup(reset)]) :-
    rdf_global_id(hw:mug1, M), rdf_global_id(hw:shelf1, S), rdf_global_id(hw:cabinet1, C),
    saw(M, S, 100.0, E1), said(M, C, ana, 160.0, E2), remember_all([E1, E2]),
    memory_beliefs(M, 200.0, Ranked),
    pairs_values(Ranked, Bs), sources(Bs, [saw, said]), places(Bs, [S, C]),
    Ranked = [S1-_, S2-_], assertion(S1 > S2).

test(an_old_sighting_is_refused, [setup(reset), throws(homekb_error(invalid_argument, _))]) :-
    rdf_global_id(hw:mug1, M), rdf_global_id(hw:shelf1, S), rdf_global_id(hw:cabinet1, C),
    saw(M, S, 100.0, E1), remember_all([E1]),
    saw(M, C, 50.0, E2), memory_write_ops([E2], _, _).

test(compaction_folds_runs, [setup(reset)]) :-
    rdf_global_id(hw:mug1, M), rdf_global_id(hw:shelf1, S), rdf_global_id(hw:cabinet1, C),
    findall(E, ( between(1, 10, I), T is I * 10.0, ( I mod 2 =:= 0 -> P = S ; P = C ), saw(M, P, T, E) ), Evs),
    remember_all(Evs),
    memory_compact_ops(75.0, Ops, r(Folded, Summaries)),
    kb_write(Ops), kb_sync,
    assertion(Folded =:= 6), assertion(Summaries =:= 2),
    memory_history(M, 100, H), length(H, N),
    assertion(N =:= 1 + 2 + 4).            % the fixture's place, two summaries, four later

test(an_index_kept_up_to_date_by_each_write_equals_one_read_whole, [setup(reset)]) :-
    % Reads between writes: each write records what it changed, the next read reads
    % only that again (memory_written/1); the index must be what a whole read gives.
    rdf_global_id(hw:mug1, M), rdf_global_id(hw:shelf1, S), rdf_global_id(hw:cabinet1, C),
    rdf_global_id(hw:table1, T),
    forall(between(1, 12, I),
           (   Time is I * 10.0, nth1(K, [S, C, T], P), K =:= I mod 3 + 1,
               ( I mod 4 =:= 0 -> said(M, P, ana, Time, E) ; saw(M, P, Time, E) ),
               remember_all([E]),
               memory_placements(M, _), memory_seen_at(P, none, none, _)
           )),
    memory_placements(M, Indexed),
    kb_memory:index_placements(M, Read0), kb_memory:sort_by_time(Read0, Read),
    assertion(Indexed == Read),
    memory_seen_at(S, none, none, AtShelf),
    kb_memory:index_placements(place(S), Seen0), kb_memory:sort_by_time(Seen0, Seen),
    assertion(AtShelf == Seen).

:- end_tests(kb_memory).
