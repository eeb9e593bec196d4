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
    and what a name right after it names (``names``: "thing", or "place" for "enter").
    ``ing`` is its -ing form where the rule below does not make it ("getting").
    ``reserved`` False: a verb whose word is also a word of names ("hand" of "hand
    tool", "set" of "chess set"): it is a verb only where a verb may stand (the parser's
    contextual lexer), and the word stays free for names elsewhere."""

    words: str
    frame: str
    usage: str
    names: str = "thing"
    ing: str = ""
    reserved: bool = True

    @property
    def gerund(self) -> str:
        """The -ing form of the first word ("bringing"), for "would you mind bringing ..."."""
        if self.ing:
            return self.ing
        first = self.words.split()[0]
        return (first[:-1] if first.endswith("e") and not first.endswith("ee") else first) + "ing"

    @property
    def terminal(self) -> str:
        """The grammar terminal of the verb's first word: "LOOK" for "look for"."""
        return self.words.split()[0].upper()


VERBS: tuple[Verb, ...] = (
    Verb("bring", "bring", "bring me the <object> [from the <place>]"),
    Verb("fetch", "bring", "fetch me the <object> [from the <place>]"),
    Verb("give", "give", "give me the <object>"),
    Verb("hand", "give", "hand me the <object>", reserved=False),
    Verb("pass", "give", "pass me the <object>"),
    Verb("deliver", "deliver", "deliver the <object> to the <furniture> (or: to me)"),
    Verb("take", "take", "take the <object> [from the <place>] [to the <furniture>]"),
    Verb("carry", "take", "carry the <object> to the <furniture> (or: to me)"),
    Verb("find", "find", "find the <object> [in the <place>]"),
    Verb("locate", "find", "locate the <object> [in the <place>]"),
    Verb("look for", "find", "look for the <object> [in the <place>]"),
    Verb("search for", "find", "search for the <object> [in the <place>]"),
    Verb("go", "go", "go to the <place>"),
    Verb("navigate", "navigate", "navigate to the <place>"),
    Verb("move", "navigate", "move to the <place>", reserved=False),
    Verb("head", "navigate", "head to the <place>", reserved=False),
    Verb("enter", "enter", "enter the <room>", names="place"),
    Verb("get", "get", "get the <object> [from the <place>]", ing="getting"),
    Verb("grasp", "get", "grasp the <object> [from the <place>]"),
    Verb("grab", "get", "grab the <object> [from the <place>]", ing="grabbing"),
    Verb("pick up", "get", "pick up the <object> [from the <place>]"),
    Verb("place", "place", "place the <object> on the <furniture>"),
    Verb("put", "place", "put the <object> on the <furniture>", ing="putting"),
    Verb("set", "place", "set the <object> on the <furniture>", ing="setting", reserved=False),
    Verb("leave", "place", "leave the <object> on the <furniture>", reserved=False),
)
"""Every verb of the command grammar (thesis Listing 2.1 and its extensions)."""

BY_TERMINAL: dict[str, Verb] = {v.terminal: v for v in VERBS}
"""Each verb by the terminal of its first word ("PICK" -> "pick up")."""

VERB_WORDS = frozenset(w for v in VERBS if v.reserved for w in (v.words.split()[0], v.gerund))
"""The first word of every verb and its -ing form: reserved, never part of a name."""

if len(BY_TERMINAL) != len(VERBS):
    raise ValueError("two verbs of homekb.lang.verbs.VERBS start with the same word")


def grammar_rules() -> str:
    """The verbs' part of the command grammar: one rule per frame, one terminal per verb."""
    frames: dict[str, dict[str, None]] = {}
    terminals: dict[str, str] = {}  # one per terminal: a row added twice is said once
    for v in VERBS:
        frames.setdefault(v.frame, {})[" ".join(w.upper() for w in v.words.split())] = None
        words = f"(?:{v.words.split()[0]}|{v.gerund})"
        terminals[v.terminal] = (f"{v.terminal}.2: /{words}/i _B" if v.reserved
                                 else f"{v.terminal}.2: /{words}" + r"(?![^\W_]|['’-][^\W_])/i")
    lines = ["// ---- verbs: built from homekb.lang.verbs.VERBS " + "-" * 37]
    lines += [f"_{frame}_verb: " + " | ".join(alts) for frame, alts in frames.items()]
    lines += list(terminals.values())
    return "\n".join(lines) + "\n"
