:- use_module(kb_names).
:- use_module(kb_store).
:- use_module(library(semweb/rdf_db)).

/** <test> kb_names: from what a person says to IRIs

Fixtures: mini.ttl (prefix t) and names.ttl (prefix n: labels in two
languages, alternative labels, a CamelCase class without a label).
*/

:- rdf_register_prefix(t, 'https://w3id.org/homekb/test#').
:- rdf_register_prefix(n, 'https://w3id.org/homekb/testn#').

		 /*******************************
		 *        NORMALISATION         *
		 *******************************/

:- begin_tests(kb_names_normalize).

test(camel_case, K == 'salad bowl') :-
    normalize_name('SaladBowl', K).
test(underscore, K == 'salad bowl') :-
    normalize_name(salad_bowl, K).
test(spaces_and_case, K == 'salad bowl') :-
    normalize_name(' Salad  bowl ', K).
test(string_input, K == 'salad bowl') :-
    normalize_name("Salad Bowl", K).
test(hyphen_and_camel_case, K == 'cabinet piece of furniture') :-
    normalize_name('Cabinet-PieceOfFurniture', K).
test(all_capitals_is_one_word, K == milk) :-
    normalize_name('MILK', K).
test(empty, K == '') :-
    normalize_name('   ', K).
% BUG: kb_names.pl documents a split "before the last capital of a capital run
% ("HTTPServer")", but boundary/2 only splits lower-to-upper: 'httpserver'.
test(capital_run, [ K == 'http server' ]) :-
    normalize_name('HTTPServer', K).
test(not_text, throws(error(type_error(text, 42), _))) :-
    normalize_name(42, _).

:- end_tests(kb_names_normalize).

		 /*******************************
		 *          RESOLUTION          *
		 *******************************/

:- begin_tests(kb_names,
               [ setup(( kb_load_file('fixtures/mini.ttl', test_mini, _),
                         kb_load_file('fixtures/names.ttl', test_names, _) )),
                 cleanup(( kb_drop_graph(test_mini),
                           kb_drop_graph(test_names) ))
               ]).

:- rdf_meta
    g(t, -),
    resolves(+, +, r).

g(X, X).

resolves(Kind, Text, Exp) :-
    resolve_name(Kind, Text, IRI),
    assertion(IRI == Exp).

test(by_label) :-
    resolves(class, drink, t:'Drink'),
    resolves(class, "Kitchen", t:'Kitchen').
test(by_alt_label) :-
    resolves(class, beverage, t:'Drink'),
    resolves(class, couch, n:'Sofa'),
    resolves(class, 'Settee', n:'Sofa').
test(by_local_name_in_any_spelling) :-
    resolves(class, 'DrinkingMug', t:'DrinkingMug'),
    resolves(class, "drinking mug", t:'DrinkingMug'),
    resolves(class, drinking_mug, t:'DrinkingMug'),
    resolves(class, 'salad bowl', n:'SaladBowl'),
    resolves(class, ' Salad  Bowl ', n:'SaladBowl'),
    resolves(class, "cabinet piece of furniture", n:'Cabinet-PieceOfFurniture').
test(individual_by_label_and_local_name) :-
    resolves(individual, "The big Sofa", n:livingRoomSofa),
    resolves(individual, "living room sofa", n:livingRoomSofa).
test(kind_selects_between_class_and_individual) :-
    resolves(class, kitchen, t:'Kitchen'),
    resolves(individual, kitchen, t:kitchen),
    resolves(class, mug, t:'Mug'),
    resolves(individual, mug, t:mug).
test(properties_by_kind) :-
    resolves(object_property, "is on", t:isOn),
    resolves(object_property, "holds item", t:holdsItem),
    resolves(data_property, graspable, t:graspable),
    resolves(property, "located in", t:locatedIn),
    resolves(property, colour, t:colour).
test(datatype_by_name) :-
    resolves(datatype, boolean, xsd:boolean),
    resolves(datatype, integer, xsd:integer).
test(iri_as_text) :-
    resolves(class, 'https://w3id.org/homekb/test#Cup', t:'Cup').
test(prefixed_name_as_text) :-
    resolves(class, 't:Cup', t:'Cup').
test(equivalent_classes_sharing_a_name_are_not_ambiguous, C == Exp) :-
    rdf_global_id(t:'DrinkingMug', DM),
    g(t:'Mug', Exp),
    setup_call_cleanup(
        rdf_assert(DM, rdfs:label, literal(mug), test_names),
        resolve_name(class, mug, C),        % Mug ≡ DrinkingMug: the shorter name wins
        rdf_retractall(DM, rdfs:label, literal(mug), test_names)).

test(ambiguous_any, throws(homekb_error(ambiguous, ambiguous_name(any, kitchen, Exp)))) :-
    g([t:'Kitchen', t:kitchen], Exp),
    resolve_name(any, kitchen, _).
test(ambiguous_lists_the_candidates, Is == Exp) :-
    g([t:'Mug', t:mug], Exp),
    catch(resolve_name(any, mug, _), homekb_error(ambiguous, ambiguous_name(_, _, Is)), true).
test(unknown_name, throws(homekb_error(not_found, unknown_name(class, nosuchthing)))) :-
    resolve_name(class, nosuchthing, _).
test(unknown_for_the_kind, throws(homekb_error(not_found, unknown_name(object_property, colour)))) :-
    resolve_name(object_property, colour, _).   % colour is a data property
test(empty_name, throws(homekb_error(not_found, _))) :-
    resolve_name(class, "   ", _).
test(hostile_name_is_just_a_name,
     throws(homekb_error(not_found, unknown_name(any, 'x\'), halt, (\'')))) :-
    resolve_name(any, 'x\'), halt, (\'', _).
test(hostile_name_as_string, throws(homekb_error(not_found, _))) :-
    resolve_name(class, "x'), halt, ('", _).
test(hostile_name_candidates, Is == []) :-
    name_candidates(any, "x'), halt, ('", Is).

test(candidates, Is == Exp) :-
    name_candidates(any, kitchen, Is),
    g([t:'Kitchen', t:kitchen], Exp).
test(candidates_filtered_by_kind, Is == Exp) :-
    name_candidates(individual, kitchen, Is),
    g([t:kitchen], Exp).
test(candidates_none, Is == []) :-
    name_candidates(class, nosuchthing, Is).

test(resolve_ref_iri, I == Exp) :-
    g(t:'Cup', Exp),
    resolve_ref(class, iri(Exp), I).
test(resolve_ref_iri_of_wrong_kind, throws(homekb_error(not_found, _))) :-
    rdf_global_id(t:milk, M),
    resolve_ref(class, iri(M), _).
test(resolve_ref_unknown_iri, throws(homekb_error(not_found, _))) :-
    resolve_ref(any, iri('https://w3id.org/homekb/test#Nope'), _).
test(resolve_ref_prefixed, I == Exp) :-
    g(t:'Cup', Exp),
    resolve_ref(class, prefixed(t, 'Cup'), I).
test(resolve_ref_unknown_prefix, throws(homekb_error(not_found, unknown_prefix(zz, _)))) :-
    resolve_ref(class, prefixed(zz, 'Cup'), _).
test(resolve_ref_name, I == Exp) :-
    g(t:'Drink', Exp),
    resolve_ref(class, name(beverage), I).

test(label_of_prefers_english, L == sofa) :-
    rdf_global_id(n:'Sofa', S),
    label_of(S, L).
test(label_of_plain, L == drink) :-
    rdf_global_id(t:'Drink', D),
    label_of(D, L).
test(label_of_falls_back_to_local_name, L == 'DrinkingMug') :-
    rdf_global_id(t:'DrinkingMug', D),
    label_of(D, L).
test(labels_of, Ls == [drink, beverage]) :-
    rdf_global_id(t:'Drink', D),
    labels_of(D, Ls).
test(labels_of_all_languages, Ls == ['Sofa', sofa, couch, settee]) :-
    rdf_global_id(n:'Sofa', S),
    labels_of(S, Ls).

test(entity_kinds) :-
    rdf_global_id(t:kitchen, K), rdf_global_id(t:'Kitchen', KC),
    rdf_global_id(t:graspable, G), rdf_global_id(t:isOn, O),
    rdf_global_id(xsd:boolean, B),
    assertion(entity_kind(K, individual)),
    assertion(entity_kind(KC, class)),
    assertion(entity_kind(G, data_property)),
    assertion(entity_kind(O, object_property)),
    assertion(entity_kind(B, datatype)),
    assertion(\+ entity_kind(K, class)).
test(entity_kind_unknown, fail) :-
    entity_kind('https://w3id.org/homekb/test#Nope', _).

test(lexicon_entries) :-
    rdf_global_id(t:'Drink', D),
    lexicon_entry(beverage, D, class), !.

test(lexicon_follows_new_class, [Before, After, Gone] == [not_found, Exp, not_found]) :-
    rdf_global_id(n:'Spanner', S),
    g(n:'Spanner', Exp),
    Name = 'Monkey Wrench',
    outcome(resolve_name(class, Name, _), Before),
    setup_call_cleanup(
        ( rdf_assert(S, rdf:type, owl:'Class', test_names),
          rdf_assert(S, rdfs:label, literal(lang(en, 'monkey wrench')), test_names) ),
        outcome(resolve_name(class, Name, I), I, After),
        rdf_retractall(S, _, _, test_names)),
    outcome(resolve_name(class, Name, _), Gone).
test(lexicon_follows_new_individual_alt_label, I == Exp) :-
    rdf_global_id(n:sofa2, S), rdf_global_id(n:'Sofa', C),
    g(n:sofa2, Exp),
    setup_call_cleanup(
        ( rdf_assert(S, rdf:type, C, test_names),
          rdf_assert(S, skos:altLabel, literal('grandma\'s couch'), test_names) ),
        resolve_name(individual, "Grandma's couch", I),
        rdf_retractall(S, _, _, test_names)).

outcome(Goal, Result) :-
    outcome(Goal, true, Result).
outcome(Goal, Value, Result) :-
    catch(( call(Goal) -> Result = Value ; Result = failed ),
          homekb_error(Code, _),
          Result = Code).

:- end_tests(kb_names).
