:- module(owl_reasoner,
          [ subclass_of/2,              % ?Class, ?Super      (reflexive)
            equivalent_class/2,         % ?Class, ?Class2
            subproperty_of/2,           % ?Prop, ?Super       (reflexive)
            holds/3,                    % ?S, +P, ?O          object property values
            data_value/3,               % ?S, +P, ?Literal    data property values
            instance_of/2,              % ?Individual, ?Class
            ce_instance/2,              % ?Individual, +Expr
            ce_subsumed/2,              % +Expr, +Super
            ce_disjoint/2,              % +Expr1, +Expr2
            class_unsatisfiable/1,      % ?Class
            expr_instances/3,           % +Expr, +Direct, -Individuals
            expr_subclasses/3,          % +Expr, +Direct, -Classes
            expr_superclasses/3,        % +Expr, +Direct, -Classes
            expr_equivalents/2,         % +Expr, -Classes
            literal_matches/2,          % +Stored, +Wanted
            lexical_fits/2              % +Datatype, +Lexical
          ]).
/** <module> OWL inference over the rdf_db triples

Backward-chaining rules for the OWL constructs the home ontology uses:
subClassOf and equivalentClass (transitive), subPropertyOf, inverseOf,
transitive and symmetric properties, domain and range, intersectionOf,
unionOf, complementOf, someValuesFrom, allValuesFrom, hasValue, oneOf,
cardinalities, disjointWith. Class expressions are terms (see owl_rdf.pl).

Class membership and subsumption are *entailment*-based as in an OWL
reasoner (an individual is in `P some C` if a stated value is in C or its
class axioms say so). Two documented departures, usual for a robot's KB:
individuals with different names are different (unique names), and
`max`/`exactly` count the stated values of named individuals (closed world).

The recursive predicates are tabled (incrementally: kb_deps.pl records
which triples each table read); kb_store:kb_sync/0 invalidates the tables a
change of the triples can reach. Callers enter through kb_methods /
homekb_api, which sync first.
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(aggregate)).
:- use_module(owl_rdf).
:- use_module(kb_deps, [kb_rdf/3]).

%   Every triple read here is recorded as a dependency of the table being
%   computed, so a write invalidates only the answers that read what it
%   changed (kb_deps.pl).
goal_expansion(rdf(S, P, O), kb_rdf(S, P, O)).

:- table (entailing_class/2,
          expr_member/2,
          subclass_of/2,
          subproperty_of/2,
          holds/3,
          data_value/3,
          instance_of/2,
          subsumed/2,
          disjoint/2) as incremental.

thing(T) :- rdf_equal(T, owl:'Thing').
nothing(T) :- rdf_equal(T, owl:'Nothing').

		 /*******************************
		 *     CLASSES AND PROPERTIES   *
		 *******************************/

%!  subclass_of(?C, ?D) is nondet.
%
%   Named class C is a subclass of named class D (reflexive, transitive,
%   through equivalences, intersections, unions and defined classes).
subclass_of(C, D) :-
    (   var(C), nonvar(D)
    ->  subclass_down(D, C)
    ;   subclass_up(C, D)
    ).

% Upwards from a known class, or over all pairs.
subclass_up(C, C) :-
    named_class(C).
subclass_up(C, D) :-
    subclass_edge(C, M),
    subclass_of(M, D).
subclass_up(C, T) :-
    thing(T),
    named_class(C),
    C \== T.

% Downwards from a known class: follow the told edges backwards (indexed
% on the superclass), and ask each defined class that falls under D for
% the classes its definition covers.
subclass_down(D, C) :-
    thing(D), !,
    named_class(C).
subclass_down(D, D) :-
    named_class(D).
subclass_down(D, C) :-
    down_edge(D, M),
    subclass_of(C, M).

down_edge(D, M) :-
    rdf(M, rdfs:subClassOf, D), \+ rdf_is_bnode(M).
down_edge(D, M) :-
    (   rdf(M, owl:equivalentClass, D) ; rdf(D, owl:equivalentClass, M) ),
    \+ rdf_is_bnode(M), M \== D.
down_edge(D, M) :-                       % M ⊑ (D and ...) or M ≡ (D and ...)
    rdf(L, rdf:first, D),
    intersection_owner(L, N),
    (   rdf(M, rdfs:subClassOf, N) ; rdf(M, owl:equivalentClass, N) ; rdf(N, owl:equivalentClass, M) ),
    \+ rdf_is_bnode(M).
down_edge(D, M) :-                       % M ⊑ P some X, domain(P) = D
    told_superexpr(M, E),
    \+ rdf_is_bnode(M),
    at_least(E, N, P, _), N >= 1,
    property_domain_or_range(P, R),
    expr_named_part(R, D),
    M \== D.
down_edge(D, C) :-                       % C ≡ A or B, both below D
    told_equivalent_expr(C, or([E1|Es])),
    \+ rdf_is_bnode(C),
    C \== D,
    expr_named_part(E1, A),
    subclass_of(A, D),
    all_subsumed(Es, class(D)).
down_edge(D, A) :-                       % D ≡ A or B
    told_equivalent_expr(D, or(Es)),
    member(class(A), Es),
    \+ rdf_is_bnode(A).
down_edge(D, M) :-                       % M defined, M ≡ G, G ⊑ D
    told_equivalent_expr(M, G),
    G \= class(_),
    M \== D,
    subclass_of(M, D).
down_edge(D, C) :-                       % D defined: the classes its definition covers
    told_equivalent_expr(D, G),
    G \= class(_),
    defined_candidate(G, C),
    C \== D,
    \+ thing(C),
    ce_subsumed(class(C), G).

% intersection_owner(+Cell, -Node): Node's owl:intersectionOf list has Cell.
intersection_owner(L, N) :-
    (   rdf(P, rdf:rest, L)
    ->  intersection_owner(P, N)
    ;   rdf(N, owl:intersectionOf, L)
    ).

% subclass_edge(?C, ?D): one told or defined step C ⊑ D between named classes.
subclass_edge(C, D) :-
    told_superexpr(C, E),
    \+ rdf_is_bnode(C),
    expr_named_part(E, D),
    D \== C.
subclass_edge(C, D) :-                   % C ⊑ P some X  gives  C ⊑ domain(P)
    told_superexpr(C, E),
    \+ rdf_is_bnode(C),
    at_least(E, N, P, _), N >= 1,
    property_domain_or_range(P, R),
    expr_named_part(R, D),
    D \== C.
subclass_edge(C, D) :-                   % C == A or B, A ⊑ D, B ⊑ D  gives  C ⊑ D
    told_equivalent_expr(C, or([E1|Es])),
    \+ rdf_is_bnode(C),
    expr_named_part(E1, A),
    subclass_of(A, D),
    D \== C,
    all_subsumed(Es, class(D)).
subclass_edge(A, C) :-                   % C == A or B  gives  A ⊑ C
    told_equivalent_expr(C, or(Es)),
    member(class(A), Es),
    \+ rdf_is_bnode(A).
subclass_edge(C, D) :-                   % D defined: D ≡ G, C ⊑ G
    told_equivalent_expr(D, G),
    G \= class(_),
    (   nonvar(C) -> named_class(C) ; defined_candidate(G, C) ),
    C \== D,
    \+ thing(C),
    ce_subsumed(class(C), G).

% defined_candidate(+G, -C): named classes that may fall under G, a
% superset of those that do (so that not every class need be tried).
defined_candidate(class(P), C) :- !,
    subclass_of(C, P).
defined_candidate(and(Es), C) :- !,
    (   memberchk(class(P), Es)
    ->  subclass_of(C, P)
    ;   Es = [E|_], defined_candidate(E, C)
    ).
defined_candidate(or(Es), C) :- !,
    member(E, Es),
    defined_candidate(E, C).
defined_candidate(G, C) :-
    restriction_term(G), !,
    distinct(A, ( told_superexpr(A, R), restriction_term(R) )),
    \+ rdf_is_bnode(A),
    subclass_of(C, A).
defined_candidate(_, C) :-
    named_class(C).

restriction_term(T) :-
    functor(T, N, _),
    memberchk(N, [some, only, value, min, max, exactly]).

% expr_named_part(+E, -C): E ⊑ class(C) syntactically.
expr_named_part(class(C), C) :- \+ rdf_is_bnode(C).
expr_named_part(and(Es), C) :-
    member(E, Es),
    expr_named_part(E, C).

%!  equivalent_class(?C, ?D) is nondet.
equivalent_class(C, D) :-
    subclass_of(C, D),
    subclass_of(D, C).

%!  subproperty_of(?P, ?Q) is nondet.
%
%   P is a sub-property of Q (reflexive, transitive, owl:equivalentProperty).
subproperty_of(P, P) :-
    property_kind(P, _).
subproperty_of(P, Q) :-
    (   rdf(P, rdfs:subPropertyOf, M)
    ;   rdf(P, owl:equivalentProperty, M)
    ;   rdf(M, owl:equivalentProperty, P)
    ),
    subproperty_of(M, Q).
% inverse(P) ⊑ inverse(Q) when P ⊑ Q: so two properties declared the inverse of
% one third property are each other's sub-property (the same property).
subproperty_of(P, Q) :-
    inverse_prop(P, P1),
    subproperty_of(P1, Q1),
    inverse_prop(Q1, Q2),
    subproperty_of(Q2, Q).

inverse_prop(P, Q) :- rdf(P, owl:inverseOf, Q).
inverse_prop(P, Q) :- rdf(Q, owl:inverseOf, P).

% prop_sub(+P, +Q): property expression P ⊑ Q (P, Q may be inverse(_)).
prop_sub(P, Q) :- atom(P), atom(Q), subproperty_of(P, Q).
prop_sub(inverse(P), inverse(Q)) :- subproperty_of(P, Q).
prop_sub(P, inverse(Q)) :- atom(P), inverse_prop(P, R), subproperty_of(R, Q0), Q0 == Q.
prop_sub(inverse(P), Q) :- atom(Q), inverse_prop(P, R), subproperty_of(R, Q).

		 /*******************************
		 *        PROPERTY VALUES       *
		 *******************************/

%!  holds(?S, +P, ?O) is nondet.
%
%   Object property P holds from S to O: stated for P or a sub-property, by
%   an inverse, by symmetry or transitivity, or by a hasValue axiom of a
%   class of S.
holds(S, P, O) :-
    subproperty_of(P1, P),
    rdf(S, P1, O),
    atom(O).
% Through an inverse, of any value of it (not only a stated one): two properties
% declared the inverse of a third are the same property, so a value of one is a
% value of the other (the differential test against HermiT found this).
holds(S, P, O) :-
    subproperty_of(P1, P),
    inverse_prop(P1, Q),
    holds(O, Q, S),
    atom(S).
holds(S, P, O) :-
    subproperty_of(P1, P),
    symmetric_property(P1),
    holds(O, P1, S).
holds(S, P, O) :-
    transitive_property(P),
    (   var(S), nonvar(O)                % backwards from a known end: what is in the kitchen
    ->  holds(M, P, O),
        holds(S, P, M)
    ;   holds(S, P, M),
        holds(M, P, O)
    ).
holds(S, P, O) :-
    told_superexpr(C, value(P1, O)),
    atom(O),
    subproperty_of(P1, P),
    member_of(S, C).

%!  data_value(?S, +P, ?Literal) is nondet.
%
%   Data property P of S has value literal(Literal), stated or by a class's
%   hasValue axiom.
data_value(S, P, L) :-
    subproperty_of(P1, P),
    rdf(S, P1, literal(L)).
data_value(S, P, L) :-
    told_superexpr(C, value(P1, literal(L))),
    subproperty_of(P1, P),
    member_of(S, C).

%   member_of(?I, +C): instance_of/2, reading a known individual's one table of
%   classes rather than making a table for each class asked (a write's check
%   asks about every class with a hasValue axiom).
member_of(I, C) :-
    (   nonvar(I), nonvar(C)
    ->  instance_of(I, X), X == C
    ;   instance_of(I, C)
    ).

		 /*******************************
		 *          MEMBERSHIP          *
		 *******************************/

%!  instance_of(?I, ?C) is nondet.
%
%   Individual I is an instance of named class C.
instance_of(I, C) :-
    (   var(I), nonvar(C)
    ->  subclass_of(T, C),
        \+ schema_type(T),               % knowrob.owl says owl:Class a owl:Class
        rdf(I, rdf:type, T)
    ;   rdf(I, rdf:type, T),
        \+ rdf_is_bnode(T),
        \+ schema_type(T),
        subclass_of(T, C)
    ),
    \+ rdf_is_bnode(I),
    \+ vocabulary_iri(I).
instance_of(I, C) :-
    rdf(I, rdf:type, B),
    rdf_is_bnode(B),
    \+ rdf_is_bnode(I),
    rdf_expr(B, E),
    named_supers_of_expr(E, C).
instance_of(I, C) :-                     % rdfs:domain
    (   nonvar(I)
    ->  % from the few properties I has, not from every domain axiom
        value_properties(I, Ps),
        member(P1, Ps),
        subproperty_of(P1, P),
        rdf(P, rdfs:domain, D0),
        rdf_expr(D0, D),
        named_supers_of_expr(D, C)
    ;   % the class first: only the domains under C, then who has a value
        rdf(P, rdfs:domain, D0),
        rdf_expr(D0, D),
        named_supers_of_expr(D, C),
        has_some_value(I, P)
    ).
instance_of(I, C) :-                     % rdfs:range
    (   nonvar(I)
    ->  property_into(I, P1),
        subproperty_of(P1, P),
        rdf(P, rdfs:range, R0),
        object_property(P),
        rdf_expr(R0, R),
        named_supers_of_expr(R, C)
    ;   rdf(P, rdfs:range, R0),
        object_property(P),
        rdf_expr(R0, R),
        named_supers_of_expr(R, C),
        holds(_, P, I)
    ).
instance_of(I, C) :-                     % defined classes
    told_equivalent_expr(D, G),
    G \= class(_),
    subclass_of(D, C),
    ce_instance(I, G).
instance_of(I, T) :-
    thing(T),
    named_individual(I).

named_supers_of_expr(class(C), D) :- !, subclass_of(C, D).
named_supers_of_expr(E, D) :-
    expr_named_part(E, C),
    subclass_of(C, D).
named_supers_of_expr(or([E1|Es]), D) :-
    named_supers_of_expr(E1, D),
    all_named_super(Es, D).

all_named_super([], _).
all_named_super([E|Es], D) :- named_supers_of_expr(E, D), !, all_named_super(Es, D).

%   value_properties(+I, -Ps): the properties I has a value of, stated or
%   through an inverse (I is the object of the inverse): I is in their domains.
value_properties(I, Ps) :-
    \+ rdf_is_bnode(I),
    findall(P, ( rdf(I, P, _) ; rdf(_, Q, I), inverse_prop(P, Q) ), Ps0),
    sort(Ps0, Ps).

%   property_into(+I, -P): an object property that holds into I (each of
%   holds/3's ways: stated, by an inverse, by symmetry, by a hasValue axiom
%   of a class with an instance; a transitive chain ends in one of these).
%   I is in the ranges of P and its super-properties. May repeat P.
property_into(I, P) :- rdf(S, P, I), atom(S).
property_into(I, P) :- rdf(I, Q, O), atom(O), inverse_prop(P, Q).
property_into(I, P) :- symmetric_property(P), holds(I, P, _).
property_into(I, P) :- told_superexpr(C, value(P, I)), instance_of(_, C).

has_some_value(I, P) :-
    subproperty_of(P1, P),
    (   rdf(I, P1, _)
    ;   inverse_prop(P1, Q), rdf(_, Q, I)
    ),
    \+ rdf_is_bnode(I).

%!  ce_instance(?I, +E) is nondet.
%
%   Individual I satisfies class expression E. May yield I more than once.
ce_instance(I, class(C)) :- !,
    member_of(I, C).                % defined classes ask this for every class they name
ce_instance(I, and([E|Es])) :- !,
    select_generator([E|Es], G, Rest),
    ce_instance(I, G),
    all_instance(Rest, I).
ce_instance(I, or(Es)) :- !,
    member(E, Es),
    ce_instance(I, E).
ce_instance(I, oneof(Is)) :- !,
    member(I, Is).
ce_instance(I, E) :-                     % a known individual's told type entails E:
    nonvar(I),                           % no need to infer all its classes first
    entailing_class(E, A),
    rdf(I, rdf:type, T),
    atom(T), \+ rdf_is_bnode(T),
    subclass_of(T, A), !.
ce_instance(I, E) :-
    stated_instance(I, E).
ce_instance(I, E) :-                     % entailed by a class axiom
    entailing_class(E, A),
    member_of(I, A).

% entailing_class(+E, -A): a told axiom of class A says every A is an E (once per E,
% not once per individual asked about).
entailing_class(E, A) :-
    told_superexpr(A, G),
    G \= class(_),
    ce_subsumed(G, E).

% The most selective conjunct generates: a stated value ("locatedIn value
% kitchen": the things in the kitchen), else a named class, else the first.
select_generator(Es, G, Rest) :-
    (   member(V, Es), V = value(_, O), atom(O)
    ->  G = V, selectchk(V, Es, Rest)
    ;   select(class(C), Es, Rest0)
    ->  G = class(C), Rest = Rest0
    ;   Es = [G|Rest]
    ).

% stated_instance(?I, +E): E holds of I by its stated property values.
stated_instance(I, some(P, X)) :-
    value_of(I, P, V),
    value_in(V, X).
stated_instance(I, value(P, V)) :-
    (   V = literal(L)
    ->  atom(P), data_value(I, P, L0), literal_matches(L0, L)
    ;   value_of(I, P, V)
    ).
stated_instance(I, min(N, P, X)) :-
    (   N =< 0
    ->  named_individual(I)
    ;   value_of(I, P, _), \+ rdf_is_bnode(I),
        count_values(I, P, X, Count),
        Count >= N
    ).
stated_instance(I, max(N, P, X)) :-
    named_individual(I),
    count_values(I, P, X, Count),
    Count =< N.
stated_instance(I, exactly(N, P, X)) :-
    named_individual(I),
    count_values(I, P, X, Count),
    Count =:= N.
stated_instance(I, not(X)) :-
    told_disjoint(A, B),
    ce_subsumed(X, B),
    ce_instance(I, A).
stated_instance(I, only(P, X)) :-        % every value is in X by the range
    property_range_expr(P, R),
    ce_subsumed(R, X),
    named_individual(I).

% value_of(?S, +P, ?V): V is a value (IRI or literal(_)) of property expression P.
value_of(S, inverse(P), O) :- !, holds(O, P, S).
value_of(S, P, V) :-
    (   data_property(P)
    ->  data_value(S, P, L), V = literal(L)
    ;   holds(S, P, V)
    ).

value_in(literal(L), X) :- !, literal_in(L, X).
value_in(V, X) :- ce_instance(V, X), !.

count_values(I, P, X, Count) :-
    aggregate_all(count, V, (distinct(V, value_of(I, P, V)), value_in(V, X)), Count).

property_range_expr(P, R) :-
    atom(P),
    subproperty_of(P, Q),
    rdf(Q, rdfs:range, R0),
    rdf_expr(R0, R).

%!  literal_in(+Literal, +Expr) is semidet.
%
%   A literal falls in a datatype expression (class(xsd:...), rdfs:Literal).
literal_in(_, class(T)) :- rdf_equal(T, rdfs:'Literal'), !.
literal_in(_, class(T)) :- thing(T), !.
literal_in(type(T, _), class(T)) :- !.
literal_in(L, class(T)) :- atom(L), rdf_equal(T, xsd:string), !.
literal_in(lang(_, _), class(T)) :- rdf_equal(T, rdf:'langString'), !.
literal_in(type(T0, V), class(T)) :- numeric_type(T0), numeric_type(T), !,
    lexical_fits(T, V).
literal_in(L, oneof(Ls)) :- member(literal(L2), Ls), literal_matches(L, L2), !.

%!  lexical_fits(+Datatype, +Lexical) is semidet.
%
%   Lexical is a valid lexical form of Datatype: booleans, integers (no
%   fraction) and other numbers are checked; other datatypes accept any text.
lexical_fits(T, V) :-
    (   rdf_equal(T, xsd:boolean)
    ->  memberchk(V, [true, false, '1', '0', 1, 0])
    ;   integer_type(T)
    ->  to_number0(V, N), integer(N)
    ;   numeric_type(T)
    ->  to_number0(V, _)
    ;   true
    ).

to_number0(V, N) :- number(V), !, N = V.
to_number0(V, N) :- atom(V), catch(atom_number(V, N), _, fail).

integer_type(T) :-
    member(L, [integer, int, long, short, byte, nonNegativeInteger, positiveInteger]),
    rdf_global_id(xsd:L, T), !.

numeric_type(T) :-
    member(L, [double, float, decimal, integer, int, long, short,
               nonNegativeInteger, positiveInteger]),
    rdf_global_id(xsd:L, T).

%!  literal_matches(+Stored, +Wanted) is semidet.
%
%   Stored and Wanted denote the same value: same text, numbers compared
%   numerically, booleans by truth value, strings case-sensitively.
literal_matches(A, B) :-
    literal_key(A, K),
    literal_key(B, K), !.

literal_key(type(T, V), K) :- !,
    (   rdf_equal(T, xsd:boolean)
    ->  ( memberchk(V, [true, '1', 1]) -> K = bool(true) ; K = bool(false) )
    ;   numeric_type(T), to_number(V, N)
    ->  K = num(N)
    ;   atom_string(V, S), K = str(S)
    ).
literal_key(lang(_, V), str(S)) :- !, atom_string(V, S).
literal_key(V, str(S)) :- atom_string(V, S).

to_number(V, N) :- number(V), !, N0 = V, N is N0 * 1.0.
to_number(V, N) :- atom(V), atom_number(V, N0), N is N0 * 1.0.

		 /*******************************
		 *          SUBSUMPTION         *
		 *******************************/

%!  ce_subsumed(+E, +F) is semidet.
%
%   Class expression E is subsumed by F (every E is an F), structurally,
%   using told axioms and the named hierarchy.
ce_subsumed(E, F) :-
    must_be(ground, E),
    must_be(ground, F),
    subsumed(E, F).

subsumed(E, F) :-
    subsumed_(E, F).

subsumed_(E, E).
subsumed_(_, class(T)) :- thing(T).
subsumed_(class(N), _) :- nothing(N).
subsumed_(class(C), class(D)) :-
    C \== D,
    subclass_of(C, D).
subsumed_(E, and(Fs)) :-
    E \= and(_),
    all_subsume(Fs, E).
subsumed_(and(Es), F) :-
    (   F = and(Fs)
    ->  each_covered(Fs, Es)
    ;   member(X, Es), ce_subsumed(X, F)
    ).
subsumed_(or(Es), F) :-
    all_subsumed(Es, F).
subsumed_(E, or(Fs)) :-
    E \= or(_),
    member(F, Fs),
    ce_subsumed(E, F).
subsumed_(class(C), F) :-               % through a told axiom of a superclass
    F \= class(_),
    \+ nothing(C),
    subclass_of(C, A),
    told_superexpr(A, G),
    G \= class(_),
    ce_subsumed(G, F).
subsumed_(E, class(D)) :-               % D defined: D ≡ G
    E \= class(_),
    told_equivalent_expr(D, G),
    G \= class(_),
    ce_subsumed(E, G).
subsumed_(E, class(D)) :-               % P some X ⊑ domain(P)
    at_least(E, N, P, _), N >= 1,
    property_domain_or_range(P, R),
    ce_subsumed(R, class(D)).
subsumed_(E, F) :-                       % at-least restrictions
    at_least(F, M, Q, Y), M >= 1,
    at_least(E, N, P, X), N >= M,
    prop_sub(P, Q),
    ce_subsumed(X, Y).
subsumed_(E, F) :-
    at_least(F, M, Q, Y), M >= 1,
    E = value(P, V),
    M =< 1,
    prop_sub(P, Q),
    value_in(V, Y).
subsumed_(value(P, V), value(Q, W)) :-
    prop_sub(P, Q),
    (   V = literal(A), W = literal(B)
    ->  literal_matches(A, B)
    ;   V == W
    ).
subsumed_(E, F) :-                       % at-most restrictions
    at_most(F, M, Q, Y),
    at_most(E, N, P, X), N =< M,
    prop_sub(Q, P),
    ce_subsumed(Y, X).
subsumed_(only(P, X), only(Q, Y)) :-
    prop_sub(Q, P),
    ce_subsumed(X, Y).
subsumed_(_, only(Q, Y)) :-             % range(Q) ⊑ Y
    property_range_expr(Q, R),
    ce_subsumed(R, Y).
subsumed_(not(X), not(Y)) :-
    ce_subsumed(Y, X).
subsumed_(E, not(Y)) :-
    E \= not(_),
    ce_disjoint(E, Y).
subsumed_(oneof(Is), F) :-
    all_instance_of(Is, F).

% Positive conjunctions over lists (no negation inside tabled evaluation).
all_subsume([], _).
all_subsume([F|Fs], E) :- ce_subsumed(E, F), all_subsume(Fs, E).
all_subsumed([], _).
all_subsumed([E|Es], F) :- ce_subsumed(E, F), all_subsumed(Es, F).
each_covered([], _).
each_covered([F|Fs], Es) :- member(E, Es), ce_subsumed(E, F), !, each_covered(Fs, Es).
all_instance([], _).
all_instance([E|Es], I) :- ce_instance(I, E), !, all_instance(Es, I).
all_instance_of([], _).
all_instance_of([I|Is], F) :- atom(I), ce_instance(I, F), !, all_instance_of(Is, F).

% at_least(+E, -N, -P, -X): E requires at least N P-values in X.
at_least(some(P, X), 1, P, X).
at_least(min(N, P, X), N, P, X).
at_least(exactly(N, P, X), N, P, X).

% at_most(+E, -N, -P, -X): E allows at most N P-values in X.
at_most(max(N, P, X), N, P, X).
at_most(exactly(N, P, X), N, P, X).
at_most(only(P, not(X)), 0, P, X).

property_domain_or_range(P, D) :-
    atom(P),
    subproperty_of(P, Q),
    (   rdf(Q, rdfs:domain, D0)
    ;   inverse_prop(Q, Inv), rdf(Inv, rdfs:range, D0)   % domain(P) = range(P's inverse)
    ),
    rdf_expr(D0, D).
property_domain_or_range(inverse(P), R) :-
    subproperty_of(P, Q),
    (   rdf(Q, rdfs:range, R0)
    ;   inverse_prop(Q, Inv), rdf(Inv, rdfs:domain, R0)
    ),
    rdf_expr(R0, R).

%!  ce_disjoint(+E, +F) is semidet.
%
%   No individual can be both E and F: through told disjointness of
%   expressions that subsume them, or a complement.
ce_disjoint(E, F) :-
    must_be(ground, E),
    must_be(ground, F),
    disjoint(E, F).

disjoint(E, F) :-                        % told disjointness
    (   E = class(C)                         % fast: through C's named superclasses
    ->  (   subclass_of(C, A),
            told_disjoint(class(A), X),
            ce_subsumed(F, X)
        ;   told_disjoint(X, Y),
            X \= class(_),
            ce_subsumed(E, X),
            ce_subsumed(F, Y)
        )
    ;   F = class(_)
    ->  disjoint(F, E)
    ;   told_disjoint(A, B),
        ce_subsumed(E, A),
        ce_subsumed(F, B)
    ).
disjoint(E, F) :-                        % F ⊑ A, A ⊑ not(G), E ⊑ G
    told_superexpr(A, not(G)),
    ce_subsumed(F, class(A)),
    ce_subsumed(E, G).
disjoint(E, F) :-
    told_superexpr(A, not(G)),
    ce_subsumed(E, class(A)),
    ce_subsumed(F, G).
disjoint(E, not(G)) :-
    ce_subsumed(E, G).
disjoint(not(G), F) :-
    ce_subsumed(F, G).
disjoint(E, F) :-                        % disjoint with every member of a union
    (   union_members(F, Fs), G = E
    ;   union_members(E, Fs), G = F
    ),
    all_disjoint(G, Fs).

%   union_members(+E, -Members): E is a union, or a named class defined as one
%   (Location = Furniture or Room).
union_members(or(Es), Es).
union_members(class(C), Es) :-
    told_equivalent_expr(C, or(Es)).

all_disjoint(_, []).
all_disjoint(E, [F|Fs]) :- disjoint(E, F), !, all_disjoint(E, Fs).

%!  class_unsatisfiable(?C) is nondet.
%
%   Named class C can have no instances: it is subsumed by two disjoint
%   expressions (or by owl:Nothing).
class_unsatisfiable(C) :-
    named_class(C),
    \+ nothing(C),
    (   subclass_of(C, N), nothing(N)
    ->  true
    ;   subclass_of(C, A),
        told_disjoint(class(A), class(B)),
        subclass_of(C, B)
    ->  true
    ;   subclass_of(C, A),
        told_superexpr(A, not(G)),
        ce_subsumed(class(C), G)
    ->  true
    ;   told_disjoint(X, Y),
        X \= class(_),
        ce_subsumed(class(C), X),
        ce_subsumed(class(C), Y)
    ->  true
    ;   subclass_of(C, A),
        told_superexpr(A, R),
        needs_a_value(R, P, D),
        impossible_value(C, P, D)
    ).

% needs_a_value(+Restriction, -P, -D): every instance has a P value in D.
needs_a_value(some(P, D), P, D).
needs_a_value(min(N, P, D), P, D) :- N >= 1.
needs_a_value(exactly(N, P, D), P, D) :- N >= 1.
needs_a_value(value(P, V), P, oneof([V])) :- atom(V).

% impossible_value(+C, +P, +D): no instance of C can have a P value in D: the
% value would be in a class every value of P is in, disjoint with D, or the
% instance in a class every subject of P is in, disjoint with C.
impossible_value(_, P, D) :-
    D \= oneof(_),
    value_class(P, R),
    ce_disjoint(D, R).
impossible_value(C, P, _) :-
    subject_class(P, Dom),
    ce_disjoint(class(C), Dom).

% value_class(+P, -R): every value of P is in R: the range of P or of a
% super-property, or the domain of the inverse of one.
value_class(P, R) :-
    atom(P),
    subproperty_of(P, P2),
    (   rdf(P2, rdfs:range, R0), object_property(P2)
    ;   inverse_prop(P2, Q), rdf(Q, rdfs:domain, R0)
    ),
    rdf_expr(R0, R).

% subject_class(+P, -Dom): every subject of P is in Dom: the domain of P or of a
% super-property, or the range of the inverse of one.
subject_class(P, Dom) :-
    atom(P),
    subproperty_of(P, P2),
    (   rdf(P2, rdfs:domain, D0)
    ;   inverse_prop(P2, Q), rdf(Q, rdfs:range, D0), object_property(Q)
    ),
    rdf_expr(D0, Dom).

		 /*******************************
		 *           ANSWERS            *
		 *******************************/

%!  expr_instances(+E, +Direct, -Is) is det.
%
%   The named individuals satisfying E, sorted. With Direct = true, only
%   those for which no named class strictly below E holds (the OWL API's
%   direct instances).
expr_instances(E, Direct, Is) :-
    (   setof(I, expr_member(E, I), All)
    ->  true
    ;   All = []
    ),
    (   Direct == true
    ->  exclude(has_lower_type(E), All, Is)
    ;   Is = All
    ).

%   expr_member(+E, ?I): the named individuals in E, tabled by E: a question
%   asked again (or after a write that cannot change its answer) reads its
%   table instead of checking every candidate again.
expr_member(E, I) :-
    ce_instance(I, E),
    atom(I), \+ rdf_is_bnode(I), \+ vocabulary_iri(I).

has_lower_type(E, I) :-
    instance_of(I, C),
    ce_subsumed(class(C), E),
    \+ ce_subsumed(E, class(C)).

%!  expr_subclasses(+E, +Direct, -Cs) is det.
%
%   Named classes strictly below E (equivalents excluded, owl:Nothing
%   omitted), sorted; Direct keeps only the nearest.
expr_subclasses(E, Direct, Cs) :-
    (   setof(C, strict_subclass(C, E), All) -> true ; All = [] ),
    (   Direct == true
    ->  exclude(has_between_sub(All), All, Cs)
    ;   Cs = All
    ).

strict_subclass(C, class(D)) :- !,
    subclass_of(C, D),
    \+ subclass_of(D, C),
    \+ nothing(C),
    \+ class_unsatisfiable(C).          % the OWL API puts those with owl:Nothing
strict_subclass(C, E) :-
    named_class(C),
    \+ nothing(C),
    ce_subsumed(class(C), E),
    \+ ce_subsumed(E, class(C)),
    \+ class_unsatisfiable(C).

has_between_sub(All, C) :-
    member(M, All),
    M \== C,
    subclass_of(C, M),
    \+ subclass_of(M, C).

%!  expr_superclasses(+E, +Direct, -Cs) is det.
%
%   Named classes strictly above E, sorted; Direct keeps the nearest.
expr_superclasses(E, Direct, Cs) :-
    (   setof(D, strict_superclass(E, D), All) -> true ; All = [] ),
    (   Direct == true
    ->  exclude(has_between_super(All), All, Cs)
    ;   Cs = All
    ).

strict_superclass(class(C), D) :- !,
    subclass_of(C, D),
    \+ subclass_of(D, C).
strict_superclass(E, D) :-
    named_class(D),
    ce_subsumed(E, class(D)),
    \+ ce_subsumed(class(D), E).

has_between_super(All, D) :-
    member(M, All),
    M \== D,
    subclass_of(M, D),
    \+ subclass_of(D, M).

%!  expr_equivalents(+E, -Cs) is det.
%
%   Named classes equivalent to E, sorted.
expr_equivalents(class(C), Cs) :- !,
    (   setof(D, equivalent_class(C, D), Cs) -> true ; Cs = [] ).
expr_equivalents(E, Cs) :-
    (   setof(D, ( named_class(D),
                   ce_subsumed(E, class(D)),
                   ce_subsumed(class(D), E) ), Cs)
    ->  true
    ;   Cs = []
    ).
