"""The main demo: a short tour of what the KB knows and infers about the built-in house.

Each question is asked through the knowledge facade, exactly as the robot's
dialog will ask it; the answers come from the Prolog reasoner. The scripted
episodes of the simulated robot will join this tour when the sim exists.
"""

from __future__ import annotations

from typing import TextIO

from .knowledge import KnowledgeBase


def _names(entities) -> str:
    return ", ".join(e.label for e in entities) or "(none)"


def _places(kb: KnowledgeBase, obj: str) -> str:
    cands = kb.default_locations(obj)
    if not cands:
        return "no default place (the robot will have to ask)"
    return "; ".join(f"the {c.place.label}" + (f" in the {c.room.label}" if c.room else "")
                     for c in cands)


def run_demo(kb: KnowledgeBase, out: TextIO) -> int:
    """Print the tour; returns the exit status (1 if the KB is inconsistent)."""
    stats = kb.stats()
    world = kb.world
    title = world.label if world is not None else "no world"
    out.write(f"homekb: {title}, {stats.triples} triples in {stats.data_dir}\n\n")

    def qa(question: str, answer: str) -> None:
        out.write(f"Q: {question}\n   {answer}\n")

    qa("Which drinks are in the house?  [Drink]", _names(kb.ask("Drink").results))
    qa("Which drinks are usually on a table?  [Drink and (hasDefaultLocation some Table)]",
       _names(kb.ask("Drink and (hasDefaultLocation some Table)").results))
    qa("Where is the mug usually kept?", _places(kb, "mug"))
    qa("Where are books usually kept?", _places(kb, "novel"))
    qa("Where is the salad bowl usually kept?", _places(kb, "salad bowl"))
    mug = kb.get_first_type_of_individual("mug")
    qa("What is the mug?", f"a {mug.label if mug else '?'}; also "
       + _names([c for c in kb.get_all_classes_of_individual("mug") if c.name != "Thing"]))
    qa("What kinds of furniture can hold things?  [subclasses of Furniture, direct]",
       _names(kb.ask("Furniture", kind="subclasses", direct=True).results))
    qa("Which tables are there?  [Table]", _names(kb.ask("Table").results))
    for obj in ("bottle of water", "hammer"):
        known = kb.known_locations(obj)
        qa(f"Does the robot know where the {obj} is?",
           f"yes: {known[0][1].label} the {known[0][0].label}" if known
           else "no: it has no default place and was not seen yet")
    qa("Is the bottle of water graspable?",
       ", ".join(str(v.to_python()) for v in kb.get_data_prop_values_of_indiv("bottle of water", "graspable"))
       or "unknown")
    problems = kb.check()
    qa("Is the knowledge consistent?", "yes" if not problems else
       f"no: {len(problems)} problem(s), e.g. {problems[0].message}")
    return 0 if not problems else 1
