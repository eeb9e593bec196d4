"""Pronunciations made from espeak-ng's phonemes for words PocketSphinx's dictionary lacks:
close to the dictionary's own where it has the word, refused for what is not a word, and a
learned word the dictionary lacks ("hairbrush") is in the grammar and heard right after."""

from __future__ import annotations

from pathlib import Path

import pytest

from homekb.voice.pronounce import PronunciationError, arpabet, pronounce
from homekb.voice.recognizer import word_errors

pytestmark = pytest.mark.usefixtures("speak")  # espeak-ng is needed (skips without it)

WORDS = ["book", "bottle", "kitchen", "lobby", "living", "wrench", "cupboard", "teapot", "ladle",
         "spatula", "thermos", "stapler", "laptop", "newspaper", "cereal", "blanket", "pillow", "mirror"]


def _cmudict() -> dict[str, list[list[str]]]:
    from pocketsphinx import get_model_path
    out: dict[str, list[list[str]]] = {}
    with open(Path(get_model_path()) / "en-us" / "cmudict-en-us.dict", encoding="utf-8") as f:
        for line in f:
            word, *phones = line.split()
            out.setdefault(word.split("(")[0], []).append(phones)
    return out


def test_made_pronunciations_are_near_the_dictionary_s_own():
    cmu = _cmudict()
    for word in WORDS:
        made = pronounce(word).split()
        nearest = min(word_errors(p, made) / len(p) for p in cmu[word])
        assert nearest <= 0.25, (word, made, cmu[word])


def test_ipa_to_arpabet():
    assert arpabet("ɹˈɛntʃ") == "R EH N CH"
    assert arpabet("spˈænɚ") == "S P AE N ER"
    assert arpabet("θˈɜːməs") == "TH ER M AH S"
    with pytest.raises(PronunciationError, match="'ʘ'"):
        arpabet("ʘa")


@pytest.mark.parametrize("word", ["", "two words", "-v", "x1", "a" * 2 + ";rm"])
def test_what_is_not_a_word_gets_no_pronunciation(word):
    with pytest.raises(PronunciationError, match="not one word"):
        pronounce(word)


def test_a_learned_word_the_dictionary_lacks_is_heard_right_after(house_kb, listener, speak):
    from homekb.api.questions import ScriptedUser
    from homekb.dialog.interpret import Interpreter
    from homekb.learning.senses import senses_of
    from homekb.learning.update import apply_update, parse_where, plan_update
    from homekb.voice.conversation import Utterances, VoiceDialog, run_spoken

    assert listener.recognizer._decoder.lookup_word("hairbrush") is None  # not in cmudict
    audio = speak("find the hairbrush")
    sense = next(s for s in senses_of("hairbrush") if s.synset == "hairbrush.n.01")
    apply_update(house_kb, plan_update(house_kb, "hairbrush", sense, parse_where(house_kb, "on the dresser")))
    heard = listener.hear(audio, "command")
    # "the" may be heard as "that": the same command
    assert heard.text.split()[::2] == ["find", "hairbrush"] and heard.source == "grammar", heard
    assert "hairbrush" in listener.recognizer.made_pronunciations
    result = run_spoken(Interpreter(house_kb).run, VoiceDialog(listener, Utterances([audio])))
    typed = Interpreter(house_kb).run("find the hairbrush", ScriptedUser([]))
    assert result.ok and typed.ok and "hairbrush at the dresser" in " ".join(s.describe() for s in result.plan)
    assert [s.describe() for s in result.plan] == [s.describe() for s in typed.plan]
