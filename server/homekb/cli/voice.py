"""``homekb say`` by voice: ``--listen FILE.wav`` / ``--listen -`` / ``--microphone``, ``--speak`` / ``--speak-to DIR``.

The command (and each answer, and each reply to "Did you say ...?") is heard with the
recognition grammar for what the robot expects; the robot's sentences are said through
espeak-ng. Against a server (``--server``) the hearing is done here and the dialog there.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable

from homekb.api import errors
from homekb.api.goals import Interpretation
from homekb.api.questions import Question, User
from homekb.cli.common import EXIT_FAIL, EXIT_OK, open_client, open_kb, user_for
from homekb.dialog.conversation import Conversation
from homekb.voice.audio import AudioError, from_pcm, read_wav, split_on_silence
from homekb.voice.conversation import Listener, Utterances, VoiceDialog, run_spoken
from homekb.voice.microphone import MicrophoneEars, MicrophoneError
from homekb.voice.recognizer import VoiceUnavailable
from homekb.voice.speech import Speaker, SpeechError, check_output_device


class _SpeakingUser:
    """A typed user (--answer or the terminal) whose questions are also said aloud."""

    def __init__(self, user: User, speaker: Speaker) -> None:
        self.user = user
        self.speaker = speaker

    def answer(self, question: Question) -> str | None:
        self.speaker.say(question.text)
        return self.user.answer(question)


def _ears(args: argparse.Namespace):
    if args.microphone:
        if args.listen:
            raise errors.InvalidArgument("--microphone or --listen, not both")
        return MicrophoneEars(prompt=lambda what: print(f"(listening for {'a command' if what == 'command' else 'your answer'} ...)",
                                                        file=sys.stderr, flush=True))
    if args.listen.count("-") > 1:
        raise errors.InvalidArgument("--listen - reads all of stdin (every utterance in it): give it once")
    items = []
    for name in args.listen:
        if name == "-":
            # the command, the answers and the replies, one after another with a pause
            # between: cut into utterances where the sound stays quiet
            items.extend(split_on_silence(from_pcm(sys.stdin.buffer.read(), "stdin (--listen -)")))
        else:
            items.append(read_wav(name))
    return Utterances(items)


def say_spoken(args: argparse.Namespace, format_interpretation: Callable[..., str]) -> int:
    """The handler of ``homekb say`` when a voice option is given (``format_interpretation``:
    how ``say`` prints a result, handed in so that this module need not import ``say``)."""
    try:
        speaker = Speaker(out_dir=args.speak_to, aloud=args.speak) if (args.speak or args.speak_to) else None
        if speaker is not None and args.speak:
            check_output_device()
        if args.listen or args.microphone:
            if args.answer:
                raise errors.InvalidArgument("with --listen or --microphone the answers are heard too: "
                                             "give each as another --listen, not --answer")
            ears = _ears(args)
            result, hearings = _run_heard(args, ears, speaker)
        else:
            if len(args.text) > 1:
                raise errors.InvalidArgument("--speak and --speak-to take one sentence; say the next "
                                             "in another call")
            user = _SpeakingUser(user_for(args.answer, args.json), speaker)
            result = _interpret(args, args.text[0], user)
            speaker.say(result.message or ("Done." if result.ok else "I cannot do that."))
            hearings = []
    except AudioError as exc:
        raise errors.InvalidArgument(str(exc)) from None
    except (MicrophoneError, SpeechError, VoiceUnavailable) as exc:
        print(f"homekb: {exc}", file=sys.stderr)
        return EXIT_FAIL
    if args.json:
        out = result.to_json()
        out["hearings"] = [h.to_json() for h in hearings]
        if speaker is not None and speaker.out_dir is not None:
            out["robot_audio"] = [{"text": t, "wav": str(p)} for t, p in speaker.said]
        print(json.dumps(out, indent=2, ensure_ascii=False, default=str))
    else:
        for h in hearings:
            print(f"heard ({h.grammar}, {h.source}, confidence {h.confidence:.2f}): "
                  f"{h.text or '(nothing)'}")
        print(format_interpretation(result, show_dialog=True))
    return EXIT_OK if result.ok else EXIT_FAIL


def _interpret(args: argparse.Namespace, text: str, user: User) -> Interpretation:
    if args.server:
        with open_client(args) as client:
            return client.say(text, user=user, policy=args.policy)
    with open_kb(args) as kb:
        return Conversation(kb).say(text, user, policy=args.policy)


def _run_heard(args: argparse.Namespace, ears, speaker: Speaker | None):
    if args.server:
        with open_client(args) as client:
            dialog = VoiceDialog(Listener(client), ears, speaker)
            result = run_spoken(lambda text, user: client.say(text, user=user, policy=args.policy), dialog)
            return result, dialog.hearings
    with open_kb(args) as kb:
        dialog = VoiceDialog(Listener(kb), ears, speaker)
        conversation = Conversation(kb)
        result = run_spoken(lambda text, user: conversation.say(text, user, policy=args.policy), dialog)
        return result, dialog.hearings
