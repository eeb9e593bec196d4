"""What the voice tests share: espeak-ng audio of a sentence, and one listener per module
(its grammars are generated once for the thesis house). A plugin (``pytest_plugins`` in
tests/conftest.py), not a ``conftest.py`` of tests/voice: a second module named conftest
shadows the shared one (``from conftest import run_homekb`` in other folders)."""

from __future__ import annotations

import shutil
from collections.abc import Iterator

import pytest

from homekb.kb.knowledge import KnowledgeBase
from homekb.voice.audio import Audio, from_wav
from homekb.voice.conversation import Listener
from homekb.voice.speech import synthesize

def _need_espeak() -> None:
    if shutil.which("espeak-ng") is None:  # pragma: no cover - setup.sh installs it
        pytest.skip("espeak-ng is not installed (scripts/setup.sh installs it)")


def spoken(text: str, voice: str = "en-us", speed: int = 160) -> Audio:
    """``text`` as espeak-ng says it, as the recognizer hears it (16 kHz)."""
    return from_wav(synthesize(text, voice, speed), f"espeak-ng: {text}")


@pytest.fixture(scope="session")
def speak():
    """``spoken`` for tests: espeak-ng audio of a sentence."""
    _need_espeak()
    return spoken


@pytest.fixture(scope="module")
def house_kb(tmp_path_factory) -> Iterator[KnowledgeBase]:
    with KnowledgeBase(tmp_path_factory.mktemp("voice") / "data") as kb:
        yield kb


@pytest.fixture(scope="module")
def listener(house_kb) -> Listener:
    _need_espeak()
    return Listener(house_kb)
