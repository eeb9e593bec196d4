"""Facts about things, fetched from the KB in batches and kept for one interpretation.

Interpreting a command asks the same few questions about many things (is it graspable,
which room, where is it, what colour); one batched call per group of things keeps the
text-to-plan time low. A cache lives as long as one interpretation, so it never holds
knowledge that a later write changed.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from homekb.api import errors
from homekb.api.protocol import KnowledgeAPI
from homekb.api.types import Entity, Facts


@dataclass
class FactCache:
    """The facts of the things one interpretation looks at, from any KnowledgeAPI."""

    kb: KnowledgeAPI
    _facts: dict[str, Facts] = field(default_factory=dict)
    #: things a later step will need (the person a "bring" hands to): fetched with the next batch
    _expected: dict[str, None] = field(default_factory=dict)

    def expect(self, iris: Iterable[str]) -> None:
        """Fetch these with the next batch, saving a call of their own later. A thing the
        KB does not have (a house with no person) is left out of that batch, not an error."""
        self._expected.update((i, None) for i in iris if i not in self._facts)

    def prefetch(self, entities: Iterable[Entity]) -> None:
        missing = [e.iri for e in entities if e.iri not in self._facts]
        if not missing:
            return
        extra = [i for i in self._expected if i not in self._facts and i not in missing]
        self._expected.clear()
        if extra:
            try:
                self._facts.update(self.kb.facts(missing + extra))
                return
            except errors.NotFound:
                pass  # an expected thing the KB has not: the batch again without them
        self._facts.update(self.kb.facts(missing))

    def of(self, entity: Entity) -> Facts:
        if entity.iri not in self._facts:
            self.prefetch([entity])
        return self._facts[entity.iri]
