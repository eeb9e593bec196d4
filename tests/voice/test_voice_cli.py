"""homekb say by voice: --listen FILE.wav (the command, then each answer), --listen - (raw
16 kHz s16le on stdin), --speak-to DIR (the robot's sentences as WAV files), --microphone
without a sound device, and bad input refused with what and where."""

from __future__ import annotations

import json
import subprocess

import pytest

from homekb_server import homekb_command


def homekb(*args: str, data_dir, stdin: bytes | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([*homekb_command(), *args, "--data-dir", str(data_dir)], input=stdin,
                          capture_output=True, timeout=300)


def test_a_command_and_its_answer_from_wav_files_with_the_robot_on_wav(tmp_path, speak):
    (tmp_path / "cmd.wav").write_bytes(speak("could you find a drink", "en-us", 150).wav())
    (tmp_path / "ans.wav").write_bytes(speak("I want the milk", "en-gb", 150).wav())
    typed = homekb("say", "Could you find a drink", "--answer", "I want the milk", "--json",
                   data_dir=tmp_path / "typed")
    out = homekb("say", "--listen", str(tmp_path / "cmd.wav"), "--listen", str(tmp_path / "ans.wav"),
                 "--speak-to", str(tmp_path / "robot"), "--json", data_dir=tmp_path / "spoken")
    assert out.returncode == typed.returncode == 0, out.stderr.decode()
    spoken, said = json.loads(out.stdout), json.loads(typed.stdout)
    assert spoken["plan"] == said["plan"]
    assert [h["grammar"] for h in spoken["hearings"]] == ["command", "answer:thing"]
    wavs = sorted((tmp_path / "robot").glob("*.wav"))
    assert [a["wav"] for a in spoken["robot_audio"]] == [str(p) for p in wavs]
    assert spoken["robot_audio"][0]["text"] == said["transcript"][0]["question"]
    assert spoken["robot_audio"][-1]["text"] == spoken["message"] and wavs[0].read_bytes()[:4] == b"RIFF"


def test_raw_audio_on_stdin(tmp_path, speak):
    out = homekb("say", "--listen", "-", data_dir=tmp_path, stdin=speak("go to the bedroom").pcm())
    assert out.returncode == 0, out.stderr.decode()
    text = out.stdout.decode()
    assert "heard (command, grammar" in text and "Move to the bedroom" in text


def test_raw_audio_on_stdin_with_the_command_and_its_answer(tmp_path, speak):
    import numpy as np

    pause = np.zeros(16_000, np.int16).tobytes()
    stream = speak("could you find a drink", "en-us", 150).pcm() + pause + speak("I want the milk", "en-gb", 150).pcm()
    typed = homekb("say", "Could you find a drink", "--answer", "I want the milk", "--json", data_dir=tmp_path / "t")
    out = homekb("say", "--listen", "-", "--json", data_dir=tmp_path / "s", stdin=stream)
    assert out.returncode == typed.returncode == 0, out.stderr.decode()
    spoken = json.loads(out.stdout)
    assert [h["grammar"] for h in spoken["hearings"]] == ["command", "answer:thing"]
    assert spoken["hearings"][-1]["text"] == "i want the milk"
    assert spoken["plan"] == json.loads(typed.stdout)["plan"]


def test_bad_input_is_refused_with_what_and_where(tmp_path):
    (tmp_path / "notes.wav").write_text("not a sound")
    out = homekb("say", "--listen", str(tmp_path / "notes.wav"), data_dir=tmp_path)
    assert out.returncode == 2 and b"notes.wav is not a PCM WAV file" in out.stderr
    out = homekb("say", "Go to the kitchen", "--listen", str(tmp_path / "notes.wav"), data_dir=tmp_path)
    assert out.returncode == 2 and b"not both" in out.stderr
    out = homekb("say", "--listen", "-", data_dir=tmp_path, stdin=b"\x00\x01\x02")
    assert out.returncode == 2 and b"stdin (--listen -)" in out.stderr


def _has_device(kind: str) -> bool:
    try:
        import sounddevice as sd
        sd.query_devices(kind=kind)
        return True
    except Exception:
        return False


def test_no_microphone_or_speaker_is_a_clear_error(tmp_path):
    if _has_device("input") or _has_device("output"):
        pytest.skip("this machine has a sound device")
    out = homekb("say", "--microphone", data_dir=tmp_path)
    assert out.returncode == 1
    assert b"no sound input device" in out.stderr and b"--listen FILE.wav" in out.stderr
    assert b"Traceback" not in out.stderr
    out = homekb("say", "Go to the kitchen", "--speak", data_dir=tmp_path)
    assert out.returncode == 1 and b"--speak-to DIR" in out.stderr and b"Traceback" not in out.stderr
