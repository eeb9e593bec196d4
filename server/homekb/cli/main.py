"""The ``homekb`` command: knowledge queries, KB maintenance, the Prolog REPL, the demo.

Each subcommand is a thin shell over the knowledge facade; errors a user can
cause are printed as one clear message (with the column for DL syntax errors)
and give a non-zero exit status: 2 for bad input, 1 for everything else.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
from collections.abc import Sequence
from pathlib import Path

from homekb.api import errors
from homekb.api.vocab import short_iri
from homekb.lang.manchester import DLSyntaxError
from homekb.paths import DEFAULT_WORLD, PROLOG_DIR, default_data_dir

EXIT_OK, EXIT_FAIL, EXIT_USAGE = 0, 1, 2


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--data-dir", type=Path, default=None, metavar="DIR",
                   help=f"the KB's data directory (default: $HOMEKB_DATA or {default_data_dir()})")
    p.add_argument("--world", type=Path, default=DEFAULT_WORLD, metavar="FILE",
                   help="the house world file to load (default: the built-in thesis house)")


def _remote(p: argparse.ArgumentParser) -> None:
    """--server: run the command against a homekb server instead of a local KB."""
    p.add_argument("--server", default=os.environ.get("HOMEKB_SERVER") or None, metavar="HOST:PORT",
                   help="ask a running homekb server (default: $HOMEKB_SERVER; none: a local KB)")
    p.add_argument("--tls-ca", type=Path, default=None, metavar="PEM",
                   help="with --server: use TLS, trusting the certificates in PEM")
    p.add_argument("--token-file", type=Path, default=None, metavar="FILE",
                   help="with --server: the bearer token (default: $HOMEKB_TOKEN)")


def _client(args: argparse.Namespace):
    from homekb.rpc.client import HomekbClient

    try:
        token = args.token_file.read_text(encoding="utf-8").strip() if args.token_file else None
        roots = args.tls_ca.read_bytes() if args.tls_ca else None
    except OSError as exc:
        raise errors.InvalidArgument(f"cannot read {exc.filename}: {exc.strerror}") from None
    return HomekbClient(args.server, token=token, root_certificates=roots)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="homekb",
        description="The knowledge brain of a home service robot: an OWL ontology of the home "
                    "with SWI-Prolog reasoning.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    ask = sub.add_parser("ask", help="answer a DL query (Manchester syntax)",
                         description='Answer a Manchester-syntax class expression, e.g. '
                                     '"Drink and (hasDefaultLocation some Table)". Names are labels, '
                                     "local names, prefixed names (home:Mug) or <IRIs>.")
    ask.add_argument("query")
    kind = ask.add_mutually_exclusive_group()
    for k in ("instances", "subclasses", "superclasses", "equivalent"):
        kind.add_argument(f"--{k}", dest="kind", action="store_const", const=k,
                          help=f"list the {k}" + (" (default)" if k == "instances" else ""))
    ask.add_argument("--direct", action="store_true", help="only direct answers (nearest classes, "
                     "most specific instances; stated equivalences)")
    ask.add_argument("--json", action="store_true", help="print the answer as JSON")
    _common(ask)
    _remote(ask)

    kb = sub.add_parser("kb", help="maintain the knowledge base: export, import, check, info")
    kbsub = kb.add_subparsers(dest="kb_command", metavar="ACTION")
    exp = kbsub.add_parser("export", help="write the whole KB as Turtle (Protégé opens it)")
    exp.add_argument("file", type=Path)
    _common(exp)
    imp = kbsub.add_parser("import", help="load a Turtle or RDF/XML file (e.g. knowrob.owl) into its own graph")
    imp.add_argument("file", type=Path)
    imp.add_argument("--graph", default=None, help="graph name (default: import:<file name>)")
    _common(imp)
    chk = kbsub.add_parser("check", help="check consistency; exit status 1 when inconsistent")
    chk.add_argument("--json", action="store_true")
    _common(chk)
    _remote(chk)
    info = kbsub.add_parser("info", help="graphs, sizes and sources of the KB")
    info.add_argument("--json", action="store_true")
    _common(info)

    say = sub.add_parser("say", help="give the robot a command; it asks when it must, then plans",
                         description='Interpret a command such as "Bring me the book": the robot '
                                     "asks its questions on the terminal (or takes --answer in "
                                     "order), then prints the plan and the steps by kind.")
    say.add_argument("text", metavar="COMMAND", help='what you say, e.g. "Bring me the book"')
    say.add_argument("--answer", action="append", default=[], metavar="TEXT",
                     help="an answer to the robot's next question (repeat for several); "
                          "with --answer no terminal is used")
    say.add_argument("--policy", choices=("best", "fixed"), default="best",
                     help="question policy: best split (default) or the thesis's fixed order")
    say.add_argument("--json", action="store_true", help="print the whole result as JSON")
    _common(say)
    _remote(say)

    parse = sub.add_parser("parse", help="show the goals of a command, grounded, before refinement")
    parse.add_argument("text", metavar="COMMAND")
    parse.add_argument("--json", action="store_true", help="print the goals as JSON")
    _common(parse)
    _remote(parse)

    repl = sub.add_parser("repl", help="an SWI-Prolog toplevel with the KB loaded (type help. there)")
    _common(repl)

    demo = sub.add_parser("demo", help="the main demo: the thesis's chapter 2 experiment, run in the "
                                       "simulated house, with its report and map")
    demo.add_argument("--out", type=Path, default=Path("out/demo"), metavar="DIR",
                      help="where to write report.json and map.png (default: out/demo)")

    from homekb_sim.cli import add_parser as _episode_parser

    _episode_parser(sub)

    from homekb.cli.learn import add_parsers as _learning_parsers

    _learning_parsers(sub, _common)
    _remote(sub.choices["learn"])

    serve = sub.add_parser("serve", help="run the gRPC server (Knowledge and Command services)",
                           description="Serve the KB over gRPC on 127.0.0.1 (health checking and "
                                       "reflection included); SIGTERM stops it gracefully.")
    from homekb.rpc.server import add_arguments as _serve_arguments

    _serve_arguments(serve)
    _common(serve)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return EXIT_USAGE
    if args.command == "kb" and args.kb_command is None:
        parser.parse_args(["kb", "--help"])
    try:
        return _dispatch(args)
    except DLSyntaxError as exc:
        print(exc, file=sys.stderr)
        return EXIT_USAGE
    except errors.InvalidArgument as exc:
        print(f"homekb: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except errors.KBError as exc:
        print(f"homekb: {exc}", file=sys.stderr)
        return EXIT_FAIL
    except ValueError as exc:  # world files: WorldError says file and path
        print(f"homekb: {exc}", file=sys.stderr)
        return EXIT_FAIL
    except KeyboardInterrupt:
        return 130


def _open_kb(args: argparse.Namespace):
    from homekb.kb.knowledge import KnowledgeBase

    return KnowledgeBase(args.data_dir, world=args.world)


def _dispatch(args: argparse.Namespace) -> int:
    if args.command == "ask":
        return _ask(args)
    if args.command == "kb":
        return {"export": _export, "import": _import, "check": _check, "info": _info}[args.kb_command](args)
    if args.command == "repl":
        return _repl(args)
    if args.command == "say":
        return _say(args)
    if args.command == "parse":
        return _parse(args)
    if args.command == "serve":
        from homekb.rpc.server import serve

        return serve(args)
    if args.command == "demo":
        from homekb_sim.demo import run_demo

        return run_demo(args.out, sys.stdout)
    if args.command == "episode":
        from homekb_sim.cli import run as _run_episodes

        return _run_episodes(args)
    if args.command in ("learn", "images"):
        from homekb.cli.learn import run as _run_learning

        return _run_learning(args, _open_kb, build_parser())
    raise AssertionError(args.command)


def _ask(args: argparse.Namespace) -> int:
    with (_client(args) if args.server else _open_kb(args)) as kb:
        answer = kb.ask(args.query, kind=args.kind or "instances", direct=args.direct)
    if args.json:
        print(json.dumps(answer.to_json(), indent=2, ensure_ascii=False))
        return EXIT_OK
    what = {"instances": "Instances", "subclasses": "Subclasses", "superclasses": "Superclasses",
            "equivalent": "Equivalent classes"}[answer.kind]
    direct = "Direct " + what.lower() if answer.direct else what
    print(f"{direct} of {answer.query}: {len(answer.results)}")
    print(format_entities(answer.results))
    return EXIT_OK


def format_entities(entities, indent: str = "  ") -> str:
    """One entity a line: its label, then its prefixed name."""
    if not entities:
        return f"{indent}(none)"
    width = max(len(e.label) for e in entities)
    return "\n".join(f"{indent}{e.label.ljust(width)}  {short_iri(e.iri)}" for e in entities)


def _say(args: argparse.Namespace) -> int:
    from homekb.api.questions import ScriptedUser, TerminalUser
    from homekb.dialog.interpret import Interpreter

    # Without --answer the questions go to the terminal (stderr with --json, to keep
    # stdout JSON) and the answers come from stdin, a terminal or a pipe.
    interactive = not args.answer
    user = (TerminalUser(sys.stdin, sys.stderr if args.json else sys.stdout) if interactive
            else ScriptedUser(list(args.answer)))
    if args.server:
        with _client(args) as client:
            result = client.say(args.text, user=user, policy=args.policy)
    else:
        with _open_kb(args) as kb:
            result = Interpreter(kb, policy=args.policy).run(args.text, user)
    if args.json:
        print(json.dumps(result.to_json(), indent=2, ensure_ascii=False, default=str))
    else:
        print(format_interpretation(result, show_dialog=not interactive))
    return EXIT_OK if result.ok else EXIT_FAIL


def format_interpretation(result, show_dialog: bool = True) -> str:
    """The dialog, the plan and the steps table, for a terminal."""
    lines = []
    if show_dialog and result.record.transcript:
        lines.append("Dialog:")
        for ex in result.record.transcript:
            lines.append(f"  robot: {ex.question}")
            lines.append(f"  you:   {ex.answer if ex.answer is not None else '(no answer)'}")
    if not result.ok:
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
    from homekb.dialog.interpret import parse_goals

    if args.server:
        with _client(args) as client:
            goals = client.parse(args.text)
    else:
        with _open_kb(args) as kb:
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


def _export(args: argparse.Namespace) -> int:
    with _open_kb(args) as kb:
        n = kb.export(args.file)
    print(f"wrote {n} triples to {args.file}")
    return EXIT_OK


def _import(args: argparse.Namespace) -> int:
    with _open_kb(args) as kb:
        info = kb.import_file(args.file, graph=args.graph)
        problems = kb.check()
    print(f"imported {info.triples} triples from {args.file} into graph {info.graph}")
    if problems:
        print(f"warning: the KB is now inconsistent ({len(problems)} problem(s)); "
              "see 'homekb kb check'", file=sys.stderr)
    return EXIT_OK


def _check(args: argparse.Namespace) -> int:
    with (_client(args) if args.server else _open_kb(args)) as kb:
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
    with _open_kb(args) as kb:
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


def _repl(args: argparse.Namespace) -> int:
    swipl = shutil.which("swipl")
    if swipl is None:
        print("homekb: swipl not found: run scripts/setup.sh", file=sys.stderr)
        return EXIT_FAIL
    kb = _open_kb(args)
    kb.open()  # make sure the ontology and the world are in the data directory
    data_dir = str(kb.data_dir.resolve())
    kb.close()
    # The data directory travels as a program argument (data), never inside a goal.
    os.execv(swipl, [swipl, "-q", str(PROLOG_DIR / "repl.pl"), "--", data_dir])
    return EXIT_FAIL  # not reached


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
