"""Episode results for people (terminal text) and for programs (JSON).

Per command: the dialog, the steps by kind (ask / check / infer / act), the subtasks
as executed, what the robot learned, and the expectations; at the end, one table of
steps per command by kind, as thesis Figure 2.7 shows them.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from homekb.api.steps import KINDS

from homekb_sim.runner import EpisodeRun


def format_episode(run: EpisodeRun) -> str:
    ep = run.episode
    lines = [f"== {ep.label}  [{ep.name}: world {ep.world.name}, seed {ep.seed}]"]
    for lr in run.learned:
        where = f', "{lr.step.where}"' if lr.step.where else ""
        lines.append(f'Learn: "{lr.step.name}" from {lr.step.image.name}{where}')
        for q, a in zip(lr.asked, lr.answers):
            lines.append(f"    robot: {q}")
            lines.append(f"    user:  {a if a is not None else '(no answer)'}")
        lines.append(f"    robot: {lr.learned.message}")
        if lr.placed:
            lines.append(f"  really {lr.placed.relation} the {ep.world.get(lr.placed.target).label} "
                         f"[{lr.learned.sense or 'no sense'}; {lr.wall_seconds:.2f} s]")
    for i, cmd in enumerate(run.commands, 1):
        rec = cmd.interpretation.record
        lines.append(f'Command {i}: "{cmd.say}"')
        if rec.transcript:
            lines.append("  Dialog:")
            for ex in rec.transcript:
                lines.append(f"    robot: {ex.question}")
                lines.append(f"    user:  {ex.answer if ex.answer is not None else '(no answer)'}")
        lines.append("  Steps:")
        for n, st in enumerate(rec.steps, 1):
            lines.append(f"    {n:2d}  {st.kind:<6} {st.description}")
        if cmd.execution.done:
            lines.append("  Subtasks executed:")
            for d in cmd.execution.done:
                lines.append(f"    {d.index + 1}. {d.description}: {'ok' if d.ok else 'FAILED'}, {d.detail}")
        if cmd.execution.beliefs:
            lines.append("  Written to the KB: " + "; ".join(cmd.execution.beliefs))
        for c in cmd.checks:
            lines.append(f"  expect {'ok  ' if c.ok else 'FAIL'} {c.expectation} ({c.detail})")
        counts = cmd.counts()
        outcome = "done" if cmd.ok and cmd.message.startswith("Done") else \
            ("as expected: " if cmd.ok else "FAILED: ") + cmd.message
        lines.append(f"  -> {outcome}  ["
                     + ", ".join(f"{k} {v}" for k, v in counts.items())
                     + f", total {sum(counts.values())}; {cmd.wall_seconds:.2f} s, "
                       f"simulated {cmd.sim_seconds:.1f} s]")
    for c in run.checks:
        lines.append(f"expect {'ok  ' if c.ok else 'FAIL'} {c.expectation} ({c.detail})")
    lines.append(f"Episode {ep.name}: {'PASSED' if run.ok else 'FAILED'} in {run.wall_seconds:.2f} s "
                 f"(simulated {run.sim_seconds:.1f} s, {run.physics_steps} physics steps)")
    return "\n".join(lines)


def steps_table(runs: Sequence[EpisodeRun]) -> str:
    """Steps per command by kind, one row per command (thesis Figure 2.7)."""
    rows = [(run.episode.name, cmd) for run in runs for cmd in run.commands]
    width = min(60, max([len(c.say) for _, c in rows] + [7]))
    head = f"  {'#':>2}  {'command':<{width}}  " + " ".join(f"{k:>5}" for k in KINDS) + "  total  result"
    lines = ["Steps per command by kind (as thesis Figure 2.7):", head]
    for n, (_, cmd) in enumerate(rows, 1):
        counts = cmd.counts()
        say = cmd.say if len(cmd.say) <= width else cmd.say[:width - 3] + "..."
        lines.append(f"  {n:>2}  {say:<{width}}  " + " ".join(f"{counts[k]:>5}" for k in KINDS)
                     + f"  {sum(counts.values()):>5}  {'ok' if cmd.ok else 'FAILED'}")
    passed = sum(1 for r in runs if r.ok)
    lines.append(f"{passed} of {len(runs)} episode(s) passed")
    return "\n".join(lines)


def report_json(runs: Sequence[EpisodeRun]) -> dict[str, Any]:
    return {"episodes": [r.to_json() for r in runs],
            "steps_per_command": [{"episode": r.episode.name, "say": c.say, **c.counts(),
                                   "total": sum(c.counts().values()), "ok": c.ok}
                                  for r in runs for c in r.commands],
            "passed": sum(1 for r in runs if r.ok), "episodes_run": len(runs)}


def write_report(runs: Sequence[EpisodeRun], path: str | Path) -> None:
    Path(path).write_text(json.dumps(report_json(runs), indent=2, ensure_ascii=False) + "\n",
                          encoding="utf-8")
