"""Sound as the recognizer takes it: 16 kHz mono signed 16-bit samples.

Everything that reaches the recognizer goes through ``Audio``: a WAV file of any rate and
channel count (resampled band-limited, by FFT, so a 22,050 Hz espeak-ng file is not
aliased), raw 16 kHz s16le bytes from a pipe or a gRPC stream, or a microphone's capture.
``with_noise`` adds white noise at a signal-to-noise ratio, for the benchmark.
"""

from __future__ import annotations

import io
import wave
from dataclasses import dataclass
from pathlib import Path

import numpy as np

RATE = 16_000
"""The sample rate of the acoustic model (PocketSphinx's US English, 16 kHz)."""

MAX_SECONDS = 60.0
"""Longest utterance accepted: a command or an answer is spoken in seconds, not minutes."""


class AudioError(ValueError):
    """Sound that cannot be listened to: not a WAV file, empty, too long, odd bytes."""


@dataclass(frozen=True)
class Audio:
    """One utterance: ``samples`` (int16, mono) at ``RATE``."""

    samples: np.ndarray

    @property
    def seconds(self) -> float:
        return len(self.samples) / RATE

    def pcm(self) -> bytes:
        """The samples as raw 16 kHz s16le bytes (what ``--listen -`` and the stream carry)."""
        return self.samples.astype("<i2").tobytes()

    def wav(self) -> bytes:
        """The utterance as a 16 kHz mono WAV file."""
        buf = io.BytesIO()
        with wave.open(buf, "wb") as w:
            w.setnchannels(1)
            w.setsampwidth(2)
            w.setframerate(RATE)
            w.writeframes(self.pcm())
        return buf.getvalue()

    def padded(self, seconds: float = 0.2) -> "Audio":
        """With silence around it: the decoder needs a few frames before and after speech."""
        pad = np.zeros(int(seconds * RATE), np.int16)
        return Audio(np.concatenate([pad, self.samples, pad]))

    def with_noise(self, snr_db: float, seed: int = 0) -> "Audio":
        """White Gaussian noise added at ``snr_db`` (signal power over noise power, in dB;
        the signal's power is taken over its voiced part: samples above 1 % of full scale)."""
        x = self.samples.astype(np.float64)
        voiced = x[np.abs(x) > 327] if np.any(np.abs(x) > 327) else x
        power = float(np.mean(voiced ** 2)) if len(voiced) else 0.0
        noise = np.random.default_rng(seed).normal(0.0, np.sqrt(power / 10 ** (snr_db / 10)), len(x))
        return Audio(np.clip(x + noise, -32768, 32767).astype(np.int16))


FRAME = RATE // 100
"""Samples in one 10 ms frame: the step in which silence is measured."""


def split_on_silence(audio: Audio, min_silence: float = 0.7, min_speech: float = 0.15) -> list[Audio]:
    """The utterances in a longer recording (``--listen -`` with a command, then an answer,
    then a "yes"): cut where the sound stays quiet for ``min_silence`` seconds. Quiet is
    measured against the recording's own levels (a frame's energy under a tenth of the way
    from its quietest frames to its loudest, in dB), so a noisy pipe is cut as well as a clean
    one; a burst shorter than ``min_speech`` (a click) is no utterance. Each piece keeps a
    little of the silence around it (the decoder needs some)."""
    x = audio.samples.astype(np.float64)
    n = len(x) // FRAME
    if n == 0:
        return [audio]
    energy = 10 * np.log10(np.mean(x[:n * FRAME].reshape(n, FRAME) ** 2, axis=1) + 1.0)
    low, high = np.percentile(energy, 5), np.percentile(energy, 99)
    if high - low < 10:  # no frame stands out from the rest: one utterance (or only noise)
        return [audio]
    loud = energy > low + 0.25 * (high - low)
    gap = int(min_silence * 100)
    pieces: list[tuple[int, int]] = []
    start = None
    quiet = 0
    for i, on in enumerate(loud):
        if on:
            if start is None:
                start = i
            quiet = 0
        elif start is not None:
            quiet += 1
            if quiet >= gap:
                pieces.append((start, i - quiet + 1))
                start, quiet = None, 0
    if start is not None:
        pieces.append((start, n - quiet))
    keep = 20  # frames (0.2 s) of the silence kept on each side
    out = [Audio(audio.samples[max(0, a - keep) * FRAME:min(n, b + keep) * FRAME])
           for a, b in pieces if b - a >= int(min_speech * 100)]
    return out or [audio]


def from_pcm(data: bytes, where: str = "the audio") -> Audio:
    """Raw 16 kHz mono s16le bytes as an utterance."""
    if len(data) % 2:
        raise AudioError(f"{where}: {len(data)} bytes is not a whole number of 16-bit samples "
                         "(expected raw 16 kHz mono s16le)")
    audio = Audio(np.frombuffer(data, dtype="<i2").astype(np.int16))
    return _checked(audio, where)


def from_wav(data: bytes, where: str = "the WAV file") -> Audio:
    """A WAV file (PCM, 8/16/32-bit, any rate, any channel count) as a 16 kHz mono utterance."""
    try:
        with wave.open(io.BytesIO(data), "rb") as w:
            channels, width, rate = w.getnchannels(), w.getsampwidth(), w.getframerate()
            frames = w.readframes(w.getnframes())
    except (wave.Error, EOFError) as exc:
        raise AudioError(f"{where} is not a PCM WAV file ({exc})") from None
    dtype = {1: np.uint8, 2: "<i2", 4: "<i4"}.get(width)
    if dtype is None:
        raise AudioError(f"{where}: {8 * width}-bit samples are not supported (8, 16 or 32-bit PCM)")
    x = np.frombuffer(frames[:len(frames) - len(frames) % (width * channels)], dtype=dtype).astype(np.float64)
    if width == 1:
        x = (x - 128.0) * 256.0
    elif width == 4:
        x = x / 65536.0
    if channels > 1:
        x = x.reshape(-1, channels).mean(axis=1)
    if rate <= 0:
        raise AudioError(f"{where}: sample rate {rate}")
    if len(x) / rate > MAX_SECONDS:
        raise AudioError(f"{where} is {len(x) / rate:.0f} s long; at most {MAX_SECONDS:.0f} s is listened to")
    return _checked(Audio(np.clip(resample(x, rate), -32768, 32767).astype(np.int16)), where)


def read_wav(path: str | Path) -> Audio:
    """A WAV file from disk; AudioError names the file when it cannot be read."""
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise AudioError(f"cannot read {path}: {exc.strerror}") from None
    return from_wav(data, str(path))


def resample(x: np.ndarray, rate: int) -> np.ndarray:
    """``x`` sampled at ``rate`` resampled to ``RATE`` (band-limited: FFT, spectrum cut or padded)."""
    if rate == RATE or len(x) == 0:
        return x
    n = int(round(len(x) * RATE / rate))
    spectrum = np.fft.rfft(x)
    out = np.zeros(n // 2 + 1, dtype=complex)
    m = min(len(spectrum), len(out))
    out[:m] = spectrum[:m]
    return np.fft.irfft(out, n) * (n / len(x))


def _checked(audio: Audio, where: str) -> Audio:
    if len(audio.samples) == 0:
        raise AudioError(f"{where} holds no sound (0 samples)")
    if audio.seconds > MAX_SECONDS:
        raise AudioError(f"{where} is {audio.seconds:.0f} s long; at most {MAX_SECONDS:.0f} s is listened to")
    return audio
