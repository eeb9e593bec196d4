"""One conversation: sentences in a row, each read with what was said before it.

A sentence may be a question about the home ("Where is the book?"), something the user
tells the robot ("I put the keys in the drawer") or a command ("Bring me the book").
``Conversation.say`` offers it to each reader in ``READERS`` in turn; the first that
recognises it answers with an :class:`Interpretation` (its ``kind`` says which reader).
Commands are read last: a sentence no other reader takes is a command, or refused as one.

The conversation keeps its ``Context`` (the earlier turns), so that "Bring it to me"
after "Find the book", or "Why the shelf?" after a plan, can be read. A gRPC Converse
stream, a ``Brain`` and ``homekb say`` with several sentences each hold one.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from homekb.api.goals import Interpretation
from homekb.api.questions import User
from homekb.dialog.home_questions import read_question, read_unparsed_question
from homekb.dialog.interpret import Interpreter
from homekb.dialog.memory_talk import read_memory
from homekb.kb.knowledge import KnowledgeBase

#: how many earlier turns a conversation keeps for reference
MAX_TURNS = 50


@dataclass
class Context:
    """What the earlier turns of one conversation leave for the next sentence."""

    turns: list[Interpretation] = field(default_factory=list)

    @property
    def last(self) -> Interpretation | None:
        return self.turns[-1] if self.turns else None

    def remember(self, turn: Interpretation) -> None:
        self.turns.append(turn)
        del self.turns[:-MAX_TURNS]


@dataclass
class Turn:
    """One sentence to read, with how to read it."""

    text: str
    user: User
    policy: str = "best"
    plan_acts: bool = True


#: A reader: the Interpretation of a sentence it recognises, None for one it leaves to the next.
Reader = Callable[["Conversation", Turn], "Interpretation | None"]


def read_command(conversation: Conversation, turn: Turn) -> Interpretation:
    """The last reader: a command, planned, or refused with the reason."""
    return Interpreter(conversation.kb, policy=turn.policy, plan_acts=turn.plan_acts).run(
        turn.text, turn.user, conversation.context.turns)


#: The readers, in the order a sentence is offered to them; read_command takes whatever is left.
#: (questions first: a question about the home is never stored as a statement; one that
#: does not parse is said so only when no other reader takes it)
READERS: list[Reader] = [read_question, read_memory, read_unparsed_question, read_command]


class Conversation:
    """Sentences over one KB, each read with the context of those before it."""

    def __init__(self, kb: KnowledgeBase, readers: list[Reader] | None = None) -> None:
        self.kb = kb
        self.context = Context()
        self._readers = readers if readers is not None else READERS

    def say(self, text: str, user: User, *, policy: str = "best", plan_acts: bool = True) -> Interpretation:
        """Read ``text`` (asking ``user`` when needed). Never raises for bad input: a
        sentence the robot cannot take comes back with ok False and the reason."""
        turn = Turn(text, user, policy, plan_acts)
        result = None
        for reader in self._readers:
            result = reader(self, turn)
            if result is not None:
                break
        if result is None:  # a reader list without read_command at its end
            result = read_command(self, turn)
        self.context.remember(result)
        return result


__all__ = ["Context", "Conversation", "READERS", "Reader", "Turn", "read_command"]
