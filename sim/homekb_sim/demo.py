"""The main demo: the thesis's experiments, run end to end in the simulated house.

The 8 commands of thesis Table 2.4 (with a truthful user) and the dialog examples of
sections 2.1.2.2 and 2.3.3.2, then section 3.7.3 (Table 3.5): eight objects learned from
their pictures, then found. Each is an episode under ``episodes/``: the KB interprets the
command and asks its questions, the pybullet robot executes the plan and reports what
it saw back to the KB. Prints each episode and the steps per command by kind (as
thesis Figure 2.7), and writes the JSON report and the map.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TextIO

from homekb_sim.cli import EXPERIMENT, load_all, run_episodes


def register(sub: argparse._SubParsersAction) -> None:
    """Add ``homekb demo`` to the ``homekb`` command's subparsers (the entry point)."""
    demo = sub.add_parser("demo", help="the main demo: the thesis's chapter 2 experiment, run in the "
                                       "simulated house, with its report and map")
    demo.add_argument("--out", type=Path, default=Path("out/demo"), metavar="DIR",
                      help="where to write report.json and map.png (default: out/demo)")
    demo.set_defaults(handler=lambda args: run_demo(args.out, sys.stdout))


def run_demo(out_dir: Path, out: TextIO) -> int:
    """Run the experiment; write ``out_dir``/report.json and map.png. The exit status."""
    out_dir.mkdir(parents=True, exist_ok=True)
    episodes = load_all(EXPERIMENT)
    out.write(f"homekb demo: the thesis's experiments (chapter 2, and chapter 3's learn-then-find), "
              f"{len(episodes)} episodes in the simulated house (pybullet, headless)\n\n")
    return run_episodes(episodes, out, report=out_dir / "report.json", map_path=out_dir / "map.png")
