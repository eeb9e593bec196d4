:- module(owl_rdf,
          [ rdf_expr/2,                 % +Node, -Expr
            told_superexpr/2,           % ?Class, ?Expr
            told_equivalent_expr/2,     % ?Class, ?Expr
            named_class/1,              % ?Class
            named_individual/1,         % ?Individual
            object_property/1,          % ?Property
            data_property/1,            % ?Property
            property_kind/2,            % ?Property, ?Kind
            transitive_property/1,      % ?Property
            symmetric_property/1,       % ?Property
            functional_property/1,      % ?Property
            told_disjoint/2,            % ?Class1, ?Class2
            iri_local_name/2,           % +IRI, -Local
            schema_type/1,              % ?Class
            vocabulary_iri/1            % +IRI
          ]).
/** <module> Reading OWL's RDF encoding as class-expression terms

OWL class expressions are stored as blank-node structures (owl:Restriction,
owl:intersectionOf lists, ...). The reasoner works on terms instead:

    class(IRI) | and(List) | or(List) | not(E) | oneof(IRIs)
    some(P, E) | only(P, E) | value(P, V) | min(N, P, E) | max(N, P, E) | exactly(N, P, E)

where P is a property IRI or inverse(IRI), V an IRI or a literal(...) term,
and E may be class('http://www.w3.org/2002/07/owl#Thing') for an unqualified
cardinality. This module only reads told axioms; inference is owl_reasoner.pl.
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(apply)).

:- use_module(library(lists)).
:- use_module(kb_deps, [kb_rdf/3]).

:- rdf_meta
    card_property(r, -, -),
    property_type(r, -).

%   Every triple read here is recorded as a dependency of the table being
%   computed (kb_deps.pl), as in owl_reasoner.pl.
goal_expansion(rdf(S, P, O), kb_rdf(S, P, O)).

% Told axioms are read from the triples once and kept until a schema write
% (kb_store:kb_sync/0 then abolishes all tables).
:- table (told_superexpr/2,
          told_equivalent_expr/2,
          told_disjoint/2) as incremental.

%!  rdf_expr(+Node, -Expr) is semidet.
%
%   Expr is the class-expression term of the RDF node Node.
rdf_expr(Node, Expr) :-
    (   rdf_is_bnode(Node)
    ->  bnode_expr(Node, Expr)
    ;   atom(Node),
        Expr = class(Node)
    ).

bnode_expr(N, and(Es)) :-
    rdf(N, owl:intersectionOf, L), !,
    rdf_list_exprs(L, Es).
bnode_expr(N, or(Es)) :-
    rdf(N, owl:unionOf, L), !,
    rdf_list_exprs(L, Es).
bnode_expr(N, not(E)) :-
    rdf(N, owl:complementOf, C), !,
    rdf_expr(C, E).
bnode_expr(N, oneof(Is)) :-
    rdf(N, owl:oneOf, L), !,
    rdf_list(L, Is).
bnode_expr(N, Expr) :-
    rdf(N, owl:onProperty, P0), !,
    rdf_prop(P0, P),
    restriction(N, P, Expr).

restriction(N, P, some(P, E)) :-
    rdf(N, owl:someValuesFrom, F), !, rdf_expr(F, E).
restriction(N, P, only(P, E)) :-
    rdf(N, owl:allValuesFrom, F), !, rdf_expr(F, E).
restriction(N, P, value(P, V)) :-
    rdf(N, owl:hasValue, V), !.
restriction(N, P, Expr) :-
    card_property(Prop, Kind, Qualified),
    rdf(N, Prop, literal(L)), !,
    literal_int(L, Count),
    (   Qualified == true,
        (rdf(N, owl:onClass, F) ; rdf(N, owl:onDataRange, F))
    ->  rdf_expr(F, E)
    ;   rdf_equal(owl:'Thing', T), E = class(T)
    ),
    Expr =.. [Kind, Count, P, E].

card_property(owl:minQualifiedCardinality, min, true).
card_property(owl:maxQualifiedCardinality, max, true).
card_property(owl:qualifiedCardinality, exactly, true).
card_property(owl:minCardinality, min, false).
card_property(owl:maxCardinality, max, false).
card_property(owl:cardinality, exactly, false).

literal_int(type(_, V), N) :- !, literal_int(V, N).
literal_int(V, N) :- integer(V), !, N = V.
literal_int(V, N) :- atom(V), atom_number(V, N), integer(N).

rdf_prop(P0, inverse(P)) :-
    rdf_is_bnode(P0), rdf(P0, owl:inverseOf, P), !.
rdf_prop(P, P).

rdf_list_exprs(L, Es) :-
    rdf_list(L, Ns),
    maplist(rdf_expr, Ns, Es).

rdf_list(L, []) :- rdf_equal(L, rdf:nil), !.
rdf_list(L, [H|T]) :-
    rdf(L, rdf:first, H), !,
    rdf(L, rdf:rest, R),
    rdf_list(R, T).

%!  told_superexpr(?Class, ?Expr) is nondet.
%
%   Class is told to be a subclass of Expr (rdfs:subClassOf), or equivalent
%   to it (either direction of owl:equivalentClass).
told_superexpr(C, E) :-
    rdf(C, rdfs:subClassOf, N),
    rdf_expr(N, E).
told_superexpr(C, E) :-
    told_equivalent_expr(C, E).

%!  told_equivalent_expr(?Class, ?Expr) is nondet.
%
%   Named Class is told equivalent to Expr (owl:equivalentClass, either way).
told_equivalent_expr(C, E) :-
    rdf(C, owl:equivalentClass, N),
    \+ rdf_is_bnode(C),
    rdf_expr(N, E).
told_equivalent_expr(C, class(D)) :-
    rdf(D, owl:equivalentClass, C),
    \+ rdf_is_bnode(C),
    \+ rdf_is_bnode(D).

%!  named_class(?C) is nondet.
%
%   C is a class with an IRI (declared, or used as a type or in subClassOf).
named_class(C) :-
    (   nonvar(C)
    ->  \+ rdf_is_bnode(C), is_class(C), !
    ;   setof(X, (is_class(X), \+ rdf_is_bnode(X)), Xs),
        member(C, Xs)
    ).

is_class(C) :- rdf(C, rdf:type, owl:'Class').
is_class(C) :- rdf(C, rdf:type, rdfs:'Class').
is_class(C) :- rdf(C, rdfs:subClassOf, _).
is_class(C) :- rdf(_, rdfs:subClassOf, C).
is_class(C) :- rdf(C, owl:equivalentClass, _).
is_class(C) :- rdf_equal(C, owl:'Thing').

%!  named_individual(?I) is nondet.
%
%   I is an individual: typed owl:NamedIndividual, or an instance of a class.
named_individual(I) :-
    (   nonvar(I)
    ->  is_individual(I), !
    ;   setof(X, is_individual(X), Xs),
        member(I, Xs)
    ).

is_individual(I) :-
    rdf(I, rdf:type, owl:'NamedIndividual'),
    \+ vocabulary_iri(I).                % knowrob.owl: owl:Thing a owl:NamedIndividual
is_individual(I) :-
    rdf(I, rdf:type, C),
    \+ rdf_is_bnode(I),
    \+ vocabulary_iri(I),
    \+ schema_type(C),
    \+ rdf_equal(C, owl:'NamedIndividual').

%!  schema_type(?C) is nondet.
%
%   C is one of the vocabulary's own classes (owl:Class, owl:ObjectProperty,
%   ...): being typed with it makes a class or a property, not an individual.
schema_type(C) :- rdf_equal(C, owl:'Class').
schema_type(C) :- rdf_equal(C, rdfs:'Class').
schema_type(C) :- rdf_equal(C, owl:'Ontology').
schema_type(C) :- rdf_equal(C, owl:'Restriction').
schema_type(C) :- rdf_equal(C, rdf:'Property').
schema_type(C) :- rdf_equal(C, rdf:'List').
schema_type(C) :- rdf_equal(C, owl:'AllDisjointClasses').
schema_type(C) :- property_type(C, _).

% vocabulary_iri(+I): an IRI of OWL, RDF, RDFS or XSD itself, never an
% individual. Asked of every candidate individual, so one prefix test fails
% most IRIs at once.
vocabulary_iri(I) :-
    atom(I),
    sub_atom(I, 0, _, _, 'http://www.w3.org/'),
    vocabulary_ns(NS),
    sub_atom(I, 0, _, _, NS), !.

vocabulary_ns('http://www.w3.org/2002/07/owl#').
vocabulary_ns('http://www.w3.org/1999/02/22-rdf-syntax-ns#').
vocabulary_ns('http://www.w3.org/2000/01/rdf-schema#').
vocabulary_ns('http://www.w3.org/2001/XMLSchema#').

property_type(owl:'ObjectProperty', object).
property_type(owl:'DatatypeProperty', data).
property_type(owl:'AnnotationProperty', annotation).
property_type(owl:'TransitiveProperty', object).
property_type(owl:'SymmetricProperty', object).
property_type(owl:'FunctionalProperty', any).
property_type(owl:'InverseFunctionalProperty', object).

%!  property_kind(?P, ?Kind) is nondet.
%
%   Kind is object, data or annotation.
property_kind(P, Kind) :-
    (   nonvar(P)
    ->  property_kind_(P, Kind), !
    ;   setof(P0-K0, property_kind_(P0, K0), Ps),
        member(P-Kind, Ps)
    ).

property_kind_(P, Kind) :-
    property_type(T, Kind), Kind \== any,
    rdf(P, rdf:type, T).

object_property(P) :- property_kind(P, object).
data_property(P) :- property_kind(P, data).

transitive_property(P) :- rdf(P, rdf:type, owl:'TransitiveProperty').
symmetric_property(P) :- rdf(P, rdf:type, owl:'SymmetricProperty').
functional_property(P) :- rdf(P, rdf:type, owl:'FunctionalProperty').

%!  told_disjoint(?E1, ?E2) is nondet.
%
%   E1 and E2 (class-expression terms) are told disjoint: owl:disjointWith,
%   either direction, or two members of an owl:AllDisjointClasses.
told_disjoint(E1, E2) :-
    rdf(A, owl:disjointWith, B),
    rdf_expr(A, X), rdf_expr(B, Y),
    ( E1-E2 = X-Y ; E1-E2 = Y-X ).
told_disjoint(E1, E2) :-
    rdf(N, rdf:type, owl:'AllDisjointClasses'),
    rdf(N, owl:members, L),
    rdf_list_exprs(L, Ms),
    select(E1, Ms, Rest),
    member(E2, Rest).

%!  iri_local_name(+IRI, -Local) is det.
%
%   The part after the last '#' or '/', or the whole IRI if there is none.
iri_local_name(IRI, Local) :-
    (   last_part(IRI, '#', L0)
    ->  ( last_part(L0, '/', L1) -> Local = L1 ; Local = L0 )
    ;   last_part(IRI, '/', L2)
    ->  Local = L2
    ;   Local = IRI
    ).

% last_part(+Atom, +Sep, -Last): the non-empty part after the last Sep.
last_part(Atom, Sep, Last) :-
    atomic_list_concat(Parts, Sep, Atom),
    Parts = [_, _|_],
    last(Parts, Last),
    Last \== ''.
