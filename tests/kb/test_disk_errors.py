"""A full disk or a file-size limit fails the write with a clear error and loses nothing.

SQLite-style I/O error injection with real kernel errors: the data directory on a small
tmpfs (ENOSPC; where this machine lets the test mount one), and a file-size limit
(RLIMIT_FSIZE, EFBIG) that works everywhere. A writer process writes until the disk
refuses; every write it was told succeeded must be there after the store is reopened,
every refused one absent, and the store must open.
"""

from __future__ import annotations

import json
import resource
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from homekb.knowledge import KnowledgeBase

WRITER = r"""
import json, sys
from homekb.api.types import LiteralValue
from homekb.knowledge import KnowledgeBase
HW = "https://w3id.org/homekb/world#"
with KnowledgeBase(sys.argv[1]) as kb:
    failures = 0
    for n in range(100000):
        facts = [(f"{HW}w{n}_{i}", "https://w3id.org/homekb/ontology#colour",
                            LiteralValue("x" * 2000)) for i in range(5)]
        try:
            kb.assert_triples(facts)
            print(json.dumps({"ack": n}), flush=True)
        except Exception as exc:
            print(json.dumps({"error": n, "kind": type(exc).__name__, "message": str(exc)}), flush=True)
            failures += 1
            if failures >= 3:
                break
"""


def _prepared_store(root: Path) -> Path:
    """A store with the thesis house in it, made on the ordinary disk."""
    data = root / "seed"
    with KnowledgeBase(data):
        pass
    return data


def _run_writer(data: Path, preexec=None) -> list[dict]:
    out = subprocess.run([sys.executable, "-c", WRITER, str(data)], capture_output=True, text=True,
                         timeout=600, preexec_fn=preexec)
    assert out.returncode == 0, out.stderr
    return [json.loads(line) for line in out.stdout.splitlines()]


def _limit_file_size(limit: int):
    def preexec() -> None:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # EFBIG instead of death, across exec
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return preexec


@pytest.fixture
def tmpfs(tmp_path):
    mount = tmp_path / "tmpfs"
    mount.mkdir()
    seed = _prepared_store(tmp_path)
    size = sum(f.stat().st_size for f in seed.rglob("*") if f.is_file())
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size + 300_000}", "tmpfs", str(mount)],
                          capture_output=True)
    if done.returncode != 0:
        pytest.skip(f"this machine does not let the test mount a tmpfs ({done.stderr.decode().strip()}); "
                    "the RLIMIT_FSIZE case injects the error instead")
    try:
        shutil.copytree(seed, mount / "data")
        yield mount / "data"
    finally:
        subprocess.run(["umount", str(mount)], check=False)


def _check(data: Path, events: list[dict]) -> None:
    acked = [e["ack"] for e in events if "ack" in e]
    errors = [e for e in events if "error" in e]
    assert acked and errors, f"the disk never filled, or nothing was written: {events[-3:]}"
    assert all(e["kind"] == "Unavailable" for e in errors), errors
    assert "could not write" in errors[0]["message"] and "the write was not made" in errors[0]["message"]
    with KnowledgeBase(data) as kb:
        rows = kb.query("triple(S, home:colour, V)", limit=100_000).rows
        present = {r[0].name.rsplit("_", 1)[0] for r in rows if r[0].name.startswith("w")}
        assert kb.store_report.read_only is False
    assert {f"w{n}" for n in acked} <= present, "an acknowledged write is gone"
    assert not {f"w{e['error']}" for e in errors} & present, "a refused write is there"


def test_enospc_on_a_full_tmpfs(tmpfs):
    _check(tmpfs, _run_writer(tmpfs))


def test_efbig_at_a_file_size_limit(tmp_path):
    data = _prepared_store(tmp_path)
    journal = max((p for p in data.glob("journal-*.log")), key=lambda p: p.stat().st_size)
    _check(data, _run_writer(data, _limit_file_size(journal.stat().st_size + 200_000)))
