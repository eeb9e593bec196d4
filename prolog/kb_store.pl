:- module(kb_store,
          [ kb_register_prefixes/0,
            kb_open/1,              % +DataDir
            kb_open/2,              % +DataDir, -Report
            kb_close/0,
            kb_is_open/1,           % -DataDir
            kb_load_file/3,         % +File, +Graph, -Triples
            kb_load_text/4,         % +Text, +Format, +Graph, -Triples
            kb_drop_graph/1,        % +Graph
            kb_graph_triples/2,     % ?Graph, -Count
            kb_write/1,             % +Ops
            kb_write/2,             % +Ops, :Check
            kb_export_turtle/2,     % +File, -Triples
            kb_sync/0,
            kb_version/1,           % -Version
            kb_message_text/2,      % +Error, -Text
            kb_repair/1,            % -Report
            kb_schema_triple/3,     % +S, +P, +O
            kb_compact/0,
            takes_resource/1,       % ?Predicate
            kb_prefix/2             % ?Prefix, ?IRI
          ]).
/** <module> The RDF store: graphs, prefixes, journaled persistence

All knowledge lives in SWI-Prolog's rdf_db, one named graph per source
(the ontology, a world, imported files, observations). Every change is a
list of operations (kb_journal.pl: a(S,P,O,G), d(S,P,O,G), u(G)) applied in
one rdf_db transaction and, when a data directory is open, written to its
journal as one checksummed record before the transaction commits, so a
write is all or nothing in memory and on disk.

Inference predicates are tabled; kb_sync/0 brings the tables up to the
store's changes (kb_deps.pl: a write of facts invalidates only the answers
that read what it changed), so answers always reflect the current triples.
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(semweb/turtle)).
:- use_module(library(readutil)).
:- use_module(kb_journal).
:- use_module(kb_deps).
:- use_module(kb_turtle_out).

:- meta_predicate kb_write(+, 0).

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
%!  kb_open(+DataDir, -Report) is det.
%
%   Restore the store in DataDir (created if needed) and journal every
%   later write there. Report (kb_journal:journal_open/2) says whether it
%   opened read-only and what a user should be told. The directory's lock
%   is the caller's (Python holds an flock; see homekb.kb.store_lock).
kb_open(Dir) :-
    kb_open(Dir, _).

kb_open(Dir, Report) :-
    (   journal_is_open(Old)
    ->  (   Old == Dir -> Report = _{read_only: false, notes: [], damage: null}
        ;   throw(homekb_error(failed_precondition, already_open(Old, Dir)))
        )
    ;   rdf_reset_db,
        new_epoch,
        catch(journal_open(Dir, Report0), E, ( rdf_reset_db, throw(E) )),
        store_damage(Report0, Report)
    ).

%   A store whose triples the reasoner cannot read (a literal where a class,
%   property or individual belongs, written before such writes were refused)
%   opens read-only, naming them; kb_repair/1 removes them.
store_damage(Report0, Report) :-
    findall(t(S, P, O), undigestible(S, P, O), Bad),
    (   Bad == []
    ->  Report = Report0
    ;   length(Bad, N),
        Bad = [t(S, P, O)|_],
        rdf_global_id(PQ, P),
        format(string(Msg), "~D triple(s) the reasoner cannot read, e.g. ~w ~w ~q (a literal where a resource belongs); opened read-only: `homekb kb repair` removes them",
               [N, S, PQ, O]),
        mark_read_only(Msg),
        Report = Report0.put(_{read_only: true, damage: Msg})
    ).

:- rdf_meta undigestible(r, r, o).
undigestible(S, P, literal(L)) :-
    takes_resource(P),
    rdf(S, P, literal(L)).
undigestible(S, P, literal(L)) :-
    rdf(P, rdf:type, owl:'ObjectProperty'),
    \+ takes_resource(P),
    rdf(S, P, literal(L)).

%!  takes_resource(?P) is nondet.
%
%   Predicates whose object must be a resource: a literal there is refused
%   on write (homekb_api.pl) and read-only on open (above).
:- rdf_meta takes_resource(r).
takes_resource(rdf:type).
takes_resource(rdfs:subClassOf).
takes_resource(rdfs:subPropertyOf).
takes_resource(rdfs:domain).
takes_resource(rdfs:range).
takes_resource(owl:equivalentClass).
takes_resource(owl:equivalentProperty).
takes_resource(owl:inverseOf).
takes_resource(owl:disjointWith).
takes_resource(owl:propertyDisjointWith).
takes_resource(owl:sameAs).
takes_resource(owl:differentFrom).
takes_resource(owl:onProperty).
takes_resource(owl:onClass).
takes_resource(owl:someValuesFrom).
takes_resource(owl:allValuesFrom).
takes_resource(owl:intersectionOf).
takes_resource(owl:unionOf).
takes_resource(owl:complementOf).

%!  kb_schema_triple(+S, +P, +O) is semidet.
%
%   The triple is part of the schema (a class or property axiom, a
%   restriction): a change to it can change any inference, so it is checked
%   against the whole KB and drops every tabled answer; a change to facts
%   only drops the answers about individuals (kb_sync/0).
:- rdf_meta kb_schema_triple(r, r, o).
kb_schema_triple(_, P, _) :-
    var(P), !.
kb_schema_triple(_, P, _) :-
    takes_resource(P),
    \+ rdf_equal(P, rdf:type), \+ rdf_equal(P, owl:sameAs), \+ rdf_equal(P, owl:differentFrom), !.
kb_schema_triple(_, rdf:type, O) :-
    atom(O),
    (   rdf_global_id(owl:_, O) ; rdf_global_id(rdfs:_, O) ; rdf_global_id(rdf:_, O) ), !.
kb_schema_triple(S, _, _) :-
    atom(S),
    (   rdf(S, rdf:type, owl:'Class') ; rdf(S, rdf:type, rdfs:'Class')
    ;   rdf(S, rdf:type, owl:'ObjectProperty') ; rdf(S, rdf:type, owl:'DatatypeProperty')
    ;   rdf(S, rdf:type, owl:'Restriction') ; rdf_is_bnode(S)
    ), !.

schema_op(u(_)).
schema_op(a(S, P, O, _)) :- kb_schema_triple(S, P, O).
schema_op(d(S, P, O, _)) :- ( var(S) -> true ; kb_schema_triple(S, P, O) ).

%!  kb_repair(-Report) is det.
%
%   Make a read-only store writable again: cut a damaged journal back to its
%   last whole record, and remove (journaled) the triples the reasoner
%   cannot read. Report lists what was done.
kb_repair(Report) :-
    (   journal_read_only(_)
    ->  true
    ;   throw(homekb_error(failed_precondition, not_damaged))
    ),
    (   journal_damaged_record
    ->  journal_truncate_damage(Cut), Notes0 = [Cut]
    ;   mark_read_write, Notes0 = []
    ),
    findall(d(S, P, O, _), undigestible(S, P, O), Ops),
    length(Ops, N),
    (   N > 0
    ->  kb_write(Ops),
        format(string(Removed), "removed ~D triple(s) with a literal where a resource belongs", [N]),
        append(Notes0, [Removed], Notes)
    ;   Notes = Notes0
    ),
    findall(_{subject: S, predicate: P, object: O}, member(d(S, P, O, _), Ops), Triples0),
    maplist(term_text_triple, Triples0, Triples),
    Report = _{notes: Notes, removed: Triples}.

term_text_triple(D0, D) :-
    format(string(O), "~q", [D0.object]),
    D = D0.put(object, O).

%!  kb_close is det.
%
%   Detach the store (every write is already in its journal) and empty the
%   in-memory copy, so that another data directory can be opened next.
kb_close :-
    (   journal_is_open(_)
    ->  journal_close,
        rdf_reset_db,
        new_epoch
    ;   true
    ).

%!  kb_is_open(-Dir) is semidet.
kb_is_open(Dir) :- journal_is_open(Dir).

%!  kb_compact is det.
%
%   Fold the journal into a new snapshot (crash-safe; kb_journal.pl).
kb_compact :- journal_compact.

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
    call_cleanup(
        ( in_thread(checked_load(Source,
                                 call(Load, [graph(Scratch), silent(true), on_error(error),
                                             register_namespaces(false)|Options]))),
          findall(a(S, P, O, Graph), rdf(S, P, O, Scratch), Adds),
          kb_write([u(Graph)|Adds])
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
load_exception(_, error(existence_error(file, F), C)) :- !,
    throw(error(existence_error(file, F), C)).
load_exception(Source, E) :-                 % any other refusal of the parser is the input's
    E = error(_, _), !,
    kb_message_text(E, Text),
    split_string(Text, "\n", " ", [Msg|_]),
    throw(homekb_error(invalid_argument, rdf_syntax(Source, Msg))).
load_exception(_, E) :-
    throw(E).

%!  kb_message_text(+Error, -Text) is det.
%
%   The sentence SWI-Prolog prints for Error (its term, if it has none).
kb_message_text(E, Text) :-
    catch(( '$messages':translate_message(E, Lines, []),
            with_output_to(string(Text), print_message_lines(current_output, '', Lines)) ),
          _, format(string(Text), "~q", [E])).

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
    kb_write([u(Graph)]).

%!  kb_graph_triples(?Graph, -Count) is nondet.
kb_graph_triples(Graph, Count) :-
    (   nonvar(Graph)
    ->  (   rdf_graph_property(Graph, triples(Count)) -> true ; Count = 0 )
    ;   rdf_graph(Graph), rdf_graph_property(Graph, triples(Count))
    ).

%!  kb_write(+Ops) is det.
%!  kb_write(+Ops, :Check) is det.
%
%   Apply Ops (kb_journal.pl's a/4, d/4, u/1) as one all-or-nothing change:
%   an rdf_db transaction in which Check runs after the changes (it throws
%   to refuse them) and the journal record is written last, so a refused
%   write or an I/O error leaves memory and disk as they were. Tables are
%   refreshed before the next query.
kb_write(Ops) :-
    kb_write(Ops, true).

kb_write(Ops, Check) :-
    (   member(Op, Ops), schema_op(Op) -> Schema = true ; Schema = false ),
    % Counted before (the check inside sees a new schema) and after (answers
    % tabled inside a transaction that rolled back are about a schema that
    % never was).
    schema_changed(Schema),
    kb_version(V0),
    (   nb_current(kb_store_generation, V0) -> InSync = true ; InSync = false ),
    call_cleanup(rdf_transaction(( apply_ops(Ops),
                                   facts_changed(Schema, InSync, Ops),
                                   call(Check),
                                   journal_append(Ops)
                                 )),
                 Outcome,
                 written(Outcome, Schema, InSync, Ops)),
    memory_keys_stale(Ops).

%   A write of facts invalidates, in this thread, the answers that read what
%   it changed (kb_deps.pl): inside the transaction, so that Check sees the
%   new facts; after it, for the answers Check computed (about facts that,
%   rolled back, never were) and, once committed, logged for other threads.
facts_changed(true, _, _).
facts_changed(false, InSync, Ops) :-
    touch_ops(Ops),
    synced_if(InSync).

written(Outcome, Schema, InSync, Ops) :-
    schema_changed(Schema),
    (   Outcome == exit -> names_changed(Schema, Ops) ; true ),
    (   Schema == false
    ->  touch_ops(Ops),
        (   Outcome == exit -> log_fact_change(Ops) ; true ),
        synced_if(InSync)
    ;   true
    ).

%   This thread's tables are up to date with the store as it is now, if they
%   were before the write (kb_sync/0 then has nothing to do).
synced_if(true) :-
    kb_version(V),
    nb_setval(kb_store_generation, V).
synced_if(false).

%   kb_memory.pl keeps keys of the memory graph: a write to it other than
%   memory's own (which says which objects it touched) makes them all stale.
memory_keys_stale(Ops) :-
    (   nb_current(kb_memory_write, true) -> true
    ;   catch(kb_memory:memory_touched(Ops), error(existence_error(_, _), _), fail) -> true
    ;   true
    ).

schema_changed(true) :- flag(kb_schema_generation, N, N + 1).
schema_changed(false).

%!  kb_export_turtle(+File, -Triples) is det.
%
%   Write every graph as one Turtle file that Protégé opens, every literal
%   exactly (kb_turtle_out.pl). Triples is the number of distinct triples.
kb_export_turtle(File, Triples) :-
    write_turtle(File, [rdf, rdfs, owl, xsd, skos, home, hw, knowrob], Triples).

%!  kb_version(-Version) is det.
%
%   Moves with every change of the store: rdf_db's generation, which starts
%   again after rdf_reset_db, paired with the count of opens and closes, so
%   answers kept about one data directory are never taken for another's.
kb_version(E-G) :-
    flag(kb_store_epoch, E, E),
    rdf_generation(G).

new_epoch :-                             % another store: nothing tabled holds
    flag(kb_store_epoch, E, E + 1),
    flag(kb_schema_generation, N, N + 1),
    forget_fact_changes.

%!  kb_sync is det.
%
%   Bring this thread's tabled inference answers up to the store's changes
%   since they were computed. Called at the entry of every public query.
%   After writes of facts only (kb_write/2 counts schema writes), the answers
%   that read what the writes changed are invalidated and nothing else
%   (kb_deps.pl): answers about classes too, where nominals (owl:oneOf) make
%   them depend on facts, since their tables record the facts they read.
%   After a schema write every table goes.
kb_sync :-
    kb_version(V),
    (   nb_current(kb_store_generation, V)
    ->  true
    ;   flag(kb_schema_generation, T, T),
        (   nb_current(kb_store_schema, T)
        ->  V = _-G,
            catch_up_facts(G)
        ;   abolish_all_tables,
            catch_up_facts(none),
            nb_setval(kb_store_schema, T)
        ),
        nb_setval(kb_store_generation, V)
    ).
