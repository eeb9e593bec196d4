"""A real ``homekb serve`` in a subprocess, on 127.0.0.1 and a free port, for the service tests.

The server runs in a process of its own (one SWI-Prolog per process, and the test
process may hold a KB of its own). It is started with ``--listen 127.0.0.1:0`` and
prints the port the OS gave it, so no port is guessed and none is raced for.
"""

from __future__ import annotations

import os
import queue
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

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
