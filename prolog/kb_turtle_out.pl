:- module(kb_turtle_out,
          [ write_turtle/3          % +File, +Prefixes, -Triples
          ]).
/** <module> Turtle export that keeps every literal exactly

SWI-Prolog 9.0's rdf_save_turtle/2 writes a control character as `u001b`
without its backslash and throws on U+10FFFF, so an export could change the
data or fail. This writer escapes by the Turtle grammar itself: in strings
`\\ \" \n \r \t \b \f`, other control characters and Unicode noncharacters as
\uXXXX / \UXXXXXXXX, everything else as UTF-8; in IRIs whatever IRIREF does
not allow as \uXXXX. Subjects are grouped (`;`), names prefixed where the
local part is a plain name, blank nodes renumbered.
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(lists)).
:- use_module(library(apply)).

%!  write_turtle(+File, +Prefixes, -Triples) is det.
%
%   Write every triple of every graph to File (each distinct triple once).
%   Prefixes are prefix names registered with rdf_register_prefix/2.
write_turtle(File, Prefixes, Triples) :-
    findall(P-IRI, ( member(P, Prefixes), rdf_current_prefix(P, IRI) ), Ps),
    atom_concat(File, '.tmp', Tmp),
    setup_call_cleanup(
        open(Tmp, write, Out, [encoding(utf8)]),
        ( forall(member(P-IRI, Ps), ( format(Out, "@prefix ~w: ", [P]), iri(Out, IRI), format(Out, " .~n", []) )),
          nl(Out),
          nb_setval(kb_turtle_bnodes, 0), retractall(bnode_seen(_, _)),
          findall(S, rdf_subject(S), Ss0), sort(Ss0, Ss),
          foldl(subject(Out, Ps), Ss, 0, Triples)
        ),
        ( close(Out), retractall(bnode_seen(_, _)) )),
    rename_file(Tmp, File).

subject(Out, Ps, S, N0, N) :-
    findall(P-O, rdf(S, P, O), POs0), sort(POs0, POs),
    length(POs, K), N is N0 + K,
    term(Out, Ps, S),
    write_pos(POs, Out, Ps, first),
    format(Out, " .~n", []).

write_pos([], _, _, _).
write_pos([P-O|T], Out, Ps, Pos) :-
    (   Pos == first -> write(Out, ' ') ; format(Out, " ;~n    ", []) ),
    (   P == 'http://www.w3.org/1999/02/22-rdf-syntax-ns#type' -> write(Out, a) ; term(Out, Ps, P) ),
    write(Out, ' '),
    term(Out, Ps, O),
    write_pos(T, Out, Ps, next).

term(Out, _, literal(L)) :- !, literal(Out, L).
term(Out, _, B) :- rdf_is_bnode(B), !, bnode_label(B, Label), format(Out, "_:~w", [Label]).
term(Out, Ps, IRI) :-
    (   member(P-NS, Ps), atom_concat(NS, Local, IRI), plain_local(Local)
    ->  format(Out, "~w:~w", [P, Local])
    ;   iri(Out, IRI)
    ).

literal(Out, type(T, V)) :- !, string_lit(Out, V), write(Out, '^^'), iri(Out, T).
literal(Out, lang(L, V)) :- !, string_lit(Out, V), format(Out, "@~w", [L]).
literal(Out, V) :- string_lit(Out, V).

:- thread_local bnode_seen/2.

bnode_label(B, Label) :-
    (   bnode_seen(B, Label) -> true
    ;   nb_getval(kb_turtle_bnodes, N0), N is N0 + 1, nb_setval(kb_turtle_bnodes, N),
        format(atom(Label), 'b~d', [N]),
        assertz(bnode_seen(B, Label))
    ).

plain_local(Local) :-
    atom_codes(Local, [C|Cs]),
    code_type(C, csymf), C < 128,
    forall(member(D, Cs), ( D < 128, ( code_type(D, csym) ; D == 0'- ) )).

iri(Out, IRI) :-
    atom_codes(IRI, Cs),
    write(Out, '<'),
    forall(member(C, Cs), iri_char(Out, C)),
    write(Out, '>').

iri_char(Out, C) :-
    (   ( C =< 0x20 ; memberchk(C, `<>"{}|^\`\\`) )
    ->  format(Out, "\\u~|~`0t~16r~4+", [C])
    ;   put_code(Out, C)
    ).

string_lit(Out, V) :-
    ( atom(V) -> atom_codes(V, Cs) ; string(V) -> string_codes(V, Cs) ; format(codes(Cs), "~w", [V]) ),
    write(Out, '"'),
    forall(member(C, Cs), string_char(Out, C)),
    write(Out, '"').

string_char(Out, 0'\\) :- !, write(Out, '\\\\').
string_char(Out, 0'")  :- !, write(Out, '\\"').
string_char(Out, 0'\n) :- !, write(Out, '\\n').
string_char(Out, 0'\r) :- !, write(Out, '\\r').
string_char(Out, 0'\t) :- !, write(Out, '\\t').
string_char(Out, 0'\b) :- !, write(Out, '\\b').
string_char(Out, 0'\f) :- !, write(Out, '\\f').
string_char(Out, C) :-
    (   escaped(C)
    ->  (   C > 0xFFFF
        ->  format(Out, "\\U~|~`0t~16r~8+", [C])
        ;   format(Out, "\\u~|~`0t~16r~4+", [C])
        )
    ;   put_code(Out, C)
    ).

%   Control characters and Unicode noncharacters: kept, but never raw.
escaped(C) :- C < 0x20.
escaped(C) :- C >= 0x7F, C =< 0x9F.
escaped(C) :- C >= 0xFDD0, C =< 0xFDEF.
escaped(C) :- C /\ 0xFFFE =:= 0xFFFE.
escaped(C) :- C >= 0xD800, C =< 0xDFFF.
