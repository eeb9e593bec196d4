#!/usr/bin/env python3
"""The knowledge benchmark: our reasoner against rdflib + owlrl and reasonable.

For each dataset -- (a) the thesis house, (b) KnowRob's knowrob.owl loaded beside the home
ontology and the thesis house, (c) synthetic houses of 10^4 .. 10^6 ABox triples -- and
each engine, it measures load + reasoning time, memory (process RSS) and the latency of
the same questions:

* two DL queries (class-expression instances, Manchester syntax):
  ``Drink and (hasDefaultLocation some Table)`` and
  ``HumanScaleObject and (locatedIn value <room>)``;
* three thesis Table 2.1 methods: get_all_classes_of_individual,
  get_super_classes_of_class_expression, individual_belongs_to_class;
* on KnowRob, also the subclasses of knowrob:DrinkingVessel.

Engines: ``ours`` (homekb's facade: SWI-Prolog rules over rdf_db, backward chaining, so
its reasoning happens at query time and shows in the cold first call); ``owlrl`` (rdflib
graph, OWL 2 RL closure by ``owlrl.DeductiveClosure(OWLRL_Semantics).expand``, then
SPARQL); ``reasonable`` (the Rust OWL 2 RL reasoner; its output triples are added to the
rdflib graph, then the same SPARQL). The SPARQL is what a user would write over a
materialised graph: OWL RL does not give an individual the type ``P some C`` from its
class's axiom, so "Drink and (hasDefaultLocation some Table)" becomes "x is a Drink, x is
in a restriction on hasDefaultLocation whose filler is below Table". Where the answers of
a peer and ours differ, the differences are printed.

Every engine runs in its own subprocess (this script, ``--engine X --dataset Y --json``),
so RSS figures are separate and one SWI-Prolog runs per process; the parent collects
their JSON and prints the tables. Run ``--help`` for the options; ``--quick`` runs the
thesis house and 10^4 triples only.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Callable

REPO = Path(__file__).resolve().parents[1]
DEFAULT_KNOWROB = REPO.parent / "shared" / "ontologies" / "knowrob-2016-11-24.owl"
ONTOLOGY = REPO / "kb" / "ontology" / "home.ttl"
ENGINES = ("ours", "owlrl", "reasonable")
MARK = "BENCH_JSON "

OWL = "http://www.w3.org/2002/07/owl#"
RDFS = "http://www.w3.org/2000/01/rdf-schema#"
KR = "http://knowrob.org/kb/knowrob.owl#"
HOME = "https://w3id.org/homekb/ontology#"
HW = "https://w3id.org/homekb/world#"
IGNORED = {OWL + "Thing", OWL + "Nothing", OWL + "NamedIndividual"}
PREFIXES = (f"PREFIX owl: <{OWL}>\nPREFIX rdfs: <{RDFS}>\nPREFIX knowrob: <{KR}>\n"
            f"PREFIX home: <{HOME}>\nPREFIX hw: <{HW}>\n")
SHORT = {HOME: "home:", HW: "hw:", KR: "knowrob:", OWL: "owl:"}


def short(iri: str) -> str:
    for ns, p in SHORT.items():
        if iri.startswith(ns):
            return p + iri[len(ns):]
    return iri


# =====================================================================================
# Datasets
# =====================================================================================

def queries_for(room: str, obj: str, knowrob: bool) -> list[dict[str, Any]]:
    """The questions, as each engine asks them. IRIs in full, so no name lookup is timed."""
    qs: list[dict[str, Any]] = [
        {"id": "dl_drink_table", "label": "Drink and (hasDefaultLocation some Table)",
         "kind": "instances",
         "expr": f"<{KR}Drink> and (<{HOME}hasDefaultLocation> some <{HOME}Table>)",
         "sparql": "SELECT DISTINCT ?x WHERE { ?x a knowrob:Drink . ?x a ?r . "
                   "?r owl:onProperty home:hasDefaultLocation ; owl:someValuesFrom ?f . "
                   "?f rdfs:subClassOf home:Table . }"},
        {"id": "dl_in_room", "label": f"HumanScaleObject and (locatedIn value {short(room)})",
         "kind": "instances",
         "expr": f"<{KR}HumanScaleObject> and (<{HOME}locatedIn> value <{room}>)",
         "sparql": f"SELECT DISTINCT ?x WHERE {{ ?x a knowrob:HumanScaleObject . "
                   f"?x home:locatedIn <{room}> . }}"},
        {"id": "t21_classes_of", "label": f"get_all_classes_of_individual({short(obj)})",
         "kind": "classes_of", "individual": obj,
         "sparql": f"SELECT DISTINCT ?c WHERE {{ <{obj}> a ?c . FILTER(isIRI(?c)) }}"},
        {"id": "t21_supers", "label": "get_super_classes_of_class_expression(home:Mug)",
         "kind": "supers", "class": HOME + "Mug",
         "sparql": "SELECT DISTINCT ?c WHERE { home:Mug rdfs:subClassOf ?c . FILTER(isIRI(?c)) "
                   "FILTER NOT EXISTS { ?c rdfs:subClassOf home:Mug } }"},
        {"id": "t21_belongs", "label": f"individual_belongs_to_class({short(obj)}, SpatialThing)",
         "kind": "belongs", "individual": obj, "class": KR + "SpatialThing",
         "sparql": f"ASK {{ <{obj}> a knowrob:SpatialThing }}"},
    ]
    if knowrob:
        qs.append({"id": "kr_subclasses", "label": "subclasses of knowrob:DrinkingVessel",
                   "kind": "subclasses", "class": KR + "DrinkingVessel",
                   "sparql": "SELECT DISTINCT ?c WHERE { ?c rdfs:subClassOf knowrob:DrinkingVessel . "
                             "FILTER(isIRI(?c)) FILTER NOT EXISTS "
                             "{ knowrob:DrinkingVessel rdfs:subClassOf ?c } }"})
    return qs


def thesis_abox(workdir: Path) -> Path:
    sys.path.insert(0, str(REPO / "server"))
    from homekb.paths import DEFAULT_WORLD
    from homekb.world import default_class_resolver, load_world, world_turtle

    path = workdir / "thesis_house.ttl"
    if not path.exists():
        path.write_text(world_turtle(load_world(DEFAULT_WORLD, default_class_resolver())), encoding="utf-8")
    return path


# --- synthetic houses ---------------------------------------------------------------

ROOMS = [("kitchen", "knowrob:Kitchen"), ("bedroom", "knowrob:BedRoom"),
         ("living_room", "home:LivingRoom"), ("dining_room", "knowrob:DiningRoom"),
         ("lobby", "home:Lobby")]
FURNITURE = {  # room -> (id, class, objects are isOn or isInside)
    "kitchen": [("fridge", "knowrob:Refrigerator", "isInside"),
                ("kitchen_cabinet", "home:KitchenCabinet", "isInside"),
                ("counter", "home:Counter", "isOn"), ("kitchen_table", "knowrob:KitchenTable", "isOn"),
                ("sink", "knowrob:Sink", "isInside")],
    "dining_room": [("dining_table", "home:DiningTable", "isOn"), ("sideboard", "home:Sideboard", "isInside"),
                    ("chair", "home:Chair", "isOn")],
    "living_room": [("sofa", "home:Sofa", "isOn"), ("coffee_table", "home:CoffeeTable", "isOn"),
                    ("bookshelf", "home:Bookshelf", "isOn"), ("television", "home:Television", "isOn"),
                    ("armchair", "home:Armchair", "isOn")],
    "bedroom": [("bed", "home:Bed", "isOn"), ("nightstand", "home:Nightstand", "isOn"),
                ("dresser", "home:Dresser", "isInside"), ("desk", "home:Desk", "isOn"),
                ("shelf", "home:Shelf", "isOn")],
    "lobby": [("side_table", "knowrob:SideTable", "isOn"), ("lobby_shelf", "home:Shelf", "isOn")],
}
OBJECT_CLASSES = [
    "knowrob:Apple", "knowrob:Banana", "home:Orange", "knowrob:Bread", "home:Cereal", "home:Snack",
    "knowrob:Milk", "knowrob:Juice", "knowrob:Water", "knowrob:Wine", "home:Soda", "home:BottleOfWater",
    "home:Mug", "home:Glass", "knowrob:Cup", "home:Plate", "home:Bowl", "home:SaladBowl",
    "knowrob:Spoon", "home:Fork", "knowrob:DishwashingSoap", "home:LaundrySoap", "home:Book",
    "home:Pen", "knowrob:Notebook", "knowrob:Ball", "home:ToyCar", "home:TeddyBear",
    "home:RubiksCube", "home:Hammer", "home:Screwdriver", "home:Laptop", "home:RemoteControl",
    "home:Wallet", "home:Cellphone", "home:Keys", "home:Lipstick", "home:Newspaper", "home:Sock"]
OBJECTS_PER_FURNITURE = 4
TRIPLES_PER_HOUSE = len(ROOMS) * 3 + sum(map(len, FURNITURE.values())) * (5 + OBJECTS_PER_FURNITURE * 5)


def check_classes() -> None:
    """Every class the generator uses is in the home ontology."""
    text = ONTOLOGY.read_text(encoding="utf-8")
    used = {c for _, c in ROOMS} | {c for fs in FURNITURE.values() for _, c, _ in fs} | set(OBJECT_CLASSES)
    missing = sorted(c for c in used if f"\n{c} a owl:Class" not in text)
    if missing:
        raise SystemExit(f"bench_kb: classes not in {ONTOLOGY}: {', '.join(missing)}")


def synthetic_abox(workdir: Path, size: int, seed: int = 7) -> tuple[Path, int, str, str]:
    """Houses of rooms, furniture (inRoom) and objects (isOn / isInside) until ``size``
    ABox triples; returns the file, its triple count, a room and an object to ask about."""
    path = workdir / f"synthetic_{size}.ttl"
    houses = max(1, math.ceil(size / TRIPLES_PER_HOUSE))
    rng = random.Random(seed)
    count = 0
    with path.open("w", encoding="utf-8") as f:
        f.write(f"# homekb synthetic houses: {houses} houses, seed {seed}\n"
                f"@prefix owl: <{OWL}> .\n@prefix rdfs: <{RDFS}> .\n@prefix knowrob: <{KR}> .\n"
                f"@prefix home: <{HOME}> .\n@prefix hw: <{HW}> .\n\n")
        for h in range(houses):
            for rid, rcls in ROOMS:
                f.write(f'hw:h{h}_{rid} a {rcls}, owl:NamedIndividual ; rdfs:label "{rid.replace("_", " ")} {h}" .\n')
                count += 3
                for fid, fcls, rel in FURNITURE[rid]:
                    fi = f"hw:h{h}_{fid}"
                    f.write(f'{fi} a {fcls}, owl:NamedIndividual ; rdfs:label "{fid.replace("_", " ")} {h}" ;\n'
                            f"    home:inRoom hw:h{h}_{rid} ; home:graspable false .\n")
                    count += 5
                    for k in range(OBJECTS_PER_FURNITURE):
                        ocls = rng.choice(OBJECT_CLASSES)
                        if h == 0 and fid == "kitchen_cabinet" and k == 0:
                            ocls = "home:Mug"      # the object the Table 2.1 questions ask about
                        elif h == 0 and fid == "bed" and k == 0:
                            ocls = "home:ToyCar"   # the object the unrelated writes move
                        name = ocls.split(":")[1].lower()
                        oi = f"hw:h{h}_{fid}_{k}_{name}"
                        f.write(f'{oi} a {ocls}, owl:NamedIndividual ; rdfs:label "{name} {h} {k}" ;\n'
                                f"    home:{rel} {fi} ; home:graspable true .\n")
                        count += 5
    return path, count, HW + "h0_kitchen", HW + "h0_kitchen_cabinet_0_mug"


def unrelated_move(subject: str, *places: str) -> dict[str, Any]:
    """The write timed before "the first query after an unrelated write": a toy moved
    between two pieces of furniture of a bedroom, which changes no DL question's answer."""
    return {"subject": subject, "property": HOME + "isOn", "places": list(places)}


def parse_size(text: str) -> int:
    return int(float(text))


def size_name(size: int) -> str:
    e = round(math.log10(size)) if size > 0 else 0
    return f"1e{e}" if 10 ** e == size else str(size)


def build_dataset(name: str, workdir: Path, knowrob_path: Path) -> dict[str, Any] | None:
    """The spec every engine's subprocess gets: files to load and questions to ask."""
    workdir.mkdir(parents=True, exist_ok=True)
    if name == "thesis":
        abox = thesis_abox(workdir)
        return {"name": "thesis", "title": "thesis house",
                "files": [[str(ONTOLOGY), "turtle"], [str(abox), "turtle"]], "abox_triples": None,
                "queries": queries_for(HW + "kitchen", HW + "mug", knowrob=False),
                "move": unrelated_move(HW + "toy_car", HW + "bed", HW + "nightstand")}
    if name == "knowrob":
        if not knowrob_path.is_file():
            return None
        abox = thesis_abox(workdir)
        return {"name": "knowrob", "title": "knowrob.owl + home ontology + thesis house",
                "files": [[str(ONTOLOGY), "turtle"], [str(abox), "turtle"], [str(knowrob_path), "xml"]],
                "abox_triples": None, "queries": queries_for(HW + "kitchen", HW + "mug", knowrob=True),
                "move": unrelated_move(HW + "toy_car", HW + "bed", HW + "nightstand")}
    size = parse_size(name)
    check_classes()
    abox, count, room, obj = synthetic_abox(workdir, size)
    return {"name": size_name(size), "title": f"synthetic houses, {count:,} ABox triples",
            "files": [[str(ONTOLOGY), "turtle"], [str(abox), "turtle"]], "abox_triples": count,
            "queries": queries_for(room, obj, knowrob=False),
            "move": unrelated_move(HW + "h0_bed_0_toycar", HW + "h0_bed", HW + "h0_nightstand")}


# =====================================================================================
# One engine on one dataset (the subprocess)
# =====================================================================================

def rss_mib(field: str = "VmRSS") -> float:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def percentile(values: list[float], q: float) -> float:
    """Nearest-rank percentile."""
    s = sorted(values)
    return s[max(0, min(len(s) - 1, math.ceil(q / 100.0 * len(s)) - 1))]


def time_query(fn: Callable[[], set[str]], runs: int, budget_s: float) -> dict[str, Any]:
    """Cold first call, then up to ``runs`` timed calls; an error is reported, not raised,
    so one failing question does not lose the others' figures."""
    try:
        return _time_query(fn, runs, budget_s)
    except Exception as exc:
        return {"error": " ".join(f"{type(exc).__name__}: {exc}".split())[:300]}


def _time_query(fn: Callable[[], set[str]], runs: int, budget_s: float) -> dict[str, Any]:
    t0 = time.perf_counter()
    answers = fn()
    cold = time.perf_counter() - t0
    times = []
    spent = 0.0
    while len(times) < runs and (spent < budget_s or len(times) < 3):
        t0 = time.perf_counter()
        again = fn()
        dt = time.perf_counter() - t0
        times.append(dt)
        spent += dt
        if again != answers:
            raise RuntimeError("the answer changed between runs")
    return {"cold_ms": cold * 1e3, "p50_ms": statistics.median(times) * 1e3,
            "p99_ms": percentile(times, 99) * 1e3, "runs": len(times),
            "n": len(answers), "answers": sorted(answers)}


def clean(iris: set[str]) -> set[str]:
    return {i for i in iris if i not in IGNORED}


def run_ours(spec: dict[str, Any], runs: int, budget_s: float) -> dict[str, Any]:
    sys.path.insert(0, str(REPO / "server"))
    from homekb.kb.knowledge import KnowledgeBase

    out: dict[str, Any] = {"rss_base_mib": rss_mib()}
    data = Path(tempfile.mkdtemp(prefix="homekb-bench-"))
    t0 = time.perf_counter()
    kb = KnowledgeBase(data, world=None, ontology=[spec["files"][0][0]])
    kb.open()
    try:
        for path, _fmt in spec["files"][1:]:
            kb.import_file(path)
        out["load_s"] = time.perf_counter() - t0
        out["reason_s"] = 0.0          # backward chaining: reasoning happens in the queries
        out["triples_after"] = kb.stats().triples
        out["rss_loaded_mib"] = rss_mib()

        def ask(q: dict[str, Any]) -> Callable[[], set[str]]:
            k = q["kind"]
            if k == "instances":  # IRIs, as the peers answer (labels: the with_labels row)
                return lambda: clean({e.iri for e in kb.ask(q["expr"], labels=False).results})
            if k == "classes_of":
                return lambda: clean({e.iri for e in kb.get_all_classes_of_individual(f"<{q['individual']}>")})
            if k == "supers":
                return lambda: clean({e.iri for e in kb.get_super_classes_of_class_expression(f"<{q['class']}>")})
            if k == "subclasses":
                return lambda: clean({e.iri for e in kb.get_sub_classes_of_class_expression(f"<{q['class']}>")})
            if k == "belongs":
                return lambda: {"true"} if kb.individual_belongs_to_class(
                    f"<{q['individual']}>", f"<{q['class']}>") else set()
            raise ValueError(k)

        out["queries"] = {q["id"]: time_query(ask(q), runs, budget_s) for q in spec["queries"]}
        out["first_page"] = {q["id"]: time_query(
            lambda q=q: clean({e.iri for e in kb.ask(q["expr"], limit=PAGE, labels=False).results}), runs,
            budget_s) for q in spec["queries"] if q["kind"] == "instances"}
        out["with_labels"] = {q["id"]: time_query(
            lambda q=q: clean({e.iri for e in kb.ask(q["expr"]).results}), runs, budget_s)
            for q in spec["queries"] if q["kind"] == "instances"}
        out["after_write"] = after_writes(kb, spec, ask)
    finally:
        kb.close()
        shutil.rmtree(data, ignore_errors=True)
    return out


AFTER_WRITE_ROUNDS = 5
PAGE = 100  # the first page's size (KnowledgeBase.ask(limit=...))


def after_writes(kb: Any, spec: dict[str, Any], ask: Callable[[dict[str, Any]], Callable[[], set[str]]]
                 ) -> dict[str, Any]:
    """Each DL question asked once right after an unrelated write (the spec's move),
    ``AFTER_WRITE_ROUNDS`` times: the median, to compare with the warm p50."""
    move = spec.get("move")
    if move is None:
        return {}
    out: dict[str, Any] = {}
    s, p, places = f"<{move['subject']}>", f"<{move['property']}>", [f"<{x}>" for x in move["places"]]
    for q in spec["queries"]:
        if q["kind"] != "instances":
            continue
        fn, times, answers = ask(q), [], None
        try:
            for i in range(AFTER_WRITE_ROUNDS):
                if i:
                    kb.retract_triples([(s, p, places[(i - 1) % 2])])
                kb.assert_triples([(s, p, places[i % 2])])
                t0 = time.perf_counter()
                got = fn()
                times.append(time.perf_counter() - t0)
                if answers is not None and got != answers:
                    raise RuntimeError("an unrelated write changed the answer")
                answers = got
            kb.retract_triples([(s, p, places[(AFTER_WRITE_ROUNDS - 1) % 2])])
        except Exception as exc:
            out[q["id"]] = {"error": " ".join(f"{type(exc).__name__}: {exc}".split())[:300]}
            continue
        out[q["id"]] = {"p50_ms": statistics.median(times) * 1e3, "max_ms": max(times) * 1e3}
    return out


def run_rdflib(spec: dict[str, Any], engine: str, runs: int, budget_s: float) -> dict[str, Any]:
    import rdflib
    from rdflib.plugins.sparql import prepareQuery

    out: dict[str, Any] = {"rss_base_mib": rss_mib()}
    t0 = time.perf_counter()
    g = rdflib.Graph()
    for path, fmt in spec["files"]:
        g.parse(path, format=fmt)
    out["load_s"] = time.perf_counter() - t0
    out["triples_in"] = len(g)
    t1 = time.perf_counter()
    if engine == "owlrl":
        import owlrl
        owlrl.DeductiveClosure(owlrl.OWLRL_Semantics).expand(g)
    else:
        import reasonable
        r = reasonable.PyReasoner()
        r.from_graph(g)
        for t in r.reason():
            g.add(t)
    out["reason_s"] = time.perf_counter() - t1
    out["triples_after"] = len(g)
    out["rss_loaded_mib"] = rss_mib()

    def ask(q: dict[str, Any]) -> Callable[[], set[str]]:
        pq = prepareQuery(PREFIXES + q["sparql"])
        if q["kind"] == "belongs":
            return lambda: {"true"} if g.query(pq).askAnswer else set()
        return lambda: clean({str(row[0]) for row in g.query(pq) if isinstance(row[0], rdflib.URIRef)})

    out["queries"] = {q["id"]: time_query(ask(q), runs, budget_s) for q in spec["queries"]}
    return out


def limit_memory(gib: float) -> None:
    """Cap this process's address space, so a peer that outgrows the machine fails alone
    instead of pushing the machine into swap or the OOM killer."""
    if gib > 0:
        import resource
        cap = int(gib * 2 ** 30)
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))


def child(args: argparse.Namespace) -> int:
    limit_memory(args.mem_limit)
    if args.dataset.endswith(".json"):
        spec = json.loads(Path(args.dataset).read_text())
        workdir = None
    else:
        workdir = Path(tempfile.mkdtemp(prefix="homekb-bench-data-"))
        spec = build_dataset(args.dataset, workdir, Path(args.knowrob))
        if spec is None:
            print(f"bench_kb: no {args.knowrob}; dataset knowrob skipped", file=sys.stderr)
            return 2
    result: dict[str, Any] = {"engine": args.engine, "dataset": spec["name"], "ok": True}
    try:
        if args.engine == "ours":
            result.update(run_ours(spec, args.runs, args.query_budget))
        else:
            result.update(run_rdflib(spec, args.engine, args.runs, args.query_budget))
        result["rss_after_mib"] = rss_mib()
        result["rss_peak_mib"] = rss_mib("VmHWM")
    except MemoryError:
        result.update(ok=False, error=f"out of memory (--mem-limit {args.mem_limit:g} GiB)")
    except Exception as exc:  # report, don't hide: the parent prints it
        result.update(ok=False, error=" ".join(f"{type(exc).__name__}: {exc}".split())[:300])
    finally:
        if workdir is not None:
            shutil.rmtree(workdir, ignore_errors=True)
    if args.json:
        sys.stdout.write(MARK + json.dumps(result) + "\n")
    else:
        print(json.dumps({k: v for k, v in result.items() if k != "queries"}, indent=2))
        for qid, q in result.get("queries", {}).items():
            print(f"{qid:16} cold {q['cold_ms']:9.2f} ms  p50 {q['p50_ms']:9.3f} ms  "
                  f"p99 {q['p99_ms']:9.3f} ms  n={q['n']}")
    sys.stdout.flush()
    return 0 if result["ok"] else 1


# =====================================================================================
# The parent: run every engine on every dataset, print tables and ratios
# =====================================================================================

def run_child(engine: str, spec_path: Path, args: argparse.Namespace, timeout: float) -> dict[str, Any]:
    cmd = [sys.executable, str(Path(__file__).resolve()), "--engine", engine, "--dataset", str(spec_path),
           "--json", "--runs", str(args.runs), "--query-budget", str(args.query_budget),
           "--mem-limit", str(args.mem_limit)]
    # A cold question at 10^5 triples and more reasons for longer than a request may by
    # default (30 s): the benchmark gives each question its own budget.
    env = {**os.environ, "HOMEKB_QUERY_SECONDS": str(args.question_seconds)}
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, cwd=REPO, env=env)
    except subprocess.TimeoutExpired:
        return {"engine": engine, "ok": False, "timeout": True, "error": f"timeout after {timeout:.0f} s"}
    wall = time.perf_counter() - t0
    for line in reversed(p.stdout.splitlines()):
        if line.startswith(MARK):
            r = json.loads(line[len(MARK):])
            r["wall_s"] = wall
            return r
    lines = (p.stderr or p.stdout).strip().splitlines()
    panic = [line for line in lines if "panicked" in line or "memory allocation" in line or "MemoryError" in line]
    tail = panic[:2] if panic else lines[-3:]
    if p.returncode < 0 or any("memory" in line.lower() for line in tail):
        return {"engine": engine, "ok": False,
                "error": f"died (exit {p.returncode}), likely out of memory (--mem-limit {args.mem_limit:g} GiB): "
                         + " | ".join(tail)[-300:]}
    return {"engine": engine, "ok": False, "error": f"exit {p.returncode}: " + " | ".join(tail)[-300:]}


def fmt_ms(v: float | None) -> str:
    if v is None:
        return "-"
    return f"{v:.3f}" if v < 10 else f"{v:.1f}"


def fmt_s(v: float | None) -> str:
    return "-" if v is None else (f"{v:.3f}" if v < 10 else f"{v:.1f}")


def ratio(peer: float | None, ours: float | None) -> str:
    if not peer or not ours:
        return "-"
    return f"{peer / ours:.1f}x"


def compare(ours_ans: list[str], peer_ans: list[str]) -> tuple[str, str]:
    a, b = set(ours_ans), set(peer_ans)
    if a == b:
        return "same", ""
    only_ours = sorted(a - b)
    only_peer = sorted(b - a)

    def some(xs: list[str]) -> str:
        return ", ".join(map(short, xs[:6])) + (f", ... ({len(xs)})" if len(xs) > 6 else "")
    detail = []
    if only_ours:
        detail.append(f"only ours: {some(only_ours)}")
    if only_peer:
        detail.append(f"only peer: {some(only_peer)}")
    return f"differs (+{len(only_ours)}/-{len(only_peer)})", "; ".join(detail)


def qres(r: dict[str, Any] | None, qid: str) -> dict[str, Any] | None:
    """One question's figures from an engine's result, or None (engine or question failed)."""
    if not r or not r.get("ok"):
        return None
    m = r.get("queries", {}).get(qid)
    return m if m and "error" not in m else None


def report_dataset(spec: dict[str, Any], results: dict[str, dict[str, Any]]) -> list[str]:
    """Print one dataset's tables; return the answer-difference notes."""
    print(f"\n=== {spec['title']} ({spec['name']}) ===")
    print(f"{'engine':11} {'load s':>9} {'reason s':>9} {'load+reason s':>14} {'triples':>11} "
          f"{'RSS delta MiB':>14} {'peak delta MiB':>15}")
    for engine, r in results.items():
        if not r.get("ok"):
            print(f"{engine:11} {r.get('error', 'failed')}")
            continue
        lr = r["load_s"] + r["reason_s"]
        print(f"{engine:11} {fmt_s(r['load_s']):>9} {fmt_s(r['reason_s']):>9} {fmt_s(lr):>14} "
              f"{r['triples_after']:>11,} {r['rss_after_mib'] - r['rss_base_mib']:>14.1f} "
              f"{r['rss_peak_mib'] - r['rss_base_mib']:>15.1f}")
    ours = results.get("ours") if results.get("ours", {}).get("ok") else None
    print(f"\n{'query':58} {'engine':11} {'cold ms':>9} {'p50 ms':>9} {'p99 ms':>9} {'runs':>5} "
          f"{'answers':>8}  vs ours")
    notes = []
    for q in spec["queries"]:
        for engine, r in results.items():
            if not r.get("ok"):
                continue
            m = qres(r, q["id"])
            if m is None:
                print(f"{q['label'][:58]:58} {engine:11} {r['queries'][q['id']]['error']}")
                continue
            verdict, detail = ("", "")
            mo = qres(ours, q["id"])
            if engine != "ours" and mo:
                verdict, detail = compare(mo["answers"], m["answers"])
                if detail:
                    notes.append(f"  {engine} / {q['label']}: {detail}")
            print(f"{q['label'][:58]:58} {engine:11} {fmt_ms(m['cold_ms']):>9} {fmt_ms(m['p50_ms']):>9} "
                  f"{fmt_ms(m['p99_ms']):>9} {m['runs']:>5} {m['n']:>8}  {verdict}")
    report_against_warm(spec, ours, "first_page", f"the first page of {PAGE} (ask(limit={PAGE})), "
                        "against the whole answer",
                        lambda m, mo: f"p50 {fmt_ms(m['p50_ms']):>9} ms for {m['n']} of {mo['n']}, the whole "
                                      f"answer {fmt_ms(mo['p50_ms'])} ms: {mo['p50_ms'] / m['p50_ms']:.2f}x faster")
    report_against_warm(spec, ours, "with_labels", "the whole answer with every entity's label "
                        "(ask(), as a dialog asks), against IRIs only (ask(labels=False), as the peers answer)",
                        lambda m, mo: f"p50 {fmt_ms(m['p50_ms']):>9} ms, IRIs only {fmt_ms(mo['p50_ms'])} ms: "
                                      f"{m['p50_ms'] / mo['p50_ms']:.2f}x")
    report_against_warm(spec, ours, "after_write", "the first query after an unrelated write (a toy moved "
                        f"in a bedroom), median of {AFTER_WRITE_ROUNDS}",
                        lambda m, mo: f"{fmt_ms(m['p50_ms']):>9} ms (max {fmt_ms(m['max_ms'])}), warm p50 "
                                      f"{fmt_ms(mo['p50_ms'])} ms: {m['p50_ms'] / mo['p50_ms']:.2f}x warm")
    if notes:
        print("\nanswer differences (ours vs peer; owl:Thing and owl:NamedIndividual left out):")
        print("\n".join(notes))
    if ours:
        for engine, r in results.items():
            if engine == "ours":
                continue
            if not r.get("ok"):
                print(f"\nratios {engine}/ours: {engine} {r.get('error', 'failed')}")
                continue
            parts = [f"load+reason {ratio(r['load_s'] + r['reason_s'], ours['load_s'] + ours['reason_s'])}"]
            parts.append("memory " + ratio(r['rss_after_mib'] - r['rss_base_mib'],
                                           ours['rss_after_mib'] - ours['rss_base_mib']))
            same = both = 0
            for q in spec["queries"]:
                mp, mo = qres(r, q["id"]), qres(ours, q["id"])
                parts.append(f"{q['id']} p50 {ratio(mp and mp['p50_ms'], mo and mo['p50_ms'])}")
                if mp and mo:
                    both += 1
                    same += compare(mo["answers"], mp["answers"])[0] == "same"
            print(f"\nratios {engine}/ours (>1: ours faster or smaller): " + ", ".join(parts))
            print(f"  identical answers: {same} of {both} questions both answered")
    return notes


def report_against_warm(spec: dict[str, Any], ours: dict[str, Any] | None, key: str, title: str,
                        line: Callable[[dict[str, Any], dict[str, Any]], str]) -> None:
    """Ours' extra figures under ``key`` (one per DL question), each beside the question's
    ordinary warm figure."""
    if not ours or not ours.get(key):
        return
    print(f"\nours, {title}:")
    for q in spec["queries"]:
        m, mo = ours[key].get(q["id"]), qres(ours, q["id"])
        if m is None:
            continue
        if "error" in m or mo is None:
            print(f"  {q['label'][:58]:58} {m.get('error', 'no warm figure')}")
            continue
        print(f"  {q['label'][:58]:58} {line(m, mo)}")


def summary(specs: list[dict[str, Any]], all_results: dict[str, dict[str, dict[str, Any]]]) -> None:
    print("\n=== summary ===")
    print(f"{'dataset':9} {'engine':11} {'load+reason s':>14} {'RSS delta MiB':>14} "
          f"{'DL p50 ms (drink/room)':>23} {'DL p99 ms':>19} {'answers (drink/room)':>21}")

    def pair(m1: dict | None, m2: dict | None, key: str) -> str:
        return " / ".join("err" if m is None else (str(m[key]) if key == "n" else fmt_ms(m[key])) for m in (m1, m2))

    for spec in specs:
        for engine, r in all_results[spec["name"]].items():
            if not r.get("ok"):
                print(f"{spec['name']:9} {engine:11} {r.get('error', 'failed')[:120]}")
                continue
            q1, q2 = qres(r, "dl_drink_table"), qres(r, "dl_in_room")
            print(f"{spec['name']:9} {engine:11} {fmt_s(r['load_s'] + r['reason_s']):>14} "
                  f"{r['rss_after_mib'] - r['rss_base_mib']:>14.1f} {pair(q1, q2, 'p50_ms'):>23} "
                  f"{pair(q1, q2, 'p99_ms'):>19} {pair(q1, q2, 'n'):>21}")
    print("\naims:")
    for spec in specs:
        res = all_results[spec["name"]]
        ours = res.get("ours")
        if not ours or not ours.get("ok"):
            print(f"  {spec['name']}: ours failed: {(ours or {}).get('error', 'not run')[:120]}")
            continue
        dls = [qres(ours, q) for q in ("dl_drink_table", "dl_in_room")]
        dl = max(m["p50_ms"] for m in dls) if all(dls) else None
        dl_text = "a DL query failed" if dl is None else f"{dl:.3f} ms"
        if spec["name"] == "thesis":
            print(f"  thesis house: DL query p50 {dl_text} (aim < 1 ms): "
                  f"{'met' if dl is not None and dl < 1 else 'MISSED'}")
        if spec["name"] == "1e6":
            pages = [ours.get("first_page", {}).get(q) for q in ("dl_drink_table", "dl_in_room")]
            page = (max(m["p50_ms"] for m in pages) if all(m and "p50_ms" in m for m in pages) else None)
            print(f"  10^6 triples: DL query p50 {dl_text} (aim < 500 ms for all of it): "
                  f"{'met' if dl is not None and dl < 500 else 'MISSED'}; first page "
                  f"{'failed' if page is None else f'{page:.3f} ms'} (aim < 50 ms): "
                  f"{'met' if page is not None and page < 50 else 'MISSED'}")
        writes = [(q, aw, qres(ours, q)) for q, aw in ours.get("after_write", {}).items()]
        if writes:
            worst = max((aw["p50_ms"] / mo["p50_ms"] if "p50_ms" in aw and mo else float("inf"))
                        for _, aw, mo in writes)
            print(f"  {spec['name']}: first query after an unrelated write {worst:.2f}x a warm one "
                  f"(aim within 2x): {'met' if worst <= 2 else 'MISSED'}")
        trivial = qres(ours, "t21_belongs")
        peers = [m for e, r in res.items() if e != "ours" and r.get("ok") and (m := qres(r, "t21_belongs"))]
        if trivial and peers:
            fastest = min(m["p50_ms"] for m in peers)
            print(f"  {spec['name']}: a trivial call (individual_belongs_to_class) {trivial['p50_ms']:.3f} ms, "
                  f"{trivial['p50_ms'] / fastest:.2f}x the fastest peer's {fastest:.3f} ms (aim within 2x): "
                  f"{'met' if trivial['p50_ms'] <= 2 * fastest else 'MISSED'}")
        peer = res.get("owlrl")
        if peer is None:
            continue
        if not peer.get("ok"):
            print(f"  {spec['name']}: ahead of rdflib+owlrl: owlrl {peer.get('error', 'failed')[:80]} (ours: "
                  f"{ours['load_s']:.2f} s load, DL p50 {dl_text})")
            continue
        lr_ok = ours["load_s"] + ours["reason_s"] < peer["load_s"] + peer["reason_s"]
        slower = []
        for q in spec["queries"]:
            mo, mp = qres(ours, q["id"]), qres(peer, q["id"])
            if mo is None or (mp is not None and mo["p50_ms"] >= mp["p50_ms"]):
                slower.append(q["id"])
        verdict = "met" if lr_ok and not slower else "MISSED"
        print(f"  {spec['name']}: ahead of rdflib+owlrl: load+reason {'yes' if lr_ok else 'NO'}, "
              f"query p50 {'all' if not slower else 'not ' + ', '.join(slower)}: {verdict}")


def parent(args: argparse.Namespace) -> int:
    engines = [e.strip() for e in args.engines.split(",") if e.strip()]
    for e in engines:
        if e not in ENGINES:
            raise SystemExit(f"bench_kb: unknown engine {e!r}; engines: {', '.join(ENGINES)}")
    if args.quick:
        names = ["thesis", "1e4"]
    else:
        names = ["thesis", "knowrob"] + [size_name(parse_size(s)) for s in args.sizes.split(",") if s.strip()]
    workdir = Path(tempfile.mkdtemp(prefix="homekb-bench-"))
    print(f"homekb knowledge benchmark: engines {', '.join(engines)}; up to {args.runs} runs per question "
          f"(at most {args.query_budget:g} s each); peer timeout {args.peer_timeout:g} s")
    print(f"python {sys.version.split()[0]}, {os.cpu_count()} cores; data in {workdir}")
    specs, all_results = [], {}
    try:
        for name in names:
            t0 = time.perf_counter()
            spec = build_dataset(name, workdir / name, Path(args.knowrob))
            if spec is None:
                print(f"\n=== knowrob: skipped, no file at {args.knowrob} (give --knowrob PATH) ===")
                continue
            spec_path = workdir / name / "spec.json"
            spec_path.write_text(json.dumps(spec))
            gen = time.perf_counter() - t0
            if spec["abox_triples"]:
                print(f"\n[generated {spec['abox_triples']:,} ABox triples in {gen:.1f} s]", flush=True)
            results = {}
            for engine in engines:
                timeout = args.ours_timeout if engine == "ours" else args.peer_timeout
                print(f"[{spec['name']}: running {engine} ...]", flush=True)
                results[engine] = run_child(engine, spec_path, args, timeout)
            specs.append(spec)
            all_results[spec["name"]] = results
            report_dataset(spec, results)
            sys.stdout.flush()
        if specs:
            summary(specs, all_results)
        if args.save:
            Path(args.save).write_text(json.dumps({"specs": specs, "results": all_results}, indent=1))
            print(f"\nraw results written to {args.save}")
    finally:
        if not args.keep:
            shutil.rmtree(workdir, ignore_errors=True)
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="the thesis house and 10^4 triples only")
    ap.add_argument("--sizes", default="1e4,1e5,1e6", help="synthetic ABox sizes in triples (default %(default)s)")
    ap.add_argument("--knowrob", default=str(DEFAULT_KNOWROB), help="path of knowrob.owl (default %(default)s)")
    ap.add_argument("--engines", default=",".join(ENGINES), help="engines to run (default %(default)s)")
    ap.add_argument("--runs", type=int, default=50, help="timed runs per question after the cold one")
    ap.add_argument("--query-budget", type=float, default=20.0,
                    help="stop timing a question after this many seconds (at least 3 runs)")
    ap.add_argument("--question-seconds", type=float, default=1800.0,
                    help="reasoning budget of one question of ours, HOMEKB_QUERY_SECONDS (default %(default)s)")
    ap.add_argument("--peer-timeout", type=float, default=900.0, help="seconds per peer run (default 900)")
    ap.add_argument("--ours-timeout", type=float, default=1800.0, help="seconds per run of ours (default 1800)")
    ap.add_argument("--mem-limit", type=float, default=12.0,
                    help="address-space cap per engine subprocess, GiB (0: none; default %(default)s)")
    ap.add_argument("--save", help="also write the raw results as JSON to this file")
    ap.add_argument("--keep", action="store_true", help="keep the generated data")
    ap.add_argument("--engine", choices=ENGINES, help="(subprocess) run one engine on --dataset")
    ap.add_argument("--dataset", help="(with --engine) a spec .json, or thesis, knowrob, 1e4, ...")
    ap.add_argument("--json", action="store_true", help="(with --engine) print the result as one JSON line")
    args = ap.parse_args(argv)
    if args.engine:
        if not args.dataset:
            ap.error("--engine needs --dataset")
        return child(args)
    return parent(args)


if __name__ == "__main__":
    sys.exit(main())
