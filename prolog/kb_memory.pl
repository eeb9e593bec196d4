:- module(kb_memory,
          [ memory_write_ops/3,     % +Events, -Ops, -NowTriples
            memory_placements/2,    % +Object, -Placements
            memory_beliefs/3,       % +Object, +Now, -Beliefs
            memory_at/3,            % +Object, +Time, -Placements
            memory_last_seen/2,     % +Object, -Placements
            memory_seen_at/4,       % +Place, +From, +To, -Placements
            memory_history/3,       % +Object, +Limit, -Placements
            memory_elsewhere/4,     % +Object, +Now, +Known, -Places
            memory_compact_ops/3,   % +Before, -Ops, -Report
            belief_score/3,         % +Placement, +Now, -Score
            memory_graph/1,         % -Graph
            memory_written/1,       % +Ops (after remember's write: the keys it changed go stale)
            memory_touched/1,       % +Ops (any write: whether it touches memory's graph)
            memory_iri/2,           % +Local, -IRI
            now_property/2          % ?Relation, ?PropertyIRI
          ]).
/** <module> Memory: where things were, when, and who said so

Every fact about where a thing is becomes a *placement*, a node of the
`memory` graph (never an individual: it has no rdf:type):

    _:p mem:object hw:soda ; mem:relation home:isOn ; mem:place hw:dining_table ;
        mem:source mem:saw ; mem:agent "robot" ; mem:confidence 1.0 ;
        mem:since 1765962000.0 ; mem:lastSeen 1765962600.0 ; mem:until 1765966200.0 ;
        mem:timeLabel "step 3" .

`since` is when it became true (absent: before memory began, e.g. the world
file's place), `until` when it stopped being known to hold (absent: it is
open, a belief now), `lastSeen` the last sighting that confirmed it. Sources:
`saw` (the robot's camera), `said` (a user, named by `agent`), `imported`
(another system), `stated` (the world file's place, kept when first
overwritten). `relation` is home:isOn / home:isInside / home:inRoom, or
mem:gone ("the milk is finished": no place).

Perspectives are kept apart. A sighting closes every open placement of the
object (what the robot sees now overrides what anyone said); a claim closes
only the same agent's earlier claim and the world file's place, so a claim
and a sighting that disagree are both open, and the dialog can use the
difference. The "now" triple that DL queries and plans read (the object
isOn/isInside/inRoom its place, in the observations graph) is the place of
the best-ranked open placement; the old one is retracted, never forgotten.

Ranking (belief_score/3): confidence x 2^(-age / H), age from the last
sighting (saw) or the claim (said); H is 6 hours for a graspable object and
infinite for anything else (furniture does not wander). One half-life for
every source keeps the order of two beliefs the same at any later time (the
now triple stays right without rewrites); the score falls below a default
location's (0.25) after two half-lives for a sighting, so an old belief
counts for less as it ages and is never deleted. Summaries (compaction) keep
the count and the first and last time of each object-place-source run.

Times are seconds since the epoch (floats); the caller names "now".
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(uuid)).
:- use_module(library(ordsets)).
:- use_module(kb_store).
:- use_module(owl_reasoner).

:- rdf_register_prefix(mem, 'https://w3id.org/homekb/memory#', [force(true)]).

%!  memory_graph(-Graph) is det.
memory_graph(memory).

%!  memory_iri(+Local, -IRI) is det.
memory_iri(Local, IRI) :- atom_concat('https://w3id.org/homekb/memory#', Local, IRI).

home(Local, IRI) :- atom_concat('https://w3id.org/homekb/ontology#', Local, IRI).

%!  now_property(?Relation, ?Property) is nondet.
%
%   The relations a placement may state now: on, in, room.
now_property(on, P) :- home(isOn, P).
now_property(in, P) :- home(isInside, P).
now_property(room, P) :- home(inRoom, P).

%   Confidence of a source when the caller gives none.
default_confidence(saw, 1.0).
default_confidence(said, 0.8).
default_confidence(imported, 0.7).
default_confidence(stated, 0.5).

half_life_movable(21600.0).             % 6 hours

		 /*******************************
		 *          PLACEMENTS          *
		 *******************************/

%   pl(Node, Object, Relation, Place, Source, Agent, Confidence, Since, Until,
%      LastSeen, Count, Label): one placement. Node is an IRI, or new(Id) for one
%   not stored yet; Place, Agent, Since, Until, LastSeen, Label may be `none`;
%   Relation is a property IRI or `gone`; Count is 1 but for summaries.

node_placement(N, O, pl(N, O, Rel, Place, Src, Ag, C, Since, Until, Last, Count, Label)) :-
    rdf(N, mem:relation, Rel0),
    ( rdf_equal(Rel0, mem:gone) -> Rel = gone ; Rel = Rel0 ),
    ( rdf(N, mem:place, Place0) -> Place = Place0 ; Place = none ),
    ( rdf(N, mem:source, SrcI), memory_iri(Src, SrcI) -> true ; Src = imported ),
    ( rdf(N, mem:agent, literal(Ag0)) -> literal_atom(Ag0, Ag) ; Ag = none ),
    opt_num(N, mem:confidence, C0), ( C0 == none -> default_confidence(Src, C) ; C = C0 ),
    opt_num(N, mem:since, Since),
    opt_num(N, mem:until, Until),
    opt_num(N, mem:lastSeen, Last),
    opt_num(N, mem:count, Count0), ( Count0 == none -> Count = 1 ; Count = Count0 ),
    ( rdf(N, mem:timeLabel, literal(L0)) -> literal_atom(L0, Label) ; Label = none ).

:- rdf_meta opt_num(r, r, -).
opt_num(N, P, V) :-
    (   rdf(N, P, literal(L))
    ->  ( L = type(_, X) -> true ; X = L ),
        (   number(X) -> V = X
        ;   atom(X), atom_number(X, V0) -> V = V0
        ;   V = none
        )
    ;   V = none
    ).

literal_atom(type(_, V), A) :- !, to_atom(V, A).
literal_atom(lang(_, V), A) :- !, to_atom(V, A).
literal_atom(V, A) :- to_atom(V, A).

to_atom(V, A) :- ( atom(V) -> A = V ; format(atom(A), '~w', [V]) ).

open_placement(pl(_, _, _, _, _, _, _, _, none, _, 1, _)).

%!  belief_score(+Placement, +Now, -Score) is det.
belief_score(pl(_, O, _, _, Src, _, C, Since, _, Last, _, _), Now, S) :-
    (   Src == stated
    ->  S = C
    ;   ( Last \== none -> T = Last ; Since \== none -> T = Since ; T = Now ),
        Age is max(0.0, Now - T),
        (   movable(O), half_life_movable(H)
        ->  S is C * 2 ** (-Age / H)
        ;   S = C
        )
    ).

movable(O) :- home('GraspableObject', G), instance_of(O, G), !.

		 /*******************************
		 *            INDEXES           *
		 *******************************/

%   Reading a placement from the triples costs some ten rdf/3 lookups, and an
%   object with a long history has thousands: each object's placements, and
%   each place's sightings, are kept read in an index, rebuilt only when that
%   object's or place's placements change: memory_written/1 (after a remember
%   write) makes the objects and places it touched stale, any other write to
%   the memory graph all of them (kb_store's kb_write/2 asks
%   memory_touched/1), opening another store too (the epoch).
%
%   An index is a span: its placements by time, one clause each
%   (ix_entry(Key, TimeKey, Placement), Key = Base + position: first-argument
%   indexing finds one in constant time, and a query copies only the
%   placements it reads, never the whole history), and a head
%   span(Base, N, Longest, Rest). No closed single placement lasted longer
%   than Longest, so only those that began in [From - Longest, To] can meet
%   [From, To], and two binary searches over the positions find them. Rest
%   holds the others (open ones, those from before memory began, summaries),
%   few, checked one by one.
%
%   ix_head(Object, Stamp, obj(Span, Open, LastSaw, Runs)): with the open
%   placements, the last sighting (or none) and, per place of the closed
%   placements, run(Place, Count, BestLog, BestConfidence, LatestUntil), what
%   memory_elsewhere/4 ranks with no pass over the history.
%   ix_head(place(Place), Stamp, Span): the robot's sightings at Place.
%   Rebuilds are serialized (a mutex); a rebuild drops the entries of the
%   index before the one it replaces, so a reader on another thread that
%   still holds the replaced head reads whole entries.

:- dynamic ix_head/3, ix_entry/3, ix_dropped/2, ix_changed/3.   % ix_changed(Key, Generation, Nodes)

stamp(What, E-A-V) :-
    flag(kb_store_epoch, E, E),
    flag(memory_generation, A, A),
    generation_key(What, K),
    flag(K, V, V).

%   A flag's key is an atom: of a compound key flag/3 uses only the name and
%   arity, so memory_generation(X) would be one counter for every X.
generation_key(What, K) :- atom_concat('kb_memory generation of ', What, K).

object_ix(O, Ix) :-
    stamp(O, St),
    (   ix_head(O, St, Ix0) -> Ix = Ix0
    ;   with_mutex(kb_memory_index, rebuild(O, St, Ix))
    ).

place_ix(Place, Span) :-
    stamp(Place, St),
    (   ix_head(place(Place), St, Span0) -> Span = Span0
    ;   with_mutex(kb_memory_index, rebuild(place(Place), St, Span))
    ).

rebuild(What, St, Head) :-
    (   ix_head(What, St, Head0)
    ->  Head = Head0                            % built while this thread waited
    ;   St = E-A-_,
        (   ix_dropped(E, A) -> true            % a new store or a write to all of memory:
        ;   retractall(ix_head(_, _, _)), retractall(ix_entry(_, _, _)),  % every index is stale
            retractall(ix_changed(_, _, _)),
            retractall(ix_dropped(_, _)), assertz(ix_dropped(E, A))
        ),
        index_key(What, Key),
        St = _-_-V,
        (   ix_head(What, E-A-V0, Old), V0 < V,
            changed_since(Key, V0, V, Changed)
        ->  head_span(Old, OldSpan), OldSpan = span(_, ON, _, _),  % what the writes since changed,
            entries(OldSpan, 1, ON, OldPs),                        % read again; the rest kept
            exclude(changed_node(Changed), OldPs, Kept),
            findall(P, ( member(N, Changed), index_placement(What, N, P) ), Fresh),
            append(Kept, Fresh, Ps0)
        ;   index_placements(What, Ps0)
        ),
        forall(( ix_changed(Key, G, _), G =< V ), retractall(ix_changed(Key, G, _))),
        sort_by_time(Ps0, Ps),
        flag(kb_memory_ix, Id, Id + 1),
        Base is (Id + 1) << 32,
        assert_entries(Ps, Base, 0, N),
        partition(closed_single, Ps, Closed, Rest),
        longest(Closed, 0.0, Longest),
        Span = span(Base, N, Longest, Rest),
        index_head(What, Ps, Span, Head),
        (   retract(ix_head(replaced(What), _, Older)) -> drop_entries(Older) ; true ),
        (   retract(ix_head(What, _, Old)) -> assertz(ix_head(replaced(What), St, Old)) ; true ),
        assertz(ix_head(What, St, Head))
    ).

% (plain recursion, no yall lambdas: a rebuild runs these once per placement)
assert_entries([], _, N, N).
assert_entries([P|Ps], Base, I0, N) :-
    I is I0 + 1, K is Base + I, time_key(P, T),
    assertz(ix_entry(K, T, P)),
    assert_entries(Ps, Base, I, N).

longest([], L, L).
longest([pl(_, _, _, _, _, _, _, S, U, _, _, _)|Ps], L0, L) :-
    L1 is max(L0, U - S),
    longest(Ps, L1, L).

last_saw([], L, L).
last_saw([P|Ps], L0, L) :-
    ( P = pl(_, _, _, _, saw, _, _, _, _, _, _, _) -> last_saw(Ps, P, L) ; last_saw(Ps, L0, L) ).

changed_node(Changed, pl(N, _, _, _, _, _, _, _, _, _, _, _)) :- ord_memberchk(N, Changed).

single(pl(_, _, _, _, _, _, _, _, _, _, 1, _)).

index_key(place(Place), Place) :- !.
index_key(O, O).

head_span(obj(Span, _, _, _), Span) :- !.
head_span(Span, Span).

%   changed_since(+Key, +V0, +V, -Nodes): the placements memory_written/1
%   recorded as changed for Key by each write from generation V0 to V (fails
%   when one is missing: that index is read whole).
changed_since(Key, V0, V, Nodes) :-
    V1 is V0 + 1,
    forall(between(V1, V, G), ix_changed(Key, G, _)),
    findall(N, ( ix_changed(Key, G, Ns), G > V0, G =< V, member(N, Ns) ), Ns0),
    sort(Ns0, Nodes).

index_placement(place(Place), N, P) :- !,
    rdf(N, mem:place, Place), rdf(N, mem:source, mem:saw), rdf(N, mem:object, O),
    node_placement(N, O, P).
index_placement(O, N, P) :-
    rdf(N, mem:object, O), node_placement(N, O, P).

index_placements(place(Place), Ps) :- !,
    findall(P, ( rdf(N, mem:place, Place), rdf(N, mem:source, mem:saw), rdf(N, mem:object, O),
                 node_placement(N, O, P) ), Ps).
index_placements(O, Ps) :-
    findall(P, ( rdf(N, mem:object, O), node_placement(N, O, P) ), Ps).

index_head(place(_), _, Span, Span) :- !.
index_head(_, Ps, Span, obj(Span, Open, LastSaw, Runs)) :-
    include(open_placement, Ps, Open),
    last_saw(Ps, none, LastSaw),
    runs(Ps, Runs).

drop_entries(Head) :-
    ( Head = obj(span(Base, N, _, _), _, _, _) -> true ; Head = span(Base, N, _, _) ),
    forall(between(1, N, I), ( K is Base + I, retractall(ix_entry(K, _, _)) )).

closed_single(pl(_, _, _, _, _, _, _, S, U, _, 1, _)) :- S \== none, U \== none.

%   entries(+Span, +From, +To, -Placements): the placements at positions From..To.
entries(span(Base, _, _, _), From, To, Ps) :-
    findall(P, ( between(From, To, I), K is Base + I, ix_entry(K, _, P) ), Ps).

%   span_select(+Span, +From, +To, :Test, -Placements): by time, the
%   placements of Span for which call(Test, Since, Until) holds; Test must
%   imply until >= From and since =< To (`none`: unbounded).
span_select(span(Base, N, Longest, Rest), From, To, Test, Ps) :-
    Last is N + 1,
    (   From == none -> Lo = 1
    ;   X is From - Longest, first_index(Base, ge, X, 1, Last, Lo)
    ),
    (   To == none -> Hi = N
    ;   first_index(Base, gt, To, 1, Last, H1), Hi is H1 - 1
    ),
    findall(P, ( between(Lo, Hi, I), K is Base + I, ix_entry(K, _, P), closed_single(P),
                 P = pl(_, _, _, _, _, _, _, S, U, _, _, _), call(Test, S, U) ),
            InRange),
    findall(P, ( member(P, Rest), P = pl(_, _, _, _, _, _, _, S, U, _, _, _), call(Test, S, U) ), InRest),
    (   InRest == [] -> Ps = InRange
    ;   append(InRange, InRest, Ps0), sort_by_time(Ps0, Ps)
    ).

%   first_index(+Base, +Cmp, +X, +Lo, +Hi, -I): the first position in
%   Lo..Hi-1 whose time is >= X (ge) or > X (gt); Hi when none is.
first_index(_, _, _, Lo, Hi, Lo) :- Lo >= Hi, !.
first_index(Base, Cmp, X, Lo, Hi, I) :-
    Mid is (Lo + Hi) // 2,
    K is Base + Mid,
    ix_entry(K, T, _),
    (   ( Cmp == ge -> T < X ; T =< X )
    ->  Lo1 is Mid + 1, first_index(Base, Cmp, X, Lo1, Hi, I)
    ;   first_index(Base, Cmp, X, Lo, Mid, I)
    ).

%   runs(+PlacementsByTime, -Runs): per place of the closed placements, how
%   many there were, the best log2(confidence) + until / H (the half-life of a
%   movable thing: its score decayed from when it ended is 2^(that - Now/H)),
%   the best confidence (the score of a thing that does not decay) and the
%   latest until.
runs(Ps, Runs) :-
    findall(Place-c(C, U, K), ( member(pl(_, _, _, Place, _, _, C, _, U, _, K, _), Ps),
                                U \== none, Place \== none ), Pairs),
    keysort(Pairs, ByPlace),
    group_pairs_by_key(ByPlace, Groups),
    half_life_movable(H),
    runs_of(Groups, H, Runs).

runs_of([], _, []).
runs_of([Place-[c(C, U, K)|Cs]|Gs], H, [run(Place, Count, BestLog, BestC, Latest)|Rs]) :-
    log_score(C, U, H, L),
    run_of(Cs, H, K, Count, L, BestLog, C, BestC, U, Latest),
    runs_of(Gs, H, Rs).

run_of([], _, K, K, L, L, C, C, U, U).
run_of([c(C, U, K)|Cs], H, K0, K2, L0, L2, C0, C2, U0, U2) :-
    K1 is K0 + K,
    log_score(C, U, H, L),
    ( L == none -> L1 = L0 ; L0 == none -> L1 = L ; L1 is max(L0, L) ),
    C1 is max(C0, C), U1 is max(U0, U),
    run_of(Cs, H, K1, K2, L1, L2, C1, C2, U1, U2).

log_score(C, U, H, L) :- ( C > 0 -> L is log(C) / log(2) + U / H ; L = none ).

%!  memory_written(+Ops) is det.
%
%   After remember's write of Ops: the objects and places of the placements it
%   opened, closed or refreshed get their index brought up to date at the next
%   read.
memory_written(Ops) :-
    % Each object or place whose index exists gets the placements the write
    % changed recorded (before its generation moves): its next read reads
    % those again and keeps the rest, instead of reading its whole history.
    findall(X-N, ( member(a(N, P, V, _), Ops), written_key(N, P, V, X) ), XNs0),
    sort(XNs0, XNs),
    group_pairs_by_key(XNs, Groups),
    forall(member(X-Ns, Groups),
           (   generation_key(X, K),
               flag(K, G, G),
               G1 is G + 1,
               (   \+ ( ix_head(X, _, _) ; ix_head(place(X), _, _) )
               ->  true
               ;   aggregate_all(count, ix_changed(X, _, _), Pending), Pending >= 100
               ->  retractall(ix_changed(X, _, _))  % never read since: the next read reads whole
               ;   assertz(ix_changed(X, G1, Ns))
               ),
               flag(K, _, G1)
           )).

written_key(_, P, O, O) :- rdf_equal(P, mem:object).
written_key(_, P, Place, Place) :- rdf_equal(P, mem:place).
written_key(N, P, _, X) :-
    ( rdf_equal(P, mem:until) ; rdf_equal(P, mem:lastSeen) ),
    ( rdf(N, mem:object, X) ; rdf(N, mem:place, X) ).

%!  memory_touched(+Ops) is semidet.
%
%   Ops may change the memory graph (a write other than remember's): all keys
%   are rebuilt at the next read.
memory_touched(Ops) :-
    member(Op, Ops), touches(Op), !,
    flag(memory_generation, V, V + 1).

touches(a(_, _, _, G)) :- G == memory.
touches(u(G)) :- ( var(G) ; G == memory ).
touches(d(S, P, _, G)) :-
    (   G == memory -> true
    ;   var(G),
        (   var(S) -> true
        ;   atom(S), sub_atom(S, 0, _, _, 'https://w3id.org/homekb/memory#') -> true
        ;   atom(P), sub_atom(P, 0, _, _, 'https://w3id.org/homekb/memory#')
        )
    ).

		 /*******************************
		 *            QUERIES           *
		 *******************************/

%!  memory_placements(+Object, -Placements) is det.
%
%   Every placement of Object, by time (those from before memory began first).
memory_placements(O, Ps) :-
    object_ix(O, obj(Span, _, _, _)),
    Span = span(_, N, _, _),
    entries(Span, 1, N, Ps).

sort_by_time(Ps0, Ps) :-
    map_list_to_pairs(time_key, Ps0, Keyed),
    keysort(Keyed, Sorted),
    pairs_values(Sorted, Ps).

time_key(pl(_, _, _, _, _, _, _, Since, _, _, _, _), K) :-
    ( Since == none -> K = -1.0e300 ; K = Since ).

%!  memory_beliefs(+Object, +Now, -Beliefs) is det.
%
%   What is believed of Object now, best first, as Score-Placement pairs: its
%   open placements, and a place the world file states that memory has not
%   seen replaced (source `stated`).
memory_beliefs(O, Now, Ranked) :-
    open_state(O, Open),
    findall(S-P, ( member(P, Open), belief_score(P, Now, S) ), Pairs),
    rank(Pairs, Ranked).

% Best score first; on a tie, the later placement first.
rank(Pairs, Ranked) :-
    findall(k(NS, NT)-(S-P),
            ( member(S-P, Pairs), NS is -S, time_key(P, T), NT is -T ), Keyed),
    keysort(Keyed, Sorted),
    pairs_values(Sorted, Ranked).

%   open_state(+O, -Open): the open placements of O, with its now triples that
%   no open placement accounts for as virtual `stated` ones (Node new(stated)).
%   open_state_stored/2 reads the open placements from the triples instead of
%   the index (the write path: the index it would build goes stale with the
%   write anyway).
open_state(O, Open) :-
    object_ix(O, obj(_, Stored, _, _)),
    with_stated(O, Stored, Open).

open_state_stored(O, Open) :-
    findall(P, ( rdf(N, mem:object, O), \+ rdf(N, mem:until, _),
                 node_placement(N, O, P), open_placement(P) ), Stored),
    with_stated(O, Stored, Open).

with_stated(O, Stored, Open) :-
    findall(pl(new(stated), O, Rel, Place, stated, none, C, none, none, none, 1, none),
            ( now_triple(O, Rel, Place),
              \+ memberchk(pl(_, _, Rel, Place, _, _, _, _, _, _, _, _), Stored),
              default_confidence(stated, C) ),
            Virtual0),
    sort(Virtual0, Virtual),
    append(Stored, Virtual, Open).

now_triple(O, Rel, Place) :-
    now_property(_, Rel),
    rdf(O, Rel, Place),
    atom(Place).

%!  memory_at(+Object, +Time, -Placements) is det.
%
%   Where Object was at Time: the placements whose interval holds it (a
%   summary holds it when Time lies between its first and last time). When
%   memory has nothing of Object at all, its stated place.
memory_at(O, T, Ps) :-
    % The placements that held then; where only compacted history covers the time,
    % its summaries (each spans a run's first to last time), the largest five.
    object_ix(O, obj(Span, _, _, _)),
    (   Span = span(_, 0, _, _)
    ->  open_state(O, Ps)
    ;   span_select(Span, T, T, covers(T), Held),
        include(single, Held, Exact),
        (   Exact \== []
        ->  Ps = Exact
        ;   largest_summaries(Held, Ps)
        )
    ).

covers(T, Since, Until) :-
    ( Since == none -> true ; Since =< T ),
    ( Until == none -> true ; T < Until ).

%!  memory_last_seen(+Object, -Placements) is det.
%
%   The sighting of Object with the latest time ([] when never seen): the
%   robot's sightings follow one another (each closes the one before), so it
%   is the sighting that began last.
memory_last_seen(O, Ps) :-
    object_ix(O, obj(_, _, Last, _)),
    ( Last == none -> Ps = [] ; Ps = [Last] ).

%!  memory_seen_at(+Place, +From, +To, -Placements) is det.
%
%   What the robot saw at Place in [From, To] (`none`: unbounded), by time:
%   each sighting placement whose interval meets it. A summary spans a run's
%   first to last time, weeks maybe, and meets most windows without its thing
%   having been there then: summaries answer only where no single placement
%   does (the window lies in compacted history), the largest five.
memory_seen_at(Place, From, To, Ps) :-
    place_ix(Place, Span),
    span_select(Span, From, To, meets(From, To), Met),
    include(single, Met, Exact),
    (   Exact \== [] -> Ps = Exact
    ;   largest_summaries(Met, Ps)
    ).

largest_summaries(Ps0, Ps) :-
    findall(C-P, ( member(P, Ps0), P = pl(_, _, _, _, _, _, _, _, _, _, C, _), C > 1 ), Cs),
    sort(1, @>=, Cs, Sorted), pairs_values(Sorted, Ps1),
    ( length(Ps1, L), L > 5 -> length(Ps, 5), append(Ps, _, Ps1) ; Ps = Ps1 ).

meets(From, To, Since, Until) :-
    ( From == none -> true ; Until == none -> true ; Until >= From ),
    ( To == none -> true ; Since == none -> true ; Since =< To ).

%!  memory_history(+Object, +Limit, -Placements) is det.
%
%   Object's placements by time, the last Limit of them.
memory_history(O, Limit, Ps) :-
    object_ix(O, obj(Span, _, _, _)),
    Span = span(_, N, _, _),
    From is max(1, N - Limit + 1),
    entries(Span, From, N, Ps).

%!  memory_elsewhere(+Object, +Now, +Known, -Places) is det.
%
%   Where else to look for Object, best first: the places of its closed
%   placements (not in Known), each ranked by its latest one's score taken
%   from when it ended, and by how often it was there; the likeliest five (a
%   robot that has missed at five places asks rather than tours the house,
%   and a thing with a long history has been everywhere).
memory_elsewhere(O, Now, Known, Places) :-
    (   movable(O) -> half_life_movable(H) ; H = inf ),
    object_ix(O, Ix),
    Ix = obj(_, _, _, Runs),
    findall(Score-Place,
            ( member(Run, Runs), Run = run(Place, Count, _, _, _),
              \+ memberchk(Place, Known),
              run_best(Run, Ix, Now, H, Best),
              Score is Best * (1 - 0.5 ** Count) ),
            Scored),
    sort(1, @>=, Scored, Sorted),
    pairs_values(Sorted, Places0),
    elsewhere_most(Most),
    ( length(Places0, L), L > Most -> length(Places, Most), append(Places, _, Places0) ; Places = Places0 ).

elsewhere_most(5).

%   The best score at Now of a place's closed placements, each decayed from
%   when it ended: from the run, unless one of them ends after Now (a clock
%   that went back), when each is scored.
run_best(run(_, _, _, BestC, _), _, _, inf, BestC) :- !.
run_best(run(_, _, BestLog, _, Latest), _, Now, H, Best) :-
    Now >= Latest, !,
    ( BestLog == none -> Best = 0.0 ; Best is 2 ** (BestLog - Now / H) ).
run_best(run(Place, _, _, _, _), obj(Span, _, _, _), Now, H, Best) :-
    Span = span(_, N, _, _),
    entries(Span, 1, N, All),
    aggregate_all(max(S), ( member(pl(_, _, _, Place, _, _, C, _, U, _, _, _), All), U \== none,
                            S is C * 2 ** (-max(0.0, Now - U) / H) ), Best).

		 /*******************************
		 *            WRITES            *
		 *******************************/

%!  memory_write_ops(+Events, -Ops, -NowTriples) is det.
%
%   The one write that records Events, in order: each
%   ev(Object, Relation, Place, Source, Agent, Confidence, Time, Label)
%   (Relation a property IRI or `gone`, Place an IRI or `none`). Ops are
%   kb_journal.pl's a/d operations: placements opened, closed and refreshed,
%   and each object's now triple moved to its best open placement's place.
%   NowTriples (t/3) are the now triples added, for the consistency check.
%   A claim older than what is believed now goes into history only; a
%   sighting older than a placement it would close is refused.
memory_write_ops(Events, Ops, NowTriples) :-
    findall(O, member(ev(O, _, _, _, _, _, _, _), Events), Os0),
    list_to_set(Os0, Os),
    foldl(object_ops(Events), Os, []-[], Ops-NowTriples).

object_ops(Events, O, Ops0-Now0, Ops-Now) :-
    include([ev(X, _, _, _, _, _, _, _)]>>(X == O), Events, Mine),
    open_state_stored(O, Open0),
    foldl(apply_event, Mine, s(Open0, [], [], 0)-none, s(Open, Closed, Edits, _)-LastT),
    emit(Open, Closed, Edits, PlOps),
    now_ops(O, Open, LastT, NowOps, Added),
    append([Ops0, PlOps, NowOps], Ops),
    append(Now0, Added, Now).

% apply_event(+Event, +State-LastTime, -State-LastTime)
%   State s(Open, Closed, Edits, NextId): Open placements, Closed ones (with
%   their until), Edits (stored nodes: until(N, T), seen(N, T)).
apply_event(ev(O, Rel, Place, saw, Ag, C, T, L), S0-_, S-T) :- !,
    % Seen where it was seen last: that placement is refreshed, unless the
    % sighting names another time point ("step 4" after "step 3"): each named
    % time point the robot saw the thing at has a placement of its own.
    S0 = s(Open0, Closed0, Edits0, Id0),
    (   Place \== none,
        select(pl(N, O, Rel, Place, saw, _, _, Since, none, _, 1, L0), Open0, Rest),
        ( L == none ; L == L0 ),
        \+ later(Since, T)
    ->  close_all(Rest, T, Closed0, Closed, Edits0, Edits1),
        refresh(pl(N, O, Rel, Place, saw, Ag, C, Since, none, T, 1, L), Edits1, Edits, Kept),
        S = s([Kept], Closed, Edits, Id0)
    ;   close_all(Open0, T, Closed0, Closed, Edits0, Edits),
        (   Place == none
        ->  S = s([], Closed, Edits, Id0)
        ;   Id is Id0 + 1,
            S = s([pl(new(Id), O, Rel, Place, saw, Ag, C, T, none, T, 1, L)], Closed, Edits, Id)
        )
    ).
apply_event(ev(O, Rel, Place, Src, Ag, C, T, L), S0-T0, S-T0) :-
    % A claim about a time before what is believed now ("I put the keys there at
    % 9") is history only: it held from then until the next thing known.
    S0 = s(Open0, Closed0, Edits0, Id0),
    findall(Since, ( member(pl(_, _, _, _, _, _, _, Since, none, _, _, _), Open0), Since \== none ), Sinces),
    max_list(Sinces, Latest), T < Latest, !,
    Id is Id0 + 1,
    S = s(Open0, [pl(new(Id), O, Rel, Place, Src, Ag, C, T, Latest, none, 1, L)|Closed0], Edits0, Id).
apply_event(ev(O, Rel, Place, Src, Ag, C, T, L), S0-_, S-T) :-
    S0 = s(Open0, Closed0, Edits0, Id0),
    partition(superseded_by_claim(Src, Ag), Open0, Old, Keep),
    close_all(Old, T, Closed0, Closed, Edits0, Edits),
    Id is Id0 + 1,
    New = pl(new(Id), O, Rel, Place, Src, Ag, C, T, none, none, 1, L),
    S = s([New|Keep], Closed, Edits, Id).

% A claim replaces the same agent's earlier claim (of the same source), the
% world file's place, and what anyone said is gone.
superseded_by_claim(Src, Ag, pl(_, _, Rel, _, S, A, _, _, _, _, _, _)) :-
    (   S == Src, A == Ag -> true
    ;   S == stated -> true
    ;   Rel == gone, S \== saw
    ).

later(Since, T) :- Since \== none, Since > T.

close_all([], _, C, C, E, E).
close_all([P|Ps], T, C0, C, E0, E) :-
    P = pl(N, O, Rel, Place, Src, Ag, Conf, Since, _, Last, K, L),
    (   later(Since, T)
    ->  format(string(Msg), "an event at ~w is older than the place it would replace (known since ~w)",
               [T, Since]),
        throw(homekb_error(invalid_argument, Msg))
    ;   true
    ),
    (   N = new(_)
    ->  C1 = [pl(N, O, Rel, Place, Src, Ag, Conf, Since, T, Last, K, L)|C0], E1 = E0
    ;   C1 = C0, E1 = [until(N, T)|E0]
    ),
    close_all(Ps, T, C1, C, E1, E).

refresh(P0, E0, E, P0) :-
    P0 = pl(N, _, _, _, _, _, _, _, _, T, _, _),
    (   N = new(_) -> E = E0 ; E = [seen(N, T)|E0] ).

emit(Open, Closed, Edits, Ops) :-
    memory_graph(G),
    findall(Op, ( member(P, Open), P = pl(new(_), _, _, _, _, _, _, _, _, _, _, _),
                  placement_ops(P, G, Ops1), member(Op, Ops1) ), A1),
    findall(Op, ( member(P, Closed), placement_ops(P, G, Ops1), member(Op, Ops1) ), A2),
    findall(Op, ( member(E, Edits), edit_ops(E, G, Ops1), member(Op, Ops1) ), A3),
    append([A1, A2, A3], Ops).

edit_ops(until(N, T), G, [a(N, U, L, G)]) :- rdf_equal(U, mem:until), num_literal(T, L).
edit_ops(seen(N, T), G, [d(N, S, _, G), a(N, S, L, G)]) :- rdf_equal(S, mem:lastSeen), num_literal(T, L).

%!  placement_ops(+Placement, +Graph, -Ops) is det.
placement_ops(pl(_, O, Rel, Place, Src, Ag, C, Since, Until, Last, Count, Label), G, Ops) :-
    uuid(U, [version(4)]),
    atom_concat('p-', U, Local), memory_iri(Local, N),
    ( Rel == gone -> rdf_equal(RelI, mem:gone) ; RelI = Rel ),
    memory_iri(Src, SrcI),
    num_literal(C, CL),
    rdf_equal(PObj, mem:object), rdf_equal(PRel, mem:relation), rdf_equal(PSrc, mem:source),
    rdf_equal(PConf, mem:confidence),
    Base = [a(N, PObj, O, G), a(N, PRel, RelI, G), a(N, PSrc, SrcI, G), a(N, PConf, CL, G)],
    findall(Op, optional_op(N, G, Place, Ag, Since, Until, Last, Count, Label, Op), More),
    append(Base, More, Ops).

optional_op(N, G, Place, _, _, _, _, _, _, a(N, P, Place, G)) :- Place \== none, rdf_equal(P, mem:place).
optional_op(N, G, _, Ag, _, _, _, _, _, a(N, P, literal(Ag), G)) :- Ag \== none, rdf_equal(P, mem:agent).
optional_op(N, G, _, _, T, _, _, _, _, a(N, P, L, G)) :- T \== none, rdf_equal(P, mem:since), num_literal(T, L).
optional_op(N, G, _, _, _, T, _, _, _, a(N, P, L, G)) :- T \== none, rdf_equal(P, mem:until), num_literal(T, L).
optional_op(N, G, _, _, _, _, T, _, _, a(N, P, L, G)) :- T \== none, rdf_equal(P, mem:lastSeen), num_literal(T, L).
optional_op(N, G, _, _, _, _, _, K, _, a(N, P, literal(type(I, A)), G)) :-
    K \== 1, rdf_equal(P, mem:count), rdf_equal(I, xsd:integer), atom_number(A, K).
optional_op(N, G, _, _, _, _, _, _, L, a(N, P, literal(L), G)) :- L \== none, rdf_equal(P, mem:timeLabel).

num_literal(X, literal(type(D, Y))) :-      % the value as a number: read without parsing
    rdf_equal(D, xsd:double),
    Y is float(X).

%   now_ops(+O, +Open, +Now, -Ops, -Added): the now triples of O made to be
%   the best open placement's.
now_ops(O, Open, Now, Ops, Added) :-
    findall(S-P, ( member(P, Open), P = pl(_, _, Rel, Place, _, _, _, _, _, _, _, _),
                   Rel \== gone, Place \== none, belief_score(P, Now, S) ), Pairs),
    rank(Pairs, Ranked),
    (   Ranked = [_-pl(_, _, Rel, Place, _, _, _, _, _, _, _, _)|_]
    ->  Want = [t(O, Rel, Place)]
    ;   Want = []
    ),
    findall(t(O, R, P), now_triple(O, R, P), Have0), sort(Have0, Have),
    findall(d(O, R, P, _), ( member(t(O, R, P), Have), \+ memberchk(t(O, R, P), Want) ), Dels),
    findall(a(O, R, P, observations), ( member(t(O, R, P), Want), \+ memberchk(t(O, R, P), Have) ), Adds),
    findall(t(O, R, P), member(a(O, R, P, _), Adds), Added),
    append(Dels, Adds, Ops).

		 /*******************************
		 *          COMPACTION          *
		 *******************************/

%!  memory_compact_ops(+Before, -Ops, -Report) is det.
%
%   Fold the closed placements that ended before Before into one summary per
%   object, relation, place, source and agent (count, first since, last until,
%   last sighting), merged with an earlier summary of the same run. Report is
%   r(PlacementsFolded, SummariesWritten).
memory_compact_ops(Before, Ops, r(NFolded, NSummaries)) :-
    memory_graph(G),
    findall(k(O, Rel, Place, Src, Ag)-P,
            ( rdf(N, mem:until, literal(UL)), literal_atom(UL, UA), atom_number(UA, U), U < Before,
              rdf(N, mem:object, O), node_placement(N, O, P),
              P = pl(_, O, Rel, Place, Src, Ag, _, _, _, _, _, _) ),
            Pairs0),
    keysort(Pairs0, Pairs),
    group_pairs_by_key(Pairs, Groups0),
    include([_-Ps]>>(Ps = [_, _|_]), Groups0, Groups),     % a run of one stays as it is
    findall(Op, ( member(_-Ps, Groups), member(pl(N, _, _, _, _, _, _, _, _, _, _, _), Ps),
                  Op = d(N, _, _, G) ), Dels),
    findall(Op, ( member(_-Ps, Groups), summary(Ps, S), placement_ops(S, G, SOps), member(Op, SOps) ), Adds),
    append(Dels, Adds, Ops),
    length(Pairs, _),
    aggregate_all(count, ( member(_-Ps, Groups), member(_, Ps) ), NFolded),
    length(Groups, NSummaries).

summary(Ps, pl(new(s), O, Rel, Place, Src, Ag, C, Since, Until, Last, Count, none)) :-
    Ps = [pl(_, O, Rel, Place, Src, Ag, _, _, _, _, _, _)|_],
    aggregate_all(sum(K), member(pl(_, _, _, _, _, _, _, _, _, _, K, _), Ps), Count),
    aggregate_all(max(X), member(pl(_, _, _, _, _, _, X, _, _, _, _, _), Ps), C),
    findall(S, ( member(pl(_, _, _, _, _, _, _, S, _, _, _, _), Ps), S \== none ), Ss),
    ( Ss == [] -> Since = none ; min_list(Ss, Since) ),
    findall(U, member(pl(_, _, _, _, _, _, _, _, U, _, _, _), Ps), Us), max_list(Us, Until),
    findall(L, ( member(pl(_, _, _, _, _, _, _, _, _, L, _, _), Ps), L \== none ), Ls),
    ( Ls == [] -> Last = none ; max_list(Ls, Last) ).
