"""The ``homekb`` command: the parser, the commands other packages add, the exit status.

Each subcommand group lives in a module of its own (``kb``, ``say``, ``learn``, ``serve``)
that adds its parsers and names each one's handler; the simulator's ``episode`` and
``demo`` come in through the ``homekb.cli`` entry points, so the core never imports it
and the command works without it. Errors a user can cause are printed as one clear
message (with the column for DL syntax errors) and give a non-zero exit status: 2 for
bad input, 1 for everything else.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable, Sequence
from importlib.metadata import entry_points

from homekb.api import errors
from homekb.cli import kb, learn, query, say, serve, world
from homekb.cli.common import EXIT_FAIL, EXIT_USAGE, Subparsers
from homekb.lang.manchester import DLSyntaxError

#: The entry-point group of the subcommands other packages add: each entry is a function
#: ``register(subparsers)`` that adds its parser and sets ``handler`` on it.
ENTRY_POINTS = "homekb.cli"


def added_commands() -> list[Callable[[Subparsers], None]]:
    """The installed ``homekb.cli`` entry points, loaded, by name.

    One that cannot be imported (the simulator without pybullet, say) is left out with a
    warning on stderr, so that the other commands still work."""
    found = []
    for ep in sorted(entry_points(group=ENTRY_POINTS), key=lambda e: e.name):
        try:
            found.append(ep.load())
        except ImportError as exc:
            print(f"homekb: the '{ep.name}' command is unavailable: {exc}", file=sys.stderr)
    return found


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="homekb",
        description="The knowledge brain of a home service robot: an OWL ontology of the home "
                    "with SWI-Prolog reasoning.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    kb.add_ask(sub)
    query.add_query(sub)
    query.add_tell(sub)
    kb.add_kb(sub)
    say.add_say(sub)
    say.add_parse(sub)
    kb.add_repl(sub)
    world.add_world(sub)
    for register in added_commands():
        register(sub)
    learn.add_parsers(sub)
    serve.add_serve(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """The command; its exit status. A closed stdout (``| head``) ends it quietly."""
    try:
        try:
            status = _main(argv)
        finally:  # also for argparse's --help and usage errors (SystemExit)
            sys.stdout.flush()  # a closed pipe shows here, not in the interpreter's exit
        return status
    except BrokenPipeError:
        return _stdout_closed()


def _main(argv: Sequence[str] | None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return EXIT_USAGE
    try:
        return args.handler(args)
    except DLSyntaxError as exc:
        print(exc, file=sys.stderr)
        return EXIT_USAGE
    except errors.InvalidArgument as exc:
        print(f"homekb: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except errors.KBError as exc:
        print(f"homekb: {exc}", file=sys.stderr)
        return EXIT_FAIL
    except ValueError as exc:  # world files: WorldError says file and path
        print(f"homekb: {exc}", file=sys.stderr)
        return EXIT_FAIL
    except KeyboardInterrupt:
        return 130


#: the exit status of a command whose reader went away (128 + SIGPIPE, as the shell's)
EXIT_PIPE = 128 + 13


def _stdout_closed() -> int:
    """``homekb say ... | head``: the reader closed the pipe, so nothing more is to be said.
    As the Python documentation's note on SIGPIPE says: point stdout at /dev/null, so the
    interpreter's own flush at exit does not fail again, and exit quietly."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
    return EXIT_PIPE


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
