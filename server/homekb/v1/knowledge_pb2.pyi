from google.protobuf import empty_pb2 as _empty_pb2
from homekb.v1 import types_pb2 as _types_pb2
from google.protobuf.internal import containers as _containers
from google.protobuf.internal import enum_type_wrapper as _enum_type_wrapper
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class DLKind(int, metaclass=_enum_type_wrapper.EnumTypeWrapper):
    __slots__ = ()
    DL_KIND_UNSPECIFIED: _ClassVar[DLKind]
    DL_KIND_INSTANCES: _ClassVar[DLKind]
    DL_KIND_SUBCLASSES: _ClassVar[DLKind]
    DL_KIND_SUPERCLASSES: _ClassVar[DLKind]
    DL_KIND_EQUIVALENT: _ClassVar[DLKind]
DL_KIND_UNSPECIFIED: DLKind
DL_KIND_INSTANCES: DLKind
DL_KIND_SUBCLASSES: DLKind
DL_KIND_SUPERCLASSES: DLKind
DL_KIND_EQUIVALENT: DLKind

class DLQuery(_message.Message):
    __slots__ = ("query", "kind", "direct", "limit", "offset", "no_labels")
    QUERY_FIELD_NUMBER: _ClassVar[int]
    KIND_FIELD_NUMBER: _ClassVar[int]
    DIRECT_FIELD_NUMBER: _ClassVar[int]
    LIMIT_FIELD_NUMBER: _ClassVar[int]
    OFFSET_FIELD_NUMBER: _ClassVar[int]
    NO_LABELS_FIELD_NUMBER: _ClassVar[int]
    query: str
    kind: DLKind
    direct: bool
    limit: int
    offset: int
    no_labels: bool
    def __init__(self, query: _Optional[str] = ..., kind: _Optional[_Union[DLKind, str]] = ..., direct: _Optional[bool] = ..., limit: _Optional[int] = ..., offset: _Optional[int] = ..., no_labels: _Optional[bool] = ...) -> None: ...

class DLAnswer(_message.Message):
    __slots__ = ("query", "kind", "direct", "results", "paged", "total", "offset")
    QUERY_FIELD_NUMBER: _ClassVar[int]
    KIND_FIELD_NUMBER: _ClassVar[int]
    DIRECT_FIELD_NUMBER: _ClassVar[int]
    RESULTS_FIELD_NUMBER: _ClassVar[int]
    PAGED_FIELD_NUMBER: _ClassVar[int]
    TOTAL_FIELD_NUMBER: _ClassVar[int]
    OFFSET_FIELD_NUMBER: _ClassVar[int]
    query: str
    kind: DLKind
    direct: bool
    results: _containers.RepeatedCompositeFieldContainer[_types_pb2.Entity]
    paged: bool
    total: int
    offset: int
    def __init__(self, query: _Optional[str] = ..., kind: _Optional[_Union[DLKind, str]] = ..., direct: _Optional[bool] = ..., results: _Optional[_Iterable[_Union[_types_pb2.Entity, _Mapping]]] = ..., paged: _Optional[bool] = ..., total: _Optional[int] = ..., offset: _Optional[int] = ...) -> None: ...

class AskRequest(_message.Message):
    __slots__ = ("query", "limit")
    QUERY_FIELD_NUMBER: _ClassVar[int]
    LIMIT_FIELD_NUMBER: _ClassVar[int]
    query: str
    limit: int
    def __init__(self, query: _Optional[str] = ..., limit: _Optional[int] = ...) -> None: ...

class QueryRow(_message.Message):
    __slots__ = ("values",)
    VALUES_FIELD_NUMBER: _ClassVar[int]
    values: _containers.RepeatedCompositeFieldContainer[_types_pb2.Value]
    def __init__(self, values: _Optional[_Iterable[_Union[_types_pb2.Value, _Mapping]]] = ...) -> None: ...

class QueryAnswer(_message.Message):
    __slots__ = ("vars", "rows", "truncated")
    VARS_FIELD_NUMBER: _ClassVar[int]
    ROWS_FIELD_NUMBER: _ClassVar[int]
    TRUNCATED_FIELD_NUMBER: _ClassVar[int]
    vars: _containers.RepeatedScalarFieldContainer[str]
    rows: _containers.RepeatedCompositeFieldContainer[QueryRow]
    truncated: bool
    def __init__(self, vars: _Optional[_Iterable[str]] = ..., rows: _Optional[_Iterable[_Union[QueryRow, _Mapping]]] = ..., truncated: _Optional[bool] = ...) -> None: ...

class TellRequest(_message.Message):
    __slots__ = ("statements",)
    STATEMENTS_FIELD_NUMBER: _ClassVar[int]
    statements: str
    def __init__(self, statements: _Optional[str] = ...) -> None: ...

class TellResult(_message.Message):
    __slots__ = ("asserted",)
    ASSERTED_FIELD_NUMBER: _ClassVar[int]
    asserted: int
    def __init__(self, asserted: _Optional[int] = ...) -> None: ...

class NameRequest(_message.Message):
    __slots__ = ("name",)
    NAME_FIELD_NUMBER: _ClassVar[int]
    name: str
    def __init__(self, name: _Optional[str] = ...) -> None: ...

class IndividualRequest(_message.Message):
    __slots__ = ("individual", "direct")
    INDIVIDUAL_FIELD_NUMBER: _ClassVar[int]
    DIRECT_FIELD_NUMBER: _ClassVar[int]
    individual: str
    direct: bool
    def __init__(self, individual: _Optional[str] = ..., direct: _Optional[bool] = ...) -> None: ...

class ClassRequest(_message.Message):
    __slots__ = ("class_name", "direct")
    CLASS_NAME_FIELD_NUMBER: _ClassVar[int]
    DIRECT_FIELD_NUMBER: _ClassVar[int]
    class_name: str
    direct: bool
    def __init__(self, class_name: _Optional[str] = ..., direct: _Optional[bool] = ...) -> None: ...

class ClassExpressionRequest(_message.Message):
    __slots__ = ("expression", "direct")
    EXPRESSION_FIELD_NUMBER: _ClassVar[int]
    DIRECT_FIELD_NUMBER: _ClassVar[int]
    expression: str
    direct: bool
    def __init__(self, expression: _Optional[str] = ..., direct: _Optional[bool] = ...) -> None: ...

class PropertyRequest(_message.Message):
    __slots__ = ("property",)
    PROPERTY_FIELD_NUMBER: _ClassVar[int]
    property: str
    def __init__(self, property: _Optional[str] = ...) -> None: ...

class PropertyOfIndividualRequest(_message.Message):
    __slots__ = ("individual", "property")
    INDIVIDUAL_FIELD_NUMBER: _ClassVar[int]
    PROPERTY_FIELD_NUMBER: _ClassVar[int]
    individual: str
    property: str
    def __init__(self, individual: _Optional[str] = ..., property: _Optional[str] = ...) -> None: ...

class IndividualClassRequest(_message.Message):
    __slots__ = ("individual", "class_name")
    INDIVIDUAL_FIELD_NUMBER: _ClassVar[int]
    CLASS_NAME_FIELD_NUMBER: _ClassVar[int]
    individual: str
    class_name: str
    def __init__(self, individual: _Optional[str] = ..., class_name: _Optional[str] = ...) -> None: ...

class LiteralRequest(_message.Message):
    __slots__ = ("value", "datatype")
    VALUE_FIELD_NUMBER: _ClassVar[int]
    DATATYPE_FIELD_NUMBER: _ClassVar[int]
    value: str
    datatype: str
    def __init__(self, value: _Optional[str] = ..., datatype: _Optional[str] = ...) -> None: ...

class IrisRequest(_message.Message):
    __slots__ = ("iris",)
    IRIS_FIELD_NUMBER: _ClassVar[int]
    iris: _containers.RepeatedScalarFieldContainer[str]
    def __init__(self, iris: _Optional[_Iterable[str]] = ...) -> None: ...

class ResolveRequest(_message.Message):
    __slots__ = ("name", "kind")
    NAME_FIELD_NUMBER: _ClassVar[int]
    KIND_FIELD_NUMBER: _ClassVar[int]
    name: str
    kind: str
    def __init__(self, name: _Optional[str] = ..., kind: _Optional[str] = ...) -> None: ...

class PlaceTextRequest(_message.Message):
    __slots__ = ("text",)
    TEXT_FIELD_NUMBER: _ClassVar[int]
    text: str
    def __init__(self, text: _Optional[str] = ...) -> None: ...

class Entities(_message.Message):
    __slots__ = ("entities",)
    ENTITIES_FIELD_NUMBER: _ClassVar[int]
    entities: _containers.RepeatedCompositeFieldContainer[_types_pb2.Entity]
    def __init__(self, entities: _Optional[_Iterable[_Union[_types_pb2.Entity, _Mapping]]] = ...) -> None: ...

class MaybeEntity(_message.Message):
    __slots__ = ("entity",)
    ENTITY_FIELD_NUMBER: _ClassVar[int]
    entity: _types_pb2.Entity
    def __init__(self, entity: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ...) -> None: ...

class Literals(_message.Message):
    __slots__ = ("literals",)
    LITERALS_FIELD_NUMBER: _ClassVar[int]
    literals: _containers.RepeatedCompositeFieldContainer[_types_pb2.Literal]
    def __init__(self, literals: _Optional[_Iterable[_Union[_types_pb2.Literal, _Mapping]]] = ...) -> None: ...

class Values(_message.Message):
    __slots__ = ("values",)
    VALUES_FIELD_NUMBER: _ClassVar[int]
    values: _containers.RepeatedCompositeFieldContainer[_types_pb2.Value]
    def __init__(self, values: _Optional[_Iterable[_Union[_types_pb2.Value, _Mapping]]] = ...) -> None: ...

class Truth(_message.Message):
    __slots__ = ("value",)
    VALUE_FIELD_NUMBER: _ClassVar[int]
    value: bool
    def __init__(self, value: _Optional[bool] = ...) -> None: ...

class Names(_message.Message):
    __slots__ = ("names",)
    NAMES_FIELD_NUMBER: _ClassVar[int]
    names: _containers.RepeatedScalarFieldContainer[str]
    def __init__(self, names: _Optional[_Iterable[str]] = ...) -> None: ...

class ClassName(_message.Message):
    __slots__ = ("name",)
    NAME_FIELD_NUMBER: _ClassVar[int]
    name: str
    def __init__(self, name: _Optional[str] = ...) -> None: ...

class Place(_message.Message):
    __slots__ = ("place", "room", "because")
    PLACE_FIELD_NUMBER: _ClassVar[int]
    ROOM_FIELD_NUMBER: _ClassVar[int]
    BECAUSE_FIELD_NUMBER: _ClassVar[int]
    place: _types_pb2.Entity
    room: _types_pb2.Entity
    because: _types_pb2.Entity
    def __init__(self, place: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., room: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., because: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ...) -> None: ...

class Places(_message.Message):
    __slots__ = ("places",)
    PLACES_FIELD_NUMBER: _ClassVar[int]
    places: _containers.RepeatedCompositeFieldContainer[Place]
    def __init__(self, places: _Optional[_Iterable[_Union[Place, _Mapping]]] = ...) -> None: ...

class KnownLocation(_message.Message):
    __slots__ = ("place", "property")
    PLACE_FIELD_NUMBER: _ClassVar[int]
    PROPERTY_FIELD_NUMBER: _ClassVar[int]
    place: _types_pb2.Entity
    property: _types_pb2.Entity
    def __init__(self, place: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., property: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ...) -> None: ...

class KnownLocationList(_message.Message):
    __slots__ = ("locations",)
    LOCATIONS_FIELD_NUMBER: _ClassVar[int]
    locations: _containers.RepeatedCompositeFieldContainer[KnownLocation]
    def __init__(self, locations: _Optional[_Iterable[_Union[KnownLocation, _Mapping]]] = ...) -> None: ...

class ThingFacts(_message.Message):
    __slots__ = ("entity", "is_graspable", "is_furniture", "is_room", "room", "known", "defaults", "colours", "x", "y", "beliefs", "elsewhere")
    ENTITY_FIELD_NUMBER: _ClassVar[int]
    IS_GRASPABLE_FIELD_NUMBER: _ClassVar[int]
    IS_FURNITURE_FIELD_NUMBER: _ClassVar[int]
    IS_ROOM_FIELD_NUMBER: _ClassVar[int]
    ROOM_FIELD_NUMBER: _ClassVar[int]
    KNOWN_FIELD_NUMBER: _ClassVar[int]
    DEFAULTS_FIELD_NUMBER: _ClassVar[int]
    COLOURS_FIELD_NUMBER: _ClassVar[int]
    X_FIELD_NUMBER: _ClassVar[int]
    Y_FIELD_NUMBER: _ClassVar[int]
    BELIEFS_FIELD_NUMBER: _ClassVar[int]
    ELSEWHERE_FIELD_NUMBER: _ClassVar[int]
    entity: _types_pb2.Entity
    is_graspable: bool
    is_furniture: bool
    is_room: bool
    room: _types_pb2.Entity
    known: _containers.RepeatedCompositeFieldContainer[_types_pb2.Entity]
    defaults: _containers.RepeatedCompositeFieldContainer[Place]
    colours: _containers.RepeatedScalarFieldContainer[str]
    x: float
    y: float
    beliefs: _containers.RepeatedCompositeFieldContainer[Placement]
    elsewhere: _containers.RepeatedCompositeFieldContainer[_types_pb2.Entity]
    def __init__(self, entity: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., is_graspable: _Optional[bool] = ..., is_furniture: _Optional[bool] = ..., is_room: _Optional[bool] = ..., room: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., known: _Optional[_Iterable[_Union[_types_pb2.Entity, _Mapping]]] = ..., defaults: _Optional[_Iterable[_Union[Place, _Mapping]]] = ..., colours: _Optional[_Iterable[str]] = ..., x: _Optional[float] = ..., y: _Optional[float] = ..., beliefs: _Optional[_Iterable[_Union[Placement, _Mapping]]] = ..., elsewhere: _Optional[_Iterable[_Union[_types_pb2.Entity, _Mapping]]] = ...) -> None: ...

class FactsList(_message.Message):
    __slots__ = ("facts",)
    FACTS_FIELD_NUMBER: _ClassVar[int]
    facts: _containers.RepeatedCompositeFieldContainer[ThingFacts]
    def __init__(self, facts: _Optional[_Iterable[_Union[ThingFacts, _Mapping]]] = ...) -> None: ...

class FloorPosition(_message.Message):
    __slots__ = ("x", "y")
    X_FIELD_NUMBER: _ClassVar[int]
    Y_FIELD_NUMBER: _ClassVar[int]
    x: float
    y: float
    def __init__(self, x: _Optional[float] = ..., y: _Optional[float] = ...) -> None: ...

class LexiconEntry(_message.Message):
    __slots__ = ("key", "iri", "kind")
    KEY_FIELD_NUMBER: _ClassVar[int]
    IRI_FIELD_NUMBER: _ClassVar[int]
    KIND_FIELD_NUMBER: _ClassVar[int]
    key: str
    iri: str
    kind: str
    def __init__(self, key: _Optional[str] = ..., iri: _Optional[str] = ..., kind: _Optional[str] = ...) -> None: ...

class LexiconEntries(_message.Message):
    __slots__ = ("entries",)
    ENTRIES_FIELD_NUMBER: _ClassVar[int]
    entries: _containers.RepeatedCompositeFieldContainer[LexiconEntry]
    def __init__(self, entries: _Optional[_Iterable[_Union[LexiconEntry, _Mapping]]] = ...) -> None: ...

class Annotation(_message.Message):
    __slots__ = ("subject", "value")
    SUBJECT_FIELD_NUMBER: _ClassVar[int]
    VALUE_FIELD_NUMBER: _ClassVar[int]
    subject: _types_pb2.Entity
    value: _types_pb2.Literal
    def __init__(self, subject: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., value: _Optional[_Union[_types_pb2.Literal, _Mapping]] = ...) -> None: ...

class Annotations(_message.Message):
    __slots__ = ("annotations",)
    ANNOTATIONS_FIELD_NUMBER: _ClassVar[int]
    annotations: _containers.RepeatedCompositeFieldContainer[Annotation]
    def __init__(self, annotations: _Optional[_Iterable[_Union[Annotation, _Mapping]]] = ...) -> None: ...

class PlaceInfo(_message.Message):
    __slots__ = ("iri", "label", "is_room", "room_label")
    IRI_FIELD_NUMBER: _ClassVar[int]
    LABEL_FIELD_NUMBER: _ClassVar[int]
    IS_ROOM_FIELD_NUMBER: _ClassVar[int]
    ROOM_LABEL_FIELD_NUMBER: _ClassVar[int]
    iri: str
    label: str
    is_room: bool
    room_label: str
    def __init__(self, iri: _Optional[str] = ..., label: _Optional[str] = ..., is_room: _Optional[bool] = ..., room_label: _Optional[str] = ...) -> None: ...

class PlaceInfos(_message.Message):
    __slots__ = ("places",)
    PLACES_FIELD_NUMBER: _ClassVar[int]
    places: _containers.RepeatedCompositeFieldContainer[PlaceInfo]
    def __init__(self, places: _Optional[_Iterable[_Union[PlaceInfo, _Mapping]]] = ...) -> None: ...

class Fact(_message.Message):
    __slots__ = ("subject", "predicate", "entity", "literal")
    SUBJECT_FIELD_NUMBER: _ClassVar[int]
    PREDICATE_FIELD_NUMBER: _ClassVar[int]
    ENTITY_FIELD_NUMBER: _ClassVar[int]
    LITERAL_FIELD_NUMBER: _ClassVar[int]
    subject: str
    predicate: str
    entity: str
    literal: _types_pb2.Literal
    def __init__(self, subject: _Optional[str] = ..., predicate: _Optional[str] = ..., entity: _Optional[str] = ..., literal: _Optional[_Union[_types_pb2.Literal, _Mapping]] = ...) -> None: ...

class AssertRequest(_message.Message):
    __slots__ = ("facts", "graph")
    FACTS_FIELD_NUMBER: _ClassVar[int]
    GRAPH_FIELD_NUMBER: _ClassVar[int]
    facts: _containers.RepeatedCompositeFieldContainer[Fact]
    graph: str
    def __init__(self, facts: _Optional[_Iterable[_Union[Fact, _Mapping]]] = ..., graph: _Optional[str] = ...) -> None: ...

class RetractRequest(_message.Message):
    __slots__ = ("facts", "graph")
    FACTS_FIELD_NUMBER: _ClassVar[int]
    GRAPH_FIELD_NUMBER: _ClassVar[int]
    facts: _containers.RepeatedCompositeFieldContainer[Fact]
    graph: str
    def __init__(self, facts: _Optional[_Iterable[_Union[Fact, _Mapping]]] = ..., graph: _Optional[str] = ...) -> None: ...

class WriteResult(_message.Message):
    __slots__ = ("accepted", "count", "refusal", "is_consistent", "violations")
    ACCEPTED_FIELD_NUMBER: _ClassVar[int]
    COUNT_FIELD_NUMBER: _ClassVar[int]
    REFUSAL_FIELD_NUMBER: _ClassVar[int]
    IS_CONSISTENT_FIELD_NUMBER: _ClassVar[int]
    VIOLATIONS_FIELD_NUMBER: _ClassVar[int]
    accepted: bool
    count: int
    refusal: str
    is_consistent: bool
    violations: _containers.RepeatedCompositeFieldContainer[_types_pb2.Violation]
    def __init__(self, accepted: _Optional[bool] = ..., count: _Optional[int] = ..., refusal: _Optional[str] = ..., is_consistent: _Optional[bool] = ..., violations: _Optional[_Iterable[_Union[_types_pb2.Violation, _Mapping]]] = ...) -> None: ...

class ConsistencyReport(_message.Message):
    __slots__ = ("is_consistent", "violations")
    IS_CONSISTENT_FIELD_NUMBER: _ClassVar[int]
    VIOLATIONS_FIELD_NUMBER: _ClassVar[int]
    is_consistent: bool
    violations: _containers.RepeatedCompositeFieldContainer[_types_pb2.Violation]
    def __init__(self, is_consistent: _Optional[bool] = ..., violations: _Optional[_Iterable[_Union[_types_pb2.Violation, _Mapping]]] = ...) -> None: ...

class ExportRequest(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...

class TurtleChunk(_message.Message):
    __slots__ = ("data", "triples")
    DATA_FIELD_NUMBER: _ClassVar[int]
    TRIPLES_FIELD_NUMBER: _ClassVar[int]
    data: bytes
    triples: int
    def __init__(self, data: _Optional[bytes] = ..., triples: _Optional[int] = ...) -> None: ...

class GraphInfo(_message.Message):
    __slots__ = ("graph", "triples")
    GRAPH_FIELD_NUMBER: _ClassVar[int]
    TRIPLES_FIELD_NUMBER: _ClassVar[int]
    graph: str
    triples: int
    def __init__(self, graph: _Optional[str] = ..., triples: _Optional[int] = ...) -> None: ...

class GraphList(_message.Message):
    __slots__ = ("graphs",)
    GRAPHS_FIELD_NUMBER: _ClassVar[int]
    graphs: _containers.RepeatedCompositeFieldContainer[GraphInfo]
    def __init__(self, graphs: _Optional[_Iterable[_Union[GraphInfo, _Mapping]]] = ...) -> None: ...

class KBInfo(_message.Message):
    __slots__ = ("triples", "graphs", "data_dir")
    TRIPLES_FIELD_NUMBER: _ClassVar[int]
    GRAPHS_FIELD_NUMBER: _ClassVar[int]
    DATA_DIR_FIELD_NUMBER: _ClassVar[int]
    triples: int
    graphs: _containers.RepeatedCompositeFieldContainer[GraphInfo]
    data_dir: str
    def __init__(self, triples: _Optional[int] = ..., graphs: _Optional[_Iterable[_Union[GraphInfo, _Mapping]]] = ..., data_dir: _Optional[str] = ...) -> None: ...

class PlaceEvent(_message.Message):
    __slots__ = ("object", "place", "relation", "source", "agent", "confidence", "at", "label")
    OBJECT_FIELD_NUMBER: _ClassVar[int]
    PLACE_FIELD_NUMBER: _ClassVar[int]
    RELATION_FIELD_NUMBER: _ClassVar[int]
    SOURCE_FIELD_NUMBER: _ClassVar[int]
    AGENT_FIELD_NUMBER: _ClassVar[int]
    CONFIDENCE_FIELD_NUMBER: _ClassVar[int]
    AT_FIELD_NUMBER: _ClassVar[int]
    LABEL_FIELD_NUMBER: _ClassVar[int]
    object: str
    place: str
    relation: str
    source: str
    agent: str
    confidence: float
    at: float
    label: str
    def __init__(self, object: _Optional[str] = ..., place: _Optional[str] = ..., relation: _Optional[str] = ..., source: _Optional[str] = ..., agent: _Optional[str] = ..., confidence: _Optional[float] = ..., at: _Optional[float] = ..., label: _Optional[str] = ...) -> None: ...

class RememberRequest(_message.Message):
    __slots__ = ("events",)
    EVENTS_FIELD_NUMBER: _ClassVar[int]
    events: _containers.RepeatedCompositeFieldContainer[PlaceEvent]
    def __init__(self, events: _Optional[_Iterable[_Union[PlaceEvent, _Mapping]]] = ...) -> None: ...

class RememberResult(_message.Message):
    __slots__ = ("recorded",)
    RECORDED_FIELD_NUMBER: _ClassVar[int]
    recorded: int
    def __init__(self, recorded: _Optional[int] = ...) -> None: ...

class Placement(_message.Message):
    __slots__ = ("object", "relation", "place", "source", "agent", "confidence", "since", "until", "last_seen", "count", "label", "score")
    OBJECT_FIELD_NUMBER: _ClassVar[int]
    RELATION_FIELD_NUMBER: _ClassVar[int]
    PLACE_FIELD_NUMBER: _ClassVar[int]
    SOURCE_FIELD_NUMBER: _ClassVar[int]
    AGENT_FIELD_NUMBER: _ClassVar[int]
    CONFIDENCE_FIELD_NUMBER: _ClassVar[int]
    SINCE_FIELD_NUMBER: _ClassVar[int]
    UNTIL_FIELD_NUMBER: _ClassVar[int]
    LAST_SEEN_FIELD_NUMBER: _ClassVar[int]
    COUNT_FIELD_NUMBER: _ClassVar[int]
    LABEL_FIELD_NUMBER: _ClassVar[int]
    SCORE_FIELD_NUMBER: _ClassVar[int]
    object: _types_pb2.Entity
    relation: str
    place: _types_pb2.Entity
    source: str
    agent: str
    confidence: float
    since: float
    until: float
    last_seen: float
    count: int
    label: str
    score: float
    def __init__(self, object: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., relation: _Optional[str] = ..., place: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., source: _Optional[str] = ..., agent: _Optional[str] = ..., confidence: _Optional[float] = ..., since: _Optional[float] = ..., until: _Optional[float] = ..., last_seen: _Optional[float] = ..., count: _Optional[int] = ..., label: _Optional[str] = ..., score: _Optional[float] = ...) -> None: ...

class Placements(_message.Message):
    __slots__ = ("placements",)
    PLACEMENTS_FIELD_NUMBER: _ClassVar[int]
    placements: _containers.RepeatedCompositeFieldContainer[Placement]
    def __init__(self, placements: _Optional[_Iterable[_Union[Placement, _Mapping]]] = ...) -> None: ...

class WhereWasRequest(_message.Message):
    __slots__ = ("individual", "at")
    INDIVIDUAL_FIELD_NUMBER: _ClassVar[int]
    AT_FIELD_NUMBER: _ClassVar[int]
    individual: str
    at: float
    def __init__(self, individual: _Optional[str] = ..., at: _Optional[float] = ...) -> None: ...

class SeenAtRequest(_message.Message):
    __slots__ = ("individual", "since", "until")
    INDIVIDUAL_FIELD_NUMBER: _ClassVar[int]
    SINCE_FIELD_NUMBER: _ClassVar[int]
    UNTIL_FIELD_NUMBER: _ClassVar[int]
    individual: str
    since: float
    until: float
    def __init__(self, individual: _Optional[str] = ..., since: _Optional[float] = ..., until: _Optional[float] = ...) -> None: ...

class HistoryRequest(_message.Message):
    __slots__ = ("individual", "limit")
    INDIVIDUAL_FIELD_NUMBER: _ClassVar[int]
    LIMIT_FIELD_NUMBER: _ClassVar[int]
    individual: str
    limit: int
    def __init__(self, individual: _Optional[str] = ..., limit: _Optional[int] = ...) -> None: ...
