:- module(json_text,
          [ json_text/1               % +Value: written as JSON to current_output
          ]).
/** <module> JSON answers, written fast

Every answer leaves Prolog as JSON text. library(http/json)'s
json_write_dict/3 lays its output out (widths, margins, options per value),
which cost as much as the reasoning behind a typical answer (a `facts`
answer of 2 KB: about 800 µs against 390 µs here). This writer knows only
what answers hold: dicts, lists, strings, numbers, and the atoms `true`,
`false` and `null` (any other atom as a string); strings and keys are
escaped by the library's own json_write_string/2. It fails on anything
else, and the caller then falls back to json_write_dict/3, whose error says
what could not be written.
*/

:- use_module(library(http/json), []).

%!  json_text(+Value) is semidet.
json_text(V) :-
    var(V), !,
    fail.
json_text(D) :-
    is_dict(D), !,
    dict_pairs(D, _, Pairs),
    put_char('{'),
    (   Pairs = [P|Ps]
    ->  pair_text(P), more_pairs(Ps)
    ;   true
    ),
    put_char('}').
json_text([]) :- !,
    write('[]').
json_text([H|T]) :- !,
    put_char('['), json_text(H), more_items(T), put_char(']').
json_text(S) :-
    string(S), !,
    json:json_write_string(current_output, S).
json_text(N) :-
    integer(N), !,
    write(N).
json_text(N) :-
    float(N), !,
    N =:= N, N =\= inf, N =\= -inf,          % JSON has no NaN or infinities
    write(N).
json_text(A) :-
    atom(A), !,
    (   special(A) -> write(A) ; json:json_write_string(current_output, A) ).

special(true).
special(false).
special(null).

more_items([]) :- !.
more_items([H|T]) :-
    put_char(','), json_text(H), more_items(T).

pair_text(K-V) :-
    key_text(K), put_char(':'), json_text(V).

more_pairs([]).
more_pairs([P|Ps]) :-
    put_char(','), pair_text(P), more_pairs(Ps).

key_text(K) :- atom(K), !, json:json_write_string(current_output, K).
key_text(K) :- integer(K), format('"~d"', [K]).
