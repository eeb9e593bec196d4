"""Shared fixtures: a knowledge base on the thesis house in a fresh data directory.

One SWI-Prolog runs per process, so at most one KnowledgeBase is open at a time:
the shared ``house_kb`` is module-scoped, and tests that need their own store open
(and close) one with ``fresh_kb``.
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from homekb.kb.knowledge import KnowledgeBase

REPO = Path(__file__).resolve().parents[1]
HOMEKB = REPO / ".venv" / "bin" / "homekb"

# The machine's precomputed picture features (scripts/learning_cache.sh) make a first
# learning fast; the tests do not use them, so that they learn the same on a fresh
# machine as on one that built the pack. A test that wants the pack sets its own.
os.environ.setdefault("HOMEKB_FEATURE_PACKS", "off")

#: The real-server fixtures (``serve``, ``server``, ``remote``) that the service tests of
#: tests/rpc and tests/sim share, and the voice tests' (``speak``, ``house_kb``, ``listener``).
pytest_plugins = ["homekb_server", "voice_fixtures"]


def pytest_collection_modifyitems(config, items) -> None:
    """Under pytest-xdist (scripts/test.sh runs two workers, ``--dist loadgroup``), the
    tests that learn share one worker, so that the learning cache each worker keeps
    (``learning_cache``) is filled once, and so do the voice tests; other tests go module
    by module."""
    for item in items:
        if "learning_cache" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.xdist_group("learning"))
        elif item.path.parent.name == "voice":
            # the voice modules in one worker, in the order a serial run has: two hearing
            # tests failed in a two-worker run at load 5 and in no other run (not explained)
            item.add_marker(pytest.mark.xdist_group("voice"))


@pytest.fixture(scope="module")
def house_kb(tmp_path_factory) -> Iterator[KnowledgeBase]:
    """The thesis house, opened once for a test module."""
    with KnowledgeBase(tmp_path_factory.mktemp("house")) as kb:
        yield kb


@pytest.fixture
def fresh_kb(tmp_path) -> Iterator[KnowledgeBase]:
    """The thesis house in a data directory of the test's own."""
    with KnowledgeBase(tmp_path / "data") as kb:
        yield kb


@pytest.fixture(scope="session")
def learning_cache(tmp_path_factory) -> Path:
    """One concept-learning cache (image features, rasters, caption index) for the whole
    run, so each image goes through the network once however many tests learn from it."""
    return tmp_path_factory.mktemp("learning-cache")


def run_homekb(*args: str, data_dir: Path, stdin: str | None = None,
               timeout: float = 120) -> subprocess.CompletedProcess:
    """Run the installed ``homekb`` command as a user would."""
    exe = str(HOMEKB) if HOMEKB.exists() else None
    cmd = [exe] if exe else [sys.executable, "-m", "homekb.cli"]
    env = dict(os.environ, HOMEKB_DATA=str(data_dir))
    return subprocess.run(cmd + list(args), capture_output=True, text=True, input=stdin,
                          timeout=timeout, env=env)
