"""A recording of several utterances cut where it pauses (``--listen -``)."""

from __future__ import annotations

import numpy as np

from homekb.voice.audio import RATE, Audio, split_on_silence


def _joined(parts: list[Audio], pause: float) -> Audio:
    gap = np.zeros(int(pause * RATE), np.int16)
    out: list[np.ndarray] = []
    for p in parts:
        out += [p.samples, gap]
    return Audio(np.concatenate(out[:-1]))


def test_a_recording_is_cut_into_its_utterances(speak):
    parts = [speak(t) for t in ("bring me the book", "in the bedroom", "yes")]
    for recording in (_joined(parts, 1.0), _joined(parts, 1.0).with_noise(20, seed=1)):
        pieces = split_on_silence(recording)
        assert len(pieces) == 3
        for piece, part in zip(pieces, parts):
            assert abs(piece.seconds - part.seconds) < 0.4


def test_pauses_inside_a_sentence_and_silence_alone_are_not_cut(speak):
    sentence = speak("go to the kitchen, take the cup and put it on the table")
    assert len(split_on_silence(sentence)) == 1
    silence = Audio(np.zeros(RATE, np.int16))
    assert split_on_silence(silence) == [silence]
