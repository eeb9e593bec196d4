"""``homekb repl`` driven as a terminal user drives it: through a pseudo-terminal.

A real ``homekb repl`` (the installed command, which execs swipl on prolog/repl.pl) runs on
a fresh data directory with the thesis house. A pty, not a pipe: SWI-Prolog's toplevel asks
"more?" after an answer with alternatives and reads single keys from a terminal, as a user
at the keyboard answers it (``;`` for the next answer, ``.`` to stop).

Checked: every example that ``help.`` prints runs and gives an answer, not an error or
``false``; a session of queries, writes and mistakes gives the expected answer to each, and
each mistake one clean ``ERROR:`` line; nothing anywhere looks like a stack trace or a
toplevel warning; a ``tell`` persists across a restart of the REPL, a raw ``rdf_assert``
is refused and leaves nothing behind.
"""

from __future__ import annotations

import os
import pty
import re
import select
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from conftest import HOMEKB

ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]|\x08|\x1b[=>]")
PROMPT = "?- "
#: the toplevel's prompt for a query, after a newline ("?- ", or "1 ?- " with history numbers)
PROMPT_END = re.compile(r"(?:^|\n)(?:\d+ )?\?- ?$")

#: what must never reach the user: stack traces, toplevel noise, debugger prompts
NOISE = ("^  Call:", "Unknown procedure", "Warning:", "goal (directive) failed", "ERROR: In:",
         "prolog_stack", "Redo:", "Unhandled exception", "However, there are definitions",
         "Exception:", "[debug]")


class Repl:
    """One ``homekb repl`` on a pty: send a query, get back what it printed."""

    def __init__(self, data_dir: Path, cwd: Path, timeout: float = 60) -> None:
        self.timeout = timeout
        self.master, slave = pty.openpty()
        env = dict(os.environ, HOMEKB_DATA=str(data_dir))
        exe = [str(HOMEKB)] if HOMEKB.exists() else ["python", "-m", "homekb.cli"]
        self.proc = subprocess.Popen(exe + ["repl"], stdin=slave, stdout=slave, stderr=slave,
                                     cwd=cwd, env=env, close_fds=True)
        os.close(slave)
        self.banner = self._answer(more=False)

    def _read(self, wait: float) -> str:
        """What arrives within ``wait`` seconds of quiet ('' when nothing)."""
        out = b""
        while True:
            ready, _, _ = select.select([self.master], [], [], wait)
            if not ready:
                return out.decode(errors="replace")
            try:
                chunk = os.read(self.master, 65536)
            except OSError:
                return out.decode(errors="replace")
            if not chunk:
                return out.decode(errors="replace")
            out += chunk

    def _answer(self, more: bool) -> str:
        """Read until the toplevel prompts for the next query, answering each "more?" with
        ``;`` (``more``: every answer) or ``.`` (the first answer is enough)."""
        text = ""
        end = time.monotonic() + self.timeout
        while time.monotonic() < end:
            text += self._read(0.4)
            clean = self.clean(text)
            if PROMPT_END.search(clean):
                return PROMPT_END.sub("\n", clean)
            body = clean.split("\n", 1)[1] if "\n" in clean else ""
            if body.strip() and clean.endswith(" "):
                os.write(self.master, b";" if more else b".")   # an answer waits for a key
            if self.proc.poll() is not None:
                return clean
        pytest.fail(f"the REPL gave no prompt within {self.timeout}s; so far:\n{self.clean(text)}")

    @staticmethod
    def clean(text: str) -> str:
        return ANSI.sub("", text).replace("\r", "")

    def ask(self, query: str, more: bool = False) -> str:
        """Type ``query`` and Enter; what the REPL printed, the echo and the next prompt left out."""
        os.write(self.master, query.encode() + b"\r")
        out = self._answer(more)
        out = out.split("\n", 1)[1] if "\n" in out else ""
        return out.strip()

    def close(self) -> int:
        os.write(self.master, b"halt.\r")
        try:
            rc = self.proc.wait(timeout=60)
        finally:
            os.close(self.master)
        return rc


@pytest.fixture
def repl_dir(tmp_path: Path) -> Path:
    d = tmp_path / "data"
    d.mkdir()
    return d


@pytest.fixture
def repl(repl_dir: Path, tmp_path: Path) -> Iterator[Repl]:
    r = Repl(repl_dir, tmp_path)
    yield r
    if r.proc.poll() is None:
        r.close()


def assert_clean(out: str, query: str) -> None:
    """No stack trace, no toplevel noise, at most one ERROR line."""
    for bad in NOISE:
        assert bad not in out, f"{query!r} printed {bad!r}:\n{out}"
    errors = [line for line in out.splitlines() if line.startswith("ERROR")]
    assert len(errors) <= 1, f"{query!r} printed more than one ERROR line:\n{out}"


def help_examples(help_text: str) -> list[str]:
    return [line.strip()[len(PROMPT):] for line in help_text.splitlines() if line.strip().startswith(PROMPT)]


def test_banner_names_the_store(repl: Repl):
    assert "triples from" in repl.banner and "Type help." in repl.banner
    assert_clean(repl.banner, "start")


def test_every_help_example_works(repl: Repl):
    help_text = repl.ask("help.")
    assert_clean(help_text, "help.")
    examples = help_examples(help_text)
    # every REPL predicate, every query predicate and every method predicate has one
    for pred in ("ask(", "tell(", "places(", "instances(", "check", "triple(", "has_type(", "is_at(",
                 "default_location(", "get_all_classes_of_individual(", "individual_belongs_to_class(",
                 "get_one_class(", "room_of(", "resolve("):
        assert any(e.startswith(pred) or f"({pred}" in e for e in examples), f"no help example for {pred}"
    assert len(examples) >= 50, examples
    for example in examples:
        out = repl.ask(example)
        assert_clean(out, example)
        assert not out.startswith("ERROR") and "\nERROR" not in out, f"{example}: {out}"
        assert out != "false." and not out.endswith("\nfalse."), f"{example} has no answer"


# (query, what the answer must contain); mistakes answer with one clean ERROR line
SESSION: list[tuple[str, str]] = [
    ('places("salad bowl", Ps).', "Ps = "),
    ('ask(has_type("salad bowl", C)).', "C = home:'SaladBowl'"),
    ('named("salad bowl", I).', "I = hw:salad_bowl"),
    ('ask(subclass_of("salad bowl", home:\'Bowl\')).', "true."),
    ('ask(label(hw:salad_bowl, L)).', 'L = "salad bowl"'),
    ('ask(triple(hw:mug, home:colour, C)).', 'C = "white"'),
    ('ask((instance_of(X, "drink"), is_at(X, hw:fridge))).', "X = hw:"),
    ('ask(foo(X)).', "ERROR: goal 1, foo/1: not a query predicate"),
    ('ask(has_type(X)).', "ERROR: goal 1, has_type/1: takes 2 argument(s)"),
    ('ask(default_location(X, P)).', "must be a name here"),
    ('ask(has_type(unicorn, C)).', "ERROR: goal 1, has_type/2: argument 1: unknown individual 'unicorn'"),
    ('isa(x).', "ERROR: isa/1 is not defined; there is isa/2"),
    ('instance_of(hw:mug, C).', "is a prefixed name where this predicate needs a full IRI"),
    ('types(X, Cs).', "ERROR: types/2: argument 1: a variable where a name is needed"),
    ('places(hw:nowhere_thing, Ps).', "ERROR: places/2: unknown individual"),
    ("rdf_assert(hw:raw_mug, rdf:type, home:'Mug').", "would write past the consistency check"),
    ("tell(has_type(hw:my_mug, home:'Mug')).", "told: 1 triple(s) written"),
    ("ask(has_type(hw:my_mug, home:'Mug')).", "true."),
    ("tell(has_type(hw:mug, home:'Room')).", "inconsistent"),
    ("ask(individual_belongs_to_class(hw:mug, home:'Room', B)).", "B = false"),
    ("tell([is_at(hw:my_mug, hw:kitchen_table)]).", "told: 1 triple(s) written"),
    ("ask(is_at(hw:my_mug, P)).", "P = hw:kitchen_table"),
    ("tell(instance_of(hw:my_mug, home:'Mug')).", "cannot be told"),
    ("tell(has_type(hw:my_mug, C)).", "must be a name here"),
]


def test_session_of_queries_writes_and_mistakes(repl: Repl, repl_dir: Path, tmp_path: Path):
    assert len(SESSION) >= 20
    for query, want in SESSION:
        out = repl.ask(query)
        assert_clean(out, query)
        assert want in out, f"{query}: expected {want!r} in:\n{out}"
        if want.startswith("ERROR") or "ERROR" in out:
            assert out.startswith("ERROR: "), f"{query}: {out}"
    assert repl.close() == 0

    again = Repl(repl_dir, tmp_path)
    try:
        out = again.ask("ask(is_at(hw:my_mug, P)).")
        assert "P = hw:kitchen_table" in out, out
        out = again.ask("ask(has_type(hw:my_mug, home:'Mug')).")
        assert out == "true.", out
        out = again.ask("ask(triple(hw:raw_mug, P, O)).")
        assert out == "false.", f"the raw rdf_assert left a triple: {out}"
        out = again.ask("ask(individual_belongs_to_class(hw:mug, home:'Room', B)).")
        assert "B = false" in out, out
    finally:
        assert again.close() == 0


def test_more_answers_on_request(repl: Repl):
    out = repl.ask('ask(instance_of(X, "drink")).', more=True)
    assert_clean(out, "all drinks")
    found = set(re.findall(r"X = hw:(\w+)", out))
    assert {"juice", "milk", "soda", "bottle_of_water", "bottle_of_wine"} <= found, out


def test_a_session_piped_in_gets_every_answer(repl_dir: Path, tmp_path: Path):
    """``homekb repl < session``: with no terminal, each query is answered in full (every
    solution, then the next query), not read as keystrokes: the "t" of the next line used
    to turn the tracer on at the toplevel's "more?"."""
    session = "\n".join([
        "ask(is_at(O, hw:kitchen_counter)).",
        "tell(is_at(hw:apple, hw:desk)).",             # a line starting with "t"
        "ask(is_at(hw:apple, P)).",
        "ask(instance_of(X, home:Mug)).",              # Mug is a Prolog variable here
        "ask(label(hw:mug, \"mug\")).",
        "ask(instance_of(hw:mug, home:'Furniture')).",
        "X = .",                                       # a syntax error, then on
        "named(\"couch\", I).",
        "halt.", "ask(never_read(X)).", ""])
    env = dict(os.environ, HOMEKB_DATA=str(repl_dir))
    exe = [str(HOMEKB)] if HOMEKB.exists() else ["python", "-m", "homekb.cli"]
    done = subprocess.run(exe + ["repl"], input=session, capture_output=True, text=True, cwd=tmp_path,
                          env=env, timeout=120)
    out = done.stdout + done.stderr
    assert done.returncode == 0, out
    for bad in NOISE:
        assert bad not in out, f"printed {bad!r}:\n{out}"
    assert "Trace commands" not in out and "Exit:" not in out
    counter = re.findall(r"^O = (hw:\w+)", done.stdout, re.M)
    assert len(counter) >= 2 and "hw:bottle_of_wine" in counter      # every solution, not the first
    assert "told: 1 triple(s) written" in done.stdout
    assert re.search(r"P = hw:desk\b", done.stdout)
    assert "ERROR: home:Name with a capital is a variable in Prolog: quote it, as in home:'Mug'" in done.stderr
    assert done.stdout.count("true.") == 2 and done.stdout.count("false.") == 1   # tell, label; Furniture
    assert "Syntax error" in done.stderr
    assert "I = hw:sofa." in done.stdout
    assert "never_read" not in out
