:- module(kb_journal,
          [ journal_open/2,         % +Dir, -Report
            journal_close/0,
            journal_is_open/1,      % -Dir
            journal_append/1,       % +Ops
            journal_compact/0,
            journal_truncate_damage/1, % -Report
            journal_file/1,         % -File
            journal_sync_mode/1,    % +Mode: self or caller
            journal_take_appended/1,% -File (semidet)
            apply_ops/1,            % +Ops
            mark_read_only/1,       % +Why
            mark_read_write/0,
            journal_read_only/1,    % -Why
            journal_damaged_record/0
          ]).
/** <module> A journal that survives any crash

The store on disk is a snapshot (SWI-Prolog's binary rdf_save_db image of all
graphs) plus a journal of the writes made since. CURRENT names the pair:

    CURRENT                 homekb-store 2 / snapshot NAME|none / journal NAME
    snapshot-<Gen>.db       rdf_save_db/1 image
    journal-<Gen>.log       "homekb-journal 1" line, then records

Each write is one record: a line `#<Chars> <SHA-1 of the payload>`, then the
payload, a canonical Prolog term r(Ops) ending in ".\n", where Ops is a list
of a(S,P,O,G) (add), d(S,P,O,G) (delete, a pattern) and u(G) (drop a graph).
A record is either wholly there or detected as not: on open, a last record cut
short by a crash (a torn tail) is dropped with a message, and the file is cut
back to the last whole record. A damaged record with data after it is not a
crash but damage: the store opens read-only and says where.

The journal is appended inside the write's rdf_db transaction, before the
commit; an I/O error (a full disk, a read-only file system) throws, the
transaction rolls back, and the file is cut back to where it was. Durability:
in sync mode `self` (the REPL, plain swipl) every append is fsync'd by
`sync FILE` before the write returns; in mode `caller` (the Python server)
the caller fsyncs the file named by journal_take_appended/1 before it
acknowledges, so one fsync can cover many writes (group commit).

Compaction (journal_compact/0, at open when the journal has grown) writes a
new snapshot and an empty journal under the next generation, fsyncs both,
then replaces CURRENT atomically (rename) and only then removes the old pair;
a crash at any point leaves either the old pair or the new one named.
Graph names live inside records, so any name the store accepts is kept.
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(readutil)).
:- use_module(library(sha)).
:- use_module(library(process)).
:- use_module(library(filesex)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- dynamic state/5.         % state(Dir, Gen, JournalFile, Stream, Mode)
:- dynamic sync_mode/1.
:- dynamic damaged_record/0. % the open journal has a damaged record (not a torn tail)
:- thread_local appended/1.

sync_mode(self).

%!  journal_sync_mode(+Mode) is det.
%
%   `self`: fsync each append here; `caller`: leave it to the caller
%   (journal_take_appended/1 says which file to fsync).
journal_sync_mode(Mode) :-
    must_be(oneof([self, caller]), Mode),
    retractall(sync_mode(_)),
    assertz(sync_mode(Mode)).

journal_is_open(Dir) :- state(Dir, _, _, _, _).

journal_file(File) :- state(_, _, File, _, _).

%!  journal_take_appended(-File) is semidet.
%
%   True once after this thread appended to the journal (mode caller):
%   File must be fsync'd before the write is acknowledged.
journal_take_appended(File) :-
    retract(appended(File)), !,
    retractall(appended(_)).

		 /*******************************
		 *            OPEN              *
		 *******************************/

%!  journal_open(+Dir, -Report) is det.
%
%   Restore the store in Dir into the (empty) rdf_db and attach its journal.
%   Report is a dict: read_only (true/false), notes (strings a user should
%   see: a dropped torn tail, a migration), damage (why it is read-only).
journal_open(Dir, Report) :-
    (   state(Old, _, _, _, _)
    ->  throw(homekb_error(failed_precondition, already_open(Old, Dir)))
    ;   true
    ),
    make_directory_path(Dir),
    directory_file_path(Dir, 'CURRENT', Current),
    (   exists_file(Current)
    ->  read_current(Current, Snap, Journal, Gen),
        Notes0 = []
    ;   legacy_store(Dir)
    ->  migrate(Dir, Snap, Journal, Gen),
        Notes0 = ["converted the store to the crash-safe journal format (the old files are in legacy-store/)"]
    ;   Gen = 0, Snap = none,
        journal_name(Gen, Journal),
        directory_file_path(Dir, Journal, JFile0),
        new_journal(JFile0),
        write_current(Dir, Snap, Journal),
        Notes0 = []
    ),
    remove_strays(Dir, Snap, Journal),
    (   Snap == none -> true
    ;   directory_file_path(Dir, Snap, SnapFile),
        rdf_load_db(SnapFile)
    ),
    directory_file_path(Dir, Journal, JFile),
    replay(JFile, Outcome),
    outcome_report(Outcome, JFile, Notes0, Report),
    open(JFile, append, Out, [encoding(utf8), buffer(full)]),
    assertz(state(Dir, Gen, JFile, Out, read_write)),
    retractall(damaged_record),
    (   Report.read_only == true
    ->  assertz(damaged_record),
        mark_read_only(Report.damage)
    ;   size_file(JFile, JSize),
        compact_at(Limit),
        JSize > Limit
    ->  journal_compact
    ;   true
    ).

%   A journal longer than this is folded into a snapshot when the store opens.
compact_at(16_000_000).

%!  mark_read_only(+Why) is det.
%!  mark_read_write is det.
%!  journal_read_only(-Why) is semidet.
%!  journal_damaged_record is semidet.
%
%   A read-only store refuses every write with Why (kb_store.pl marks one
%   whose triples the reasoner cannot read; open marks a damaged journal).
mark_read_only(Why) :-
    retract(state(Dir, Gen, File, Out, _)),
    assertz(state(Dir, Gen, File, Out, read_only(Why))).
mark_read_write :-
    retract(state(Dir, Gen, File, Out, _)),
    assertz(state(Dir, Gen, File, Out, read_write)).
journal_read_only(Why) :- state(_, _, _, _, read_only(Why)).
journal_damaged_record :- damaged_record.

outcome_report(ok, _, Notes, _{read_only: false, notes: Notes, damage: null}).
outcome_report(torn(At, Bytes), File, Notes0, _{read_only: false, notes: Notes, damage: null}) :-
    file_base_name(File, Base),
    format(string(N), "~w: dropped an incomplete last write at byte ~D (~D bytes; the process stopped while writing it, so it was never acknowledged)",
           [Base, At, Bytes]),
    append(Notes0, [N], Notes).
outcome_report(damaged(At, Why), File, Notes, _{read_only: true, notes: Notes, damage: Msg}) :-
    file_base_name(File, Base),
    format(string(Msg), "~w is damaged at byte ~D (~w) and writes follow it; opened read-only: `homekb kb repair` keeps the writes before it and sets the file aside",
           [Base, At, Why]).

read_current(File, Snap, Journal, Gen) :-
    read_file_to_string(File, S, [encoding(utf8)]),
    split_string(S, "\n", " \r", Lines),
    (   Lines = ["homekb-store 2", SnapLine, JLine|_],
        split_string(SnapLine, " ", "", ["snapshot", SnapS]),
        split_string(JLine, " ", "", ["journal", JS]),
        atom_string(Snap, SnapS), atom_string(Journal, JS),
        atom_concat('journal-', Rest, Journal),
        atom_concat(GenA, '.log', Rest),
        atom_number(GenA, Gen)
    ->  true
    ;   throw(homekb_error(failed_precondition, store_format(File)))
    ).

write_current(Dir, Snap, Journal) :-
    directory_file_path(Dir, 'CURRENT', Current),
    atom_concat(Current, '.tmp', Tmp),
    setup_call_cleanup(open(Tmp, write, Out, [encoding(utf8)]),
                       format(Out, "homekb-store 2~nsnapshot ~w~njournal ~w~n", [Snap, Journal]),
                       close(Out)),
    private_file(Tmp),
    fsync_file(Tmp),
    rename_file(Tmp, Current),
    fsync_file(Dir).

journal_name(Gen, Name) :- format(atom(Name), 'journal-~d.log', [Gen]).
snapshot_name(Gen, Name) :- format(atom(Name), 'snapshot-~d.db', [Gen]).

new_journal(File) :-
    setup_call_cleanup(open(File, write, Out, [encoding(utf8)]),
                       format(Out, "homekb-journal 1~n", []),
                       close(Out)),
    private_file(File),
    fsync_file(File).

%   Files of an earlier generation or of a compaction that a crash interrupted.
remove_strays(Dir, Snap, Journal) :-
    directory_files(Dir, Entries),
    forall(( member(E, Entries),
             E \== Snap, E \== Journal,
             stray_name(E) ),
           ( directory_file_path(Dir, E, F), catch(delete_file(F), _, true) )).

stray_name(E) :- atom_concat('snapshot-', _, E).
stray_name(E) :- atom_concat('journal-', _, E), \+ sub_atom(E, _, _, 0, '.damaged').
stray_name('CURRENT.tmp').

private_file(File) :- catch(chmod(File, 0o600), _, true).

		 /*******************************
		 *        RDF_PERSISTENCY       *
		 *******************************/

%   A directory written by library(semweb/rdf_persistency) (homekb before the
%   journal): restore it with that library, then write it as generation 1.
legacy_store(Dir) :-
    directory_file_path(Dir, 'prefixes.db', P),
    exists_file(P).

migrate(Dir, Snap, Journal, 1) :-
    use_module(library(semweb/rdf_persistency)),
    rdf_persistency:rdf_attach_db(Dir, [silent(true), access(read_only)]),
    rdf_persistency:rdf_detach_db,
    snapshot_name(1, Snap), journal_name(1, Journal),
    directory_file_path(Dir, Snap, SnapFile),
    save_snapshot(SnapFile),
    directory_file_path(Dir, Journal, JFile),
    new_journal(JFile),
    write_current(Dir, Snap, Journal),
    directory_file_path(Dir, 'legacy-store', Legacy),
    make_directory_path(Legacy),
    directory_files(Dir, Entries),
    forall(( member(E, Entries), legacy_entry(Dir, E) ),
           ( directory_file_path(Dir, E, From), directory_file_path(Legacy, E, To),
             catch(rename_file(From, To), _, true) )),
    rdf_reset_db,
    rdf_load_db(SnapFile).

legacy_entry(_, 'prefixes.db').          % not `lock`: the caller holds its flock
legacy_entry(Dir, E) :-
    atom_length(E, 2),
    directory_file_path(Dir, E, P),
    exists_directory(P).

		 /*******************************
		 *           REPLAY             *
		 *******************************/

%   replay(+File, -Outcome): apply every whole record; ok, torn(At, Bytes)
%   (cut back to At) or damaged(At, Why).
replay(File, Outcome) :-
    size_file(File, Size),
    setup_call_cleanup(
        open(File, read, In, [encoding(utf8)]),
        ( read_line_to_string(In, Header),
          (   Header == "homekb-journal 1" -> true
          ;   Header == end_of_file -> true          % created, header never written
          ;   throw(homekb_error(failed_precondition, store_format(File)))
          ),
          replay_records(In, Size, Outcome0)
        ),
        close(In)),
    (   Header == end_of_file
    ->  new_journal(File), Outcome = ok
    ;   Outcome0 = torn(At, Bytes)
    ->  truncate_file(File, At), Outcome = torn(At, Bytes)
    ;   Outcome = Outcome0
    ).

replay_records(In, Size, Outcome) :-
    byte_count(In, At),
    read_record(In, Size, R),
    (   R == end_of_file
    ->  Outcome = ok
    ;   R = record(Ops)
    ->  apply_ops(Ops),
        replay_records(In, Size, Outcome)
    ;   R = torn
    ->  Bytes is Size - At, Outcome = torn(At, Bytes)
    ;   R = damaged(Why),
        Outcome = damaged(At, Why)
    ).

%   read_record(+In, +Size, -R): end_of_file, record(Ops), torn (the file
%   ends inside the record: a crash while it was written) or damaged(Why).
read_record(In, Size, R) :-
    read_line_to_string(In, Line),
    (   Line == end_of_file
    ->  R = end_of_file
    ;   (   at_end_of_stream(In)                 % a header with no payload: cut
        ->  R = torn
        ;   record_header(Line, Chars, Hash)
        ->  read_string(In, Chars, Payload),
            byte_count(In, End),
            (   string_length(Payload, Chars),
                End =< Size
            ->  (   sha_hex(Payload, Hash),
                    catch(term_string(T, Payload, [double_quotes(string)]), _, fail),
                    T = r(Ops)
                ->  R = record(Ops)
                ;   at_end_of_stream(In)
                ->  R = torn
                ;   R = damaged("checksum mismatch")
                )
            ;   R = torn
            )
        ;   at_end_of_stream(In)
        ->  R = torn
        ;   R = damaged("not a record header")
        )
    ).

record_header(Line, Chars, Hash) :-
    string_concat("#", Rest, Line),
    split_string(Rest, " ", "", [CS, Hash]),
    number_string(Chars, CS),
    integer(Chars), Chars > 0.

sha_hex(Text, Hex) :-
    sha_hash(Text, H, [algorithm(sha1), encoding(utf8)]),
    hash_atom(H, A),
    atom_string(A, Hex).

truncate_file(File, At) :-
    setup_call_cleanup(open(File, update, S, [type(binary)]),
                       ( seek(S, At, bof, _), set_end_of_stream(S) ),
                       close(S)),
    fsync_file(File).

%!  apply_ops(+Ops) is det.
%
%   Carry out one record's changes (in the caller's transaction, if any).
apply_ops(Ops) :- maplist(apply_op, Ops).

apply_op(a(S, P, O, G)) :- rdf_assert(S, P, O, G).
apply_op(d(S, P, O, G)) :- rdf_retractall(S, P, O, G).
apply_op(u(G))          :- rdf_unload_graph(G).

		 /*******************************
		 *           APPEND             *
		 *******************************/

%!  journal_append(+Ops) is det.
%
%   Write Ops as one record. Without an open journal (tests that load
%   fixtures, no data directory) nothing is written. On an I/O error the
%   file is cut back to its previous length and homekb_error(unavailable,
%   io(...)) is thrown, so the caller's transaction rolls back.
journal_append(_) :-
    \+ state(_, _, _, _, _), !.
journal_append(_) :-
    state(_, _, _, _, read_only(Why)), !,
    throw(homekb_error(failed_precondition, read_only(Why))).
journal_append(Ops) :-
    state(Dir, Gen, File, Out, Mode),
    with_output_to(string(Payload),
                   ( write_canonical(r(Ops)), write('.\n') )),
    string_length(Payload, Chars),
    sha_hex(Payload, Hash),
    size_file(File, Before),
    catch(( format(Out, "#~d ~w~n~s", [Chars, Hash, Payload]),
            flush_output(Out)
          ),
          E,
          io_failed(Dir, Gen, File, Out, Mode, Before, E)),
    (   sync_mode(self) -> fsync_file(File)
    ;   retractall(appended(_)), assertz(appended(File))
    ).

%   The write did not reach the file whole: drop what did, reopen, report.
io_failed(Dir, Gen, File, Out, Mode, Before, E) :-
    catch(close(Out, [force(true)]), _, true),
    catch(truncate_file(File, Before), _, true),
    retract(state(Dir, Gen, File, Out, Mode)),
    catch(open(File, append, Out2, [encoding(utf8), buffer(full)]), _, Out2 = closed),
    assertz(state(Dir, Gen, File, Out2, Mode)),
    io_message(E, Msg),
    throw(homekb_error(unavailable, io(File, Msg))).

io_message(error(io_error(_, _), context(_, Msg)), Msg) :- nonvar(Msg), !.
io_message(error(resource_error(R), _), Msg) :- !, format(string(Msg), "~w", [R]).
io_message(E, Msg) :- format(string(Msg), "~q", [E]).

%!  fsync_file(+Path) is det.
%
%   fsync Path (a file or a directory) with coreutils `sync FILE`; plain
%   SWI-Prolog has no fsync.
fsync_file(Path) :-
    catch(process_create(path(sync), [file(Path)], [process(Pid)]), E,
          throw(homekb_error(unavailable, io(Path, E)))),
    process_wait(Pid, Status),
    (   Status == exit(0) -> true
    ;   throw(homekb_error(unavailable, io(Path, "fsync failed")))
    ).

		 /*******************************
		 *       CLOSE, COMPACT         *
		 *******************************/

%!  journal_close is det.
journal_close :-
    (   retract(state(_, _, _, Out, _))
    ->  catch(close(Out), _, true)
    ;   true
    ).

%!  journal_compact is det.
%
%   Fold the journal into a new snapshot (see the module header for why a
%   crash at any point is safe). Does nothing on a read-only store.
journal_compact :-
    state(Dir, Gen, File, Out, read_write), !,
    Gen1 is Gen + 1,
    snapshot_name(Gen1, Snap), journal_name(Gen1, Journal),
    directory_file_path(Dir, Snap, SnapFile),
    directory_file_path(Dir, Journal, JFile),
    save_snapshot(SnapFile),
    new_journal(JFile),
    write_current(Dir, Snap, Journal),
    close(Out),
    retract(state(Dir, Gen, File, Out, read_write)),
    open(JFile, append, Out1, [encoding(utf8), buffer(full)]),
    assertz(state(Dir, Gen1, JFile, Out1, read_write)),
    remove_strays(Dir, Snap, Journal).
journal_compact.

save_snapshot(File) :-
    atom_concat(File, '.tmp', Tmp),
    rdf_save_db(Tmp),
    private_file(Tmp),
    fsync_file(Tmp),
    rename_file(Tmp, File).

%!  journal_truncate_damage(-Report) is det.
%
%   For a store opened read-only because of a damaged record: copy the
%   journal aside (journal-N.log.damaged), cut it back to the last whole
%   record before the damage, and open for writing. Report says what.
journal_truncate_damage(Report) :-
    (   state(Dir, Gen, File, Out, read_only(_))
    ->  true
    ;   throw(homekb_error(failed_precondition, not_damaged))
    ),
    atom_concat(File, '.damaged', Aside),
    copy_file(File, Aside),
    size_file(File, Size),
    setup_call_cleanup(open(File, read, In, [encoding(utf8)]),
                       ( read_line_to_string(In, _), good_prefix(In, Size, At) ),
                       close(In)),
    catch(close(Out), _, true),
    truncate_file(File, At),
    retract(state(Dir, Gen, File, Out, _)),
    open(File, append, Out1, [encoding(utf8), buffer(full)]),
    assertz(state(Dir, Gen, File, Out1, read_write)),
    retractall(damaged_record),
    Dropped is Size - At,
    file_base_name(Aside, AsideBase),
    format(string(Report), "cut the journal back to byte ~D (~D damaged bytes set aside in ~w)",
           [At, Dropped, AsideBase]).

good_prefix(In, Size, At) :-
    byte_count(In, Here),
    read_record(In, Size, R),
    (   R = record(_) -> good_prefix(In, Size, At) ; At = Here ).
