"""The world layer's boundary: what it may import, and the strict YAML reading it shares with the sim."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from homekb.world import load_strict_yaml

WORLD_DIR = Path(__file__).resolve().parents[2] / "server" / "homekb" / "world"
ALLOWED = ("homekb.api", "homekb.paths", "homekb.world")


def homekb_imports(path: Path) -> list[str]:
    """Every ``homekb...`` module a file imports, at the top or inside a function."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found += [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.append(node.module)
    return [name for name in found if name == "homekb" or name.startswith("homekb.")]


@pytest.mark.parametrize("path", sorted(WORLD_DIR.glob("*.py")), ids=lambda p: p.name)
def test_the_world_layer_imports_only_api_and_paths(path):
    wrong = [name for name in homekb_imports(path)
             if not any(name == ok or name.startswith(ok + ".") for ok in ALLOWED)]
    assert not wrong, f"{path.name} imports {wrong}"


def test_loading_a_world_starts_no_reasoner():
    code = ("import sys; from homekb.world import load_world; from homekb.paths import DEFAULT_WORLD; "
            "load_world(DEFAULT_WORLD); "
            "print(sorted({m.split('.')[1] for m in sys.modules if m.startswith('homekb.')}), "
            "'pyswip' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "['api', 'paths', 'world'] False"


def test_strict_yaml_refuses_a_key_written_twice():
    with pytest.raises(yaml.MarkedYAMLError) as err:
        load_strict_yaml("rooms: []\nworld: a\nrooms: []\n")
    assert "duplicate key 'rooms'" in str(err.value)
    assert err.value.problem_mark.line == 2


def test_strict_yaml_booleans_are_only_true_and_false():
    assert load_strict_yaml("on: table\nlocation_known: no\nx: yes\nknown: true\nlost: False\n") == {
        "on": "table", "location_known": "no", "x": "yes", "known": True, "lost": False}
    assert yaml.safe_load("on: table") == {True: "table"}  # what the plain loader would have made of it
