"""A spoken dialog over the Command service: audio chunks in, what the robot heard, its
questions (and its sentences as speech) out, and the same plan as the typed dialog."""

from __future__ import annotations

import grpc
import pytest

from homekb.v1 import command_pb2 as cmd
from homekb.v1 import command_pb2_grpc
from homekb.voice.conversation import chunks
from homekb_server import Stream


@pytest.fixture(scope="module")
def stub(server):
    channel = grpc.insecure_channel(server.address)
    yield command_pb2_grpc.CommandStub(channel)
    channel.close()


def send_audio(s: Stream, pcm: bytes) -> None:
    for piece in chunks(pcm, 8_000):
        s.send(audio=cmd.Audio(pcm=piece))
    s.send(audio=cmd.Audio(end=True))


def until(s: Stream, kind: str) -> list:
    """The turns up to and with the next one of ``kind``."""
    got = []
    while True:
        turn = s.next()
        got.append(turn)
        if turn.WhichOneof("turn") == kind:
            return got


def test_a_spoken_dialog_gives_the_typed_plan(stub, speak):
    typed = Stream(stub)
    typed.say("Find a drink")
    assert typed.next().question.text == "Which drink do you want?"
    typed.answer("the milk")
    typed_plan = typed.next().plan
    typed.close()

    s = Stream(stub)
    s.send(say=cmd.Say(listen=True, speak=True))
    send_audio(s, speak("find a drink").pcm())
    turns = until(s, "question")
    heard = [t.heard for t in turns if t.WhichOneof("turn") == "heard"]
    # "a" and "the" are the commonest swap between two hearings of one command, and here the
    # same command: the same question follows and the same plan (checked below)
    assert heard[0].text in ("find a drink", "find the drink") and heard[0].grammar == "command"
    if turns[-1].question.label == "confirm":  # unsure: "Did you say: find the drink?" "yes"
        assert turns[-1].question.text == f"Did you say: {heard[0].text}?"
        send_audio(s, speak("yes").pcm())
        turns = until(s, "question")
    else:
        assert heard[0].confidence >= 0.75
    assert turns[-1].question.text == "Which drink do you want?"
    send_audio(s, speak("the milk").pcm())
    turns = until(s, "plan")
    said = [t.speech for t in turns if t.WhichOneof("turn") == "speech"]
    spoken_plan = turns[-1].plan
    heard = [t.heard for t in turns if t.WhichOneof("turn") == "heard"]
    assert heard[0].grammar == "answer:thing" and heard[0].text == "the milk"
    assert [t.description for t in spoken_plan.subtasks] == [t.description for t in typed_plan.subtasks]
    turns = until(s, "result")
    transcript = turns[-1].result.transcript  # with a "Did you say" first where one was asked
    assert turns[-1].result.ok and [e.answer for e in transcript if e.question == "Which drink do you want?"] == ["the milk"]
    # the robot said its question and its last sentence (the result's message) as WAV audio
    assert said[-1].text == turns[-1].result.message and said[-1].wav[:4] == b"RIFF"
    s.close()


def test_a_spoken_say_with_text_or_odd_audio_is_refused(stub):
    s = Stream(stub)
    s.send(say=cmd.Say(text="go to the kitchen", listen=True))
    with pytest.raises(grpc.RpcError) as e:
        s.next()
    assert e.value.code() == grpc.StatusCode.INVALID_ARGUMENT and "has no text" in e.value.details()
    s = Stream(stub)
    s.send(say=cmd.Say(listen=True))
    s.send(audio=cmd.Audio(pcm=b"\x01\x02\x03", end=True))
    with pytest.raises(grpc.RpcError) as e:
        s.next()
    assert e.value.code() == grpc.StatusCode.INVALID_ARGUMENT and "16-bit samples" in e.value.details()


def test_the_python_client_speaks_to_the_server(remote, speak):
    """HomekbClient.say_spoken: the utterances in order (command, then answers); the robot's
    sentences come back as WAV, and each hearing is reported."""
    heard, said = [], []
    result = remote.say_spoken([speak("go to the bedroom").pcm()], speak=True,
                               on_heard=heard.append, on_speech=lambda text, wav: said.append((text, wav[:4])))
    assert result.ok and [s.describe() for s in result.plan] == ["Move to the bedroom"]
    assert heard[0].grammar == "command" and said[-1] == (result.message, b"RIFF")
