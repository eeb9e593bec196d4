:- use_module(consistency).
:- use_module(kb_store).
:- use_module(library(semweb/rdf_db)).
:- use_module(library(lists)).
:- use_module(library(apply)).

/** <test> consistency: each rule, with the triples that break it

fixtures/consistency_tbox.ttl (prefix c) is a consistent TBox and ABox.
Each fixtures/consistency_<rule>.ttl adds, in its own graph, triples that
break exactly that rule; the tests check the rule's name and the triples
it names.
*/

:- rdf_register_prefix(c, 'https://w3id.org/homekb/testc#').

:- begin_tests(consistency,
               [ setup(kb_load_file('fixtures/consistency_tbox.ttl', test_ctbox, _)),
                 cleanup(kb_drop_graph(test_ctbox))
               ]).

:- rdf_meta
    g(t, -).

g(X, X).

% broken(+Rule, -Violations): the violations with the fixture for Rule loaded.
broken(Rule, Vs) :-
    atomic_list_concat(['fixtures/consistency_', Rule, '.ttl'], File),
    setup_call_cleanup(
        kb_load_file(File, test_cbreak, _),
        ( kb_sync, kb_violations(Vs) ),
        kb_drop_graph(test_cbreak)).

% broken_text(+Turtle, -Violations): the same for triples given as text.
broken_text(Body, Vs) :-
    string_concat("@prefix : <https://w3id.org/homekb/testc#> .\n\c
                   @prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n", Body, Text),
    setup_call_cleanup(
        kb_load_text(Text, turtle, test_cbreak, _),
        ( kb_sync, kb_violations(Vs) ),
        kb_drop_graph(test_cbreak)).

rules(Vs, Rules) :-
    findall(R, member(violation(R, _, _), Vs), Rs0),
    sort(Rs0, Rules).

% Every violation names exactly the expected triples (as a set).
all_name(Vs, Expected0) :-
    msort(Expected0, Expected),
    forall(member(violation(_, Msg, Ts), Vs),
           ( msort(Ts, Sorted),
             assertion(Sorted == Expected),
             assertion(string(Msg)) )).

test(base_is_consistent, Vs == []) :-
    kb_sync,
    kb_violations(Vs).
test(base_kb_consistent) :-
    kb_sync,
    kb_consistent.

test(disjoint_classes, Rules == [disjoint_classes]) :-
    broken(disjoint_classes, Vs),
    rules(Vs, Rules),
    g([t(c:weird, rdf:type, c:'Cup'), t(c:weird, rdf:type, c:'Table')], Exp),
    all_name(Vs, Exp),
    forall(member(violation(_, Msg, _), Vs),
           assertion(sub_string(Msg, _, _, _, "weird"))).
% BUG: consistency violation(disjoint_classes, ...) reports each pair twice
% ("weird is both Cup and Table" and "... both Table and Cup"), since
% told_disjoint/2 yields both orders and distinct(I-A-B, ...) keeps both.
test(disjoint_classes_reported_once,
     [ N == 1 ]) :-
    broken(disjoint_classes, Vs),
    length(Vs, N).

test(domain, Rules == [domain]) :-
    broken(domain, Vs),
    rules(Vs, Rules),
    g([t(c:table2, c:isOn, c:table1), t(c:table2, rdf:type, c:'Table')], Exp),
    all_name(Vs, Exp).
test(domain_offending_triple_first, T == Exp) :-
    broken(domain, [violation(domain, _, [T|_])|_]),
    g(t(c:table2, c:isOn, c:table1), Exp).
% BUG: consistency violation(domain|range, ...) gives one violation per class
% the individual has that is disjoint with the domain (Table and its
% superclass Furniture), all naming the same triples.
test(domain_reported_once,
     [ N == 1 ]) :-
    broken(domain, Vs),
    length(Vs, N).

test(range, Rules == [range]) :-
    broken(range, Vs),
    rules(Vs, Rules),
    g([t(c:cupR, c:isOn, c:mugR), t(c:mugR, rdf:type, c:'Cup')], Exp),
    all_name(Vs, Exp).
test(range_offending_triple_first, T == Exp) :-
    broken(range, [violation(range, _, [T|_])|_]),
    g(t(c:cupR, c:isOn, c:mugR), Exp).

test(datatype_range, Vs = [violation(datatype_range, _, Ts)]) :-
    broken(datatype_range, Vs),
    g([t(c:cup3, c:count, literal(many))], Ts).
test(datatype_range_accepts_well_typed, Vs == []) :-
    broken_text(":ok1 a :Cup ; :count 7 ; :graspable \"1\"^^xsd:boolean ; :note \"fine\" .", Vs).
test(datatype_range_number_for_string, Rules == [datatype_range]) :-
    broken_text(":bad1 a :Cup ; :note 5 .", Vs),
    rules(Vs, Rules).
% BUG: consistency literal_fits/2 accepts any literal whose datatype IRI is the
% range, without checking the lexical form, and any number for any numeric
% range: "maybe"^^xsd:boolean, "abc"^^xsd:integer and 2.5 for xsd:integer
% all pass.
test(datatype_range_ill_typed_boolean,
     [ Rules == [datatype_range] ]) :-
    broken_text(":bad2 a :Cup ; :graspable \"maybe\"^^xsd:boolean .", Vs),
    rules(Vs, Rules).
test(datatype_range_ill_typed_integer,
     [ Rules == [datatype_range] ]) :-
    broken_text(":bad3 a :Cup ; :count \"abc\"^^xsd:integer .", Vs),
    rules(Vs, Rules).
test(datatype_range_fraction_for_integer,
     [ Rules == [datatype_range] ]) :-
    broken_text(":bad4 a :Cup ; :count 2.5 .", Vs),
    rules(Vs, Rules).

test(functional_property, Vs = [violation(functional_property, _, Ts)]) :-
    broken(functional_property, Vs),
    g([t(c:cup4, c:graspable, literal(type(xsd:boolean, false))),
       t(c:cup4, c:graspable, literal(type(xsd:boolean, true)))], Ts0),
    msort(Ts0, Ts).
test(functional_property_same_value_twice, Vs == []) :-
    broken_text(":ok2 a :Cup ; :graspable true , \"1\"^^xsd:boolean .", Vs).

test(unsatisfiable_class, Vs = [violation(unsatisfiable_class, _, Ts)]) :-
    broken(unsatisfiable_class, Vs),
    g([t(c:'TableCup', rdfs:subClassOf, c:'Cup'),
       t(c:'TableCup', rdfs:subClassOf, c:'Table')], Ts0),
    msort(Ts0, Ts).

test(kb_consistent_fails_when_broken, fail) :-
    setup_call_cleanup(
        kb_load_file('fixtures/consistency_functional_property.ttl', test_cbreak, _),
        ( kb_sync, kb_consistent ),
        kb_drop_graph(test_cbreak)).
test(violation_enumerates_rule_and_triples, Rule-Ts == functional_property-Exp) :-
    g([t(c:cup4, c:graspable, literal(type(xsd:boolean, false))),
       t(c:cup4, c:graspable, literal(type(xsd:boolean, true)))], Exp),
    setup_call_cleanup(
        kb_load_file('fixtures/consistency_functional_property.ttl', test_cbreak, _),
        ( kb_sync, once(violation(Rule, _, Ts)) ),
        kb_drop_graph(test_cbreak)).
test(consistent_again_after_drop, Vs == []) :-
    broken(disjoint_classes, _),
    kb_sync,
    kb_violations(Vs).


% Found by the differential test against HermiT (tests/kb/test_differential_hermit.py).
owl_text(Body, Vs) :-
    string_concat("@prefix owl: <http://www.w3.org/2002/07/owl#> .\n\c
                   @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n", Body, Text),
    broken_text(Text, Vs).

test(functional_transitive_is_not_dl, Rules == [non_simple_property]) :-
    owl_text(":dt_p a owl:ObjectProperty, owl:TransitiveProperty, owl:FunctionalProperty .", Vs),
    rules(Vs, Rules).
test(functional_over_transitive_sub_property, Rules == [non_simple_property]) :-
    owl_text(":dt_q a owl:ObjectProperty, owl:TransitiveProperty ; rdfs:subPropertyOf :dt_r .
              :dt_r a owl:ObjectProperty, owl:FunctionalProperty .", Vs),
    rules(Vs, Rules).
test(functional_simple_property_is_fine, Vs == []) :-
    owl_text(":dt_s a owl:ObjectProperty, owl:FunctionalProperty .", Vs).
test(two_inverses_of_one_property_are_one, Rules == [disjoint_classes]) :-
    owl_text(":dt_p1 a owl:ObjectProperty . :dt_p2 a owl:ObjectProperty ; rdfs:range :DtR .
              :dt_x a owl:ObjectProperty ; owl:inverseOf :dt_p1, :dt_p2 .
              :DtR a owl:Class ; owl:disjointWith :DtA . :DtA a owl:Class .
              :dt_b a :DtA . :dt_a :dt_p1 :dt_b .", Vs),
    rules(Vs, Rules).
test(some_value_outside_the_range, Rules == [unsatisfiable_class]) :-
    owl_text(":dt_v a owl:ObjectProperty ; rdfs:range :DtRange .
              :DtRange a owl:Class ; owl:disjointWith :DtFiller . :DtFiller a owl:Class .
              :DtNeedy a owl:Class ; rdfs:subClassOf [ a owl:Restriction ; owl:onProperty :dt_v ;
                                                        owl:someValuesFrom :DtFiller ] .", Vs),
    rules(Vs, Rules).

test(some_value_outside_the_inverse_domain, Rules == [unsatisfiable_class]) :-
    owl_text(":dt_w a owl:ObjectProperty . :dt_w_inv a owl:ObjectProperty ; owl:inverseOf :dt_w ;
              rdfs:domain :DtHolder .
              :DtHolder a owl:Class ; owl:disjointWith :DtItem . :DtItem a owl:Class .
              :DtStore a owl:Class ; rdfs:subClassOf [ a owl:Restriction ; owl:onProperty :dt_w ;
                                                       owl:someValuesFrom :DtItem ] .", Vs),
    rules(Vs, Rules).

% A range that is a union (Location = Furniture or Room) of classes each disjoint with
% the value's own class: the differential test against HermiT found it.
test(range_union_disjoint_with_the_value, Rules == [range]) :-
    owl_text(":DuObj a owl:Class ; owl:disjointWith :DuFurn, :DuRoom .
              :DuFurn a owl:Class . :DuRoom a owl:Class .
              :DuLoc a owl:Class ; owl:equivalentClass [ a owl:Class ; owl:unionOf ( :DuFurn :DuRoom ) ] .
              :du_place a owl:ObjectProperty ; rdfs:range :DuLoc .
              :du_x a :DuObj ; :du_place :du_x .", Vs),
    rules(Vs, Rules).
test(typed_as_a_union_disjoint_with_its_class, Rules == [disjoint_classes]) :-
    owl_text(":DtObj a owl:Class ; owl:disjointWith :DtFurn, :DtRoom .
              :DtFurn a owl:Class . :DtRoom a owl:Class .
              :DtLoc a owl:Class ; owl:equivalentClass [ a owl:Class ; owl:unionOf ( :DtFurn :DtRoom ) ] .
              :dt_y a :DtObj, :DtLoc .", Vs),
    rules(Vs, Rules).
test(union_with_one_member_not_disjoint_is_fine, Vs == []) :-
    owl_text(":DfObj a owl:Class ; owl:disjointWith :DfFurn .
              :DfFurn a owl:Class . :DfRoom a owl:Class .
              :DfLoc a owl:Class ; owl:equivalentClass [ a owl:Class ; owl:unionOf ( :DfFurn :DfRoom ) ] .
              :df_y a :DfObj, :DfLoc .", Vs).

:- end_tests(consistency).
