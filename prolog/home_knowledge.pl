:- module(home_knowledge,
          [ default_location/3,     % +Object, -Place, -Filler
            class_default_location/3, % +Class, -Place, -Filler
            usual_at/2,             % +Place, -Object
            room_of/2,              % +Thing, -Room
            known_location/3,       % +Object, -Place, -Property
            home_iri/2              % +Local, -IRI
          ]).
/** <module> What a home robot needs to know about where things are

Built on the OWL reasoner: an object's default places come from
`hasDefaultLocation some C` and `storedAtPlace some C` axioms on its
classes (inherited from superclasses), and from furniture classes that
are `storagePlaceFor some C` of one of its classes; the candidates are
the instances of C. Rooms come from the transitive `locatedIn`.
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(lists)).
:- use_module(owl_rdf).
:- use_module(owl_reasoner).
:- use_module(kb_store).
:- use_module(kb_deps, [kb_rdf/3]).

%   Default places are tabled as the reasoner's answers are (incrementally:
%   every triple read is a dependency, kb_deps.pl): a robot asks the same
%   object's places again and again, and a write drops only what it changes.
goal_expansion(rdf(S, P, O), kb_rdf(S, P, O)).

:- table default_place/3 as incremental.

%!  home_iri(+Local, -IRI) is det.
home_iri(Local, IRI) :-
    kb_prefix(home, NS),
    atom_concat(NS, Local, IRI).

%!  default_location(+Obj, -Place, -Filler) is nondet.
%
%   Place is where Obj usually is, by a class axiom whose filler is Filler
%   (e.g. the mug's Cabinet instances, by "Mug hasDefaultLocation some
%   Cabinet"). Each Place once, with the most specific filler found.
default_location(Obj, Place, Filler) :-
    findall(P-F, default_place(individual(Obj), P, F), Pairs),
    most_specific(Pairs, Place, Filler).

%!  usual_at(+Place, -Obj) is nondet.
%
%   Obj is a thing whose default location (default_location/3) is Place:
%   "What's on the shelf?" says what a default puts there. The axioms are read
%   backwards, from the fillers Place is an instance of to the classes whose
%   axioms name them and their instances, then each Obj checked forwards
%   (a world file's replacesDefaults), so every object is not tried in turn.
usual_at(Place, Obj) :-
    distinct(Obj, usual_at_(Place, Obj)),
    once(default_place(individual(Obj), Place, _)).

usual_at_(Place, Obj) :-
    location_property(P),
    told_superexpr(A, some(P1, Filler)),
    atom(P1),
    subproperty_of(P1, P),
    ce_instance(Place, Filler),
    instance_of(Obj, A).
usual_at_(Place, Obj) :-
    home_iri(storagePlaceFor, SP),
    instance_of(Place, F),
    told_superexpr(F, some(P1, X)),
    atom(P1), subproperty_of(P1, SP),
    ce_instance(Obj, X).

%!  class_default_location(+Class, -Place, -Filler) is nondet.
%
%   Where things of Class usually are, by the same axioms read from Class and
%   its superclasses rather than from an individual's types: "Where do mugs
%   go?" in a home that has no mug (the small flat: "Mug hasDefaultLocation
%   some Cabinet", and its sink cabinet is a Cabinet). A world file's
%   replacesDefaults sets the ontology's axioms aside as for an individual.
class_default_location(Class, Place, Filler) :-
    findall(P-F, default_place(class(Class), P, F), Pairs),
    most_specific(Pairs, Place, Filler).

%   most_specific(+Pairs, -Place, -Filler): each Place once, with the most
%   specific filler found for it (of equivalent fillers, the first).
most_specific(Pairs0, Place, Filler) :-
    sort(Pairs0, Pairs),
    member(Place-Filler, Pairs),
    \+ ( member(Place-F2, Pairs), F2 \== Filler,
         ce_subsumed(F2, Filler), \+ ce_subsumed(Filler, F2) ),
    \+ ( member(Place-F3, Pairs), F3 @< Filler,        % equivalent fillers: the first
         ce_subsumed(F3, Filler), ce_subsumed(Filler, F3) ).

%   default_place(+Subject, -Place, -Filler): a default location of Subject,
%   individual(Obj) (by its types) or class(C) (by C and its superclasses),
%   from a hasDefaultLocation axiom or a place's storagePlaceFor axiom.
default_place(Subject, Place, Filler) :-
    location_property(P),
    subject_in(Subject, A),
    told_superexpr(A, some(P1, Filler)),
    atom(P1),
    subproperty_of(P1, P),
    \+ set_aside(Subject, A, some(P1, Filler)),
    ce_instance(Place, Filler),
    \+ Subject = individual(Place).
default_place(Subject, Place, class(F)) :-
    home_iri(storagePlaceFor, SP),
    told_superexpr(F, some(P1, X)),
    atom(P1), subproperty_of(P1, SP),
    subject_fits(Subject, X),
    \+ set_aside(Subject, F, some(P1, X)),
    instance_of(Place, F),
    \+ Subject = individual(Place).

subject_in(individual(Obj), A) :- instance_of(Obj, A).
subject_in(class(C), A) :- subclass_of(C, A).

subject_fits(individual(Obj), X) :- ce_instance(Obj, X).
subject_fits(class(C), X) :- ce_subsumed(class(C), X).

%   set_aside(+Subject, +Class, +Expr): the axiom "Class subClassOf Expr" is one
%   of the ontology graph's, and a world file replaces the default locations of
%   a class of Subject (home:replacesDefaults): in that home only its own count.
set_aside(Subject, A, Expr) :-
    home_iri(replacesDefaults, R),
    once(( rdf(C, R, _), subject_in(Subject, C) )),
    once(( rdf(A, rdfs:subClassOf, N, G), ontology_graph(G), rdf_expr(N, Expr) )).

ontology_graph(ontology).
ontology_graph(ontology:_).

location_property(P) :- home_iri(hasDefaultLocation, P).
location_property(P) :- rdf_global_id(knowrob:storedAtPlace, P).

%!  room_of(+Thing, -Room) is nondet.
room_of(Thing, Room) :-
    home_iri(locatedIn, L),
    home_iri('Room', R),
    holds(Thing, L, Room),
    instance_of(Room, R).
room_of(Room, Room) :-
    home_iri('Room', R),
    instance_of(Room, R).

%!  known_location(+Obj, -Place, -Property) is nondet.
%
%   Where the KB knows Obj is now (isOn / isInside), stated or observed.
known_location(Obj, Place, P) :-
    member(L, [isOn, isInside]),
    home_iri(L, P),
    holds(Obj, P, Place).
