#!/usr/bin/env python3
"""The gRPC service's overhead: DL query latency and throughput, over gRPC and in-process.

Runs the same DL query (the knowledge benchmark's, on the thesis house)

* in-process, through the knowledge facade, with 1, 4 and 16 threads — the peer;
* over gRPC against a real ``homekb serve`` on 127.0.0.1, with 1, 4 and 16 concurrent
  clients (each its own channel, calls back to back), next to gRPC's own floor on the same
  server (the standard health check, which does no work) —

each both with the server's answer cache (the default) and without it
(``--no-answer-cache``), and prints p50 / p99 latency, throughput, and the ratios
gRPC / in-process. Aims: p99 under 10 ms and over 1,000 queries a second.

    .venv/bin/python bench/bench_service.py            # about a minute and a half
    .venv/bin/python bench/bench_service.py --quick    # about half a minute
    .venv/bin/python bench/bench_service.py --queries 5000 --clients 1,4,16 --save out.json
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HOMEKB = ROOT / ".venv" / "bin" / "homekb"
QUERIES = {
    "restriction": "Drink and (hasDefaultLocation some Table)",
    "value": "HumanScaleObject and (locatedIn value kitchen)",
}


@dataclass
class Run:
    """One measured configuration."""

    query: str
    where: str          # in-process | grpc
    cache: bool
    clients: int
    queries: int
    seconds: float
    p50_ms: float
    p99_ms: float

    @property
    def qps(self) -> float:
        return self.queries / self.seconds


def percentile(sorted_values: list[float], q: float) -> float:
    if not sorted_values:
        return float("nan")
    i = min(len(sorted_values) - 1, max(0, round(q * (len(sorted_values) - 1))))
    return sorted_values[i]


def closed_loop(make_caller, clients: int, total: int, warmup: int) -> tuple[list[float], float]:
    """``clients`` threads each calling back to back until ``total`` calls are done;
    returns every call's latency (s) and the wall time of the measured part."""
    callers = [make_caller() for _ in range(clients)]
    for c in callers:
        for _ in range(max(1, warmup // clients)):
            c()
    per = [total // clients + (1 if i < total % clients else 0) for i in range(clients)]
    latencies: list[list[float]] = [[] for _ in range(clients)]
    start = threading.Barrier(clients + 1)

    def work(i: int) -> None:
        call, out = callers[i], latencies[i]
        start.wait()
        for _ in range(per[i]):
            t0 = time.perf_counter()
            call()
            out.append(time.perf_counter() - t0)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(clients)]
    for t in threads:
        t.start()
    start.wait()
    t0 = time.perf_counter()
    for t in threads:
        t.join()
    wall = time.perf_counter() - t0
    return sorted(x for lat in latencies for x in lat), wall


def measure(label: str, where: str, cache: bool, make_caller, clients: int, total: int, warmup: int) -> Run:
    lat, wall = closed_loop(make_caller, clients, total, warmup)
    run = Run(query=label, where=where, cache=cache, clients=clients, queries=len(lat), seconds=wall,
              p50_ms=percentile(lat, 0.50) * 1e3, p99_ms=percentile(lat, 0.99) * 1e3)
    setting = "-" if where == "grpc no-op" else "cache" if cache else "no cache"
    print(f"  {where:<11} {setting:<8} {clients:>3} clients  "
          f"{run.queries:>6} queries  p50 {run.p50_ms:7.3f} ms  p99 {run.p99_ms:7.3f} ms  "
          f"{run.qps:8.0f} q/s", flush=True)
    return run


# ---------------------------------------------------------------- in-process peer


def in_process(queries: dict[str, str], clients: list[int], total: int, warmup: int) -> list[Run]:
    from homekb.kb.answer_cache import CachingEngine
    from homekb.kb.engine import get_engine
    from homekb.kb.knowledge import KnowledgeBase

    runs = []
    with tempfile.TemporaryDirectory(prefix="bench-service-") as tmp:
        for cache in (True, False):
            engine = CachingEngine(get_engine()) if cache else None
            with KnowledgeBase(Path(tmp) / "data", engine=engine) as kb:
                gc.freeze()  # as the server does after startup: no long collections in the loop
                for label, q in queries.items():
                    expected = kb.ask(q).results
                    for n in clients:
                        def make(q=q):
                            return lambda: kb.ask(q)
                        runs.append(measure(label, "in-process", cache, make, n, total, warmup))
                    assert kb.ask(q).results == expected
    return runs


# ---------------------------------------------------------------- over gRPC


class Server:
    """``homekb serve`` on 127.0.0.1 and a free port, in a data directory of its own."""

    def __init__(self, data_dir: Path, *extra: str) -> None:
        cmd = [str(HOMEKB) if HOMEKB.exists() else sys.executable, *([] if HOMEKB.exists() else ["-m", "homekb.cli"]),
               "serve", "--listen", "127.0.0.1:0", "--data-dir", str(data_dir), *extra]
        env = {k: v for k, v in os.environ.items() if k not in ("HOMEKB_TOKEN", "HOMEKB_SERVER")}
        self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
        for line in self.proc.stdout:
            if "listening on " in line:
                self.address = line.split("listening on ", 1)[1].split()[0]
                break
        else:
            raise SystemExit(f"homekb serve did not start (exit {self.proc.wait()})")
        threading.Thread(target=lambda: [None for _ in self.proc.stdout], daemon=True).start()

    def stop(self) -> None:
        self.proc.terminate()
        self.proc.wait(60)


def over_grpc(queries: dict[str, str], clients: list[int], total: int, warmup: int) -> list[Run]:
    import grpc
    from grpc_health.v1 import health_pb2, health_pb2_grpc

    from homekb.rpc.client import HomekbClient

    runs = []
    with tempfile.TemporaryDirectory(prefix="bench-service-") as tmp:
        for cache in (True, False):
            server = Server(Path(tmp) / ("cache" if cache else "nocache"),
                            *([] if cache else ["--no-answer-cache"]))
            opened: list[HomekbClient] = []
            channels: list[grpc.Channel] = []
            try:
                if cache:  # gRPC's own floor: the standard health check, which does no work
                    for n in clients:
                        def make_noop():
                            channels.append(grpc.insecure_channel(server.address))
                            stub = health_pb2_grpc.HealthStub(channels[-1])
                            request = health_pb2.HealthCheckRequest()
                            return lambda: stub.Check(request, timeout=60)
                        runs.append(measure("no-op", "grpc no-op", False, make_noop, n, total, warmup))
                for label, q in queries.items():
                    for n in clients:
                        def make(q=q):
                            c = HomekbClient(server.address, timeout=60)
                            opened.append(c)
                            return lambda: c.ask(q)
                        runs.append(measure(label, "grpc", cache, make, n, total, warmup))
            finally:
                for c in opened:
                    c.close()
                for ch in channels:
                    ch.close()
                server.stop()
    return runs


# ---------------------------------------------------------------- report


def report(runs: list[Run]) -> None:
    by = {(r.query, r.where, r.cache, r.clients): r for r in runs}
    print("\nService overhead: gRPC against in-process, same query, same cache setting")
    print(f"  {'query':<12} {'cache':<8} {'clients':>7}  {'p50 grpc/in':>11}  {'p99 grpc/in':>11}  "
          f"{'q/s in/grpc':>11}")
    for (query, where, cache, clients), r in sorted(by.items()):
        if where != "grpc" or (query, "in-process", cache, clients) not in by:
            continue
        peer = by[(query, "in-process", cache, clients)]
        print(f"  {query:<12} {'cache' if cache else 'no cache':<8} {clients:>7}  "
              f"{r.p50_ms / peer.p50_ms:11.2f}  {r.p99_ms / peer.p99_ms:11.2f}  {peer.qps / r.qps:11.2f}")
    noop = {r.clients: r for r in runs if r.where == "grpc no-op"}
    if noop:
        print("\ngRPC's own floor (health check, no work) and the DL query with the cache, same server:")
        for r in runs:
            if r.where == "grpc" and r.cache and r.clients in noop:
                n = noop[r.clients]
                print(f"  {r.query:<12} {r.clients:>3} clients: p50 {r.p50_ms / n.p50_ms:5.2f}x, "
                      f"q/s {r.qps / n.qps:5.2f}x the no-op's ({n.p50_ms:.3f} ms, {n.qps:.0f} q/s)")
    print("\nAims over gRPC (p99 under 10 ms, over 1,000 queries a second):")
    for r in runs:
        if r.where == "grpc":
            print(f"  {r.query:<12} {'cache' if r.cache else 'no cache':<8} {r.clients:>3} clients: "
                  f"p99 {r.p99_ms:6.2f} ms {'ok' if r.p99_ms < 10 else 'MISSED'}, "
                  f"{r.qps:6.0f} q/s {'ok' if r.qps > 1000 else 'MISSED'}")
    engine = [r for r in runs if r.where == "in-process" and not r.cache]
    if engine:
        best = max(engine, key=lambda r: r.qps)
        print(f"\nThe reasoner alone (in-process, no cache) peaks at {best.qps:.0f} q/s "
              f"({best.query}, {best.clients} threads): every call crosses to the engine's one "
              "thread, so without the cache no number of clients gets past that.")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer queries per configuration")
    parser.add_argument("--queries", type=int, default=None, help="queries per configuration")
    parser.add_argument("--clients", default="1,4,16", help="concurrent clients, comma-separated")
    parser.add_argument("--only", choices=sorted(QUERIES), default=None, help="one query only")
    parser.add_argument("--save", type=Path, default=None, help="write the figures as JSON")
    args = parser.parse_args()
    total = args.queries or (600 if args.quick else 2000)
    warmup = 50 if args.quick else 200
    clients = [int(c) for c in args.clients.split(",")]
    queries = {args.only: QUERIES[args.only]} if args.only else QUERIES
    print(f"homekb service benchmark: {total} queries per configuration, clients {clients}, "
          f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f} (other work on the "
          "machine shows in the tails)")
    for label, q in queries.items():
        print(f"  {label}: {q}")
    print("\nin-process (the knowledge facade, the peer):")
    runs = in_process(queries, clients, total, warmup)
    print("\nover gRPC (homekb serve on 127.0.0.1; clients in this process, one channel each):")
    runs += over_grpc(queries, clients, total, warmup)
    report(runs)
    print(f"\nload average at the end: {os.getloadavg()[0]:.2f}")
    if args.save:
        args.save.write_text(json.dumps([asdict(r) | {"qps": r.qps} for r in runs], indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
