"""`homekb say` with questions about the home: the answer printed, and as data with --json."""

from __future__ import annotations

import json

from conftest import run_homekb


def test_say_prints_the_answer_and_json_carries_it(tmp_path):
    out = run_homekb("say", "Where is the remote?", "Bring me the book", "Why the shelf?",
                     "--answer", "in the bedroom", data_dir=tmp_path)
    assert out.returncode == 0, out.stderr
    assert "robot: The remote control is on the coffee table in the living room." in out.stdout
    assert "usually go on a bookshelf" in out.stdout
    out = run_homekb("say", "--json", "how many cups are in the kitchen", data_dir=tmp_path)
    assert out.returncode == 0, out.stderr
    doc = json.loads(out.stdout)
    assert doc["kind"] == "question" and doc["answer"]["kind"] == "count"
    assert {i["entity"]["name"] for i in doc["answer"]["items"]} >= {"red_cup"}
    assert all(i["status"] == "known" for i in doc["answer"]["items"])
