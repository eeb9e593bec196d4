:- use_module(home_knowledge).
:- use_module(kb_store).
:- use_module(library(semweb/rdf_db)).
:- use_module(library(lists)).

/** <test> home_knowledge: default locations, rooms, known locations

fixtures/home_layout.ttl: a tiny house in the home: / hw: namespaces.
Cup hasDefaultLocation some Furniture, Mug (⊑ Cup) hasDefaultLocation some
Cabinet, TravelMug ⊑ Mug; Shelf storagePlaceFor some Book; Plate
storedAtPlace some Cupboard. Two cabinets (kitchen, living room), a table,
a shelf and a cupboard, each in a room.
*/

:- begin_tests(home_knowledge,
               [ setup(kb_load_file('fixtures/home_layout.ttl', test_home, _)),
                 cleanup(kb_drop_graph(test_home))
               ]).

:- rdf_meta
    g(t, -),
    places(r, -),
    places_with(r, -),
    rooms(r, -).

g(X, X).

places(O, Ps) :-
    kb_sync,
    findall(P, default_location(O, P, _), Ps0), sort(Ps0, Ps).
places_with(O, PFs) :-
    kb_sync,
    findall(P-F, default_location(O, P, F), PFs0), sort(PFs0, PFs).
rooms(T, Rs) :-
    kb_sync,
    findall(R, room_of(T, R), Rs0), sort(Rs0, Rs).

% Default places are tabled: a write that changes an object's classes changes them,
% logged or not, and a write elsewhere leaves them as they were.
test(default_location_follows_a_type_write, [Before, Mug, After, Raw, Gone] == [[], Exp, [], Exp, []]) :-
    rdf_global_id(hw:new_thing, T), rdf_global_id(home:'Mug', Mug0),
    places(hw:new_thing, Before),
    kb_write([a(T, rdf:type, Mug0, test_home_w)]),
    places(hw:new_thing, Mug),
    kb_write([a(hw:table1, rdfs:comment, literal("unrelated"), test_home_w)]),
    places(hw:new_thing, Mug2), assertion(Mug2 == Mug),
    kb_write([d(T, rdf:type, Mug0, test_home_w)]),
    places(hw:new_thing, After),
    rdf_assert(T, rdf:type, Mug0, test_home_w),           % past kb_write: no log says so
    places(hw:new_thing, Raw),
    rdf_retractall(T, _, _, test_home_w),
    places(hw:new_thing, Gone),
    kb_drop_graph(test_home_w),
    g([hw:cabinet1, hw:cabinet2, hw:cupboard1, hw:shelf1, hw:table1], Exp).

test(home_iri, I == 'https://w3id.org/homekb/ontology#Mug') :-
    home_iri('Mug', I).

test(default_location_from_class_axioms, Ps == Exp) :-
    places(hw:mug1, Ps),    % Mug: some Cabinet; Cup: some Furniture
    g([hw:cabinet1, hw:cabinet2, hw:cupboard1, hw:shelf1, hw:table1], Exp).
test(default_location_each_place_once) :-
    kb_sync,
    rdf_global_id(hw:mug1, M),
    findall(P, default_location(M, P, _), Ps),
    msort(Ps, Sorted), sort(Ps, Set),
    assertion(Sorted == Set).
test(default_location_inherited_from_superclass, Ps == Exp) :-
    places(hw:travel_mug1, Ps),
    g([hw:cabinet1, hw:cabinet2, hw:cupboard1, hw:shelf1, hw:table1], Exp).
test(default_location_names_the_axiom_filler) :-
    places_with(hw:mug1, PFs),
    g([hw:table1, class(home:'Furniture')], [T, F]),
    assertion(memberchk(T-F, PFs)).          % (g/2 does not expand inside A-B)
% BUG: home_knowledge default_location/3 documents "each Place once, with the
% most specific filler found", but distinct(Place, ...) keeps the first
% filler found: the cabinets come back with class(home:Furniture) (from
% Cup's axiom), not class(home:Cabinet) (from Mug's).
% Which filler comes first depends on the order the tables were filled, so
% the test starts from empty tables, as a fresh query would.
test(default_location_most_specific_filler,
     [ Fs == [Exp, Exp] ]) :-
    abolish_all_tables,
    kb_sync,
    rdf_global_id(hw:mug1, M),
    rdf_global_id(hw:cabinet1, C1), rdf_global_id(hw:cabinet2, C2),
    findall(F, ( member(C, [C1, C2]), default_location(M, C, F) ), Fs),
    g(class(home:'Cabinet'), Exp).
test(default_location_from_storage_place, PFs == Exp) :-
    places_with(hw:book1, PFs),             % Shelf storagePlaceFor some Book
    g([hw:shelf1, class(home:'Shelf')], [P, F]), Exp = [P-F].
test(default_location_from_stored_at_place, PFs == Exp) :-
    places_with(hw:plate1, PFs),            % Plate storedAtPlace some Cupboard
    g([hw:cupboard1, class(home:'Cupboard')], [P, F]), Exp = [P-F].
test(default_location_none, Ps == []) :-
    places(hw:sock1, Ps).
test(default_location_not_for_furniture, Ps == []) :-
    places(hw:table1, Ps).

test(room_of_furniture, Rs == Exp) :-
    rooms(hw:cabinet1, Rs),
    g([hw:kitchen], Exp).
test(room_of_object_on_furniture, Rs == Exp) :-
    rooms(hw:mug1, Rs),                     % isOn table1, table1 inRoom living_room
    g([hw:living_room], Exp).
test(room_of_object_inside_furniture, Rs == Exp) :-
    rooms(hw:plate1, Rs),                   % isInside cabinet1, in the kitchen
    g([hw:kitchen], Exp).
test(room_of_room_is_itself, Rs == Exp) :-
    rooms(hw:kitchen, Rs),
    g([hw:kitchen], Exp).
test(room_of_unplaced, Rs == []) :-
    rooms(hw:sock1, Rs).

test(known_location_is_on, L == Exp) :-
    kb_sync,
    rdf_global_id(hw:mug1, M),
    findall(P-Pr, known_location(M, P, Pr), L),
    g([hw:table1, home:isOn], [T, IsOn]), Exp = [T-IsOn].
test(known_location_is_inside, L == Exp) :-
    kb_sync,
    rdf_global_id(hw:plate1, M),
    findall(P-Pr, known_location(M, P, Pr), L),
    g([hw:cabinet1, home:isInside], [C, In]), Exp = [C-In].
test(known_location_unknown, L == []) :-
    kb_sync,
    rdf_global_id(hw:sock1, M),
    findall(P, known_location(M, P, _), L).
test(known_location_follows_observation, L == [T]) :-
    rdf_global_id(hw:sock1, S), rdf_global_id(hw:table1, T),
    rdf_global_id(home:isOn, On),
    setup_call_cleanup(
        rdf_assert(S, On, T, test_home),
        ( kb_sync, findall(P, known_location(S, P, _), L) ),
        rdf_retractall(S, On, T, test_home)).

%   Class-level defaults ("Where do mugs go?" with no mug in the house): the
%   same places and fillers as an individual whose only type is the class.
class_places_with(C, PFs) :-
    kb_sync,
    findall(P-F, class_default_location(C, P, F), PFs0), sort(PFs0, PFs).

test(class_default_location_equals_its_individuals,
     [ forall(member(C-I, ['TravelMug'-travel_mug1, 'Mug'-mug1, 'Book'-book1,
                           'Plate'-plate1, 'Sock'-sock1])) ]) :-
    home_iri(C, CI), rdf_global_id(hw:I, II),
    class_places_with(CI, Class),
    places_with(II, Individual),
    assertion(Class == Individual).
test(class_default_location_most_specific_filler, Fs == [Exp, Exp]) :-
    abolish_all_tables,
    kb_sync,
    home_iri('Mug', M),
    rdf_global_id(hw:cabinet1, C1), rdf_global_id(hw:cabinet2, C2),
    findall(F, ( member(C, [C1, C2]), class_default_location(M, C, F) ), Fs),
    g(class(home:'Cabinet'), Exp).
test(class_default_location_of_a_class_with_no_individual, Ps == Exp) :-
    % a class added for this test, below Plate, with no instance: Plate's cupboard
    rdf_global_id(home:'SoupPlate', SP), rdf_global_id(home:'Plate', P),
    setup_call_cleanup(
        rdf_assert(SP, rdfs:subClassOf, P, test_home),
        ( class_places_with(SP, PFs), findall(X, member(X-_, PFs), Ps) ),
        rdf_retractall(SP, rdfs:subClassOf, P, test_home)),
    g([hw:cupboard1], Exp).
test(usual_at_is_default_location_backwards,
     [ forall(member(P, [cabinet1, cabinet2, table1, shelf1, cupboard1, kitchen])) ]) :-
    kb_sync,
    rdf_global_id(hw:P, PI),
    findall(O, usual_at(PI, O), Os0), msort(Os0, Os),
    findall(O, ( rdf(O, rdf:type, owl:'NamedIndividual'), default_location(O, PI, _) ), Fs0), sort(Fs0, Fs),
    assertion(Os == Fs).
test(usual_at_a_shelf, Os == Exp) :-
    kb_sync,
    rdf_global_id(hw:shelf1, S),
    findall(O, usual_at(S, O), Os0), sort(Os0, Os),
    g([hw:book1, hw:mug1, hw:travel_mug1], Exp).   % Book's storage place; Cup: some Furniture
test(class_default_location_none, Ps == []) :-
    home_iri('Sock', S),
    class_places_with(S, Ps).

:- end_tests(home_knowledge).
