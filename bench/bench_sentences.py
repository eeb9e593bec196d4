"""The sentence set as a benchmark: accuracy per kind, misreads, and time per sentence.

Runs every case of tests/dialog/sentences/*.yaml (the same as tests/dialog/test_sentence_set.py)
and prints, per kind (command, question, answer, statement, out_of_scope): right, refused,
misread, wrong, accuracy; then text-to-result latency p50 / p99 per kind, over all cases and
over the thesis house alone. ``--show`` lists every case that is not right.

    .venv/bin/python bench/bench_sentences.py [--show] [--house NAME]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "server"))

from homekb.testing.sentences import Tally, load_cases, run_cases  # noqa: E402


def _pct(values: list[float], q: float) -> float:
    values = sorted(values)
    return values[min(len(values) - 1, int(q * len(values)))] * 1000


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--show", action="store_true", help="list every case that is not right")
    ap.add_argument("--house", default=None, help="only this house's cases")
    args = ap.parse_args()
    cases = [c for c in load_cases() if args.house in (None, c.house)]
    tally = Tally()
    times: dict[str, list[float]] = {}
    thesis: list[float] = []
    misses = []
    with tempfile.TemporaryDirectory(prefix="homekb-sentences-") as tmp:
        for outcome in run_cases(cases, Path(tmp)):
            tally.add(outcome)
            # a case's time per sentence (conversations say several)
            per = outcome.seconds / len(outcome.case.say)
            times.setdefault(outcome.case.kind, []).append(per)
            if outcome.case.house == "thesis_house":
                thesis.append(per)
            if outcome.verdict.status != "right":
                misses.append(outcome)
    print(f"{len(cases)} cases in {len({c.house for c in cases})} houses")
    print(f"{'kind':<13}{'cases':>6}{'right':>7}{'refused':>9}{'misread':>9}{'wrong':>7}{'accuracy':>10}"
          f"{'p50 ms':>9}{'p99 ms':>9}")
    total = right = 0
    for kind, per in tally.counts.items():
        n = sum(per.values())
        total += n
        right += per["right"]
        print(f"{kind:<13}{n:>6}{per['right']:>7}{per['refused']:>9}{per['misread']:>9}{per['wrong']:>7}"
              f"{100 * per['right'] / n:>9.1f}%{_pct(times[kind], .5):>9.1f}{_pct(times[kind], .99):>9.1f}")
    if total:
        misread = sum(p["misread"] for p in tally.counts.values())
        print(f"{'all':<13}{total:>6}{right:>7}{'':>9}{misread:>9}{'':>7}{100 * right / total:>9.1f}%")
    if thesis:
        print(f"thesis house: p50 {statistics.median(thesis) * 1000:.1f} ms per sentence over {len(thesis)} cases")
    if args.show:
        for o in misses:
            print(f"  {o.verdict.status:<8} {o.case.where}: {o.case.text!r}: {o.verdict.why}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
