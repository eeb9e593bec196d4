:- use_module(kb_journal).
:- use_module(kb_store).
:- use_module(library(semweb/rdf_db)).
:- use_module(library(filesex)).
:- use_module(library(readutil)).

/** <test> kb_journal: records that are whole or absent after a crash

Each test works in a fresh directory and closes the store after. A crash is
made by cutting the journal file at a byte, as `kill -9` during a write leaves
it; damage by changing a byte inside a record that others follow.
*/

:- begin_tests(kb_journal).

fresh_dir(Dir) :-
    tmp_file(kbjournal, Dir),
    make_directory_path(Dir).

done(Dir) :-
    kb_close,
    catch(delete_directory_and_contents(Dir), _, true).

journal_of(Dir, File) :-
    directory_files(Dir, Es),
    member(E, Es), atom_concat('journal-', _, E), file_name_extension(_, log, E), !,
    directory_file_path(Dir, E, File).

write_n(N) :-
    forall(between(1, N, I),
           ( format(atom(S), 'urn:s~d', [I]),
             kb_write([a(S, 'urn:p', literal(I), g)]) )).

cut_file(File, At) :-
    setup_call_cleanup(open(File, update, S, [type(binary)]),
                       ( seek(S, At, bof, _), set_end_of_stream(S) ),
                       close(S)).

%   Every cut inside the last record drops it, and only it.
test(torn_tail_at_every_byte_dropped, [cleanup(done(Dir))]) :-
    fresh_dir(Dir),
    kb_open(Dir), write_n(2), journal_of(Dir, J), size_file(J, Mid),
    kb_write([a('urn:last', 'urn:p', literal('the last write'), g)]),
    size_file(J, End), kb_close,
    tmp_file(kbjcopy, Copy), copy_file(J, Copy),
    Last is End - 1,
    forall(between(Mid, Last, At),
           ( copy_file(Copy, J), cut_file(J, At),
             kb_open(Dir, Report), rdf_statistics(triples(N)),
             assertion(N == 2),
             get_dict(notes, Report, Notes), get_dict(read_only, Report, RO),
             (   At > Mid
             ->  Notes = [Note], assertion(sub_string(Note, _, _, _, "dropped an incomplete"))
             ;   true
             ),
             assertion(RO == false),
             size_file(J, Size), assertion(Size == Mid),
             kb_close )),
    delete_file(Copy).

test(write_after_torn_tail_is_kept, [cleanup(done(Dir))]) :-
    fresh_dir(Dir),
    kb_open(Dir), write_n(1), journal_of(Dir, J), size_file(J, S1),
    kb_write([a('urn:torn', 'urn:p', literal(x), g)]), kb_close,
    At is S1 + 5, cut_file(J, At),
    kb_open(Dir, _), kb_write([a('urn:after', 'urn:p', literal(x), g)]), kb_close,
    kb_open(Dir, R), assertion(R.notes == []),
    assertion(rdf('urn:after', 'urn:p', literal(x))),
    assertion(\+ rdf('urn:torn', _, _)),
    assertion(rdf('urn:s1', 'urn:p', _)).

%   A changed byte with records after it is damage, not a crash: read-only,
%   and repair keeps what came before it.
test(damaged_record_opens_read_only_then_repair, [cleanup(done(Dir))]) :-
    fresh_dir(Dir),
    kb_open(Dir), write_n(1), journal_of(Dir, J), size_file(J, S1),
    kb_write([a('urn:hit', 'urn:p', literal(x), g)]),
    kb_write([a('urn:later', 'urn:p', literal(x), g)]), kb_close,
    flip_byte(J, S1 + 60),
    kb_open(Dir, R),
    assertion(R.read_only == true),
    assertion(sub_string(R.damage, _, _, _, "damaged at byte")),
    catch(kb_write([a('urn:x', 'urn:p', literal(x), g)]), E, true),
    assertion(E = homekb_error(failed_precondition, read_only(_))),
    kb_repair(Rep),
    Rep.notes = [Cut], assertion(sub_string(Cut, _, _, _, "cut the journal back")),
    kb_write([a('urn:x', 'urn:p', literal(x), g)]),
    kb_close,
    kb_open(Dir, R2), assertion(R2.read_only == false),
    assertion(rdf('urn:s1', 'urn:p', _)), assertion(rdf('urn:x', 'urn:p', _)),
    atom_concat(J, '.damaged', Aside), assertion(exists_file(Aside)).

flip_byte(File, At0) :-
    At is At0,
    setup_call_cleanup(open(File, update, S, [type(binary)]),
                       ( seek(S, At, bof, _), put_byte(S, 0'Z) ),
                       close(S)).

test(compaction_keeps_everything, [cleanup(done(Dir))]) :-
    fresh_dir(Dir),
    kb_open(Dir), write_n(5), kb_drop_graph(nothing), kb_compact,
    kb_write([a('urn:s6', 'urn:p', literal(6), g)]), kb_close,
    directory_files(Dir, Es0), exclude([E]>>memberchk(E, ['.', '..']), Es0, Es1), msort(Es1, Es),
    assertion(Es == ['CURRENT', 'journal-1.log', 'snapshot-1.db']),
    kb_open(Dir, _), rdf_statistics(triples(N)), assertion(N == 6).

test(interrupted_compaction_leftovers_removed, [cleanup(done(Dir))]) :-
    fresh_dir(Dir),
    kb_open(Dir), write_n(2), kb_close,
    directory_file_path(Dir, 'snapshot-1.db.tmp', T1), write_junk(T1),
    directory_file_path(Dir, 'journal-1.log', T2), write_junk(T2),
    directory_file_path(Dir, 'CURRENT.tmp', T3), write_junk(T3),
    kb_open(Dir, _), rdf_statistics(triples(N)), assertion(N == 2),
    assertion(\+ exists_file(T1)), assertion(\+ exists_file(T2)), assertion(\+ exists_file(T3)).

write_junk(F) :- setup_call_cleanup(open(F, write, S), write(S, junk), close(S)).

%   Graph names are inside the records: a name no file system could hold is kept.
test(long_graph_name_kept, [cleanup(done(Dir))]) :-
    fresh_dir(Dir),
    length(Cs, 5000), maplist(=(0'g), Cs), atom_codes(G0, Cs), atom_concat('urn:', G0, G),
    kb_open(Dir), kb_write([a('urn:s', 'urn:p', literal(x), G)]), kb_close,
    kb_open(Dir, _), assertion(rdf('urn:s', 'urn:p', literal(x), G)).

%   Every character, control characters and the last code point included.
test(unicode_and_control_literals_kept, [cleanup(done(Dir))]) :-
    fresh_dir(Dir),
    numlist(1, 31, Ctl), atom_codes(CtlA, Ctl),
    atom_codes(Top, [0x10FFFF, 0x1F600, 0'", 0'\\, 0'\n]),
    Lits = [literal(CtlA), literal(Top), literal(lang(en, 'caf\u00e9')),
            literal(type('http://www.w3.org/2001/XMLSchema#boolean', true)),
            literal('true'), literal('null')],
    kb_open(Dir),
    forall(nth1(I, Lits, L), ( format(atom(S), 'urn:u~d', [I]), kb_write([a(S, 'urn:p', L, g)]) )),
    kb_close,
    kb_open(Dir, _),
    forall(nth1(I, Lits, L), ( format(atom(S), 'urn:u~d', [I]), assertion(rdf(S, 'urn:p', L)) )).

test(files_are_private, [cleanup(done(Dir))]) :-
    fresh_dir(Dir),
    kb_open(Dir), write_n(1), kb_compact, kb_close,
    directory_files(Dir, Es),
    forall(( member(E, Es), \+ memberchk(E, ['.', '..']) ),
           ( directory_file_path(Dir, E, F), file_mode(F, M), assertion(M =:= 0o600) )).

file_mode(F, M) :-
    process_create(path(stat), ['-c', '%a', file(F)], [stdout(pipe(Out))]),
    read_line_to_string(Out, S), close(Out),
    atom_concat('0o', S, A), atom_number(A, M).

%   A store written by library(semweb/rdf_persistency) (homekb before the journal)
%   is converted on open.
test(legacy_store_converted, [cleanup(done(Dir))]) :-
    fresh_dir(Dir),
    thread_create(legacy_write(Dir), T, []), thread_join(T, true),
    kb_open(Dir, R),
    R.notes = [Note], assertion(sub_string(Note, _, _, _, "converted")),
    assertion(rdf('urn:old', 'urn:p', literal(kept), old)),
    kb_close,
    kb_open(Dir, R2), assertion(R2.notes == []),
    assertion(rdf('urn:old', 'urn:p', literal(kept), old)).

legacy_write(Dir) :-
    use_module(library(semweb/rdf_persistency)),
    rdf_persistency:rdf_attach_db(Dir, [silent(true)]),
    rdf_assert('urn:old', 'urn:p', literal(kept), old),
    rdf_persistency:rdf_detach_db,
    rdf_reset_db.

:- end_tests(kb_journal).
