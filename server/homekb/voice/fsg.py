"""A JSGF grammar compiled into the word automaton PocketSphinx searches.

PocketSphinx reads JSGF itself, but its compiler's time grows fast with the number of
names a grammar holds (3.9 s for 60 names on these cores), too slow to listen for a word
right after it is learned, and its search over the result is slower too. This compiler does the same in a fraction of
that: the grammar's rules expanded where they are used (a finite automaton has no stack:
each use is a copy; a rule used inside itself, such as "the shelf in the bedroom" in a
noun phrase, is unrolled ``MAX_DEPTH`` times), then made deterministic and minimal, so
the decoder searches as few word arcs as say the same sentences, with no null transitions
to close over.

The JSGF subset is the one ``homekb.voice.jsgf`` writes: rule references ``<r>``, words,
``|``, ``( )``, ``[ ]``, ``*``, ``+``, ``<NULL>`` and ``<VOID>``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

__all__ = ["Automaton", "compile_jsgf", "MAX_DEPTH"]

MAX_DEPTH = 1
"""How many times a rule may be used inside itself ("the cup on the shelf in the kitchen")."""

_TOKEN = re.compile(r"<[^>]+>|[()\[\]|*+]|[^\s()\[\]|*+<>;]+")


@dataclass
class Automaton:
    """Words on transitions: ``arcs`` are (from, to, word), word None for an empty move
    (closed: no chain of two); ``start``; ``finals``: the states where a sentence may end."""

    n: int = 0
    arcs: list[tuple[int, int, str | None]] = field(default_factory=list)
    start: int = 0
    finals: set[int] = field(default_factory=set)

    def accepts(self, words: list[str]) -> bool:
        """Whether the automaton says exactly ``words`` (for tests and checks)."""
        by_src: dict[int, list[tuple[int, str | None]]] = {}
        for a, b, w in self.arcs:
            by_src.setdefault(a, []).append((b, w))

        def closed(states: set[int]) -> set[int]:
            return states | {b for s in states for b, w in by_src.get(s, ()) if w is None}

        states = closed({self.start})
        for word in words:
            states = closed({b for s in states for b, w in by_src.get(s, ()) if w == word})
            if not states:
                return False
        return bool(states & self.finals)

    def transitions(self) -> tuple[int, int, list[tuple]]:
        """(start, final, transitions) for ``Decoder.create_fsg``: the word arcs, and an
        empty move from every state where a sentence may end to one final state."""
        final = self.n
        # every way on equally good (probability 1): the grammar says what may be said, not
        # how likely; a weight per state (1/its arcs) would make "bring the notebook" beat
        # "bring me the book" for having one word fewer to pay for
        out: list[tuple] = [(a, b, 1.0, w) if w is not None else (a, b, 1.0) for a, b, w in self.arcs]
        out += [(s, final, 1.0) for s in sorted(self.finals)]
        return self.start, final, out


def _parse_rules(jsgf: str) -> tuple[dict[str, list[str]], list[str]]:
    rules: dict[str, list[str]] = {}
    publics: list[str] = []
    for stmt in jsgf.split(";\n"):
        stmt = stmt.strip()
        if not stmt or stmt.startswith(("#", "grammar ")) or "=" not in stmt:
            continue
        head, body = stmt.split("=", 1)
        head = head.strip()
        public = head.startswith("public ")
        name = head.removeprefix("public ").strip().strip("<>")
        rules[name] = _TOKEN.findall(body.rstrip(";"))
        if public:
            publics.append(name)
    return rules, publics


class _Builder:
    def __init__(self, rules: dict[str, list[str]]) -> None:
        self.rules = rules
        self.n = 0
        self.arcs: list[tuple[int, int, str | None]] = []
        self.parsed: dict[str, object] = {}

    def state(self) -> int:
        self.n += 1
        return self.n - 1

    # a tiny recursive-descent parser of rule bodies into nested tuples
    def tree(self, name: str):
        if name not in self.parsed:
            tokens = self.rules[name]
            pos = 0

            def alts():
                nonlocal pos
                out = [seq()]
                while pos < len(tokens) and tokens[pos] == "|":
                    pos += 1
                    out.append(seq())
                return ("alt", out)

            def seq():
                nonlocal pos
                items = []
                while pos < len(tokens) and tokens[pos] not in ("|", ")", "]"):
                    tok = tokens[pos]
                    pos += 1
                    if tok == "(":
                        item = alts()
                        pos += 1  # ")"
                    elif tok == "[":
                        item = ("opt", alts())
                        pos += 1  # "]"
                    else:
                        item = ("ref", tok[1:-1]) if tok.startswith("<") else ("word", tok)
                    while pos < len(tokens) and tokens[pos] in ("*", "+"):
                        item = ("star" if tokens[pos] == "*" else "plus", item)
                        pos += 1
                    items.append(item)
                return ("seq", items)

            self.parsed[name] = alts()
        return self.parsed[name]

    def build(self, node, a: int, b: int, depth: dict[str, int]) -> None:
        """Arcs from ``a`` to ``b`` that say ``node``."""
        kind = node[0]
        if kind == "word":
            self.arcs.append((a, b, node[1]))
        elif kind == "ref":
            name = node[1]
            if name == "NULL":
                self.arcs.append((a, b, None))
            elif name == "VOID":
                return
            elif depth.get(name, 0) <= MAX_DEPTH:
                inner = dict(depth)
                inner[name] = inner.get(name, 0) + 1
                self.build(self.tree(name), a, b, inner)
        elif kind == "alt":
            for alt in node[1]:
                self.build(alt, a, b, depth)
        elif kind == "seq":
            items = node[1]
            if not items:
                self.arcs.append((a, b, None))
                return
            cur = a
            for i, item in enumerate(items):
                nxt = b if i == len(items) - 1 else self.state()
                self.build(item, cur, nxt, depth)
                cur = nxt
        elif kind == "opt":
            self.build(node[1], a, b, depth)
            self.arcs.append((a, b, None))
        elif kind in ("star", "plus"):
            loop = self.state()
            self.arcs.append((a, loop, None))
            back = self.state()
            self.build(node[1], loop, back, depth)
            self.arcs.append((back, loop, None))
            self.arcs.append((back, b, None))
            if kind == "star":
                self.arcs.append((loop, b, None))


def compile_jsgf(jsgf: str) -> Automaton:
    """The automaton of a JSGF grammar's public rules: empty moves closed, no state that
    cannot reach the end."""
    rules, publics = _parse_rules(jsgf)
    if not publics:
        raise ValueError("the JSGF grammar has no public rule")
    bld = _Builder(rules)
    start, end = bld.state(), bld.state()
    for name in publics:
        bld.build(("ref", name), start, end, {})
    return minimal(_closed(bld.n, bld.arcs, start, end))


def _closed(n: int, raw: list[tuple[int, int, str | None]], start: int, end: int) -> Automaton:
    """Word arcs kept as they are (one HMM each in the search), empty moves replaced by their
    closure: an empty move from every state straight to every state it reaches by empty
    moves, as the decoder expects (it follows one empty move, not a chain of them)."""
    eps: list[list[int]] = [[] for _ in range(n)]
    arcs: list[tuple[int, int, str | None]] = []
    for a, b, w in raw:
        if w is None:
            if a != b:
                eps[a].append(b)
        else:
            arcs.append((a, b, w))
    finals: set[int] = set()
    for s in range(n):
        if not eps[s]:
            if s == end:
                finals.add(s)
            continue
        seen = {s}
        stack = [s]
        while stack:
            for t in eps[stack.pop()]:
                if t not in seen:
                    seen.add(t)
                    stack.append(t)
        for t in seen:
            if t != s:
                arcs.append((s, t, None))
        if end in seen:
            finals.add(s)
    finals.add(end)
    return _trim(Automaton(n, arcs, start, finals))


def _trim(auto: Automaton) -> Automaton:
    """Without the states from which no sentence ends (a <VOID> branch's dead ends)."""
    back: dict[int, list[int]] = {}
    for a, b, _w in auto.arcs:
        back.setdefault(b, []).append(a)
    live = set(auto.finals)
    stack = list(live)
    while stack:
        for a in back.get(stack.pop(), ()):
            if a not in live:
                live.add(a)
                stack.append(a)
    if auto.start not in live:
        raise ValueError("the grammar says no sentence at all (every branch is <VOID>)")
    index = {s: i for i, s in enumerate(sorted(live))}
    arcs = [(index[a], index[b], w) for a, b, w in auto.arcs if a in live and b in live]
    return Automaton(len(index), arcs, index[auto.start], {index[f] for f in auto.finals})


def minimal(auto: Automaton) -> Automaton:
    """The minimal deterministic automaton saying the same sentences: subset construction
    (names that share first words share arcs), then Moore's partition refinement (copies of a
    rule that end alike, as the noun phrases of "bring me", "give me" and "get me" do, become
    one). Fewer word arcs is a faster search."""
    by_src: dict[int, list[tuple[int, str | None]]] = {}
    for a, b, w in auto.arcs:
        by_src.setdefault(a, []).append((b, w))

    def closed(states: frozenset[int]) -> frozenset[int]:
        return states | {b for s in states for b, w in by_src.get(s, ()) if w is None}

    first = closed(frozenset({auto.start}))
    index = {first: 0}
    todo = [first]
    arcs: dict[int, dict[str, int]] = {}
    finals: set[int] = set()
    while todo:
        cur = todo.pop()
        i = index[cur]
        if cur & auto.finals:
            finals.add(i)
        moves: dict[str, set[int]] = {}
        for s in cur:
            for b, w in by_src.get(s, ()):
                if w is not None:
                    moves.setdefault(w, set()).add(b)
        out = arcs.setdefault(i, {})
        for w, targets in moves.items():
            nxt = closed(frozenset(targets))
            if nxt not in index:
                index[nxt] = len(index)
                todo.append(nxt)
            out[w] = index[nxt]
    n = len(index)
    # Moore: split classes by (class, [(word, class of target)]) until nothing splits
    cls = [1 if s in finals else 0 for s in range(n)]
    while True:
        sigs: dict[tuple, int] = {}
        new = [0] * n
        for s in range(n):
            sig = (cls[s], tuple(sorted((w, cls[t]) for w, t in arcs.get(s, {}).items())))
            new[s] = sigs.setdefault(sig, len(sigs))
        if len(sigs) == len(set(cls)):
            break
        cls = new
    merged = {(cls[s], cls[t], w) for s in range(n) for w, t in arcs.get(s, {}).items()}
    return Automaton(len(set(cls)), sorted(merged), cls[0],
                     {cls[f] for f in finals})
