"""Real espeak-ng audio heard by real PocketSphinx with the grammars of the thesis house:
spoken commands end in the typed command's plan, an answer is heard with the grammar of
the open question's type, a word is heard right after it is learned, and what the robot
cannot place is confirmed ("Did you say ...?") instead of acted on."""

from __future__ import annotations

import pytest

from homekb.api.questions import ScriptedUser
from homekb.dialog.interpret import Interpreter
from homekb.voice.conversation import Utterances, VoiceDialog, run_spoken
from homekb.voice.speech import Speaker


def plan_of(result):
    return [s.describe() for s in result.plan]


@pytest.mark.parametrize("command, voice, speed", [
    ("Go to the kitchen", "en-us", 160),
    ("Look for the remote in the living room", "en-gb", 140),
    # a known misreading since the noise-floor front end (bench/README.md, "Issue 17, third
    # pass"): heard as "pick the soap up from a coffee table", asked about (confidence 0.5),
    # not acted on; strict, so that a recognizer that hears it right is noticed
    pytest.param("Take the soda to the coffee table", "en-us", 180,
                 marks=pytest.mark.xfail(strict=True, reason="heard as 'pick the soap up from a coffee table'")),
])
def test_a_spoken_command_ends_in_the_typed_plan(house_kb, listener, speak, command, voice, speed):
    typed = Interpreter(house_kb).run(command, ScriptedUser([]))
    # the user says "yes" if asked "Did you say ...?": a hearing the robot is unsure of ends
    # in the typed plan only where it was right
    dialog = VoiceDialog(listener, Utterances([speak(command, voice, speed), speak("yes")]))
    heard = run_spoken(Interpreter(house_kb).run, dialog)
    assert typed.ok and heard.ok, (heard.message, dialog.hearings)
    assert plan_of(heard) == plan_of(typed)
    assert dialog.hearings[0].grammar == "command" and dialog.hearings[0].source == "grammar"


def test_an_answer_is_heard_with_the_grammar_of_the_open_question(house_kb, listener, speak, tmp_path):
    typed = Interpreter(house_kb).run("Bring me the book", ScriptedUser(["in the bedroom"]))
    question = typed.record.transcript[0]
    speaker = Speaker(out_dir=tmp_path)
    dialog = VoiceDialog(listener, Utterances([speak("in the bedroom")]), speaker)
    result = Interpreter(house_kb).run("Bring me the book", dialog)
    assert result.ok and plan_of(result) == plan_of(typed)
    heard = dialog.hearings[0]
    assert heard.grammar.startswith("answer:") and heard.text == "in the bedroom"
    # the question was said: a WAV file of it, and the transcript has the heard answer
    assert speaker.said[0][0] == question.question and speaker.said[0][1].stat().st_size > 10_000
    assert result.record.transcript[0].answer == "in the bedroom"


def test_a_word_is_heard_right_after_it_is_learned(house_kb, listener, speak):
    from homekb.learning.senses import senses_of
    from homekb.learning.update import apply_update, parse_where, plan_update

    audio = speak("find the wrench")
    before = listener.hear(audio, "command")
    assert before.text != "find the wrench"
    sense = next(s for s in senses_of("wrench") if s.synset == "wrench.n.03")
    apply_update(house_kb, plan_update(house_kb, "wrench", sense, parse_where(house_kb, "on the sideboard")))
    after = listener.hear(audio, "command")
    assert after.text == "find the wrench" and after.source == "grammar"
    result = run_spoken(Interpreter(house_kb).run, VoiceDialog(listener, Utterances([audio])))
    assert result.ok and "Find the wrench at the sideboard" in " ".join(plan_of(result))


def test_what_no_grammar_holds_is_confirmed_not_acted_on(house_kb, listener, speak, tmp_path):
    speaker = Speaker(out_dir=tmp_path)
    dialog = VoiceDialog(listener, Utterances([speak("what time is it"), speak("no"),
                                               speak("go to the kitchen")]), speaker)
    result = run_spoken(Interpreter(house_kb).run, dialog)
    said = [t for t, _p in speaker.said]
    assert said[0].startswith("Did you say: ") and said[1] == "Please say it again."
    assert dialog.hearings[0].source == "general" and dialog.hearings[0].confidence == 0.0
    assert dialog.hearings[1].grammar == "answer:yes_no" and dialog.hearings[1].text == "no"
    assert result.ok and plan_of(result) == ["Move to the kitchen"]
    assert result.record.transcript[0].label == "confirm" and result.record.transcript[0].answer == "no"
    assert said[-1] == result.message


def test_nothing_heard_is_said_so(house_kb, listener):
    result = run_spoken(Interpreter(house_kb).run, VoiceDialog(listener, Utterances([])))
    assert not result.ok and "did not hear a command" in result.message


def test_the_noise_floor_fills_exact_zeros_faintly_and_repeatably(speak):
    """espeak-ng's pauses are runs of exact zeros; the recognizer hears them over a faint,
    seeded noise floor (the same audio is heard the same way every time)."""
    import numpy as np

    from homekb.voice.audio import Audio
    from homekb.voice.recognizer import FLOOR, floored

    audio = speak("go to the kitchen").padded()
    assert int(np.sum(audio.samples[:1600] == 0)) == 1600  # the padding: exact zeros
    once, again = floored(audio), floored(audio)
    assert np.array_equal(once.samples, again.samples)
    quiet = once.samples[:1600].astype(float)
    assert int(np.sum(quiet == 0)) < 50 and 0.8 * FLOOR < quiet.std() < 1.2 * FLOOR
    loud = np.abs(audio.samples.astype(float)) > 3000
    assert np.max(np.abs(once.samples[loud].astype(float) - audio.samples[loud])) < 8 * FLOOR
    assert floored(Audio(np.zeros(0, np.int16))).samples.size == 0
