"""The store's files: private, locked the kernel's way, exported exactly, over budget refused.

Each test opens stores of its own (one SWI-Prolog per process, so one open KB at a time),
or runs a second process against one.
"""

from __future__ import annotations

import os
import stat
import subprocess
import sys

from homekb.api.types import LiteralValue
from homekb.knowledge import KnowledgeBase

HOME = "https://w3id.org/homekb/ontology#"
HW = "https://w3id.org/homekb/world#"


def test_every_character_survives_export_and_import(tmp_path):
    text = "".join(chr(c) for c in range(1, 32)) + "\x7f \\ \" ' \U0010ffff \U0001f600 café"
    out = tmp_path / "all.ttl"
    with KnowledgeBase(tmp_path / "data") as kb:
        kb.assert_triples([(f"{HW}odd_text", f"{HOME}colour", LiteralValue(text))])
        kb.export(out)
    assert "u001b" not in out.read_text(encoding="utf-8").replace("\\u001b", "")
    with KnowledgeBase(tmp_path / "other", world=None, ontology=[out]) as other:
        (row,) = other.query(f"triple(<{HW}odd_text>, home:colour, V)").rows
    assert row[0].value == text


def test_a_query_over_its_budget_is_stopped_with_a_clear_error(tmp_path):
    script = ("import sys\nfrom homekb.knowledge import KnowledgeBase\n"
              "with KnowledgeBase(sys.argv[1]) as kb:\n"
              "    try:\n        kb.check()\n"
              "    except Exception as e:\n        print(type(e).__name__, e)\n"
              "    print(kb.entity_exists('mug'))\n")
    out = subprocess.run([sys.executable, "-c", script, str(tmp_path / "data")], capture_output=True, text=True,
                         env=dict(os.environ, HOMEKB_QUERY_INFERENCES="300000"), timeout=300)
    assert out.stdout.startswith("ResourceExhausted the request took more than 300000 inferences"), out
    assert out.stdout.splitlines()[-1] == "True"  # the next request has a budget of its own


# ---------------------------------------------------------------- private files, a lock that is right


def test_the_data_directory_is_private(tmp_path):
    data = tmp_path / "private"
    with KnowledgeBase(data):
        pass
    assert stat.S_IMODE(data.stat().st_mode) == 0o700
    for f in data.iterdir():
        assert stat.S_IMODE(f.stat().st_mode) == 0o600, f


def test_a_stale_lock_naming_a_live_process_does_not_stop_a_start(tmp_path):
    data = tmp_path / "data"
    with KnowledgeBase(data):
        pass
    (data / "lock").write_text(f"{os.getppid()}\n")  # a live process that is not homekb's
    with KnowledgeBase(data) as kb:
        assert kb.ask("Drink").results


def test_a_second_process_is_refused_while_the_lock_is_held(tmp_path):
    data = tmp_path / "data"
    script = "import sys\nfrom homekb.knowledge import KnowledgeBase\nKnowledgeBase(sys.argv[1]).open()\n"
    with KnowledgeBase(data):
        out = subprocess.run([sys.executable, "-c", script, str(data)], capture_output=True, text=True,
                             timeout=300)
    assert out.returncode != 0 and f"is in use by process {os.getpid()}" in out.stderr
