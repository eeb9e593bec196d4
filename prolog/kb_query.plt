:- use_module(kb_query).
:- use_module(kb_store).
:- use_module(library(semweb/rdf_db)).
:- use_module(library(lists)).

/** <test> kb_query: the query language over goal data

Fixture: fixtures/query.ttl (home: and hw: names; "salad bowl" names a class
and an individual, "chair" two individuals).
*/

:- begin_tests(kb_query,
               [ setup(kb_load_file('fixtures/query.ttl', test_query, _)),
                 cleanup(kb_drop_graph(test_query))
               ]).

:- rdf_meta
    g(r, -).

g(X, X).

% rows(+Goals, -Vars, -Rows): all rows, sorted.
rows(Goals, Vars, Rows) :-
    kb_query(Goals, 1000, Vars, Rows0, false),
    msort(Rows0, Rows).

% error(+Goals, -Code, -Message): the query's error, as the API words it.
error(Goals, Code, Msg) :-
    catch(( kb_query(Goals, 10, _, _, _), Code = none, Msg = "" ),
          homekb_error(Code, D),
          kb_query_error_message(D, Msg)).

test(instance_of_by_label, Rows == [[K]]) :-
    g(hw:kitchen, K),
    rows([g(instance_of, [var('X'), name("room")])], ['X'], Rows).

test(instance_of_prefixed_and_iri, Rows == [[B]]) :-
    g(hw:salad_bowl, B),
    g(home:'Object', O),
    rows([g(instance_of, [var('X'), prefixed(home, 'Bowl')]),
          g(instance_of, [var('X'), iri(O)])], ['X'], Rows).

test(has_type_is_most_specific, Rows == [[S]]) :-
    g(home:'SaladBowl', S),
    rows([g(has_type, [name("salad bowl"), var('C')])], ['C'], Rows).

test(class_position_takes_the_class, Rows == [[T], [B], [O], [S]]) :-
    g(home:'SaladBowl', S), g(home:'Bowl', B), g(home:'Object', O), g(owl:'Thing', T),
    rows([g(subclass_of, [name("salad bowl"), var('C')])], ['C'], Rows0),
    include([[C]]>>memberchk(C, [S, B, O, T]), Rows0, Rows).

test(object_phrase_means_the_individual, Rows == [[G]]) :-
    g(home:colour, P),
    G = literal(green),
    rows([g(triple, [name("salad bowl"), iri(P), var('V')])], ['V'], Rows).

test(two_individuals_are_a_named_choice, [Code, Msg] == [ambiguous, "goal 1, label/2: argument 1: 'chair' is ambiguous: the individual hw:chair_1 or the individual hw:chair_2"]) :-
    error([g(label, [name(chair), var('L')])], Code, Msg).

test(is_at_and_conjunction, Rows == [[B, C]]) :-
    g(hw:salad_bowl, B), g(hw:chair_1, C),
    rows([g(instance_of, [var('X'), name("bowl")]), g(is_at, [var('X'), var('P')])], ['X', 'P'], Rows).

test(is_at_a_room, Rows == [[K]]) :-
    g(hw:kitchen, K),
    rows([g(is_at, [name("kitchen cabinet"), var('P')])], ['P'], Rows).

test(default_location, Rows == [[C]]) :-
    g(hw:kitchen_cabinet, C),
    rows([g(default_location, [name("salad bowl"), var('P')])], ['P'], Rows).

test(label, Rows == [[literal('salad bowl')]]) :-
    rows([g(label, [prefixed(hw, salad_bowl), var('L')])], ['L'], Rows).

test(label_given_as_text, Rows == [[]]) :-
    rows([g(label, [prefixed(hw, salad_bowl), name("salad bowl")])], _, Rows).

test(label_given_as_text_that_differs, Rows == []) :-
    rows([g(label, [prefixed(hw, salad_bowl), name("kitchen")])], _, Rows).

test(bound_iri_object_must_match, Rows == [[B]]) :-
    g(hw:salad_bowl, B),
    rows([g(triple, [var('X'), prefixed(rdf, type), prefixed(home, 'SaladBowl')])], ['X'], Rows).

test(literal_object, Rows == [[B]]) :-
    g(hw:salad_bowl, B),
    rows([g(triple, [var('S'), prefixed(home, colour), literal(green)])], ['S'], Rows).

test(underscore_variables_not_reported, Vars-Rows == ['C']-[[S]]) :-
    g(home:'SaladBowl', S),
    rows([g(instance_of, [var('_X'), name("bowl")]), g(has_type, [var('_X'), var('C')])], Vars, Rows).

test(limit_truncates, [N, T] == [1, true]) :-
    kb_query([g(instance_of, [var('X'), name("furniture")])], 1, _, Rows, T),
    length(Rows, N).

test(method_list_answer_one_row_each, true(memberchk([B], Rows))) :-
    g(home:'Bowl', B),
    rows([g(get_all_classes_of_individual, [name("salad bowl"), var('C')])], ['C'], Rows).

test(method_bool_answer, Rows == [[literal(type(T, true))]]) :-
    g(xsd:boolean, T),
    rows([g(individual_belongs_to_class, [name("salad bowl"), name(object), var('B')])], ['B'], Rows).

test(method_bool_given, Rows == [[]]) :-
    rows([g(check_exists_class, [name("unicorn"), name(false)])], [], Rows).

test(method_entity_answer_fails_on_none, Rows == []) :-
    rows([g(room_of, [name("salad bowl"), var('R')])], ['R'], Rows).

test(unknown_predicate, Code == invalid_argument) :-
    error([g(shell, [name(ls)])], Code, Msg),
    sub_string(Msg, 0, _, _, "goal 1, shell/1: not a query predicate").

test(wrong_arity, [Code, Msg] == [invalid_argument, "goal 2, has_type/1: takes 2 argument(s)"]) :-
    error([g(instance_of, [var('X'), name(bowl)]), g(has_type, [var('X')])], Code, Msg).

test(variable_where_a_name_is_needed, [Code, Msg] == [invalid_argument, "goal 1, default_location/2: argument 1: the variable X must be a name here (or bound by an earlier goal)"]) :-
    error([g(default_location, [var('X'), var('P')])], Code, Msg).

test(bound_by_an_earlier_goal_is_fine, Rows == [[B, C]]) :-
    g(hw:salad_bowl, B), g(hw:kitchen_cabinet, C),
    rows([g(has_type, [var('X'), name("salad bowl")]), g(default_location, [var('X'), var('P')])], ['X', 'P'], Rows).

test(unknown_name, [Code, Msg] == [not_found, "goal 1, has_type/2: argument 1: unknown individual 'unicorn'"]) :-
    error([g(has_type, [name(unicorn), var('C')])], Code, Msg).

test(not_a_term, Code == invalid_argument) :-
    error([g(has_type, [foo(bar), var('C')])], Code, _).

test(tell_triples, Ts == [t(N, Type, Bowl), t(N, IsOn, C), t(N, InRoom, K)]) :-
    g(hw:new_bowl, N), g(rdf:type, Type), g(home:'Bowl', Bowl), g(home:isOn, IsOn),
    g(hw:chair_1, C), g(home:inRoom, InRoom), g(hw:kitchen, K),
    kb_tell_triples([g(has_type, [prefixed(hw, new_bowl), name(bowl)]),
                     g(is_at, [prefixed(hw, new_bowl), prefixed(hw, chair_1)]),
                     g(is_at, [prefixed(hw, new_bowl), name(kitchen)])], Ts).

test(tell_needs_ground, [Code, Msg] == [invalid_argument, "goal 1, has_type/2: argument 2: the variable C must be a name here (or bound by an earlier goal)"]) :-
    catch(kb_tell_triples([g(has_type, [name("salad bowl"), var('C')])], _), homekb_error(Code, D), true),
    kb_query_error_message(D, Msg).

test(tell_only_statements, Code == invalid_argument) :-
    catch(kb_tell_triples([g(instance_of, [name("salad bowl"), name(bowl)])], _), homekb_error(Code, _), true).

:- end_tests(kb_query).
