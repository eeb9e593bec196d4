"""``homekb ask / say / parse / kb check --server``: the same output as against a local KB."""

from __future__ import annotations

import pytest

from conftest import run_homekb

CASES = [
    ["ask", "Drink and (hasDefaultLocation some Table)"],
    ["ask", "Mug", "--superclasses", "--direct"],
    ["ask", "Drink", "--subclasses", "--json"],
    ["ask", "Mug", "--equivalent"],
    ["ask", "Table", "--direct"],
    ["ask", "GraspableObject", "--limit", "4", "--offset", "3"],
    ["ask", "Drink and (hasDefaultLocation some"],   # syntax error: column, exit 2
    ["ask", "Durian"],                               # unknown name: exit 1
    ["kb", "check"],
    ["kb", "check", "--json"],
    ["say", "Find a drink", "--answer", "the milk"],
    ["say", "Bring me the book", "--answer", "in the bedroom", "--json"],
    ["say", "Bring me a cup", "--answer", "the mug", "--answer", "in the kitchen", "--policy", "fixed"],
    ["say", "Bring me the book"],                    # answers from stdin
    ["say", "Find the durian"],
    ["parse", "Go to the living room, take the soda, and place it on the coffee table"],
    ["parse", "Find the durian", "--json"],
]


@pytest.mark.parametrize("args", CASES, ids=lambda a: " ".join(a)[:60])
def test_server_output_is_local_output(server, tmp_path_factory, args):
    stdin = "in the living room\n" if args == ["say", "Bring me the book"] else None
    local = run_homekb(*args, data_dir=tmp_path_factory.mktemp("cli-local"), stdin=stdin)
    remote = run_homekb(*args, "--server", server.address, data_dir=tmp_path_factory.mktemp("unused"),
                        stdin=stdin)
    assert (remote.returncode, remote.stdout, remote.stderr) == (local.returncode, local.stdout, local.stderr)
    assert local.stdout or local.stderr


def test_server_from_the_environment(server, tmp_path):
    import os
    import subprocess

    from conftest import HOMEKB

    env = dict(os.environ, HOMEKB_SERVER=server.address, HOMEKB_DATA=str(tmp_path / "never"))
    out = subprocess.run([str(HOMEKB), "ask", "Mug", "--superclasses", "--direct"], capture_output=True,
                         text=True, env=env, timeout=120)
    assert out.returncode == 0 and "knowrob:Cup" in out.stdout
    assert not (tmp_path / "never").exists()  # no local KB was opened


def test_an_unreachable_server_is_named(tmp_path):
    out = run_homekb("ask", "Drink", "--server", "127.0.0.1:1", data_dir=tmp_path)
    assert out.returncode == 1
    assert out.stderr.startswith("homekb: cannot reach the homekb server at 127.0.0.1:1")
    assert out.stdout == ""


def test_serve_is_in_the_help(tmp_path):
    out = run_homekb("serve", "--help", data_dir=tmp_path)
    assert out.returncode == 0
    for flag in ("--listen", "--allow-remote", "--tls-cert", "--token-file", "--data-dir", "--world"):
        assert flag in out.stdout
