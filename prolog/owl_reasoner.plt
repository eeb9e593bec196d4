:- use_module(owl_reasoner).
:- use_module(kb_store).
:- use_module(library(semweb/rdf_db)).
:- use_module(library(lists)).

/** <test> owl_reasoner: OWL inference over fixtures/mini.ttl and fixtures/reasoner_extra.ttl

mini.ttl (prefix t) has one of each construct the home ontology uses;
reasoner_extra.ttl (prefix x) adds equivalence chains, class axioms with
only / min / max / hasValue, a symmetric property, numeric data values and
domain / range typing through an inverse and a sub-property.

Every helper syncs first: the reasoner's tables are keyed to the store
generation, and the fixture was loaded by the unit's setup.
*/

:- rdf_register_prefix(t, 'https://w3id.org/homekb/test#').
:- rdf_register_prefix(x, 'https://w3id.org/homekb/testx#').

		 /*******************************
		 *          mini.ttl            *
		 *******************************/

:- begin_tests(owl_reasoner_mini,
               [ setup(kb_load_file('fixtures/mini.ttl', test_mini, _)),
                 cleanup(kb_drop_graph(test_mini))
               ]).

:- rdf_meta
    g(t, -),
    sub(r, r),
    inst(r, r),
    insts(r, -),
    types(r, -),
    hv(r, r, r),
    hv_all(r, r, -),
    dv(r, r, o),
    ce(r, t),
    ces(t, -),
    subsumed(t, t),
    disjoint(t, t),
    subs(t, +, -),
    supers(t, +, -),
    equivs(t, -),
    einsts(t, +, -).

% g(+Term, -Expanded): Term with its prefixed names expanded (at compile time).
g(X, X).

sub(C, D)           :- kb_sync, subclass_of(C, D).
inst(I, C)          :- kb_sync, instance_of(I, C), !.
insts(C, Is)        :- kb_sync, findall(I, instance_of(I, C), Is0), sort(Is0, Is).
types(I, Cs)        :- kb_sync, findall(C, instance_of(I, C), Cs0), sort(Cs0, Cs).
hv(S, P, O)         :- kb_sync, holds(S, P, O), !.
hv_all(S, P, Os)    :- kb_sync, findall(O, holds(S, P, O), Os0), sort(Os0, Os).
dv(S, P, literal(L)) :- kb_sync, data_value(S, P, L), !.
ce(I, E)            :- kb_sync, ce_instance(I, E), !.
ces(E, Is)          :- kb_sync, findall(I, (ce_instance(I, E), atom(I)), Is0), sort(Is0, Is).
subsumed(E, F)      :- kb_sync, ce_subsumed(E, F), !.
disjoint(E, F)      :- kb_sync, ce_disjoint(E, F), !.
subs(E, D, Cs)      :- kb_sync, expr_subclasses(E, D, Cs).
supers(E, D, Cs)    :- kb_sync, expr_superclasses(E, D, Cs).
equivs(E, Cs)       :- kb_sync, expr_equivalents(E, Cs).
einsts(E, D, Is)    :- kb_sync, expr_instances(E, D, Is).

% --- named hierarchy, through equivalentClass

test(subclass_through_equivalent_class) :-
    sub(t:'DrinkingMug', t:'Cup'),          % DrinkingMug ≡ Mug ⊑ Cup
    sub(t:'DrinkingMug', t:'Object'),       % ... ⊑ Object
    sub(t:'Mug', t:'DrinkingMug'),
    sub(t:'DrinkingMug', t:'Mug').
test(subclass_is_reflexive_and_reaches_thing) :-
    sub(t:'Cup', t:'Cup'),
    sub(t:'Cup', owl:'Thing').
test(subclass_not_downwards, fail) :-
    sub(t:'Cup', t:'Mug').
test(subclass_not_across_branches, fail) :-
    sub(t:'Drink', t:'Furniture').
test(equivalent_class_both_ways) :-
    rdf_global_id(t:'Mug', M), rdf_global_id(t:'DrinkingMug', D),
    kb_sync,
    equivalent_class(M, D), equivalent_class(D, M), !.
test(equivalent_class_not_for_plain_subclass, fail) :-
    rdf_global_id(t:'Mug', M), rdf_global_id(t:'Cup', C),
    kb_sync,
    equivalent_class(M, C).

% --- defined classes

test(graspable_intersection_with_has_value, Is == Exp) :-
    insts(t:'Graspable', Is),               % Object and graspable value true
    g([t:milk, t:mug], Exp).
test(graspable_false_is_not_graspable, fail) :-
    inst(t:thing1, t:'Graspable').
test(graspable_is_below_object) :-
    sub(t:'Graspable', t:'Object').
test(location_union, Is == Exp) :-
    insts(t:'Location', Is),                % Furniture or Room
    g([t:cabinet1, t:kitchen, t:shelf1, t:table1], Exp).
test(location_union_gives_subclasses) :-
    sub(t:'Cabinet', t:'Location'),
    sub(t:'Kitchen', t:'Location'),
    \+ sub(t:'Cup', t:'Location').
test(not_furniture_complement, Is == Exp) :-
    insts(t:'NotFurniture', Is),            % Objects and Rooms are disjoint with Furniture
    g([t:book, t:cup1, t:kitchen, t:milk, t:mug], Exp).
test(not_furniture_subclasses_by_disjointness) :-
    sub(t:'Room', t:'NotFurniture'),
    sub(t:'Drink', t:'NotFurniture'),
    \+ sub(t:'Table', t:'NotFurniture').
test(not_furniture_open_world, fail) :-
    inst(t:thing1, t:'NotFurniture').       % nothing says thing1 is not Furniture
test(kitchen_thing_has_value_on_transitive_property, Is == Exp) :-
    insts(t:'KitchenThing', Is),            % locatedIn value kitchen
    g([t:cabinet1, t:cup1, t:milk, t:table1], Exp).
test(kitchen_thing_not_for_shelf_book, fail) :-
    inst(t:book, t:'KitchenThing').

% --- domain and range

test(domain_types_untyped_subject) :-
    inst(t:book, t:'Object').               % book isOn shelf1, isOn domain Object
test(types_of_untyped_subject, Cs == Exp) :-
    types(t:book, Cs),
    g([owl:'Thing', t:'NotFurniture', t:'Object'], Exp0), sort(Exp0, Exp).
test(range_through_inverse_and_domain) :-
    inst(t:table1, t:'Furniture'),
    inst(t:cup1, t:'Object').               % table1 holdsItem cup1 = cup1 isOn table1
test(range_does_not_type_subject, fail) :-
    inst(t:book, t:'Furniture').

% --- object property values

test(inverse_property) :-
    hv(t:table1, t:holdsItem, t:milk),      % milk isOn table1
    hv(t:cup1, t:isOn, t:table1).           % table1 holdsItem cup1
test(inverse_values, Os == Exp) :-
    hv_all(t:table1, t:holdsItem, Os),
    g([t:cup1, t:milk], Exp).
test(transitive_through_sub_properties, Os == Exp) :-
    hv_all(t:milk, t:locatedIn, Os),        % isOn table1, table1 inRoom kitchen
    g([t:kitchen, t:table1], Exp).
test(transitive_via_inverse_statement) :-
    hv(t:cup1, t:locatedIn, t:kitchen).
test(sub_property_value_is_super_property_value) :-
    hv(t:cabinet1, t:locatedIn, t:kitchen).
test(transitivity_not_given_to_sub_property, fail) :-
    hv(t:milk, t:inRoom, t:kitchen).        % inRoom itself is not transitive
test(no_location_for_unplaced_shelf, Os == []) :-
    hv_all(t:shelf1, t:locatedIn, Os).

% --- data values

test(data_value_string) :-
    dv(t:milk, t:colour, literal(white)).
test(data_value_boolean, L == Exp) :-
    rdf_global_id(t:thing1, I), rdf_global_id(t:graspable, P),
    kb_sync, data_value(I, P, L), !,
    g(type(xsd:boolean, false), Exp).
test(data_value_absent, fail) :-
    dv(t:book, t:colour, _).

% --- ce_instance

test(some, Is == Exp) :-
    ces(some(t:isOn, class(t:'Furniture')), Is),
    g([t:book, t:cup1, t:milk], Exp).
test(some_inverse, Is == Exp) :-
    ces(some(inverse(t:isOn), class(t:'Object')), Is),
    g([t:shelf1, t:table1], Exp).
test(some_from_class_axiom, Is == Exp) :-
    ces(some(t:hasDefaultLocation, class(t:'Cabinet')), Is),
    g([t:mug], Exp).
test(some_from_class_axiom_with_super_filler, Is == Exp) :-
    ces(some(t:hasDefaultLocation, class(t:'Location')), Is),
    g([t:milk, t:mug], Exp).
test(only_by_range_holds_for_everyone) :-
    ce(t:thing1, only(t:isOn, class(t:'Furniture'))),
    ce(t:kitchen, only(t:isOn, class(t:'Furniture'))).
test(only_is_open_world, Is == []) :-
    ces(only(t:isOn, class(t:'Table')), Is). % cup1 and milk are on a table, but may be on more
test(value_individual, Is == Exp) :-
    ces(value(t:locatedIn, t:kitchen), Is),
    g([t:cabinet1, t:cup1, t:milk, t:table1], Exp).
test(value_boolean, Is == Exp) :-
    ces(value(t:graspable, literal(type(xsd:boolean, true))), Is),
    g([t:milk, t:mug], Exp).
test(value_boolean_by_lexical_one, Is == Exp) :-
    ces(value(t:graspable, literal(type(xsd:boolean, '1'))), Is),
    g([t:milk, t:mug], Exp).
test(value_boolean_false, Is == Exp) :-
    ces(value(t:graspable, literal(type(xsd:boolean, false))), Is),
    g([t:thing1], Exp).
test(value_string_typed_or_plain, Is == Exp) :-
    ces(value(t:colour, literal(type(xsd:string, white))), Is),
    ces(value(t:colour, literal(white)), Is),
    g([t:milk], Exp).
test(value_string_is_case_sensitive, Is == []) :-
    ces(value(t:colour, literal('White')), Is).
test(min, Is == Exp) :-
    ces(min(2, inverse(t:isOn), class(t:'Object')), Is),
    g([t:table1], Exp).
test(min_one, Is == Exp) :-
    ces(min(1, inverse(t:isOn), class(t:'Object')), Is),
    g([t:shelf1, t:table1], Exp).
test(max_counts_stated_values) :-
    ce(t:shelf1, max(1, inverse(t:isOn), class(t:'Object'))),
    ce(t:kitchen, max(1, inverse(t:isOn), class(t:'Object'))),
    \+ ce(t:table1, max(1, inverse(t:isOn), class(t:'Object'))).
test(exactly_qualified, Is == Exp) :-
    ces(exactly(1, inverse(t:isOn), class(t:'Object')), Is),
    g([t:shelf1], Exp).
test(exactly_unqualified, Is == Exp) :-
    ces(exactly(2, t:holdsItem, class(owl:'Thing')), Is),
    g([t:table1], Exp).
test(oneof, Is == Exp) :-
    ces(oneof([t:kitchen, t:table1]), Is),
    g([t:kitchen, t:table1], Exp).
test(not, Is == Exp) :-
    ces(not(class(t:'Object')), Is),
    g([t:cabinet1, t:kitchen, t:shelf1, t:table1], Exp).
test(not_is_open_world, fail) :-
    ce(t:thing1, not(class(t:'Object'))).
test(and, Is == Exp) :-
    ces(and([class(t:'Furniture'), some(t:locatedIn, class(t:'Kitchen'))]), Is),
    g([t:cabinet1, t:table1], Exp).
test(or, Is == Exp) :-
    ces(or([class(t:'Kitchen'), class(t:'Cup')]), Is),
    g([t:cup1, t:kitchen, t:mug], Exp).

% --- ce_subsumed

test(subsumed_some_sub_property_and_sub_filler) :-
    subsumed(some(t:isOn, class(t:'Table')), some(t:locatedIn, class(t:'Furniture'))).
test(subsumed_some_not_upwards, fail) :-
    subsumed(some(t:locatedIn, class(t:'Furniture')), some(t:isOn, class(t:'Table'))).
test(subsumed_only_contravariant_property) :-
    subsumed(only(t:locatedIn, class(t:'Table')), only(t:isOn, class(t:'Furniture'))).
test(subsumed_only_wrong_way, fail) :-
    subsumed(only(t:isOn, class(t:'Table')), only(t:locatedIn, class(t:'Furniture'))).
test(subsumed_value_by_value_on_super_property) :-
    subsumed(value(t:isOn, t:table1), value(t:locatedIn, t:table1)).
test(subsumed_value_not_by_sub_property, fail) :-
    subsumed(value(t:locatedIn, t:table1), value(t:isOn, t:table1)).
test(subsumed_value_by_some) :-
    subsumed(value(t:isOn, t:table1), some(t:locatedIn, class(t:'Table'))).
test(subsumed_value_not_by_some_of_other_class, fail) :-
    subsumed(value(t:isOn, t:table1), some(t:locatedIn, class(t:'Shelf'))).
test(subsumed_min_larger_by_smaller) :-
    subsumed(min(2, t:isOn, class(t:'Table')), min(1, t:locatedIn, class(t:'Furniture'))).
test(subsumed_min_smaller_not_by_larger, fail) :-
    subsumed(min(1, t:isOn, class(t:'Table')), min(2, t:locatedIn, class(t:'Furniture'))).
test(subsumed_max_smaller_by_larger) :-
    subsumed(max(1, t:locatedIn, class(t:'Furniture')), max(2, t:isOn, class(t:'Table'))).
test(subsumed_max_larger_not_by_smaller, fail) :-
    subsumed(max(2, t:isOn, class(t:'Table')), max(1, t:locatedIn, class(t:'Furniture'))).
test(subsumed_exactly_by_min_and_max) :-
    subsumed(exactly(2, t:isOn, class(t:'Table')), min(1, t:locatedIn, class(t:'Furniture'))),
    subsumed(exactly(1, t:isOn, class(t:'Table')), max(1, t:isOn, class(t:'Table'))).
test(subsumed_exactly_not_by_larger_min, fail) :-
    subsumed(exactly(1, t:isOn, class(t:'Table')), min(2, t:isOn, class(t:'Table'))).
test(subsumed_class_by_inherited_restriction) :-
    subsumed(class(t:'Milk'), some(t:hasDefaultLocation, class(t:'Furniture'))),
    subsumed(class(t:'Milk'), some(t:hasDefaultLocation, class(t:'Location'))).
test(subsumed_class_not_by_other_restriction, fail) :-
    subsumed(class(t:'Milk'), some(t:hasDefaultLocation, class(t:'Cabinet'))).
test(subsumed_some_by_domain) :-
    subsumed(some(t:isOn, class(t:'Table')), class(t:'Object')),
    subsumed(some(inverse(t:isOn), class(t:'Object')), class(t:'Furniture')).
test(subsumed_by_defined_class) :-
    subsumed(and([class(t:'Object'), value(t:graspable, literal(type(xsd:boolean, true)))]),
             class(t:'Graspable')),
    subsumed(class(t:'Kitchen'), class(t:'NotFurniture')).
test(subsumed_by_complement_of_disjoint) :-
    subsumed(class(t:'Furniture'), not(class(t:'Object'))).
test(subsumed_not_between_disjoint, fail) :-
    subsumed(class(t:'Object'), class(t:'Furniture')).

% --- disjointness and unsatisfiable classes

test(disjoint_inherited) :-
    disjoint(class(t:'Table'), class(t:'Cup')),
    disjoint(class(t:'Kitchen'), class(t:'Cabinet')).
test(disjoint_not_for_siblings_without_axiom, fail) :-
    disjoint(class(t:'Cup'), class(t:'Milk')).
test(disjoint_with_complement) :-
    disjoint(class(t:'Cup'), not(class(t:'Object'))).
test(disjoint_through_domain) :-
    disjoint(some(t:isOn, class(t:'Table')), class(t:'Furniture')).
test(unsatisfiable_classes, Cs == Exp) :-
    kb_sync,
    findall(C, class_unsatisfiable(C), Cs0), sort(Cs0, Cs),
    g([t:'Broken'], Exp).
test(subclass_search_up_and_down_agree, Down == Up) :-
    kb_sync,
    findall(C-D, ( owl_rdf:named_class(C), owl_reasoner:subclass_up(C, D) ), Up0), sort(Up0, Up),
    abolish_all_tables,
    findall(C-D, ( owl_rdf:named_class(D), owl_reasoner:subclass_down(D, C) ), Down0), sort(Down0, Down).
test(unsatisfiable_class_not_a_subclass_answer, Cs == Exp) :-
    subs(class(t:'Object'), true, Cs),           % the OWL API puts Broken with owl:Nothing
    g([t:'Book', t:'Cup', t:'Drink', t:'Graspable'], Exp).

% --- answers: instances, subclasses, superclasses, equivalents

test(instances_direct_vs_all_cup, [A, D] == [ExpA, ExpD]) :-
    einsts(class(t:'Cup'), false, A),
    einsts(class(t:'Cup'), true, D),
    g([t:cup1, t:mug], ExpA),
    g([t:cup1], ExpD).
test(instances_direct_vs_all_object, [A, D] == [ExpA, ExpD]) :-
    einsts(class(t:'Object'), false, A),
    einsts(class(t:'Object'), true, D),
    g([t:book, t:cup1, t:milk, t:mug], ExpA),
    g([t:book], ExpD).                      % only book has no type below Object
test(instances_direct_none, [A, D] == [ExpA, []]) :-
    einsts(class(t:'Drink'), false, A),
    einsts(class(t:'Drink'), true, D),
    g([t:milk], ExpA).
test(instances_of_expression, Is == Exp) :-
    einsts(some(t:isOn, class(t:'Table')), false, Is),
    g([t:cup1, t:milk], Exp).
test(subclasses_direct_union, Cs == Exp) :-
    subs(class(t:'Location'), true, Cs),
    g([t:'Furniture', t:'Room'], Exp).
test(subclasses_all_union) :-
    subs(class(t:'Location'), false, Cs),
    g([t:'Cabinet', t:'Furniture', t:'Kitchen', t:'Room', t:'Shelf', t:'Table'], Exp),
    subtract(Exp, Cs, Missing),
    assertion(Missing == []),
    rdf_global_id(t:'Location', L), rdf_global_id(t:'Cup', Cup),
    assertion(\+ memberchk(L, Cs)),         % strict
    assertion(\+ memberchk(Cup, Cs)).
test(subclasses_direct_keeps_equivalent_node, Cs == Exp) :-
    subs(class(t:'Cup'), true, Cs),
    g([t:'DrinkingMug', t:'Mug'], Exp).
test(subclasses_strict_excludes_equivalents, Cs == []) :-
    subs(class(t:'Mug'), false, Cs).
test(subclasses_of_expression, Cs == Exp) :-
    subs(some(t:hasDefaultLocation, class(t:'Cabinet')), true, Cs),
    g([t:'DrinkingMug', t:'Mug'], Exp).
test(superclasses_direct, Cs == Exp) :-
    supers(class(t:'Mug'), true, Cs),
    g([t:'Cup'], Exp).
test(superclasses_all_strict, Cs == Exp) :-
    supers(class(t:'Mug'), false, Cs),
    g([owl:'Thing', t:'Cup', t:'NotFurniture', t:'Object'], Exp0), sort(Exp0, Exp).
test(superclasses_of_expression_direct, Cs == Exp) :-
    supers(and([class(t:'Cup'), some(t:isOn, class(t:'Table'))]), true, Cs),
    g([t:'Cup'], Exp).
test(superclasses_of_restriction_by_domain, Cs == Exp) :-
    supers(some(t:isOn, class(t:'Table')), true, Cs),
    g([t:'Object'], Exp).
test(equivalents_named, Cs == Exp) :-
    equivs(class(t:'Mug'), Cs),
    g([t:'DrinkingMug', t:'Mug'], Exp).
test(equivalents_of_union_in_any_order, [A, B] == [Exp, Exp]) :-
    equivs(or([class(t:'Furniture'), class(t:'Room')]), A),
    equivs(or([class(t:'Room'), class(t:'Furniture')]), B),
    g([t:'Location'], Exp).
test(equivalents_of_intersection, Cs == Exp) :-
    equivs(and([class(t:'Object'), value(t:graspable, literal(type(xsd:boolean, true)))]), Cs),
    g([t:'Graspable'], Exp).
test(equivalents_of_complement, Cs == Exp) :-
    equivs(not(class(t:'Furniture')), Cs),
    g([t:'NotFurniture'], Exp).
test(equivalents_of_has_value, Cs == Exp) :-
    equivs(value(t:locatedIn, t:kitchen), Cs),
    g([t:'KitchenThing'], Exp).
test(equivalents_none, Cs == []) :-
    equivs(some(t:isOn, class(t:'Shelf')), Cs).

% --- tables follow the store

test(tables_refresh_after_assert, [Before, After] == [false, true]) :-
    rdf_global_id(t:thing1, I), rdf_global_id(t:'Cup', C),
    ( inst(I, C) -> Before = true ; Before = false ),
    setup_call_cleanup(
        rdf_assert(I, rdf:type, C, test_mini),
        ( inst(I, C) -> After = true ; After = false ),
        rdf_retractall(I, rdf:type, C, test_mini)).

:- end_tests(owl_reasoner_mini).

		 /*******************************
		 *      reasoner_extra.ttl      *
		 *******************************/

:- begin_tests(owl_reasoner_extra,
               [ setup(kb_load_file('fixtures/reasoner_extra.ttl', test_extra, _)),
                 cleanup(kb_drop_graph(test_extra))
               ]).

:- rdf_meta
    g(t, -),
    sub(r, r),
    inst(r, r),
    insts(r, -),
    hv(r, r, r),
    ce(r, t),
    ces(t, -),
    subsumed(t, t),
    subs(t, +, -),
    supers(t, +, -),
    equivs(t, -),
    einsts(t, +, -).

g(X, X).
sub(C, D)        :- kb_sync, subclass_of(C, D), !.
inst(I, C)       :- kb_sync, instance_of(I, C), !.
insts(C, Is)     :- kb_sync, findall(I, instance_of(I, C), Is0), sort(Is0, Is).
hv(S, P, O)      :- kb_sync, holds(S, P, O), !.
ce(I, E)         :- kb_sync, ce_instance(I, E), !.
ces(E, Is)       :- kb_sync, findall(I, (ce_instance(I, E), atom(I)), Is0), sort(Is0, Is).
subsumed(E, F)   :- kb_sync, ce_subsumed(E, F), !.
subs(E, D, Cs)   :- kb_sync, expr_subclasses(E, D, Cs).
supers(E, D, Cs) :- kb_sync, expr_superclasses(E, D, Cs).
equivs(E, Cs)    :- kb_sync, expr_equivalents(E, Cs).
einsts(E, D, Is) :- kb_sync, expr_instances(E, D, Is).

% A ≡ B ⊑ C ≡ D ⊑ E, F ⊑ A

test(chain_of_equivalences) :-
    sub(x:'A', x:'E'),
    sub(x:'B', x:'D'),
    sub(x:'F', x:'C').
test(chain_not_upwards, fail) :-
    sub(x:'E', x:'A').
test(chain_equivalence_is_not_subclass_upwards, fail) :-
    sub(x:'C', x:'B').
test(chain_instance) :-
    inst(x:f1, x:'E'),
    inst(x:f1, x:'B').
test(chain_subclasses_direct, [D, A] == [ExpD, ExpA]) :-
    subs(class(x:'E'), true, D),
    subs(class(x:'E'), false, A),
    g([x:'C', x:'D'], ExpD),
    g([x:'A', x:'B', x:'C', x:'D', x:'F'], ExpA).
test(chain_superclasses_direct, [D, A] == [ExpD, ExpA]) :-
    supers(class(x:'F'), true, D),
    supers(class(x:'F'), false, A),
    g([x:'A', x:'B'], ExpD),
    g([owl:'Thing', x:'A', x:'B', x:'C', x:'D', x:'E'], ExpA0), sort(ExpA0, ExpA).
test(chain_equivalents, Cs == Exp) :-
    equivs(class(x:'C'), Cs),
    g([x:'C', x:'D'], Exp).
test(chain_instances_direct, [D, A] == [[], ExpA]) :-
    einsts(class(x:'E'), true, D),
    einsts(class(x:'E'), false, A),
    g([x:f1], ExpA).

% class axioms entail restrictions of their instances

test(only_from_class_axiom) :-
    ce(x:tray1, only(x:carries, class(x:'Cup'))),
    ce(x:tray1, only(x:carries, class(x:'Thing2'))).
test(only_from_class_axiom_not_other_filler, fail) :-
    ce(x:tray1, only(x:carries, class(x:'Plate'))).
test(min_from_class_axiom, Is == Exp) :-
    ces(min(2, x:part, class(x:'Thing2')), Is),
    g([x:pair1], Exp).
test(some_from_min_axiom) :-
    ce(x:pair1, some(x:part, class(x:'Cup'))).
test(subsumed_by_axiom_cardinalities) :-
    subsumed(class(x:'Single'), max(2, x:part, class(x:'Cup'))),
    subsumed(class(x:'Pair'), min(1, x:part, class(x:'Thing2'))),
    subsumed(class(x:'Tray'), only(x:carries, class(x:'Thing2'))).
test(subsumed_min_axiom_not_by_larger_min, fail) :-
    subsumed(class(x:'Pair'), min(3, x:part, class(x:'Cup'))).
test(has_value_axiom_gives_object_value) :-
    hv(x:kc1, x:locatedIn, x:kitchen).
test(has_value_axiom_gives_data_value, L == red) :-
    rdf_global_id(x:red1, I), rdf_global_id(x:colour, P),
    kb_sync, data_value(I, P, L), !.
test(symmetric_property) :-
    hv(x:plateA, x:nextTo, x:cupA),
    hv(x:cupA, x:nextTo, x:plateA).

% numbers and booleans

test(value_number_across_numeric_types, [Dec, Int] == [Exp, Exp]) :-
    ces(value(x:weight, literal(type(xsd:decimal, '3.0'))), Dec),
    ces(value(x:weight, literal(type(xsd:integer, '3'))), Int),
    g([x:cupA, x:plateA], Exp).
test(value_number_other_value, Is == Exp) :-
    ces(value(x:weight, literal(type(xsd:decimal, '2.50'))), Is),
    g([x:cupB], Exp).
test(value_boolean_lexical_forms, [T, F] == [ExpT, ExpF]) :-
    ces(value(x:full, literal(type(xsd:boolean, true))), T),   % stored as "1"
    ces(value(x:full, literal(type(xsd:boolean, '0'))), F),    % stored as false
    g([x:cupA], ExpT),
    g([x:plateA], ExpF).
test(some_numeric_oneof, Is == Exp) :-
    ces(some(x:weight, oneof([literal(type(xsd:integer, '3'))])), Is),
    g([x:cupA, x:plateA], Exp).
test(some_datatype_decimal_includes_integer) :-
    ce(x:cupA, some(x:weight, class(xsd:decimal))).
% BUG: literal_in/2 (owl_reasoner.pl) puts any numeric literal in any numeric
% datatype, so 2.5^^xsd:double counts as an xsd:integer.
test(some_datatype_integer_excludes_fraction,
     [ fail ]) :-
    ce(x:cupB, some(x:weight, class(xsd:integer))).

% domain and range typing through an inverse and a sub-property

test(domain_and_range, Is == Exp) :-
    insts(x:'Plate', Is),
    g([x:p1, x:p2, x:p3, x:p4, x:p5, x:p6, x:plateA], Exp).
test(range_of_super_property_types_sub_property_object) :-
    inst(x:p6, x:'Plate').                  % p5 restsOn p6, restsOn ⊑ stackedOn
test(domain_through_inverse_statement) :-
    inst(x:p4, x:'Plate').                  % p3 supports p4 = p4 stackedOn p3

:- end_tests(owl_reasoner_extra).

		 /*******************************
		 *        literal_matches       *
		 *******************************/

:- begin_tests(owl_reasoner_literals).

:- rdf_meta lm(o, o).
lm(literal(A), literal(B)) :- literal_matches(A, B).

test(boolean_lexical_forms) :-
    lm(literal(type(xsd:boolean, '1')), literal(type(xsd:boolean, true))),
    lm(literal(type(xsd:boolean, '0')), literal(type(xsd:boolean, false))),
    lm(literal(type(xsd:boolean, true)), literal(type(xsd:boolean, true))).
test(boolean_different, fail) :-
    lm(literal(type(xsd:boolean, true)), literal(type(xsd:boolean, false))).
test(boolean_one_is_not_false, fail) :-
    lm(literal(type(xsd:boolean, '1')), literal(type(xsd:boolean, '0'))).
test(numbers_compare_by_value) :-
    lm(literal(type(xsd:integer, '3')), literal(type(xsd:decimal, '3.0'))),
    lm(literal(type(xsd:double, '2.50')), literal(type(xsd:decimal, '2.5'))),
    lm(literal(type(xsd:int, '007')), literal(type(xsd:integer, '7'))).
test(numbers_different, fail) :-
    lm(literal(type(xsd:integer, '3')), literal(type(xsd:integer, '4'))).
test(plain_and_xsd_string_match) :-
    lm(literal(white), literal(type(xsd:string, white))).
test(strings_case_sensitive, fail) :-
    lm(literal('White'), literal(white)).
test(string_is_not_number, fail) :-
    lm(literal('3'), literal(type(xsd:integer, '3'))).

:- end_tests(owl_reasoner_literals).
