:- module(homekb_api,
          [ api/2,                  % +RequestJSON, -ResponseJSON
            api/3,                  % +RequestJSON, -ResponseJSON, -SyncFile
            api_term/4,             % +Method, +ArgsDict, -ResponseJSON, -SyncFile
            api_call/3,             % +Method, +ArgsDict, -Result
            checked_assert/3        % +Triples, +Graph, -Count
          ]).
/** <module> The one door from Python into the knowledge base

Python sends a request as JSON text, {"m": Method, "a": Args}, and gets
JSON text back: {"ok": Result} or {"error": {"code", "message"}}. The
text is parsed here as data, so nothing a user types can become Prolog
code; only the methods listed in method/1 can be reached. A read may
come instead as the method's name and its arguments already built as
the dict that parsing would give (api_term/4: kb/prolog_door.py builds
it through the C interface, which costs less than reading the JSON).

Entities travel as {"iri", "name", "label"}, literals as {"literal",
"datatype", "lang"}, class expressions as the JSON trees that
homekb.lang.manchester produces.
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(http/json)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(error)).
:- use_module(library(time)).
:- use_module(library(assoc)).
:- use_module(kb_store).
:- use_module(kb_deps, [names_version/1]).
:- use_module(kb_journal, [journal_take_appended/1, journal_sync_mode/1, mark_read_only/1]).
:- use_module(owl_rdf).
:- use_module(owl_reasoner).
:- use_module(kb_names).
:- use_module(kb_methods).
:- use_module(consistency).
:- use_module(home_knowledge).
:- use_module(kb_query).
:- use_module(kb_memory).
:- use_module(json_text).

%!  api(+Request, -Response) is det.
%!  api(+Request, -Response, -Sync) is det.
%
%   Sync is `none`, or the journal file this call appended to (sync mode
%   `caller`): the caller fsyncs it before it tells anyone the write is done.
api(Request, Response) :-
    api(Request, Response, _).

api(Request, Response, Sync) :-
    catch(( catch(atom_json_dict(Request, D, [value_string_as(string)]),
                  error(syntax_error(_), _),
                  throw(homekb_error(invalid_argument, "bad request: not valid JSON"))),
            must_be(dict, D),
            atom_string(M, D.m),
            (   get_dict(a, D, Args) -> true ; Args = _{} )
          ),
          E,
          true),
    (   var(E)
    ->  api_term(M, Args, Response, Sync)
    ;   error_dict(E, Out),
        respond(Out, Response, Sync)
    ).

%!  api_term(+Method, +Args, -Response, -Sync) is det.
%
%   As api/3, the request given as its method (its name) and its arguments
%   (a dict, strings as strings, as atom_json_dict/3 reads them).
api_term(Name, Args, Response, Sync) :-
    catch(( atom_string(M, Name), api_call(M, Args, Result), Out = _{ok: Result} ),
          E, error_dict(E, Out)),
    respond(Out, Response, Sync).

%   The answer is a string (an atom per answer would fill the atom table).
respond(Out, Response, Sync) :-
    (   journal_take_appended(Sync) -> true ; Sync = none ),
    (   with_output_to(string(S), json_text(Out))
    ->  Response = S
    ;   with_output_to(string(Response), json_write_dict(current_output, Out, [width(0)]))
    ).



%!  api_call(+Method, +Args, -Result) is det.
api_call(M, Args, Result) :-
    (   method(M)
    ->  true
    ;   throw(homekb_error(invalid_argument, unknown_method(M)))
    ),
    kb_sync,
    (   unbudgeted(M)
    ->  call_method(M, Args, Result)
    ;   budget(M, Args, Seconds, Inferences),
        catch(within_seconds(Seconds,
                             call_with_inference_limit(call_method(M, Args, Result0),
                                                       Inferences, Outcome)),
              time_limit_exceeded,
              throw(homekb_error(resource_exhausted, budget(seconds, Seconds)))),
        (   Outcome == inference_limit_exceeded
        ->  throw(homekb_error(resource_exhausted, budget(inferences, Inferences)))
        ;   Result = Result0
        )
    ).

%   What one request may cost in reasoning: $HOMEKB_QUERY_SECONDS (default 30)
%   and $HOMEKB_QUERY_INFERENCES (default 2,000,000,000), a write more by its
%   size. A request over it is stopped (a write inside it rolls back) and
%   answered resource_exhausted.
%   A write's check grows with its size: it has the budget again for every
%   1,000 triples it carries (the largest write the API takes, 10,000 facts,
%   gets eleven times a query's).
budget(M, Args, Seconds, Inferences) :-
    base_budget(Seconds0, Inferences0),
    write_size(M, Args, N),
    Scale is 1 + N / 1000,
    Seconds is Seconds0 * Scale,
    Inferences is round(Inferences0 * Scale).

write_size(M, Args, N) :-
    memberchk(M-Key, [assert_triples-triples, retract_triples-triples, tell-statements, remember-events]),
    get_dict(Key, Args, L), is_list(L), !,
    length(L, N).
write_size(_, _, 0).

%   The environment is read once, at the first request (a getenv costs as
%   much as a simple question's reasoning).
:- dynamic base_budget_read/2.
base_budget(S, I) :-
    base_budget_read(S, I), !.
base_budget(S, I) :-
    env_number('HOMEKB_QUERY_SECONDS', 30, S),
    env_number('HOMEKB_QUERY_INFERENCES', 2_000_000_000, I),
    assertz(base_budget_read(S, I)).

%   within_seconds(+Seconds, :Goal): call_with_time_limit/2 (Goal called as
%   by once/1, so the alarm is gone when it returns) with the thread's
%   own alarm, made once and installed for each request (making and removing
%   an alarm per request cost three times as much); a request inside a
%   request (none today) gets an alarm of its own.
within_seconds(Seconds, Goal) :-
    (   nb_current(homekb_budget_alarm, Id-free)
    ->  setup_call_cleanup(( nb_setval(homekb_budget_alarm, Id-busy),
                             install_alarm(Id, Seconds) ),
                           once(Goal),
                           ( uninstall_alarm(Id), nb_setval(homekb_budget_alarm, Id-free) ))
    ;   nb_current(homekb_budget_alarm, _-busy)
    ->  call_with_time_limit(Seconds, Goal)
    ;   alarm(Seconds, throw(time_limit_exceeded), Id, [install(false), remove(false)]),
        nb_setval(homekb_budget_alarm, Id-free),
        within_seconds(Seconds, Goal)
    ).

env_number(Var, Default, N) :-
    (   getenv(Var, Text), catch(atom_number(Text, N0), _, fail), number(N0), N0 > 0
    ->  N = N0
    ;   N = Default
    ).

%   Store maintenance runs as long as the data takes (a large import, a snapshot).
unbudgeted(M) :- memberchk(M, [open, close, load_file, load_text, compact, repair, mark_read_only, sync, methods]).

method(M) :- clause(call_method(M, _, _), _), atom(M), !.

error_dict(homekb_error(Code, Detail), _{error: _{code: Code, message: Msg}}) :- !,
    (   kb_query_error_message(Detail, Msg0) -> Msg = Msg0 ; error_message(Detail, Msg) ).
error_dict(error(type_error(T, V), _), _{error: _{code: invalid_argument, message: Msg}}) :- !,
    shown(V, Shown),
    format(string(Msg), "expected ~w, got ~w", [T, Shown]).
error_dict(error(existence_error(key, K, _), _), _{error: _{code: invalid_argument, message: Msg}}) :- !,
    format(string(Msg), "missing argument '~w'", [K]).
error_dict(error(existence_error(file, F), _), _{error: _{code: not_found, message: Msg}}) :- !,
    format(string(Msg), "no such file: ~w", [F]).
error_dict(error(syntax_error(S), Ctx), _{error: _{code: invalid_argument, message: Msg}}) :- !,
    (   Ctx = stream(_, Line, LinePos, _)
    ->  format(string(Msg), "syntax error in RDF input at line ~w, column ~w: ~w", [Line, LinePos, S])
    ;   Ctx = file(F, Line, LinePos, _)
    ->  format(string(Msg), "syntax error in ~w at line ~w, column ~w: ~w", [F, Line, LinePos, S])
    ;   format(string(Msg), "syntax error: ~w", [S])
    ).
error_dict(E, _{error: _{code: internal, message: Msg}}) :-
    kb_message_text(E, Msg).

%   shown(+Value, -Text): a value a client sent, as it sent it: JSON for what
%   came as JSON (a dict's tag is a variable, whose name would differ per call),
%   else as Prolog writes it quoted.
shown(V, S) :-
    ( is_dict(V) ; is_list(V) ),
    with_output_to(string(S), json_text(V)), !.
shown(V, S) :-
    format(string(S), "~q", [V]).

		 /*******************************
		 *           METHODS            *
		 *******************************/

% DL queries
call_method(instances, A, R) :-
    expr_arg(A, E), direct_arg(A, D),
    expr_instances(E, D, Is), entities(Is, R).
call_method(subclasses, A, R) :-
    expr_arg(A, E), direct_arg(A, D),
    expr_subclasses(E, D, Cs), entities(Cs, R).
call_method(superclasses, A, R) :-
    expr_arg(A, E), direct_arg(A, D),
    expr_superclasses(E, D, Cs), entities(Cs, R).
call_method(equivalents, A, R) :-
    expr_arg(A, E), direct_arg(A, D),
    get_equivalent_classes_of_class_expression(E, D, Cs), entities(Cs, R).
% One page of a DL query's answer, in IRI order, and how many there are in
% all: a large answer costs its page, not all of it, in JSON and in Python;
% `labels: false` leaves the labels out (the name stays).
call_method(dl_page, A, R) :-
    text_arg(A, kind, K), expr_arg(A, E), direct_arg(A, D),
    page_args(A, Offset, Limit),
    (   get_dict(labels, A, L) -> must_be(boolean, L) ; L = true ),
    dl_answer(K, E, D, All),
    length(All, Total),
    page(All, Offset, Limit, Page),
    (   L == true -> entities(Page, Es) ; maplist(entity_name, Page, Es) ),
    R = _{total: Total, offset: Offset, results: Es}.

% Table 2.1
call_method(get_all_classes_of_individual, A, R) :-
    ref_arg(A, individual, individual, I),
    get_all_classes_of_individual(I, Cs), entities(Cs, R).
call_method(get_data_prop_values_of_indiv, A, R) :-
    ref_arg(A, individual, individual, I), ref_arg(A, property, data_property, P),
    get_data_prop_values_of_indiv(I, P, Vs), values(Vs, R).
call_method(get_equivalent_classes_of_class_expression, A, R) :-
    call_method(equivalents, A, R).
call_method(get_first_type_of_individual, A, R) :-
    ref_arg(A, individual, individual, I), direct_arg(A, D),
    (   get_first_type_of_individual(I, D, C) -> entity(C, R) ; R = null ).
call_method(get_individuals_of_class, A, R) :-
    ref_arg(A, class, class, C), direct_arg(A, D),
    get_individuals_of_class(C, D, Is), entities(Is, R).
call_method(get_instances_of_class_expression, A, R) :-
    call_method(instances, A, R).
call_method(get_object_property_of_individual, A, R) :-
    ref_arg(A, individual, individual, I), ref_arg(A, property, object_property, P),
    get_object_property_of_individual(I, P, Os), entities(Os, R).
call_method(get_prop_values_of_indiv, A, R) :-
    ref_arg(A, individual, individual, I), ref_arg(A, property, any_property, P),
    get_prop_values_of_indiv(I, P, Vs), values(Vs, R).
call_method(get_super_classes_of_class_expression, A, R) :-
    call_method(superclasses, A, R).
call_method(get_sub_classes_of_class_expression, A, R) :-
    call_method(subclasses, A, R).
call_method(individual_belongs_to_class, A, R) :-
    ref_arg(A, individual, individual, I), ref_arg(A, class, class, C),
    bool(individual_belongs_to_class(I, C), R).

% Table 2.2
call_method(check_exists_class, A, R) :- exists_arg(A, class, R).
call_method(check_individual_exists, A, R) :- exists_arg(A, individual, R).
call_method(contains_an_individual, A, R) :- exists_arg(A, individual, R).
call_method(contains_a_data_property, A, R) :- exists_arg(A, data_property, R).
call_method(contains_an_object_property, A, R) :- exists_arg(A, object_property, R).
call_method(contains_a_data_type, A, R) :- exists_arg(A, datatype, R).
call_method(entity_exists, A, R) :- exists_arg(A, any, R).
call_method(get_classes_name, _, R) :-
    get_classes_name(Cs), entities(Cs, R).
call_method(get_individuals_name, _, R) :-
    get_individuals_name(Is), entities(Is, R).
call_method(get_first_instance_of_class, A, R) :-
    ref_arg(A, class, class, C),
    (   get_first_instance_of_class(C, I) -> entity(I, R) ; R = null ).
call_method(get_immediate_super_class_of, A, R) :-
    ref_arg(A, class, class, C),
    (   get_immediate_super_class_of(C, D) -> entity(D, R) ; R = null ).
call_method(get_super_classes_of_class, A, R) :-
    ref_arg(A, class, class, C), direct_arg(A, D),
    get_super_classes_of_class(C, D, Cs), entities(Cs, R).
call_method(get_name_of_class_as_ontology, A, R) :-
    ref_arg(A, class, class, C), iri_local_name(C, L), atom_string(L, R).
call_method(get_one_class, A, R) :- one_arg(A, class, R).
call_method(get_one_individual, A, R) :- one_arg(A, individual, R).
call_method(get_one_data_property, A, R) :- one_arg(A, data_property, R).
call_method(get_one_object_property, A, R) :- one_arg(A, object_property, R).
call_method(get_one_data_type, A, R) :- one_arg(A, datatype, R).
call_method(get_owl_datatype, A, R) :- one_arg(A, datatype, R).
call_method(get_range_of_data_property, A, R) :-
    ref_arg(A, property, data_property, P),
    get_range_of_data_property(P, Rs), entities(Rs, R).
call_method(get_owl_literal_of_datatype, A, R) :-
    text_arg(A, value, V), ref_arg(A, datatype, datatype, DT),
    get_owl_literal_of_datatype(V, DT, L), value(L, R).

% Home knowledge
call_method(default_locations, A, R) :-
    % an individual's usual places; a class's where no individual is meant ("where do
    % mugs go?" in a house with no mug: home_knowledge:class_default_location/3)
    (   catch(ref_arg(A, object, individual, O), homekb_error(not_found, _), fail)
    ->  Usual = default_location(O)
    ;   ref_arg(A, object, class, O), Usual = class_default_location(O)
    ),
    findall(_{place: PE, room: RE, because: FE},
            ( call(Usual, P, F),
              entity(P, PE),
              ( room_of(P, Rm) -> entity(Rm, RE) ; RE = null ),
              filler_text(F, FE) ),
            R).
call_method(room_of, A, R) :-
    ref_arg(A, thing, individual, T),
    ( room_of(T, Rm) -> entity(Rm, R) ; R = null ).
call_method(known_locations, A, R) :-
    ref_arg(A, object, individual, O),
    findall(_{place: PE, property: PrE},
            ( known_location(O, P, Pr), entity(P, PE), entity(Pr, PrE) ), R).


% Memory (kb_memory.pl): where things were, when, and who said so
call_method(remember, A, R) :-
    (   get_dict(events, A, L), is_list(L) -> true
    ;   throw(error(existence_error(key, events, A), _))
    ),
    length(L, Len),
    (   Len =< 10000 -> true
    ;   format(string(Msg), "at most 10,000 memory events a write, not ~D", [Len]),
        throw(homekb_error(invalid_argument, Msg))
    ),
    get_time(Now),
    foldl(json_event(Now), L, Evs, 1, _),
    memory_write_ops(Evs, Ops, NowTs),
    maplist(now_triple_fits, NowTs),
    (   Ops == [] -> true
    ;   setup_call_cleanup(nb_setval(kb_memory_write, true), kb_write(Ops),
                           nb_setval(kb_memory_write, false)),
        memory_written(Ops), kb_sync
    ),
    length(NowTs, Moved),
    R = _{recorded: Len, moved: Moved}.
call_method(beliefs, A, R) :-
    ref_arg(A, object, individual, O), time_arg(A, now, Now),
    memory_beliefs(O, Now, Ranked),
    placement_table(Ranked, R).
call_method(where_was, A, R) :-
    ref_arg(A, object, individual, O),
    (   get_dict(at, A, T0), number(T0) -> T = T0
    ;   throw(error(type_error(time, A.get(at, null)), at))
    ),
    memory_at(O, T, Ps), placements_table(Ps, R).
call_method(last_seen, A, R) :-
    ref_arg(A, object, individual, O),
    memory_last_seen(O, Ps), placements_table(Ps, R).
call_method(seen_at, A, R) :-
    ref_arg(A, place, individual, P),
    opt_time_arg(A, since, From), opt_time_arg(A, until, To),
    memory_seen_at(P, From, To, Ps), placements_table(Ps, R).
call_method(history, A, R) :-
    ref_arg(A, object, individual, O),
    (   get_dict(limit, A, Lim) -> true ; Lim = 100 ),
    (   integer(Lim), between(1, 100000, Lim) -> true
    ;   format(string(Msg), "limit must be a whole number from 1 to 100000, not ~q", [Lim]),
        throw(homekb_error(invalid_argument, Msg))
    ),
    memory_history(O, Lim, Ps), placements_table(Ps, R).
call_method(compact_history, A, R) :-
    (   get_dict(before, A, B), number(B) -> true
    ;   throw(error(type_error(time, A.get(before, null)), before))
    ),
    memory_compact_ops(B, Ops, r(Folded, Summaries)),
    (   Ops == [] -> true ; kb_write(Ops) ),      % kb_write sees memory touched: all keys rebuilt
    R = _{folded: Folded, summaries: Summaries}.

call_method(facts, A, R) :-
    (   get_dict(things, A, L), is_list(L) -> true
    ;   throw(error(existence_error(key, things, A), _))
    ),
    maplist([J, I]>>(json_ref(J, Ref), resolve_ref(any, Ref, I)), L, Is),
    maplist(thing_facts, Is, R).

% Names and labels
call_method(resolve, A, R) :-
    text_arg(A, name, N),
    (   get_dict(kind, A, K0) -> atom_string(K, K0) ; K = any ),
    resolve_name(K, N, I), entity(I, R).
call_method(candidates, A, R) :-
    text_arg(A, name, N),
    (   get_dict(kind, A, K0) -> atom_string(K, K0) ; K = any ),
    name_candidates(K, N, Is), entities(Is, R).
call_method(lexicon, _, R) :-
    findall(_{key: K, iri: I, kind: Kind}, lexicon_entry(K, I, Kind), R).
call_method(annotation_values, A, R) :-
    % Every (named subject, literal) of one property given by IRI: concept learning
    % reads the classes' home:wordnetSense annotations with it.
    text_arg(A, property, P),
    findall(_{subject: SJ, value: VJ},
            ( rdf(S, P, literal(L)), atom(S), \+ rdf_is_bnode(S),
              entity(S, SJ), literal_dict(L, VJ) ),
            R0),
    list_to_set(R0, R).
call_method(describe, A, R) :-
    ref_arg(A, name, any, I), describe(I, R).

% Store
call_method(load_file, A, R) :-
    text_arg(A, path, F), text_arg(A, graph, G),
    kb_load_file(F, G, N), R = _{graph: G, triples: N}.
call_method(load_text, A, R) :-
    text_arg(A, text, T), text_arg(A, format, Fmt), text_arg(A, graph, G),
    kb_load_text(T, Fmt, G, N), R = _{graph: G, triples: N}.
call_method(drop_graph, A, R) :-
    text_arg(A, graph, G), kb_drop_graph(G), R = true.
call_method(graphs, _, R) :-            % by name: the store's own order is its hash table's
    findall(G-N, kb_graph_triples(G, N), Pairs0),
    msort(Pairs0, Pairs),
    findall(_{graph: G, triples: N}, member(G-N, Pairs), R).
call_method(stats, _, R) :-
    rdf_statistics(triples(N)),
    findall(G, rdf_graph(G), Gs), length(Gs, NG),
    (   kb_is_open(Dir) -> true ; Dir = null ),
    R = _{triples: N, graphs: NG, data_dir: Dir}.
call_method(export, A, R) :-
    text_arg(A, path, F), kb_export_turtle(F, N), R = _{path: F, triples: N}.
call_method(check, _, R) :-
    kb_violations(Vs), maplist(violation_dict, Vs, R).
call_method(assert_triples, A, R) :-
    triples_arg(A, Ts), text_arg(A, graph, G),
    checked_assert(Ts, G, N), R = _{asserted: N}.
call_method(retract_triples, A, R) :-
    triples_arg(A, Ts),
    (   get_dict(graph, A, G0) -> atom_string(G, G0) ; true ),
    findall(d(S, P, O, G), member(t(S, P, O), Ts), Ops),
    guarded_write(Ts, Ops),
    length(Ts, N), R = _{retracted: N}.
call_method(query, A, R) :-
    query_goals_arg(A, goals, Gs),
    (   get_dict(limit, A, L) -> true ; L = 1000 ),
    (   integer(L), between(0, 100000, L) -> true
    ;   throw(homekb_error(invalid_argument, query_limit(L)))
    ),
    kb_query(Gs, L, Vars, Rows, Truncated),
    maplist([Row, Vs]>>maplist(query_value, Row, Vs), Rows, RowsJ),
    R = _{vars: Vars, rows: RowsJ, truncated: Truncated}.
call_method(tell, A, R) :-
    query_goals_arg(A, statements, Gs),
    kb_tell_triples(Gs, Ts),
    (   get_dict(graph, A, G0) -> atom_string(G, G0) ; G = observations ),
    checked_assert(Ts, G, N),
    R = _{asserted: N}.
call_method(sync, _, true).
call_method(methods, _, R) :-
    % The methods reachable through api/2: Python checks them against its declaration
    % of the knowledge API (server/homekb/api/protocol.py).
    findall(M, ( clause(call_method(M, _, _), _), atom(M) ), Ms),
    sort(Ms, R).
call_method(open, A, R) :-
    text_arg(A, dir, D),
    (   get_dict(sync, A, "caller") -> journal_sync_mode(caller) ; journal_sync_mode(self) ),
    kb_open(D, R).
call_method(repair, _, R) :-
    kb_repair(R).
call_method(compact, _, true) :-
    kb_compact.
call_method(mark_read_only, A, true) :-
    text_arg(A, why, W),
    (   kb_is_open(_) -> mark_read_only(W) ; true ).
call_method(close, _, true) :-
    kb_close.

%   now_triple_fits(+t(O, P, X)): memory's now triple adds no type: the place
%   already is of every range of P (and its superproperties), the object of every
%   domain. So it can make no class-based violation (the now triples of an
%   object are replaced, not added to, so no functional one either), and the
%   write is checked without the whole focused consistency check it would cost.
now_triple_fits(t(O, P, X)) :-
    forall(( subproperty_of(P, Q), rdf(Q, rdfs:range, R), atom(R), \+ rdf_is_bnode(R) ),
           fits(X, R, O, P, "place")),
    forall(( subproperty_of(P, Q), rdf(Q, rdfs:domain, D), atom(D), \+ rdf_is_bnode(D) ),
           fits(O, D, O, P, "object")).

fits(I, C, O, P, What) :-
    (   instance_of(I, C)
    ->  true
    ;   label_of(I, IL), label_of(C, CL), label_of(O, OL), iri_local_name(P, PL),
        format(string(Msg), "the change would make the KB inconsistent: the ~w of '~w' ~w must be a ~w, and '~w' is not",
               [What, OL, PL, CL, IL]),
        throw(homekb_error(failed_precondition, Msg))
    ).

%!  checked_assert(+Triples, +Graph, -Count) is det.
%
%   Add the t(S, P, O) Triples to Graph as one journaled, validated,
%   all-or-nothing change (assert_triples, tell, and the REPL's tell/1).
checked_assert(Ts, G, N) :-
    forall(member(t(_, P, O), Ts), resource_object(P, O)),
    findall(a(S, P, O, G), member(t(S, P, O), Ts), Ops),
    guarded_write(Ts, Ops),
    length(Ts, N).

%   resource_object(+P, +O): a literal where P takes a class, property or
%   individual (rdf:type, rdfs:subClassOf, an object property, ...) would leave
%   a store the reasoner cannot read (every query then fails on the literal), so
%   it is refused before anything is written.
resource_object(P, literal(_)) :-
    (   takes_resource(P) ; rdf(P, rdf:type, owl:'ObjectProperty') ),
    !,
    rdf_global_id(Q, P),
    format(string(M), "~w takes a class, property or individual, not a literal", [Q]),
    throw(homekb_error(invalid_argument, M)).
resource_object(_, _).

%   A write that keeps the KB consistent: if the change adds violations,
%   it is rolled back and the error names them. A change to the schema (a
%   class or property axiom) can make any stored fact wrong, so it is checked
%   against the whole KB; a change to facts only about the entities it touches.
guarded_write(Ts, Ops) :-
    focus(Ts, Focus),
    violations(Focus, Before),
    catch(kb_write(Ops,
                   ( kb_sync,
                     violations(Focus, After),
                     subtract(After, Before, New),
                     (   New == []
                     ->  true
                     ;   throw(homekb_error(failed_precondition, inconsistent(New)))
                     )
                   )),
          E,
          ( kb_sync, throw(E) )),
    kb_sync.

violations(all, Vs) :- !, kb_violations(Vs).
violations(Focus, Vs) :- kb_violations(Focus, Vs).

% The entities a change touches: only violations about them can be new,
% unless it touches the schema (all).
focus(Ts, all) :-
    member(t(S, P, O), Ts),
    kb_schema_triple(S, P, O), !.
focus(Ts, Focus) :-
    findall(E, ( member(t(S, _, O), Ts), ( E = S ; atom(O), E = O ) ), Es),
    sort(Es, Focus).


		 /*******************************
		 *          ARGUMENTS           *
		 *******************************/

%   json_event(+Now, +JSON, -Event, +I0, -I): one event of a remember request
%   (the I-th, for the error), names resolved, values checked.
json_event(Now, J, ev(O, Rel, Place, Src, Ag, C, T, L), I, I1) :-
    I1 is I + 1,
    (   is_dict(J) -> true ; event_error(I, "not an object") ),
    ref_arg(J, object, individual, O),
    (   get_dict(source, J, S0) -> true ; S0 = "saw" ),
    (   text(S0), atom_string(Src, S0), memberchk(Src, [saw, said, imported]) -> true
    ;   event_error(I, "source must be saw, said or imported")
    ),
    (   get_dict(place, J, PJ), PJ \== null -> ref_arg(J, place, individual, Place) ; Place = none ),
    (   get_dict(relation, J, R0), R0 \== null -> true ; R0 = "on" ),
    (   Place == none, Src == saw -> Rel = gone      % not seen where it was: no relation
    ;   text(R0), atom_string(RA, R0), relation_iri(RA, Place, Rel) -> true
    ;   event_error(I, "relation must be on, in or room (with a place), or gone (without one)")
    ),
    (   Place == none, Src \== saw, Rel \== gone
    ->  event_error(I, "a claim without a place must say relation gone")
    ;   true
    ),
    (   get_dict(agent, J, A0), A0 \== null
    ->  (   text(A0), atom_string(Ag, A0), atom_length(Ag, AL), AL =< 200 -> true
        ;   event_error(I, "agent must be a name of at most 200 characters")
        )
    ;   Src == saw -> Ag = robot
    ;   Ag = user
    ),
    (   get_dict(confidence, J, C0), C0 \== null
    ->  (   number(C0), C0 >= 0, C0 =< 1 -> C = C0
        ;   event_error(I, "confidence must be a number from 0 to 1")
        )
    ;   kb_memory_confidence(Src, C)
    ),
    (   get_dict(at, J, T0), T0 \== null
    ->  (   number(T0), T0 >= 0, T0 =< 1.0e11 -> T = T0
        ;   event_error(I, "at must be seconds since the epoch")
        )
    ;   T = Now
    ),
    (   get_dict(label, J, L0), L0 \== null
    ->  (   text(L0), atom_string(L, L0), atom_length(L, LL), LL =< 200 -> true
        ;   event_error(I, "label must be text of at most 200 characters")
        )
    ;   L = none
    ).

event_error(I, Text) :-
    format(string(Msg), "memory event ~w: ~w", [I, Text]),
    throw(homekb_error(invalid_argument, Msg)).

relation_iri(gone, none, gone) :- !.
relation_iri(R, Place, P) :- Place \== none, now_property(R, P).

kb_memory_confidence(saw, 1.0).
kb_memory_confidence(said, 0.8).
kb_memory_confidence(imported, 0.7).

time_arg(A, K, T) :-
    (   get_dict(K, A, T0), number(T0) -> T = T0 ; get_time(T) ).

opt_time_arg(A, K, T) :-
    (   get_dict(K, A, T0), T0 \== null
    ->  ( number(T0) -> T = T0 ; throw(error(type_error(time, T0), K)) )
    ;   T = none
    ).

text_arg(A, K, V) :-
    (   get_dict(K, A, S)
    ->  (   string(S) -> atom_string(V, S)
        ;   atom(S) -> V = S
        ;   throw(error(type_error(text, S), K))
        )
    ;   throw(error(existence_error(key, K, A), _))
    ).

direct_arg(A, D) :-
    (   get_dict(direct, A, D0) -> ( D0 == true -> D = true ; D = false ) ; D = false ).

exists_arg(A, Kind, R) :-
    text_arg(A, name, N),
    name_candidates(Kind, N, Is),
    ( Is == [] -> R = false ; R = true ).

one_arg(A, Kind, R) :-
    text_arg(A, name, N),
    resolve_name(Kind, N, I), entity(I, R).

%   ref_arg(+Args, +Key, +Kind, -IRI): Args.Key is a name (string) or a ref
%   dict ({"name"}, {"prefix","local"}, {"iri"}).
ref_arg(A, K, Kind0, IRI) :-
    (   get_dict(K, A, V) -> true ; throw(error(existence_error(key, K, A), _)) ),
    kind_for(Kind0, Kind),
    json_ref(V, Ref),
    resolve_ref(Kind, Ref, IRI).

kind_for(any_property, property) :- !.
kind_for(K, K).

json_ref(S, name(N)) :- string(S), !, atom_string(N, S).
json_ref(D, Ref) :- is_dict(D), !,
    (   get_dict(iri, D, I) -> atom_string(A, I), Ref = iri(A)
    ;   get_dict(prefix, D, P), get_dict(local, D, L) -> atom_string(PA, P), atom_string(LA, L), Ref = prefixed(PA, LA)
    ;   get_dict(name, D, N) -> atom_string(NA, N), Ref = name(NA)
    ;   throw(error(type_error(reference, D), _))
    ).
json_ref(V, _) :- throw(error(type_error(reference, V), _)).

expr_arg(A, E) :-
    (   get_dict(expr, A, J) -> true ; throw(error(existence_error(key, expr, A), _)) ),
    json_expr(J, E).

%!  json_expr(+JSON, -Expr) is det.
%
%   A class expression tree from homekb.lang.manchester, names resolved.
json_expr(J, E) :-
    (   is_dict(J), get_dict(op, J, Op0) -> atom_string(Op, Op0)
    ;   throw(error(type_error(class_expression, J), _))
    ),
    json_expr(Op, J, E).

json_expr(class, J, class(C)) :- !, class_ref(J.ref, C).
json_expr(and, J, and(Es)) :- !, maplist(json_expr, J.args, Es).
json_expr(or, J, or(Es)) :- !, maplist(json_expr, J.args, Es).
json_expr(not, J, not(E)) :- !, json_expr(J.arg, E).
json_expr(some, J, some(P, E)) :- !, json_prop(J.prop, P), json_expr(J.filler, E).
json_expr(only, J, only(P, E)) :- !, json_prop(J.prop, P), json_expr(J.filler, E).
json_expr(value, J, value(P, V)) :- !, json_prop(J.prop, P), json_value(J.value, V).
json_expr(oneof, J, oneof(Is)) :- !,
    maplist([R, I]>>(json_ref(R, Ref), resolve_ref(individual, Ref, I)), J.items, Is).
json_expr(Op, J, E) :-
    memberchk(Op, [min, max, exactly]), !,
    N = J.n, must_be(nonneg, N),
    json_prop(J.prop, P),
    (   J.filler == null -> rdf_equal(owl:'Thing', T), F = class(T) ; json_expr(J.filler, F) ),
    E =.. [Op, N, P, F].
json_expr(Op, _, _) :-
    throw(homekb_error(invalid_argument, unknown_operator(Op))).

class_ref(J, C) :-
    json_ref(J, Ref),
    (   Ref = name(N), builtin_class(N, C0)
    ->  C = C0
    ;   catch(resolve_ref(class, Ref, C), homekb_error(not_found, _), fail)
    ->  true
    ;   catch(resolve_ref(datatype, Ref, C), homekb_error(not_found, _), fail)
    ->  true
    ;   resolve_ref(class, Ref, C)
    ).

builtin_class(N, C) :-
    downcase_atom(N, L),
    (   L == thing -> rdf_equal(owl:'Thing', C)
    ;   L == nothing -> rdf_equal(owl:'Nothing', C)
    ).

json_prop(J, P) :-
    json_ref(J.ref, Ref),
    resolve_ref(property, Ref, P0),
    (   J.inverse == true -> P = inverse(P0) ; P = P0 ).

json_value(J, literal(L)) :-
    get_dict(literal, J, Lit), !,
    json_literal(Lit, L).
json_value(J, I) :-
    get_dict(ref, J, R), !,
    json_ref(R, Ref),
    resolve_ref(individual, Ref, I).
json_value(J, _) :-
    throw(error(type_error(value, J), _)).

json_literal(Lit, L) :-
    atom_string(Lex, Lit.value),
    (   get_dict(lang, Lit, Lang), Lang \== null
    ->  atom_string(LangA, Lang), L = lang(LangA, Lex)
    ;   get_dict(datatype, Lit, DT0), DT0 \== null
    ->  datatype_iri(DT0, DT), L = type(DT, Lex)
    ;   L = Lex
    ).

datatype_iri(S, DT) :-
    atom_string(A, S),
    (   sub_atom(A, B, _, After, ':'),
        sub_atom(A, 0, B, _, P),
        rdf_current_prefix(P, _),
        sub_atom(A, _, After, 0, Local)
    ->  rdf_global_id(P:Local, DT)
    ;   DT = A
    ).

%   query_goals_arg(+Args, +Key, -Goals): Args.Key, a list of
%   {"pred", "args"} dicts, as kb_query.pl's g(Pred, Args) data. The
%   predicate name is looked up there, never called; a query of more than
%   64 goals or 16 arguments a goal is refused.
query_goals_arg(A, K, Gs) :-
    (   get_dict(K, A, L) -> true ; throw(error(existence_error(key, K, A), _)) ),
    (   is_list(L) -> true ; throw(error(type_error(list, L), K)) ),
    length(L, N),
    (   N =< 64 -> true ; throw(homekb_error(invalid_argument, query_too_big(goals, N, 64))) ),
    maplist(json_goal, L, Gs).

json_goal(J, g(P, Args)) :-
    (   is_dict(J), get_dict(pred, J, P0), text(P0), get_dict(args, J, As), is_list(As)
    ->  true
    ;   throw(error(type_error(goal, J), _))
    ),
    atom_string(P, P0),
    length(As, NA),
    (   NA =< 16 -> true ; throw(homekb_error(invalid_argument, query_too_big(arguments, NA, 16))) ),
    maplist(json_term, As, Args).
text(X) :- ( string(X) ; atom(X) ), !.

json_term(J, T) :-
    (   is_dict(J), dict_pairs(J, _, Ps), json_term_(Ps, T0)
    ->  T = T0
    ;   throw(error(type_error(query_term, J), _))
    ).

json_term_([var-V], var(A)) :- short(V), atom_string(A, V).
json_term_([name-V], name(A)) :- short(V), atom_string(A, V).
json_term_([iri-V], iri(A)) :- short(V), atom_string(A, V).
json_term_([literal-V], literal(L)) :- is_dict(V), get_dict(value, V, X), short(X), json_literal(V, L).
json_term_([local-L, prefix-P], prefixed(PA, LA)) :- short(P), short(L), atom_string(PA, P), atom_string(LA, L).

% A term's text: a string of at most 4096 characters (a name, an IRI, a lexical form).
short(X) :- text(X), string_length(X, N), N =< 4096.

query_value(V, J) :-
    (   V = literal(L)
    ->  literal_dict(L, D),
        J = _{literal: _{value: D.literal, datatype: D.datatype, lang: D.lang}}
    ;   entity(V, J)
    ).

triples_arg(A, Ts) :-
    (   get_dict(triples, A, L), is_list(L) -> true
    ;   throw(error(existence_error(key, triples, A), _))
    ),
    maplist(json_triple, L, Ts).

json_triple(J, t(S, P, O)) :-
    json_ref(J.s, SR), resolve_or_new(SR, S),
    json_ref(J.p, PR), triple_property(PR, P),
    (   get_dict(literal, J.o, _)
    ->  json_value(J.o, O)
    ;   json_ref(J.o, OR), resolve_object(P, OR, O)
    ).

% A property given by IRI or prefixed name is taken as written (rdf:type,
% rdfs:label, ... are not declared in the ontology); names are resolved.
triple_property(iri(P), P) :- !.
triple_property(prefixed(Pf, L), P) :- !,
    (   catch(rdf_global_id(Pf:L, P), _, fail), atom(P) -> true
    ;   format(atom(T), '~w:~w', [Pf, L]),
        throw(homekb_error(not_found, unknown_prefix(Pf, T)))
    ).
triple_property(Ref, P) :- resolve_ref(property, Ref, P).

% Subjects may be new individuals, given by IRI or prefixed name.
resolve_or_new(iri(I), I) :- !.
resolve_or_new(prefixed(P, L), I) :- !, triple_property(prefixed(P, L), I).
resolve_or_new(Ref, I) :-
    (   catch(resolve_ref(individual, Ref, I0), homekb_error(not_found, _), fail)
    ->  I = I0
    ;   resolve_ref(any, Ref, I)
    ).

% An object given by IRI or prefixed name is taken as written; a name is
% resolved as a class where the property expects one, else preferably as
% an individual; plain text for a data property is a literal.
resolve_object(_, iri(O), O) :- !.
resolve_object(_, prefixed(Pf, L), O) :- !, triple_property(prefixed(Pf, L), O).
resolve_object(P, name(Text), literal(Text)) :-
    data_property(P), !.                 % a plain value of a data property
resolve_object(P, Ref, O) :-
    class_valued(P), !,
    resolve_ref(class, Ref, O).
resolve_object(_, Ref, O) :-
    resolve_or_new(Ref, O).

class_valued(P) :- rdf_equal(P, rdf:type).
class_valued(P) :- rdf_equal(P, rdfs:subClassOf).
class_valued(P) :- rdf_equal(P, owl:equivalentClass).
class_valued(P) :- rdf_equal(P, owl:disjointWith).

		 /*******************************
		 *            RESULTS           *
		 *******************************/

entities(Is, R) :- maplist(entity, Is, R).

entity_name(I, _{iri: IS, name: N, label: ""}) :-
    atom_string(I, IS),
    iri_local_name(I, N0), text(N0, N).

dl_answer(instances, E, D, Is) :- !, expr_instances(E, D, Is).
dl_answer(subclasses, E, D, Cs) :- !, expr_subclasses(E, D, Cs).
dl_answer(superclasses, E, D, Cs) :- !, expr_superclasses(E, D, Cs).
dl_answer(equivalents, E, D, Cs) :- !, get_equivalent_classes_of_class_expression(E, D, Cs).
dl_answer(K, _, _, _) :-
    format(string(Msg), "kind must be instances, subclasses, superclasses or equivalents, not ~q", [K]),
    throw(homekb_error(invalid_argument, Msg)).

%   page_args(+Args, -Offset, -Limit): offset (default 0) and limit (default
%   all: inf), whole numbers, the limit 1 to 100,000.
page_args(A, Offset, Limit) :-
    (   get_dict(offset, A, Offset) -> true ; Offset = 0 ),
    (   integer(Offset), Offset >= 0 -> true
    ;   format(string(M1), "offset must be a whole number from 0, not ~q", [Offset]),
        throw(homekb_error(invalid_argument, M1))
    ),
    (   get_dict(limit, A, Limit) -> true ; Limit = inf ),
    (   ( Limit == inf ; integer(Limit), between(1, 100000, Limit) ) -> true
    ;   format(string(M2), "limit must be a whole number from 1 to 100000, not ~q", [Limit]),
        throw(homekb_error(invalid_argument, M2))
    ).

page(All, Offset, Limit, Page) :-
    length(All, N),
    (   Offset >= N
    ->  Page = []
    ;   length(Skip, Offset), append(Skip, Rest, All),
        length(Rest, M), ( Limit == inf -> K = M ; K is min(Limit, M) ),
        length(Page, K), append(Page, _, Rest)
    ).

placements_table(Ps, R) :-
    findall(null-P, member(P, Ps), Scored),
    placement_table(Scored, R).

%   Placements (Score-Placement, Score null outside beliefs) as a table, what
%   kb/knowledge.py reads: each entity once, and a row a placement, [object,
%   relation, place, source, agent, confidence, since, until, last_seen,
%   count, label, score] with object and place as positions in the entities.
%   SWI-Prolog's JSON writer costs microseconds a value: a history of 20 as
%   dicts (placement_dict/3, as Facts carries beliefs) was 7.6 KB and most of
%   the query's time; as a table it has half the values.
placement_table(Scored, _{entities: Es, rows: Rows}) :-
    empty_assoc(A0),
    foldl(placement_row, Scored, Rows, A0-0, A-_),
    assoc_to_values(A, IEs),
    keysort(IEs, Sorted),
    pairs_values(Sorted, Es).

placement_row(S-pl(_, O, Rel, Place, Src, Ag, C, Since, Until, Last, Count, Label),
              [OI, RJ, PI, Src, AJ, C, SJ, UJ, LJ, Count, LbJ, S], T0, T) :-
    entity_position(O, OI, T0, T1),
    ( Place == none -> PI = null, T = T1 ; entity_position(Place, PI, T1, T) ),
    ( Rel == gone -> RJ = gone ; now_property(RJ, Rel) -> true ; RJ = on ),
    maplist(null_none, [Ag, Since, Until, Last, Label], [AJ0, SJ, UJ, LJ, LbJ0]),
    ( AJ0 == null -> AJ = null ; atom_string(AJ0, AJ) ),
    ( LbJ0 == null -> LbJ = null ; atom_string(LbJ0, LbJ) ).

entity_position(I, Pos, A0-N0, A-N) :-
    (   get_assoc(I, A0, Pos-_) -> A = A0, N = N0
    ;   entity_once(I, E), Pos = N0, N is N0 + 1, put_assoc(I, A0, Pos-E, A)
    ).

%   A placement as JSON: the object and place as entities, the relation as
%   on / in / room / gone, times as seconds or null. (An answer names the same
%   object and places many times: each entity is made once per request.)
placement_dict(pl(_, O, Rel, Place, Src, Ag, C, Since, Until, Last, Count, Label), Score,
               _{object: OE, relation: RJ, place: PE, source: Src, agent: AJ, confidence: C,
                 since: SJ, until: UJ, last_seen: LJ, count: Count, label: LbJ, score: Score}) :-
    entity_once(O, OE),
    ( Rel == gone -> RJ = gone ; now_property(RJ, Rel) -> true ; RJ = on ),
    ( Place == none -> PE = null ; entity_once(Place, PE) ),
    maplist(null_none, [Ag, Since, Until, Last, Label], [AJ0, SJ, UJ, LJ, LbJ0]),
    ( AJ0 == null -> AJ = null ; atom_string(AJ0, AJ) ),
    ( LbJ0 == null -> LbJ = null ; atom_string(LbJ0, LbJ) ).

entity_once(I, E) :-                        % once per version of the names and thread
    names_version(V),
    (   nb_current(homekb_entity_memo, V-A) -> true ; empty_assoc(A) ),
    (   get_assoc(I, A, E0) -> E = E0
    ;   entity(I, E),
        put_assoc(I, A, E, A1),
        nb_setval(homekb_entity_memo, V-A1)
    ).

null_none(none, null) :- !.
null_none(X, X).

% facts(+IRI, -Dict): what the dialog needs to know of one thing, in one go
% (each entity made once per store version: a plan asks for the same few).
thing_facts(I, _{iri: I, label: L, name: N, is: Is, room: RoomE, known: Known,
                 defaults: Defaults, colours: Colours, x: X, y: Y,
                 beliefs: Beliefs, elsewhere: Elsewhere}) :-
    entity_once(I, _{iri: _, name: N, label: L}),
    findall(K, ( member(K-Local, [graspable-'GraspableObject', furniture-'Furniture',
                                  room-'Room']),
                 home_iri(Local, C), instance_of(I, C) ), Is),
    (   room_of(I, Rm) -> entity_once(Rm, RoomE) ; RoomE = null ),
    % Known places best belief first (kb_memory.pl's ranking), then any other
    % place the reasoner infers; where else to look, from the history.
    get_time(Now),
    memory_beliefs(I, Now, Ranked),
    findall(P, ( member(_-pl(_, _, _, P, _, _, _, _, _, _, _, _), Ranked), P \== none ), Believed),
    findall(P, known_location(I, P, _), Inferred),
    append(Believed, Inferred, KnownIs0), list_to_set(KnownIs0, KnownIs),
    maplist(entity_once, KnownIs, Known),
    maplist([S-P, D]>>placement_dict(P, S, D), Ranked, Beliefs),
    memory_elsewhere(I, Now, KnownIs, ElseIs), maplist(entity_once, ElseIs, Elsewhere),
    findall(_{place: PE, room: RE},
            ( default_location(I, P, _), entity_once(P, PE),
              ( room_of(P, R) -> entity_once(R, RE) ; RE = null ) ), Defaults),
    home_iri(colour, CP),
    findall(S, ( data_value(I, CP, Lit), literal_text_of(Lit, S) ), Colours),
    position(I, X, Y).

literal_text_of(type(_, V), S) :- !, text(V, S).
literal_text_of(lang(_, V), S) :- !, text(V, S).
literal_text_of(V, S) :- text(V, S).

position(I, X, Y) :-
    (   coord(I, poseX, X0), coord(I, poseY, Y0)
    ->  X = X0, Y = Y0
    ;   coord(I, minX, A), coord(I, minY, B), coord(I, maxX, C), coord(I, maxY, D)
    ->  X is (A + C) / 2, Y is (B + D) / 2
    ;   X = null, Y = null
    ).

coord(I, Local, V) :-
    home_iri(Local, P),
    data_value(I, P, Lit), !,
    ( Lit = type(_, A) -> true ; A = Lit ),
    ( number(A) -> V = A ; atom_number(A, V) ).

filler_text(class(C), E) :- !, entity(C, E).
filler_text(F, _{expression: S}) :- format(string(S), "~q", [F]).


%   Names and labels travel as JSON strings: an atom true, false or null
%   would be written as the JSON constant (a label "true" came back True).
entity(I, _{iri: IS, name: N, label: L}) :-
    atom_string(I, IS),
    iri_local_name(I, N0), text(N0, N),
    label_of(I, L0), text(L0, L).

values(Vs, R) :- maplist(value, Vs, R).

value(literal(L), R) :- !, literal_dict(L, R).
value(I, R) :- entity(I, R).

literal_dict(type(T, V), _{literal: S, datatype: TS, lang: null}) :- !, text(V, S), text(T, TS).
literal_dict(lang(L, V), _{literal: S, datatype: null, lang: LS}) :- !, text(V, S), text(L, LS).
literal_dict(V, _{literal: S, datatype: null, lang: null}) :- text(V, S).

text(V, S) :- ( string(V) -> S = V ; format(string(S), '~w', [V]) ).

bool(G, R) :- ( call(G) -> R = true ; R = false ).

violation_dict(violation(Rule, Msg, Ts), _{rule: Rule, message: Msg, triples: Js}) :-
    maplist(triple_dict, Ts, Js).

triple_dict(t(S, P, O), _{s: S, p: P, o: OJ}) :-
    (   O = literal(L) -> literal_dict(L, OJ) ; OJ = O ).

describe(I, _{entity: E, kinds: Ks, labels: Ls}) :-
    entity(I, E),
    findall(K, entity_kind(I, K), Ks0), sort(Ks0, Ks),
    labels_of(I, Ls0), maplist(text, Ls0, Ls).
