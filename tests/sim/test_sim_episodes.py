"""Episodes end to end: the KB interprets, the pybullet robot executes, the expectations
are checked; episode files are validated with file and path in every error."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from conftest import REPO, run_homekb
from homekb.paths import DEFAULT_WORLD
from homekb_sim.episode import EpisodeError, load_episode
from homekb_sim.runner import run_episode

EPISODES = REPO / "episodes"


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def test_go_to_the_kitchen_drives_the_robot_into_the_kitchen():
    run = run_episode(load_episode(EPISODES / "table_2_4" / "01_go_to_the_kitchen.yaml"))
    assert run.ok, run.commands[0].message
    cmd = run.commands[0]
    assert [d.action for d in cmd.execution.done] == ["move_to"]
    assert cmd.counts() == {"ask": 0, "check": 1, "infer": 0, "act": 1}
    # The robot really drove: its recorded path starts in the lobby and ends in the kitchen.
    assert run.path[0][0] > 4 > run.path[-1][0]
    assert run.sim_seconds > 3


def test_find_the_makeup_is_seen_by_the_camera_on_the_dresser():
    run = run_episode(load_episode(EPISODES / "table_2_4" / "05_find_the_makeup.yaml"))
    assert run.ok
    cmd = run.commands[0]
    assert cmd.execution.found == {"https://w3id.org/homekb/world#makeup": "makeup"}
    seen = [e for e in cmd.execution.events if e.kind == "seen"]
    assert seen and "makeup" in seen[0].data["objects"]
    kinds = [e.kind for e in cmd.execution.events]
    assert kinds[:2] == ["started", "finished"] and kinds[-1] == "finished"


def test_not_where_expected_asks_where_else_learns_and_the_next_command_uses_it():
    run = run_episode(load_episode(EPISODES / "dialogs" / "05_the_soda_is_not_where_the_robot_thinks.yaml"))
    assert run.ok, [c.message for c in run.commands]
    find, bring = run.commands
    questions = [ex.label for ex in find.interpretation.record.transcript]
    assert questions == ["where_else"]
    assert find.interpretation.record.transcript[0].question.startswith("I do not see the soda on the sideboard.")
    assert any("the soda is at the dining table (not at the sideboard)" in b for b in find.execution.beliefs)
    # The second command knows: no question, straight to the dining table.
    assert bring.interpretation.record.transcript == []
    assert bring.interpretation.plan[0].target.name == "dining_table"
    assert run.checks[0].ok  # the person has the soda


def test_an_unreachable_target_is_reported(tmp_path):
    text = DEFAULT_WORLD.read_text().replace("at: [4, 6.5]\n    width: 0.9", "at: [4, 6.5]\n    width: 0.5")
    write(tmp_path, "narrow.yaml", text)
    ep = write(tmp_path, "narrow_episode.yaml", """
episode: narrow_door
world: narrow.yaml
seed: 2
commands:
  - say: Go to the bedroom.
    expect:
      - fails: cannot reach the bedroom
""")
    run = run_episode(load_episode(ep))
    cmd = run.commands[0]
    assert "I cannot reach the bedroom: there is no path for me to the bedroom" in cmd.message
    assert cmd.execution.done[0].ok is False
    assert run.ok  # the failure was expected


def test_the_same_seed_gives_the_same_episode():
    ep = load_episode(EPISODES / "table_2_4" / "06_find_the_rubiks_cube.yaml")
    a, b = run_episode(ep), run_episode(ep)
    assert a.path == b.path
    assert [s.description for s in a.commands[0].interpretation.record.steps] == \
           [s.description for s in b.commands[0].interpretation.record.steps]


def test_a_failed_expectation_fails_the_episode(tmp_path):
    ep = write(tmp_path, "wrong.yaml", f"""
world: {DEFAULT_WORLD}
commands:
  - say: Go to the kitchen.
    expect:
      - robot_in: bedroom
""")
    run = run_episode(load_episode(ep))
    assert not run.ok
    assert run.commands[0].checks[0].expectation == "the robot is in the bedroom"
    assert run.commands[0].checks[0].detail == "the robot is in the kitchen"


@pytest.mark.parametrize("text, where, message", [
    ("commands: []\n", "commands", "expected a non-empty list"),
    ("commands:\n  - say: Go\n    user: {truthfull: makeup}\n", "commands[0].user.truthfull",
     "did you mean 'truthful'"),
    ("commands:\n  - say: Find it\n    user: {truthful: makup}\n", "commands[0].user.truthful",
     "no object 'makup' in world 'thesis_house' (did you mean 'makeup'?)"),
    ("place:\n  hammer: {on: kitchen}\ncommands: [Go to the kitchen]\n", "place.hammer.on",
     "no furniture 'kitchen'"),
    ("limits: {sim_seconds: -1}\ncommands: [Go]\n", "limits.sim_seconds", "positive number"),
    ("commands: [Go]\nexpect:\n  - {robot_in: garage}\n", "expect[0].robot_in", "no room 'garage'"),
    ("world: nowhere.yaml\ncommands: [Go]\n", "world", "no such file"),
    ("commands: [Go]\nseed: [1\n", "line 3, column 1", "YAML error"),
])
def test_broken_episode_files_say_what_and_where(tmp_path, text, where, message):
    path = write(tmp_path, "bad.yaml", text)
    with pytest.raises(EpisodeError) as err:
        load_episode(path)
    assert str(err.value).startswith(f"{path}: {where}")
    assert message in str(err.value)


def test_cli_runs_episodes_writes_report_and_map_and_fails_on_a_failed_one(tmp_path):
    report, picture = tmp_path / "r.json", tmp_path / "m.png"
    out = run_homekb("episode", "run", str(EPISODES / "table_2_4" / "07_find_the_hammer_on_the_table.yaml"),
                     "--report", str(report), "--map", str(picture), data_dir=tmp_path / "d")
    assert out.returncode == 0, out.stderr + out.stdout
    assert 'robot: Where can I find the hammer?' in out.stdout
    assert "Subtasks executed:" in out.stdout and "Episode t24_7_find_the_hammer: PASSED" in out.stdout
    data = json.loads(report.read_text())
    row = data["steps_per_command"][0]
    assert row["say"] == "Find the hammer on the table." and row["ask"] == 1 and row["ok"]
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    bad = write(tmp_path, "fail.yaml", "commands:\n  - say: Go to the kitchen.\n    expect: [{robot_in: lobby}]\n")
    out = run_homekb("episode", "run", str(bad), data_dir=tmp_path / "d")
    assert out.returncode == 1 and "FAILED" in out.stdout
    broken = write(tmp_path, "broken.yaml", "commands:\n  - sya: Go\n")
    out = run_homekb("episode", "run", str(broken), data_dir=tmp_path / "d")
    assert out.returncode == 2 and "commands[0].sya: unknown key (did you mean 'say'?)" in out.stderr
