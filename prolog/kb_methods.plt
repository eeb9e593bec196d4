:- use_module(kb_methods).
:- use_module(kb_store).
:- use_module(library(semweb/rdf_db)).

/** <test> kb_methods: the thesis's Tables 2.1 (reasoning) and 2.2 (access)

Every exported method over fixtures/mini.ttl (prefix t).
*/

:- rdf_register_prefix(t, 'https://w3id.org/homekb/test#').

:- begin_tests(kb_methods,
               [ setup(kb_load_file('fixtures/mini.ttl', test_mini, _)),
                 cleanup(kb_drop_graph(test_mini))
               ]).

:- rdf_meta
    g(t, -),
    m(t, -).

g(X, X).

% m(+Goal, -Result): call Goal (prefixed names expanded) with Result as its
% last argument, after syncing the reasoner's tables with the store.
m(Goal, Result) :-
    kb_sync,
    call(Goal, Result).

		 /*******************************
		 *     TABLE 2.1: REASONING     *
		 *******************************/

test(get_all_classes_of_individual, Cs == Exp) :-
    m(get_all_classes_of_individual(t:milk), Cs),
    g([owl:'Thing', t:'Drink', t:'Graspable', t:'KitchenThing', t:'Milk',
       t:'NotFurniture', t:'Object'], Exp0), sort(Exp0, Exp).
test(get_all_classes_of_untyped_individual, Cs == Exp) :-
    m(get_all_classes_of_individual(t:book), Cs),   % typed by isOn's domain
    g([owl:'Thing', t:'NotFurniture', t:'Object'], Exp0), sort(Exp0, Exp).
test(get_all_classes_of_unknown_individual, Cs == []) :-
    m(get_all_classes_of_individual(t:nobody), Cs).

test(get_data_prop_values_of_indiv_boolean, Vs == Exp) :-
    m(get_data_prop_values_of_indiv(t:milk, t:graspable), Vs),
    g([literal(type(xsd:boolean, true))], Exp).
test(get_data_prop_values_of_indiv_string, Vs == [literal(white)]) :-
    m(get_data_prop_values_of_indiv(t:milk, t:colour), Vs).
test(get_data_prop_values_of_indiv_none, Vs == []) :-
    m(get_data_prop_values_of_indiv(t:book, t:colour), Vs).

test(get_equivalent_classes_direct_is_told, Cs == Exp) :-
    m(get_equivalent_classes_of_class_expression(class(t:'Mug'), true), Cs),
    g([t:'DrinkingMug'], Exp).
test(get_equivalent_classes_all_is_inferred, Cs == Exp) :-
    m(get_equivalent_classes_of_class_expression(class(t:'Mug'), false), Cs),
    g([t:'DrinkingMug', t:'Mug'], Exp).
test(get_equivalent_classes_of_expression, [D, A] == [Exp, Exp]) :-
    m(get_equivalent_classes_of_class_expression(or([class(t:'Furniture'), class(t:'Room')]), true), D),
    m(get_equivalent_classes_of_class_expression(or([class(t:'Furniture'), class(t:'Room')]), false), A),
    g([t:'Location'], Exp).
test(get_equivalent_classes_inferred_from_other_spelling, Cs == Exp) :-
    m(get_equivalent_classes_of_class_expression(or([class(t:'Room'), class(t:'Furniture')]), false), Cs),
    g([t:'Location'], Exp).
% BUG: kb_methods told_equivalent/2 matches the told expression term exactly,
% so a union written in the other order ("Room or Furniture") is not the told
% "Furniture or Room" when Direct = true (OWL unions are sets).
test(get_equivalent_classes_direct_ignores_operand_order,
     [ Cs == Exp ]) :-
    m(get_equivalent_classes_of_class_expression(or([class(t:'Room'), class(t:'Furniture')]), true), Cs),
    g([t:'Location'], Exp).
test(get_equivalent_classes_only_itself, [D, A] == [[], Exp]) :-
    m(get_equivalent_classes_of_class_expression(class(t:'Cup'), true), D),
    m(get_equivalent_classes_of_class_expression(class(t:'Cup'), false), A),
    g([t:'Cup'], Exp).              % the class's own node, as in the OWL API

test(get_first_type_of_individual_direct, [Milk, Table, Book] == Exp) :-
    m(get_first_type_of_individual(t:milk, true), Milk),
    m(get_first_type_of_individual(t:table1, true), Table),
    m(get_first_type_of_individual(t:book, true), Book),
    g([t:'Milk', t:'Table', t:'Object'], Exp).
test(get_first_type_of_individual_all_most_specific_first, C == Exp) :-
    m(get_first_type_of_individual(t:milk, false), C),
    g(t:'Milk', Exp).
test(get_first_type_of_individual_equivalent_types) :-
    m(get_first_type_of_individual(t:mug, true), C),
    g([t:'Mug', t:'DrinkingMug'], Either),
    assertion(memberchk(C, Either)).
test(get_first_type_of_individual_only_thing, fail) :-
    m(get_first_type_of_individual(t:thing1, true), _).

test(get_individuals_of_class, [D, A] == [ExpD, ExpA]) :-
    m(get_individuals_of_class(t:'Cup', true), D),
    m(get_individuals_of_class(t:'Cup', false), A),
    g([t:cup1], ExpD),
    g([t:cup1, t:mug], ExpA).
test(get_individuals_of_defined_class, Is == Exp) :-
    m(get_individuals_of_class(t:'Graspable', false), Is),
    g([t:milk, t:mug], Exp).

test(get_instances_of_class_expression, Is == Exp) :-
    m(get_instances_of_class_expression(and([class(t:'Object'), some(t:isOn, class(t:'Furniture'))]), false), Is),
    g([t:book, t:cup1, t:milk], Exp).
test(get_instances_of_class_expression_direct, Is == Exp) :-
    m(get_instances_of_class_expression(class(t:'Object'), true), Is),
    g([t:book], Exp).

test(get_object_property_of_individual_transitive, Os == Exp) :-
    m(get_object_property_of_individual(t:milk, t:locatedIn), Os),
    g([t:kitchen, t:table1], Exp).
test(get_object_property_of_individual_inverse, Os == Exp) :-
    m(get_object_property_of_individual(t:table1, t:holdsItem), Os),
    g([t:cup1, t:milk], Exp).
test(get_object_property_of_individual_none, Os == []) :-
    m(get_object_property_of_individual(t:shelf1, t:locatedIn), Os).

test(get_prop_values_of_indiv_data, Vs == [literal(red)]) :-
    m(get_prop_values_of_indiv(t:mug, t:colour), Vs).
test(get_prop_values_of_indiv_object, Vs == Exp) :-
    m(get_prop_values_of_indiv(t:cup1, t:isOn), Vs),   % stated as table1 holdsItem cup1
    g([t:table1], Exp).
test(get_prop_values_of_indiv_annotation, Vs == [literal(kitchen)]) :-
    m(get_prop_values_of_indiv(t:kitchen, rdfs:label), Vs).

test(get_super_classes_of_class_expression, [D, A] == [ExpD, ExpA]) :-
    m(get_super_classes_of_class_expression(class(t:'Milk'), true), D),
    m(get_super_classes_of_class_expression(class(t:'Milk'), false), A),
    g([t:'Drink'], ExpD),
    g([owl:'Thing', t:'Drink', t:'NotFurniture', t:'Object'], ExpA0), sort(ExpA0, ExpA).
test(get_super_classes_of_restriction, Cs == Exp) :-
    m(get_super_classes_of_class_expression(some(t:isOn, class(t:'Table')), true), Cs),
    g([t:'Object'], Exp).

test(get_sub_classes_of_class_expression, [D, A] == [ExpD, ExpA]) :-
    m(get_sub_classes_of_class_expression(class(t:'Drink'), true), D),
    m(get_sub_classes_of_class_expression(class(t:'Cup'), false), A),
    g([t:'Milk'], ExpD),
    g([t:'DrinkingMug', t:'Mug'], ExpA).
test(get_sub_classes_of_defined_union, Cs == Exp) :-
    m(get_sub_classes_of_class_expression(class(t:'Location'), true), Cs),
    g([t:'Furniture', t:'Room'], Exp).

test(individual_belongs_to_class) :-
    kb_sync,
    rdf_global_id(t:milk, M), rdf_global_id(t:'Graspable', G),
    rdf_global_id(t:cup1, C), rdf_global_id(t:'KitchenThing', K),
    individual_belongs_to_class(M, G),
    individual_belongs_to_class(C, K).
test(individual_belongs_to_class_not, fail) :-
    kb_sync,
    rdf_global_id(t:thing1, I), rdf_global_id(t:'Graspable', G),
    individual_belongs_to_class(I, G).
test(individual_belongs_to_class_is_semidet, Sols == 1) :-
    kb_sync,
    rdf_global_id(t:milk, M), rdf_global_id(t:'Object', O),
    aggregate_all(count, individual_belongs_to_class(M, O), Sols).

		 /*******************************
		 *      TABLE 2.2: ACCESS       *
		 *******************************/

:- rdf_meta
    yes(t),
    no(t).

yes(Goal) :- kb_sync, assertion(call(Goal)).
no(Goal)  :- kb_sync, assertion(\+ call(Goal)).

test(check_exists_class) :-
    yes(check_exists_class(t:'Cup')),
    yes(check_exists_class(t:'Location')),
    no(check_exists_class(t:milk)),
    no(check_exists_class(t:'Nope')).
test(check_individual_exists) :-
    yes(check_individual_exists(t:milk)),
    yes(check_individual_exists(t:book)),   % untyped but an owl:NamedIndividual
    no(check_individual_exists(t:'Cup')),
    no(check_individual_exists(t:nobody)).
test(contains_an_individual) :-
    yes(contains_an_individual(t:kitchen)),
    no(contains_an_individual(t:'Kitchen')).
test(contains_a_data_property) :-
    yes(contains_a_data_property(t:graspable)),
    yes(contains_a_data_property(t:colour)),
    no(contains_a_data_property(t:isOn)).
test(contains_an_object_property) :-
    yes(contains_an_object_property(t:isOn)),
    yes(contains_an_object_property(t:holdsItem)),
    no(contains_an_object_property(t:graspable)).
test(contains_a_data_type) :-
    yes(contains_a_data_type(xsd:boolean)),
    yes(contains_a_data_type(xsd:integer)),
    no(contains_a_data_type(t:'Cup')).
test(entity_exists) :-
    yes(entity_exists(t:'Cup')),
    yes(entity_exists(t:milk)),
    yes(entity_exists(t:isOn)),
    no(entity_exists(t:'Nope')).

test(get_classes_name, Cs == Exp) :-
    get_classes_name(Cs0), sort(Cs0, Cs),
    g([owl:'Thing', t:'Book', t:'Broken', t:'Cabinet', t:'Cup', t:'Drink', t:'DrinkingMug',
       t:'Furniture', t:'Graspable', t:'Kitchen', t:'KitchenThing', t:'Location', t:'Milk',
       t:'Mug', t:'NotFurniture', t:'Object', t:'Room', t:'Shelf', t:'Table'], Exp0),
    sort(Exp0, Exp).
test(get_individuals_name, Is == Exp) :-
    get_individuals_name(Is0), sort(Is0, Is),
    g([t:book, t:cabinet1, t:cup1, t:kitchen, t:milk, t:mug, t:shelf1, t:table1, t:thing1], Exp0),
    sort(Exp0, Exp).

test(get_first_instance_of_class_stated, I == Exp) :-
    m(get_first_instance_of_class(t:'Cup'), I),
    g(t:cup1, Exp).
test(get_first_instance_of_class_inferred, [O, L] == Exp) :-
    m(get_first_instance_of_class(t:'Object'), O),      % nothing is typed Object
    m(get_first_instance_of_class(t:'Location'), L),
    g([t:book, t:cabinet1], Exp).
test(get_first_instance_of_class_none, fail) :-
    m(get_first_instance_of_class(t:'Book'), _).

test(get_immediate_super_class_of, [M, K] == Exp) :-
    m(get_immediate_super_class_of(t:'Milk'), M),
    m(get_immediate_super_class_of(t:'Kitchen'), K),
    g([t:'Drink', t:'Room'], Exp).
test(get_immediate_super_class_of_top, fail) :-
    m(get_immediate_super_class_of(t:'Object'), _).

test(get_super_classes_of_class_told, [D, A] == [ExpD, ExpA]) :-
    m(get_super_classes_of_class(t:'Milk', true), D),
    m(get_super_classes_of_class(t:'Milk', false), A),
    g([t:'Drink'], ExpD),
    g([t:'Drink', t:'Object'], ExpA).
test(get_super_classes_of_class_skips_restrictions, Cs == Exp) :-
    m(get_super_classes_of_class(t:'Mug', true), Cs),  % Mug ⊑ hasDefaultLocation some Cabinet too
    g([t:'Cup'], Exp).

test(get_range_of_data_property, [G, C] == [Exp, []]) :-
    m(get_range_of_data_property(t:graspable), G),
    m(get_range_of_data_property(t:colour), C),
    g([xsd:boolean], Exp).

test(get_owl_literal_of_datatype_boolean, L == Exp) :-
    rdf_global_id(xsd:boolean, B),
    get_owl_literal_of_datatype("true", B, L),
    g(literal(type(xsd:boolean, true)), Exp).
test(get_owl_literal_of_datatype_numbers, [I, D] == [ExpI, ExpD]) :-
    rdf_global_id(xsd:integer, XI), rdf_global_id(xsd:decimal, XD),
    get_owl_literal_of_datatype('42', XI, I),
    get_owl_literal_of_datatype("4.2", XD, D),
    g(literal(type(xsd:integer, '42')), ExpI),
    g(literal(type(xsd:decimal, '4.2')), ExpD).
test(get_owl_literal_of_datatype_bad_boolean,
     throws(homekb_error(invalid_argument, bad_literal(yes, _)))) :-
    rdf_global_id(xsd:boolean, B),
    get_owl_literal_of_datatype(yes, B, _).
test(get_owl_literal_of_datatype_bad_integer,
     throws(homekb_error(invalid_argument, bad_literal('4.2', _)))) :-
    rdf_global_id(xsd:integer, I),
    get_owl_literal_of_datatype('4.2', I, _).
test(get_owl_literal_of_datatype_bad_double,
     throws(homekb_error(invalid_argument, bad_literal(abc, _)))) :-
    rdf_global_id(xsd:double, D),
    get_owl_literal_of_datatype(abc, D, _).
test(get_owl_literal_of_datatype_string, L == Exp) :-
    rdf_global_id(xsd:string, S),
    get_owl_literal_of_datatype("any text, 42", S, L),
    g(literal(type(xsd:string, 'any text, 42')), Exp).

test(get_one_class, [A, B] == Exp) :-
    get_one_class(beverage, A),
    get_one_class("Drinking mug", B),
    g([t:'Drink', t:'DrinkingMug'], Exp).
test(get_one_class_unknown, throws(homekb_error(not_found, _))) :-
    get_one_class(spaceship, _).
test(get_one_individual, I == Exp) :-
    get_one_individual(kitchen, I),
    g(t:kitchen, Exp).
test(get_one_individual_not_a_class, throws(homekb_error(not_found, _))) :-
    get_one_individual(beverage, _).
test(get_one_data_property, P == Exp) :-
    get_one_data_property(colour, P),
    g(t:colour, Exp).
test(get_one_object_property, P == Exp) :-
    get_one_object_property("holds item", P),
    g(t:holdsItem, Exp).
test(get_one_object_property_wrong_kind, throws(homekb_error(not_found, _))) :-
    get_one_object_property(colour, _).
test(get_one_data_type, [A, B] == Exp) :-
    get_one_data_type(boolean, A),
    get_owl_datatype(integer, B),
    g([xsd:boolean, xsd:integer], Exp).
test(get_name_of_class_as_ontology, [A, B] == ['DrinkingMug', 'Drink']) :-
    get_name_of_class_as_ontology("drinking mug", A),
    get_name_of_class_as_ontology(beverage, B).
test(get_name_of_class_as_ontology_unknown, throws(homekb_error(not_found, _))) :-
    get_name_of_class_as_ontology("flying saucer", _).

:- end_tests(kb_methods).
