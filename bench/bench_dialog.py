"""Command interpretation: latency per command and questions per policy.

Runs a set of ambiguous commands over the thesis house, each with a truthful user who
wants one object (answers come from the world file's ground truth), under the
question policy of the thesis (fixed order: class, then an open "where") and ours
(best split: the question that leaves the fewest hypotheses, closed before open).
Prints questions and steps per command for both, the average, their ratio, the
interpretation latency (text to plan, scripted answers) at p50 / p99, and beside it, in
the same run, the latency of questions about the home (text to answer, through a
Conversation as every door uses it; "why" timed after its plan) with their ratio to it;
then, not to tune to those sentences, both over every one-sentence command and question
of the sentence set (all houses; p50 / p99; the first time on a KB just opened and again
on the same KB); then both again over the answer cache that
`homekb serve` runs the KB with.

    .venv/bin/python bench/bench_dialog.py [--repeat 20]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "server"))

from homekb.api.questions import ScriptedUser  # noqa: E402
from homekb.testing.users import TruthfulUser  # noqa: E402
from homekb.dialog.conversation import Conversation  # noqa: E402
from homekb.dialog.interpret import Interpreter  # noqa: E402
from homekb.kb.answer_cache import CachingEngine  # noqa: E402
from homekb.kb.engine import get_engine  # noqa: E402
from homekb.kb.knowledge import KnowledgeBase  # noqa: E402
from homekb.testing.sentences import load_cases, run_cases  # noqa: E402

#: (command, the object the user wants)
COMMANDS = [
    ("Find a drink", "bottle_of_water"),
    ("Find a drink", "milk"),
    ("Bring me the soap", "laundry_soap"),
    ("Bring me the book", "book"),
    ("Find a book", "dictionary"),
    ("Bring me a book from the bedroom", "comic_book"),
    ("Find a toy", "teddy_bear"),
    ("Find a toy in the living room", "teddy_bear"),
    ("Find the hammer", "hammer"),
    ("Find the hammer on the table", "hammer"),
    ("Find the Rubik's cube", "rubiks_cube"),
    ("Bring me the salad bowl", "salad_bowl"),
    ("Bring me a fruit", "orange"),
    ("Find a bottle", "bottle_of_wine"),
    ("Find the wallet", "wallet"),
    ("Find the cellphone", "cellphone"),
    ("Bring me the book from the kitchen", "book"),
    ("Find the makeup", "makeup"),
    ("Bring me the cup", "blue_cup"),
    ("Find a cup", "red_cup"),
    ("Go to the living room and find a toy", "teddy_bear"),
]

#: scripted answers for the latency run (text to plan, no thinking time)
LATENCY = [
    ("Go to the kitchen", []),
    ("Find the bottle of wine in the kitchen", []),
    ("Go to the living room and find a book", []),
    ("Find a drink", ["A bottle of water please"]),
    ("Bring me the book", ["in the bedroom"]),
    ("Go to the living room, take the soda, and place it on the coffee table", []),
]

#: questions about the home for the text-to-answer latency, one or more of each kind
QUESTIONS = [
    "Where is the remote control?",
    "where's the book",
    "Where is the cup?",
    "Where do books go?",
    "What's on the dining table?",
    "what is in the fridge",
    "What's in the kitchen?",
    "Is there any milk?",
    "is there any milk in the bedroom",
    "How many cups are in the kitchen?",
    "how many books are there",
    "What is a cup?",
    "is the milk in the fridge",
]
#: (command, its answers, the question about it): "why" is timed after its plan
WHY = [("Bring me the book", ["in the bedroom"], "Why the shelf?"),
       ("Find the bottle of wine", [], "Why did you go to the kitchen?")]


def pct(xs: list[float], p: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(p / 100 * (len(xs) - 1))))]


def sentence_set_rows(repeat: int) -> None:
    """Text to plan and text to answer over the whole sentence set: p50 / p99 per kind, all
    houses and the thesis house; once as the sentences come first to a KB just opened
    (its tables empty, after one round on another KB that loads what a first sentence
    loads in Python), and again on the same KB, as a robot that has been talked to meets
    them (its tables filled by earlier sentences; no answer cache)."""
    cases = [c for c in load_cases() if c.kind in ("command", "question") and len(c.say) == 1]
    times: dict[tuple[bool, str, str], list[float]] = {}
    rounds = max(1, repeat // 10)
    with tempfile.TemporaryDirectory() as tmp:
        for rep in range(rounds + 1):
            for outcome in run_cases(cases, Path(tmp) / str(rep), rounds=2):
                if rep:
                    key = (outcome.round > 0, outcome.case.kind, outcome.case.house)
                    times.setdefault(key, []).append(outcome.seconds * 1000)
    print(f"\nthe sentence set ({len(cases)} one-sentence commands and questions, {rounds} round(s), uncached):")
    for warm, when in ((False, "first time on a KB just opened"), (True, "again on the same KB")):
        print(f"  {when}:")
        for kind, label in (("command", "text to plan"), ("question", "text to answer")):
            every = [t for (w, k, _h), ts in times.items() if w == warm and k == kind for t in ts]
            thesis = times.get((warm, kind, "thesis_house"), [])
            print(f"    {label:<15} all houses: p50 {pct(every, 50):.1f} ms, p99 {pct(every, 99):.1f} ms "
                  f"({len(every)} runs); thesis house: p50 {pct(thesis, 50):.1f} ms, "
                  f"p99 {pct(thesis, 99):.1f} ms ({len(thesis)} runs)")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=20, help="runs per command for latency")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp, KnowledgeBase(Path(tmp) / "data") as kb:
        world = kb.world
        print(f"{'command':<42} {'target':<16} {'fixed q':>7} {'best q':>6} {'fixed steps':>11} {'best steps':>10}")
        totals = {"fixed": [], "best": []}
        steps = {"fixed": [], "best": []}
        for text, target in COMMANDS:
            row = {}
            for policy in ("fixed", "best"):
                user = TruthfulUser(world, target)
                result = Interpreter(kb, policy=policy).run(text, user)
                chosen = next((s.obj for s in result.plan if s.action == "find"), None)
                ok = result.ok and chosen is not None and (chosen.name == target or chosen.name not in
                                                           {o.id for o in world.objects})
                q = len(user.asked)
                row[policy] = (q, sum(result.record.counts().values()), ok)
                totals[policy].append(q)
                steps[policy].append(sum(result.record.counts().values()))
            f, b = row["fixed"], row["best"]
            mark = "" if f[2] and b[2] else "  (!)"
            print(f"{text:<42} {target:<16} {f[0]:>7} {b[0]:>6} {f[1]:>11} {b[1]:>10}{mark}")
        mf, mb = statistics.mean(totals["fixed"]), statistics.mean(totals["best"])
        print(f"\naverage questions per command: fixed (thesis order) {mf:.2f}, best split {mb:.2f}, "
              f"ratio best/fixed {mb / mf:.2f}")
        print(f"average steps per command:     fixed {statistics.mean(steps['fixed']):.2f}, "
              f"best {statistics.mean(steps['best']):.2f}")

        times = []
        interp = Interpreter(kb)
        for _ in range(args.repeat):
            for text, answers in LATENCY:
                t = time.perf_counter()
                result = interp.run(text, ScriptedUser(list(answers)))
                times.append((time.perf_counter() - t) * 1000)
                assert result.ok, (text, result.message)
        print(f"\ninterpretation latency (text to plan, {len(times)} runs of {len(LATENCY)} commands): "
              f"p50 {pct(times, 50):.1f} ms, p99 {pct(times, 99):.1f} ms, mean {statistics.mean(times):.1f} ms")
        # the same commands as every door says them: through a conversation, whose other
        # readers (questions, memory) are offered each sentence first
        talked = []
        for _ in range(args.repeat):
            for text, answers in LATENCY:
                t = time.perf_counter()
                result = Conversation(kb).say(text, ScriptedUser(list(answers)))
                talked.append((time.perf_counter() - t) * 1000)
                assert result.ok and result.kind == "command", (text, result.message)
        print(f"  through a conversation: p50 {pct(talked, 50):.1f} ms, p99 {pct(talked, 99):.1f} ms; "
              f"ratio of p50s conversation/interpreter {pct(talked, 50) / pct(times, 50):.2f}")

        answers: dict[str, list[float]] = {}
        for text in QUESTIONS:  # once first: WordNet's glosses load on the first "what is"
            Conversation(kb).say(text, ScriptedUser([]))
        for _ in range(args.repeat):
            for text in QUESTIONS:
                t = time.perf_counter()
                result = Conversation(kb).say(text, ScriptedUser([]))
                answers.setdefault(result.answer.kind if result.answer else "?", []).append(
                    (time.perf_counter() - t) * 1000)
                assert result.kind == "question" and result.ok, (text, result.message)
            for command, said, question in WHY:
                conversation = Conversation(kb)
                conversation.say(command, ScriptedUser(list(said)))
                t = time.perf_counter()
                result = conversation.say(question, ScriptedUser([]))
                answers.setdefault("why", []).append((time.perf_counter() - t) * 1000)
                assert result.ok and result.answer.kind == "why", (question, result.message)
        every = [x for xs in answers.values() for x in xs]
        print(f"question latency (text to answer, {len(every)} runs of {len(QUESTIONS) + len(WHY)} questions): "
              f"p50 {pct(every, 50):.1f} ms, p99 {pct(every, 99):.1f} ms, mean {statistics.mean(every):.1f} ms; "
              f"ratio of p50s answer/plan {pct(every, 50) / pct(times, 50):.2f}")
        print("  p50 by kind: " + ", ".join(f"{k} {pct(v, 50):.1f} ms" for k, v in sorted(answers.items())))
    # not tuned to the sentences above: every one-sentence command and question of the
    # sentence set (tests/dialog/sentences, all houses), its scripted answers given, uncached
    sentence_set_rows(args.repeat)
    # the same, as `homekb serve` runs it: the KB over the answer cache (kb/answer_cache.py),
    # which a dialog's reads fill and only a write empties
    with tempfile.TemporaryDirectory() as tmp, \
            KnowledgeBase(Path(tmp) / "data", engine=CachingEngine(get_engine())) as kb:
        cached_plan, cached_answer = [], []
        for rep in range(args.repeat + 1):  # the first round fills the cache
            for text, answers_said in LATENCY:
                t = time.perf_counter()
                result = Conversation(kb).say(text, ScriptedUser(list(answers_said)))
                if rep:
                    cached_plan.append((time.perf_counter() - t) * 1000)
                assert result.ok, (text, result.message)
            for text in QUESTIONS:
                t = time.perf_counter()
                result = Conversation(kb).say(text, ScriptedUser([]))
                if rep:
                    cached_answer.append((time.perf_counter() - t) * 1000)
                assert result.ok, (text, result.message)
    print(f"\nwith the server's answer cache: text to plan p50 {pct(cached_plan, 50):.1f} ms "
          f"(p99 {pct(cached_plan, 99):.1f}), text to answer p50 {pct(cached_answer, 50):.1f} ms "
          f"(p99 {pct(cached_answer, 99):.1f}); ratio of p50s to uncached: plan "
          f"{pct(cached_plan, 50) / pct(talked, 50):.2f}, answer {pct(cached_answer, 50) / pct(every, 50):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
