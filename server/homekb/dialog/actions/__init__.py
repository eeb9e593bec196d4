"""The action classes of commands, one module each, and their registry ``ACTIONS``.

Each module holds one action class's keyword roles (what its object, source and
destination must name) and its refinement to subtasks. Its verbs and grammar rule live
one layer down, in ``homekb.lang.verbs`` and ``grammar/actions/<action>.lark`` (the
language layer may not import the dialog): the two meet in the action's name, and a
test checks that every action the grammar can say has a module here.
"""

from __future__ import annotations

from homekb.dialog.actions import bring, deliver, find, get, go, place
from homekb.dialog.actions.base import Action, Planner

__all__ = ["ACTIONS", "Action", "Planner"]

ACTIONS: dict[str, Action] = {a.name: a for a in (
    bring.ACTION, deliver.ACTION, find.ACTION, get.ACTION, go.ACTION, place.ACTION,
)}
"""Every action class, by name."""
