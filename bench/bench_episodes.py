"""Episodes: wall time per episode in the simulated house, against interpretation alone.

For each episode of the thesis experiment (``episodes/table_2_4``, ``episodes/dialogs``)
it runs the whole episode (a fresh KB, interpretation with the dialog, pybullet physics,
camera images, observations written back) and, as the peer in the same run, the same
commands with the same answers through the interpreter only (a fresh KB, no
simulation: the truthful user answers from the seed's placement). Prints per episode
the wall time, the simulated time, the real-time factor, the physics steps, the peer's
time and the ratio episode / interpretation; then the worst and the median, and
whether every Table 2.4 episode met the aim (under 10 s on this machine).

    .venv/bin/python bench/bench_episodes.py [--repeat 3] [FILE_OR_FOLDER ...]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "server"))
sys.path.insert(0, str(ROOT / "sim"))

from homekb.api.questions import KeyedUser, ScriptedUser  # noqa: E402
from homekb.testing.users import TruthfulUser  # noqa: E402
from homekb.dialog.interpret import Interpreter  # noqa: E402
from homekb.kb.knowledge import KnowledgeBase  # noqa: E402
from homekb_sim.cli import CHAPTER_2, load_all  # noqa: E402
from homekb_sim.episode import Episode  # noqa: E402
from homekb_sim.layout import build_layout  # noqa: E402
from homekb_sim.placement import place_objects, truth_world  # noqa: E402
from homekb_sim.runner import run_episode  # noqa: E402

AIM_SECONDS = 10.0


def interpretation_only(ep: Episode) -> tuple[float, float]:
    """(seconds to open the KB, seconds to interpret every command), no simulation."""
    truth = truth_world(ep.world, place_objects(build_layout(ep.world), ep.seed, ep.randomize, ep.pins))
    with tempfile.TemporaryDirectory() as data:
        t0 = time.perf_counter()
        with KnowledgeBase(data, world=ep.world_path) as kb:
            t1 = time.perf_counter()
            interpreter = Interpreter(kb, policy=ep.policy)
            for cmd in ep.commands:
                spec = cmd.user
                user = (TruthfulUser(truth, spec.target) if spec.kind == "truthful"
                        else KeyedUser({k: list(v) for k, v in spec.keyed.items()}) if spec.kind == "keyed"
                        else ScriptedUser(list(spec.answers)))
                interpreter.run(cmd.say, user)
            t2 = time.perf_counter()
    return t1 - t0, t2 - t1


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("paths", nargs="*", type=Path, help="episode files or folders (default: the experiment)")
    ap.add_argument("--repeat", type=int, default=1, help="runs per episode; the median is shown")
    args = ap.parse_args()
    episodes = load_all(args.paths or list(CHAPTER_2))
    print(f"{len(episodes)} episodes, {args.repeat} run(s) each; times are medians (s)\n")
    head = (f"{'episode':<34} {'ok':>3} {'wall':>6} {'sim':>6} {'x real':>6} {'steps':>6} "
            f"{'kb open':>7} {'interp':>7} {'peer':>6} {'ratio':>6}")
    print(head)
    print("-" * len(head))
    rows = []
    for ep in episodes:
        walls, ok, sim, steps = [], True, 0.0, 0
        for _ in range(args.repeat):
            run = run_episode(ep)
            walls.append(run.wall_seconds)
            ok, sim, steps = ok and run.ok, run.sim_seconds, run.physics_steps
        peers = [interpretation_only(ep) for _ in range(args.repeat)]
        wall = statistics.median(walls)
        kb_open = statistics.median(p[0] for p in peers)
        interp = statistics.median(p[1] for p in peers)
        peer = kb_open + interp
        rows.append((ep, wall, peer))
        print(f"{ep.name:<34} {'yes' if ok else 'NO':>3} {wall:6.2f} {sim:6.1f} {sim / wall:6.1f} {steps:6d} "
              f"{kb_open:7.2f} {interp:7.3f} {peer:6.2f} {wall / peer:6.1f}")
    walls = [w for _, w, _ in rows]
    print(f"\nmedian episode {statistics.median(walls):.2f} s, worst {max(walls):.2f} s; "
          f"median ratio episode / interpretation only: "
          f"{statistics.median(w / p for _, w, p in rows):.1f}")
    table = [(ep, w) for ep, w, _ in rows if "table_2_4" in ep.file]
    if table:
        worst = max(w for _, w in table)
        print(f"Table 2.4 episodes: worst {worst:.2f} s; aim under {AIM_SECONDS:g} s: "
              f"{'met' if worst < AIM_SECONDS else 'NOT met'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
