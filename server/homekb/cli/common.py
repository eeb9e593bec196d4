"""What the ``homekb`` subcommands share: the KB and server options, opening either, output.

Every subcommand module builds its parsers with ``add_common`` (a local KB) and, where the
command can run against a server too, ``add_remote``; its handler opens what the options
name with ``open_kb`` or ``open_client`` and gets the same answers from either.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from homekb.api import errors
from homekb.api.questions import ScriptedUser, TerminalUser, User
from homekb.api.types import Entity
from homekb.api.vocab import SERVER_ENV, short_iri
from homekb.kb.knowledge import KnowledgeBase
from homekb.paths import DEFAULT_WORLD, default_data_dir

if TYPE_CHECKING:
    from homekb.rpc.client import HomekbClient

EXIT_OK, EXIT_FAIL, EXIT_USAGE = 0, 1, 2

#: A subcommand's handler: the parsed arguments in, the exit status out.
Handler = Callable[[argparse.Namespace], int]
#: ``add_subparsers()``'s result, to which each subcommand module adds its parsers.
Subparsers = argparse._SubParsersAction


def add_common(p: argparse.ArgumentParser) -> None:
    """--data-dir and --world: which local KB a command opens."""
    p.add_argument("--data-dir", type=Path, default=None, metavar="DIR",
                   help=f"the KB's data directory (default: $HOMEKB_DATA or {default_data_dir()})")
    p.add_argument("--world", type=Path, default=DEFAULT_WORLD, metavar="FILE",
                   help="the house world file to load (default: the built-in thesis house)")


def add_remote(p: argparse.ArgumentParser) -> None:
    """--server: run the command against a homekb server instead of a local KB."""
    p.add_argument("--server", default=os.environ.get(SERVER_ENV) or None, metavar="HOST:PORT",
                   help="ask a running homekb server (default: $HOMEKB_SERVER; none: a local KB)")
    p.add_argument("--tls-ca", type=Path, default=None, metavar="PEM",
                   help="with --server: use TLS, trusting the certificates in PEM")
    p.add_argument("--token-file", type=Path, default=None, metavar="FILE",
                   help="with --server: the bearer token (default: $HOMEKB_TOKEN)")


def shows_help(parser: argparse.ArgumentParser) -> Handler:
    """The handler of a command group given no action (``homekb kb``): its help, status 0."""
    def handler(args: argparse.Namespace) -> int:
        parser.print_help()
        return EXIT_OK
    return handler


def open_kb(args: argparse.Namespace) -> KnowledgeBase:
    """The local KB that --data-dir and --world name (not yet opened: use it in ``with``)."""
    return KnowledgeBase(args.data_dir, world=args.world)


def open_client(args: argparse.Namespace) -> HomekbClient:
    """A client of the server that --server names, with --tls-ca and --token-file read."""
    # gRPC and the wire messages load only for --server: local commands start without
    # them, about 0.2 s sooner (of under a second).
    from homekb.rpc.client import HomekbClient

    try:
        token = args.token_file.read_text(encoding="utf-8").strip() if args.token_file else None
        roots = args.tls_ca.read_bytes() if args.tls_ca else None
    except OSError as exc:
        raise errors.InvalidArgument(f"cannot read {exc.filename}: {exc.strerror}") from None
    return HomekbClient(args.server, token=token, root_certificates=roots)


def open_either(args: argparse.Namespace) -> KnowledgeBase | HomekbClient:
    """The server's client with --server, else the local KB: both answer the same calls."""
    return open_client(args) if args.server else open_kb(args)


def data_dir(args: argparse.Namespace) -> Path:
    """--data-dir, else $HOMEKB_DATA, else the default, for commands that open no KB."""
    return Path(args.data_dir) if args.data_dir is not None else default_data_dir()


def user_for(answers: Sequence[str], json_out: bool) -> User:
    """Who answers the robot's questions: the --answer texts in order, else the terminal.

    On the terminal the questions go to stdout, or to stderr when stdout carries JSON, and
    the answers come from stdin (a terminal or a pipe)."""
    if answers:
        return ScriptedUser(list(answers))
    return TerminalUser(sys.stdin, sys.stderr if json_out else sys.stdout)


def format_entities(entities: Sequence[Entity], indent: str = "  ") -> str:
    """One entity a line: its label, then its prefixed name."""
    if not entities:
        return f"{indent}(none)"
    width = max(len(e.label) for e in entities)
    return "\n".join(f"{indent}{e.label.ljust(width)}  {short_iri(e.iri)}" for e in entities)
