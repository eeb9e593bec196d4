"""The ``homekb`` command as a user runs it: real processes, real data directories."""

from __future__ import annotations

import json

import rdflib

from conftest import run_homekb


def test_help_lists_the_subcommands(tmp_path):
    out = run_homekb("--help", data_dir=tmp_path)
    assert out.returncode == 0
    for sub in ("ask", "kb", "repl", "demo", "episode"):
        assert sub in out.stdout
    kb_help = run_homekb("kb", "--help", data_dir=tmp_path)
    for action in ("export", "import", "check", "info"):
        assert action in kb_help.stdout


def test_ask_prints_readably_and_as_json(tmp_path):
    out = run_homekb("ask", "Drink and (hasDefaultLocation some Table)", data_dir=tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("Instances of Drink and hasDefaultLocation some Table: ")
    assert "hw:bottle_of_water" in out.stdout
    js = run_homekb("ask", "Mug", "--superclasses", "--direct", "--json", data_dir=tmp_path)
    answer = json.loads(js.stdout)
    assert answer["kind"] == "superclasses" and answer["direct"] is True
    assert [r["name"] for r in answer["results"]] == ["Cup"]
    subs = json.loads(run_homekb("ask", "Drink", "--subclasses", "--json", data_dir=tmp_path).stdout)
    assert {"Milk", "Wine"} <= {r["name"] for r in subs["results"]}
    eq = json.loads(run_homekb("ask", "Mug", "--equivalent", "--json", data_dir=tmp_path).stdout)
    assert "DrinkingMug" in {r["name"] for r in eq["results"]}


def test_ask_pages_a_large_answer(tmp_path):
    out = run_homekb("ask", "GraspableObject", "--limit", "3", "--offset", "2", data_dir=tmp_path)
    assert out.returncode == 0, out.stderr
    head, *rows = out.stdout.splitlines()
    total = int(head.split(": ")[1].split()[0])
    assert total > 20 and head.endswith("(3-5 shown)") and len(rows) == 3
    bare = json.loads(run_homekb("ask", "GraspableObject", "--limit", "3", "--offset", "2", "--no-labels",
                                 "--json", data_dir=tmp_path).stdout)
    assert (bare["total"], bare["offset"]) == (total, 2)
    assert [r["label"] for r in bare["results"]] == ["", "", ""]
    assert [f"hw:{r['name']}" for r in bare["results"]] == [row.split()[-1] for row in rows]
    bad = run_homekb("ask", "GraspableObject", "--limit", "0", data_dir=tmp_path)
    assert bad.returncode == 2 and "limit must be a whole number from 1" in bad.stderr


def test_ask_errors_say_what_and_where(tmp_path):
    bad = run_homekb("ask", "Drink and (hasDefaultLocation some", data_dir=tmp_path)
    assert bad.returncode == 2
    assert "column 35" in bad.stderr and "expected a class name" in bad.stderr
    unknown = run_homekb("ask", "Durian", data_dir=tmp_path)
    assert unknown.returncode == 1
    assert "unknown class 'Durian'" in unknown.stderr
    assert unknown.stdout == ""


def test_export_is_turtle_that_rdflib_reads(tmp_path):
    target = tmp_path / "house.ttl"
    out = run_homekb("kb", "export", str(target), data_dir=tmp_path / "d")
    assert out.returncode == 0, out.stderr
    n = int(out.stdout.split()[1])
    g = rdflib.Graph().parse(target, format="turtle")
    assert len(g) == n
    mug = rdflib.URIRef("https://w3id.org/homekb/world#mug")
    assert (mug, rdflib.RDF.type, rdflib.URIRef("https://w3id.org/homekb/ontology#Mug")) in g


def test_import_check_and_info(tmp_path):
    data = tmp_path / "d"
    extra = tmp_path / "extra.ttl"
    extra.write_text("""
        @prefix home: <https://w3id.org/homekb/ontology#> .
        @prefix hw: <https://w3id.org/homekb/world#> .
        @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
        hw:spare_mug a home:Mug ; rdfs:label "spare mug" .
    """)
    out = run_homekb("kb", "import", str(extra), data_dir=data)
    assert out.returncode == 0, out.stderr
    assert "imported 2 triples" in out.stdout
    found = run_homekb("ask", "Cup", data_dir=data)
    assert "spare mug" in found.stdout
    assert run_homekb("kb", "check", data_dir=data).returncode == 0
    info = json.loads(run_homekb("kb", "info", "--json", data_dir=data).stdout)
    assert info["graphs"]["import:extra.ttl"] == 2
    bad = tmp_path / "bad.ttl"
    bad.write_text("""
        @prefix home: <https://w3id.org/homekb/ontology#> .
        @prefix hw: <https://w3id.org/homekb/world#> .
        hw:mug a home:Sofa .
    """)
    assert run_homekb("kb", "import", str(bad), data_dir=data).returncode == 0
    check = run_homekb("kb", "check", data_dir=data)
    assert check.returncode == 1
    assert "disjoint_classes" in check.stdout and "hw:mug" in check.stdout
    report = json.loads(run_homekb("kb", "check", "--json", data_dir=data).stdout)
    assert report["consistent"] is False
    broken = tmp_path / "broken.ttl"
    broken.write_text("this is not turtle .")
    fail = run_homekb("kb", "import", str(broken), data_dir=data)
    assert fail.returncode != 0 and "broken.ttl" in fail.stderr
    assert run_homekb("kb", "info", "--json", data_dir=data).stdout.count("import:") == 2
    missing = run_homekb("kb", "import", str(tmp_path / "nope.ttl"), data_dir=data)
    assert missing.returncode == 1 and "no such file" in missing.stderr


def test_repl_answers_queries(tmp_path):
    session = ("help.\ninstances(knowrob:'Drink', Is).\nplaces(hw:mug, P).\nnamed(\"couch\", I).\n"
               "named(\"cup\", I).\nhalt.\n")
    out = run_homekb("repl", data_dir=tmp_path, stdin=session)
    assert out.returncode == 0, out.stderr
    assert "instances(+E, -Is)" in out.stdout
    assert "hw:bottle_of_water" in out.stdout
    assert "hw:kitchen_cabinet-hw:kitchen" in out.stdout
    # an object phrase means the individual when there is one (the sofa, called a couch) ...
    assert "I = hw:sofa." in out.stdout
    # ... and two individuals of one name are a named choice, in one line
    assert ("ERROR: named/2: 'cup' is ambiguous: the individual hw:blue_cup or the individual hw:red_cup"
            in out.stdout + out.stderr)


def test_demo_runs_the_thesis_experiment_and_writes_report_and_map(tmp_path, learning_cache):
    # the demo learns the eight objects of Table 3.5: with the run's learning cache (by
    # content), as tests/sim/test_sim_learn.py does, their pictures go through the network once
    (learning_cache / "learning").mkdir(exist_ok=True)
    (tmp_path / "d").mkdir()
    (tmp_path / "d" / "learning").symlink_to(learning_cache / "learning")
    out = run_homekb("demo", "--out", str(tmp_path / "demo"), data_dir=tmp_path / "d", timeout=600)
    assert out.returncode == 0, out.stderr + out.stdout[-2000:]
    table = out.stdout.split("Steps per command by kind (as thesis Figure 2.7):\n")[1]
    rows = [line for line in table.splitlines()[1:] if line.strip()[:1].isdigit() and "  " in line]
    # 8 of Table 2.4, 6 dialogs, then the 8 commands of Table 3.5 after learning 8 objects
    assert len(rows) == 22 and all(row.endswith("ok") for row in rows)
    assert "14 of 14 episode(s) passed" in out.stdout
    assert out.stdout.count('Learn: "') == 8
    report = json.loads((tmp_path / "demo" / "report.json").read_text())
    assert report["passed"] == report["episodes_run"] == 14
    assert (tmp_path / "demo" / "map.png").read_bytes()[:4] == b"\x89PNG"


def test_broken_world_file_is_reported_with_its_path(tmp_path):
    world = tmp_path / "w.yaml"
    world.write_text("world: w\nrooms:\n  - id: kitchen\n    class: Kitchen\n    extent: [0, 0, 4, 4]\n"
                     "furniture:\n  - id: t\n    class: Table\n    room: kitchn\n    pose: [1, 1, 0]\n"
                     "    size: [1, 1, 1]\n")
    out = run_homekb("ask", "Drink", "--world", str(world), data_dir=tmp_path / "d")
    assert out.returncode == 1
    assert "furniture[0].room" in out.stderr and "kitchn" in out.stderr


def test_say_with_answers_prints_dialog_plan_and_steps(tmp_path):
    out = run_homekb("say", "Find a drink", "--answer", "A bottle of water please", data_dir=tmp_path)
    assert out.returncode == 0, out.stderr
    assert "robot: Which drink do you want?" in out.stdout
    assert "you:   A bottle of water please" in out.stdout
    assert "Move to the dining table in the living room" in out.stdout
    assert "ask 1," in out.stdout and "act 2" in out.stdout


def test_say_json_and_the_terminal_dialog(tmp_path):
    js = run_homekb("say", "Bring me the book", "--answer", "in the bedroom", "--json", data_dir=tmp_path)
    result = json.loads(js.stdout)
    assert result["ok"] is True
    assert [e["label"] for e in result["transcript"]] == ["options_pos"]
    assert result["plan"][0]["target"]["name"] == "bedroom_shelf"
    assert result["counts"]["ask"] == 1
    # questions on stdout, answers from stdin (no --answer): piped like a terminal session
    piped = run_homekb("say", "Find the Rubik's cube", data_dir=tmp_path,
                       stdin="In the bedroom\non the nightstand\n")
    assert piped.returncode == 0, piped.stderr
    assert "Where can I find the rubik's cube?" in piped.stdout
    assert "Find the rubik's cube at the nightstand" in piped.stdout


def test_say_refuses_and_fails_with_a_reason(tmp_path):
    refused = run_homekb("say", "sing a song", data_dir=tmp_path)
    assert refused.returncode == 1
    assert "I can bring" in refused.stdout
    failed = run_homekb("say", "Find the wallet", data_dir=tmp_path, stdin="")
    assert failed.returncode == 1 and "no answer" in failed.stdout


def test_parse_json_gives_goals_with_words_and_groundings(tmp_path):
    out = run_homekb("parse", "--json", "Go to the living room, take the soda, and place it on the coffee table",
                     data_dir=tmp_path)
    assert out.returncode == 0, out.stderr
    goals = json.loads(out.stdout)
    assert [g["action"] for g in goals] == ["go", "get", "place"]
    assert goals[1]["object"]["said"] == "the soda"
    assert goals[1]["object"]["grounded"]["iri"].endswith("#soda")
    assert goals[2]["destination"]["grounded"]["label"] == "coffee table"
    bad = run_homekb("parse", "--json", "Find the durian", data_dir=tmp_path)
    assert bad.returncode == 2 and "durian" in bad.stderr
