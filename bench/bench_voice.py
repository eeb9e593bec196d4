#!/usr/bin/env python3
"""Voice round trip: sentences spoken by espeak-ng, heard by PocketSphinx, interpreted.

Commands and answers of our own (many phrasings over the thesis house's names; none of the
thesis's own sentences), each spoken by espeak-ng in one of several voices and speeds,
heard clean or with white noise at 20 dB or 10 dB SNR (each sentence in one condition, the
conditions rotating apart from the voices; ``--all-conditions``: each in all three), with
the constrained grammar
(``homekb.voice``: generated from the Lark grammars and the KB's names) and, on a subset,
with PocketSphinx's general US English model (the peer). Reported per condition: word
error rate, sentence accuracy, and for commands the share ending in the right plan (the
plan and goals of the typed sentence), how many the robot asks about ("Did you say ...?"),
how many it hears nothing in, and how many it silently misreads (acts on a wrong hearing
without asking); recognition
time per command, and the ratio of the general model's time to the grammar's.

    .venv/bin/python bench/bench_voice.py                 # ~15 min on 2 busy cores
    .venv/bin/python bench/bench_voice.py --all-conditions  # every sentence in every condition: ~45 min
    .venv/bin/python bench/bench_voice.py --limit 40      # the first 40 commands and 20 answers
    .venv/bin/python bench/bench_voice.py --save out.json
    .venv/bin/python bench/bench_voice.py --house-sets    # other phrasings in all four houses
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from homekb.api.questions import ScriptedUser
from homekb.dialog.interpret import Interpreter
from homekb.kb.knowledge import KnowledgeBase
from homekb.lang.answers import AnswerSyntaxError, parse_answer
from homekb.voice.audio import Audio, from_wav
from homekb.voice.conversation import Listener
from homekb.voice.recognizer import floored, word_errors
from homekb.voice.speech import synthesize

VOICES = [("en-us", 150), ("en-us", 185), ("en-gb", 140), ("en-us+f3", 165), ("en-gb", 175), ("en-us+m3", 130)]
WORLDS = Path(__file__).resolve().parent.parent / "kb" / "worlds"
NOISE = [None, 20.0, 10.0]  # SNR in dB; None: clean

OBJECTS = ["book", "can of soda", "milk", "bottle of water", "bottle of wine", "apple", "banana", "cup",
           "mug", "salad bowl", "remote", "soap", "cellphone", "teddy bear", "toy car", "wallet", "laptop",
           "newspaper", "pen", "plate", "spoon", "ball", "bread", "cereal box", "orange juice", "keys"]
FURNITURE = ["shelf", "coffee table", "dining table", "sofa", "fridge", "kitchen cabinet", "desk", "bed",
             "dresser", "sideboard", "armchair", "kitchen counter", "bedside table", "sink"]
ROOMS = ["kitchen", "bedroom", "living room", "lobby"]

COMMAND_TEMPLATES = [
    "bring me the {o}", "please bring me the {o}", "could you bring me the {o}", "can you get me the {o}",
    "give me the {o}", "robot, bring me the {o} please", "bring the {o} to me", "get me a {o}",
    "find the {o}", "find the {o} in the {r}", "look for the {o}", "look for the {o} on the {f}",
    "locate the {o} in the {r}", "could you find a {o}", "please find the {o} on the {f}",
    "go to the {r}", "go into the {r}", "navigate to the {f}", "please go to the {r}", "enter the {r}",
    "can you go to the {f}", "take the {o} to the {f}", "deliver the {o} to the {f}",
    "take the {o} from the {f}", "pick up the {o}", "pick the {o} up from the {f}", "grasp the {o}",
    "get the {o} from the {f}", "put the {o} on the {f}", "place the {o} on the {f}",
    "go to the {r} and find the {o}", "go to the {r} then take the {o}",
    "take the {o} and put it on the {f}", "find the {o} and bring it to me",
    "go to the {r}, take the {o} and place it on the {f}", "bring me the {o} from the {f}",
    "would you please take the {o} to the {f}", "get the {o} and then go to the {r}",
]

ANSWER_SETS = [  # (expects, answer)
    ("room", "in the {r}"), ("room", "the {r}"), ("room", "it's in the {r}"), ("room", "I think it's in the {r}"),
    ("room", "I don't know"), ("furniture", "on the {f}"), ("furniture", "the {f}"),
    ("furniture", "it is on the {f}"), ("furniture", "maybe on the {f}"), ("furniture", "in the {f}"),
    ("thing", "the {o}"), ("thing", "a {o}"), ("thing", "I want the {o}"), ("thing", "any"),
    ("yes_no", "yes"), ("yes_no", "no"), ("yes_no", "yes please"), ("yes_no", "no, it isn't"),
    ("yes_no", "I think so"), ("yes_no", "I don't think so"),
]


# Sentence sets of other phrasings in every house (issue 17, third pass): the recognizer's front
# end was chosen on DEV_SETS; HELD_OUT_SETS were written at the same time and heard only to
# check it (``--house-sets``). Some are outside what the parser reads on purpose ("where is
# ...", "fetch", "grab"): a user says them.
DEV_SETS = {
    "thesis_house": [
        'bring me the book',
        'fetch the apple from the kitchen',
        'could you grab my wallet',
        'i need the remote',
        'find the cup in the living room',
        'where is the bottle of wine',
        'go to the bedroom',
        'please take the mug to the sink',
        'put the banana on the dining table',
        'pick up the soap',
        'bring the laptop to the desk',
        'look for the keys',
        'go to the kitchen and find the milk',
        'get me a drink',
        'can you find the teddy bear',
        'take the plate from the shelf',
        'navigate to the sofa',
    ],
    "small_flat": [
        'go to the office',
        'bring me the stapler',
        'could you bring me a towel from the bathroom',
        'find the sponge',
        'put the toothbrush on the bathroom shelf',
        'take the charger to the desk',
        'go to the hallway',
        'look for the cloth in the kitchen',
        'please get me the laptop',
        'bring the towel to the bedroom',
        'can you find my phone charger',
        'go to the kitchen and take the sponge',
        'pick up the stapler from the desk',
        'find the book on the nightstand',
    ],
}
HELD_OUT_SETS = {
    "family_house": [
        'go to the garage',
        'bring me the hammer',
        'could you find the drill in the garage',
        'take the detergent to the washing machine',
        'put the teddy bear on the kids bed',
        'look for the remote on the sofa',
        'please bring me the orange juice',
        'go to the laundry room and find the fabric softener',
        'can you get my wallet from the dresser',
        'pick up the football',
        'bring the lunchbox to the kitchen table',
        'find the crayons',
        'would you go to the kids room',
        'get me the newspaper from the dining table',
    ],
    "shared_house": [
        'go to the common room',
        'bring me the candle',
        'find the headphones',
        'take the shampoo to the bathroom',
        'could you bring me the chess set',
        'put the vase on the dining table',
        'look for the broom in the utility room',
        'go to the shared kitchen',
        'get me the tray',
        'find the bucket on the washing machine',
        'please bring the monopoly to the sofa',
    ],
}


def sentence_sets(seed: int = 2026) -> tuple[list[str], list[tuple[str, str]]]:
    """About 190 commands and 40 answers (distinct), each template filled with names drawn by a
    seeded RNG."""
    rng = random.Random(seed)
    commands = []
    for _ in range(5):
        for t in COMMAND_TEMPLATES:
            commands.append(t.format(o=rng.choice(OBJECTS), f=rng.choice(FURNITURE), r=rng.choice(ROOMS)))
    answers = []
    for _ in range(3):
        for expects, t in ANSWER_SETS:
            answers.append((expects, t.format(o=rng.choice(OBJECTS), f=rng.choice(FURNITURE), r=rng.choice(ROOMS))))
    return list(dict.fromkeys(commands)), list(dict.fromkeys(answers))


def words(text: str) -> list[str]:
    return [w.strip(".,!?;") for w in text.lower().replace(",", " ").split() if w.strip(".,!?;")]


def meaning(kb: KnowledgeBase, text: str) -> tuple:
    """What the robot makes of a command (no one answers its questions): ok, goals, plan."""
    r = Interpreter(kb).run(text, ScriptedUser([]))
    goals = tuple((g.action, *(getattr(g, s).referent.entity.iri if getattr(g, s) else None
                               for s in ("object", "source", "destination"))) for g in r.goals)
    return (r.ok, goals, tuple(s.describe() for s in r.plan), r.message if not r.goals else "")


def answer_meaning(text: str, expects: str) -> tuple | None:
    try:
        a = parse_answer(text, expects)
    except AnswerSyntaxError:
        return None
    return (a.kind, a.phrase.text if a.phrase else None, a.preposition, a.value, a.polarity)


@dataclass
class Tally:
    n: int = 0
    errors: int = 0
    ref_words: int = 0
    exact: int = 0
    right: int = 0        # understood right: the plan (command) or the parsed answer of the typed text
                          # (asked or not: a right hearing that is confirmed gets "yes")
    asked: int = 0        # confirmed first ("Did you say ...?")
    nothing: int = 0      # nothing heard: the robot says so and asks again
    silent_wrong: int = 0  # something wrong heard and acted on unasked
    seconds: list[float] = field(default_factory=list)

    def add(self, ref: str, heard: str, right: bool, asked: bool, seconds: float) -> None:
        self.n += 1
        r, h = words(ref), words(heard)
        self.errors += word_errors(r, h)
        self.ref_words += len(r)
        self.exact += r == h
        self.right += right
        self.asked += asked
        self.nothing += not h
        self.silent_wrong += bool(h) and not right and not asked
        self.seconds.append(seconds)

    def row(self) -> dict:
        s = sorted(self.seconds)
        return {"n": self.n, "wer": self.errors / max(1, self.ref_words), "sentence_acc": self.exact / max(1, self.n),
                "right": self.right / max(1, self.n), "asked": self.asked / max(1, self.n),
                "nothing": self.nothing / max(1, self.n),
                "silent_wrong": self.silent_wrong, "mean_s": statistics.mean(s) if s else 0.0,
                "median_s": statistics.median(s) if s else 0.0, "p90_s": s[int(0.9 * (len(s) - 1))] if s else 0.0}


def house_sets(sets: dict[str, list[str]]) -> dict[str, dict]:
    """Each house's commands heard clean (voices rotating), in that house's KB: a row each."""
    rows = {}
    for house, sentences in sets.items():
        tally = Tally()
        with tempfile.TemporaryDirectory() as tmp, KnowledgeBase(tmp + "/data", world=WORLDS / f"{house}.yaml") as kb:
            listener = Listener(kb)
            listener.grammar("command")
            for i, text in enumerate(sentences):
                voice, speed = VOICES[i % len(VOICES)]
                h = listener.hear(from_wav(synthesize(text, voice, speed)), "command", fallback=False)
                asked = bool(h.text) and not (h.source == "grammar" and h.confidence >= listener.recognizer.threshold)
                right = bool(h.text) and meaning(kb, h.text) == meaning(kb, text)
                tally.add(text, h.text, right, asked, h.seconds)
                print(f"  {house}: {text!r} -> {h.text!r} ({h.confidence:.2f}{', asked' if asked else ''}"
                      f"{', right' if right else ''})", flush=True)
        rows[house] = tally.row()
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--limit", type=int, default=0, help="only the first N commands (and N/2 answers)")
    ap.add_argument("--general-every", type=int, default=5,
                    help="the general model hears every Nth utterance too: it takes seconds each (0: never)")
    ap.add_argument("--all-conditions", action="store_true",
                    help="every sentence clean and at both noise levels (three times the time)")
    ap.add_argument("--only", choices=["clean", "20", "10"], default=None,
                    help="every sentence in this one condition (clean, 20 or 10 dB SNR)")
    ap.add_argument("--save", default=None, metavar="FILE.json")
    ap.add_argument("--house-sets", action="store_true",
                    help="only the development and held-out sets of the four houses (commands, clean)")
    args = ap.parse_args(argv)
    if args.house_sets:
        for label, sets in (("development", DEV_SETS), ("held out", HELD_OUT_SETS)):
            rows = house_sets(sets)
            print(f"\n{label}: {'house':14} {'n':>4} {'WER':>6} {'right':>6} {'asked':>6} {'none':>6} {'silent':>6} {'mean s':>7}")
            for house, r in rows.items():
                print(f"{'':13}{house:14} {r['n']:4d} {r['wer']:6.1%} {r['right']:6.1%} {r['asked']:6.1%} "
                      f"{r['nothing']:6.1%} {r['silent_wrong']:6d} {r['mean_s']:7.2f}", flush=True)
        return 0
    commands, answers = sentence_sets()
    if args.limit:
        commands, answers = commands[:args.limit], answers[:max(1, args.limit // 2)]
    print(f"{len(commands)} commands, {len(answers)} answers; voices {VOICES}; noise {NOISE}"
          f"{' (each sentence in each)' if args.all_conditions else ' (each sentence in one)'}", flush=True)
    tallies: dict[tuple[str, str, str], Tally] = {}
    heard_log: list[dict] = []
    with tempfile.TemporaryDirectory() as tmp, KnowledgeBase(tmp + "/data") as kb:
        listener = Listener(kb)
        t0 = time.perf_counter()
        listener.grammar("command")
        print(f"command grammar generated and loaded in {time.perf_counter() - t0:.2f} s", flush=True)
        rec = listener.recognizer
        typed = {}
        usable = []
        for c in commands:
            m = meaning(kb, c)
            if not m[1]:
                print(f"  (left out, the typed command is refused: {c!r}: {m[3][:80]})")
                continue
            typed[c] = m
            usable.append(c)
        items = [("command", c, "command") for c in usable] + [("answer", a, e) for e, a in answers]
        for i, (kind, text, listening_for) in enumerate(items):
            voice, speed = VOICES[i % len(VOICES)]
            clean = from_wav(synthesize(text, voice, speed))
            # each sentence once, in one condition (the conditions rotate apart from the voices),
            # unless --all-conditions hears every sentence in every condition
            conditions = NOISE if args.all_conditions else [NOISE[(i // len(VOICES)) % len(NOISE)]]
            if args.only:
                conditions = [None if args.only == "clean" else float(args.only)]
            for snr in conditions:
                audio = clean if snr is None else clean.with_noise(snr, seed=i)
                cond = "clean" if snr is None else f"{snr:g} dB"
                # without the fallback: its hearing is always confirmed (confidence 0), so it
                # only changes what the robot asks, and the general model is measured below
                h = listener.hear(audio, listening_for, fallback=False)
                unasked = h.source == "grammar" and h.confidence >= rec.threshold
                asked = bool(h.text) and not unasked
                if kind == "command":
                    right = bool(h.text) and meaning(kb, h.text) == typed[text]
                else:
                    right = bool(h.text) and answer_meaning(h.text, listening_for) == answer_meaning(text, listening_for)
                tallies.setdefault((kind, "grammar", cond), Tally()).add(text, h.text, right, asked, h.seconds)
                heard_log.append({"kind": kind, "said": text, "voice": voice, "speed": speed, "noise": cond,
                                  "heard": h.text, "confidence": round(h.confidence, 3), "right": right,
                                  "asked": asked, "seconds": round(h.seconds, 3),
                                  "hypotheses": list(getattr(h, "hypotheses", ()))})
                if args.general_every and i % args.general_every == 0:
                    t = time.perf_counter()
                    g = _general(rec, audio)
                    dt = time.perf_counter() - t
                    right_g = (bool(g) and (meaning(kb, g) == typed[text] if kind == "command"
                                            else answer_meaning(g, listening_for) == answer_meaning(text, listening_for)))
                    # the general model has no confidence to ask by: what it heard is acted on
                    tallies.setdefault((kind, "general", cond), Tally()).add(text, g, right_g, False, dt)
            if i % 20 == 0:
                print(f"  {i + 1}/{len(items)} ...", flush=True)
    rows = {f"{k[0]} / {k[1]} / {k[2]}": t.row() for k, t in sorted(tallies.items())}
    print()
    print(f"{'kind / model / noise':32} {'n':>4} {'WER':>6} {'sent':>6} {'right':>6} {'asked':>6} "
          f"{'none':>6} {'silent':>6} {'mean s':>7} {'med s':>6} {'p90 s':>6}")
    for name, r in rows.items():
        print(f"{name:32} {r['n']:4d} {r['wer']:6.1%} {r['sentence_acc']:6.1%} {r['right']:6.1%} "
              f"{r['asked']:6.1%} {r['nothing']:6.1%} {r['silent_wrong']:6d} {r['mean_s']:7.2f} "
              f"{r['median_s']:6.2f} {r['p90_s']:6.2f}")
    g, c = rows.get("command / general / clean"), rows.get("command / grammar / clean")
    if g and c:
        print(f"\nrecognition time per command, clean: grammar {c['mean_s']:.2f} s, general model {g['mean_s']:.2f} s "
              f"(ratio general/grammar {g['mean_s'] / c['mean_s']:.1f}x)")
    if args.save:
        with open(args.save, "w", encoding="utf-8") as f:
            json.dump({"rows": rows, "voices": VOICES, "noise": NOISE, "commands": len(usable),
                       "answers": len(answers), "hearings": heard_log}, f, indent=2)
    return 0


def _general(rec, audio: Audio) -> str:
    """What the general model alone hears (the same per-utterance normalisation)."""
    x = floored(audio.padded())
    with rec._lock:
        return rec._decode(x, None)


if __name__ == "__main__":
    sys.exit(main())
