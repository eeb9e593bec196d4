"""``homekb say`` and ``homekb parse``: commands to the robot, interpreted, locally or by a server.

``say`` runs the whole dialog (the robot's questions on the terminal or from --answer,
then the plan and the steps by kind); ``parse`` shows the grounded goals before any
question is asked.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from homekb.api import errors
from homekb.api.goals import Interpretation
from homekb.api.vocab import short_iri
from homekb.cli.common import (EXIT_FAIL, EXIT_OK, Subparsers, add_common, add_remote, open_client, open_kb,
                               user_for)
from homekb.dialog.conversation import Conversation
from homekb.dialog.interpret import parse_goals


def add_say(sub: Subparsers) -> None:
    say = sub.add_parser("say", help="give the robot a command; it asks when it must, then plans",
                         description='Interpret a command such as "Bring me the book": the robot '
                                     "asks its questions on the terminal (or takes --answer in "
                                     "order), then prints the plan and the steps by kind.")
    say.add_argument("text", metavar="SENTENCE", nargs="*", default=[],
                     help='what you say, e.g. "Bring me the book" or "Where is the book?"; several '
                          'are one conversation ("Find the book" "Bring it to me"); none with --listen '
                          "or --microphone")
    say.add_argument("--answer", action="append", default=[], metavar="TEXT",
                     help="an answer to the robot's next question (repeat for several); "
                          "with --answer no terminal is used")
    say.add_argument("--policy", choices=("best", "fixed"), default="best",
                     help="question policy: best split (default) or the thesis's fixed order")
    say.add_argument("--json", action="store_true", help="print the whole result as JSON")
    voice = say.add_argument_group("voice", "speak the command and the answers, hear the robot "
                                   "(PocketSphinx listens, espeak-ng speaks; nothing is downloaded)")
    voice.add_argument("--listen", action="append", default=[], metavar="FILE.wav",
                       help="hear the command from a WAV file, then each answer (or \"Did you say\" "
                            "reply) from the next --listen; '-' reads raw 16 kHz mono s16le from stdin "
                            "(once: every utterance in it, cut where it pauses)")
    voice.add_argument("--microphone", action="store_true",
                       help="hear the command and the answers from the sound input device")
    voice.add_argument("--speak", action="store_true", help="say the robot's sentences on the speaker")
    voice.add_argument("--speak-to", type=Path, default=None, metavar="DIR",
                       help="write each robot sentence to DIR as a WAV file (001-robot.wav, ...)")
    add_common(say)
    add_remote(say)
    say.set_defaults(handler=_say)


def add_parse(sub: Subparsers) -> None:
    parse = sub.add_parser("parse", help="show the goals of a command, grounded, before refinement")
    parse.add_argument("text", metavar="COMMAND")
    parse.add_argument("--json", action="store_true", help="print the goals as JSON")
    add_common(parse)
    add_remote(parse)
    parse.set_defaults(handler=_parse)


def _say(args: argparse.Namespace) -> int:
    spoken = bool(args.listen or args.microphone)
    if spoken and args.text:
        raise errors.InvalidArgument("give the command as text or by voice (--listen, --microphone), not both")
    if not spoken and not args.text:
        raise errors.InvalidArgument('say what the robot should do: homekb say "Bring me the book" '
                                     "(or --listen FILE.wav, --microphone)")
    if spoken or args.speak or args.speak_to:
        from homekb.cli.voice import say_spoken  # voice loads PocketSphinx: only when asked for

        return say_spoken(args, format_interpretation)
    interactive = not args.answer
    user = user_for(args.answer, args.json)
    results = []
    if args.server:
        with open_client(args) as client, client.conversation() as conversation:
            for text in args.text:
                results.append(conversation.say(text, user=user, policy=args.policy))
                _show(results[-1], args, interactive)
    else:
        with open_kb(args) as kb:
            conversation = Conversation(kb)
            for text in args.text:
                results.append(conversation.say(text, user, policy=args.policy))
                _show(results[-1], args, interactive)
    if args.json:  # one sentence: its object; several: a list
        out = [r.to_json() for r in results]
        print(json.dumps(out[0] if len(out) == 1 else out, indent=2, ensure_ascii=False, default=str))
    return EXIT_OK if all(r.ok for r in results) else EXIT_FAIL


def _show(result: Interpretation, args: argparse.Namespace, interactive: bool) -> None:
    """Print one sentence's result as it comes (JSON waits for the last)."""
    if args.json:
        return
    if len(args.text) > 1:
        print(f"you: {result.command}")
    print(format_interpretation(result, show_dialog=not interactive))


def format_interpretation(result: Interpretation, show_dialog: bool = True) -> str:
    """The dialog, the plan and the steps table, for a terminal."""
    lines = []
    if show_dialog and result.record.transcript:
        lines.append("Dialog:")
        for ex in result.record.transcript:
            lines.append(f"  robot: {ex.question}")
            lines.append(f"  you:   {ex.answer if ex.answer is not None else '(no answer)'}")
    if not result.ok or result.kind != "command":  # a refusal, an answer, a statement taken
        lines.append(f"robot: {result.message}")
    if result.plan:
        lines.append("Plan:")
        for i, sub in enumerate(result.plan, 1):
            xy = f"  (x={sub.x:.2f}, y={sub.y:.2f})" if sub.x is not None else ""
            lines.append(f"  {i}. {sub.describe()}{xy}")
    lines.append("Steps:")
    for i, st in enumerate(result.record.steps, 1):
        lines.append(f"  {i:2d}  {st.kind:<6} {st.description}")
    counts = result.record.counts()
    lines.append("  " + ", ".join(f"{k} {v}" for k, v in counts.items())
                 + f", total {sum(counts.values())}")
    return "\n".join(lines)


def _parse(args: argparse.Namespace) -> int:
    if args.server:
        with open_client(args) as client:
            goals = client.parse(args.text)
    else:
        with open_kb(args) as kb:
            goals = parse_goals(kb, args.text)
    if args.json:
        print(json.dumps([g.to_json() for g in goals], indent=2, ensure_ascii=False))
        return EXIT_OK
    for i, g in enumerate(goals, 1):
        parts = [f"{i}. {g.action} ({g.verb})"]
        for slot in ("object", "source", "destination"):
            kw = getattr(g, slot)
            if kw is not None:
                r = kw.referent
                parts.append(f"{slot}: '{kw.said}' -> {r.kind} {short_iri(r.entity.iri)}"
                             + (f" [{', '.join(m.label for m in r.members)}]" if r.kind == "class" else ""))
        print("\n   ".join(parts))
    return EXIT_OK
