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
    .venv/bin/python bench/bench_episodes.py --houses   # every house's episodes, by house

``--houses`` runs the thesis experiment and the episodes of every other house
(``episodes/<world name>/``) and prints, per house, the commands, how many succeeded, the
questions and the steps per command, the wall time per command, and each figure's ratio
to the thesis house's, the peer measured in the same run.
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
#: The houses besides the thesis house, each with its episodes in episodes/<name>/.
HOUSES = ("small_flat", "family_house", "shared_house")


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
    ap.add_argument("--houses", action="store_true",
                    help="every house's episodes: questions, steps and success per house, against the thesis house")
    args = ap.parse_args()
    if args.houses:
        return by_house(args.paths or list(CHAPTER_2) + [ROOT / "episodes" / h for h in HOUSES])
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


def by_house(paths: list[Path]) -> int:
    """Questions, steps and success per command, per house, with ratios to the thesis house."""
    episodes = load_all(paths)
    houses: dict[str, list] = {}
    for ep in episodes:
        run = run_episode(ep)
        houses.setdefault(ep.world.name, []).append(run)
        print(f"  ran {ep.name:<34} ({ep.world.name}): {'ok' if run.ok else 'FAILED'} in {run.wall_seconds:.1f} s")
    rows = {}
    for house, runs in houses.items():
        cmds = [c for r in runs for c in r.commands]
        n = len(cmds)
        rows[house] = {
            "episodes": len(runs), "commands": n, "ok": sum(c.ok for c in cmds),
            "clauses": sum(len(c.interpretation.goals) for c in cmds) / n,
            "questions": sum(c.counts()["ask"] for c in cmds) / n,
            "steps": sum(sum(c.counts().values()) for c in cmds) / n,
            "acts": sum(c.counts()["act"] for c in cmds) / n,
            "wall": sum(c.wall_seconds for c in cmds) / n,
        }
    peer = rows.get("thesis_house")
    head = (f"\n{'house':<14} {'eps':>4} {'cmds':>5} {'ok':>8} {'clauses':>7} {'ask/cmd':>8} "
            f"{'steps/cmd':>9} {'act/cmd':>8} {'s/cmd':>6}   ratios to the thesis house (ask, steps, s)")
    print(head)
    print("-" * len(head))
    for house, r in rows.items():
        ratio = ""
        if peer and house != "thesis_house":
            ratio = "   " + ", ".join(f"{r[k] / peer[k]:.2f}" if peer[k] else "-" for k in ("questions", "steps", "wall"))
        print(f"{house:<14} {r['episodes']:>4} {r['commands']:>5} {r['ok']:>3}/{r['commands']:<3} "
              f"{r['clauses']:>7.2f} {r['questions']:>8.2f} {r['steps']:>9.1f} {r['acts']:>8.1f} "
              f"{r['wall']:>6.2f}{ratio}")
    return 0 if all(r["ok"] == r["commands"] for r in rows.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
