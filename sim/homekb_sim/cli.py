"""``homekb episode run FILE...``: run scripted episodes in the simulated house.

The ``homekb`` command finds it through its ``homekb.cli`` entry point (``register``);
the core never imports the simulator. A FILE may be a folder: its ``*.yaml`` episodes
run in name order. The exit status is 0 when every episode passes, 1 when one fails, 2
for a broken episode file.

This module is imported by every ``homekb`` command (to add its parser), so the
simulator itself (pybullet, the robot, the runner) is imported only when episodes run.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import TextIO

from homekb.api import errors
from homekb.paths import ROOT

from homekb_sim.episode import Episode, EpisodeError, load_episode
from homekb_sim.reasoner import Reasoner

EPISODES_DIR = ROOT / "episodes"
#: The thesis's chapter 2 experiment: Table 2.4, then the dialog examples.
CHAPTER_2 = (EPISODES_DIR / "table_2_4", EPISODES_DIR / "dialogs")
#: The main demo: chapter 2's experiment, then chapter 3's integrated one (section 3.7.3:
#: learn eight objects from pictures, then find them).
EXPERIMENT = CHAPTER_2 + (EPISODES_DIR / "table_3_5" / "00_all_eight.yaml",)


def register(sub: argparse._SubParsersAction) -> None:
    """Add ``homekb episode run`` to the ``homekb`` command's subparsers (the entry point)."""
    episode = sub.add_parser("episode", help="run scripted episodes in the simulated house (pybullet)")
    esub = episode.add_subparsers(dest="episode_command", metavar="ACTION")
    run_p = esub.add_parser("run", help="run episode files; exit status 1 when one fails",
                            description="Run episodes (YAML, format in episodes/README.md): the robot "
                                        "interprets each command, asks its questions, executes the plan "
                                        "in pybullet and checks the expectations.")
    run_p.add_argument("files", nargs="+", type=Path, metavar="FILE",
                       help="episode files, or folders of them")
    run_p.add_argument("--report", type=Path, metavar="OUT.json", help="write the full results as JSON")
    run_p.add_argument("--map", type=Path, metavar="OUT.png", help="draw a top-down map of each episode")
    run_p.add_argument("--seed", type=int, default=None, help="override every episode's seed")
    run_p.add_argument("--gui", action="store_true", help="show pybullet's window (needs a display)")
    run_p.add_argument("--quiet", action="store_true", help="print only the table of steps")
    run_p.add_argument("--server", metavar="HOST:PORT", default=None,
                       help="use a running 'homekb serve' as the reasoner (gRPC) instead of a fresh "
                            "in-process KB per episode; its KB must hold the episodes' world, and "
                            "what one episode writes there stays for the next")
    episode.set_defaults(handler=run)


def collect(paths: Sequence[Path]) -> list[Path]:
    """Episode files, folders expanded to their ``*.yaml`` in name order."""
    out: list[Path] = []
    for path in paths:
        if path.is_dir():
            out += sorted(path.glob("*.yaml"))
        else:
            out.append(path)
    return out


def load_all(paths: Sequence[Path]) -> list[Episode]:
    """Every episode, or EpisodeError naming the first broken file (all are checked first)."""
    files = collect(paths)
    if not files:
        raise EpisodeError(" ".join(str(p) for p in paths), "file", "no episode files found")
    return [load_episode(f) for f in files]


def run_episodes(episodes: Sequence[Episode], out: TextIO, *, report: Path | None = None,
                 map_path: Path | None = None, gui: bool = False, quiet: bool = False,
                 server: str | None = None) -> int:
    """Run, print, write the report and the map; the exit status. ``server``: a homekb
    server's address to reason with over gRPC (default: a fresh in-process KB per episode)."""
    # The simulator loads here, when episodes run: see the module's docstring.
    from homekb_sim.report import format_episode, steps_table, write_report
    from homekb_sim.runner import run_episode

    client = None
    if server is not None:
        # The composition root for --server: the one place the sim names the gRPC client.
        from homekb.client import HomekbClient

        client = HomekbClient(server)
    runs = []
    try:
        for ep in episodes:
            reasoner = Reasoner(client, ep.policy) if client is not None else None
            result = run_episode(ep, reasoner, gui=gui)
            runs.append(result)
            if not quiet:
                out.write(format_episode(result) + "\n\n")
                out.flush()
    finally:
        if client is not None:
            client.close()
    out.write(steps_table(runs) + "\n")
    if report is not None:
        write_report(runs, report)
        out.write(f"report: {report}\n")
    if map_path is not None:
        from homekb_sim.mapdraw import write_map  # the map (and its runs) only when asked for

        write_map(runs, map_path)
        out.write(f"map: {map_path}\n")
    return 0 if all(r.ok for r in runs) else 1


def run(args: argparse.Namespace) -> int:
    """``homekb episode ACTION``'s handler: the exit status."""
    if getattr(args, "episode_command", None) != "run":
        print("usage: homekb episode run FILE... [--report OUT.json] [--map OUT.png]", file=sys.stderr)
        return 2
    try:
        episodes = load_all(args.files)
    except EpisodeError as exc:
        print(f"homekb: {exc}", file=sys.stderr)
        for more in exc.errors[1:]:
            print(f"homekb: {more}", file=sys.stderr)
        return 2
    if args.seed is not None:
        episodes = [replace(ep, seed=args.seed) for ep in episodes]
    for target in (args.report, args.map):
        if target is not None and not target.parent.exists():
            print(f"homekb: no such directory: {target.parent}", file=sys.stderr)
            return 2
    from homekb_sim.runner import LearnError  # the simulator: see the module's docstring

    try:
        return run_episodes(episodes, sys.stdout, report=args.report, map_path=args.map,
                            gui=args.gui, quiet=args.quiet, server=args.server)
    except (LearnError, errors.KBError) as exc:
        print(f"homekb: {exc}", file=sys.stderr)
        return 1
