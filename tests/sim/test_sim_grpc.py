"""``homekb episode run --server HOST:PORT``: the sim's reasoner over gRPC, against a real
``homekb serve`` in a subprocess; the robot still drives and looks in pybullet here."""

from __future__ import annotations

from conftest import REPO, run_homekb
from homekb_sim.episode import load_episode
from homekb.client import HomekbClient
from homekb_sim.reasoner import Reasoner
from homekb_sim.runner import run_episode

EPISODES = REPO / "episodes" / "table_2_4"


def test_find_the_makeup_over_grpc(server):
    client = HomekbClient(server.address)
    reasoner = Reasoner(client)
    try:
        run = run_episode(load_episode(EPISODES / "05_find_the_makeup.yaml"), reasoner)
        assert run.ok, [c.message for c in run.commands] + [c.detail for c in run.checks]
        cmd = run.commands[0]
        assert cmd.execution.found == {"https://w3id.org/homekb/world#makeup": "makeup"}
        # the server's planned acts are replaced by the ones the robot really did
        assert cmd.counts()["act"] == len(cmd.execution.done) == 2
        # the observation went to the server's KB
        places = reasoner.known_places("https://w3id.org/homekb/world#makeup")
        assert [p.label for p in places] == ["dresser"]
        assert reasoner.resolve_place("on the shelf in the bedroom")[0].iri.endswith("bedroom_shelf")
        assert reasoner.resolve_place("in the kitchen")[0].is_room
    finally:
        client.close()


def test_cli_episode_run_with_server(server):
    done = run_homekb("episode", "run", str(EPISODES / "01_go_to_the_kitchen.yaml"),
                      "--server", server.address, data_dir=server.data_dir.parent / "unused", timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "1 of 1 episode(s) passed" in done.stdout
