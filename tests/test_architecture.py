"""The structure holds: no import cycle between modules, and every import hidden inside a
function says why it is there.

import-linter (``lint-imports``, run by scripts/test.sh) checks the layers between packages;
these check what it does not: a cycle between two modules of one layer, and the
function-local imports that would otherwise hide part of the import graph.
"""

from __future__ import annotations

import ast
from pathlib import Path

import grimp

REPO = Path(__file__).resolve().parents[1]
PACKAGES = {"homekb": REPO / "server" / "homekb", "homekb_sim": REPO / "sim" / "homekb_sim"}


def _cycles(graph: grimp.ImportGraph) -> list[list[str]]:
    """The strongly connected groups of more than one module (Tarjan, iteratively)."""
    adj = {m: sorted(graph.find_modules_directly_imported_by(m) & graph.modules) for m in graph.modules}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    groups: list[list[str]] = []
    for root in sorted(adj):
        if root in index:
            continue
        work = [(root, iter(adj[root]))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is None:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    group = []
                    while True:
                        m = stack.pop()
                        on_stack.discard(m)
                        group.append(m)
                        if m == node:
                            break
                    if len(group) > 1:
                        groups.append(sorted(group))
            elif child not in index:
                index[child] = low[child] = len(index)
                stack.append(child)
                on_stack.add(child)
                work.append((child, iter(adj[child])))
            elif child in on_stack:
                low[node] = min(low[node], index[child])
    return groups


def test_no_import_cycle_between_modules():
    graph = grimp.build_graph(*PACKAGES)
    assert _cycles(graph) == []


def test_the_cycle_finder_finds_a_cycle():
    graph = grimp.ImportGraph()
    for m in ("p", "p.a", "p.b", "p.c"):
        graph.add_module(m)
    graph.add_import(importer="p.a", imported="p.b")
    graph.add_import(importer="p.b", imported="p.a")
    graph.add_import(importer="p.c", imported="p.a")
    assert _cycles(graph) == [["p.a", "p.b"]]


def _local_project_imports(source: str) -> list[tuple[int, bool]]:
    """(line, explained) for each import of homekb or homekb_sim inside a function. Explained:
    a comment on its line, or one on the line above it or above the run of imports it ends."""
    lines = source.splitlines()
    found = []
    for fn in ast.walk(ast.parse(source)):
        if not isinstance(fn, ast.FunctionDef | ast.AsyncFunctionDef):
            continue
        for node in ast.walk(fn):
            names = ([node.module or ""] if isinstance(node, ast.ImportFrom)
                     else [a.name for a in node.names] if isinstance(node, ast.Import) else [])
            if not any(n.split(".")[0] in PACKAGES for n in names):
                continue
            explained = "#" in lines[node.end_lineno - 1]
            above = node.lineno - 2
            while not explained and above >= 0:
                text = lines[above].strip()
                if text.startswith("#"):
                    explained = True
                elif not (text.startswith(("import ", "from ")) or text == ""):
                    break
                above -= 1
            found.append((node.lineno, explained))
    return sorted(set(found))


def test_every_function_local_import_says_why():
    unexplained, total = [], 0
    for package, folder in PACKAGES.items():
        for path in sorted(folder.rglob("*.py")):
            if "v1" in path.relative_to(folder).parts:  # generated
                continue
            for line, explained in _local_project_imports(path.read_text(encoding="utf-8")):
                total += 1
                if not explained:
                    unexplained.append(f"{path.relative_to(REPO)}:{line}")
    assert unexplained == [], "imports inside functions with no comment saying why"
    assert total <= 25, f"{total} function-local imports of project modules: move them to the top"


def test_the_local_import_check_sees_an_unexplained_one():
    code = ("def f():\n"
            "    x = 1\n"
            "    from homekb.api import errors\n"
            "    # the simulator loads only here\n"
            "    import homekb_sim.runner\n"
            "    from homekb.api import vocab\n")
    assert _local_project_imports(code) == [(3, False), (5, True), (6, True)]
