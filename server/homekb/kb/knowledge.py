"""The knowledge facade: typed questions in, typed answers out.

This is the only Python module that talks to the reasoner, through the one engine
thread. It opens the journaled store in a data directory, keeps the ontology and the
world loaded (reloading a source whose file changed), and implements the knowledge API
(``homekb.api.protocol.KnowledgeAPI``: the thesis's knowledge methods of Tables 2.1 and
2.2 in snake_case, DL queries in Manchester syntax, home knowledge, places as the robot
says them, consistency checks, export and validated writes), plus what only a local
store has: open, close, import, dropping a graph. Each method runs the Prolog method
the declaration names, or composes others where it names none.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from homekb.api import errors
from homekb.api.memory import HistoryCompaction, PlaceEvent
from homekb.api.types import (DLAnswer, Entity, Facts, FactTriple, GraphInfo, LiteralValue, Place, PlaceCandidate,
                              Placement, QueryAnswer, Stats, Value, Violation, value_from_json)
from homekb.api.vocab import HOME_NS, KNOWROB_NS, OBSERVATIONS_GRAPH, ONTOLOGY_GRAPH, WORLD_GRAPH
from homekb.kb.engine import PrologEngine, get_engine
from homekb.kb.input_limits import check_rdf
from homekb.kb.store_lock import StoreLock
from homekb.lang import manchester
from homekb.lang import query as query_language
from homekb.lang.answers import AnswerSyntaxError, parse_answer
from homekb.lang.grounding import Grounder, GroundingError
from homekb.paths import DEFAULT_WORLD, ONTOLOGY_DIR, default_data_dir

SOURCES_FILE = "sources.json"

log = logging.getLogger("homekb.store")


@dataclass(frozen=True)
class StoreReport:
    """What opening the store found: notes a user should see (a torn last write that was
    dropped, a conversion), and whether it is read-only and why."""

    notes: tuple[str, ...] = ()
    read_only: bool = False
    damage: str | None = None
DL_KINDS = ("instances", "subclasses", "superclasses", "equivalent")

_PREFIXED = re.compile(r"[A-Za-z][\w.-]*:[^\s/:]\S*\Z")


def ref(text: str) -> dict[str, str]:
    """A name as the API expects it: ``<IRI>`` or ``http...`` as an IRI, ``pre:local`` as a
    prefixed name, anything else as a label or local name."""
    text = text.strip()
    if text.startswith("<") and text.endswith(">"):
        return {"iri": text[1:-1]}
    if re.match(r"[a-z][a-z0-9+.-]*://", text):
        return {"iri": text}
    if _PREFIXED.match(text):
        prefix, local = text.split(":", 1)
        return {"prefix": prefix, "local": local}
    return {"name": text}


def _seconds(value: object, what: str) -> float:
    """A time argument: seconds since the epoch, a finite number."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value <= 1e11:
        raise errors.InvalidArgument(f"{what} must be a time in seconds since the epoch, not {value!r}")
    return float(value)


def _float(value: float | None) -> float | None:
    return None if value is None else float(value)


def _file_digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


class KnowledgeBase:
    """The robot's knowledge, in a data directory.

    Use as a context manager, or call :meth:`open` and :meth:`close`::

        with KnowledgeBase() as kb:
            kb.ask("Drink and (hasDefaultLocation some Table)")

    ``data_dir`` defaults to ``$HOMEKB_DATA`` or ``~/.local/share/homekb``;
    ``world`` to the built-in thesis house (``None`` loads no world).
    One SWI-Prolog runs per process, so one KnowledgeBase is open at a time.
    """

    def __init__(self, data_dir: str | Path | None = None, *,
                 world: str | Path | None = DEFAULT_WORLD,
                 ontology: Sequence[str | Path] | None = None,
                 engine: PrologEngine | None = None) -> None:
        self.data_dir = Path(data_dir) if data_dir is not None else default_data_dir()
        self.world_path = Path(world) if world is not None else None
        self.ontology_paths = [Path(p) for p in ontology] if ontology is not None else sorted(
            ONTOLOGY_DIR.glob("*.ttl"))
        self._engine = engine
        self._open = False
        self._lock: StoreLock | None = None
        self.store_report = StoreReport()
        self.world = None

    # ------------------------------------------------------------------ lifecycle

    def open(self) -> KnowledgeBase:
        """Attach the data directory and make sure the ontology and the world are loaded."""
        if self._open:
            return self
        self._engine = self._engine or get_engine()
        if not self.data_dir.exists():
            self.data_dir.mkdir(parents=True, mode=0o700)  # the home's contents are private
        lock = StoreLock(self.data_dir)
        lock.acquire()
        try:
            report = self._call("open", dir=str(self.data_dir.resolve()), sync="caller")
        except BaseException:
            lock.release()
            raise
        self._lock = lock
        self.store_report = StoreReport(tuple(report["notes"]), bool(report["read_only"]), report["damage"])
        for note in self.store_report.notes:
            log.warning("%s", note)
        self._open = True
        if self.store_report.read_only:
            log.warning("%s", self.store_report.damage)
            return self                  # nothing may be written; the sources are as they were
        try:
            self._ensure_sources()
        except BaseException:
            self.close()
            raise
        return self

    def close(self) -> None:
        """Detach the store; everything acknowledged is already on disk."""
        if self._open:
            try:
                self._call("close")
            finally:
                self._open = False
                if self._lock is not None:
                    self._lock.release()
                    self._lock = None

    def repair(self) -> list[str]:
        """Make a read-only store writable: cut a damaged journal back to its last whole
        write (the rest set aside) and remove, journaled, the triples the reasoner cannot
        read. Returns what was done, one line each; then loads the sources."""
        report = self._call("repair")
        lines = list(report["notes"])
        lines += [f"  removed: {t['subject']} {t['predicate']} {t['object']}" for t in report["removed"]]
        self.store_report = StoreReport()
        self._ensure_sources()
        return lines

    def compact(self) -> None:
        """Fold the journal into a new snapshot (crash-safe), so the next open reads less."""
        self._call("compact")

    def __enter__(self) -> KnowledgeBase:
        return self.open()

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _call(self, method: str, **args: Any) -> Any:
        if self._engine is None:
            raise errors.EngineError("the knowledge base is not open")
        return self._engine.call(method, args)

    # ------------------------------------------------------------------ sources

    def _sources_file(self) -> Path:
        return self.data_dir / SOURCES_FILE

    def _read_sources(self) -> dict[str, Any]:
        try:
            return json.loads(self._sources_file().read_text())
        except (OSError, ValueError):
            return {}

    def _write_sources(self, sources: dict[str, Any]) -> None:
        """Replace sources.json whole (written, fsync'd, renamed): a crash leaves the old or the new."""
        tmp = self._sources_file().with_suffix(".tmp")
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
        try:
            os.write(fd, json.dumps(sources, indent=2, sort_keys=True).encode())
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, self._sources_file())

    def _ensure_sources(self) -> None:
        """Load the ontology and world graphs if missing or if their files changed."""
        sources = self._read_sources()
        present = {g.graph: g.triples for g in self.graphs()}
        digest = hashlib.sha256()
        for p in self.ontology_paths:
            digest.update(str(p.resolve()).encode())
            digest.update(_file_digest(p).encode())
        onto_key = digest.hexdigest()
        if sources.get(ONTOLOGY_GRAPH, {}).get("digest") != onto_key or ONTOLOGY_GRAPH not in present:
            self._load_ontology()
            sources[ONTOLOGY_GRAPH] = {"files": [str(p) for p in self.ontology_paths], "digest": onto_key}
            self._write_sources(sources)
        if self.world_path is None:
            return
        from homekb.world import load_world, world_turtle  # rdflib loads only when a world is (re)read

        world_key = hashlib.sha256(str(self.world_path.resolve()).encode()
                                   + _file_digest(self.world_path).encode()).hexdigest() \
            if self.world_path.exists() else None
        self.world = load_world(self.world_path, self._class_iri)
        if sources.get(WORLD_GRAPH, {}).get("digest") != world_key or WORLD_GRAPH not in present:
            self._call("load_text", text=world_turtle(self.world), format="turtle", graph=WORLD_GRAPH)
            sources[WORLD_GRAPH] = {"file": str(self.world_path), "digest": world_key}
            self._write_sources(sources)

    def _load_ontology(self) -> None:
        texts = []
        for p in self.ontology_paths:
            if not p.exists():
                raise errors.NotFound(f"ontology file not found: {p}")
            texts.append(p.read_text(encoding="utf-8"))
        # One graph for the whole TBox: Turtle files concatenate cleanly.
        self._call("load_text", text="\n".join(texts), format="turtle", graph=ONTOLOGY_GRAPH)

    def _class_iri(self, name: str) -> str | None:
        """A world file's class name: our ontology's class first when an import (e.g.
        knowrob.owl) makes the name ambiguous."""
        try:
            return self._call("resolve", name=name, kind="class")["iri"]
        except errors.NotFound:
            return None
        except errors.Ambiguous:
            found = [e.iri for e in self.candidates(name, kind="class")]
            for ns in (HOME_NS, KNOWROB_NS):
                ours = [iri for iri in found if iri.startswith(ns)]
                if len(ours) == 1:
                    return ours[0]
            return None

    # ------------------------------------------------------------------ DL queries

    def ask(self, query: str, kind: str = "instances", direct: bool = False,
            limit: int | None = None, offset: int = 0, labels: bool = True) -> DLAnswer:
        """Answer a Manchester-syntax DL query: its instances, subclasses, superclasses or
        equivalent classes; with ``limit``, one page of it from ``offset`` and the total.
        Raises DLSyntaxError, NotFound (an unknown name), InvalidArgument."""
        if kind not in DL_KINDS:
            raise errors.InvalidArgument(f"kind must be one of {', '.join(DL_KINDS)}, not {kind!r}")
        expr = manchester.parse(query)
        method = "equivalents" if kind == "equivalent" else kind
        if limit is None and offset == 0 and labels:
            found = self._call(method, expr=expr.to_json(), direct=direct)
            return DLAnswer(query=str(expr), kind=kind, direct=direct,
                            results=tuple(Entity.from_json(e) for e in found))
        args = {} if limit is None else {"limit": limit}
        page = self._call("dl_page", kind=method, expr=expr.to_json(), direct=direct,
                          offset=offset, labels=labels, **args)
        return DLAnswer(query=str(expr), kind=kind, direct=direct,
                        results=tuple(Entity.from_json(e) for e in page["results"]),
                        total=int(page["total"]), offset=int(page["offset"]))

    def _expr(self, expr: str) -> dict[str, Any]:
        return manchester.parse(expr).to_json()

    # ------------------------------------------------------------------ the KnowRob-style query language

    def query(self, text: str, limit: int = query_language.DEFAULT_ROWS) -> QueryAnswer:
        """Answer a conjunction of goals such as ``triple(X, rdf:type, home:'Mug'), has_type(X, C)``:
        parsed here into goal data (never Prolog text), evaluated by the reasoner's ``query``;
        the rows sorted by their values (entities by IRI, then literals)."""
        if isinstance(limit, bool) or not isinstance(limit, int) or not 1 <= limit <= query_language.MAX_ROWS:
            raise errors.InvalidArgument(f"limit must be a whole number from 1 to {query_language.MAX_ROWS}, "
                                         f"not {limit!r}")
        goals = self._query_data(query_language.parse, text)
        answer = QueryAnswer.from_json(self._call("query", goals=goals, limit=limit))
        # The reasoner's order of solutions depends on its process's history (atom hashes), so
        # the rows are sorted: the same query gives the same answer in every process.
        rows = sorted(answer.rows, key=lambda row: tuple(
            (0, v.iri) if isinstance(v, Entity) else (1, v.value, v.datatype or "", v.lang or "") for v in row))
        return QueryAnswer(answer.vars, tuple(rows), answer.truncated)

    def tell(self, text: str) -> int:
        """Write ground statements (``triple/3``, ``has_type/2``, ``is_at/2``) through the reasoner's
        ``tell``: the validated, journaled, all-or-nothing write of ``assert_triples``."""
        statements = self._query_data(query_language.parse_statements, text)
        return int(self._call("tell", statements=statements)["asserted"])

    @staticmethod
    def _query_data(parse: Any, text: str) -> list[dict[str, Any]]:
        """The goal data of a query's text. A refusal is raised as a plain InvalidArgument with the
        same message (its column in ``details``), as the server's client raises it."""
        try:
            return parse(text).to_json()
        except query_language.QuerySyntaxError as exc:
            raise errors.InvalidArgument(str(exc), details={"column": exc.column, "found": exc.found}) from None

    # ------------------------------------------------------------------ Table 2.1

    def get_all_classes_of_individual(self, individual: str) -> list[Entity]:
        """The classes an individual belongs to and their superclasses."""
        return self._entities("get_all_classes_of_individual", individual=ref(individual))

    def get_data_prop_values_of_indiv(self, individual: str, prop: str) -> list[LiteralValue]:
        """The values of a data property of an individual (stated or inherited)."""
        return [LiteralValue.from_json(v) for v in self._call(
            "get_data_prop_values_of_indiv", individual=ref(individual), property=ref(prop))]

    def get_equivalent_classes_of_class_expression(self, expr: str, direct: bool = False) -> list[Entity]:
        """Classes equivalent to the expression; ``direct`` gives only the stated ones."""
        return self._entities("get_equivalent_classes_of_class_expression", expr=self._expr(expr),
                              direct=direct)

    def get_first_type_of_individual(self, individual: str, direct: bool = True) -> Entity | None:
        """The first class of an individual: its most specific one when ``direct``."""
        found = self._call("get_first_type_of_individual", individual=ref(individual), direct=direct)
        return Entity.from_json(found) if found else None

    def get_individuals_of_class(self, cls: str, direct: bool = False) -> list[Entity]:
        """The individuals of a class (``direct``: not also of a subclass)."""
        return self._entities("get_individuals_of_class", **{"class": ref(cls)}, direct=direct)

    def get_instances_of_class_expression(self, expr: str, direct: bool = False) -> list[Entity]:
        """The individuals that satisfy a class expression."""
        return self._entities("get_instances_of_class_expression", expr=self._expr(expr), direct=direct)

    def get_object_property_of_individual(self, individual: str, prop: str) -> list[Entity]:
        """The values of an object property of an individual (with inverses, sub-properties,
        transitivity)."""
        return self._entities("get_object_property_of_individual",
                              individual=ref(individual), property=ref(prop))

    def get_prop_values_of_indiv(self, individual: str, prop: str) -> list[Value]:
        """The values of any property of an individual, entities or literals."""
        return [value_from_json(v) for v in self._call(
            "get_prop_values_of_indiv", individual=ref(individual), property=ref(prop))]

    def get_super_classes_of_class_expression(self, expr: str, direct: bool = False) -> list[Entity]:
        """The named classes above a class expression (``direct``: the nearest)."""
        return self._entities("get_super_classes_of_class_expression", expr=self._expr(expr), direct=direct)

    def get_sub_classes_of_class_expression(self, expr: str, direct: bool = False) -> list[Entity]:
        """The named classes below a class expression (``direct``: the nearest)."""
        return self._entities("get_sub_classes_of_class_expression", expr=self._expr(expr), direct=direct)

    def individual_belongs_to_class(self, individual: str, cls: str) -> bool:
        """Whether the individual is (inferred to be) of the class."""
        return bool(self._call("individual_belongs_to_class",
                               individual=ref(individual), **{"class": ref(cls)}))

    # ------------------------------------------------------------------ Table 2.2

    def check_exists_class(self, name: str) -> bool:
        """Whether some class is called ``name``."""
        return bool(self._call("check_exists_class", name=name))

    def check_individual_exists(self, name: str) -> bool:
        """Whether some individual is called ``name``."""
        return bool(self._call("check_individual_exists", name=name))

    def contains_a_data_property(self, name: str) -> bool:
        """Whether some data property is called ``name``."""
        return bool(self._call("contains_a_data_property", name=name))

    def contains_a_data_type(self, name: str) -> bool:
        """Whether some datatype is called ``name``."""
        return bool(self._call("contains_a_data_type", name=name))

    def contains_an_individual(self, name: str) -> bool:
        """Whether some individual is called ``name``."""
        return bool(self._call("contains_an_individual", name=name))

    def contains_an_object_property(self, name: str) -> bool:
        """Whether some object property is called ``name``."""
        return bool(self._call("contains_an_object_property", name=name))

    def entity_exists(self, name: str) -> bool:
        """Whether anything (class, individual, property, datatype) is called ``name``."""
        return bool(self._call("entity_exists", name=name))

    def get_classes_name(self) -> list[str]:
        """The local names of all classes."""
        return [e.name for e in self._entities("get_classes_name")]

    def get_first_instance_of_class(self, cls: str) -> Entity | None:
        """The first individual of a class, or None."""
        found = self._call("get_first_instance_of_class", **{"class": ref(cls)})
        return Entity.from_json(found) if found else None

    def get_immediate_super_class_of(self, cls: str) -> Entity | None:
        """The first stated superclass of a class."""
        found = self._call("get_immediate_super_class_of", **{"class": ref(cls)})
        return Entity.from_json(found) if found else None

    def get_individuals_name(self) -> list[str]:
        """The local names of all individuals."""
        return [e.name for e in self._entities("get_individuals_name")]

    def get_name_of_class_as_ontology(self, name: str) -> str:
        """The class's name as the ontology spells it ("salad bowl" -> "SaladBowl")."""
        return str(self._call("get_name_of_class_as_ontology", **{"class": ref(name)}))

    def get_one_class(self, name: str) -> Entity:
        """The class called ``name``."""
        return self._entity("get_one_class", name=name)

    def get_one_data_property(self, name: str) -> Entity:
        """The data property called ``name``."""
        return self._entity("get_one_data_property", name=name)

    def get_one_data_type(self, name: str) -> Entity:
        """The datatype called ``name``."""
        return self._entity("get_one_data_type", name=name)

    def get_one_individual(self, name: str) -> Entity:
        """The individual called ``name``."""
        return self._entity("get_one_individual", name=name)

    def get_one_object_property(self, name: str) -> Entity:
        """The object property called ``name``."""
        return self._entity("get_one_object_property", name=name)

    def get_owl_datatype(self, name: str) -> Entity:
        """The OWL datatype called ``name`` ("xsd:double", "boolean")."""
        return self._entity("get_owl_datatype", name=name)

    def get_owl_literal_of_datatype(self, value: str, datatype: str) -> LiteralValue:
        """A literal of the datatype, after checking ``value`` is a valid lexical form of it."""
        return LiteralValue.from_json(self._call("get_owl_literal_of_datatype",
                                                 value=str(value), datatype=ref(datatype)))

    def get_range_of_data_property(self, prop: str) -> list[Entity]:
        """The datatypes a data property ranges over."""
        return self._entities("get_range_of_data_property", property=ref(prop))

    def get_super_classes_of_class(self, cls: str, direct: bool = True) -> list[Entity]:
        """Stated superclasses (``direct``) or their closure over stated subClassOf."""
        return self._entities("get_super_classes_of_class", **{"class": ref(cls)}, direct=direct)

    # ------------------------------------------------------------------ home knowledge

    def default_locations(self, obj: str) -> list[PlaceCandidate]:
        """Where an object usually is, by its classes' axioms, with each place's room."""
        out = []
        for d in self._call("default_locations", object=ref(obj)):
            out.append(PlaceCandidate(
                place=Entity.from_json(d["place"]),
                room=Entity.from_json(d["room"]) if d["room"] else None,
                because=Entity.from_json(d["because"]) if "iri" in d["because"] else None))
        return out

    def room_of(self, thing: str) -> Entity | None:
        """The room a thing is in, or None."""
        found = self._call("room_of", thing=ref(thing))
        return Entity.from_json(found) if found else None

    def known_locations(self, obj: str) -> list[tuple[Entity, Entity]]:
        """(place, property) pairs: where the KB knows the object is now."""
        return [(Entity.from_json(d["place"]), Entity.from_json(d["property"]))
                for d in self._call("known_locations", object=ref(obj))]

    def facts(self, iris: Iterable[str]) -> dict[str, Facts]:
        """Types, room, known and default places, colours and position of each thing
        (by IRI), in one call to the reasoner."""
        iris = list(dict.fromkeys(iris))
        if not iris:
            return {}
        found = self._call("facts", things=[{"iri": i} for i in iris])
        return {d["iri"]: Facts.from_json(d) for d in found}

    def position(self, thing: str) -> dict[str, float]:
        """Where a thing is on the floor plan: ``{"x", "y"}`` from its pose, or the centre
        of a room's extent; empty when the KB has no coordinates for it."""
        def num(prop: str) -> float | None:
            vals = self.get_data_prop_values_of_indiv(thing, prop)
            return float(vals[0].value) if vals else None

        x, y = num("home:poseX"), num("home:poseY")
        if x is not None and y is not None:
            return {"x": x, "y": y}
        box = [num(f"home:{k}") for k in ("minX", "minY", "maxX", "maxY")]
        if all(v is not None for v in box):
            return {"x": (box[0] + box[2]) / 2, "y": (box[1] + box[3]) / 2}
        return {}

    def resolve(self, name: str, kind: str = "any") -> Entity:
        """The entity a name denotes (NotFound / Ambiguous otherwise)."""
        return Entity.from_json(self._call("resolve", name=name, kind=kind))

    def candidates(self, name: str, kind: str = "any") -> list[Entity]:
        """Every entity of ``kind`` that a name may denote."""
        return self._entities("candidates", name=name, kind=kind)

    def lexicon(self) -> list[tuple[str, str, str]]:
        """(normalised name, IRI, kind) for every name the KB knows."""
        return [(d["key"], d["iri"], d["kind"]) for d in self._call("lexicon")]

    def annotation_values(self, prop_iri: str) -> list[tuple[Entity, LiteralValue]]:
        """Every (entity, literal) of one property, by its full IRI: e.g. the classes'
        ``home:wordnetSense`` annotations, which concept learning matches words against."""
        return [(Entity.from_json(d["subject"]), LiteralValue.from_json(d["value"]))
                for d in self._call("annotation_values", property=prop_iri)]

    # ------------------------------------------------------------------ places, as the robot says them

    def resolve_place(self, text: str) -> list[Place]:
        """The places a person's answer to "where?" names ("in the kitchen", "on the shelf
        in the bedroom"): parsed by the answer grammar, grounded as a room or furniture.
        Raises PlaceNotUnderstood for an answer that names no place."""
        try:
            answer = parse_answer(text, expects="place")
        except AnswerSyntaxError as exc:
            raise errors.PlaceNotUnderstood(f"I did not understand '{text}' as a place ({exc})") from None
        if answer.phrase is None:
            raise errors.PlaceNotUnderstood(f"'{text}' names no room or piece of furniture")
        grounder = Grounder(self)
        try:
            referent = grounder.ground(answer.phrase, "location")
        except GroundingError as exc:
            raise errors.PlaceNotUnderstood(str(exc)) from None
        return self._places(referent.members, grounder)

    def furniture_in(self, room: str) -> list[Place]:
        """The furniture of a room."""
        iri = self._iri(room)
        return self._places(self.ask(f"Furniture and (locatedIn value <{iri}>)").results, Grounder(self))

    def known_places(self, obj: str) -> list[Place]:
        """Where the KB believes an object is now (stated or observed)."""
        grounder = Grounder(self)
        return self._places(grounder.facts.of(Entity(self._iri(obj), "", "")).known, grounder)

    def _iri(self, name: str) -> str:
        """The IRI an individual's name stands for (an IRI as given, else resolved)."""
        r = ref(name)
        return r["iri"] if "iri" in r else self.resolve(name, kind="individual").iri

    @staticmethod
    def _places(entities: Sequence[Entity], grounder: Grounder) -> list[Place]:
        grounder.facts.prefetch(entities)
        out = []
        for e in entities:
            f = grounder.facts.of(e)
            out.append(Place(e.iri, e.label, f.is_room, f.room.label if f.room and not f.is_room else None))
        return out

    # ------------------------------------------------------------------ memory

    def remember(self, events: Iterable[PlaceEvent]) -> int:
        """Record sightings and claims of where things are, in order, as one journaled write
        (``prolog/kb_memory.pl``): old placements closed, never deleted; each object's now
        place moved to its best belief."""
        events = list(events)
        if not events:
            return 0
        for i, e in enumerate(events, 1):
            if not isinstance(e, PlaceEvent):
                raise errors.InvalidArgument(f"memory event {i}: expected a PlaceEvent, not {type(e).__name__}")
        return int(self._call("remember", events=[e.to_json(ref) for e in events])["recorded"])

    def beliefs(self, obj: str) -> list[Placement]:
        """What is believed of an object now and why, best first, with each belief's score."""
        return self._placements("beliefs", object=ref(obj))

    def where_was(self, obj: str, at: float) -> list[Placement]:
        """Where an object was at a time (seconds since the epoch), by sighting and by claim."""
        return self._placements("where_was", object=ref(obj), at=_seconds(at, "at"))

    def last_seen(self, obj: str) -> list[Placement]:
        """The robot's latest sighting of an object; empty when it never saw it."""
        return self._placements("last_seen", object=ref(obj))

    def seen_at(self, place: str, since: float | None = None, until: float | None = None) -> list[Placement]:
        """What the robot saw at a place, by time, within ``since`` .. ``until`` when given."""
        args: dict[str, Any] = {"place": ref(place)}
        for key, value in (("since", since), ("until", until)):
            if value is not None:
                args[key] = _seconds(value, key)
        return self._placements("seen_at", **args)

    def history(self, obj: str, limit: int = 100) -> list[Placement]:
        """An object's placements by time (its last ``limit``), summaries included."""
        if isinstance(limit, bool) or not isinstance(limit, int) or not 1 <= limit <= 100_000:
            raise errors.InvalidArgument(f"limit must be a whole number from 1 to 100000, not {limit!r}")
        return self._placements("history", object=ref(obj), limit=limit)

    def compact_history(self, before: float) -> HistoryCompaction:
        """Fold the placements that ended before ``before`` into one summary per object, place
        and source (their count, first and last time): history stays bounded, "where was it"
        still answers (with the summary's span), nothing about now changes."""
        d = self._call("compact_history", before=_seconds(before, "before"))
        return HistoryCompaction(folded=int(d["folded"]), summaries=int(d["summaries"]))

    def _placements(self, method: str, **args: Any) -> list[Placement]:
        """A memory answer comes as a table (``placement_table`` in prolog/homekb_api.pl: each
        entity once, a row a placement), half the JSON of a list of dicts."""
        table = self._call(method, **args)
        entities = [Entity.from_json(e) for e in table["entities"]]
        return [Placement(object=entities[o], relation=rel, place=entities[p] if p is not None else None,
                          source=src, agent=agent, confidence=float(conf), since=_float(since), until=_float(until),
                          last_seen=_float(last), count=count, label=label, score=_float(score))
                for o, rel, p, src, agent, conf, since, until, last, count, label, score in table["rows"]]

    # ------------------------------------------------------------------ store

    def check(self) -> list[Violation]:
        """The consistency report: empty when consistent."""
        return [Violation.from_json(v) for v in self._call("check")]

    def graphs(self) -> list[GraphInfo]:
        """The named graphs of the store and their sizes."""
        return [GraphInfo(graph=d["graph"], triples=d["triples"]) for d in self._call("graphs")]

    def stats(self) -> Stats:
        """Size of the store: triples, graphs, the data directory, and the source files loaded."""
        d = self._call("stats")
        return Stats(triples=d["triples"], graphs=d["graphs"], data_dir=d["data_dir"],
                     sources=self._read_sources())

    def export(self, path: str | Path) -> int:
        """Write the whole KB as Turtle (Protégé opens it); returns the triple count."""
        path = Path(path)
        if path.parent and not path.parent.exists():
            raise errors.NotFound(f"no such directory: {path.parent}")
        return int(self._call("export", path=str(path.resolve()))["triples"])

    def import_file(self, path: str | Path, graph: str | None = None) -> GraphInfo:
        """Load a Turtle or RDF/XML file into its own graph (replacing an earlier import of it)."""
        path = Path(path)
        if not path.is_file():
            raise errors.NotFound(f"no such file: {path}")
        graph = graph or f"import:{path.name}"
        if graph in (ONTOLOGY_GRAPH, WORLD_GRAPH):
            raise errors.InvalidArgument(f"graph name {graph!r} is reserved")
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError as exc:
            raise errors.InvalidArgument(f"{path}: not UTF-8 text ({exc.reason} at byte {exc.start})") from None
        xml = path.suffix.lower() in (".owl", ".rdf", ".xml") or text.lstrip().startswith("<")
        check_rdf(text, str(path), "xml" if xml else "turtle")
        d = self._call("load_file", path=str(path.resolve()), graph=graph)
        return GraphInfo(graph=d["graph"], triples=d["triples"])

    def drop_graph(self, graph: str) -> None:
        """Remove a named graph and its triples, as one journaled change."""
        self._call("drop_graph", graph=graph)

    def assert_triples(self, triples: Iterable[FactTriple], graph: str = OBSERVATIONS_GRAPH) -> int:
        """Add triples as one all-or-nothing, journaled change. Subjects and objects are
        names, ``pre:local`` or ``<IRI>``; literal objects are LiteralValue or Python
        values. Refused (Inconsistent, nothing written) if it would break consistency."""
        return int(self._call("assert_triples", graph=graph,
                              triples=[self._triple_json(t) for t in triples])["asserted"])

    def retract_triples(self, triples: Iterable[FactTriple], graph: str | None = None) -> int:
        """Remove triples (in ``graph``, or in all graphs), as one change."""
        args: dict[str, Any] = {"triples": [self._triple_json(t) for t in triples]}
        if graph is not None:
            args["graph"] = graph
        return int(self._call("retract_triples", **args)["retracted"])

    @staticmethod
    def _triple_json(t: FactTriple) -> dict[str, Any]:
        s, p, o = t
        lit = LiteralValue.of(o)
        obj: dict[str, Any] = (ref(str(o)) if lit is None else
                               {"literal": {"value": lit.value, "datatype": lit.datatype, "lang": lit.lang}})
        return {"s": ref(s), "p": ref(p), "o": obj}

    # ------------------------------------------------------------------ helpers

    def _entities(self, method: str, **args: Any) -> list[Entity]:
        return [Entity.from_json(e) for e in self._call(method, **args)]

    def _entity(self, method: str, **args: Any) -> Entity:
        return Entity.from_json(self._call(method, **args))
