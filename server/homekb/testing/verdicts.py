"""A sentence-set case's verdict: its own module, so that the per-kind checkers
(question_checks, memory_checks) and the runner (sentences) import it without a cycle."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Verdict:
    status: str  # right | refused | misread | wrong
    why: str = ""


__all__ = ["Verdict"]
