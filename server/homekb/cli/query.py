"""``homekb query`` and ``homekb tell``: the KnowRob-style query language from the shell.

Both run against a local KB or a server (--server) and give the same answers: the text is
parsed into goal data where the KB runs, never passed to Prolog as text.
"""

from __future__ import annotations

import argparse
import json

from homekb.api.types import Entity, LiteralValue, QueryAnswer, Value
from homekb.api.vocab import short_iri
from homekb.cli.common import EXIT_OK, Subparsers, add_common, add_remote, open_either
from homekb.lang.query import CORE, DEFAULT_ROWS, MAX_ROWS


def add_query(sub: Subparsers) -> None:
    q = sub.add_parser("query", help="answer a KnowRob-style query: triple/3, has_type/2, instance_of/2, ...",
                       description="Answer a conjunction of goals, e.g. "
                                   "\"instance_of(X, drink), is_at(X, P)\" or "
                                   "\"triple(X, rdf:type, home:'Mug'), has_type(X, C)\". "
                                   f"Predicates: {', '.join(CORE)} and the read-only knowledge methods "
                                   "with the answer as the last argument (room_of(mug, R)). Names are "
                                   "labels (\"salad bowl\"), bare lower-case words, prefixed names "
                                   "(home:'Mug', hw:mug) or <IRIs>; variables start with a capital or _.")
    q.add_argument("query")
    q.add_argument("--limit", type=int, default=DEFAULT_ROWS, metavar="N",
                   help=f"at most N rows (default {DEFAULT_ROWS}, at most {MAX_ROWS})")
    q.add_argument("--json", action="store_true", help="print the answer as JSON")
    add_common(q)
    add_remote(q)
    q.set_defaults(handler=_query)


def add_tell(sub: Subparsers) -> None:
    t = sub.add_parser("tell", help="write ground statements: triple/3, has_type/2, is_at/2",
                       description="Write statements as one checked, journaled, all-or-nothing change, "
                                   "e.g. \"is_at(hw:mug, hw:dining_table)\" or "
                                   "\"has_type(hw:cup2, home:Cup), is_at(hw:cup2, kitchen)\". "
                                   "A change that would make the KB inconsistent is refused and "
                                   "nothing is written.")
    t.add_argument("statements")
    add_common(t)
    add_remote(t)
    t.set_defaults(handler=_tell)


def shown_value(v: Value) -> str:
    """A binding as ``homekb ask`` shows an entity (label, then prefixed name), or a literal."""
    if isinstance(v, Entity):
        short = short_iri(v.iri)
        return f"{v.label} ({short})" if v.label and v.label != short else short
    assert isinstance(v, LiteralValue)
    text = json.dumps(v.value, ensure_ascii=False)
    if v.lang:
        return f"{text}@{v.lang}"
    return f"{text}^^{short_iri(v.datatype)}" if v.datatype else text


def format_answer(answer: QueryAnswer) -> str:
    """The bindings as a table: a column per variable, a row per solution."""
    n = len(answer.rows)
    more = " (more left out: raise --limit)" if answer.truncated else ""
    if not answer.vars:
        return ("true" if n else "false") + more
    cells = [[shown_value(v) for v in row] for row in answer.rows]
    widths = [max([len(name)] + [len(r[i]) for r in cells]) for i, name in enumerate(answer.vars)]
    lines = ["  ".join(name.ljust(w) for name, w in zip(answer.vars, widths)).rstrip(),
             "  ".join("-" * w for w in widths)]
    lines += ["  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in cells]
    lines.append(f"{n} row{'s' if n != 1 else ''}{more}")
    return "\n".join(lines)


def _query(args: argparse.Namespace) -> int:
    with open_either(args) as kb:
        answer = kb.query(args.query, limit=args.limit)
    if args.json:
        print(json.dumps(answer.to_json(), indent=2, ensure_ascii=False))
    else:
        print(format_answer(answer))
    return EXIT_OK


def _tell(args: argparse.Namespace) -> int:
    with open_either(args) as kb:
        n = kb.tell(args.statements)
    print(f"asserted {n} triple{'s' if n != 1 else ''}")
    return EXIT_OK
