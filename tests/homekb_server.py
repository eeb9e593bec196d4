"""A real ``homekb serve`` in a subprocess, on 127.0.0.1 and a free port, for the service tests.

The server runs in a process of its own (one SWI-Prolog per process, and the test
process may hold a KB of its own). It is started with ``--listen 127.0.0.1:0`` and
prints the port the OS gave it, so no port is guessed and none is raced for.

The module is also a pytest plugin (``pytest_plugins`` in ``tests/conftest.py``), so
its fixtures are the one definition that the service tests of every folder share:
``serve`` starts servers for a test module and stops them at its end, ``server`` is
one such server on the thesis house, ``remote`` a client of it.
"""

from __future__ import annotations

import os
import queue
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from homekb.rpc.client import HomekbClient
from homekb.v1 import command_pb2 as cmd

REPO = Path(__file__).resolve().parents[1]
HOMEKB = REPO / ".venv" / "bin" / "homekb"
START_TIMEOUT = 120


def homekb_command() -> list[str]:
    return [str(HOMEKB)] if HOMEKB.exists() else [sys.executable, "-m", "homekb.cli"]


@dataclass
class ServerProcess:
    """A running server: its process, address, data directory and what it printed."""

    proc: subprocess.Popen
    address: str
    data_dir: Path
    lines: list[str] = field(default_factory=list)

    def client(self, **kw) -> HomekbClient:
        return HomekbClient(self.address, **kw)

    def terminate(self, timeout: float = 60) -> int:
        """SIGTERM, then wait for the exit status."""
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
        return self.proc.wait(timeout)

    def kill(self) -> None:
        """SIGKILL: no chance to flush or close anything."""
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait(30)

    def output(self) -> str:
        return "".join(self.lines)


def start_server(data_dir: Path, *extra: str, env: dict[str, str] | None = None,
                 listen: str = "127.0.0.1:0") -> ServerProcess:
    """Start ``homekb serve`` and wait until it listens; raises with its output if it exits."""
    command = homekb_command() + ["serve", "--listen", listen, "--data-dir", str(data_dir), *extra]
    base = {k: v for k, v in os.environ.items() if k not in ("HOMEKB_TOKEN", "HOMEKB_SERVER")}
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env=dict(base, **(env or {})), stdin=subprocess.DEVNULL)
    server = ServerProcess(proc, "", Path(data_dir))
    ready: queue.Queue = queue.Queue()

    def pump() -> None:  # keep reading, so the server never blocks on a full pipe
        for line in proc.stdout:
            server.lines.append(line)
            if "listening on " in line:
                ready.put(line.split("listening on ", 1)[1].split()[0])
        ready.put(None)

    threading.Thread(target=pump, daemon=True).start()
    try:
        address = ready.get(timeout=START_TIMEOUT)
    except queue.Empty:
        proc.kill()
        raise RuntimeError(f"homekb serve did not start in {START_TIMEOUT} s:\n{server.output()}")
    if address is None:
        proc.wait(30)
        raise RuntimeError(f"homekb serve exited with {proc.returncode}:\n{server.output()}")
    server.address = address
    return server


@pytest.fixture(scope="module")
def serve(request, tmp_path_factory) -> Iterator[Callable[..., ServerProcess]]:
    """``serve(*options, data_dir=None, env=None)`` starts a server for this test module (in a
    fresh data directory unless one is given). At the module's end each one still running gets
    SIGTERM and must exit 0; a server that does not is a teardown error, with its output."""
    started: list[ServerProcess] = []

    def start(*options: str, data_dir: Path | None = None, env: dict[str, str] | None = None) -> ServerProcess:
        if data_dir is None:
            data_dir = tmp_path_factory.mktemp(request.module.__name__.rsplit(".", 1)[-1])
        srv = start_server(data_dir, *options, env=env)
        started.append(srv)
        return srv

    yield start
    failures = []
    for srv in reversed(started):
        try:
            code = srv.terminate()
        except subprocess.TimeoutExpired:
            srv.kill()
            code = None
        if code != 0:
            failures.append(f"the server on {srv.address} exited with {code}:\n{srv.output()}")
    assert not failures, "\n".join(failures)


@pytest.fixture(scope="module")
def server(serve) -> ServerProcess:
    """One server on the thesis house, shared by the tests of a module."""
    return serve()


@pytest.fixture(scope="module")
def remote(server) -> Iterator[HomekbClient]:
    """A client of ``server``, open for the tests of a module."""
    with server.client() as client:
        yield client


class Stream:
    """A Converse call driven message by message, as another language's client would."""

    def __init__(self, stub, timeout=60):
        self._out: queue.Queue = queue.Queue()
        self.call = stub.Converse(iter(self._out.get, None), timeout=timeout)

    def send(self, **turn):
        self._out.put(cmd.ClientTurn(**turn))

    def say(self, text, policy=cmd.POLICY_UNSPECIFIED):
        self.send(say=cmd.Say(text=text, policy=policy))

    def answer(self, text=None):
        self.send(answer=cmd.Answer(text=text) if text is not None else cmd.Answer())

    def close(self):
        self._out.put(None)

    def next(self):
        return next(self.call)


def wait_until(predicate, what, limit=60):
    """Poll until ``predicate()`` holds (a bounded wait for an eventual state, not a timing)."""
    deadline = time.monotonic() + limit
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError(f"still not {what} after {limit} s")
        time.sleep(0.05)
