#!/usr/bin/env python3
"""Mixed load on a real server: queries, writes and dialogs from many clients at once.

Against ``homekb serve`` on 127.0.0.1 (the thesis house), ``--clients`` threads (each
its own channel) call back to back for ``--seconds``: 80 % queries (a DL query, the
query language, a class's individuals, a name check), 15 % writes (a fact about an
individual of the client's own; every third one read back at once by the same client,
which must see it: a stale answer otherwise), 5 % dialogs ("Find a drink", answered).
Printed: calls a second in all, p50 / p99 per kind, errors, stale answers. The peer, in
the same run against the same server: the same clients with queries only. Then a
10,000-fact write while a probe client asks uncached questions back to back: how much
longer the probe's answers take while the write is checked and journaled.

Aims (issue "never lose an acknowledged write"): >= 500 calls/s, query p99 < 50 ms,
dialog p50 < 1 s, 0 errors, 0 stale answers; the big write delays others < 100 ms.

    .venv/bin/python bench/bench_load.py                 # 60 s mixed + 60 s peer + the big write
    .venv/bin/python bench/bench_load.py --quick         # 10 s each
    .venv/bin/python bench/bench_load.py --clients 50 --seconds 30
"""

from __future__ import annotations

import argparse
import random
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from bench_service import Server, percentile

HW = "https://w3id.org/homekb/world#"


@dataclass
class Tally:
    """One client's record: latencies per kind, errors, stale reads."""

    latency: dict[str, list[float]] = field(default_factory=lambda: {"query": [], "write": [], "dialog": []})
    errors: list[str] = field(default_factory=list)
    stale: int = 0


def client_loop(address: str, index: int, stop: threading.Event, tally: Tally, mix: tuple[float, float]) -> None:
    from homekb.api.types import LiteralValue
    from homekb.rpc.client import HomekbClient

    rng = random.Random(index)
    write_share, dialog_share = mix
    queries = [
        lambda c: c.ask("Drink and (hasDefaultLocation some Table)"),
        lambda c: c.query('instance_of(X, "drink"), is_at(X, P)'),
        lambda c: c.get_individuals_of_class("Cup"),
        lambda c: c.check_individual_exists("mug"),
    ]
    n = 0
    with HomekbClient(address, timeout=120) as c:
        while not stop.is_set():
            r = rng.random()
            kind = "write" if r < write_share else "dialog" if r < write_share + dialog_share else "query"
            t0 = time.perf_counter()
            try:
                if kind == "query":
                    rng.choice(queries)(c)
                elif kind == "dialog":
                    if not c.say("Find a drink", answers=["the milk"]).ok:
                        tally.errors.append("dialog did not end in a plan")
                else:
                    n += 1
                    iri, value = f"{HW}load_{index}_{n}", f"shade {n}"
                    c.assert_facts([(iri, "home:colour", LiteralValue(value))])
                    if n % 3 == 0:
                        rows = c.query(f"triple(<{iri}>, home:colour, V)").rows
                        if [r[0].value for r in rows] != [value]:
                            tally.stale += 1
            except Exception as exc:  # every failure is counted, none stops the client
                tally.errors.append(f"{kind}: {type(exc).__name__}: {exc}"[:200])
                continue
            tally.latency[kind].append(time.perf_counter() - t0)


def run_mix(address: str, clients: int, seconds: float, mix: tuple[float, float], label: str) -> dict:
    stop = threading.Event()
    tallies = [Tally() for _ in range(clients)]
    threads = [threading.Thread(target=client_loop, args=(address, i, stop, tallies[i], mix), daemon=True)
               for i in range(clients)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    time.sleep(seconds)
    stop.set()
    for t in threads:
        t.join(300)
    wall = time.perf_counter() - t0
    out = {"label": label, "clients": clients, "seconds": round(wall, 1)}
    total = 0
    for kind in ("query", "write", "dialog"):
        lat = sorted(x for t in tallies for x in t.latency[kind])
        total += len(lat)
        out[kind] = {"calls": len(lat), "p50_ms": round(percentile(lat, 0.5) * 1e3, 1),
                     "p99_ms": round(percentile(lat, 0.99) * 1e3, 1)}
    out["calls_per_s"] = round(total / wall, 1)
    out["errors"] = sum(len(t.errors) for t in tallies)
    out["stale"] = sum(t.stale for t in tallies)
    first = next((e for t in tallies for e in t.errors), None)
    print(f"  {label:<12} {clients} clients {out['seconds']:5.1f} s  {out['calls_per_s']:7.1f} calls/s  "
          + "  ".join(f"{k} {out[k]['calls']} p50 {out[k]['p50_ms']} p99 {out[k]['p99_ms']} ms"
                      for k in ("query", "write", "dialog") if out[k]["calls"])
          + f"  errors {out['errors']}  stale {out['stale']}" + (f"  (first: {first})" if first else ""),
          flush=True)
    return out


def big_write_delay(address: str, facts: int) -> dict:
    """Probe latency (uncached name checks) before and during a ``facts``-fact write."""
    from homekb.api.types import LiteralValue
    from homekb.rpc.client import HomekbClient

    def probe(client, until: threading.Event | float, out: list[float]) -> None:
        i = 0
        while (not until.is_set()) if isinstance(until, threading.Event) else time.perf_counter() < until:
            i += 1
            t0 = time.perf_counter()
            client.check_individual_exists(f"probe_{i}_{time.monotonic_ns()}")  # a new name: no cache
            out.append(time.perf_counter() - t0)

    with HomekbClient(address, timeout=600) as writer, HomekbClient(address, timeout=600) as prober:
        before: list[float] = []
        probe(prober, time.perf_counter() + 3.0, before)
        done = threading.Event()
        during: list[float] = []
        t = threading.Thread(target=probe, args=(prober, done, during))
        t.start()
        t0 = time.perf_counter()
        writer.assert_facts([(f"{HW}bulk_{i}", "home:colour", LiteralValue(f"bulk {i}")) for i in range(facts)])
        write_s = time.perf_counter() - t0
        done.set()
        t.join()
    before.sort()
    during.sort()
    out = {"facts": facts, "write_s": round(write_s, 2),
           "probe_p50_before_ms": round(percentile(before, 0.5) * 1e3, 2),
           "probe_max_during_ms": round(during[-1] * 1e3, 1) if during else None,
           "probe_calls_during": len(during)}
    out["delay_ms"] = round(out["probe_max_during_ms"] - out["probe_p50_before_ms"], 1) if during else None
    print(f"  big write    {facts} facts in {out['write_s']} s; a probe's answer took up to "
          f"{out['probe_max_during_ms']} ms meanwhile (p50 {out['probe_p50_before_ms']} ms before; "
          f"{len(during)} probe answers during the write)", flush=True)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--clients", type=int, default=20)
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--big-write", type=int, default=10_000, help="facts in the one large write (0: skip)")
    ap.add_argument("--quick", action="store_true", help="10 s per run, a 2,000-fact large write")
    args = ap.parse_args()
    if args.quick:
        args.seconds, args.big_write = 10.0, min(args.big_write, 2_000)
    with tempfile.TemporaryDirectory(prefix="bench-load-") as tmp:
        server = Server(Path(tmp) / "data")
        try:
            print(f"server on {server.address}; {args.clients} clients, {args.seconds:.0f} s per run", flush=True)
            mixed = run_mix(server.address, args.clients, args.seconds, (0.15, 0.05), "mixed")
            peer = run_mix(server.address, args.clients, args.seconds, (0.0, 0.0), "queries only")
            ratio = mixed["calls_per_s"] / peer["calls_per_s"] if peer["calls_per_s"] else float("nan")
            print(f"  ratio mixed / queries-only throughput: {ratio:.2f}")
            if args.big_write:
                big_write_delay(server.address, args.big_write)
        finally:
            server.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
