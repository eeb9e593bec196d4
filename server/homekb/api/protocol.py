"""The knowledge API, declared once: every method, its arguments, its result, how it travels.

:class:`KnowledgeAPI` is the one declaration. The facade
(``homekb.kb.knowledge.KnowledgeBase``) and the gRPC client
(``homekb.rpc.client.HomekbClient``) both implement it, so grounding, the dialog and the
simulation run over either. A method's signature and docstring are its contract; its
``@api(...)`` decorator records what a signature cannot say:

``rpc``
    the ``homekb.v1.Knowledge`` method that carries it (``protos/homekb/v1/knowledge.proto``);
``prolog``
    the ``call_method/3`` clause of ``prolog/homekb_api.pl`` the facade runs, or None where
    the facade composes the answer in Python from other methods;
``read_only``
    its answer depends only on the KB's triples and the arguments, and it changes nothing:
    the engine's answer cache and the server's response memo may keep it until the next write;
``clock``
    a read whose answer also depends on when it is asked (a belief's score decays with its
    age, ``prolog/kb_memory.pl``): the caches keep it for one short stretch of time only
    (``homekb.kb.answer_cache.CLOCK_SECONDS``), so a cached score is never older than that;
``fields``
    request field names where they differ from the Python parameter names;
``text``
    how the server checks a string argument (:attr:`Text.NAME` unless said otherwise);
``custom``
    the request or the reply needs more than the field mapping and the result's codec
    (an enum, a stream, the write outcome): the servicer and the client write it by hand.

What it drives: the client's and the servicer's uniform methods are built from it
(``homekb.rpc.client``, ``homekb.rpc.service_knowledge``), and the read-only sets of the
answer cache (Prolog names) and of the servicer (RPC names) are derived from it. What it
checks (``tests/api``): the facade and the client have every declared method with the
declared signature and nothing public beyond the allow-lists below; the Knowledge service
has exactly the declared RPCs; ``call_method/3`` has exactly the declared Prolog names and
the engine's own.
"""

from __future__ import annotations

import enum
import functools
import inspect
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any, Protocol, TypeVar, runtime_checkable

from homekb.api.memory import PlaceEvent
from homekb.api.types import (DLAnswer, Entity, Facts, FactTriple, GraphInfo, LiteralValue, Place, PlaceCandidate,
                              Placement, QueryAnswer, Stats, Value, Violation)
from homekb.api.vocab import OBSERVATIONS_GRAPH

_F = TypeVar("_F", bound=Callable[..., Any])


class Text(enum.Enum):
    """What a string argument is, for the checks a server makes before asking the KB."""

    NAME = "name"              # a label, local name, prefixed name or <IRI>: stripped, required, short
    EXPRESSION = "expression"  # Manchester syntax or a query: passed as sent, the parser names its limits and columns
    LEXICAL = "lexical"        # a literal's lexical form: passed exactly as sent, size checked only
    UTTERANCE = "utterance"    # what a person said: passed as sent, may be empty (the grammar says why)


@dataclass(frozen=True)
class _Marks:
    rpc: str
    prolog: str | None
    read_only: bool
    fields: Mapping[str, str]
    text: Mapping[str, Text]
    custom: bool
    clock: bool = False


def api(*, rpc: str, prolog: str | None, read_only: bool, fields: Mapping[str, str] | None = None,
        text: Mapping[str, Text] | None = None, custom: bool = False, clock: bool = False) -> Callable[[_F], _F]:
    """Record how a method of :class:`KnowledgeAPI` travels (see the module docstring)."""
    def mark(fn: _F) -> _F:
        fn.__homekb_api__ = _Marks(rpc, prolog, read_only, MappingProxyType(dict(fields or {})),  # type: ignore[attr-defined]
                                   MappingProxyType(dict(text or {})), custom, clock)
        return fn
    return mark


@dataclass(frozen=True)
class Declared:
    """One declared method: its name and signature (annotations resolved), and its marks."""

    name: str
    signature: inspect.Signature  # as the Protocol states it, ``self`` included
    rpc: str
    prolog: str | None
    read_only: bool
    fields: Mapping[str, str] = field(default_factory=dict)
    text: Mapping[str, Text] = field(default_factory=dict)
    custom: bool = False
    doc: str = ""
    clock: bool = False

    @property
    def parameters(self) -> tuple[inspect.Parameter, ...]:
        """The arguments a caller gives (``self`` left out)."""
        return tuple(self.signature.parameters.values())[1:]

    @property
    def returns(self) -> Any:
        return self.signature.return_annotation

    def field_of(self, param: str) -> str:
        """The request field that carries ``param``."""
        return self.fields.get(param, param)

    def text_of(self, param: str) -> Text:
        """How a string argument is checked (NAME unless declared otherwise)."""
        return self.text.get(param, Text.NAME)


@runtime_checkable
class KnowledgeAPI(Protocol):
    """What the robot can ask of its knowledge and tell it, wherever the KB runs.

    Names are what a person or program would write: a label ("bottle of water"), a local
    name, a prefixed name (``hw:mug``) or ``<IRI>``. Unknown names raise NotFound, ambiguous
    ones Ambiguous, class expressions that do not parse DLSyntaxError (homekb.api.errors).
    """

    # ------------------------------------------------------------------ DL queries

    @api(rpc="Query", prolog=None, read_only=True, text={"query": Text.EXPRESSION}, custom=True)
    def ask(self, query: str, kind: str = "instances", direct: bool = False,
            limit: int | None = None, offset: int = 0, labels: bool = True) -> DLAnswer:
        """Answer a Manchester-syntax DL query: its instances, subclasses, superclasses or
        equivalent classes (``kind``); ``direct``: the most specific instances, the nearest
        classes, the stated equivalences. With ``limit`` (1 to 100,000): one page of the
        answer in IRI order from ``offset``, and ``total``, the number in all; ``labels``
        False leaves the entities' labels out (cheaper for a large answer). Raises
        DLSyntaxError, NotFound, InvalidArgument."""
        ...

    # ------------------------------------------------------------------ the KnowRob-style query language

    @api(rpc="Ask", prolog="query", read_only=True, fields={"text": "query"}, text={"text": Text.EXPRESSION})
    def query(self, text: str, limit: int = 1000) -> QueryAnswer:
        """Answer a conjunction of goals such as ``triple(X, rdf:type, home:'Mug'), has_type(X, C)``
        (the predicates of ``homekb.lang.query.PREDICATES``): the bindings of its variables, at
        most ``limit`` rows, sorted by their values. Parsed in Python into goal data, never run as Prolog text. Raises
        InvalidArgument (syntax, an unknown predicate, a wrong arity, a variable where a name is
        needed, with the column or the goal), NotFound, Ambiguous."""
        ...

    @api(rpc="Tell", prolog="tell", read_only=False, fields={"text": "statements"},
         text={"text": Text.EXPRESSION}, custom=True)
    def tell(self, text: str) -> int:
        """Write ground statements (``triple/3``, ``has_type/2``, ``is_at/2``) as one
        all-or-nothing, journaled change, through the same checks as ``assert_triples``;
        returns how many triples. Refused (Inconsistent, nothing written) if it would break
        consistency."""
        ...

    # ------------------------------------------------------------------ Table 2.1

    @api(rpc="GetAllClassesOfIndividual", prolog="get_all_classes_of_individual", read_only=True)
    def get_all_classes_of_individual(self, individual: str) -> list[Entity]:
        """The classes an individual belongs to and their superclasses."""
        ...

    @api(rpc="GetDataPropValuesOfIndiv", prolog="get_data_prop_values_of_indiv", read_only=True,
         fields={"prop": "property"})
    def get_data_prop_values_of_indiv(self, individual: str, prop: str) -> list[LiteralValue]:
        """The values of a data property of an individual (stated or inherited)."""
        ...

    @api(rpc="GetEquivalentClassesOfClassExpression", prolog="get_equivalent_classes_of_class_expression",
         read_only=True, fields={"expr": "expression"}, text={"expr": Text.EXPRESSION})
    def get_equivalent_classes_of_class_expression(self, expr: str, direct: bool = False) -> list[Entity]:
        """Classes equivalent to the expression; ``direct`` gives only the stated ones."""
        ...

    @api(rpc="GetFirstTypeOfIndividual", prolog="get_first_type_of_individual", read_only=True)
    def get_first_type_of_individual(self, individual: str, direct: bool = True) -> Entity | None:
        """The first class of an individual: its most specific one when ``direct``."""
        ...

    @api(rpc="GetIndividualsOfClass", prolog="get_individuals_of_class", read_only=True,
         fields={"cls": "class_name"})
    def get_individuals_of_class(self, cls: str, direct: bool = False) -> list[Entity]:
        """The individuals of a class (``direct``: not also of a subclass)."""
        ...

    @api(rpc="GetInstancesOfClassExpression", prolog="get_instances_of_class_expression", read_only=True,
         fields={"expr": "expression"}, text={"expr": Text.EXPRESSION})
    def get_instances_of_class_expression(self, expr: str, direct: bool = False) -> list[Entity]:
        """The individuals that satisfy a class expression."""
        ...

    @api(rpc="GetObjectPropertyOfIndividual", prolog="get_object_property_of_individual", read_only=True,
         fields={"prop": "property"})
    def get_object_property_of_individual(self, individual: str, prop: str) -> list[Entity]:
        """The values of an object property of an individual (with inverses, sub-properties,
        transitivity)."""
        ...

    @api(rpc="GetPropValuesOfIndiv", prolog="get_prop_values_of_indiv", read_only=True,
         fields={"prop": "property"})
    def get_prop_values_of_indiv(self, individual: str, prop: str) -> list[Value]:
        """The values of any property of an individual, entities or literals."""
        ...

    @api(rpc="GetSuperClassesOfClassExpression", prolog="get_super_classes_of_class_expression",
         read_only=True, fields={"expr": "expression"}, text={"expr": Text.EXPRESSION})
    def get_super_classes_of_class_expression(self, expr: str, direct: bool = False) -> list[Entity]:
        """The named classes above a class expression (``direct``: the nearest)."""
        ...

    @api(rpc="GetSubClassesOfClassExpression", prolog="get_sub_classes_of_class_expression",
         read_only=True, fields={"expr": "expression"}, text={"expr": Text.EXPRESSION})
    def get_sub_classes_of_class_expression(self, expr: str, direct: bool = False) -> list[Entity]:
        """The named classes below a class expression (``direct``: the nearest)."""
        ...

    @api(rpc="IndividualBelongsToClass", prolog="individual_belongs_to_class", read_only=True,
         fields={"cls": "class_name"})
    def individual_belongs_to_class(self, individual: str, cls: str) -> bool:
        """Whether the individual is (inferred to be) of the class."""
        ...

    # ------------------------------------------------------------------ Table 2.2

    @api(rpc="CheckExistsClass", prolog="check_exists_class", read_only=True)
    def check_exists_class(self, name: str) -> bool:
        """Whether some class is called ``name``."""
        ...

    @api(rpc="CheckIndividualExists", prolog="check_individual_exists", read_only=True)
    def check_individual_exists(self, name: str) -> bool:
        """Whether some individual is called ``name``."""
        ...

    @api(rpc="ContainsADataProperty", prolog="contains_a_data_property", read_only=True)
    def contains_a_data_property(self, name: str) -> bool:
        """Whether some data property is called ``name``."""
        ...

    @api(rpc="ContainsADataType", prolog="contains_a_data_type", read_only=True)
    def contains_a_data_type(self, name: str) -> bool:
        """Whether some datatype is called ``name``."""
        ...

    @api(rpc="ContainsAnIndividual", prolog="contains_an_individual", read_only=True)
    def contains_an_individual(self, name: str) -> bool:
        """Whether some individual is called ``name``."""
        ...

    @api(rpc="ContainsAnObjectProperty", prolog="contains_an_object_property", read_only=True)
    def contains_an_object_property(self, name: str) -> bool:
        """Whether some object property is called ``name``."""
        ...

    @api(rpc="EntityExists", prolog="entity_exists", read_only=True)
    def entity_exists(self, name: str) -> bool:
        """Whether anything (class, individual, property, datatype) is called ``name``."""
        ...

    @api(rpc="GetClassesName", prolog="get_classes_name", read_only=True)
    def get_classes_name(self) -> list[str]:
        """The local names of all classes."""
        ...

    @api(rpc="GetFirstInstanceOfClass", prolog="get_first_instance_of_class", read_only=True,
         fields={"cls": "class_name"})
    def get_first_instance_of_class(self, cls: str) -> Entity | None:
        """The first individual of a class, or None."""
        ...

    @api(rpc="GetImmediateSuperClassOf", prolog="get_immediate_super_class_of", read_only=True,
         fields={"cls": "class_name"})
    def get_immediate_super_class_of(self, cls: str) -> Entity | None:
        """The first stated superclass of a class."""
        ...

    @api(rpc="GetIndividualsName", prolog="get_individuals_name", read_only=True)
    def get_individuals_name(self) -> list[str]:
        """The local names of all individuals."""
        ...

    @api(rpc="GetNameOfClassAsOntology", prolog="get_name_of_class_as_ontology", read_only=True,
         fields={"name": "class_name"})
    def get_name_of_class_as_ontology(self, name: str) -> str:
        """The class's name as the ontology spells it ("salad bowl" -> "SaladBowl")."""
        ...

    @api(rpc="GetOneClass", prolog="get_one_class", read_only=True)
    def get_one_class(self, name: str) -> Entity:
        """The class called ``name``."""
        ...

    @api(rpc="GetOneDataProperty", prolog="get_one_data_property", read_only=True)
    def get_one_data_property(self, name: str) -> Entity:
        """The data property called ``name``."""
        ...

    @api(rpc="GetOneDataType", prolog="get_one_data_type", read_only=True)
    def get_one_data_type(self, name: str) -> Entity:
        """The datatype called ``name``."""
        ...

    @api(rpc="GetOneIndividual", prolog="get_one_individual", read_only=True)
    def get_one_individual(self, name: str) -> Entity:
        """The individual called ``name``."""
        ...

    @api(rpc="GetOneObjectProperty", prolog="get_one_object_property", read_only=True)
    def get_one_object_property(self, name: str) -> Entity:
        """The object property called ``name``."""
        ...

    @api(rpc="GetOwlDatatype", prolog="get_owl_datatype", read_only=True)
    def get_owl_datatype(self, name: str) -> Entity:
        """The OWL datatype called ``name`` ("xsd:double", "boolean")."""
        ...

    @api(rpc="GetOwlLiteralOfDatatype", prolog="get_owl_literal_of_datatype", read_only=True,
         text={"value": Text.LEXICAL})
    def get_owl_literal_of_datatype(self, value: str, datatype: str) -> LiteralValue:
        """A literal of the datatype, after checking ``value`` is a valid lexical form of it."""
        ...

    @api(rpc="GetRangeOfDataProperty", prolog="get_range_of_data_property", read_only=True,
         fields={"prop": "property"})
    def get_range_of_data_property(self, prop: str) -> list[Entity]:
        """The datatypes a data property ranges over."""
        ...

    @api(rpc="GetSuperClassesOfClass", prolog="get_super_classes_of_class", read_only=True,
         fields={"cls": "class_name"})
    def get_super_classes_of_class(self, cls: str, direct: bool = True) -> list[Entity]:
        """Stated superclasses (``direct``) or their closure over stated subClassOf."""
        ...

    # ------------------------------------------------------------------ home knowledge

    @api(rpc="DefaultLocations", prolog="default_locations", read_only=True, fields={"obj": "individual"})
    def default_locations(self, obj: str) -> list[PlaceCandidate]:
        """Where an object usually is, by its classes' axioms, with each place's room."""
        ...

    @api(rpc="RoomOf", prolog="room_of", read_only=True, fields={"thing": "individual"})
    def room_of(self, thing: str) -> Entity | None:
        """The room a thing is in, or None."""
        ...

    @api(rpc="KnownLocations", prolog="known_locations", read_only=True, fields={"obj": "individual"})
    def known_locations(self, obj: str) -> list[tuple[Entity, Entity]]:
        """(place, property) pairs: where the KB knows the object is now."""
        ...

    @api(rpc="Facts", prolog="facts", read_only=True, clock=True)
    def facts(self, iris: Iterable[str]) -> dict[str, Facts]:
        """Types, room, known and default places, colours and position of each thing (by
        IRI), in one call to the reasoner; keyed by IRI."""
        ...

    @api(rpc="Position", prolog=None, read_only=True, fields={"thing": "individual"})
    def position(self, thing: str) -> dict[str, float]:
        """Where a thing is on the floor plan: ``{"x", "y"}`` from its pose, or the centre
        of a room's extent; empty when the KB has no coordinates for it."""
        ...

    @api(rpc="Resolve", prolog="resolve", read_only=True)
    def resolve(self, name: str, kind: str = "any") -> Entity:
        """The entity a name denotes (NotFound / Ambiguous otherwise); ``kind``: any, class,
        individual, property, object_property, data_property or datatype."""
        ...

    @api(rpc="Candidates", prolog="candidates", read_only=True)
    def candidates(self, name: str, kind: str = "any") -> list[Entity]:
        """Every entity of ``kind`` that a name may denote."""
        ...

    @api(rpc="Lexicon", prolog="lexicon", read_only=True)
    def lexicon(self) -> list[tuple[str, str, str]]:
        """(normalised name, IRI, kind) for every name the KB knows."""
        ...

    @api(rpc="AnnotationValues", prolog="annotation_values", read_only=True, fields={"prop_iri": "property"})
    def annotation_values(self, prop_iri: str) -> list[tuple[Entity, LiteralValue]]:
        """Every (entity, literal) of one property, by its full IRI: e.g. the classes'
        ``home:wordnetSense`` annotations, which concept learning matches words against."""
        ...

    # ------------------------------------------------------------------ places, as the robot says them

    @api(rpc="ResolvePlace", prolog=None, read_only=True, text={"text": Text.UTTERANCE})
    def resolve_place(self, text: str) -> list[Place]:
        """The places a person's answer to "where?" names ("in the kitchen", "on the shelf
        in the bedroom"): parsed by the answer grammar, grounded as a room or furniture.
        Raises PlaceNotUnderstood for an answer that names no place."""
        ...

    @api(rpc="FurnitureIn", prolog=None, read_only=True, fields={"room": "individual"})
    def furniture_in(self, room: str) -> list[Place]:
        """The furniture of a room."""
        ...

    @api(rpc="KnownPlaces", prolog=None, read_only=True, fields={"obj": "individual"}, clock=True)
    def known_places(self, obj: str) -> list[Place]:
        """Where the KB believes an object is now (stated or observed)."""
        ...

    # ------------------------------------------------------------------ memory (prolog/kb_memory.pl)

    @api(rpc="Remember", prolog="remember", read_only=False, custom=True)
    def remember(self, events: Iterable[PlaceEvent]) -> int:
        """Record sightings and claims of where things are (``homekb.api.memory.PlaceEvent``), in
        order, as one journaled, all-or-nothing write; returns how many. Each object's old
        placement is closed, never deleted, and its "now" place (what DL queries and plans read)
        becomes its best-ranked belief. Raises InvalidArgument (what and which event), NotFound."""
        ...

    @api(rpc="Beliefs", prolog="beliefs", read_only=True, fields={"obj": "individual"}, clock=True)
    def beliefs(self, obj: str) -> list[Placement]:
        """What is believed of an object now and why, best first: its open placements (the
        robot's last sighting, each user's last claim) and a place the world file states, each
        with its source, time and ``score`` (confidence decayed by age; ``kb_memory.pl``)."""
        ...

    @api(rpc="WhereWas", prolog="where_was", read_only=True, fields={"obj": "individual"})
    def where_was(self, obj: str, at: float) -> list[Placement]:
        """Where an object was at a time (seconds since the epoch): the placements that held
        then, by sighting and by claim; empty when memory has nothing of that time."""
        ...

    @api(rpc="LastSeen", prolog="last_seen", read_only=True, fields={"obj": "individual"})
    def last_seen(self, obj: str) -> list[Placement]:
        """The robot's latest sighting of an object (its ``last_seen`` time and place); empty
        when it never saw it."""
        ...

    @api(rpc="SeenAt", prolog="seen_at", read_only=True, fields={"place": "individual"})
    def seen_at(self, place: str, since: float | None = None, until: float | None = None) -> list[Placement]:
        """What the robot saw at a place (a furniture or a room), by time; ``since`` and
        ``until`` bound the stretch of time asked about."""
        ...

    @api(rpc="History", prolog="history", read_only=True, fields={"obj": "individual"})
    def history(self, obj: str, limit: int = 100) -> list[Placement]:
        """An object's placements by time, its last ``limit`` (1 to 100,000), summaries of
        compacted history included."""
        ...

    # ------------------------------------------------------------------ the store

    @api(rpc="Check", prolog="check", read_only=True, custom=True)
    def check(self) -> list[Violation]:
        """The consistency report: each violated rule with the offending triples; empty
        when consistent."""
        ...

    @api(rpc="Graphs", prolog="graphs", read_only=True)
    def graphs(self) -> list[GraphInfo]:
        """The named graphs of the store and their sizes."""
        ...

    @api(rpc="Info", prolog="stats", read_only=True, custom=True)
    def stats(self) -> Stats:
        """Size of the store: triples, graphs, the data directory."""
        ...

    @api(rpc="Export", prolog="export", read_only=False, custom=True)
    def export(self, path: str | Path) -> int:
        """Write the whole KB as Turtle (Protégé opens it) to a file on the caller's machine;
        returns the triple count."""
        ...

    @api(rpc="AssertFacts", prolog="assert_triples", read_only=False, custom=True)
    def assert_triples(self, triples: Iterable[FactTriple], graph: str = OBSERVATIONS_GRAPH) -> int:
        """Add triples as one all-or-nothing, journaled change; returns how many. Refused
        (Inconsistent, nothing written) if it would break consistency."""
        ...

    @api(rpc="RetractFacts", prolog="retract_triples", read_only=False, custom=True)
    def retract_triples(self, triples: Iterable[FactTriple], graph: str | None = None) -> int:
        """Remove triples (in ``graph``, or in all graphs), as one change; returns how many."""
        ...


# ---------------------------------------------------------------- what is not declared, and why

#: public methods of the facade that are no part of the API
FACADE_ONLY: Mapping[str, str] = MappingProxyType({
    "open": "attaches the local data directory (the client's connection needs no opening)",
    "close": "detaches the local store",
    "import_file": "reads a file of the KB's own machine into a graph",
    "drop_graph": "removes a whole graph, the source graphs included: kept off the network",
    "repair": "makes a damaged local store writable again (homekb kb repair)",
    "compact": "folds the local journal into a new snapshot (homekb kb compact)",
    "compact_history": "folds old placements of the local memory into summaries (bench/bench_memory.py)",
})

#: public methods and properties of the client that are no part of the API
CLIENT_ONLY: Mapping[str, str] = MappingProxyType({
    "close": "closes the channel",
    "channel": "the gRPC channel, for stubs of other services",
    "assert_facts": "assert_triples with the server's ARMOR-style WriteOutcome",
    "retract_facts": "retract_triples with the server's ARMOR-style WriteOutcome",
    "export_turtle": "the Export stream as text, without a file",
    "conversation": "the Command service: a Converse stream",
    "say": "the Command service: one command and its dialog",
    "say_spoken": "the Command service: one command and its dialog by voice (audio in, speech out)",
    "parse": "the Command service: the grounded goals of a command",
    "dialog_status": "the Command service: dialogs open",
    "learn": "the Learn service",
    "health": "the standard gRPC health check",
})

#: ``call_method/3`` clauses of prolog/homekb_api.pl that no declared method names: the
#: engine's own, with whether each only reads (for the answer cache)
ENGINE_METHODS: Mapping[str, bool] = MappingProxyType({
    "instances": True, "subclasses": True,         # ask's four kinds
    "superclasses": True, "equivalents": True,
    "dl_page": True,                                # one page of ask's answer (limit, offset)
    "describe": True,                               # an entity's kinds and labels, for tools
    "methods": True,                                # the methods call_method/3 has (for the checks)
    "load_file": False, "load_text": False,         # the facade's source graphs and import_file
    "drop_graph": False,
    "open": False, "close": False, "sync": False,   # the store's lifecycle
    "repair": False, "compact": False,              # homekb kb repair / compact
    "compact_history": False,                       # memory's summaries (KnowledgeBase.compact_history)
    "mark_read_only": False,                        # after a failed fsync (kb/engine.py)
})

#: RPCs of homekb.v1.Knowledge that no declared method carries
EXTRA_RPCS: frozenset[str] = frozenset()


@functools.cache
def declared_methods() -> tuple[Declared, ...]:
    """The declarations of :class:`KnowledgeAPI`, in the order they are written."""
    out = []
    for name, fn in vars(KnowledgeAPI).items():
        if name.startswith("_") or not callable(fn):
            continue
        marks: _Marks | None = getattr(fn, "__homekb_api__", None)
        if marks is None:
            raise TypeError(f"KnowledgeAPI.{name} has no @api(...) declaration")
        signature = inspect.signature(fn, eval_str=True)
        params = set(signature.parameters) - {"self"}
        for what, names in (("fields", marks.fields), ("text", marks.text)):
            if not set(names) <= params:
                raise TypeError(f"KnowledgeAPI.{name}: {what} names no parameter: {set(names) - params}")
        out.append(Declared(name=name, signature=signature, rpc=marks.rpc, prolog=marks.prolog,
                            read_only=marks.read_only, fields=marks.fields, text=marks.text,
                            custom=marks.custom, doc=inspect.getdoc(fn) or "", clock=marks.clock))
    return tuple(out)


def declared(name: str) -> Declared:
    """One declaration, by method name."""
    for d in declared_methods():
        if d.name == name:
            return d
    raise KeyError(name)


def fill_uniform(cls: type, build: Callable[[Declared], Callable[..., Any]], *, by_rpc: bool = False) -> None:
    """Give ``cls`` a member ``build(d)`` for each uniform declared method ``d``, named as the
    method (the client) or as its RPC (``by_rpc``: the servicer). A custom method must already
    be written in ``cls`` by hand, and a uniform one must not be: either mistake is a TypeError
    when the module defining ``cls`` is imported."""
    for d in declared_methods():
        name = d.rpc if by_rpc else d.name
        written = name in vars(cls)
        if d.custom and not written:
            raise TypeError(f"{cls.__name__} must write {name} by hand (declared custom)")
        if not d.custom:
            if written:
                raise TypeError(f"{cls.__name__}.{name} is written by hand but declared uniform")
            setattr(cls, name, build(d))


def read_only_prolog_methods() -> frozenset[str]:
    """The Prolog methods whose answers may be cached: declared reads and the engine's own."""
    return frozenset({d.prolog for d in declared_methods() if d.read_only and d.prolog}
                     | {m for m, reads in ENGINE_METHODS.items() if reads})


def read_only_rpcs() -> frozenset[str]:
    """The Knowledge RPCs whose answers may be kept until the next write."""
    return frozenset(d.rpc for d in declared_methods() if d.read_only)


def clock_prolog_methods() -> frozenset[str]:
    """The cacheable Prolog methods whose answers also depend on the time they are asked."""
    return frozenset(d.prolog for d in declared_methods() if d.read_only and d.clock and d.prolog)


def clock_rpcs() -> frozenset[str]:
    """The read-only Knowledge RPCs whose answers also depend on the time they are asked."""
    return frozenset(d.rpc for d in declared_methods() if d.read_only and d.clock)


__all__ = ["CLIENT_ONLY", "ENGINE_METHODS", "EXTRA_RPCS", "FACADE_ONLY", "Declared", "KnowledgeAPI", "Text",
           "api", "clock_prolog_methods", "clock_rpcs", "declared", "declared_methods", "fill_uniform",
           "read_only_prolog_methods", "read_only_rpcs"]
