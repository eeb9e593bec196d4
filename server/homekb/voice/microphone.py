"""Listening on a sound input device: one utterance at a time, cut by silence.

``MicrophoneEars`` records 16 kHz mono from the default input device (``sounddevice``
over PortAudio, the Debian package ``libportaudio2``) and hands over one utterance when
speech has been followed by ``SILENCE_S`` of quiet. A machine with no input device gets
a ``MicrophoneError`` that says so (files and streams work without one).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from homekb.voice.audio import RATE, Audio

SILENCE_S = 0.8   # quiet after speech that ends an utterance
MAX_S = 15.0      # longest utterance recorded
WAIT_S = 10.0     # how long to wait for speech to start
BLOCK = 1_600     # samples a block (100 ms)


class MicrophoneError(RuntimeError):
    """No sound input device (or no PortAudio) to listen with."""


def _sounddevice():
    try:
        import sounddevice as sd
    except (ImportError, OSError) as exc:
        raise MicrophoneError(f"--microphone needs PortAudio: {exc} (apt-get install libportaudio2; "
                              "--listen FILE.wav or --listen - work without a sound device)") from None
    try:
        sd.query_devices(kind="input")
    except Exception as exc:  # PortAudioError / ValueError: no default input device
        raise MicrophoneError(f"no sound input device to listen with ({exc}); "
                              "use --listen FILE.wav or --listen - instead") from None
    return sd


@dataclass
class MicrophoneEars:
    """Utterances from the default input device; ``prompt`` is called before each listen."""

    prompt: object = None

    def __post_init__(self) -> None:
        self._sd = _sounddevice()

    def next(self, listening_for: str) -> Audio | None:
        if callable(self.prompt):
            self.prompt(listening_for)
        blocks: list[np.ndarray] = []
        started = False
        quiet = 0.0
        waited = 0.0
        with self._sd.InputStream(samplerate=RATE, channels=1, dtype="int16", blocksize=BLOCK) as stream:
            while True:
                block, _overflow = stream.read(BLOCK)
                block = block.reshape(-1)
                loud = float(np.sqrt(np.mean(block.astype(np.float64) ** 2))) > 500.0
                if not started:
                    waited += BLOCK / RATE
                    if loud:
                        started = True
                    elif waited > WAIT_S:
                        return None
                    else:
                        blocks = blocks[-3:] + [block]  # keep a little before speech starts
                        continue
                blocks.append(block)
                quiet = 0.0 if loud else quiet + BLOCK / RATE
                if quiet >= SILENCE_S or len(blocks) * BLOCK / RATE >= MAX_S:
                    return Audio(np.concatenate(blocks).astype(np.int16))
