"""The client is light: importing it loads no engine, reasoner, language, dialog, learning
or world code, neither pyswip nor lark (a robot's program that only talks to a server needs
none of them). Checked in a fresh interpreter, where nothing else was imported before."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

FORBIDDEN = ("homekb.kb", "homekb.lang", "homekb.dialog", "homekb.learning", "homekb.world", "pyswip", "lark")

_PROBE = """
import importlib, json, sys
importlib.import_module(sys.argv[1])
print(json.dumps(sorted(sys.modules)))
"""


def loaded_by(module: str) -> list[str]:
    out = subprocess.run([sys.executable, "-c", _PROBE, module], capture_output=True, text=True,
                         timeout=120, check=True)
    return json.loads(out.stdout)


@pytest.mark.parametrize("module", ["homekb.client", "homekb.rpc.client"])
def test_importing_the_client_loads_no_core_module(module):
    loaded = loaded_by(module)
    assert module in loaded and "grpc" in loaded
    bad = [m for m in loaded if any(m == f or m.startswith(f + ".") for f in FORBIDDEN)]
    assert bad == []


def test_the_probe_sees_a_core_module_when_one_is_loaded():
    """The check above can fail: the facade's import does load the engine and the parser."""
    loaded = loaded_by("homekb.knowledge")
    assert "homekb.kb.engine" in loaded and "lark" in loaded
