"""The world layer: a house world file (YAML) read, checked, and turned into RDF.

A world file is what a user writes to describe a home. Two consumers are built from
the same file: the knowledge base, which gets the ABox triples of
``world_turtle(world)`` (what the KB is meant to *know*), and the pybullet
simulation, which gets the geometry and the *ground truth* of where every object
really is (:meth:`World.ground_truth`), the objects whose location the KB is not told
(``location_known: false``) included. Functions in, frozen dataclasses out; no state.

Import from here: ``from homekb.world import load_world, World``. The layer imports only
``homekb.api`` and ``homekb.paths`` (and rdflib, PyYAML); the modules are listed in
this folder's README.
"""

from homekb.world.loader import load_strict_yaml, load_world, parse_world
from homekb.world.model import (HOME, HW, ID_PATTERN, KNOWROB, OUTSIDE, Doorway, Furniture, Person, Placement, Robot,
                                Room, World, WorldError, WorldObject)
from homekb.world.rdf import (ClassResolver, ClassResolverFn, class_resolver_from_turtle, default_class_resolver,
                              world_graph, world_turtle)

__all__ = ["HOME", "HW", "ID_PATTERN", "KNOWROB", "OUTSIDE", "ClassResolver", "ClassResolverFn", "Doorway",
           "Furniture", "Person", "Placement", "Robot", "Room", "World", "WorldError", "WorldObject",
           "class_resolver_from_turtle", "default_class_resolver", "load_strict_yaml", "load_world", "parse_world",
           "world_graph", "world_turtle"]
