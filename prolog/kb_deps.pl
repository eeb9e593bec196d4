:- module(kb_deps,
          [ kb_rdf/3,                 % ?S, ?P, ?O
            touch_ops/1,              % +Ops
            log_fact_change/1,        % +Ops
            forget_fact_changes/0,
            catch_up_facts/1,         % +Generation
            names_changed/2,          % +Schema, +Ops
            names_version/1           % -Version
          ]).
/** <module> Which tabled answers a write of facts can change

The inference predicates are tabled as `incremental` (owl_reasoner.pl,
owl_rdf.pl), and every triple they read goes through kb_rdf/3, which first
calls the incremental dynamic predicate fact_dep/3 with the same pattern.
SWI-Prolog's incremental tabling records that call: the table depends on
the triples that match the pattern. touch_ops/1 then invalidates, for each
triple a write added or removed, exactly the tables whose patterns match it
(a clause of fact_dep/3 with that triple as head is added and erased; the
tables that called a unifying pattern are marked stale and are computed
again when next asked). A query that read nothing the write changed stays
warm.

Tables are private to each thread, and so is the invalidation: each thread
that reasons (the Python engine's reader, the writer that checks writes)
catches up on the writes committed since it last looked (catch_up_facts/1),
from a short shared log. A thread that missed more than the log holds, or a
write too big to list, or a change of the store that no write logged, drops
all answers about individuals instead, as before this module. A schema
change drops every table (kb_store.pl).

The name index (kb_names.pl) is rebuilt only after a write that can change
names: a type, a label, a graph dropped, or the schema (names_version/1).
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(lists)).

:- dynamic fact_dep/3 as incremental.
fact_dep(_, _, _).

:- dynamic fact_change/3.           % Seq, Generation after it, Keys | all

%   Writes longer than this are not listed: all answers about individuals go.
%   (bench_load's 2,000-fact write took 24 s listed, 10.9 s with this limit.)
max_listed(200).
%   Writes the log remembers; a thread further behind drops its fact answers.
log_length(256).

:- rdf_meta kb_rdf(r, r, o).

%!  kb_rdf(?S, ?P, ?O) is nondet.
%
%   rdf/3, recorded as a dependency of the table being computed (if any).
kb_rdf(S, P, O) :-
    once(fact_dep(S, P, O)),
    rdf(S, P, O).

%!  touch_ops(+Ops) is det.
%
%   Invalidate, in this thread, the tables that read a triple Ops adds or
%   deletes (kb_journal.pl ops). A deletion with an unbound part and a graph
%   drop invalidate every pattern their triples may match.
touch_ops(Ops) :-
    op_keys(Ops, Keys),
    touch_keys(Keys).

touch_keys(all) :- !,
    abolish_fact_tables.
touch_keys(Keys) :-
    maplist(touch_key, Keys).

touch_key(k(S, P, O)) :-
    assertz(fact_dep(S, P, O), Ref),
    erase(Ref).

%   With nominals (owl:oneOf) answers about classes can rest on facts too.
abolish_fact_tables :-
    rdf(_, owl:oneOf, _), !,
    abolish_all_tables.
abolish_fact_tables :-
    abolish_table_subgoals(owl_reasoner:expr_member(_, _)),
    abolish_table_subgoals(owl_reasoner:instance_of(_, _)),
    abolish_table_subgoals(owl_reasoner:holds(_, _, _)),
    abolish_table_subgoals(owl_reasoner:data_value(_, _, _)),
    catch(abolish_table_subgoals(home_knowledge:default_place(_, _, _)), _, true).  % where loaded

%   op_keys(+Ops, -Keys): the triple patterns Ops change, or `all`. A literal
%   is generalised to literal(_): rdf/3 matches literal patterns loosely.
op_keys(Ops, all) :-
    max_listed(Max),
    length(Ops, N), N > Max, !.
op_keys(Ops, Keys) :-
    op_keys_(Ops, Keys0),
    (   Keys0 == all -> Keys = all ; sort(Keys0, Keys) ).

op_keys_([], []).
op_keys_([Op|Ops], Keys) :-
    (   op_key(Op, K)
    ->  Keys = [K|Keys1],
        op_keys_(Ops, Keys1)
    ;   Keys = all
    ).

op_key(a(S, P, O, _), k(S, P, O1)) :- key_object(O, O1).
op_key(d(S, P, O, _), k(S, P, O1)) :- key_object(O, O1).

key_object(O, O1) :-
    (   var(O) -> true
    ;   O = literal(_) -> O1 = literal(_)
    ;   O1 = O
    ).

%!  log_fact_change(+Ops) is det.
%
%   Note a committed write of facts for the other threads, with the store's
%   generation after it; this thread is up to date with it.
log_fact_change(Ops) :-
    op_keys(Ops, Keys),
    with_mutex(kb_deps, log_(Keys, Seq)),
    nb_setval(kb_fact_seq, Seq).

log_(Keys, Seq) :-
    flag(kb_fact_seq, Seq0, Seq0 + 1),
    Seq is Seq0 + 1,
    rdf_generation(G),
    assertz(fact_change(Seq, G, Keys)),
    log_length(Len),
    Old is Seq - Len,
    retractall(fact_change(Old, _, _)).

%!  forget_fact_changes is det.
%
%   Another store: nothing logged about the last one applies.
forget_fact_changes :-
    with_mutex(kb_deps, retractall(fact_change(_, _, _))),
    flag(kb_names_version, V, V + 1).

%!  names_changed(+Schema, +Ops) is det.
%
%   After a committed write: move names_version/1 if the write can change
%   what names what (an entity's kind or label), and note the store's
%   generation it left.
names_changed(Schema, Ops) :-
    (   (   Schema == true
        ;   member(Op, Ops), names_op(Op)
        )
    ->  flag(kb_names_version, V, V + 1)
    ;   true
    ),
    rdf_generation(G),
    flag(kb_written_generation, _, G).

names_op(u(_)).
names_op(a(_, P, _, _)) :- names_predicate(P).
names_op(d(_, P, _, _)) :- names_predicate(P).

names_predicate(P) :- var(P), !.
names_predicate(P) :-
    rdf_equal(P, rdf:type) ; rdf_equal(P, rdfs:label)
    ; rdf_equal(P, skos:prefLabel) ; rdf_equal(P, skos:altLabel).

%!  names_version(-Version) is det.
%
%   Moves with every write that can change names, and with every store; and
%   with every change of the triples that no write made (a raw rdf_assert in
%   a test), since nothing says what those changed.
names_version(V-Raw) :-
    flag(kb_names_version, V, V),
    rdf_generation(G),
    (   flag(kb_written_generation, G, G) -> Raw = none ; Raw = G ).

%!  catch_up_facts(+Generation) is det.
%
%   Bring this thread's tables up to the store's Generation after writes of
%   facts: touch what the logged writes since this thread last looked
%   changed, or drop all answers about individuals when the log cannot say
%   (Generation `none`: it never can).
catch_up_facts(G) :-
    (   nb_current(kb_fact_seq, Seen) -> true ; Seen = none ),
    with_mutex(kb_deps, findall(Seq-Keys, newer_change(Seen, Seq, Keys), Changes)),
    (   Seen \== none,
        exact_changes(Seen, G, Changes)
    ->  forall(member(_-Keys, Changes), touch_keys(Keys))
    ;   abolish_fact_tables
    ),
    flag(kb_fact_seq, Last, Last),
    nb_setval(kb_fact_seq, Last).

newer_change(Seen, Seq, Keys) :-
    fact_change(Seq, _, Keys),
    ( Seen == none -> true ; Seq > Seen ).

%   The log has every write since Seen, none of them `all`, and the last one
%   left the store at G (no change that no write logged came after).
exact_changes(Seen, G, Changes) :-
    flag(kb_fact_seq, Last, Last),
    (   Changes == []
    ->  Last =:= Seen
    ;   Changes = [First-_|_],
        First =:= Seen + 1,
        last(Changes, Last-_),
        \+ memberchk(_-all, Changes)
    ),
    fact_change(Last, G, _).
