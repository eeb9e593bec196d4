"""The record of an interpretation: steps of the four kinds the thesis counts.

Section 2.4.1 counts every step as ask (a question to the user), check (a look-up
of stated facts), infer (an inference) or act (a physical action). Every stage of
homekb records its steps here, with a one-line description, like Table 2.5.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import asdict, dataclass, field

KINDS = ("ask", "check", "infer", "act")


@dataclass(frozen=True)
class Step:
    """One step: its kind and what happened, in a line."""

    kind: str
    description: str

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"step kind must be one of {KINDS}, not {self.kind!r}")


@dataclass(frozen=True)
class Exchange:
    """One question and the user's answer (None when there was none)."""

    label: str
    question: str
    answer: str | None


@dataclass
class Record:
    """Steps and dialog transcript, in order."""

    steps: list[Step] = field(default_factory=list)
    transcript: list[Exchange] = field(default_factory=list)

    def add(self, kind: str, description: str) -> None:
        self.steps.append(Step(kind, description))

    def counts(self) -> dict[str, int]:
        c = Counter(s.kind for s in self.steps)
        return {k: c.get(k, 0) for k in KINDS}

    def questions(self) -> int:
        return self.counts()["ask"]

    def to_json(self) -> dict:
        return {"steps": [asdict(s) for s in self.steps],
                "transcript": [asdict(e) for e in self.transcript],
                "counts": self.counts()}
