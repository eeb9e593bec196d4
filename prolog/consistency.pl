:- module(consistency,
          [ kb_violations/1,        % -Violations
            kb_violations/2,        % +Focus, -Violations
            kb_consistent/0,
            violation/3,            % -Rule, -Message, -Triples
            violation/4             % +Focus, -Rule, -Message, -Triples
          ]).
/** <module> Consistency checking that names the offending triples

A violation is violation(Rule, Message, Triples): the rule broken, a
sentence for a person, and the stated triples t(S, P, O) that together
break it. Rules:

  * disjoint_classes: an individual belongs to two disjoint classes
  * domain / range: a property value puts its subject or object in a
    class disjoint with one it has
  * datatype_range: a data value that is not of the property's datatype
  * functional_property: two different values of a functional property
  * unsatisfiable_class: a class that can have no instances
  * non_simple_property: a property whose values are counted (functional,
    inverse-functional, a cardinality restriction) that is transitive, has
    a transitive sub-property or a property chain, or is the inverse of one:
    OWL 2 DL forbids it (a reasoner can decide nothing about such a count),
    so the KB refuses it rather than keep an ontology no OWL tool reads
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(ordsets)).
:- use_module(owl_rdf).
:- use_module(owl_reasoner).
:- use_module(kb_names).

%!  kb_violations(-Vs) is det.
kb_violations(Vs) :-
    kb_violations(all, Vs).

%!  kb_violations(+Focus, -Vs) is det.
%
%   Focus is `all` or a list of entities: then only the violations in which
%   one of them takes part are computed (cheap, for checking a write).
kb_violations(Focus, Vs) :-
    findall(violation(R, M, Ts), violation(Focus, R, M, Ts), Vs0),
    sort(Vs0, Vs).

%!  kb_consistent is semidet.
kb_consistent :-
    \+ violation(_, _, _).

%!  violation(-Rule, -Message, -Triples) is nondet.
violation(Rule, Msg, Triples) :-
    violation(all, Rule, Msg, Triples).

%!  violation(+Focus, -Rule, -Message, -Triples) is nondet.
violation(Focus, Rule, Msg, Triples) :-
    (   Focus == all
    ->  violation_(_, Rule, Msg, Triples)
    ;   member(E, Focus),
        violation_(E, Rule, Msg, Triples)
    ).

% violation_(?Focus, ...): Focus, if bound, is the individual (or class)
% the violation is about.
violation_(I, disjoint_classes, Msg, Triples) :-
    distinct(I-A-B, ( disjoint_member(I, A0, B0), msort([A0, B0], [A, B]) )),
    % left to the domain/range rule when that one reports it (it names the
    % triple); reported here otherwise, so nothing is missed
    \+ ( domain_range_caused(I, A, B), domain_range_violation(I) ),
    why_member(I, A, TA),
    why_member(I, B, TB),
    append(TA, TB, Triples0), sort(Triples0, Triples),
    fmt(Msg, '~w is both ~w and ~w, which are disjoint', [I, A, B]).
violation_(X, Rule, Msg, [t(S, P, O)|Why]) :-
    member(Rule-Side, [domain-subject, range-object]),
    side_class(Side, P, C),
    (Side == subject -> X = S ; X = O),
    rdf(S, P, O),
    atom(O),
    once(domain_range_conflict(X, C, S, P, O, Other, Why)),
    fmt(Msg, '~w of ~w makes ~w a ~w, but it is a ~w, which is disjoint',
        [P, S, X, C, Other]).

violation_(S, datatype_range, Msg, [t(S, P, literal(L))]) :-
    rdf(P, rdfs:range, DT),
    data_property(P),
    \+ rdf_is_bnode(DT),
    rdf(S, P, literal(L)),
    \+ literal_fits(L, DT),
    fmt(Msg, 'the value ~w of ~w on ~w is not a ~w', [L, P, S, DT]).
violation_(S, functional_property, Msg, Triples) :-
    functional_property(P),
    distinct(S-V1-V2, ( functional_value(S, P, V1), functional_value(S, P, V2),
                        V1 @< V2, \+ same_value(V1, V2) )),
    value_why(S, P, V1, T1), value_why(S, P, V2, T2),
    append(T1, T2, Triples0), sort(Triples0, Triples),
    fmt(Msg, '~w is functional but ~w has two values', [P, S]).

violation_(F, unsatisfiable_class, Msg, Triples) :-
    (   var(F)
    ->  class_unsatisfiable(C)
    ;   named_class(F),
        distinct(C, ( subclass_of(C, F), class_unsatisfiable(C) ))
    ),
    findall(t(C, rdfs:subClassOf, D), rdf(C, rdfs:subClassOf, D), Ts0),
    maplist(global_triple, Ts0, Triples),
    fmt(Msg, 'class ~w can have no instances', [C]).

violation_(P, non_simple_property, Msg, [Counted|Why]) :-
    counted_property(P, Counted, How),
    once(non_simple(P, Why, Reason)),
    fmt(Msg, '~w cannot be ~w: ~w, and OWL 2 DL counts the values of simple properties only',
        [P, How, Reason]).

% counted_property(?P, -Triple, -How): the stated triple that counts P's values.
counted_property(P, t(P, rdf:type, owl:'FunctionalProperty'), functional) :-
    rdf(P, rdf:type, owl:'FunctionalProperty'),
    object_property(P).
counted_property(P, t(P, rdf:type, owl:'InverseFunctionalProperty'), 'inverse-functional') :-
    rdf(P, rdf:type, owl:'InverseFunctionalProperty').
counted_property(P, G, 'used in a cardinality restriction') :-
    member(Card, [owl:maxCardinality, owl:minCardinality, owl:cardinality,
                  owl:maxQualifiedCardinality, owl:minQualifiedCardinality,
                  owl:qualifiedCardinality]),
    rdf(R, Card, _),
    rdf(R, owl:onProperty, P),
    global_triple(t(R, owl:onProperty, P), G).

% non_simple(+P, -Triples, -Reason): why P is not simple (OWL 2 structural spec 11.2).
non_simple(P, [t(Q, rdf:type, owl:'TransitiveProperty')], Reason) :-
    subproperty_of(Q, P),
    transitive_property(Q),
    (   Q == P
    ->  Reason = 'it is transitive'
    ;   format(atom(Reason), 'its sub-property ~w is transitive', [Q])
    ).
non_simple(P, Triples, Reason) :-
    subproperty_of(Q, P),
    rdf(Q, owl:propertyChainAxiom, Chain),
    global_triple(t(Q, owl:propertyChainAxiom, Chain), T),
    Triples = [T],
    format(atom(Reason), '~w is defined by a property chain', [Q]).
non_simple(P, [Inverse|Why], Reason) :-
    (   rdf(P, owl:inverseOf, Q), Inverse = t(P, owl:inverseOf, Q)
    ;   rdf(Q, owl:inverseOf, P), Inverse = t(Q, owl:inverseOf, P)
    ),
    Q \== P,
    non_simple_direct(Q, Why),
    format(atom(Reason), 'it is the inverse of ~w, which is transitive', [Q]).

non_simple_direct(Q, [t(T, rdf:type, owl:'TransitiveProperty')]) :-
    subproperty_of(T, Q),
    transitive_property(T).

% The most specific class of X that conflicts with C (one report a triple).
domain_range_conflict(X, C, S, P, O, Other, Why) :-
    instance_of(X, Other),
    Other \== C,
    ce_disjoint(class(C), class(Other)),
    why_member(X, Other, Why0),
    exclude(==(t(S, P, O)), Why0, Why),
    Why \== [],
    \+ ( instance_of(X, Lower), Lower \== Other,
         subclass_of(Lower, Other), \+ subclass_of(Other, Lower),
         ce_disjoint(class(C), class(Lower)) ).

disjoint_member(I, A, B) :-
    (   var(I)
    ->  named_individual(I)
    ;   true
    ),
    % One table of I's classes: asking instance_of(I, B0) for each disjoint
    % class B0 made a table per pair (a write of 1,000 new individuals took 14 s).
    findall(C, instance_of(I, C), Cs0), sort(Cs0, Cs),
    member(A0, Cs),
    (   told_disjoint(class(A0), class(B0)),
        ord_memberchk(B0, Cs)
    ;   told_equivalent_expr(A0, or(_)),     % a union, each of whose members is
        member(B0, Cs), B0 \== A0,           % disjoint with another class of I
        ce_disjoint(class(A0), class(B0))
    ),
    most_specific_type(I, A0, A),
    most_specific_type(I, B0, B).

% A stated type of I below C, to name the class a person wrote.
most_specific_type(I, C, T) :-
    (   rdf(I, rdf:type, T), atom(T), \+ rdf_is_bnode(T),
        subclass_of(T, C)
    ->  true
    ;   T = C
    ).

% Reported by the domain/range rule instead, which names the triple.
domain_range_caused(I, A, B) :-
    (   side_class(_, P, C), (rdf(I, P, _) ; rdf(_, P, I)),
        ( subclass_of(C, A) ; subclass_of(C, B) )
    ),
    !.

side_class(subject, P, C) :-
    rdf(P, rdfs:domain, C), atom(C), \+ rdf_is_bnode(C), object_or_data(P).
side_class(object, P, C) :-
    rdf(P, rdfs:range, C), atom(C), \+ rdf_is_bnode(C), object_property(P).

object_or_data(P) :- object_property(P), !.
object_or_data(P) :- data_property(P).

%!  why_member(+I, +C, -Triples) is det.
%
%   Stated triples that put I in C: its rdf:type triples below C, or the
%   property values whose domain or range is below C.
why_member(I, C, Triples) :-
    findall(T, why_member_(I, C, T), Ts0),
    maplist(global_triple, Ts0, Ts1),
    sort(Ts1, Triples).

why_member_(I, C, t(I, rdf:type, T)) :-
    rdf(I, rdf:type, T), \+ rdf_is_bnode(T), subclass_of(T, C).
why_member_(I, C, t(I, P, O)) :-
    rdf(P, rdfs:domain, D), atom(D), \+ rdf_is_bnode(D), subclass_of(D, C),
    rdf(I, P, O).
why_member_(I, C, t(S, P, I)) :-
    rdf(P, rdfs:range, R), atom(R), \+ rdf_is_bnode(R), object_property(P),
    subclass_of(R, C),
    rdf(S, P, I).

global_triple(t(S0, P0, O0), t(S, P, O)) :-
    rdf_global_id(S0, S), rdf_global_id(P0, P),
    (   O0 = literal(_) -> O = O0 ; rdf_global_id(O0, O) ).

% literal_fits(+Literal, +Range): the value is of the range datatype, with a
% valid lexical form (integers fit decimal and double ranges, not the reverse).
literal_fits(L, DT) :- rdf_equal(DT, rdfs:'Literal'), !, ground(L).
literal_fits(L, DT) :- atom(L), !, ( rdf_equal(DT, xsd:string) ; \+ xsd_like(DT) ), !.
literal_fits(lang(_, _), DT) :- !, ( rdf_equal(DT, rdf:langString) ; rdf_equal(DT, xsd:string) ), !.
literal_fits(type(T, V), DT) :-
    (   T == DT -> true
    ;   numeric(T), numeric(DT) -> true
    ;   \+ xsd_like(DT)                   % a user datatype: not checked
    ),
    lexical_fits(DT, V).

xsd_like(DT) :- rdf_global_id(xsd:_, DT), !.
xsd_like(DT) :- rdf_equal(DT, rdfs:'Literal').

numeric(T) :-
    member(L, [double, float, decimal, integer, int, long, short, byte,
               nonNegativeInteger, positiveInteger]),
    rdf_global_id(xsd:L, T), !.

same_value(literal(A), literal(B)) :- !, literal_matches(A, B).
same_value(A, B) :- A == B.

fmt(Msg, Format, Args0) :-
    maplist(show, Args0, Args),
    format(string(Msg), Format, Args).

show(literal(L), S) :- !, show(L, S).
show(type(_, V), S) :- !, format(string(S), '"~w"', [V]).
show(lang(_, V), S) :- !, format(string(S), '"~w"', [V]).
show(X, S) :- atom(X), entity_kind(X, _), !, label_of(X, L), format(string(S), '~w', [L]).
show(X, S) :- format(string(S), '~w', [X]).

% A value of P on S: stated, or entailed (a hasValue axiom of one of S's
% classes, an inverse, a sub-property): the functional rule counts both.
functional_value(S, P, V) :-
    (   var(S) -> rdf(S, P, _) ; true ),
    (   data_property(P)
    ->  data_value(S, P, L), V = literal(L)
    ;   holds(S, P, V)
    ).

% The triples behind a value: the stated one, else S's type triples that
% bring the class whose hasValue axiom gives it.
value_why(S, P, V, [t(S, P, V)]) :-
    rdf(S, P, V), !.
value_why(S, P, literal(L), Triples) :-
    told_superexpr(C, value(P, literal(L))), instance_of(S, C), !,
    why_member(S, C, Triples).
value_why(S, P, V, Triples) :-
    told_superexpr(C, value(P, V)), instance_of(S, C), !,
    why_member(S, C, Triples).
value_why(S, P, V, [t(S, P, V)]).

domain_range_violation(I) :-
    (   violation_(I, domain, _, _) ; violation_(I, range, _, _) ), !.
