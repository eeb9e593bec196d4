:- use_module(owl_rdf).
:- use_module(kb_store).
:- use_module(library(semweb/rdf_db)).

/** <test> owl_rdf: OWL's RDF encoding read as class-expression terms

fixtures/owl_rdf.ttl (prefix r) has one class per construct; each test
checks the term that rdf_expr/2 and told_superexpr/2 read back.
*/

:- rdf_register_prefix(r, 'https://w3id.org/homekb/testr#').

:- begin_tests(owl_rdf,
               [ setup(kb_load_file('fixtures/owl_rdf.ttl', test_owl_rdf, _)),
                 cleanup(kb_drop_graph(test_owl_rdf))
               ]).

:- rdf_meta
    g(t, -),
    super(r, -),
    equiv(r, -).

g(X, X).

% super(+Class, -Exprs): the told superexpressions of Class, sorted.
super(C, Es) :- findall(E, told_superexpr(C, E), Es0), sort(Es0, Es).
equiv(C, Es) :- findall(E, told_equivalent_expr(C, E), Es0), sort(Es0, Es).

test(named_superclass, Es == Exp) :-
    super(r:'Undeclared', Es),
    g([class(r:'A')], Exp).
test(some, Es == Exp) :-
    super(r:'Some', Es),
    g([some(r:p, class(r:'B'))], Exp).
test(only, Es == Exp) :-
    super(r:'Only', Es),
    g([only(r:p, class(r:'B'))], Exp).
test(has_value_individual, Es == Exp) :-
    super(r:'Value', Es),
    g([value(r:p, r:i1)], Exp).
test(has_value_literal, Es == Exp) :-
    super(r:'DataValue', Es),
    g([value(r:d, literal(type(xsd:integer, '4')))], Exp).
test(inverse_property, Es == Exp) :-
    super(r:'Inverse', Es),
    g([some(inverse(r:p), class(r:'A'))], Exp).
test(min_qualified, Es == Exp) :-
    super(r:'MinQ', Es),
    g([min(2, r:p, class(r:'B'))], Exp).
test(max_unqualified_has_thing_filler, Es == Exp) :-
    super(r:'MaxU', Es),
    g([max(1, r:p, class(owl:'Thing'))], Exp).
test(exactly_qualified, Es == Exp) :-
    super(r:'ExactQ', Es),
    g([exactly(3, r:p, class(r:'C'))], Exp).
test(exactly_on_data_range, Es == Exp) :-
    super(r:'ExactData', Es),
    g([exactly(1, r:d, class(xsd:integer))], Exp).
test(intersection, Es == Exp) :-
    equiv(r:'And', Es),
    g([and([class(r:'A'), some(r:p, class(r:'C'))])], Exp).
test(union_keeps_list_order, Es == Exp) :-
    equiv(r:'Or', Es),
    g([or([class(r:'A'), class(r:'B'), class(r:'C')])], Exp).
test(complement, Es == Exp) :-
    equiv(r:'Not', Es),
    g([not(class(r:'A'))], Exp).
test(one_of, Es == Exp) :-
    equiv(r:'OneOf', Es),
    g([oneof([r:i1, r:i2])], Exp).
test(equivalent_named_both_directions, [Same, A] == [ExpSame, ExpA]) :-
    equiv(r:'Same', Same),
    equiv(r:'A', A),
    g([class(r:'A')], ExpSame),
    g([class(r:'Same')], ExpA).
test(equivalent_is_also_super) :-
    rdf_global_id(r:'Or', C),
    told_superexpr(C, or(_)), !.
test(rdf_expr_of_named_node, E == class(I)) :-
    rdf_global_id(r:'A', I),
    rdf_expr(I, E).
test(rdf_expr_of_blank_node, E == Exp) :-
    rdf_global_id(r:'Only', C),
    rdf(C, rdfs:subClassOf, N), rdf_is_bnode(N), !,
    rdf_expr(N, E),
    g(only(r:p, class(r:'B')), Exp).

test(named_classes) :-
    findall(C, named_class(C), Cs),
    g([r:'A', r:'Undeclared', r:'Not', owl:'Thing'], Must),
    forall(member(M, Must), assertion(memberchk(M, Cs))),
    assertion(\+ (member(C, Cs), rdf_is_bnode(C))),
    rdf_global_id(r:i1, I1),
    assertion(\+ memberchk(I1, Cs)).
test(named_class_check_mode) :-
    rdf_global_id(r:'Undeclared', C),       % only used in subClassOf
    named_class(C).
test(named_class_not_property, fail) :-
    rdf_global_id(r:p, P),
    named_class(P).
test(named_individuals, Is == Exp) :-
    findall(I, named_individual(I), Is),
    g([r:i1, r:i2], Exp).                   % i3 is untyped: not declared
test(property_kinds, Ks == Exp) :-
    findall(P-K, property_kind(P, K), Ks0), sort(Ks0, Ks),
    g([r:d, r:note, r:p, r:q], [D, N, P, Q]),
    sort([D-data, N-annotation, P-object, Q-object], Exp).
test(property_kind_check_mode, K == data) :-
    rdf_global_id(r:d, P),
    property_kind(P, K).
test(object_and_data_property) :-
    rdf_global_id(r:p, P), rdf_global_id(r:d, D),
    object_property(P), \+ object_property(D),
    data_property(D), \+ data_property(P).
test(property_characteristics, [T, S, F] == [[P], [Q], [D]]) :-
    rdf_global_id(r:p, P), rdf_global_id(r:q, Q), rdf_global_id(r:d, D),
    findall(X, transitive_property(X), T),
    findall(X, symmetric_property(X), S),
    findall(X, functional_property(X), F).
test(disjoint_with_both_directions) :-
    rdf_global_id(r:'Some', S), rdf_global_id(r:'Only', O),
    told_disjoint(class(S), class(O)), !,
    told_disjoint(class(O), class(S)), !.
test(all_disjoint_classes_pairs, Ps == Exp) :-
    rdf_global_id(r:'A', A), rdf_global_id(r:'B', B), rdf_global_id(r:'C', C),
    findall(X-Y, ( told_disjoint(class(X), class(Y)), memberchk(X, [A, B, C]) ), Ps0),
    sort(Ps0, Ps),
    sort([A-B, A-C, B-A, B-C, C-A, C-B], Exp).
test(not_disjoint, fail) :-
    rdf_global_id(r:'A', A), rdf_global_id(r:'Some', S),
    told_disjoint(class(A), class(S)).

test(local_name_hash, L == 'Mug') :-
    iri_local_name('https://w3id.org/homekb/ontology#Mug', L).
test(local_name_slash, L == 'Cup') :-
    iri_local_name('http://example.org/kb/Cup', L).
test(local_name_none, L == 'urn:x') :-
    iri_local_name('urn:x', L).

:- end_tests(owl_rdf).
