:- module(kb_names,
          [ resolve_ref/3,          % +Kind, +Ref, -IRI
            resolve_name/3,         % +Kind, +Text, -IRI
            name_candidates/3,      % +Kind, +Text, -IRIs
            entity_kind/2,          % +IRI, -Kind
            label_of/2,             % +IRI, -Label
            labels_of/2,            % +IRI, -Labels
            normalize_name/2,       % +Text, -Key
            lexicon_entry/3,        % ?Key, ?IRI, ?Kind
            error_message/2         % +Detail, -Message
          ]).
/** <module> From what a person says to IRIs

Every entity can be named by its local name ("SaladBowl"), its rdfs:label
("salad bowl"), a skos:altLabel ("couch" for a sofa), a prefixed name
(home:'Mug') or its IRI. Names are compared after normalisation: lower
case, CamelCase and `_`/`-` split into words, spaces collapsed. The index
from keys to IRIs is rebuilt when the store changes, so a concept added at
run time can be named at once.

Text is data here: it is matched against the index, never called.
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(pairs)).
:- use_module(owl_rdf).
:- use_module(owl_reasoner).
:- use_module(kb_store).
:- use_module(kb_deps, [names_version/1]).

:- dynamic lex_entry/3, lex_generation/1.

:- multifile prolog:message//1.

prolog:message(homekb_error(_Code, Detail)) -->
    { error_message(Detail, Msg) },
    [ '~s'-[Msg] ].

%!  resolve_ref(+Kind, +Ref, -IRI) is det.
%
%   Ref is name(Text), prefixed(Prefix, Local) or iri(IRI). Kind is class,
%   individual, property, object_property, data_property, datatype or any.
%   Throws homekb_error(not_found, ...) or homekb_error(ambiguous, ...).
resolve_ref(Kind, iri(IRI), IRI) :- !,
    (   kind_ok(Kind, IRI) -> true
    ;   unknown(Kind, IRI)
    ).
resolve_ref(Kind, prefixed(P, L), IRI) :- !,
    (   catch(rdf_global_id(P:L, IRI0), _, fail), atom(IRI0)
    ->  IRI1 = IRI0
    ;   format(atom(T), '~w:~w', [P, L]),
        throw(homekb_error(not_found, unknown_prefix(P, T)))
    ),
    (   kind_ok(Kind, IRI1) -> IRI = IRI1
    ;   format(atom(T), '~w:~w', [P, L]), unknown(Kind, T)
    ).
resolve_ref(Kind, name(Text), IRI) :-
    resolve_name(Kind, Text, IRI).

%!  resolve_name(+Kind, +Text, -IRI) is det.
resolve_name(Kind, Text, IRI) :-
    name_candidates(Kind, Text, IRIs),
    (   IRIs = []
    ->  unknown(Kind, Text)
    ;   IRIs = [IRI]
    ->  true
    ;   Kind == class, all_equivalent(IRIs)
    ->  preferred(IRIs, IRI)
    ;   Kind == datatype
    ->  IRIs = [IRI|_]
    ;   throw(homekb_error(ambiguous, ambiguous_name(Kind, Text, IRIs)))
    ).

unknown(Kind, Text) :-
    throw(homekb_error(not_found, unknown_name(Kind, Text))).

all_equivalent([C|Cs]) :-
    forall(member(D, Cs), equivalent_class(C, D)).

% Prefer our own namespace, then the shortest local name.
preferred(IRIs, IRI) :-
    map_list_to_pairs(preference, IRIs, Keyed),
    keysort(Keyed, [_-IRI|_]).

preference(IRI, k(NS, Len, IRI)) :-
    (   kb_prefix(home, H), sub_atom(IRI, 0, _, _, H) -> NS = 0 ; NS = 1 ),
    iri_local_name(IRI, L), atom_length(L, Len).

%!  name_candidates(+Kind, +Text, -IRIs) is det.
%
%   All entities of Kind that Text names, sorted.
name_candidates(Kind, Text, IRIs) :-
    normalize_name(Text, Key),
    ensure_lexicon,
    (   setof(I, K^( lex_entry(Key, I, K), kind_ok(Kind, I) ), IRIs)
    ->  true
    ;   text_iri(Text, I), kind_ok(Kind, I)   % an IRI or prefixed name given as text
    ->  IRIs = [I]
    ;   memberchk(Kind, [datatype, any]),     % "boolean" for xsd:boolean
        atom_string(A, Text), rdf_global_id(xsd:A, I), datatype_iri(I)
    ->  IRIs = [I]
    ;   IRIs = []
    ).

text_iri(Text, IRI) :-
    atom_string(A0, Text),
    (   sub_atom(A0, 0, 1, _, '<'), sub_atom(A0, _, 1, 0, '>')
    ->  sub_atom(A0, 1, _, 1, A)             % <IRI>
    ;   A = A0
    ),
    (   sub_atom(A, B, 1, After, ':'),
        sub_atom(A, 0, B, _, P),
        rdf_current_prefix(P, _),
        sub_atom(A, _, After, 0, L),
        \+ sub_atom(L, 0, _, _, '//')
    ->  rdf_global_id(P:L, IRI)
    ;   IRI = A
    ).

kind_ok(any, I) :- !, entity_kind(I, _).
kind_ok(property, I) :- !, property_kind(I, K), K \== annotation.
kind_ok(Kind, I) :- entity_kind(I, Kind), !.
kind_ok(class, I) :- datatype_iri(I), !, fail.
kind_ok(datatype, I) :- datatype_iri(I).

%!  entity_kind(+IRI, -Kind) is nondet.
%
%   Kind is class, individual, object_property, data_property,
%   annotation_property or datatype.
entity_kind(I, datatype) :- datatype_iri(I).
entity_kind(I, class) :- \+ datatype_iri(I), named_class(I).
entity_kind(I, individual) :- named_individual(I).
entity_kind(I, object_property) :- property_kind(I, object).
entity_kind(I, data_property) :- property_kind(I, data).
entity_kind(I, annotation_property) :- property_kind(I, annotation).

datatype_iri(I) :-
    atom(I),
    (   rdf_equal(I, rdfs:'Literal')
    ;   rdf(I, rdf:type, rdfs:'Datatype')
    ;   rdf_global_id(xsd:L, I), atom(L), xsd_type(L)
    ), !.

xsd_type(L) :-
    memberchk(L, [string, boolean, double, float, decimal, integer, int, long,
                  short, byte, nonNegativeInteger, positiveInteger, dateTime,
                  date, time, anyURI]).

		 /*******************************
		 *            LABELS            *
		 *******************************/

%!  label_of(+IRI, -Label) is det.
%
%   The rdfs:label (English or untagged first), else the local name.
label_of(IRI, Label) :-
    (   label_literal(IRI, rdfs:label, L) -> Label = L
    ;   iri_local_name(IRI, Label)
    ).

%!  labels_of(+IRI, -Labels) is det.
%
%   rdfs:label then skos:altLabel values, without duplicates.
labels_of(IRI, Labels) :-
    findall(L, ( member(P, [rdfs:label, skos:prefLabel, skos:altLabel]),
                 rdf_global_id(P, PI),
                 rdf(IRI, PI, literal(Lit)),
                 literal_text(Lit, L)
               ), Ls0),
    list_to_set(Ls0, Labels).

label_literal(IRI, P0, Text) :-
    rdf_global_id(P0, P),
    findall(Rank-T, ( rdf(IRI, P, literal(Lit)),
                      literal_text(Lit, T),
                      lang_rank(Lit, Rank) ), Pairs),
    keysort(Pairs, [_-Text|_]).

lang_rank(lang(en, _), 0) :- !.
lang_rank(lang(L, _), 1) :- sub_atom(L, 0, _, _, en), !.
lang_rank(lang(_, _), 3) :- !.
lang_rank(_, 0).

literal_text(lang(_, V), T) :- !, atom_string(V, S), atom_string(T, S).
literal_text(type(_, V), T) :- !, atom_string(V, S), atom_string(T, S).
literal_text(V, T) :- atom_string(V, S), atom_string(T, S).

		 /*******************************
		 *            LEXICON           *
		 *******************************/

%!  lexicon_entry(?Key, ?IRI, ?Kind) is nondet.
%
%   The name index: Key (normalised) names IRI of Kind.
lexicon_entry(Key, IRI, Kind) :-
    ensure_lexicon,
    lex_entry(Key, IRI, Kind).

ensure_lexicon :-
    names_version(G),                    % moves with writes of types, labels and schema
    (   lex_generation(G)
    ->  true
    ;   with_mutex(kb_names_lexicon, rebuild_lexicon(G))
    ).

rebuild_lexicon(G) :-
    (   lex_generation(G)
    ->  true
    ;   retractall(lex_entry(_, _, _)),
        retractall(lex_generation(_)),
        forall(name_source(IRI, Text, Kind),
               ( normalize_name(Text, Key),
                 (   lex_entry(Key, IRI, Kind) -> true
                 ;   assertz(lex_entry(Key, IRI, Kind))
                 ))),
        assertz(lex_generation(G))
    ).

name_source(IRI, Text, Kind) :-
    entity(IRI, Kind),
    (   iri_local_name(IRI, Text)
    ;   labels_of(IRI, Ls), member(Text, Ls)
    ).

entity(IRI, Kind) :-
    distinct(IRI-Kind,
             ( ( named_class(IRI), Kind = class )
             ; ( named_individual(IRI), Kind = individual )
             ; ( property_kind(IRI, K), kind_name(K, Kind) )
             )).

kind_name(object, object_property).
kind_name(data, data_property).
kind_name(annotation, annotation_property).

%!  normalize_name(+Text, -Key) is det.
%
%   "SaladBowl", "salad_bowl", " Salad  bowl " all give 'salad bowl'.
normalize_name(Text, Key) :-
    (   atom(Text) -> atom_codes(Text, Cs)
    ;   string(Text) -> string_codes(Text, Cs)
    ;   throw(error(type_error(text, Text), _))
    ),
    split_words(Cs, Ws),
    atomic_list_concat(Ws, ' ', Key).

split_words(Cs, Words) :-
    phrase(words(Ws0), Cs),
    exclude(==(''), Ws0, Words).

words(Ws) -->
    seps,
    (   word(Cs)
    ->  { atom_codes(W0, Cs), downcase_atom(W0, W), Ws = [W|Rest] },
        words(Rest)
    ;   { Ws = [] }
    ).

seps --> [C], { sep(C) }, !, seps.
seps --> [].

sep(C) :- code_type(C, space), !.
sep(0'_).
sep(0'-).

% A word: letters/digits/apostrophes, split at a lower-to-upper boundary
% ("SaladBowl") and before the last capital of a capital run ("HTTPServer").
word([C|Cs]) --> [C], { \+ sep(C) }, word_rest(C, Cs).

word_rest(Prev, [C|Cs]) -->
    [C], peek(Next), { \+ sep(C), \+ boundary(Prev, C, Next) }, !, word_rest(C, Cs).
word_rest(_, []) --> [].

peek(Next), [Next] --> [Next], !.
peek(none) --> [].

boundary(Prev, C, _) :- boundary(Prev, C), !.
boundary(Prev, C, Next) :-                   % "HTTPServer": split before the S
    code_type(Prev, upper), code_type(C, upper),
    Next \== none, code_type(Next, lower).

boundary(Prev, C) :-
    code_type(Prev, lower), code_type(C, upper), !.
boundary(Prev, C) :-
    code_type(Prev, digit), code_type(C, alpha), \+ code_type(C, lower), !.

		 /*******************************
		 *           MESSAGES           *
		 *******************************/

%!  error_message(+Detail, -Message) is det.
%
%   The sentence for a homekb_error(Code, Detail), for Python and the REPL.
error_message(unknown_name(Kind, Text), Msg) :- !,
    kind_word(Kind, W),
    format(string(Msg), "unknown ~w '~w'", [W, Text]).
error_message(locked(Dir), Msg) :- !,
    format(string(Msg), "the data directory ~w is in use by another homekb process (a server?): \c
                         stop it, or use --server, or another --data-dir", [Dir]).
error_message(io(File, What), Msg) :- !,
    format(string(Msg), "could not write ~w: ~w; the write was not made", [File, What]).
error_message(read_only(Why), Msg) :- !,
    format(string(Msg), "the store is read-only: ~w", [Why]).
error_message(not_damaged, Msg) :- !,
    Msg = "the store is not damaged: nothing to repair".
error_message(store_format(File), Msg) :- !,
    format(string(Msg), "~w is not a homekb store file this version can read", [File]).
error_message(budget(What, Limit), Msg) :- !,
    format(string(Msg), "the request took more than ~w ~w; it was stopped and nothing changed \c
                         (narrow the query, or raise the budget: HOMEKB_QUERY_SECONDS, HOMEKB_QUERY_INFERENCES)",
           [Limit, What]).
error_message(already_open(Old, Dir), Msg) :- !,
    format(string(Msg), "cannot open ~w: this process has ~w open (close it first)", [Dir, Old]).
error_message(rdf_syntax(Source, What), Msg) :- !,
    format(string(Msg), "~w: ~w", [Source, What]).
error_message(unknown_prefix(P, T), Msg) :- !,
    format(string(Msg), "unknown prefix '~w' in '~w'", [P, T]).
error_message(ambiguous_name(Kind, Text, IRIs), Msg) :- !,
    kind_word(Kind, W),
    atomic_list_concat(IRIs, ', ', L),
    format(string(Msg), "the ~w name '~w' is ambiguous: ~w", [W, Text, L]).
error_message(unknown_method(M), Msg) :- !,
    format(string(Msg), "unknown method '~w'", [M]).
error_message(bad_literal(Lex, DT), Msg) :- !,
    format(string(Msg), "'~w' is not a valid ~w", [Lex, DT]).
error_message(not_an_individual(I), Msg) :- !,
    format(string(Msg), "'~w' is not an individual", [I]).
error_message(inconsistent(Vs), Msg) :- !,
    length(Vs, N),
    findall(M, member(violation(_, M, _), Vs), Ms),
    atomic_list_concat(Ms, '; ', All),
    format(string(Msg), "the change would make the KB inconsistent (~w problem(s)): ~w", [N, All]).
error_message(D, Msg) :-
    format(string(Msg), "~w", [D]).

kind_word(any, "entity") :- !.
kind_word(object_property, "object property") :- !.
kind_word(data_property, "data property") :- !.
kind_word(K, K).

