"""Facts about things, fetched from the KB in batches and kept for one interpretation.

Interpreting a command asks the same few questions about many things (is it graspable,
which room, where is it, what colour); one batched call per group of things keeps the
text-to-plan time low. A cache lives as long as one interpretation, so it never holds
knowledge that a later write changed.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from homekb.api.protocol import KnowledgeAPI
from homekb.api.types import Entity, Facts


@dataclass
class FactCache:
    """The facts of the things one interpretation looks at, from any KnowledgeAPI."""

    kb: KnowledgeAPI
    _facts: dict[str, Facts] = field(default_factory=dict)

    def prefetch(self, entities: Iterable[Entity]) -> None:
        missing = [e.iri for e in entities if e.iri not in self._facts]
        if missing:
            self._facts.update(self.kb.facts(missing))

    def of(self, entity: Entity) -> Facts:
        if entity.iri not in self._facts:
            self.prefetch([entity])
        return self._facts[entity.iri]
