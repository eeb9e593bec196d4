:- module(api_writer,
          [ writer_submit/2,        % +Id, +RequestJSON
            writer_next/3,          % -Id, -ResponseJSON, -Sync
            writer_stop/0
          ]).
/** <module> Writes on a Prolog thread of their own, so reads go on meanwhile

Python's engine thread hands every call that may change the store (a write,
an import, open, close, ...) to this thread, in order, and goes on answering
reads itself. rdf_db transactions are isolated: while a write is applied and
checked here, reads on the engine thread see the store as it was before it,
and after the commit as it is (kb_sync/0 drops their tabled answers then).
Tables are private to each thread, so the check here never disturbs the
readers' tables. Python collects the answers with writer_next/3.
*/

:- use_module(library(lists)).
:- use_module(library(http/json)).
:- use_module(homekb_api, [api/3]).

%!  writer_submit(+Id, +Request) is det.
%
%   Queue Request (JSON text, as api/3 takes it) for the writer thread.
writer_submit(Id, Request) :-
    ensure_writer,
    thread_send_message(homekb_writer, job(Id, Request)).

%!  writer_next(-Id, -Response, -Sync) is semidet.
%
%   One answer finished since the last call: the request's Id, its Response
%   and Sync as api/3 gives them. Fails when there is none; never waits.
writer_next(Id, Response, Sync) :-
    catch(thread_get_message(homekb_writer_done, done(Id, Response, Sync), [timeout(0)]), _, fail).

%!  writer_stop is det.
%
%   Let the writer finish what it was given, then end it.
writer_stop :-
    (   catch(thread_property(homekb_writer, status(running)), _, fail)
    ->  thread_send_message(homekb_writer, stop),
        thread_join(homekb_writer, _)
    ;   true
    ).

ensure_writer :-
    (   catch(thread_property(homekb_writer, status(running)), _, fail)
    ->  true
    ;   catch(message_queue_create(_, [alias(homekb_writer_done)]), _, true),
        catch(thread_join(homekb_writer, _), _, true),   % one that died: its alias is free again
        thread_create(serve, _, [alias(homekb_writer)])
    ).

serve :-
    thread_get_message(Job),
    (   Job == stop
    ->  true
    ;   Job = job(Id, Request),
        catch(api(Request, Response, Sync), E,       % api/3 answers every error itself
              ( term_string(E, Msg),
                with_output_to(string(Response),
                               json_write_dict(current_output, _{error: _{code: internal, message: Msg}},
                                               [width(0)])),
                Sync = none )),
        thread_send_message(homekb_writer_done, done(Id, Response, Sync)),
        serve
    ).
