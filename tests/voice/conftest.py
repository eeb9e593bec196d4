"""What the voice tests share: espeak-ng audio of a sentence, and one listener per module
(its grammars are generated once for the thesis house)."""

from __future__ import annotations

import shutil
from collections.abc import Iterator

import pytest

from homekb.kb.knowledge import KnowledgeBase
from homekb.voice.audio import Audio, from_wav
from homekb.voice.conversation import Listener
from homekb.voice.speech import synthesize

if shutil.which("espeak-ng") is None:  # pragma: no cover - setup.sh installs it
    pytest.skip("espeak-ng is not installed (scripts/setup.sh installs it)", allow_module_level=True)


def spoken(text: str, voice: str = "en-us", speed: int = 160) -> Audio:
    """``text`` as espeak-ng says it, as the recognizer hears it (16 kHz)."""
    return from_wav(synthesize(text, voice, speed), f"espeak-ng: {text}")


@pytest.fixture(scope="session")
def speak():
    """``spoken`` for tests: espeak-ng audio of a sentence."""
    return spoken


@pytest.fixture(scope="module")
def house_kb(tmp_path_factory) -> Iterator[KnowledgeBase]:
    with KnowledgeBase(tmp_path_factory.mktemp("voice") / "data") as kb:
        yield kb


@pytest.fixture(scope="module")
def listener(house_kb) -> Listener:
    return Listener(house_kb)
