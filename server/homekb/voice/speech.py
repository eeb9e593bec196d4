"""Speaking: every robot sentence through espeak-ng, to WAV files or the speaker.

espeak-ng (the Debian package ``espeak-ng``) turns a sentence into a WAV file on its
standard output; nothing is downloaded. ``synthesize`` gives that file's bytes;
``Speaker`` says each sentence of a dialog to a folder (``001-robot.wav``, ...), to the
sound device (``sounddevice`` over PortAudio), or both, and remembers what it said.
"""

from __future__ import annotations

import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

from homekb.voice.audio import Audio, from_wav

__all__ = ["SpeechError", "synthesize", "Speaker", "play", "check_output_device", "VOICE", "SPEED"]

VOICE = "en-us"
SPEED = 160  # words a minute (espeak-ng's default is 175)
MAX_TEXT = 2_000  # characters a sentence: what a robot says in one breath, with room


class SpeechError(RuntimeError):
    """espeak-ng is missing or failed, or no sound device can play."""


def _espeak() -> str:
    exe = shutil.which("espeak-ng")
    if exe is None:
        raise SpeechError("speaking needs espeak-ng: apt-get install espeak-ng "
                          "(scripts/setup.sh installs it)")
    return exe


def synthesize(text: str, voice: str = VOICE, speed: int = SPEED, pitch: int | None = None) -> bytes:
    """The WAV file (espeak-ng's own rate, 22,050 Hz) of ``text`` said in ``voice`` at
    ``speed`` words a minute. The text goes to espeak-ng as data on its standard input,
    never as an option or markup (``-m`` is off), so "-w /etc/x" is only said."""
    if not isinstance(text, str) or not text.strip():
        raise SpeechError("nothing to say: the sentence is empty")
    if len(text) > MAX_TEXT:
        raise SpeechError(f"the sentence is {len(text)} characters long; at most {MAX_TEXT} are said")
    args = [_espeak(), "-v", voice, "-s", str(int(speed)), "--stdout"]
    if pitch is not None:
        args += ["-p", str(int(pitch))]
    proc = subprocess.run(args, input=text.encode("utf-8"), capture_output=True, timeout=60)
    if proc.returncode != 0 or not proc.stdout:
        raise SpeechError(f"espeak-ng failed for voice {voice!r}: "
                          + (proc.stderr.decode("utf-8", "replace").strip() or f"exit {proc.returncode}"))
    return proc.stdout


def check_output_device() -> None:
    """Raise SpeechError now, before any dialog, when no sound output device can play."""
    try:
        import sounddevice as sd
    except (ImportError, OSError) as exc:
        raise SpeechError(f"--speak needs PortAudio: {exc} (apt-get install libportaudio2; "
                          "--speak-to DIR writes WAV files instead)") from None
    try:
        sd.query_devices(kind="output")
    except Exception as exc:  # PortAudioError / ValueError: no default output device
        raise SpeechError(f"no sound output device to speak with ({exc}); "
                          "--speak-to DIR writes WAV files instead") from None


def play(audio: Audio) -> None:
    """Play an utterance on the default sound output device (SpeechError when there is none)."""
    try:
        import sounddevice as sd
    except (ImportError, OSError) as exc:
        raise SpeechError(f"no sound output: {exc} (install the Debian package libportaudio2; "
                          "--speak-to DIR writes WAV files instead)") from None
    try:
        sd.play(audio.samples, 16_000, blocking=True)
    except Exception as exc:  # PortAudioError: no device, device busy
        raise SpeechError(f"no sound output device can play: {exc} "
                          "(--speak-to DIR writes WAV files instead)") from None


@dataclass
class Speaker:
    """Says each robot sentence: to ``out_dir`` as numbered WAV files, to the sound device
    (``aloud``), or only into ``said`` (neither). ``voice``/``speed``: espeak-ng's."""

    out_dir: Path | None = None
    aloud: bool = False
    voice: str = VOICE
    speed: int = SPEED
    said: list[tuple[str, Path | None]] = field(default_factory=list)

    def __post_init__(self) -> None:
        if self.out_dir is not None:
            self.out_dir = Path(self.out_dir)
            try:
                self.out_dir.mkdir(parents=True, exist_ok=True)
            except OSError as exc:
                raise SpeechError(f"cannot write robot audio to {self.out_dir}: {exc.strerror}") from None

    def say(self, text: str) -> bytes:
        """Say ``text``; returns its WAV bytes."""
        wav = synthesize(text, self.voice, self.speed)
        path = None
        if self.out_dir is not None:
            path = self.out_dir / f"{len(self.said) + 1:03d}-robot.wav"
            path.write_bytes(wav)
        if self.aloud:
            play(from_wav(wav, "espeak-ng's output"))
        self.said.append((text, path))
        return wav
