"""The whole robot API in this process: the knowledge facade, with commands and learning.

The gRPC server runs the interpreter and the learner over its one KnowledgeBase; ``Brain``
does the same for a caller in this process (the simulation's episodes, scripts), behind the
same :class:`homekb.api.robot.RobotAPI` as the gRPC client. Knowledge methods go straight to
the facade; ``say``, ``parse`` and ``learn`` run the dialog and learning layers over it.
"""

from __future__ import annotations

import tempfile
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from homekb.api.goals import Goal, Interpretation
from homekb.api.learned import LearnSummary, relation_of
from homekb.api.protocol import declared_methods
from homekb.api.robot import Answerer, as_user
from homekb.dialog.conversation import Conversation
from homekb.dialog.interpret import parse_goals
from homekb.kb.knowledge import KnowledgeBase
from homekb.learning.learner import Learner

_KNOWLEDGE = frozenset(d.name for d in declared_methods())


class Brain:
    """:class:`RobotAPI` over an open KnowledgeBase. ``learning_data``: the data directory
    whose learning caches (image features, the caption index) ``learn`` uses; default the KB's."""

    def __init__(self, kb: KnowledgeBase, *, learning_data: str | Path | None = None) -> None:
        self.kb = kb
        self.learning_data = learning_data
        self._conversation = LocalConversation(kb)

    def __getattr__(self, name: str) -> Any:
        """Every declared knowledge method is the facade's own."""
        if name in _KNOWLEDGE:
            return getattr(self.kb, name)
        raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")

    def say(self, text: str, *, answers: Sequence[str] | None = None, user: Answerer | None = None,
            policy: str = "best", plan_acts: bool = True) -> Interpretation:
        """A sentence in this Brain's own conversation (each ``say`` reads the ones before)."""
        return self._conversation.say(text, answers=answers, user=user, policy=policy, plan_acts=plan_acts)

    def conversation(self) -> LocalConversation:
        """A new conversation: sentences in a row, read without this Brain's earlier ones."""
        return LocalConversation(self.kb)

    def parse(self, text: str) -> list[Goal]:
        return parse_goals(self.kb, text)

    def learn(self, name: str, image: str | Path | bytes, *, where: str | None = None,
              answers: Sequence[str] | None = None, user: Answerer | None = None,
              images_per_query: int = 0, ask: str = "close") -> LearnSummary:
        learner = Learner(self.kb, data_dir=self.learning_data, images=images_per_query or "small", ask=ask)
        who = as_user(user, answers)
        if isinstance(image, bytes):
            with tempfile.NamedTemporaryFile(prefix="homekb-learn-") as f:
                f.write(image)
                f.flush()
                result = learner.learn(name, f.name, where=where, user=who)
        else:
            result = learner.learn(name, image, where=where, user=who)
        placed = result.update.placement
        return LearnSummary(result.message, result.sense.synset if result.sense else None,
                            result.update.instance, placed.place.iri if placed else None,
                            relation_of(placed.property if placed else None), result.questions)


class LocalConversation:
    """Several sentences in a row in this process: the peer of the gRPC client's
    ``Conversation`` (one Converse stream), with the same ``say``."""

    def __init__(self, kb: KnowledgeBase) -> None:
        self._conversation = Conversation(kb)

    def say(self, text: str, *, answers: Sequence[str] | None = None, user: Answerer | None = None,
            policy: str = "best", plan_acts: bool = True) -> Interpretation:
        return self._conversation.say(text, as_user(user, answers), policy=policy, plan_acts=plan_acts)

    def __enter__(self) -> LocalConversation:
        return self

    def __exit__(self, *exc: object) -> None:
        return None


@contextmanager
def open_brain(data_dir: str | Path | None = None, *, world: str | Path | None = None,
               learning_data: str | Path | None = None) -> Iterator[Brain]:
    """A Brain over a KnowledgeBase opened in ``data_dir`` (with ``world`` as its house),
    closed when the block ends: for callers that only know the robot API (the simulation).
    ``world`` None: the built-in house."""
    with KnowledgeBase(data_dir, **({} if world is None else {"world": world})) as kb:
        yield Brain(kb, learning_data=learning_data)
