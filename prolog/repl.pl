/*  The homekb Prolog REPL: `homekb repl` starts swipl on this file.

    It opens the data directory given after `--`, registers the prefixes
    (so home:'Mug' works), and defines short names for the reasoning
    predicates. Type `help.` for the list.
*/

:- use_module(library(semweb/rdf_db)).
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

:- rdf_portray_as(prefix:id).

:- initialization(repl_start).

repl_start :-
    set_prolog_flag(debug_on_error, false),
    kb_register_prefixes,
    current_prolog_flag(argv, Argv),
    (   append(_, [Dir], Argv), exists_directory(Dir)
    ->  kb_open(Dir),
        rdf_statistics(triples(N)),
        format("homekb: ~D triples from ~w. Type help. for the predicates.~n", [N, Dir])
    ;   format("homekb: no data directory given; the store is empty. Type help.~n")
    ),
    at_halt(kb_close).

%!  help is det.
%
%   Lists the REPL's predicates with one line each.
help :-
    format("Names: home:'Mug', hw:mug, a full IRI, or a label as a string (\"salad bowl\").~n"),
    format("Class expressions: a name, and([..]), or([..]), not(E), some(P,E), only(P,E),~n"),
    format("  value(P,V), min(N,P,E), max(N,P,E), exactly(N,P,E), oneof([..]).~n~n"),
    forall(help_line(Head, Text), format("  ~w~t~42|~w~n", [Head, Text])).

help_line('instances(+E, -Is)',        'individuals satisfying class expression E').
help_line('direct_instances(+E, -Is)', '... whose most specific classes are E').
help_line('subclasses(+E, -Cs)',       'named classes below E').
help_line('superclasses(+E, -Cs)',     'named classes above E').
help_line('equivalents(+E, -Cs)',      'named classes equivalent to E').
help_line('types(+I, -Cs)',            'all classes of individual I').
help_line('isa(?I, ?C)',               'I is an instance of class C (inferred)').
help_line('sub(?C, ?D)',               'class C is a subclass of D (inferred)').
help_line('rel(?S, +P, ?O)',           'object property P holds from S to O (inferred)').
help_line('val(?S, +P, ?V)',           'data property P of S has value V').
help_line('places(+O, -Ps)',           'default places of object O, as Place-Room pairs').
help_line('room(+T, -R)',              'the room a thing is in').
help_line('label(+X, -L)',             'the label of an entity').
help_line('named(+Text, -IRI)',        'the entity a name denotes').
help_line('check',                     'print the consistency report').
help_line('export(+File)',             'write the KB as Turtle').
help_line('help',                      'this list').

% Names given in the REPL: prefixed terms, IRIs, or label strings.
iri(X, I) :- var(X), !, I = X.
iri(P:L, I) :- !, rdf_global_id(P:L, I).
iri(S, I) :- string(S), !, resolve_name(any, S, I0), I = I0.
iri(A, A).

class_iri(S, I) :- string(S), !, resolve_name(class, S, I).
class_iri(X, I) :-
    iri(X, I),
    (   var(I) -> true
    ;   entity_kind(I, class) -> true
    ;   throw(homekb_error(not_found, unknown_name(class, I)))
    ).

expr(X, class(I)) :- ( atom(X) ; string(X) ; X = _:_ ), !, class_iri(X, I).
expr(and(Es0), and(Es)) :- !, maplist(expr, Es0, Es).
expr(or(Es0), or(Es)) :- !, maplist(expr, Es0, Es).
expr(not(E0), not(E)) :- !, expr(E0, E).
expr(some(P0, E0), some(P, E)) :- !, iri(P0, P), expr(E0, E).
expr(only(P0, E0), only(P, E)) :- !, iri(P0, P), expr(E0, E).
expr(value(P0, V0), value(P, V)) :- !, iri(P0, P), ( V0 = literal(_) -> V = V0 ; iri(V0, V) ).
expr(oneof(Is0), oneof(Is)) :- !, maplist(iri, Is0, Is).
expr(C0, C) :-
    C0 =.. [K, N, P0, E0], memberchk(K, [min, max, exactly]), !,
    iri(P0, P), expr(E0, E), C =.. [K, N, P, E].
expr(X, _) :- throw(error(type_error(class_expression, X), _)).

instances(E0, Is) :- kb_sync, expr(E0, E), expr_instances(E, false, Is).
direct_instances(E0, Is) :- kb_sync, expr(E0, E), expr_instances(E, true, Is).
subclasses(E0, Cs) :- kb_sync, expr(E0, E), expr_subclasses(E, false, Cs).
superclasses(E0, Cs) :- kb_sync, expr(E0, E), expr_superclasses(E, false, Cs).
equivalents(E0, Cs) :- kb_sync, expr(E0, E), expr_equivalents(E, Cs).
types(I0, Cs) :- kb_sync, iri(I0, I), get_all_classes_of_individual(I, Cs).
isa(I0, C0) :- kb_sync, iri(I0, I), class_iri(C0, C), instance_of(I, C).
sub(C0, D0) :- kb_sync, class_iri(C0, C), class_iri(D0, D), subclass_of(C, D).
rel(S0, P0, O0) :- kb_sync, iri(S0, S), iri(P0, P), iri(O0, O), holds(S, P, O).
val(S0, P0, V) :- kb_sync, iri(S0, S), iri(P0, P), owl_reasoner:data_value(S, P, V).
places(O0, Ps) :-
    kb_sync, iri(O0, O),
    findall(P-R, ( default_location(O, P, _), ( room_of(P, R) -> true ; R = none ) ), Ps).
room(T0, R) :- kb_sync, iri(T0, T), room_of(T, R).
label(X0, L) :- iri(X0, X), label_of(X, L).
named(Text, IRI) :- kb_sync, resolve_name(any, Text, IRI).
check :-
    kb_sync, kb_violations(Vs),
    (   Vs == []
    ->  format("consistent: no violations~n")
    ;   forall(member(violation(R, M, Ts), Vs),
               ( format("[~w] ~s~n", [R, M]),
                 forall(member(t(S, P, O), Ts), format("    ~p ~p ~p~n", [S, P, O])) ))
    ).
export(File) :- kb_export_turtle(File, N), format("wrote ~D triples to ~w~n", [N, File]).
