"""How the ``homekb`` command is put together: one module per subcommand group, and the
simulator's commands through the ``homekb.cli`` entry points, never by an import."""

from __future__ import annotations

import subprocess
import sys
from importlib.metadata import EntryPoint, entry_points

import pytest

from conftest import run_homekb
from homekb.cli import main as cli_main


def _python(code: str, tmp_path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                          cwd=tmp_path)


def test_the_simulator_commands_are_entry_points():
    found = {ep.name: ep.value for ep in entry_points(group=cli_main.ENTRY_POINTS)}
    assert found == {"episode": "homekb_sim.cli:register", "demo": "homekb_sim.demo:register"}


def test_the_cli_imports_no_simulator_until_it_loads_the_entry_points(tmp_path):
    out = _python("import sys\n"
                  "import homekb.cli.main as m\n"
                  "print(sorted(n for n in sys.modules if n.startswith('homekb_sim')))\n"
                  "m.build_parser()\n"
                  "print('homekb_sim.cli' in sys.modules, 'homekb_sim.demo' in sys.modules)\n"
                  "print('pybullet' in sys.modules)\n", tmp_path)
    assert out.returncode == 0, out.stderr
    # before: nothing of the simulator; after: its two parsers, but not pybullet (only
    # running an episode loads the simulation)
    assert out.stdout.splitlines() == ["[]", "True True", "False"]


def test_without_the_entry_points_the_other_commands_work(tmp_path):
    # A real run of the command with no homekb.cli entry point installed: `ask` answers
    # as ever, `episode` is unknown.
    code = ("import sys, importlib.metadata as md\n"
            "found = md.entry_points\n"
            "md.entry_points = lambda **kw: [] if kw.get('group') == 'homekb.cli' else found(**kw)\n"
            "from homekb.cli.main import main\n"
            "sys.exit(main(sys.argv[1:]))\n")
    base = [sys.executable, "-c", code]
    ask = subprocess.run(base + ["ask", "Mug", "--superclasses", "--direct", "--data-dir", str(tmp_path / "d")],
                         capture_output=True, text=True, timeout=120)
    assert ask.returncode == 0, ask.stderr
    assert ask.stdout.startswith("Direct superclasses of Mug: 1\n") and "knowrob:Cup" in ask.stdout
    episode = subprocess.run(base + ["episode", "run", "x.yaml"], capture_output=True, text=True, timeout=120)
    assert episode.returncode == 2 and "invalid choice: 'episode'" in episode.stderr
    helped = subprocess.run(base + ["--help"], capture_output=True, text=True, timeout=120)
    assert helped.returncode == 0 and "learn" in helped.stdout
    assert "episode" not in helped.stdout and "demo" not in helped.stdout


def test_an_entry_point_that_cannot_load_is_left_out_with_a_warning(monkeypatch, capsys):
    real = list(entry_points(group=cli_main.ENTRY_POINTS))
    broken = EntryPoint(name="broken", value="homekb_no_such_module:register", group=cli_main.ENTRY_POINTS)
    monkeypatch.setattr(cli_main, "entry_points", lambda group: [broken, *real])
    parser = cli_main.build_parser()
    err = capsys.readouterr().err
    assert err.startswith("homekb: the 'broken' command is unavailable: No module named 'homekb_no_such_module'")
    choices = parser._subparsers._group_actions[0].choices
    assert list(choices) == ["ask", "query", "tell", "kb", "say", "parse", "repl", "world", "demo", "episode", "learn",
                             "images", "serve"]


def test_every_command_has_a_handler():
    parser = cli_main.build_parser()
    for argv in (["ask", "Mug"], ["kb"], ["kb", "export", "f.ttl"], ["kb", "import", "f.ttl"], ["kb", "check"],
                 ["kb", "info"], ["say", "Find a drink"], ["parse", "Find a drink"], ["repl"], ["demo"],
                 ["episode"], ["episode", "run", "e.yaml"], ["learn", "--name", "x", "--image", "x.png"],
                 ["images"], ["images", "add", "d"], ["images", "search", "q"], ["images", "info"], ["serve"],
                 ["world"], ["world", "check", "w.yaml"], ["world", "new"], ["world", "show", "w.yaml"]):
        assert callable(parser.parse_args(argv).handler), argv


@pytest.mark.parametrize("group, actions", [("kb", ("export", "import", "check", "info")),
                                            ("images", ("add", "search", "info"))])
def test_a_group_without_its_action_shows_its_help(tmp_path, group, actions):
    out = run_homekb(group, data_dir=tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith(f"usage: homekb {group} [-h] ACTION ...")
    assert all(a in out.stdout for a in actions)
