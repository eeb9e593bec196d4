:- module(kb_methods,
          [ % Thesis Table 2.1: data reasoning
            get_all_classes_of_individual/2,          % +I, -Classes
            get_data_prop_values_of_indiv/3,          % +I, +P, -Literals
            get_equivalent_classes_of_class_expression/3, % +E, +Direct, -Classes
            get_first_type_of_individual/3,           % +I, +Direct, -Class
            get_individuals_of_class/3,               % +C, +Direct, -Is
            get_instances_of_class_expression/3,      % +E, +Direct, -Is
            get_object_property_of_individual/3,      % +I, +P, -Os
            get_prop_values_of_indiv/3,               % +I, +P, -Values
            get_super_classes_of_class_expression/3,  % +E, +Direct, -Classes
            get_sub_classes_of_class_expression/3,    % +E, +Direct, -Classes
            individual_belongs_to_class/2,            % +I, +C
            % Thesis Table 2.2: data access (stated facts)
            check_exists_class/1,                     % +IRI
            check_individual_exists/1,                % +IRI
            contains_a_data_property/1,               % +IRI
            contains_a_data_type/1,                   % +IRI
            contains_an_individual/1,                 % +IRI
            contains_an_object_property/1,            % +IRI
            entity_exists/1,                          % +IRI
            get_classes_name/1,                       % -IRIs
            get_first_instance_of_class/2,            % +C, -I
            get_immediate_super_class_of/2,           % +C, -D
            get_individuals_name/1,                   % -IRIs
            get_super_classes_of_class/3,             % +C, +Direct, -Classes
            get_range_of_data_property/2,             % +P, -Ranges
            get_owl_literal_of_datatype/3,            % +Text, +Datatype, -Literal
            get_one_class/2,                          % +Name, -IRI
            get_one_individual/2,                     % +Name, -IRI
            get_one_data_property/2,                  % +Name, -IRI
            get_one_object_property/2,                % +Name, -IRI
            get_one_data_type/2,                      % +Name, -IRI
            get_owl_datatype/2,                       % +Name, -IRI
            get_name_of_class_as_ontology/2           % +Name, -LocalName
          ]).
/** <module> The knowledge methods of the thesis (Tables 2.1 and 2.2)

Table 2.1's methods reason (what follows from the axioms); Table 2.2's
only read what is stated. Both take IRIs and class-expression terms;
kb_names.pl turns what a person says into those, and homekb_api.pl exposes
them to Python. Thesis camelCase names become snake_case.

"Direct" means nearest, as in the OWL API: direct types are the most
specific classes, direct superclasses the nearest ones. For
get_equivalent_classes_of_class_expression, Direct = true returns only the
told equivalences (the thesis's "directly stated").
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(owl_rdf).
:- use_module(owl_reasoner).
:- use_module(kb_names).
:- use_module(kb_store, [kb_prefix/2]).

		 /*******************************
		 *     TABLE 2.1: REASONING     *
		 *******************************/

%!  get_all_classes_of_individual(+I, -Classes) is det.
%
%   Every named class I belongs to, with all superclasses, sorted.
get_all_classes_of_individual(I, Classes) :-
    (   setof(C, instance_of(I, C), Classes) -> true ; Classes = [] ).

%!  get_data_prop_values_of_indiv(+I, +P, -Literals) is det.
get_data_prop_values_of_indiv(I, P, Ls) :-
    (   setof(literal(L), data_value(I, P, L), Ls) -> true ; Ls = [] ).

%!  get_object_property_of_individual(+I, +P, -Os) is det.
get_object_property_of_individual(I, P, Os) :-
    (   setof(O, holds(I, P, O), Os) -> true ; Os = [] ).

%!  get_prop_values_of_indiv(+I, +P, -Values) is det.
%
%   Values of P, whichever kind of property it is.
get_prop_values_of_indiv(I, P, Vs) :-
    (   data_property(P)
    ->  get_data_prop_values_of_indiv(I, P, Vs)
    ;   object_property(P)
    ->  get_object_property_of_individual(I, P, Vs)
    ;   (   setof(V, rdf(I, P, V), Vs) -> true ; Vs = [] )   % annotations
    ).

%!  get_equivalent_classes_of_class_expression(+E, +Direct, -Cs) is det.
get_equivalent_classes_of_class_expression(E, true, Cs) :- !,
    (   setof(C, told_equivalent(E, C), Cs) -> true ; Cs = [] ).
get_equivalent_classes_of_class_expression(E, _, Cs) :-
    expr_equivalents(E, Cs).

told_equivalent(class(C), D) :-
    told_equivalent_expr(C, class(D)), D \== C.
told_equivalent(E, C) :-
    E \= class(_),
    canonical(E, K),
    told_equivalent_expr(C, E2),
    E2 \= class(_),
    canonical(E2, K).

% canonical(+E, -K): E with the operands of and/or/oneof sorted, so that
% "Room or Furniture" matches a told "Furniture or Room".
canonical(E, K) :-
    (   E =.. [Op, Args], memberchk(Op, [and, or, oneof]), is_list(Args)
    ->  maplist(canonical, Args, Ks0), msort(Ks0, Ks), K =.. [Op, Ks]
    ;   compound(E)
    ->  E =.. [F|As], maplist(canonical, As, Ks), K =.. [F|Ks]
    ;   K = E
    ).

%!  get_first_type_of_individual(+I, +Direct, -C) is semidet.
%
%   The first of I's types: of its direct (most specific) types when Direct
%   is true, else of all its types, ordered most specific first and then by
%   label. Fails if I has no type.
get_first_type_of_individual(I, Direct, C) :-
    get_all_classes_of_individual(I, All0),
    exclude(is_thing, All0, All),
    All \== [],
    (   Direct == true
    ->  exclude(has_lower(All), All, Cands)
    ;   Cands = All
    ),
    map_list_to_pairs(specificity_key(I, All), Cands, Keyed),
    keysort(Keyed, [_-C|_]).

is_thing(C) :- rdf_equal(C, owl:'Thing').

has_lower(All, C) :-
    member(D, All), D \== C,
    subclass_of(D, C), \+ subclass_of(C, D).

% Most specific first; among equals a stated type, then our namespace, then label.
specificity_key(I, All, C, k(Above, Told, NS, Label)) :-
    aggregate_all(count, ( member(D, All), D \== C, subclass_of(C, D) ), Above0),
    Above is -Above0,
    (   rdf(I, rdf:type, C) -> Told = 0 ; Told = 1 ),
    (   kb_prefix(home, H), sub_atom(C, 0, _, _, H) -> NS = 0 ; NS = 1 ),
    label_of(C, Label).

%!  get_individuals_of_class(+C, +Direct, -Is) is det.
get_individuals_of_class(C, Direct, Is) :-
    expr_instances(class(C), Direct, Is).

%!  get_instances_of_class_expression(+E, +Direct, -Is) is det.
get_instances_of_class_expression(E, Direct, Is) :-
    expr_instances(E, Direct, Is).

%!  get_super_classes_of_class_expression(+E, +Direct, -Cs) is det.
get_super_classes_of_class_expression(E, Direct, Cs) :-
    expr_superclasses(E, Direct, Cs).

%!  get_sub_classes_of_class_expression(+E, +Direct, -Cs) is det.
get_sub_classes_of_class_expression(E, Direct, Cs) :-
    expr_subclasses(E, Direct, Cs).

%!  individual_belongs_to_class(+I, +C) is semidet.
individual_belongs_to_class(I, C) :-
    instance_of(I, C), !.

		 /*******************************
		 *      TABLE 2.2: ACCESS       *
		 *******************************/

check_exists_class(C) :- entity_kind(C, class), !.
check_individual_exists(I) :- entity_kind(I, individual), !.
contains_an_individual(I) :- check_individual_exists(I).
contains_a_data_property(P) :- entity_kind(P, data_property), !.
contains_an_object_property(P) :- entity_kind(P, object_property), !.
contains_a_data_type(T) :- entity_kind(T, datatype), !.
entity_exists(E) :- entity_kind(E, _), !.

%!  get_classes_name(-IRIs) is det.
get_classes_name(Cs) :-
    findall(C, named_class(C), Cs).

%!  get_individuals_name(-IRIs) is det.
get_individuals_name(Is) :-
    findall(I, named_individual(I), Is).

%!  get_first_instance_of_class(+C, -I) is semidet.
%
%   The first stated instance of C (sorted by IRI), else the first inferred.
get_first_instance_of_class(C, I) :-
    (   setof(X, rdf(X, rdf:type, C), [I|_])
    ->  true
    ;   expr_instances(class(C), false, [I|_])
    ).

%!  get_immediate_super_class_of(+C, -D) is semidet.
%
%   The first stated named superclass of C.
get_immediate_super_class_of(C, D) :-
    get_super_classes_of_class(C, true, [D|_]).

%!  get_super_classes_of_class(+C, +Direct, -Cs) is det.
%
%   Stated superclasses: Direct = true gives the told ones only, false
%   their transitive closure over told subClassOf.
get_super_classes_of_class(C, true, Cs) :- !,
    (   setof(D, E^( told_superexpr(C, E), E = class(D), D \== C,
                     \+ rdf(C, owl:equivalentClass, D),
                     \+ rdf(D, owl:equivalentClass, C) ), Cs)
    ->  true
    ;   Cs = []
    ).
get_super_classes_of_class(C, _, Cs) :-
    (   setof(D, told_ancestor(C, D), Cs) -> true ; Cs = [] ).

told_ancestor(C, D) :-
    told_ancestor_(C, D, [C]).
told_ancestor_(C, D, Seen) :-
    rdf(C, rdfs:subClassOf, M), atom(M), \+ rdf_is_bnode(M),
    \+ memberchk(M, Seen),
    (   D = M
    ;   told_ancestor_(M, D, [M|Seen])
    ).

%!  get_range_of_data_property(+P, -Ranges) is det.
get_range_of_data_property(P, Rs) :-
    findall(R, rdf(P, rdfs:range, R), Rs0),
    sort(Rs0, Rs).

%!  get_owl_literal_of_datatype(+Text, +Datatype, -Literal) is det.
%
%   The literal with lexical form Text and Datatype, after checking that
%   Text is a valid lexical form of it (booleans, numbers).
get_owl_literal_of_datatype(Text, DT, literal(type(DT, Lex))) :-
    (   atom(Text) -> Lex = Text ; atom_string(Lex, Text) ),
    (   valid_lexical(DT, Lex)
    ->  true
    ;   throw(homekb_error(invalid_argument, bad_literal(Lex, DT)))
    ).

valid_lexical(DT, Lex) :-
    (   rdf_equal(DT, xsd:boolean)
    ->  memberchk(Lex, [true, false, '1', '0'])
    ;   integer_type(DT)
    ->  catch(atom_number(Lex, N), _, fail), integer(N)
    ;   float_type(DT)
    ->  catch(atom_number(Lex, _), _, fail)
    ;   true
    ).

integer_type(DT) :- member(L, [integer, int, long, short, byte, nonNegativeInteger, positiveInteger]),
    rdf_global_id(xsd:L, DT), !.
float_type(DT) :- member(L, [double, float, decimal]), rdf_global_id(xsd:L, DT), !.

%!  get_one_class(+Name, -IRI) is det.
%
%   The entity a name denotes (label, alternative label, local name,
%   prefixed name or IRI); throws homekb_error(not_found, _) if none.
get_one_class(Name, IRI) :- resolve_name(class, Name, IRI).
get_one_individual(Name, IRI) :- resolve_name(individual, Name, IRI).
get_one_data_property(Name, IRI) :- resolve_name(data_property, Name, IRI).
get_one_object_property(Name, IRI) :- resolve_name(object_property, Name, IRI).
get_one_data_type(Name, IRI) :- resolve_name(datatype, Name, IRI).
get_owl_datatype(Name, IRI) :- resolve_name(datatype, Name, IRI).

%!  get_name_of_class_as_ontology(+Name, -LocalName) is det.
%
%   The class's name as the ontology spells it ("salad bowl" -> 'SaladBowl').
get_name_of_class_as_ontology(Name, Local) :-
    resolve_name(class, Name, IRI),
    iri_local_name(IRI, Local).
