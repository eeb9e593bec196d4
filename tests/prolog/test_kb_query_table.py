"""prolog/kb_query.pl's table of knowledge methods is the declared read-only ones that take names.

The Prolog side must not import Python, so kb_query.pl keeps its own table
(``kb_query_method/3``: name, argument roles, answer type). This test reads it from a real
swipl and compares it with :func:`homekb.api.protocol.declared_methods`: every declared
method that only reads, is a ``call_method/3`` clause, takes only names (strings checked as
names) and flags (bools), and answers something a query row can hold (an entity, a literal,
a truth value, a text, or a list of them) is in the table, with its arguments in
declaration order; nothing else is.
"""

from __future__ import annotations

import inspect
import shutil
import subprocess
from typing import Any

import pytest

from homekb.api.protocol import Declared, Text, declared_methods
from homekb.api.types import Entity, LiteralValue, Value
from homekb.paths import PROLOG_DIR

# The answer types a row can hold, and the kb_query.pl answer type that stands for each.
ANSWERS: dict[Any, set[str]] = {
    Entity: {"entity"},
    Entity | None: {"entity"},
    list[Entity]: {"entities"},
    list[str]: {"entities"},   # get_classes_name: IRIs in Prolog, local names in Python
    list[LiteralValue]: {"literals"},
    list[Value]: {"values"},
    bool: {"bool"},
    str: {"text"},
}

# Fixed goal text: no data of any caller goes into it.
_GOAL = ("use_module(kb_query), forall(kb_query_method(N, Rs, A), "
         "(atomic_list_concat(Rs, ',', R), format('~w ~w ~w~n', [N, A, R])))")


def prolog_table() -> dict[str, tuple[tuple[str, ...], str]]:
    """kb_query_method/3 as {name: (argument roles, answer type)}, read from swipl."""
    swipl = shutil.which("swipl")
    if swipl is None:
        pytest.fail("swipl not found: run scripts/setup.sh", pytrace=False)
    proc = subprocess.run([swipl, "--no-packs", "-q", "-g", _GOAL, "-t", "halt"], cwd=PROLOG_DIR,
                          capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    assert proc.returncode == 0 and not proc.stderr.strip(), proc.stderr
    table = {}
    for line in proc.stdout.splitlines():
        name, answer, *roles = line.split(" ")
        table[name] = (tuple(r for r in ",".join(roles).split(",") if r), answer)
    return table


def takes_names(d: Declared) -> bool:
    """Every argument is a name (a string checked as a name) or a flag."""
    for p in d.parameters:
        if p.annotation is bool:
            continue
        if p.annotation is str and d.text_of(p.name) is Text.NAME:
            continue
        return False
    return True


def queryable() -> dict[str, Declared]:
    """The declared methods the query language must offer as predicates."""
    return {d.prolog: d for d in declared_methods()
            if d.read_only and d.prolog is not None and takes_names(d) and d.returns in ANSWERS}


def role_fits(param: inspect.Parameter, role: str) -> bool:
    """A bool parameter is a flag, ``kind`` an entity kind, any other string a name."""
    if param.annotation is bool:
        return role == "bool"
    if param.name == "kind":
        return role == "kind"
    return role not in {"bool", "kind"}


def test_table_is_the_declared_read_only_name_methods():
    table = prolog_table()
    wanted = queryable()
    assert set(table) == set(wanted), (f"missing in kb_query.pl: {sorted(set(wanted) - set(table))}; "
                                       f"not declared so: {sorted(set(table) - set(wanted))}")
    for name, d in wanted.items():
        roles, answer = table[name]
        assert len(roles) == len(d.parameters), f"{name}: {roles} for {[p.name for p in d.parameters]}"
        bad = [(p.name, r) for p, r in zip(d.parameters, roles) if not role_fits(p, r)]
        assert not bad, f"{name}: argument roles out of declaration order: {bad}"
        assert answer in ANSWERS[d.returns], f"{name}: answer {answer} for {d.returns}"


def test_rule_leaves_out_what_a_row_cannot_hold():
    """The rule is not vacuous: expression-, text- and list-taking methods and structured
    answers stay out, Table 2.1 and 2.2 methods are in."""
    names = set(queryable())
    assert {"get_instances_of_class_expression", "get_owl_literal_of_datatype", "facts",
            "default_locations", "known_locations", "lexicon", "check", "stats"}.isdisjoint(names)
    assert {"get_all_classes_of_individual", "individual_belongs_to_class", "get_one_class",
            "get_super_classes_of_class"} <= names
