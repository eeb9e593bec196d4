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
    ("Take the soda to the coffee table", "en-us", 180),
])
def test_a_spoken_command_ends_in_the_typed_plan(house_kb, listener, speak, command, voice, speed):
    typed = Interpreter(house_kb).run(command, ScriptedUser([]))
    dialog = VoiceDialog(listener, Utterances([speak(command, voice, speed)]))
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
