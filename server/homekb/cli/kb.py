"""``homekb ask``, ``homekb kb export|import|check|info|repair|compact`` and ``homekb repl``: the KB itself.

DL queries and the consistency check run against a local KB or a server (--server);
export, import, info and the REPL need the data directory, so they are local only.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
from pathlib import Path

from homekb.api.vocab import short_iri
from homekb.cli.common import (EXIT_FAIL, EXIT_OK, Subparsers, add_common, add_remote, format_entities,
                               open_either, open_kb, shows_help)
from homekb.kb.store_lock import StoreLock
from homekb.paths import PROLOG_DIR

KINDS = ("instances", "subclasses", "superclasses", "equivalent")


def add_ask(sub: Subparsers) -> None:
    ask = sub.add_parser("ask", help="answer a DL query (Manchester syntax)",
                         description='Answer a Manchester-syntax class expression, e.g. '
                                     '"Drink and (hasDefaultLocation some Table)". Names are labels, '
                                     "local names, prefixed names (home:Mug) or <IRIs>.")
    ask.add_argument("query")
    kind = ask.add_mutually_exclusive_group()
    for k in KINDS:
        kind.add_argument(f"--{k}", dest="kind", action="store_const", const=k,
                          help=f"list the {k}" + (" (default)" if k == "instances" else ""))
    ask.add_argument("--direct", action="store_true", help="only direct answers (nearest classes, "
                     "most specific instances; stated equivalences)")
    ask.add_argument("--limit", type=int, metavar="N",
                     help="one page of at most N answers (in IRI order), with how many there are in all")
    ask.add_argument("--offset", type=int, default=0, metavar="K", help="the page starts after K answers")
    ask.add_argument("--no-labels", dest="labels", action="store_false",
                     help="leave the labels out (cheaper for a large answer)")
    ask.add_argument("--json", action="store_true", help="print the answer as JSON")
    add_common(ask)
    add_remote(ask)
    ask.set_defaults(handler=_ask)


def add_kb(sub: Subparsers) -> None:
    kb = sub.add_parser("kb", help="maintain the knowledge base: export, import, check, info")
    kb.set_defaults(handler=shows_help(kb))
    kbsub = kb.add_subparsers(dest="kb_command", metavar="ACTION")
    exp = kbsub.add_parser("export", help="write the whole KB as Turtle (Protégé opens it)")
    exp.add_argument("file", type=Path)
    add_common(exp)
    exp.set_defaults(handler=_export)
    imp = kbsub.add_parser("import", help="load a Turtle or RDF/XML file (e.g. knowrob.owl) into its own graph")
    imp.add_argument("file", type=Path)
    imp.add_argument("--graph", default=None, help="graph name (default: import:<file name>)")
    add_common(imp)
    imp.set_defaults(handler=_import)
    chk = kbsub.add_parser("check", help="check consistency; exit status 1 when inconsistent")
    chk.add_argument("--json", action="store_true")
    add_common(chk)
    add_remote(chk)
    chk.set_defaults(handler=_check)
    info = kbsub.add_parser("info", help="graphs, sizes and sources of the KB")
    info.add_argument("--json", action="store_true")
    add_common(info)
    info.set_defaults(handler=_info)
    rep = kbsub.add_parser("repair", help="make a store that opened read-only writable again "
                           "(keeps every whole write; says what it removed)")
    add_common(rep)
    rep.set_defaults(handler=_repair)
    comp = kbsub.add_parser("compact", help="fold the journal into a new snapshot (crash-safe)")
    add_common(comp)
    comp.set_defaults(handler=_compact)


def add_repl(sub: Subparsers) -> None:
    repl = sub.add_parser("repl", help="an SWI-Prolog toplevel with the KB loaded (type help. there)")
    add_common(repl)
    repl.set_defaults(handler=_repl)


def _ask(args: argparse.Namespace) -> int:
    with open_either(args) as kb:
        answer = kb.ask(args.query, kind=args.kind or "instances", direct=args.direct,
                        limit=args.limit, offset=args.offset, labels=args.labels)
    if args.json:
        print(json.dumps(answer.to_json(), indent=2, ensure_ascii=False))
        return EXIT_OK
    what = {"instances": "Instances", "subclasses": "Subclasses", "superclasses": "Superclasses",
            "equivalent": "Equivalent classes"}[answer.kind]
    direct = "Direct " + what.lower() if answer.direct else what
    if answer.total is None:
        print(f"{direct} of {answer.query}: {len(answer.results)}")
    else:
        shown = (f"{answer.offset + 1}-{answer.offset + len(answer.results)}" if answer.results
                 else "none")
        print(f"{direct} of {answer.query}: {answer.total} ({shown} shown)")
    print(format_entities(answer.results) if args.labels else
          "\n".join(f"  {short_iri(e.iri)}" for e in answer.results) or "  (none)")
    return EXIT_OK


def _export(args: argparse.Namespace) -> int:
    with open_kb(args) as kb:
        n = kb.export(args.file)
    print(f"wrote {n} triples to {args.file}")
    return EXIT_OK


def _import(args: argparse.Namespace) -> int:
    with open_kb(args) as kb:
        info = kb.import_file(args.file, graph=args.graph)
        problems = kb.check()
    print(f"imported {info.triples} triples from {args.file} into graph {info.graph}")
    if problems:
        print(f"warning: the KB is now inconsistent ({len(problems)} problem(s)); "
              "see 'homekb kb check'", file=sys.stderr)
    return EXIT_OK


def _check(args: argparse.Namespace) -> int:
    with open_either(args) as kb:
        problems = kb.check()
    if args.json:
        print(json.dumps({"consistent": not problems, "violations": [
            {"rule": v.rule, "message": v.message,
             "triples": [[t.s, t.p, t.o if isinstance(t.o, str) else t.o.value] for t in v.triples]}
            for v in problems]}, indent=2, ensure_ascii=False))
    elif not problems:
        print("consistent: no violations")
    else:
        print(f"inconsistent: {len(problems)} violation(s)")
        for v in problems:
            print(f"- [{v.rule}] {v.message}")
            for t in v.triples:
                o = short_iri(t.o) if isinstance(t.o, str) else json.dumps(t.o.value)
                print(f"    {short_iri(t.s)} {short_iri(t.p)} {o}")
    return EXIT_OK if not problems else EXIT_FAIL


def _info(args: argparse.Namespace) -> int:
    with open_kb(args) as kb:
        stats = kb.stats()
        graphs = kb.graphs()
    if args.json:
        print(json.dumps({"data_dir": stats.data_dir, "triples": stats.triples,
                          "graphs": {g.graph: g.triples for g in graphs}, "sources": stats.sources},
                         indent=2))
        return EXIT_OK
    print(f"data directory: {stats.data_dir}")
    print(f"triples: {stats.triples} in {stats.graphs} graph(s)")
    for g in graphs:
        print(f"  {g.graph}: {g.triples}")
    return EXIT_OK


def _repair(args: argparse.Namespace) -> int:
    with open_kb(args) as kb:
        if not kb.store_report.read_only:
            print(f"nothing to repair: {kb.data_dir} opens read-write")
            return EXIT_OK
        for line in kb.repair():
            print(line)
    print("repaired: the store is writable again")
    return EXIT_OK


def _compact(args: argparse.Namespace) -> int:
    with open_kb(args) as kb:
        kb.compact()
    print(f"compacted {kb.data_dir}")
    return EXIT_OK


def _repl(args: argparse.Namespace) -> int:
    swipl = shutil.which("swipl")
    if swipl is None:
        print("homekb: swipl not found: run scripts/setup.sh", file=sys.stderr)
        return EXIT_FAIL
    kb = open_kb(args)
    kb.open()  # make sure the ontology and the world are in the data directory
    data_dir = str(kb.data_dir.resolve())
    kb.close()
    # swipl cannot flock: it inherits the lock's descriptor, held until it exits.
    lock = StoreLock(kb.data_dir)
    lock.acquire()
    lock.inheritable_fd()
    # The data directory travels as a program argument (data), never inside a goal.
    os.execv(swipl, [swipl, "-q", str(PROLOG_DIR / "repl.pl"), "--", data_dir])
    return EXIT_FAIL  # not reached
