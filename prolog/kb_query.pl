:- module(kb_query,
          [ kb_query/5,             % +Goals, +Limit, -Vars, -Rows, -Truncated
            kb_tell_triples/2,      % +Statements, -Triples
            kb_query_predicate/3,   % ?Name, ?Modes, ?Answer
            kb_query_method/3,      % ?Name, ?ArgRoles, ?Answer
            kb_query_resolve/3,     % +Role, +Ref, -Value
            kb_query_error_message/2 % +Detail, -Message
          ]).
/** <module> A KnowRob-style query language over the reasoner, given as data

A query is a list of goals, each `g(Pred, Args)`; an argument is one of
`var(Name)`, `name(Text)` (a label or local name), `prefixed(P, Local)`,
`iri(IRI)` or `literal(L)` (L as rdf_db writes literals: an atom,
`type(Datatype, Lexical)` or `lang(Lang, Lexical)`). The JSON door
(homekb_api.pl, methods `query` and `tell`) and the REPL (repl.pl, `ask/1`
and `tell/1`) both build this data; nothing of it is ever called as Prolog
code: the predicate name is looked up in a fixed table, every argument is
resolved to an IRI or a literal first.

Predicates: `triple/3`, `instance_of/2`, `has_type/2`, `subclass_of/2`,
`is_at/2`, `default_location/2`, `usual_at/2`, `label/2`, and the read-only knowledge
methods that take names (kb_query_method/3), with their answer as the last
argument, one row per member when the method answers a list.

Names: a name that denotes both an individual and a class means the
individual where the position takes an individual, the class where it takes
a class; elsewhere the individual when exactly one is named (as the
language side reads an object phrase), else the one entity named, else the
choice is reported. Errors are `homekb_error(Code, query_goal(N, Pred/A,
What))` with Code invalid_argument, not_found or ambiguous.
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(error)).
:- use_module(library(solution_sequences)).
:- use_module(owl_rdf).
:- use_module(owl_reasoner).
:- use_module(kb_names).
:- use_module(kb_methods).
:- use_module(kb_store).
:- use_module(home_knowledge).

		 /*******************************
		 *          THE TABLE           *
		 *******************************/

%!  kb_query_predicate(?Name, ?Modes, ?Answer) is nondet.
%
%   The query predicates of the language itself. Modes is one Mode-Role per
%   argument: Mode `+` (a name, or a variable bound by an earlier goal) or
%   `?`; Role how a name in that position is resolved. Answer is none for
%   these (every argument is a relation argument).
kb_query_predicate(triple,           ['?'-subject, '?'-property, '?'-object], none).
kb_query_predicate(instance_of,      ['?'-individual, '?'-class], none).
kb_query_predicate(has_type,         ['?'-individual, '?'-class], none).
kb_query_predicate(subclass_of,      ['?'-class, '?'-class], none).
kb_query_predicate(is_at,            ['?'-individual, '?'-individual], none).
kb_query_predicate(default_location, ['+'-individual, '?'-individual], none).
kb_query_predicate(usual_at,         ['+'-individual, '?'-individual], none).
kb_query_predicate(label,            ['+'-any, '?'-text], none).

%!  kb_query_method(?Name, ?ArgRoles, ?Answer) is nondet.
%
%   The read-only knowledge methods of server/homekb/api/protocol.py that
%   take names (or flags), as predicates: ArgRoles in declaration order, then
%   one more argument for the answer, of type Answer (entity, entities,
%   literals, values, bool or text). tests/prolog/test_kb_query_table.py
%   checks this table against the Python declaration.
kb_query_method(get_all_classes_of_individual,     [individual], entities).
kb_query_method(get_data_prop_values_of_indiv,     [individual, data_property], literals).
kb_query_method(get_first_type_of_individual,      [individual, bool], entity).
kb_query_method(get_individuals_of_class,          [class, bool], entities).
kb_query_method(get_object_property_of_individual, [individual, object_property], entities).
kb_query_method(get_prop_values_of_indiv,          [individual, property], values).
kb_query_method(individual_belongs_to_class,       [individual, class], bool).
kb_query_method(check_exists_class,                [text], bool).
kb_query_method(check_individual_exists,           [text], bool).
kb_query_method(contains_a_data_property,          [text], bool).
kb_query_method(contains_a_data_type,              [text], bool).
kb_query_method(contains_an_individual,            [text], bool).
kb_query_method(contains_an_object_property,       [text], bool).
kb_query_method(entity_exists,                     [text], bool).
kb_query_method(get_classes_name,                  [], entities).
kb_query_method(get_first_instance_of_class,       [class], entity).
kb_query_method(get_immediate_super_class_of,      [class], entity).
kb_query_method(get_individuals_name,              [], entities).
kb_query_method(get_name_of_class_as_ontology,     [text], text).
kb_query_method(get_one_class,                     [text], entity).
kb_query_method(get_one_data_property,             [text], entity).
kb_query_method(get_one_data_type,                 [text], entity).
kb_query_method(get_one_individual,                [text], entity).
kb_query_method(get_one_object_property,           [text], entity).
kb_query_method(get_owl_datatype,                  [text], entity).
kb_query_method(get_range_of_data_property,        [data_property], entities).
kb_query_method(get_super_classes_of_class,        [class, bool], entities).
kb_query_method(room_of,                           [individual], entity).
kb_query_method(resolve,                           [text, kind], entity).
kb_query_method(candidates,                        [text, kind], entities).

% spec(+Pred, -Modes): the argument modes and roles of any query predicate.
spec(Pred, Modes) :-
    kb_query_predicate(Pred, Modes, none).
spec(Pred, Modes) :-
    kb_query_method(Pred, Roles, Answer),
    findall('+'-R, member(R, Roles), In),
    append(In, ['?'-answer(Answer)], Modes).

		 /*******************************
		 *            QUERY             *
		 *******************************/

%!  kb_query(+Goals, +Limit, -Vars, -Rows, -Truncated) is det.
%
%   Answer the conjunction Goals (a list of g(Pred, Args)): Vars are the
%   query's variable names in order of first appearance, those starting
%   with `_` left out; Rows the distinct solutions, each a list of values
%   (an IRI or literal(L)) in the order of Vars, at most Limit of them;
%   Truncated is true when there were more. Throws homekb_error/2 for a
%   goal that is not in the table, has the wrong arity, an unknown or
%   ambiguous name, or a variable where a name is needed.
kb_query(Goals, Limit, Vars, Rows, Truncated) :-
    (   is_list(Goals), Goals \== []
    ->  true
    ;   throw(homekb_error(invalid_argument, query_empty))
    ),
    (   integer(Limit), Limit >= 0
    ->  true
    ;   throw(homekb_error(invalid_argument, query_limit(Limit)))
    ),
    kb_sync,
    compile_goals(Goals, 1, [], Map, Body),
    include(reported, Map, Shown),
    pairs_keys_values(Shown, Vars, PVars),
    Row =.. [row|PVars],
    L1 is Limit + 1,
    findall(Row, limit(L1, distinct(Row, Body)), Rows0),
    length(Rows0, N),
    (   N > Limit
    ->  Truncated = true, length(Rows1, Limit), append(Rows1, _, Rows0)
    ;   Truncated = false, Rows1 = Rows0
    ),
    maplist([R, L]>>(R =.. [row|L]), Rows1, Rows).

reported(Name-_) :- \+ sub_atom(Name, 0, _, _, '_').

compile_goals([], _, Map, Map, true).
compile_goals([G|Gs], N, Map0, Map, (Goal, Rest)) :-
    compile_goal(G, N, Map0, Map1, Goal),
    N1 is N + 1,
    compile_goals(Gs, N1, Map1, Map, Rest).

compile_goal(G, N, Map0, Map, Goal) :-
    (   G = g(Pred, Args), atom(Pred), is_list(Args)
    ->  true
    ;   throw(homekb_error(invalid_argument, query_goal(N, '?', not_a_goal)))
    ),
    length(Args, A),
    (   spec(Pred, Modes), length(Modes, A)
    ->  true
    ;   spec(Pred, Modes0)
    ->  length(Modes0, Want),
        throw(homekb_error(invalid_argument, query_goal(N, Pred/A, arity(Want))))
    ;   throw(homekb_error(invalid_argument, query_goal(N, Pred/A, unknown_predicate)))
    ),
    Where = N-(Pred/A),
    args_values(Args, Modes, 1, Where, Pred, Map0, Map, Vs),
    Goal = kb_query:run(Pred, Vs).

args_values([], [], _, _, _, Map, Map, []).
args_values([Arg|Args], [Mode-Role|Modes], K, Where, Pred, Map0, Map, [V|Vs]) :-
    arg_value(Arg, Mode, Role, K, Where, Pred, Vs, Map0, Map1, V),
    K1 is K + 1,
    args_values(Args, Modes, K1, Where, Pred, Map1, Map, Vs).

arg_value(var(Name0), Mode, _, K, Where, _, _, Map0, Map, V) :- !,
    text_atom(Name0, Name),
    (   memberchk(Name-V0, Map0)
    ->  V = V0, Map = Map0
    ;   Mode == '+'
    ->  Where = N-PA,
        throw(homekb_error(invalid_argument, query_goal(N, PA, needs_name(K, Name))))
    ;   append(Map0, [Name-V], Map)
    ).
arg_value(Arg, _, Role, K, Where, Pred, _, Map, Map, V) :-
    Where = N-PA,
    catch(resolve_arg(Role, Pred, Arg, V),
          homekb_error(Code, Detail),
          throw(homekb_error(Code, query_goal(N, PA, arg(K, Detail))))).

text_atom(T, A) :- ( atom(T) -> A = T ; string(T) -> atom_string(A, T) ; throw(homekb_error(invalid_argument, bad_variable(T))) ).

		 /*******************************
		 *            NAMES             *
		 *******************************/

%!  kb_query_resolve(+Role, +Ref, -Value) is det.
%
%   A name, prefixed name, IRI or literal as the value a position of Role
%   takes (individual, class, property, any, subject, object, text), by the
%   ambiguity rule above: the REPL's short predicates resolve names with it.
kb_query_resolve(Role, Ref, V) :-
    resolve_arg(Role, none, Ref, V).

%   resolve_arg(+Role, +Pred, +Arg, -Value): a constant argument as the
%   IRI or literal the position takes.
resolve_arg(_, _, Arg, _) :-
    \+ valid_ref(Arg), !,
    throw(homekb_error(invalid_argument, not_a_term(Arg))).
resolve_arg(answer(Type), _, Arg, V) :- !, answer_value(Type, Arg, V).
resolve_arg(text, _, Arg, V) :- !, ref_text(Arg, V).
resolve_arg(kind, _, Arg, V) :- !,
    ref_text(Arg, V),
    (   memberchk(V, [any, class, individual, property, object_property, data_property, datatype])
    ->  true
    ;   throw(homekb_error(invalid_argument, bad_kind(V)))
    ).
resolve_arg(bool, _, Arg, V) :- !, bool_value(Arg, V).
resolve_arg(_, _, literal(L), literal(L)) :- !.
resolve_arg(Role, _, iri(I), I) :- memberchk(Role, [subject, property, object]), !.
resolve_arg(Role, _, prefixed(P, L), I) :- memberchk(Role, [subject, property, object]), !,
    prefixed_iri(P, L, I).
resolve_arg(property, _, name(T), I) :- !, resolve_name(property, T, I).
resolve_arg(Role, _, Ref, I) :- memberchk(Role, [subject, object, any]), !, phrase_ref(Ref, I).
resolve_arg(Kind, _, Ref, I) :- kind_ref(Kind, Ref, I).

valid_ref(name(T)) :- text(T).
valid_ref(prefixed(P, L)) :- text(P), text(L).
valid_ref(iri(I)) :- text(I).
valid_ref(literal(L)) :- valid_literal(L).

valid_literal(L) :- atomic(L), !.
valid_literal(type(T, V)) :- atom(T), atomic(V).
valid_literal(lang(G, V)) :- atom(G), atomic(V).

text(T) :- ( atom(T) ; string(T) ), !.

prefixed_iri(P, L, I) :-
    (   catch(rdf_global_id(P:L, I0), _, fail), atom(I0)
    ->  I = I0
    ;   format(atom(T), '~w:~w', [P, L]),
        throw(homekb_error(not_found, unknown_prefix(P, T)))
    ).

% A name where a kind is expected, with the ambiguity named.
kind_ref(Kind, Ref, I) :-
    catch(resolve_ref(Kind, Ref, I),
          homekb_error(ambiguous, ambiguous_name(_, Text, IRIs)),
          throw(homekb_error(ambiguous, choice(Text, IRIs)))).

% An object phrase: the one individual it names, else the one entity.
phrase_ref(name(T), I) :- !,
    name_candidates(individual, T, Is),
    (   Is = [I]
    ->  true
    ;   Is = [_, _|_]
    ->  throw(homekb_error(ambiguous, choice(T, Is)))
    ;   name_candidates(any, T, All),
        (   All = [I] -> true
        ;   All == [] -> throw(homekb_error(not_found, unknown_name(any, T)))
        ;   throw(homekb_error(ambiguous, choice(T, All)))
        )
    ).
phrase_ref(Ref, I) :- kind_ref(any, Ref, I).

ref_text(name(T), A) :- !, text_atom(T, A).
ref_text(prefixed(P, L), A) :- !, format(atom(A), '~w:~w', [P, L]).
ref_text(iri(I), A) :- !, text_atom(I, A).
ref_text(literal(L), A) :- lexical(L, A).

lexical(type(_, V), A) :- !, format(atom(A), '~w', [V]).
lexical(lang(_, V), A) :- !, format(atom(A), '~w', [V]).
lexical(V, A) :- format(atom(A), '~w', [V]).

bool_value(Arg, B) :-
    (   ref_text(Arg, A), downcase_atom(A, B0), memberchk(B0-B, [true-true, false-false, '1'-true, '0'-false])
    ->  true
    ;   throw(homekb_error(invalid_argument, not_bool(Arg)))
    ).

% A constant in the answer position: the answer must equal it.
answer_value(bool, Arg, V) :- !, bool_value(Arg, B), rdf_global_id(xsd:boolean, T), V = literal(type(T, B)).
answer_value(text, Arg, literal(A)) :- !, ref_text(Arg, A).
answer_value(_, literal(L), literal(L)) :- !.
answer_value(_, iri(I), I) :- !.
answer_value(_, prefixed(P, L), I) :- !, prefixed_iri(P, L, I).
answer_value(_, Ref, I) :- phrase_ref(Ref, I).

		 /*******************************
		 *           RUNNING            *
		 *******************************/

%   run(+Pred, +Values): one goal over IRIs and literals. Values bound by
%   earlier goals may be literals where an IRI is needed: the goal fails.
run(triple, [S, P, O]) :-               % a bound object must match, IRI or literal
    (   nonvar(O), O = literal(W)
    ->  rdf(S, P, literal(L)), literal_matches(L, W)
    ;   rdf(S, P, O)
    ).
run(instance_of, [I, C]) :-
    iri_or_var(I), iri_or_var(C),
    (   var(I), var(C)
    ->  named_individual(I), instance_of(I, C)
    ;   instance_of(I, C)
    ),
    named_class(C).
run(has_type, [I, C]) :-
    iri_or_var(I), iri_or_var(C),
    (   nonvar(I)
    ->  direct_type(I, C)
    ;   nonvar(C)
    ->  expr_instances(class(C), true, Is), member(I, Is)
    ;   named_individual(I), direct_type(I, C)
    ).
run(subclass_of, [A, B]) :-
    iri_or_var(A), iri_or_var(B),
    (   var(A), var(B) -> named_class(A) ; true ),
    subclass_of(A, B),
    named_class(A), named_class(B).
run(is_at, [O, P]) :-
    iri_or_var(O), iri_or_var(P),
    distinct(O-P, ( known_location(O, P, _)
                  ; home_iri(inRoom, R), holds(O, R, P)
                  )).
run(default_location, [O, P]) :-
    atom(O), iri_or_var(P),
    default_location(O, P, _).
run(usual_at, [P, O]) :-         % what a default puts at P: default_location/2 backwards
    atom(P), iri_or_var(O),
    usual_at(P, O).
run(label, [X, L0]) :-
    atom(X),
    as_label(L0, L),
    label_of(X, T0), text_atom(T0, T),
    value_eq(literal(T), L).
run(Pred, Vs) :-
    kb_query_method(Pred, Roles, Type), !,
    append(In, [Out], Vs),
    length(Roles, NR), length(In, NR),
    maplist(input_ok, Roles, In),
    method_answer(Pred, Type, In, V),
    value_eq(V, Out).

iri_or_var(X) :- ( var(X) -> true ; atom(X) ).

% as_label(+Given, -Label): a label given as text ("mug", as the text role resolves it)
% is the literal it must equal.
as_label(L, L) :- ( var(L) ; L = literal(_) ), !.
as_label(T, literal(A)) :- text_atom(T, A).

input_ok(Role, V) :-
    (   memberchk(Role, [text, kind, bool]) -> atomic(V) ; atom(V) ).

value_eq(V, X) :- var(X), !, X = V.
value_eq(literal(A), literal(B)) :- !, literal_matches(A, B).
value_eq(V, X) :- V == X.

direct_type(I, C) :-
    get_all_classes_of_individual(I, All0),
    exclude([X]>>rdf_equal(X, owl:'Thing'), All0, All),
    member(C, All),
    \+ ( member(D, All), D \== C, subclass_of(D, C), \+ subclass_of(C, D) ).

% method_answer(+Pred, +Type, +Inputs, -Value): each value of a method's answer.
method_answer(Pred, Type, In, V) :-
    method_goal(Pred, In, R),
    answer_member(Type, R, V).

answer_member(entities, Xs, X) :- member(X, Xs).
answer_member(literals, Xs, X) :- member(X, Xs).
answer_member(values, Xs, X) :- member(X, Xs).
answer_member(entity, X, X).
answer_member(text, T, literal(A)) :- text_atom(T, A).
answer_member(bool, B, literal(type(T, B))) :- rdf_global_id(xsd:boolean, T).

method_goal(get_all_classes_of_individual, [I], R) :- get_all_classes_of_individual(I, R).
method_goal(get_data_prop_values_of_indiv, [I, P], R) :- get_data_prop_values_of_indiv(I, P, R).
method_goal(get_first_type_of_individual, [I, D], R) :- get_first_type_of_individual(I, D, R).
method_goal(get_individuals_of_class, [C, D], R) :- get_individuals_of_class(C, D, R).
method_goal(get_object_property_of_individual, [I, P], R) :- get_object_property_of_individual(I, P, R).
method_goal(get_prop_values_of_indiv, [I, P], R) :-
    get_prop_values_of_indiv(I, P, R0),
    maplist([V0, V]>>( atom(V0) -> V = V0 ; V0 = literal(_) -> V = V0 ; V = literal(V0) ), R0, R).
method_goal(individual_belongs_to_class, [I, C], R) :- truth(individual_belongs_to_class(I, C), R).
method_goal(check_exists_class, [T], R) :- exists(class, T, R).
method_goal(check_individual_exists, [T], R) :- exists(individual, T, R).
method_goal(contains_a_data_property, [T], R) :- exists(data_property, T, R).
method_goal(contains_a_data_type, [T], R) :- exists(datatype, T, R).
method_goal(contains_an_individual, [T], R) :- exists(individual, T, R).
method_goal(contains_an_object_property, [T], R) :- exists(object_property, T, R).
method_goal(entity_exists, [T], R) :- exists(any, T, R).
method_goal(get_classes_name, [], R) :- get_classes_name(R).
method_goal(get_first_instance_of_class, [C], R) :- get_first_instance_of_class(C, R).
method_goal(get_immediate_super_class_of, [C], R) :- get_immediate_super_class_of(C, R).
method_goal(get_individuals_name, [], R) :- get_individuals_name(R).
method_goal(get_name_of_class_as_ontology, [T], R) :- get_name_of_class_as_ontology(T, R).
method_goal(get_one_class, [T], R) :- get_one_class(T, R).
method_goal(get_one_data_property, [T], R) :- get_one_data_property(T, R).
method_goal(get_one_data_type, [T], R) :- get_one_data_type(T, R).
method_goal(get_one_individual, [T], R) :- get_one_individual(T, R).
method_goal(get_one_object_property, [T], R) :- get_one_object_property(T, R).
method_goal(get_owl_datatype, [T], R) :- get_owl_datatype(T, R).
method_goal(get_range_of_data_property, [P], R) :- get_range_of_data_property(P, R).
method_goal(get_super_classes_of_class, [C, D], R) :- get_super_classes_of_class(C, D, R).
method_goal(room_of, [T], R) :- room_of(T, R), !.
method_goal(resolve, [T, K], R) :- resolve_name(K, T, R).
method_goal(candidates, [T, K], R) :- name_candidates(K, T, R).

truth(G, R) :- ( call(G) -> R = true ; R = false ).

exists(Kind, T, R) :- name_candidates(Kind, T, Is), ( Is == [] -> R = false ; R = true ).

		 /*******************************
		 *            TELL              *
		 *******************************/

%!  kb_tell_triples(+Statements, -Triples) is det.
%
%   The triples t(S, P, O) that Statements (goals of triple/3, has_type/2
%   and is_at/2, all ground) state: has_type(I, C) is I rdf:type C,
%   is_at(O, P) is O home:inRoom P when P is a room, else O home:isOn P.
%   Subjects given by IRI or prefixed name may be new individuals. Only
%   builds the triples: the caller writes them through the checked path.
kb_tell_triples(Goals, Triples) :-
    (   is_list(Goals), Goals \== []
    ->  true
    ;   throw(homekb_error(invalid_argument, tell_empty))
    ),
    foldl(tell_triple, Goals, Triples0, 1, _),
    append(Triples0, Triples).

tell_triple(G, Ts, N, N1) :-
    N1 is N + 1,
    (   G = g(Pred, Args), atom(Pred), is_list(Args)
    ->  length(Args, A)
    ;   throw(homekb_error(invalid_argument, query_goal(N, '?', not_a_goal)))
    ),
    (   memberchk(Pred/A, [triple/3, has_type/2, is_at/2])
    ->  true
    ;   memberchk(Pred, [triple, has_type, is_at])
    ->  ( Pred == triple -> W = 3 ; W = 2 ),
        throw(homekb_error(invalid_argument, query_goal(N, Pred/A, arity(W))))
    ;   throw(homekb_error(invalid_argument, query_goal(N, Pred/A, not_tellable)))
    ),
    (   nth1(K, Args, var(V))
    ->  text_atom(V, VA),
        throw(homekb_error(invalid_argument, query_goal(N, Pred/A, needs_name(K, VA))))
    ;   true
    ),
    catch(tell_goal(Pred, Args, Ts),
          homekb_error(Code, Detail),
          throw(homekb_error(Code, query_goal(N, Pred/A, Detail)))).

tell_goal(triple, [S0, P0, O0], [t(S, P, O)]) :-
    tell_subject(S0, S),
    resolve_arg(property, triple, P0, P),
    tell_object(P, O0, O).
tell_goal(has_type, [I0, C0], [t(I, T, C)]) :-
    tell_subject(I0, I),
    rdf_equal(rdf:type, T),
    arg_in(2, kind_ref(class, C0, C)).
tell_goal(is_at, [O0, P0], [t(O, Prop, P)]) :-
    tell_subject(O0, O),
    arg_in(2, kind_ref(individual, P0, P)),
    (   home_iri('Room', Room), instance_of(P, Room)
    ->  home_iri(inRoom, Prop)
    ;   home_iri(isOn, Prop)
    ).

arg_in(K, Goal) :-
    catch(Goal, homekb_error(Code, D), throw(homekb_error(Code, arg(K, D)))).

% A subject by IRI or prefixed name may be new; a name must be known.
tell_subject(iri(I), A) :- !, text_atom(I, A).
tell_subject(prefixed(P, L), I) :- !, arg_in(1, prefixed_iri(P, L, I)).
tell_subject(Ref, I) :- arg_in(1, resolve_arg(subject, tell, Ref, I)).

tell_object(_, literal(L), literal(L)) :- !.
tell_object(_, iri(I), A) :- !, text_atom(I, A).
tell_object(_, prefixed(Pf, L), I) :- !, arg_in(3, prefixed_iri(Pf, L, I)).
tell_object(P, name(T), literal(A)) :- data_property(P), !, text_atom(T, A).
tell_object(P, Ref, O) :-
    memberchk(P0, [rdf:type, rdfs:subClassOf, owl:equivalentClass, owl:disjointWith]),
    rdf_global_id(P0, P), !,
    arg_in(3, kind_ref(class, Ref, O)).
tell_object(_, Ref, O) :- arg_in(3, resolve_arg(object, tell, Ref, O)).

		 /*******************************
		 *           MESSAGES           *
		 *******************************/

%!  kb_query_error_message(+Detail, -Message) is det.
%
%   The one-line sentence for a query error: which goal, which predicate,
%   what is wrong ("goal 2, has_type/2: 'salad bowl' is ambiguous: the
%   class home:SaladBowl or the individual hw:salad_bowl").
kb_query_error_message(query_goal(N, PA, What), Msg) :- !,
    what_text(What, W),
    (   PA == '?'
    ->  format(string(Msg), "goal ~w: ~s", [N, W])
    ;   format(string(Msg), "goal ~w, ~w: ~s", [N, PA, W])
    ).
kb_query_error_message(query_empty, "a query needs at least one goal") :- !.
kb_query_error_message(tell_empty, "tell needs at least one statement") :- !.
kb_query_error_message(query_limit(L), Msg) :- !,
    format(string(Msg), "the row limit must be a non-negative integer, not ~q", [L]).
kb_query_error_message(query_too_big(What, N, Max), Msg) :- !,
    format(string(Msg), "too many ~w: ~w (at most ~w)", [What, N, Max]).
kb_query_error_message(bad_variable(V), Msg) :- !,
    format(string(Msg), "a variable name must be text, not ~q", [V]).
kb_query_error_message(D, Msg) :-
    what_text(D, Msg).

what_text(unknown_predicate, S) :- !,
    findall(P/A, ( spec(P, Ms), length(Ms, A) ), PAs0), sort(PAs0, PAs),
    length(PAs, NP),
    format(string(S), "not a query predicate (there are ~w: type help. or see prolog/README.md)", [NP]).
what_text(arity(W), S) :- !, format(string(S), "takes ~w argument(s)", [W]).
what_text(not_a_goal, "not a goal: expected a predicate with arguments") :- !.
what_text(not_tellable, "cannot be told: tell takes triple/3, has_type/2 and is_at/2") :- !.
what_text(needs_name(K, V), S) :- !,
    format(string(S), "argument ~w: the variable ~w must be a name here (or bound by an earlier goal)", [K, V]).
what_text(arg(K, D), S) :- !, what_text(D, S0), format(string(S), "argument ~w: ~s", [K, S0]).
what_text(choice(T, IRIs), S) :- !,
    maplist(choice_word, IRIs, Ws),
    atomic_list_concat(Ws, ' or the ', L),
    format(string(S), "'~w' is ambiguous: the ~w", [T, L]).
what_text(not_a_term(T), S) :- !, format(string(S), "~q is not a name, IRI, literal or variable", [T]).
what_text(bad_kind(K), S) :- !,
    format(string(S), "'~w' is not a kind (any, class, individual, property, object_property, data_property, datatype)", [K]).
what_text(not_bool(A), S) :- !, format(string(S), "expected true or false, got ~q", [A]).
what_text(D, S) :- error_message(D, S).

choice_word(I, W) :-
    (   entity_kind(I, K0) -> true ; K0 = entity ),
    atomic_list_concat(Ws, '_', K0), atomic_list_concat(Ws, ' ', K),
    (   rdf_global_id(P:L, I), atom(L), L \== ''
    ->  format(atom(Short), '~w:~w', [P, L])
    ;   Short = I
    ),
    format(atom(W), '~w ~w', [K, Short]).
