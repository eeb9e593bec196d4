"""``homekb serve``: the options of the gRPC server; the server itself is ``homekb.rpc.server``."""

from __future__ import annotations

from pathlib import Path

from homekb.cli.common import Subparsers, add_common
from homekb.rpc.server import DEFAULT_LISTEN, TOKEN_ENV, serve


def add_serve(sub: Subparsers) -> None:
    p = sub.add_parser("serve", help="run the gRPC server (Knowledge and Command services)",
                       description="Serve the KB over gRPC on 127.0.0.1 (health checking and "
                                   "reflection included); SIGTERM stops it gracefully.")
    p.add_argument("--listen", default=DEFAULT_LISTEN, metavar="HOST:PORT",
                   help=f"address to listen on (default {DEFAULT_LISTEN}; port 0 picks a free one "
                        "and prints it)")
    p.add_argument("--allow-remote", action="store_true",
                   help="allow an address other than loopback (needs a token; use TLS)")
    p.add_argument("--tls-cert", type=Path, metavar="PEM", help="TLS certificate chain")
    p.add_argument("--tls-key", type=Path, metavar="PEM", help="TLS private key")
    p.add_argument("--token-file", type=Path, metavar="FILE",
                   help=f"require 'authorization: Bearer <token>' with the token in FILE "
                        f"(or set ${TOKEN_ENV})")
    p.add_argument("--max-dialogs", type=int, default=32, metavar="N",
                   help="dialogs open at once; more are refused RESOURCE_EXHAUSTED (default 32)")
    p.add_argument("--answer-timeout", type=float, default=300.0, metavar="SECONDS",
                   help="how long a dialog waits for the client's next message (default 300)")
    p.add_argument("--workers", type=int, default=16, metavar="N",
                   help="threads for calls other than dialogs (default 16)")
    p.add_argument("--grace", type=float, default=5.0, metavar="SECONDS",
                   help="on SIGTERM, how long calls in flight may take to finish (default 5)")
    p.add_argument("--no-answer-cache", action="store_true",
                   help="ask the reasoner every time (by default answers to identical reads are "
                        "kept until the next write)")
    add_common(p)
    p.set_defaults(handler=serve)
