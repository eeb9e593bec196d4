:- module(kb_store,
          [ kb_register_prefixes/0,
            kb_open/1,              % +DataDir
            kb_close/0,
            kb_is_open/1,           % -DataDir
            kb_load_file/3,         % +File, +Graph, -Triples
            kb_load_text/4,         % +Text, +Format, +Graph, -Triples
            kb_drop_graph/1,        % +Graph
            kb_graph_triples/2,     % ?Graph, -Count
            kb_write/1,             % :Goal
            kb_export_turtle/2,     % +File, -Triples
            kb_sync/0,
            kb_prefix/2             % ?Prefix, ?IRI
          ]).
/** <module> The RDF store: graphs, prefixes, journaled persistence

All knowledge lives in SWI-Prolog's rdf_db, one named graph per source
(the ontology, a world, imported files, observations). When a data
directory is open every change is journaled by library(semweb/rdf_persistency),
which flushes the journal at the end of each transaction, so acknowledged
writes survive a restart or `kill -9`.

Inference predicates are tabled; kb_sync/0 drops the tables whenever the
store's generation moved, so answers always reflect the current triples.
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(semweb/turtle)).
:- use_module(library(semweb/rdf_persistency)).
:- use_module(library(readutil)).

:- meta_predicate kb_write(0).

:- dynamic open_dir/1.

%!  kb_prefix(?Prefix, ?IRI) is nondet.
%
%   The prefixes homekb registers, so that home:'Mug' works in the REPL.
kb_prefix(home,    'https://w3id.org/homekb/ontology#').
kb_prefix(hw,      'https://w3id.org/homekb/world#').
kb_prefix(knowrob, 'http://knowrob.org/kb/knowrob.owl#').
kb_prefix(skos,    'http://www.w3.org/2004/02/skos/core#').

%!  kb_register_prefixes is det.
kb_register_prefixes :-
    forall(kb_prefix(P, IRI), rdf_register_prefix(P, IRI, [force(true)])).

:- initialization(kb_register_prefixes).

% Tabled answers for a house of 10^6 triples outgrow the default 1 GiB table space.
:- set_prolog_flag(table_space, 8_000_000_000).

%!  kb_open(+DataDir) is det.
%
%   Attach the journaled store in DataDir (created if needed). Whatever was
%   stored there before is restored.
kb_open(Dir) :-
    (   open_dir(Old)
    ->  (   Old == Dir -> true
        ;   throw(homekb_error(failed_precondition, already_open(Old, Dir)))
        )
    ;   make_directory_path(Dir),
        catch(rdf_attach_db(Dir, [silent(true), access(read_write)]), E,
              locked(Dir, E)),
        assertz(open_dir(Dir))
    ).

% Another process holds the directory's lock: refuse, rather than open it
% read-only and lose every change made here.
locked(Dir, error(permission_error(_, _, _), _)) :- !,
    throw(homekb_error(failed_precondition, locked(Dir))).
locked(_, E) :-
    throw(E).

%!  kb_close is det.
%
%   Detach the store (its journals are complete) and empty the in-memory
%   copy, so that another data directory can be opened next.
kb_close :-
    (   retract(open_dir(_))
    ->  rdf_detach_db,
        rdf_reset_db
    ;   true
    ).

%!  kb_is_open(-Dir) is semidet.
kb_is_open(Dir) :- open_dir(Dir).

%!  kb_load_file(+File, +Graph, -Triples) is det.
%
%   Load an RDF file (Turtle or RDF/XML, by extension or content) into Graph,
%   replacing what Graph held. Triples is the number of triples loaded.
kb_load_file(File, Graph, Triples) :-
    (   exists_file(File) -> true
    ;   throw(error(existence_error(file, File), _))
    ),
    file_format(File, Format),
    staged_load(File, Graph,
                [format(Format), cache(false)],
                rdf_load(File)),
    kb_graph_triples(Graph, Triples).

%   staged_load(+Source, +Graph, +Options, :Load): parse into a scratch graph
%   that is not persisted, failing on any syntax error (thrown, or only
%   printed by a recovering parser); then replace Graph by the parsed triples
%   in one journaled transaction. A broken file changes nothing.
staged_load(Source, Graph, Options, Load) :-
    format(atom(Scratch), 'homekb:staging:~w', [Graph]),
    rdf_unload_graph(Scratch),
    rdf_persistency(Scratch, false),
    call_cleanup(
        ( in_thread(checked_load(Source,
                                 call(Load, [graph(Scratch), silent(true), on_error(error),
                                             register_namespaces(false)|Options]))),
          kb_write(( rdf_unload_graph(Graph),
                     forall(rdf(S, P, O, Scratch), rdf_assert(S, P, O, Graph))
                   ))
        ),
        rdf_unload_graph(Scratch)).

:- meta_predicate checked_load(+, 0), staged_load(+, +, +, 1), in_thread(0).

%   in_thread(:Goal): run Goal in a thread of its own and wait for it. A
%   parser that failed half-way (RDF/XML) leaves state behind that crashed
%   Prolog's shutdown; a finished thread takes it with it.
in_thread(Goal) :-
    thread_create(Goal, Id, []),
    thread_join(Id, Status),
    (   Status == true -> true
    ;   Status = exception(E) -> throw(E)
    ;   throw(homekb_error(internal, load_failed(Status)))
    ).
:- thread_local load_error/1.

%   checked_load(+Source, :Goal): run a load so that any syntax error, thrown
%   or only printed by the parser (RDF/XML recovers and prints), aborts it
%   with homekb_error(invalid_argument, rdf_syntax(Source, What)).
checked_load(Source, Goal) :-
    retractall(load_error(_)),
    setup_call_cleanup(
        asserta((user:thread_message_hook(Term, Kind, Lines) :-
                    kb_store:catch_load_message(Term, Kind, Lines)), Ref),
        catch(Goal, E, load_exception(Source, E)),
        erase(Ref)),
    (   load_error(Msg)
    ->  retractall(load_error(_)),
        throw(homekb_error(invalid_argument, rdf_syntax(Source, Msg)))
    ;   true
    ).

catch_load_message(_Term, error, Lines) :-
    \+ load_error(_),
    with_output_to(string(S), print_message_lines(current_output, '', Lines)),
    split_string(S, "\n", " ", [First|_]),
    assertz(load_error(First)),
    fail.
catch_load_message(_, Kind, _) :-
    memberchk(Kind, [error, warning]),
    load_error(_).                       % silence the rest of a failed load

load_exception(Source, error(syntax_error(What), Ctx)) :- !,
    (   Ctx = stream(_, Line, LinePos, _)
    ->  format(string(Msg), "line ~w, column ~w: ~w", [Line, LinePos, What])
    ;   Ctx = file(_, Line, LinePos, _)
    ->  format(string(Msg), "line ~w, column ~w: ~w", [Line, LinePos, What])
    ;   format(string(Msg), "~w", [What])
    ),
    throw(homekb_error(invalid_argument, rdf_syntax(Source, Msg))).
load_exception(_, E) :-
    throw(E).

file_format(File, Format) :-
    file_name_extension(_, Ext0, File),
    downcase_atom(Ext0, Ext),
    (   ext_format(Ext, Format) -> true
    ;   sniff_format(File, Format)
    ).

ext_format(ttl, turtle).
ext_format(n3, turtle).
ext_format(nt, turtle).
ext_format(owl, xml).
ext_format(rdf, xml).
ext_format(xml, xml).

sniff_format(File, Format) :-
    setup_call_cleanup(open(File, read, In), read_line_to_string(In, Line), close(In)),
    (   sub_string(Line, _, _, _, "<") -> Format = xml ; Format = turtle ).

%!  kb_load_text(+Text, +Format, +Graph, -Triples) is det.
%
%   Load RDF given as text (turtle or xml) into Graph, replacing it. Used for
%   worlds: Python serialises a validated world to Turtle, which is data here.
kb_load_text(Text, Format, Graph, Triples) :-
    setup_call_cleanup(
        open_string(Text, In),
        staged_load(Graph, Graph, [format(Format), base_uri(Graph)], rdf_load(stream(In))),
        close(In)),
    kb_graph_triples(Graph, Triples).

%!  kb_drop_graph(+Graph) is det.
kb_drop_graph(Graph) :-
    kb_write(rdf_unload_graph(Graph)).

%!  kb_graph_triples(?Graph, -Count) is nondet.
kb_graph_triples(Graph, Count) :-
    (   nonvar(Graph)
    ->  (   rdf_graph_property(Graph, triples(Count)) -> true ; Count = 0 )
    ;   rdf_graph(Graph), rdf_graph_property(Graph, triples(Count))
    ).

%!  kb_write(:Goal) is semidet.
%
%   Run Goal as one all-or-nothing change: an rdf_db transaction, journaled
%   as a unit. Tables are refreshed before the next query.
kb_write(Goal) :-
    rdf_transaction(Goal).

%!  kb_export_turtle(+File, -Triples) is det.
%
%   Write every graph as one Turtle file that Protégé opens.
kb_export_turtle(File, Triples) :-
    rdf_statistics(triples(Triples)),
    rdf_save_turtle(File, [ prefixes([rdf, rdfs, owl, xsd, skos, home, hw, knowrob]),
                            only_known_prefixes(false),
                            silent(true),
                            comment(false)
                          ]).

%!  kb_sync is det.
%
%   Drop all tabled inference answers if the store changed since they were
%   computed. Called at the entry of every public query.
kb_sync :-
    rdf_generation(G),
    (   nb_current(kb_store_generation, G)
    ->  true
    ;   abolish_all_tables,
        nb_setval(kb_store_generation, G)
    ).
