"""The world layer: a house world file (YAML) as a model, checked, as RDF, as geometry.

Import from here: ``from homekb.world import load_world, World``. The layer imports only
``homekb.api`` and ``homekb.paths``.
"""

from homekb.world.model import (HOME, HW, ID_PATTERN, KNOWROB, Furniture, Placement, Room, World, WorldError,
                                WorldObject, _StrictLoader, class_resolver_from_turtle, default_class_resolver,
                                load_world, parse_world)

__all__ = ["HOME", "HW", "ID_PATTERN", "KNOWROB", "Furniture", "Placement", "Room", "World", "WorldError",
           "WorldObject", "_StrictLoader", "class_resolver_from_turtle", "default_class_resolver", "load_world",
           "parse_world"]
