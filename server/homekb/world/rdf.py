"""A world for the KB: its ABox as RDF, and class names resolved against the ontology.

The knowledge base gets a world as triples: rooms, doorways, furniture and objects
with their labels, colours, poses and sizes, and the locations the KB is meant to
*know* (an object with ``location_known: false`` is there in the simulation but not
in these triples). The other way round, the class names a user writes in a world
file are resolved here to ontology IRIs by plain look-up in the ontology files, so
the world layer needs no reasoner; the checker takes any resolver function.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path

from rdflib import BNode, Graph, Literal, URIRef
from rdflib.collection import Collection
from rdflib.namespace import OWL, RDF, RDFS, SKOS, XSD

from homekb.paths import ONTOLOGY_DIR
from homekb.world.model import HOME, HW, KNOWROB, OUTSIDE, World

#: What the checker calls to turn a class name from a world file into an IRI (None: unknown).
ClassResolverFn = Callable[[str], "str | None"]


# --------------------------------------------------------------------------- the ABox


def world_graph(world: World) -> Graph:
    """The ABox of ``world`` as an rdflib graph (labels are plain literals)."""
    g = Graph()
    g.bind("rdf", RDF)
    g.bind("rdfs", RDFS)
    g.bind("owl", OWL)
    g.bind("xsd", XSD)
    g.bind("skos", SKOS)
    g.bind("knowrob", KNOWROB)
    g.bind("home", HOME)
    g.bind("hw", HW)

    def dbl(value: float) -> Literal:
        return Literal(float(value), datatype=XSD.double)

    def individual(item_id: str, classes: Iterable[str], labels: Sequence[str]) -> URIRef:
        node = HW[item_id]
        g.add((node, RDF.type, OWL.NamedIndividual))
        for cls in classes:
            g.add((node, RDF.type, URIRef(cls)))
        if labels:
            g.add((node, RDFS.label, Literal(labels[0])))
            for alt in labels[1:]:
                g.add((node, SKOS.altLabel, Literal(alt)))
        return node

    for room in world.rooms:
        node = individual(room.id, room.classes, room.labels)
        g.add((node, HOME.graspable, Literal(False)))
        for prop, value in zip((HOME.minX, HOME.minY, HOME.maxX, HOME.maxY), room.extent):
            g.add((node, prop, dbl(value)))

    labels_by_id = {room.id: room.label for room in world.rooms}
    labels_by_id[OUTSIDE] = OUTSIDE
    if any(OUTSIDE in d.rooms for d in world.doorways):
        individual(OUTSIDE, [str(HOME.Outdoors)], ["outside", "outdoors"])
    for door in world.doorways:
        a, b = door.rooms
        node = individual(door.id, [str(HOME.Doorway)],
                          [f"doorway between {labels_by_id[a]} and {labels_by_id[b]}"])
        g.add((node, HOME.connects, HW[a]))
        g.add((node, HOME.connects, HW[b]))
        g.add((node, HOME.poseX, dbl(door.at[0])))
        g.add((node, HOME.poseY, dbl(door.at[1])))
        g.add((node, HOME.width, dbl(door.width)))

    for item in world.furniture:
        node = individual(item.id, item.classes, item.labels)
        g.add((node, HOME.graspable, Literal(False)))
        g.add((node, HOME.inRoom, HW[item.room]))
        if item.colour:
            g.add((node, HOME.colour, Literal(item.colour)))
        x, y, yaw = item.pose
        g.add((node, HOME.poseX, dbl(x)))
        g.add((node, HOME.poseY, dbl(y)))
        g.add((node, HOME.poseZ, dbl(0.0)))
        g.add((node, HOME.yaw, dbl(yaw)))
        for prop, value in zip((HOME.width, HOME.depth, HOME.height), item.size):
            g.add((node, prop, dbl(value)))

    furniture_by_id = {f.id: f for f in world.furniture}
    for obj in world.objects:
        node = individual(obj.id, obj.classes, obj.labels)
        g.add((node, HOME.graspable, Literal(True)))
        if obj.colour:
            g.add((node, HOME.colour, Literal(obj.colour)))
        for prop, value in zip((HOME.width, HOME.depth, HOME.height), obj.size):
            g.add((node, prop, dbl(value)))
        place = obj.kb_placement
        if place is None:
            continue
        g.add((node, URIRef(place.kb_property), HW[place.target]))
        if place.at is not None:
            g.add((node, HOME.poseX, dbl(place.at[0])))
            g.add((node, HOME.poseY, dbl(place.at[1])))
            if place.target_is_room:
                g.add((node, HOME.poseZ, dbl(0.0)))
            elif place.relation == "on":
                g.add((node, HOME.poseZ, dbl(furniture_by_id[place.target].size[2])))

    for point in world.waypoints:
        node = individual(point.id, point.classes, point.labels)
        g.add((node, HOME.graspable, Literal(False)))
        g.add((node, HOME.inRoom, HW[point.room]))
        g.add((node, HOME.poseX, dbl(point.at[0])))
        g.add((node, HOME.poseY, dbl(point.at[1])))

    vocabulary_triples(g, world)

    if world.person is not None:
        node = individual("person", [str(KNOWROB.Person)], ["person", "user"])
        g.add((node, HOME.graspable, Literal(False)))
        g.add((node, HOME.inRoom, HW[world.person.room]))
        g.add((node, HOME.poseX, dbl(world.person.at[0])))
        g.add((node, HOME.poseY, dbl(world.person.at[1])))
    if world.robot is not None:
        node = individual("robot", [str(KNOWROB.Robot)], ["robot"])
        g.add((node, HOME.graspable, Literal(False)))
        g.add((node, HOME.inRoom, HW[world.robot.room]))
        g.add((node, HOME.poseX, dbl(world.robot.at[0])))
        g.add((node, HOME.poseY, dbl(world.robot.at[1])))
        g.add((node, HOME.yaw, dbl(world.robot.yaw)))
    return g


def vocabulary_triples(g: Graph, world: World) -> None:
    """The file's own classes and categories (TBox), and its default locations as the
    ontology states them: ``C hasDefaultLocation some F`` for a furniture or room class
    ``F``, ``some {hw:a, hw:b}`` for the world's own pieces; ``replace`` marks the class
    ``home:replacesDefaults`` so the ontology's defaults for it are set aside."""
    for cls in world.classes:
        node = URIRef(cls.iri)
        g.add((node, RDF.type, OWL.Class))
        for parent in cls.parents:
            g.add((node, RDFS.subClassOf, URIRef(parent)))
        g.add((node, RDFS.label, Literal(cls.labels[0])))
        for alt in cls.labels[1:]:
            g.add((node, SKOS.altLabel, Literal(alt)))
        if cls.plural:
            g.add((node, HOME.plural, Literal(cls.plural)))
        if cls.wordnet:
            g.add((node, HOME.wordnetSense, Literal(cls.wordnet)))
        for member in cls.members:
            g.add((URIRef(member), RDFS.subClassOf, node))
    for default in world.defaults:
        node = URIRef(default.class_iri)
        fillers: list[URIRef | BNode] = [URIRef(c) for c in default.place_classes]
        if default.places:
            one_of = BNode()
            g.add((one_of, RDF.type, OWL.Class))
            Collection(g, _list_head(g, one_of), [HW[p] for p in default.places])
            fillers.append(one_of)
        for filler in fillers:
            restriction = BNode()
            g.add((restriction, RDF.type, OWL.Restriction))
            g.add((restriction, OWL.onProperty, HOME.hasDefaultLocation))
            g.add((restriction, OWL.someValuesFrom, filler))
            g.add((node, RDFS.subClassOf, restriction))
        if default.mode == "replace":
            g.add((node, HOME.replacesDefaults, Literal(True)))


def _list_head(g: Graph, one_of: BNode) -> BNode:
    head = BNode()
    g.add((one_of, OWL.oneOf, head))
    return head


def world_turtle(world: World) -> str:
    """The ABox of ``world`` as Turtle text, with a comment naming the world."""
    header = f"# homekb world '{world.name}': ABox generated from its world file by homekb.world\n"
    return header + world_graph(world).serialize(format="turtle")


# --------------------------------------------------------------------------- class resolution


class ClassResolver:
    """Maps a class name, as a user writes it, to a class IRI: by local name (exact,
    then case-insensitive), then rdfs:label, then skos:altLabel (case-insensitive,
    ``_``/``-``/spaces alike). Ties go to the home: namespace, then KnowRob's.
    A plain look-up: no inference."""

    def __init__(self, graph: Graph) -> None:
        self._exact: dict[str, list[str]] = {}
        self._local: dict[str, list[str]] = {}
        self._label: dict[str, list[str]] = {}
        self._alt: dict[str, list[str]] = {}
        self._names: set[str] = set()
        for cls in set(graph.subjects(RDF.type, OWL.Class)):
            if not isinstance(cls, URIRef):
                continue
            iri = str(cls)
            local = _local_name(iri)
            if local:
                self._exact.setdefault(local, []).append(iri)
                self._local.setdefault(local.lower(), []).append(iri)
                self._names.add(local)
            for label in graph.objects(cls, RDFS.label):
                self._label.setdefault(_norm(str(label)), []).append(iri)
                self._names.add(str(label))
            for label in graph.objects(cls, SKOS.altLabel):
                self._alt.setdefault(_norm(str(label)), []).append(iri)

    def __call__(self, name: str) -> str | None:
        if not isinstance(name, str) or not name.strip():
            return None
        name = name.strip()
        for table, key in ((self._exact, name), (self._local, name.lower()),
                           (self._label, _norm(name)), (self._alt, _norm(name))):
            found = table.get(key)
            if found:
                return min(found, key=_namespace_rank)
        return None

    def names(self) -> list[str]:
        """Local names and labels, for 'did you mean' suggestions."""
        return sorted(self._names)


def class_resolver_from_turtle(paths: Iterable[str | Path] | str | Path) -> ClassResolver:
    """A resolver over the owl:Class declarations of these Turtle files."""
    if isinstance(paths, (str, Path)):
        paths = [paths]
    graph = Graph()
    for path in paths:
        graph.parse(str(path), format="turtle")
    return ClassResolver(graph)


def default_class_resolver() -> ClassResolver:
    """A resolver over the project's ontology files (``kb/ontology/*.ttl``)."""
    return class_resolver_from_turtle(sorted(ONTOLOGY_DIR.glob("*.ttl")))


def _local_name(iri: str) -> str:
    for sep in ("#", "/"):
        if sep in iri:
            iri = iri.rsplit(sep, 1)[1]
    return iri


def _norm(text: str) -> str:
    return " ".join(re.sub(r"[_\-]", " ", text.lower()).split())


def _namespace_rank(iri: str) -> tuple[int, str]:
    if iri.startswith(str(HOME)):
        return (0, iri)
    if iri.startswith(str(KNOWROB)):
        return (1, iri)
    return (2, iri)
