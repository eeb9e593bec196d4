"""The verbs of spoken commands: one table, read by the command grammar and its errors.

Each row of ``VERBS`` is one verb as said ("bring", "look for", "pick up"): the *frame*
it is used in, how to use it (said back when its clause does not parse), and what a
name right after it names. Everything else about verbs is built from this table:

* the verb's terminal (``LOCATE.2: /locate/i _B``, named after its first word) and the
  frame's rule ``_<frame>_verb: FIND | LOCATE | LOOK FOR``, both added to the command
  grammar (``homekb.lang.commands.command_grammar``);
* the reserved words (a verb is never part of a name);
* ``Clause.verb`` (the row's words: "look for" also for "look ... for"), which verbs
  the error messages count as "a verb", and the usage line they quote.

A frame is a rule of ``grammar/actions/<action>.lark`` that reads the rest of the
clause: ``find: _find_verb np_plain [look_in | source]``. So a synonym of a verb that
is used the same way ("fetch" like "bring") is one row here. A verb whose words come
after its first ("look *for*", "pick *up*") needs those words as terminals of
``grammar/command.lark`` (``FOR``, ``UP``).

The grammar layer names action classes, not how to carry them out: the dialog layer
(``homekb.dialog.actions``) refines each action class, keyed by its name.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Verb", "VERBS", "BY_TERMINAL", "VERB_WORDS", "grammar_rules"]


@dataclass(frozen=True)
class Verb:
    """One verb: ``words`` as said ("look for"), the ``frame`` whose rule
    ``_<frame>_verb`` lists it, the ``usage`` line quoted when its clause does not parse,
    and what a name right after it names (``names``: "thing", or "place" for "enter")."""

    words: str
    frame: str
    usage: str
    names: str = "thing"

    @property
    def terminal(self) -> str:
        """The grammar terminal of the verb's first word: "LOOK" for "look for"."""
        return self.words.split()[0].upper()


VERBS: tuple[Verb, ...] = (
    Verb("bring", "bring", "bring me the <object> [from the <place>]"),
    Verb("give", "give", "give me the <object>"),
    Verb("deliver", "deliver", "deliver the <object> to the <furniture>"),
    Verb("take", "take", "take the <object> [from the <place>] [to the <furniture>]"),
    Verb("find", "find", "find the <object> [in the <place>]"),
    Verb("locate", "find", "locate the <object> [in the <place>]"),
    Verb("look for", "find", "look for the <object> [in the <place>]"),
    Verb("go", "go", "go to the <place>"),
    Verb("navigate", "navigate", "navigate to the <place>"),
    Verb("enter", "enter", "enter the <room>", names="place"),
    Verb("get", "get", "get the <object> [from the <place>]"),
    Verb("grasp", "get", "grasp the <object> [from the <place>]"),
    Verb("pick up", "get", "pick up the <object> [from the <place>]"),
    Verb("place", "place", "place the <object> on the <furniture>"),
    Verb("put", "place", "put the <object> on the <furniture>"),
)
"""Every verb of the command grammar (thesis Listing 2.1 and its extensions)."""

BY_TERMINAL: dict[str, Verb] = {v.terminal: v for v in VERBS}
"""Each verb by the terminal of its first word ("PICK" -> "pick up")."""

VERB_WORDS = frozenset(v.words.split()[0] for v in VERBS)
"""The first word of every verb: reserved, never part of a name."""

if len(BY_TERMINAL) != len(VERBS):
    raise ValueError("two verbs of homekb.lang.verbs.VERBS start with the same word")


def grammar_rules() -> str:
    """The verbs' part of the command grammar: one rule per frame, one terminal per verb."""
    frames: dict[str, list[str]] = {}
    for v in VERBS:
        frames.setdefault(v.frame, []).append(" ".join(w.upper() for w in v.words.split()))
    lines = ["// ---- verbs: built from homekb.lang.verbs.VERBS " + "-" * 37]
    lines += [f"_{frame}_verb: " + " | ".join(alts) for frame, alts in frames.items()]
    lines += [f"{v.terminal}.2: /{v.words.split()[0]}/i _B" for v in VERBS]
    return "\n".join(lines) + "\n"
