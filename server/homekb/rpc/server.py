"""``homekb serve``: the gRPC server — Knowledge, Command and Learn services, health, reflection.

The server opens one KnowledgeBase for its lifetime (one SWI-Prolog per process)
and serves it to many clients at once: queries and writes are serialized by the
engine's one thread, dialogs run each in a thread of their own. It listens on
loopback unless told otherwise: another address needs ``--allow-remote`` and a
token, and should have TLS. SIGTERM (or Ctrl-C) stops it gracefully: health goes
NOT_SERVING, open dialogs and learns end UNAVAILABLE, calls in flight get ``--grace``
seconds, then the KB is closed (every acknowledged write is already journaled).

grpc and the services are imported only when a server starts (``HomekbServer``): the
``homekb`` CLI imports this module for every command (``homekb serve``'s defaults), and
the other commands start faster without them. The options are parsed in ``homekb.cli.serve``.
"""

from __future__ import annotations

import argparse
import gc
import ipaddress
import logging
import os
import re
import signal
import socket
import sys
import threading
from concurrent import futures
from dataclasses import dataclass
from pathlib import Path

from homekb.api.vocab import TOKEN_ENV
from homekb.kb.answer_cache import CachingEngine, ResponseMemo
from homekb.kb.engine import get_engine
from homekb.kb.knowledge import KnowledgeBase
from homekb.paths import default_data_dir

DEFAULT_LISTEN = "127.0.0.1:50051"


class ServeError(ValueError):
    """Options that cannot work together, said before anything starts."""


@dataclass(frozen=True)
class ServeOptions:
    """Everything the server needs, checked."""

    host: str
    port: int
    tls: tuple[bytes, bytes] | None
    token: str | None
    max_dialogs: int
    answer_timeout: float
    workers: int
    grace: float
    answer_cache: bool

    @property
    def address(self) -> str:
        return f"[{self.host}]:{self.port}" if ":" in self.host else f"{self.host}:{self.port}"


def split_address(listen: str) -> tuple[str, int]:
    """``host:port`` or ``[v6]:port`` into its parts."""
    host, sep, port = listen.rpartition(":")
    if not sep or not host or not port.isdigit() or int(port) > 65535:
        raise ServeError(f"--listen {listen!r}: expected HOST:PORT, e.g. {DEFAULT_LISTEN}")
    return host.strip("[]"), int(port)


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def options_from(args: argparse.Namespace) -> ServeOptions:
    host, port = split_address(args.listen)
    token = None
    if args.token_file is not None:
        try:
            mode = args.token_file.stat().st_mode
            if mode & 0o044:
                raise ServeError(f"--token-file: {args.token_file} can be read by other users (mode "
                                 f"{mode & 0o777:o}); make it private first: chmod 600 {args.token_file}")
            token = args.token_file.read_text(encoding="utf-8").strip()
        except OSError as exc:
            raise ServeError(f"--token-file: cannot read {args.token_file}: {exc.strerror}") from None
        if not token:
            raise ServeError(f"--token-file: {args.token_file} is empty")
    elif os.environ.get(TOKEN_ENV, "").strip():
        token = os.environ[TOKEN_ENV].strip()
    if not is_loopback(host):
        if not args.allow_remote:
            raise ServeError(f"{host} is not a loopback address: to listen where other machines can "
                             "reach the KB, add --allow-remote, a token (--token-file or "
                             f"${TOKEN_ENV}) and TLS (--tls-cert, --tls-key)")
        if token is None:
            raise ServeError("--allow-remote needs a token (--token-file or $HOMEKB_TOKEN): "
                             "anyone who reaches the port could change the KB")
    if (args.tls_cert is None) != (args.tls_key is None):
        raise ServeError("TLS needs both --tls-cert and --tls-key")
    tls = None
    if args.tls_cert is not None:
        try:
            tls = (args.tls_key.read_bytes(), args.tls_cert.read_bytes())
        except OSError as exc:
            raise ServeError(f"cannot read {exc.filename}: {exc.strerror}") from None
    for name, value in (("--max-dialogs", args.max_dialogs), ("--workers", args.workers)):
        if value < 1:
            raise ServeError(f"{name} must be at least 1")
    if args.answer_timeout <= 0 or args.grace < 0:
        raise ServeError("--answer-timeout must be positive and --grace not negative")
    return ServeOptions(host=host, port=port, tls=tls, token=token, max_dialogs=args.max_dialogs,
                        answer_timeout=args.answer_timeout, workers=args.workers, grace=args.grace,
                        answer_cache=not args.no_answer_cache)


_LOCK_HOLDER = re.compile(r"pid\((\d+)\)\s*,\s*host\(([^)]*)\)")


def data_dir_holder(data_dir: Path) -> int | None:
    """The live process on this host that holds the data directory's store lock, if any.

    SWI-Prolog's rdf_persistency opens a directory that another live process holds in
    read-only mode, with only a warning, and every later change is lost: fine for a
    command that reads, not for a server that acknowledges writes. So the server looks
    first (the lock file rdf_persistency writes: ``locked([time(T),pid(P),host(H)])``); a
    lock left by a process that died is no obstacle (rdf_persistency takes it over)."""
    try:
        text = (data_dir / "lock").read_text(encoding="utf-8", errors="replace")
    except OSError:
        return None
    m = _LOCK_HOLDER.search(text)
    if m is None or m.group(2).strip("'") != socket.gethostname():
        return None
    pid = int(m.group(1))
    if pid == os.getpid():
        return None
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return None
    except PermissionError:
        return pid
    return pid


class HomekbServer:
    """A started gRPC server over an open KnowledgeBase; ``stop()`` shuts it down gracefully."""

    def __init__(self, kb: KnowledgeBase, options: ServeOptions,
                 answer_cache: CachingEngine | None = None) -> None:
        """``answer_cache``: the CachingEngine that ``kb`` was opened with, if any; repeated
        reads are then answered from a ResponseMemo tied to it."""
        # Here, not at the top: see the module's docstring (grpc only when serving).
        import grpc
        from grpc_health.v1 import health, health_pb2, health_pb2_grpc
        from grpc_reflection.v1alpha import reflection

        from homekb.rpc.auth import BearerTokenInterceptor
        from homekb.rpc.handlers import Limits, generic_handler
        from homekb.rpc.service_command import CommandService
        from homekb.rpc.service_knowledge import KnowledgeService
        from homekb.rpc.service_learn import LearnService
        from homekb.v1 import command_pb2, knowledge_pb2, learn_pb2

        self.options = options
        self.limits = Limits(max_dialogs=options.max_dialogs, answer_timeout_s=options.answer_timeout)
        self.knowledge = KnowledgeService(kb, self.limits)
        self.command = CommandService(kb, self.limits)
        self.learn = LearnService(kb, self.limits)
        interceptors = [BearerTokenInterceptor(options.token)] if options.token else []
        self._server = grpc.server(
            futures.ThreadPoolExecutor(max_workers=options.max_dialogs + self.limits.max_learns
                                       + options.workers,
                                       thread_name_prefix="homekb-rpc"),
            interceptors=interceptors,
            options=[("grpc.max_receive_message_length", self.limits.max_message_bytes),
                     ("grpc.max_send_message_length", 64 * 1024 * 1024),
                     ("grpc.so_reuseport", 0)])
        services = [knowledge_pb2.DESCRIPTOR.services_by_name["Knowledge"],
                    command_pb2.DESCRIPTOR.services_by_name["Command"],
                    learn_pb2.DESCRIPTOR.services_by_name["Learn"]]
        memo = ResponseMemo(answer_cache) if answer_cache is not None else None
        self._server.add_generic_rpc_handlers((
            generic_handler(services[0], self.knowledge, memo=memo, read_only=self.knowledge.READ_ONLY),
            generic_handler(services[1], self.command, memo=memo, read_only=self.command.READ_ONLY),
            generic_handler(services[2], self.learn)))
        self._health = health.HealthServicer(experimental_non_blocking=True,
                                             experimental_thread_pool=futures.ThreadPoolExecutor(1))
        health_pb2_grpc.add_HealthServicer_to_server(self._health, self._server)
        names = [s.full_name for s in services]
        reflection.enable_server_reflection(names + [health.SERVICE_NAME, reflection.SERVICE_NAME],
                                            self._server)
        address = options.address
        try:
            if options.tls is not None:
                port = self._server.add_secure_port(address, grpc.ssl_server_credentials([options.tls]))
            else:
                port = self._server.add_insecure_port(address)
        except RuntimeError as exc:
            raise ServeError(f"cannot listen on {address}: {exc} (is the port in use?)") from None
        if not port:
            raise ServeError(f"cannot listen on {address} (is the port in use?)")
        self.port = port
        self._server.start()
        for name in [""] + names:
            self._health.set(name, health_pb2.HealthCheckResponse.SERVING)

    @property
    def address(self) -> str:
        host = self.options.host
        return f"[{host}]:{self.port}" if ":" in host else f"{host}:{self.port}"

    def stop(self) -> None:
        """NOT_SERVING, end the dialogs UNAVAILABLE, let calls finish within the grace, stop."""
        self._health.enter_graceful_shutdown()
        self.command.shutdown()
        self.learn.shutdown()
        self._server.stop(self.options.grace).wait()


def serve(args: argparse.Namespace) -> int:
    """Run the server until SIGTERM or SIGINT; exit status 0 after a graceful stop."""
    try:
        options = options_from(args)
    except ServeError as exc:
        print(f"homekb serve: {exc}", file=sys.stderr)
        return 2
    logging.basicConfig(level=logging.WARNING, format="homekb serve: %(levelname)s %(message)s")
    data_dir = args.data_dir if args.data_dir is not None else default_data_dir()
    holder = data_dir_holder(Path(data_dir))
    if holder is not None:
        print(f"homekb serve: the data directory {data_dir} is in use by process {holder} (another "
              "homekb server or command): stop it first, or serve another --data-dir; a second "
              "process could not keep its writes", file=sys.stderr)
        return 1
    engine = None
    if options.answer_cache:
        engine = CachingEngine(get_engine())
    kb = KnowledgeBase(data_dir, world=args.world, engine=engine).open()
    gc.freeze()  # what startup made (grammars, the KB's tables) is never collected: no long pauses
    try:
        try:
            server = HomekbServer(kb, options, answer_cache=engine)
        except ServeError as exc:
            print(f"homekb serve: {exc}", file=sys.stderr)
            return 1
        stop = threading.Event()
        for sig in (signal.SIGTERM, signal.SIGINT):
            signal.signal(sig, lambda *_: stop.set())
        security = ", ".join(["TLS" if options.tls else "no TLS",
                              "token required" if options.token else "no token"])
        print(f"homekb serve: listening on {server.address} ({security}; data {kb.data_dir})",
              flush=True)
        while not stop.wait(0.5):
            pass
        print("homekb serve: stopping", flush=True)
        server.stop()
    finally:
        kb.close()
    print("homekb serve: stopped; the KB is closed", flush=True)
    return 0
