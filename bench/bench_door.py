#!/usr/bin/env python3
"""Where a trivial call's time goes: the door into Prolog, piece by piece.

A question such as ``individual_belongs_to_class(<a mug>, SpatialThing)`` costs the
reasoner a few microseconds; the rest is the crossing. This measures each piece on the
thesis house, in one process:

* ``prolog``: ``homekb_api:api/3`` called in a loop inside Prolog, timed there (JSON in,
  the method, JSON out): what the crossing cannot remove;
* ``door``: the same request through ``homekb.kb.prolog_door.PrologDoor`` (SWI-Prolog's C
  interface, UTF-8 text in and out), the crossing writes use;
* ``prolog (term)`` and ``door (term)``: the same with the arguments given as the term
  JSON reading makes (``homekb_api:api_term/4``, the door building it from
  ``prolog_door.Args``), the crossing reads use;
* ``pyswip Query`` (the peer): the same request through pyswip's ``Query`` of
  ``Functor``s and ``Variable``s, the crossing the engine used before;
* ``hand-off``: a request handed to another Python thread through a queue and answered
  through a future, as the engine's callers do (no Prolog in it);
* ``json``: encoding the request and decoding the answer in Python.

Then ``facade`` (a subprocess, so that Prolog there starts on the engine's own thread):
the whole call as a user makes it, ``KnowledgeBase.individual_belongs_to_class``.
The ratio printed is the peer's time over the door's. bench_kb.py compares the facade's
trivial call with rdflib's and reasonable's.

    .venv/bin/python bench/bench_door.py            # about 20 s
    .venv/bin/python bench/bench_door.py --runs 20000
"""

from __future__ import annotations

import argparse
import json
import queue
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import Future
from pathlib import Path
from typing import Callable

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "server"))
KR = "http://knowrob.org/kb/knowrob.owl#"


def p50_us(fn: Callable[[], object], runs: int) -> float:
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times) * 1e6


def thesis_turtle() -> str:
    from homekb.paths import DEFAULT_WORLD
    from homekb.world import default_class_resolver, load_world, world_turtle

    return world_turtle(load_world(DEFAULT_WORLD, default_class_resolver()))


def request(individual: str) -> bytes:
    return json.dumps({"m": "individual_belongs_to_class",
                       "a": {"individual": {"iri": individual}, "class": {"iri": KR + "SpatialThing"}}}).encode()


def in_process(runs: int) -> dict[str, float]:
    """Every piece but the facade, with Prolog started on this (the main) thread."""
    from pyswip import Functor, Prolog, Query, Variable
    from pyswip.core import PL_new_term_ref, PL_put_chars
    from pyswip.easy import Term

    from homekb.kb.prolog_door import Args, PrologDoor
    from homekb.paths import ONTOLOGY_DIR, PROLOG_DIR

    prolog = Prolog()
    list(prolog.query("set_prolog_flag(verbose_load, silent)"))
    prolog.consult(str(PROLOG_DIR / "homekb.pl"))
    api = PrologDoor("homekb_api", "api", 3)

    def call(method: str, **args) -> dict:
        out = api(json.dumps({"m": method, "a": args}).encode())
        answer = json.loads(out[0])
        if "error" in answer:
            raise SystemExit(f"{method}: {answer['error']}")
        return answer["ok"]

    call("open", dir=tempfile.mkdtemp(prefix="homekb-door-"), sync="caller")
    for ttl in sorted(ONTOLOGY_DIR.glob("*.ttl")):
        call("load_file", path=str(ttl), graph="ontology")
    call("load_text", text=thesis_turtle(), format="turtle", graph="world")
    mug = call("get_individuals_of_class", **{"class": {"iri": "https://w3id.org/homekb/ontology#Mug"},
                                            "direct": False})[0]["iri"]
    req = request(mug)
    if json.loads(api(req)[0]) != {"ok": True}:
        raise SystemExit("the mug is not a SpatialThing: the benchmark's question is wrong")

    out: dict[str, float] = {}
    # A loop inside Prolog, timed by Prolog: the request goes in through a door, as text.
    list(prolog.query("assertz((bench_door:time_p50(G, N, Us) :- "
                      "number_string(K, N), "
                      "findall(D, (between(1, K, _), get_time(T0), call(G), get_time(T1), D is T1 - T0), Ds), "
                      "msort(Ds, S), M is K // 2, nth0(M, S, Mid), Us is Mid * 1.0e6))"))
    list(prolog.query("assertz((bench_door:time_api(Req, N, Us) :- "
                      "bench_door:time_p50(homekb_api:api(Req, _, _), N, Us)))"))
    # The same with the request already the term JSON reading makes (api_term/4).
    list(prolog.query("assertz((bench_door:time_api_term(Req, N, Us) :- "
                      "json:atom_json_dict(Req, D, [value_string_as(string)]), "
                      "get_dict(m, D, M0), atom_string(M, M0), get_dict(a, D, A), "
                      "bench_door:time_p50(homekb_api:api_term(M, A, _, _), N, Us)))"))
    (us,) = PrologDoor("bench_door", "time_api", 3)(req, str(runs).encode())
    out["prolog"] = float(us)
    out["door"] = p50_us(lambda: api(req), runs)
    (us,) = PrologDoor("bench_door", "time_api_term", 3)(req, str(runs).encode())
    out["prolog (term)"] = float(us)
    api_term = PrologDoor("homekb_api", "api_term", 4)
    method = b"individual_belongs_to_class"
    args = json.loads(req)["a"]
    if json.loads(api_term(method, Args.of(args, "individual_belongs_to_class"))[0]) != {"ok": True}:
        raise SystemExit("the term door answers otherwise than the JSON door")
    out["door (term)"] = p50_us(lambda: api_term(method, Args.of(args, "individual_belongs_to_class")), runs)

    colon, call1, api3 = Functor(":", 2), Functor("call", 1), Functor("api", 3)

    def pyswip_call() -> list:
        """The engine's old crossing: the request put as a UTF-8 string term, the goal a
        Query of Functors, the answers read back from Variables."""
        ref = PL_new_term_ref()
        PL_put_chars(ref, 6 | 0x00100000, len(req), req)  # PL_STRING | REP_UTF8
        response, sync = Variable(), Variable()
        q = Query(call1(colon("homekb_api", api3(Term(ref), response, sync))))
        try:
            q.nextSolution()
            return [response.value, sync.value]
        finally:
            q.closeQuery()

    out["pyswip Query"] = p50_us(pyswip_call, runs)

    jobs: queue.Queue = queue.Queue()

    def serve() -> None:
        while True:
            item, future = jobs.get()
            future.set_result(item)

    threading.Thread(target=serve, daemon=True).start()

    def hand_off() -> object:
        future: Future = Future()
        jobs.put((req, future))
        return future.result()

    out["hand-off"] = p50_us(hand_off, runs)
    answer = api(req)[0]
    out["json"] = p50_us(lambda: (json.dumps({"m": "individual_belongs_to_class", "a": {}}).encode(),
                                  json.loads(answer)), runs)
    return out


def facade(runs: int) -> float:
    """The whole call through KnowledgeBase, in this process (run as a subprocess)."""
    from homekb.kb.knowledge import KnowledgeBase
    from homekb.paths import DEFAULT_WORLD

    with KnowledgeBase(Path(tempfile.mkdtemp(prefix="homekb-door-")), world=DEFAULT_WORLD) as kb:
        mug = kb.get_individuals_of_class("home:Mug")[0].iri
        ask = lambda: kb.individual_belongs_to_class(f"<{mug}>", f"<{KR}SpatialThing>")  # noqa: E731
        if not ask():
            raise SystemExit("the mug is not a SpatialThing: the benchmark's question is wrong")
        return p50_us(ask, runs)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=5000, help="timed calls per piece (default %(default)s)")
    ap.add_argument("--facade-only", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.facade_only:
        print(json.dumps({"facade": facade(args.runs)}))
        return 0
    sub = subprocess.run([sys.executable, __file__, "--facade-only", "--runs", str(args.runs)],
                         capture_output=True, text=True, check=True)
    whole = json.loads(sub.stdout.strip().splitlines()[-1])["facade"]
    pieces = in_process(args.runs)
    print(f"bench_door: individual_belongs_to_class on the thesis house, p50 of {args.runs} calls (µs)")
    print(f"{'piece':<16}{'p50 µs':>10}")
    for name, us in [*pieces.items(), ("facade (whole)", whole)]:
        print(f"{name:<16}{us:>10.1f}")
    door = pieces["door"]
    print(f"ratio pyswip Query / door: {pieces['pyswip Query'] / door:.2f}")
    print(f"ratio door / door (term): {door / pieces['door (term)']:.2f}")
    print(f"the door's own cost (door - prolog): {door - pieces['prolog']:.1f} µs, as a term "
          f"{pieces['door (term)'] - pieces['prolog (term)']:.1f} µs; "
          f"the facade over the term door: {whole - pieces['door (term)']:.1f} µs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
