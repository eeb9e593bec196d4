/*  The homekb Prolog REPL: `homekb repl` starts swipl on this file.

    It opens the data directory given after `--`, registers the prefixes
    (so home:'Mug' works), and gives the user module:

    * ask/1 and tell/1, the KnowRob-style query language of kb_query.pl
      (the same evaluator as the JSON door's `query` and `tell`);
    * short names for the reasoning predicates (instances/2, places/2, ...);
    * help/0, which lists every predicate with an example;
    * one clean line for every mistake (user:message_hook/3 below), never
      a stack trace;
    * rdf_assert/3,4, rdf_retractall/3,4 and rdf_update/4,5
      that refuse: in this REPL a write goes through tell/1, which is
      validated, journaled and all or nothing. (rdf_db is imported without
      them, so the user module's own definitions below are the ones a
      query reaches; a module-qualified rdf_db:rdf_assert/3 is a deliberate
      way past, as in any Prolog.)
*/

:- use_module(library(semweb/rdf_db),
              except([ rdf_assert/3, rdf_assert/4,
                       rdf_retractall/3, rdf_retractall/4, rdf_update/4, rdf_update/5 ])).
:- use_module(library(semweb/rdf_portray)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(homekb).
:- use_module(kb_store).
:- use_module(owl_rdf).
:- use_module(owl_reasoner).
:- use_module(kb_names).
:- use_module(kb_methods).
:- use_module(consistency).
:- use_module(home_knowledge).
:- use_module(kb_query).
:- use_module(homekb_api, [checked_assert/3, api_call/3]).
:- use_module(kb_memory).

:- rdf_portray_as(prefix:id).

% tell/1 is also Edinburgh output redirection: in this REPL it is the
% query language's tell (see.../told are not used here).
:- redefine_system_predicate(tell(_)).

:- initialization(repl_start).

repl_start :-
    set_prolog_flag(debug_on_error, false),
    set_prolog_flag(toplevel_print_anon, false),
    kb_register_prefixes,
    current_prolog_flag(argv, Argv),
    (   append(_, [Dir], Argv), exists_directory(Dir)
    ->  kb_open(Dir),
        rdf_statistics(triples(N)),
        format("homekb: ~D triples from ~w. Type help. for the predicates.~n", [N, Dir])
    ;   format("homekb: no data directory given; the store is empty. Type help.~n")
    ),
    at_halt(kb_close),
    (   stream_property(user_input, tty(true))
    ->  true
    ;   repl_batch,
        halt
    ).

		 /*******************************
		 *     A SESSION FROM A PIPE    *
		 *******************************/

%!  repl_batch is det.
%
%   Answers the queries read from a pipe or a file (``homekb repl < session.pl``),
%   each in full, then stops at ``halt.`` or the end of the input. The toplevel
%   would read the next query's characters as its answers to "more?" (a ``t``
%   there turns the tracer on), so a piped session is answered here instead:
%   every solution (at most 100) with its bindings as the toplevel words them,
%   ``true.`` or ``false.``, and each mistake as one ``ERROR:`` line.
repl_batch :-
    repeat,
    catch(read_term(user_input, Goal, [variable_names(Names)]), E,
          ( print_message(error, unhandled_exception(E)), Goal = error, Names = [] )),
    (   ( Goal == end_of_file ; Goal == halt )
    ->  !
    ;   Goal == error
    ->  fail
    ;   batch_answer(Goal, Names),
        fail
    ).

batch_answer(Goal, Names0) :-
    exclude([N=_]>>sub_atom(N, 0, 1, _, '_'), Names0, Names),
    catch(findall(Names, limit(100, user:Goal), Solutions), E,
          ( print_message(error, unhandled_exception(E)), Solutions = error )),
    (   Solutions == error
    ->  true
    ;   Solutions == []
    ->  format("false.~n~n")
    ;   batch_solutions(Solutions)
    ).

batch_solutions([S]) :- !, batch_bindings(S), format(".~n~n").
batch_solutions([S|Ss]) :- batch_bindings(S), format(" ;~n"), batch_solutions(Ss).

batch_bindings([]) :- !, format("true").
batch_bindings(Bindings) :-
    current_prolog_flag(answer_write_options, Options),
    foldl([N=V, Sep0, ",\n"]>>format("~w~w = ~W", [Sep0, N, V, Options]), Bindings, "", _).

		 /*******************************
		 *             HELP             *
		 *******************************/

%!  help is det.
%
%   Lists every REPL predicate and every query predicate with one line of
%   what it does and an example that works on the thesis house (each
%   example is run by tests/prolog/test_repl.py).
help :-
    format("Names: home:'Mug', hw:mug, a full IRI, or a label as a string (\"salad bowl\").~n"),
    format("A name for both a class and an individual means the individual where an~n"),
    format("individual goes (\"salad bowl\" the bowl in the kitchen), the class where a class goes.~n"),
    format("Class expressions: a name, and([..]), or([..]), not(E), some(P,E), only(P,E),~n"),
    format("  value(P,V), min(N,P,E), max(N,P,E), exactly(N,P,E), oneof([..]).~n~n"),
    format("REPL predicates:~n"),
    forall(help_line(Head, Text, Example), help_entry(Head, Text, Example)),
    format("~nQuery predicates, inside ask/1 (a conjunction: ask((A, B))):~n"),
    forall(query_line(Head, Text, Example), help_entry(Head, Text, Example)),
    format("~nThe knowledge methods, inside ask/1, with the answer last (one answer per row):~n"),
    forall(method_example(Name, Example),
           ( kb_query_method(Name, Roles, Answer),
             length(Roles, N0), N is N0 + 1,
             format(atom(Head), "~w/~w", [Name, N]),
             answer_text(Answer, Text),
             help_entry(Head, Text, Example) )).

help_entry(Head, Text, Example) :-
    format("  ~w~t~44|~w~n      ?- ~w~n", [Head, Text, Example]).

answer_text(entities, 'answer: an entity per row').
answer_text(entity,   'answer: one entity (no row when none)').
answer_text(literals, 'answer: a literal per row').
answer_text(values,   'answer: an entity or literal per row').
answer_text(bool,     'answer: true or false').
answer_text(text,     'answer: a text').

help_line('ask(+Goal)',                'solve a conjunction of query predicates',
          'ask((instance_of(X, "drink"), is_at(X, P))).').
help_line('tell(+Statements)',         'write triple/3, has_type/2, is_at/2 (checked, journaled)',
          'tell(has_type(hw:spare_mug, home:\'Mug\')).').
help_line('instances(+E, -Is)',        'individuals satisfying class expression E',
          'instances("drink", Is).').
help_line('direct_instances(+E, -Is)', '... whose most specific classes are E',
          'direct_instances(knowrob:\'Cup\', Is).').
help_line('subclasses(+E, -Cs)',       'named classes below E',
          'subclasses("furniture", Cs).').
help_line('superclasses(+E, -Cs)',     'named classes above E',
          'superclasses(home:\'Mug\', Cs).').
help_line('equivalents(+E, -Cs)',      'named classes equivalent to E',
          'equivalents(home:\'Mug\', Cs).').
help_line('types(+I, -Cs)',            'all classes of individual I',
          'types(hw:mug, Cs).').
help_line('isa(?I, ?C)',               'I is an instance of class C (inferred)',
          'isa(I, "fruit").').
help_line('sub(?C, ?D)',               'class C is a subclass of D (inferred)',
          'sub(home:\'Mug\', D).').
help_line('rel(?S, +P, ?O)',           'object property P holds from S to O (inferred)',
          'rel(hw:apple, home:locatedIn, O).').
help_line('val(?S, +P, ?V)',           'data property P of S has value V',
          'val(hw:mug, home:colour, V).').
help_line('places(+O, -Ps)',           'default places of object O, as Place-Room pairs',
          'places("mug", Ps).').
help_line('room(+T, -R)',              'the room a thing is in',
          'room(hw:apple, R).').
help_line('label(+X, -L)',             'the label of an entity',
          'label(hw:bottle_of_water, L).').
help_line('named(+Text, -IRI)',        'the entity a name denotes',
          'named("bottle of water", IRI).').
help_line('saw(+O, +Place)',           'the robot saw O on Place now (memory, journaled)',
          'saw(hw:soda, hw:dining_table).').
help_line('said(+O, +Place, +Who)',    'Who says O is on Place now (a claim, kept apart)',
          'said(hw:soda, hw:coffee_table, "Ana").').
help_line('beliefs(+O, -Bs)',          'what is believed of O now, best first: Score-Source-Place',
          'beliefs(hw:soda, Bs).').
help_line('where_was(+O, +Time, -Ps)', 'where O was at Time (seconds since the epoch): Source-Place',
          'get_time(T), where_was(hw:soda, T, Ps).').
help_line('last_seen(+O, -P, -Time)',  'where and when the robot last saw O',
          'last_seen(hw:soda, P, T).').
help_line('seen_at(+Place, -Os)',      'what the robot saw at Place: Object-Time pairs',
          'seen_at(hw:dining_table, Os).').
help_line('history(+O, -Ps)',          'O\'s placements by time: Source-Place-Since-Until',
          'history(hw:soda, Ps).').
help_line('check',                     'print the consistency report',
          'check.').
help_line('export(+File)',             'write the KB as Turtle',
          'export(\'/tmp/homekb_export.ttl\').').
help_line('help',                      'this list',
          'help.').

query_line('triple(?S, ?P, ?O)',         'a stated triple (any graph)',
           'ask(triple(hw:mug, home:colour, C)).').
query_line('instance_of(?I, ?C)',        'I is an instance of C (inferred)',
           'ask(instance_of(X, "drink")).').
query_line('has_type(?I, ?C)',           'C is one of I\'s most specific classes',
           'ask(has_type("salad bowl", C)).').
query_line('subclass_of(?A, ?B)',        'A is below or equal to B (inferred)',
           'ask(subclass_of(home:\'Mug\', B)).').
query_line('is_at(?O, ?P)',              'where O is now (isOn, isInside, inRoom)',
           'ask(is_at(hw:apple, P)).').
query_line('default_location(+O, ?P)',   'a default place of O by its classes\' axioms',
           'ask(default_location(hw:mug, P)).').
query_line('usual_at(+P, ?O)',           'O usually goes at P (default_location/2 backwards)',
           'ask(usual_at(hw:kitchen_cabinet, O)).').
query_line('label(+X, ?L)',              'the label of X',
           'ask(label(hw:mug, L)).').

method_example(get_all_classes_of_individual,     'ask(get_all_classes_of_individual(hw:mug, C)).').
method_example(get_data_prop_values_of_indiv,     'ask(get_data_prop_values_of_indiv(hw:mug, home:colour, V)).').
method_example(get_first_type_of_individual,      'ask(get_first_type_of_individual(hw:mug, true, C)).').
method_example(get_individuals_of_class,          'ask(get_individuals_of_class("fruit", false, I)).').
method_example(get_object_property_of_individual, 'ask(get_object_property_of_individual(hw:apple, home:locatedIn, O)).').
method_example(get_prop_values_of_indiv,          'ask(get_prop_values_of_indiv(hw:mug, home:isInside, V)).').
method_example(individual_belongs_to_class,       'ask(individual_belongs_to_class(hw:mug, home:\'Mug\', B)).').
method_example(check_exists_class,                'ask(check_exists_class("mug", B)).').
method_example(check_individual_exists,           'ask(check_individual_exists("mug", B)).').
method_example(contains_a_data_property,          'ask(contains_a_data_property("colour", B)).').
method_example(contains_a_data_type,              'ask(contains_a_data_type("boolean", B)).').
method_example(contains_an_individual,            'ask(contains_an_individual("apple", B)).').
method_example(contains_an_object_property,       'ask(contains_an_object_property("is on", B)).').
method_example(entity_exists,                     'ask(entity_exists("kitchen", B)).').
method_example(get_classes_name,                  'ask(get_classes_name(C)).').
method_example(get_first_instance_of_class,       'ask(get_first_instance_of_class("fruit", I)).').
method_example(get_immediate_super_class_of,      'ask(get_immediate_super_class_of(home:\'Mug\', C)).').
method_example(get_individuals_name,              'ask(get_individuals_name(I)).').
method_example(get_name_of_class_as_ontology,     'ask(get_name_of_class_as_ontology("salad bowl", N)).').
method_example(get_one_class,                     'ask(get_one_class("salad bowl", C)).').
method_example(get_one_data_property,             'ask(get_one_data_property("colour", P)).').
method_example(get_one_data_type,                 'ask(get_one_data_type("boolean", T)).').
method_example(get_one_individual,                'ask(get_one_individual("salad bowl", I)).').
method_example(get_one_object_property,           'ask(get_one_object_property("is on", P)).').
method_example(get_owl_datatype,                  'ask(get_owl_datatype("double", T)).').
method_example(get_range_of_data_property,        'ask(get_range_of_data_property(home:graspable, R)).').
method_example(get_super_classes_of_class,        'ask(get_super_classes_of_class(home:\'Mug\', true, C)).').
method_example(room_of,                           'ask(room_of(hw:apple, R)).').
method_example(resolve,                           'ask(resolve("salad bowl", class, E)).').
method_example(candidates,                        'ask(candidates("salad bowl", any, E)).').

		 /*******************************
		 *         ASK AND TELL         *
		 *******************************/

%!  ask(:Goal) is nondet.
%
%   Goal is a query predicate or a conjunction (A, B) of them; each
%   solution binds Goal's variables, IRIs as prefix:local, plain literals
%   as strings, booleans and numbers as themselves. The goal is turned into
%   kb_query.pl's goal data and evaluated there, as the JSON door does.
ask(Goal) :-
    repl_goals(Goal, Gs, Map),
    kb_query(Gs, 100000, Vars, Rows, _),
    member(Row, Rows),
    maplist(bind(Map), Vars, Row).

bind(Map, Name, V) :-
    memberchk(Name-Var, Map),
    repl_value(V, Var).

repl_value(literal(type(T, B)), X) :- rdf_equal(T, xsd:boolean), !, X = B.
repl_value(literal(type(_, Lex)), X) :- catch(atom_number(Lex, N), _, fail), !, X = N.
repl_value(literal(L), X) :- !, ( L = lang(_, A) -> true ; L = type(_, A) -> true ; A = L ), atom_string(A, X).
repl_value(I, I).

%!  tell(+Statements) is det.
%
%   Statements (one, a list or a conjunction of triple/3, has_type/2 and
%   is_at/2, ground) are written to the observations graph through the
%   same validated, journaled, all-or-nothing write as the API's
%   assert_triples; a change that would make the KB inconsistent is
%   refused and nothing is written.
tell(Statements) :-
    (   is_list(Statements) -> Conj = Statements ; conj_list(Statements, Conj) ),
    repl_goal_list(Conj, Gs, _),
    kb_tell_triples(Gs, Ts),
    checked_assert(Ts, observations, N),
    kb_sync,
    format("told: ~D triple(s) written~n", [N]).

% repl_goals(+Term, -Goals, -Map): the user's term as goal data; Map pairs
% each variable's name with the user's variable.
repl_goals(Goal, Gs, Map) :-
    (   var(Goal)
    ->  throw(homekb_error(invalid_argument, repl(ask/1, needs_goal)))
    ;   true
    ),
    conj_list(Goal, Conj),
    repl_goal_list(Conj, Gs, Map).

repl_goal_list(Conj, Gs, Map) :-
    term_variables(Conj, Vs),
    foldl([V, N-V, I0, I]>>( I is I0 + 1, format(atom(N), 'V~d', [I0]) ), Vs, Map, 1, _),
    maplist(repl_goal(Map), Conj, Gs).

conj_list(G, [G]) :- var(G), !.
conj_list((A, B), L) :- !, conj_list(A, LA), conj_list(B, LB), append(LA, LB, L).
conj_list(G, [G]).

repl_goal(_, G, g('?', [])) :- var(G), !.
repl_goal(Map, G, g(P, Args)) :-
    (   callable(G) -> G =.. [P|As] ; P = G, As = [] ),
    maplist(repl_arg(Map), As, Args).

repl_arg(Map, V, var(N)) :- var(V), !, member(N-V1, Map), V1 == V, !.
repl_arg(_, P:L, prefixed(P, L)) :- atomic(P), atomic(L), !.
repl_arg(_, P:L, _) :- atomic(P), var(L), !,   % home:Mug: Mug is a Prolog variable
    throw(homekb_error(invalid_argument, capital_local(P))).
repl_arg(_, S, name(S)) :- string(S), !.
repl_arg(_, A, iri(A)) :- atom(A), ( sub_atom(A, 0, _, _, 'http://') ; sub_atom(A, 0, _, _, 'https://') ), !.
repl_arg(_, A, name(A)) :- atom(A), !.
repl_arg(_, N, literal(type(T, Lex))) :- integer(N), !, rdf_global_id(xsd:integer, T), atom_number(Lex, N).
repl_arg(_, N, literal(type(T, Lex))) :- float(N), !, rdf_global_id(xsd:double, T), atom_number(Lex, N).
repl_arg(_, literal(L), literal(L)) :- ground(L), !.
repl_arg(_, T, T).                       % kb_query names what is wrong with it

		 /*******************************
		 *        SHORT PREDICATES      *
		 *******************************/

% The short predicates resolve names as the query language does (kb_query.pl),
% and say which argument is wrong in one line.

in(PI, Goal) :-
    catch(Goal, homekb_error(Code, D), throw(homekb_error(Code, repl(PI, D)))).

need(PI, K, X) :-
    (   var(X) -> throw(homekb_error(invalid_argument, repl(PI, needs_name(K)))) ; true ).

% iri(+Role, +X, -I): a name given in the REPL (or a variable, left as it is).
iri(_, X, I) :- var(X), !, I = X.
iri(Role, X, I) :-
    repl_arg([], X, Ref),
    (   Ref = var(_) -> I = X ; kb_query_resolve(Role, Ref, I) ).

expr(X, _) :- var(X), !, throw(homekb_error(invalid_argument, needs_name(1))).
expr(X, class(I)) :- ( atom(X) ; string(X) ; X = _:_ ), !, iri(class, X, I).
expr(and(Es0), and(Es)) :- !, maplist(expr, Es0, Es).
expr(or(Es0), or(Es)) :- !, maplist(expr, Es0, Es).
expr(not(E0), not(E)) :- !, expr(E0, E).
expr(some(P0, E0), some(P, E)) :- !, iri(property, P0, P), expr(E0, E).
expr(only(P0, E0), only(P, E)) :- !, iri(property, P0, P), expr(E0, E).
expr(value(P0, V0), value(P, V)) :- !, iri(property, P0, P), ( V0 = literal(_) -> V = V0 ; iri(individual, V0, V) ).
expr(oneof(Is0), oneof(Is)) :- !, maplist(iri(individual), Is0, Is).
expr(C0, C) :-
    C0 =.. [K, N, P0, E0], memberchk(K, [min, max, exactly]), !,
    iri(property, P0, P), expr(E0, E), C =.. [K, N, P, E].
expr(X, _) :- throw(homekb_error(invalid_argument, not_an_expression(X))).

instances(E0, Is) :- kb_sync, in(instances/2, expr(E0, E)), expr_instances(E, false, Is).
direct_instances(E0, Is) :- kb_sync, in(direct_instances/2, expr(E0, E)), expr_instances(E, true, Is).
subclasses(E0, Cs) :- kb_sync, in(subclasses/2, expr(E0, E)), expr_subclasses(E, false, Cs).
superclasses(E0, Cs) :- kb_sync, in(superclasses/2, expr(E0, E)), expr_superclasses(E, false, Cs).
equivalents(E0, Cs) :- kb_sync, in(equivalents/2, expr(E0, E)), expr_equivalents(E, Cs).
types(I0, Cs) :-
    kb_sync, need(types/2, 1, I0), in(types/2, iri(individual, I0, I)),
    get_all_classes_of_individual(I, Cs).
isa(I0, C0) :-
    kb_sync, in(isa/2, ( iri(individual, I0, I), iri(class, C0, C) )),
    (   var(I), var(C) -> named_individual(I) ; true ),
    instance_of(I, C), atom(C), named_class(C).
sub(C0, D0) :-
    kb_sync, in(sub/2, ( iri(class, C0, C), iri(class, D0, D) )),
    (   var(C), var(D) -> named_class(C) ; true ),
    subclass_of(C, D), named_class(C), named_class(D).
rel(S0, P0, O0) :-
    kb_sync, need(rel/3, 2, P0),
    in(rel/3, ( iri(individual, S0, S), iri(property, P0, P), iri(individual, O0, O) )),
    holds(S, P, O).
val(S0, P0, V) :-
    kb_sync, need(val/3, 2, P0),
    in(val/3, ( iri(individual, S0, S), iri(property, P0, P) )),
    owl_reasoner:data_value(S, P, V).
places(O0, Ps) :-
    kb_sync, need(places/2, 1, O0), in(places/2, iri(individual, O0, O)),
    findall(P-R, ( default_location(O, P, _), ( room_of(P, R) -> true ; R = none ) ), Ps).
room(T0, R) :-
    kb_sync, need(room/2, 1, T0), in(room/2, iri(individual, T0, T)),
    room_of(T, R).
label(X0, L) :-
    kb_sync, need(label/2, 1, X0), in(label/2, iri(any, X0, X)),
    label_of(X, L).
named(Text, IRI) :-
    kb_sync, need(named/2, 1, Text),
    in(named/2, ( repl_arg([], Text, Ref), kb_query_resolve(any, Ref, IRI) )).
% Memory (kb_memory.pl): writes go through the API's remember (checked, journaled).
saw(O0, P0) :- remember(saw/2, O0, P0, saw, robot).
said(O0, P0, Who) :- need(said/3, 3, Who), remember(said/3, O0, P0, said, Who).

remember(PI, O0, P0, Src, Who) :-
    kb_sync, need(PI, 1, O0), need(PI, 2, P0),
    in(PI, ( iri(individual, O0, O), iri(individual, P0, P) )),
    atom_string(Src, SrcS), format(string(WhoS), "~w", [Who]),
    in(PI, api_call(remember, _{events: [_{object: _{iri: O}, place: _{iri: P}, source: SrcS, agent: WhoS}]}, _)),
    format("remembered: ~p ~w ~p~n", [O, Src, P]).

beliefs(O0, Bs) :-
    kb_sync, need(beliefs/2, 1, O0), in(beliefs/2, iri(individual, O0, O)),
    get_time(Now), memory_beliefs(O, Now, Ranked),
    findall(S-Src-P, ( member(S0-pl(_, _, _, P, Src, _, _, _, _, _, _, _), Ranked), S is round(S0 * 1000) / 1000 ), Bs).
where_was(O0, T, Ps) :-
    kb_sync, need(where_was/3, 1, O0), need(where_was/3, 2, T),
    in(where_was/3, iri(individual, O0, O)),
    memory_at(O, T, Pls),
    findall(Src-P, member(pl(_, _, _, P, Src, _, _, _, _, _, _, _), Pls), Ps).
last_seen(O0, P, T) :-
    kb_sync, need(last_seen/3, 1, O0), in(last_seen/3, iri(individual, O0, O)),
    memory_last_seen(O, [pl(_, _, _, P, _, _, _, Since, _, Last, _, _)]),
    ( Last \== none -> T = Last ; T = Since ).
seen_at(P0, Os) :-
    kb_sync, need(seen_at/2, 1, P0), in(seen_at/2, iri(individual, P0, P)),
    memory_seen_at(P, none, none, Pls),
    findall(O-T, ( member(pl(_, O, _, _, _, _, _, S, _, L, _, _), Pls), ( L \== none -> T = L ; T = S ) ), Os).
history(O0, Ps) :-
    kb_sync, need(history/2, 1, O0), in(history/2, iri(individual, O0, O)),
    memory_history(O, 100000, Pls),
    findall(Src-P-S-U, member(pl(_, _, _, P, Src, _, _, S, U, _, _, _), Pls), Ps).

check :-
    kb_sync, kb_violations(Vs),
    (   Vs == []
    ->  format("consistent: no violations~n")
    ;   forall(member(violation(R, M, Ts), Vs),
               ( format("[~w] ~s~n", [R, M]),
                 forall(member(t(S, P, O), Ts), format("    ~p ~p ~p~n", [S, P, O])) ))
    ).
export(File) :-
    need(export/1, 1, File),
    kb_export_turtle(File, N), format("wrote ~D triples to ~w~n", [N, File]).

		 /*******************************
		 *      WRITES PAST THE CHECK   *
		 *******************************/

% The raw rdf_db writes, refused: they would skip the consistency check
% (and, in the store's journal, land as changes no validation saw).
rdf_assert(_, _, _) :- raw_write(rdf_assert/3).
rdf_assert(_, _, _, _) :- raw_write(rdf_assert/4).
rdf_retractall(_, _, _) :- raw_write(rdf_retractall/3).
rdf_retractall(_, _, _, _) :- raw_write(rdf_retractall/4).
rdf_update(_, _, _, _) :- raw_write(rdf_update/4).
rdf_update(_, _, _, _, _) :- raw_write(rdf_update/5).

raw_write(PI) :- throw(homekb_error(permission_denied, raw_write(PI))).

		 /*******************************
		 *       ONE LINE PER ERROR     *
		 *******************************/

:- multifile user:message_hook/3.
:- dynamic user:message_hook/3.

% Whatever a query throws is printed as one line, "ERROR: what (where)",
% without the backtrace or the goal stack the toplevel would add.
user:message_hook(unhandled_exception(E), error, _) :-
    repl_error_line(E, Line),
    format(user_error, "ERROR: ~s~n", [Line]).
user:message_hook(error(existence_error(procedure, PI), _), error, _) :-
    repl_error_line(error(existence_error(procedure, PI), _), Line),
    format(user_error, "ERROR: ~s~n", [Line]).
user:message_hook(dwim_undefined(_:Goal, Alts), error, _) :-
    functor(Goal, N, A),
    findall(O2, ( member(_:G2, Alts), functor(G2, N2, A2), format(atom(O2), "~w/~w", [N2, A2]) ), Others),
    atomic_list_concat(Others, ', ', O),
    format(user_error, "ERROR: ~w is not defined; there is ~w (type help.)~n", [N/A, O]).
user:message_hook(goal_failed(directive, _), warning, _).

repl_error_line(homekb_error(_, D), Line) :- !, repl_detail(D, Line).
repl_error_line(error(existence_error(procedure, PI), _), Line) :- !,
    (   PI = M:N/A -> true ; PI = N/A, M = user ),
    (   findall(O2, ( current_predicate(M:N/A2), A2 \== A, format(atom(O2), "~w/~w", [N, A2]) ), Others),
        Others \== []
    ->  atomic_list_concat(Others, ', ', O),
        format(string(Line), "~w takes a different number of arguments: there is ~w (type help.)", [N/A, O])
    ;   format(string(Line), "unknown predicate ~w (type help. for the predicates)", [N/A])
    ).
repl_error_line(error(type_error(T, V), Ctx), Line) :- !,
    where(Ctx, W),
    (   V = _:_, memberchk(T, [rdf_object, rdf_subject, rdf_predicate, atom, rdf_resource])
    ->  format(string(Line), "~w: ~q is a prefixed name where this predicate needs a full IRI: \c
                              use ask/1 or the short predicates of help.", [W, V])
    ;   format(string(Line), "~w: expected ~w, got ~q", [W, T, V])
    ).
repl_error_line(error(instantiation_error, Ctx), Line) :- !,
    where(Ctx, W),
    format(string(Line), "~w: a variable where a name or value is needed", [W]).
repl_error_line(error(Formal, _), Line) :- !,
    message_line(error(Formal, _), Line).
repl_error_line(E, Line) :-
    message_line(E, Line).

% where(+Context, -Where): the predicate an error came from; with a
% backtrace attached (library(prolog_stack)), its innermost call.
where(Ctx, W) :-
    (   nonvar(Ctx), Ctx = context(prolog_stack(Frames), _), is_list(Frames),
        member(frame(_, call(PI), _), Frames), nonvar(PI)
    ->  short_pi(PI, W)
    ;   nonvar(Ctx), Ctx = context(PI, _), nonvar(PI), PI \= prolog_stack(_)
    ->  short_pi(PI, W)
    ;   W = 'in the query'
    ).

short_pi(PI, W) :- ( PI = _:PI1 -> true ; PI1 = PI ), format(atom(W), "~w", [PI1]).

message_line(E, Line) :-
    catch(( kb_message_text(E, Lines0),
            split_string(Lines0, "\n", " \t", Parts), exclude(==(""), Parts, Ps),
            atomic_list_concat(Ps, ' ', A), atom_string(A, Line) ),
          _, format(string(Line), "~q", [E])).

repl_detail(repl(PI, needs_name(K)), Line) :- !,
    format(string(Line), "~w: argument ~w: a variable where a name is needed", [PI, K]).
repl_detail(repl(PI, needs_goal), Line) :- !,
    format(string(Line), "~w: a variable where a goal is needed, e.g. ask(instance_of(X, \"drink\"))", [PI]).
repl_detail(repl(PI, D), Line) :- !,
    repl_detail(D, L0), format(string(Line), "~w: ~s", [PI, L0]).
repl_detail(needs_name(K), Line) :- !,
    format(string(Line), "argument ~w: a variable where a name is needed", [K]).
repl_detail(not_an_expression(X), Line) :- !,
    format(string(Line), "~q is not a class expression (see help.)", [X]).
repl_detail(capital_local(P), Line) :- !,
    format(string(Line), "~w:Name with a capital is a variable in Prolog: quote it, as in ~w:'Mug'", [P, P]).
repl_detail(raw_write(PI), Line) :- !,
    format(string(Line), "~w would write past the consistency check: use tell/1, \c
                          e.g. tell(has_type(hw:spare_mug, home:'Mug'))", [PI]).
repl_detail(D, Line) :-
    kb_query_error_message(D, Line).
