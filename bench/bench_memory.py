#!/usr/bin/env python3
"""The memory benchmark (issue 16): 10^5 observations in the KB, then queries over history.

One run, two stores of the thesis house, each in its own subprocess (one SWI-Prolog each,
RSS its own):

* ``memory``: every observation goes through ``KnowledgeBase.remember`` (batches of
  ``--batch``, one journaled write each): sightings by the robot and some claims by the
  user, of the house's graspable objects moving between furniture (an object moves with
  probability ``--move``, else it is seen again where it was). Then the history queries,
  each with random arguments (so no answer is repeated): ``where_was`` (object, time),
  ``last_seen``, ``history`` (last 20), ``seen_at`` (a furniture, a one-hour window),
  ``beliefs``, and ``facts`` (what the plans read: the now place, ranked); then
  ``compact_history`` of everything older than the last tenth of the run, and the same
  queries again; in both phases also ``where_was`` right after a sighting of the same
  object (what a robot that looks as it goes pays: that object's index is rebuilt).
* ``now-only`` (the peer): the store as it was before memory: the same observations
  applied as the robot did (the old place retracted, the new one asserted in the
  observations graph: ``retract_triples`` + ``assert_triples``, batched the same way), and
  the only question it can answer, where an object is now (``known_locations``, and
  ``facts``).

It prints the write rate, triples, RSS, journal size, p50 / p95 of each query, and the
ratio of the memory store's where-was and facts to the peer's where-is-now.

``--episodes`` runs the moving-objects episodes instead (``episodes/moving/*.yaml``: a
simulated person moves things between commands, sometimes says so) in pybullet, once with
memory and once as the robot that keeps only "now" (``homekb_sim.reasoner.Reasoner(memory=
False)``: sightings overwrite, statements are not taken, no history), and prints per
command the questions asked, the furniture looked at and the looks that missed.

    .venv/bin/python bench/bench_memory.py                       # 10^5 observations
    .venv/bin/python bench/bench_memory.py --observations 20000  # quicker
    .venv/bin/python bench/bench_memory.py --episodes            # moving objects in pybullet

Observations are one every ``--interval`` seconds (default 60: 10^5 of them span ten weeks).
The now-only store takes ``--peer-observations`` (default 20,000): its size does not grow
with them, so neither do its query times. The children run with a reasoning budget of
600 s a request (``HOMEKB_QUERY_SECONDS``): a write of 1,000 events on a loaded machine may
pass the default 60 s, and the benchmark measures, it does not stop.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HW = "https://w3id.org/homekb/world#"
HOME = "https://w3id.org/homekb/ontology#"


def rss_mb() -> float:
    """This process's peak resident set (SWI-Prolog runs inside it), in MB."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def dir_mb(path: Path) -> float:
    return sum(f.stat().st_size for f in path.rglob("*") if f.is_file()) / 1e6


def timed(fn, calls: list[tuple]) -> dict[str, float]:
    ms = []
    for args in calls:
        t0 = time.perf_counter()
        fn(*args)
        ms.append((time.perf_counter() - t0) * 1000)
    ms.sort()
    return {"p50": statistics.median(ms), "p95": ms[int(len(ms) * 0.95) - 1], "n": len(ms)}


def scenario(kb, n: int, move: float, said: float, seed: int, start: float, interval: float = 60.0):
    """The objects, the furniture, and n observations (object, furniture, relation, source, t)."""
    objects = [e.iri for e in kb.ask("GraspableObject").results]
    holders = [e.iri for e in kb.ask("Furniture").results]
    rng = random.Random(seed)
    where = {o: rng.choice(holders) for o in objects}
    events = []
    for i in range(n):
        o = rng.choice(objects)
        if rng.random() < move:
            where[o] = rng.choice(holders)
        source = "said" if rng.random() < said else "saw"
        events.append((o, where[o], "on", source, start + i * interval))
    return objects, holders, events


def run_memory(args) -> dict:
    from homekb.api.memory import PlaceEvent
    from homekb.kb.knowledge import KnowledgeBase

    data = Path(args.data) / "memory"
    out: dict = {"store": "memory"}
    with KnowledgeBase(data) as kb:
        start = time.time() - args.observations * args.interval - 3600
        objects, holders, events = scenario(kb, args.observations, args.move, args.said, args.seed, start,
                                            args.interval)
        t0 = time.perf_counter()
        for i in range(0, len(events), args.batch):
            kb.remember([PlaceEvent(f"<{o}>", f"<{p}>", r, s, at=t) for o, p, r, s, t in events[i:i + args.batch]])
        out["write_s"] = time.perf_counter() - t0
        out["triples"] = kb.stats().triples
        out["memory_triples"] = next((g.triples for g in kb.graphs() if g.graph == "memory"), 0)
        out["rss_mb"] = rss_mb()
        out["disk_mb"] = dir_mb(data)
        end = start + args.observations * args.interval
        rng = random.Random(args.seed + 1)
        out["placements"] = sum(len(kb.history(f"<{o}>", limit=100_000)) for o in objects)

        def queries() -> dict:
            q = {}
            pick = lambda: f"<{rng.choice(objects)}>"  # noqa: E731
            q["where_was"] = timed(kb.where_was, [(pick(), rng.uniform(start, end)) for _ in range(args.queries)])
            q["last_seen"] = timed(kb.last_seen, [(pick(),) for _ in range(args.queries)])
            q["history_20"] = timed(kb.history, [(pick(), 20) for _ in range(args.queries)])
            q["seen_at_1h"] = timed(kb.seen_at, [(f"<{rng.choice(holders)}>", t, t + 3600) for t in
                                                  (rng.uniform(start, end - 3600) for _ in range(args.queries))])
            q["beliefs"] = timed(kb.beliefs, [(pick(),) for _ in range(args.queries)])
            q["facts"] = timed(lambda o: kb.facts([o[1:-1]]), [(pick(),) for _ in range(args.queries)])
            return q

        def after_write(n: int) -> dict[str, float]:
            """A robot writes as it looks: a query right after a sighting of the same object
            pays for that object's index, rebuilt from its placements (prolog/kb_memory.pl)."""
            ms = []
            for _ in range(n):
                o, p = f"<{rng.choice(objects)}>", f"<{rng.choice(holders)}>"
                written[0] += 1
                kb.remember([PlaceEvent(o, p, "on", "saw", at=end + 60 * written[0])])
                t0 = time.perf_counter()
                kb.where_was(o, end)
                ms.append((time.perf_counter() - t0) * 1000)
            ms.sort()
            return {"p50": statistics.median(ms), "p95": ms[int(len(ms) * 0.95) - 1], "n": len(ms)}

        written = [0]
        out["queries"] = queries()
        out["after_write"] = after_write(30)
        t0 = time.perf_counter()
        done = kb.compact_history(before=end - args.observations / 10)
        kb.compact()
        out["compact_s"] = time.perf_counter() - t0
        out["folded"], out["summaries"] = done.folded, done.summaries
        out["placements_after"] = sum(len(kb.history(f"<{o}>", limit=100_000)) for o in objects)
        out["memory_triples_after"] = next((g.triples for g in kb.graphs() if g.graph == "memory"), 0)
        out["disk_mb_after"] = dir_mb(data)
        out["queries_after"] = queries()
        out["after_write_after"] = after_write(30)
    return out


def run_now_only(args) -> dict:
    from homekb.kb.knowledge import KnowledgeBase

    data = Path(args.data) / "now-only"
    out: dict = {"store": "now-only"}
    props = {"on": HOME + "isOn", "in": HOME + "isInside"}
    with KnowledgeBase(data) as kb:
        n = min(args.observations, args.peer_observations)
        start = time.time() - n * args.interval - 3600
        objects, holders, events = scenario(kb, n, args.move, args.said, args.seed, start, args.interval)
        out["observations"] = n
        now = {o: None for o in objects}
        t0 = time.perf_counter()
        for i in range(0, len(events), args.batch):
            retract, state = [], []
            for o, p, r, _, _ in events[i:i + args.batch]:       # as write_observations did
                if now[o] == p:
                    continue
                retract += [(f"<{o}>", f"<{prop}>", f"<{old}>") for prop in props.values()
                            for old in ([now[o]] if now[o] else [])]
                state = [s for s in state if s[0] != f"<{o}>"] + [(f"<{o}>", f"<{props[r]}>", f"<{p}>")]
                now[o] = p
            if retract:
                kb.retract_triples(retract)
            if state:
                kb.assert_triples(state)
        out["write_s"] = time.perf_counter() - t0
        out["triples"] = kb.stats().triples
        out["rss_mb"] = rss_mb()
        out["disk_mb"] = dir_mb(data)
        rng = random.Random(args.seed + 1)
        pick = lambda: f"<{rng.choice(objects)}>"  # noqa: E731
        out["queries"] = {
            "known_locations": timed(kb.known_locations, [(pick(),) for _ in range(args.queries)]),
            "facts": timed(lambda o: kb.facts([o[1:-1]]), [(pick(),) for _ in range(args.queries)]),
        }
    return out


def child(store: str, args) -> dict:
    cmd = [sys.executable, __file__, "--store", store, "--json", "--data", args.data,
           "--observations", str(args.observations), "--batch", str(args.batch), "--move", str(args.move),
           "--said", str(args.said), "--seed", str(args.seed), "--queries", str(args.queries),
           "--interval", str(args.interval), "--peer-observations", str(args.peer_observations)]
    proc = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=str(ROOT / "server"),
                                    HOMEKB_QUERY_SECONDS=os.environ.get("HOMEKB_QUERY_SECONDS", "600")))
    if proc.returncode != 0:
        raise SystemExit(f"{store} failed:\n{proc.stderr[-3000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def report(mem: dict, peer: dict, args) -> None:
    n = args.observations
    print(f"homekb memory benchmark: {n:,} observations of the thesis house's objects, one every "
          f"{args.interval:g} s (move {args.move:.0%}, claims {args.said:.0%}, batches of {args.batch}); "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores\n")
    print(f"{'':28}{'memory':>14}{'now-only':>14}")
    print(f"{'observations':28}{n:>14,}{peer['observations']:>14,}")
    print(f"{'write (obs/s)':28}{n / mem['write_s']:>14,.0f}{peer['observations'] / peer['write_s']:>14,.0f}")
    print(f"{'triples':28}{mem['triples']:>14,}{peer['triples']:>14,}")
    print(f"{'  of them memory graph':28}{mem['memory_triples']:>14,}{'-':>14}")
    print(f"{'placements':28}{mem['placements']:>14,}{'-':>14}")
    print(f"{'peak RSS (MB)':28}{mem['rss_mb']:>14,.0f}{peer['rss_mb']:>14,.0f}")
    print(f"{'store on disk (MB)':28}{mem['disk_mb']:>14,.1f}{peer['disk_mb']:>14,.1f}")
    print("\nqueries, ms (p50 / p95), each with random arguments:")
    for name, q in mem["queries"].items():
        after = mem["queries_after"][name]
        print(f"  {name:24}{q['p50']:8.2f} /{q['p95']:7.2f}   after compaction {after['p50']:7.2f} /{after['p95']:7.2f}")
    for name, q in peer["queries"].items():
        print(f"  now-only {name:15}{q['p50']:8.2f} /{q['p95']:7.2f}")
    w, wa = mem["after_write"], mem["after_write_after"]
    print(f"  {'where_was after a write':24}{w['p50']:8.2f} /{w['p95']:7.2f}   after compaction {wa['p50']:7.2f} /"
          f"{wa['p95']:7.2f}   (right after a sighting of the same object: its index rebuilt)")
    print(f"\ncompaction of placements ended before the last tenth: {mem['folded']:,} folded into "
          f"{mem['summaries']:,} summaries in {mem['compact_s']:.1f} s; placements {mem['placements']:,} -> "
          f"{mem['placements_after']:,}, memory triples {mem['memory_triples']:,} -> {mem['memory_triples_after']:,}, "
          f"disk {mem['disk_mb']:.1f} -> {mem['disk_mb_after']:.1f} MB")
    ww, peer_now = mem["queries"]["where_was"]["p50"], peer["queries"]["known_locations"]["p50"]
    print(f"\nratio where_was (history) / known_locations (now-only): {ww / peer_now:.2f}; "
          f"facts with memory / facts now-only: {mem['queries']['facts']['p50'] / peer['queries']['facts']['p50']:.2f}")
    worst = max(q["p50"] for phase in ("queries", "queries_after") for q in mem[phase].values())
    print(f"aim: history queries p50 < 5 ms, before and after compaction: "
          f"{'met' if worst < 5 else 'NOT met'} (slowest p50 {worst:.2f} ms)")


def run_episodes() -> None:
    from homekb_sim.episode import load_episode
    from homekb_sim.runner import run_episode

    files = sorted((ROOT / "episodes" / "moving").glob("*.yaml"))
    totals = {True: [0, 0, 0, 0], False: [0, 0, 0, 0]}   # asks, looks, missed looks, commands ok
    print("moving-objects episodes: per command, questions asked / looks / looks that missed\n")
    print(f"{'episode':24}{'#':>3}  {'moved / told':34}{'memory':>14}{'now-only':>14}")
    for f in files:
        episode = load_episode(f)
        runs = {m: run_episode(episode, memory=m) for m in (True, False)}
        for i, command in enumerate(episode.commands):
            cells = []
            for m in (True, False):
                c = runs[m].commands[i]
                steps = [s.description for s in c.interpretation.record.steps]
                asks = sum(1 for s in c.interpretation.record.steps if s.kind == "ask")
                looks = sum(1 for t in steps if t.startswith("Look at"))
                missed = looks - (1 if c.execution.found else 0)
                t = totals[m]
                t[0] += asks
                t[1] += looks
                t[2] += missed
                t[3] += int(c.ok)
                cells.append(f"{asks} / {looks} / {missed}" + ("" if c.ok else " FAIL"))
            what = ", ".join(f"{o}->{p}" for o, p in command.moves) + (" (told)" if command.tell else "")
            print(f"{episode.name[:24]:24}{i + 1:>3}  {what[:34]:34}{cells[0]:>14}{cells[1]:>14}")
    n = sum(len(load_episode(f).commands) for f in files)
    for m, name in ((True, "memory"), (False, "now-only")):
        a, lk, ms, ok = totals[m]
        print(f"\n{name:9} questions {a}, looks {lk}, missed looks {ms}, commands done {ok} of {n}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--observations", type=int, default=100_000)
    ap.add_argument("--batch", type=int, default=1000)
    ap.add_argument("--move", type=float, default=0.3, help="probability an observed object has moved")
    ap.add_argument("--said", type=float, default=0.1, help="share of claims by the user")
    ap.add_argument("--queries", type=int, default=300)
    ap.add_argument("--interval", type=float, default=60.0, help="seconds between two observations")
    ap.add_argument("--peer-observations", type=int, default=20_000,
                    help="observations the now-only store takes (its size does not grow with them)")
    ap.add_argument("--seed", type=int, default=16)
    ap.add_argument("--data", default=None)
    ap.add_argument("--store", choices=("memory", "now-only"))
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--episodes", action="store_true", help="the moving-objects episodes, memory against now-only")
    args = ap.parse_args()
    if args.episodes:
        run_episodes()
        return
    if args.store:
        print(json.dumps(run_memory(args) if args.store == "memory" else run_now_only(args)))
        return
    with tempfile.TemporaryDirectory() as tmp:
        args.data = args.data or tmp
        mem = child("memory", args)
        peer = child("now-only", args)
    report(mem, peer, args)


if __name__ == "__main__":
    main()
