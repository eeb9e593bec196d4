from homekb.v1 import command_pb2 as _command_pb2
from homekb.v1 import types_pb2 as _types_pb2
from google.protobuf.internal import containers as _containers
from google.protobuf.internal import enum_type_wrapper as _enum_type_wrapper
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class AskPolicy(int, metaclass=_enum_type_wrapper.EnumTypeWrapper):
    __slots__ = ()
    ASK_UNSPECIFIED: _ClassVar[AskPolicy]
    ASK_CLOSE: _ClassVar[AskPolicy]
    ASK_ALWAYS: _ClassVar[AskPolicy]
    ASK_NEVER: _ClassVar[AskPolicy]
ASK_UNSPECIFIED: AskPolicy
ASK_CLOSE: AskPolicy
ASK_ALWAYS: AskPolicy
ASK_NEVER: AskPolicy

class Teach(_message.Message):
    __slots__ = ("name", "image", "where", "image_name", "images_per_query", "ask", "web")
    NAME_FIELD_NUMBER: _ClassVar[int]
    IMAGE_FIELD_NUMBER: _ClassVar[int]
    WHERE_FIELD_NUMBER: _ClassVar[int]
    IMAGE_NAME_FIELD_NUMBER: _ClassVar[int]
    IMAGES_PER_QUERY_FIELD_NUMBER: _ClassVar[int]
    ASK_FIELD_NUMBER: _ClassVar[int]
    WEB_FIELD_NUMBER: _ClassVar[int]
    name: str
    image: bytes
    where: str
    image_name: str
    images_per_query: int
    ask: AskPolicy
    web: str
    def __init__(self, name: _Optional[str] = ..., image: _Optional[bytes] = ..., where: _Optional[str] = ..., image_name: _Optional[str] = ..., images_per_query: _Optional[int] = ..., ask: _Optional[_Union[AskPolicy, str]] = ..., web: _Optional[str] = ...) -> None: ...

class LearnTurn(_message.Message):
    __slots__ = ("teach", "answer")
    TEACH_FIELD_NUMBER: _ClassVar[int]
    ANSWER_FIELD_NUMBER: _ClassVar[int]
    teach: Teach
    answer: _command_pb2.Answer
    def __init__(self, teach: _Optional[_Union[Teach, _Mapping]] = ..., answer: _Optional[_Union[_command_pb2.Answer, _Mapping]] = ...) -> None: ...

class LearnProgress(_message.Message):
    __slots__ = ("stage", "done", "total", "message")
    STAGE_FIELD_NUMBER: _ClassVar[int]
    DONE_FIELD_NUMBER: _ClassVar[int]
    TOTAL_FIELD_NUMBER: _ClassVar[int]
    MESSAGE_FIELD_NUMBER: _ClassVar[int]
    stage: str
    done: int
    total: int
    message: str
    def __init__(self, stage: _Optional[str] = ..., done: _Optional[int] = ..., total: _Optional[int] = ..., message: _Optional[str] = ...) -> None: ...

class Hypernym(_message.Message):
    __slots__ = ("synset", "name", "lemmas")
    SYNSET_FIELD_NUMBER: _ClassVar[int]
    NAME_FIELD_NUMBER: _ClassVar[int]
    LEMMAS_FIELD_NUMBER: _ClassVar[int]
    synset: str
    name: str
    lemmas: _containers.RepeatedScalarFieldContainer[str]
    def __init__(self, synset: _Optional[str] = ..., name: _Optional[str] = ..., lemmas: _Optional[_Iterable[str]] = ...) -> None: ...

class SenseScore(_message.Message):
    __slots__ = ("number", "synset", "lemmas", "gloss", "chain", "score", "images")
    NUMBER_FIELD_NUMBER: _ClassVar[int]
    SYNSET_FIELD_NUMBER: _ClassVar[int]
    LEMMAS_FIELD_NUMBER: _ClassVar[int]
    GLOSS_FIELD_NUMBER: _ClassVar[int]
    CHAIN_FIELD_NUMBER: _ClassVar[int]
    SCORE_FIELD_NUMBER: _ClassVar[int]
    IMAGES_FIELD_NUMBER: _ClassVar[int]
    number: int
    synset: str
    lemmas: _containers.RepeatedScalarFieldContainer[str]
    gloss: str
    chain: _containers.RepeatedCompositeFieldContainer[Hypernym]
    score: float
    images: int
    def __init__(self, number: _Optional[int] = ..., synset: _Optional[str] = ..., lemmas: _Optional[_Iterable[str]] = ..., gloss: _Optional[str] = ..., chain: _Optional[_Iterable[_Union[Hypernym, _Mapping]]] = ..., score: _Optional[float] = ..., images: _Optional[int] = ...) -> None: ...

class Senses(_message.Message):
    __slots__ = ("word", "ranked", "case", "margin", "threshold", "backbone", "images_per_query", "queries", "images_found", "features_computed", "features_cached")
    WORD_FIELD_NUMBER: _ClassVar[int]
    RANKED_FIELD_NUMBER: _ClassVar[int]
    CASE_FIELD_NUMBER: _ClassVar[int]
    MARGIN_FIELD_NUMBER: _ClassVar[int]
    THRESHOLD_FIELD_NUMBER: _ClassVar[int]
    BACKBONE_FIELD_NUMBER: _ClassVar[int]
    IMAGES_PER_QUERY_FIELD_NUMBER: _ClassVar[int]
    QUERIES_FIELD_NUMBER: _ClassVar[int]
    IMAGES_FOUND_FIELD_NUMBER: _ClassVar[int]
    FEATURES_COMPUTED_FIELD_NUMBER: _ClassVar[int]
    FEATURES_CACHED_FIELD_NUMBER: _ClassVar[int]
    word: str
    ranked: _containers.RepeatedCompositeFieldContainer[SenseScore]
    case: str
    margin: float
    threshold: float
    backbone: str
    images_per_query: int
    queries: int
    images_found: int
    features_computed: int
    features_cached: int
    def __init__(self, word: _Optional[str] = ..., ranked: _Optional[_Iterable[_Union[SenseScore, _Mapping]]] = ..., case: _Optional[str] = ..., margin: _Optional[float] = ..., threshold: _Optional[float] = ..., backbone: _Optional[str] = ..., images_per_query: _Optional[int] = ..., queries: _Optional[int] = ..., images_found: _Optional[int] = ..., features_computed: _Optional[int] = ..., features_cached: _Optional[int] = ...) -> None: ...

class NewClass(_message.Message):
    __slots__ = ("entity", "synset", "gloss", "parent", "alt_labels")
    ENTITY_FIELD_NUMBER: _ClassVar[int]
    SYNSET_FIELD_NUMBER: _ClassVar[int]
    GLOSS_FIELD_NUMBER: _ClassVar[int]
    PARENT_FIELD_NUMBER: _ClassVar[int]
    ALT_LABELS_FIELD_NUMBER: _ClassVar[int]
    entity: _types_pb2.Entity
    synset: str
    gloss: str
    parent: str
    alt_labels: _containers.RepeatedScalarFieldContainer[str]
    def __init__(self, entity: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., synset: _Optional[str] = ..., gloss: _Optional[str] = ..., parent: _Optional[str] = ..., alt_labels: _Optional[_Iterable[str]] = ...) -> None: ...

class OntologyUpdate(_message.Message):
    __slots__ = ("classes_created", "word_class", "attached_to", "instance", "graspable", "location_property", "place", "where", "triples_asserted")
    CLASSES_CREATED_FIELD_NUMBER: _ClassVar[int]
    WORD_CLASS_FIELD_NUMBER: _ClassVar[int]
    ATTACHED_TO_FIELD_NUMBER: _ClassVar[int]
    INSTANCE_FIELD_NUMBER: _ClassVar[int]
    GRASPABLE_FIELD_NUMBER: _ClassVar[int]
    LOCATION_PROPERTY_FIELD_NUMBER: _ClassVar[int]
    PLACE_FIELD_NUMBER: _ClassVar[int]
    WHERE_FIELD_NUMBER: _ClassVar[int]
    TRIPLES_ASSERTED_FIELD_NUMBER: _ClassVar[int]
    classes_created: _containers.RepeatedCompositeFieldContainer[NewClass]
    word_class: _types_pb2.Entity
    attached_to: _types_pb2.Entity
    instance: _types_pb2.Entity
    graspable: bool
    location_property: str
    place: _types_pb2.Entity
    where: str
    triples_asserted: int
    def __init__(self, classes_created: _Optional[_Iterable[_Union[NewClass, _Mapping]]] = ..., word_class: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., attached_to: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., instance: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., graspable: _Optional[bool] = ..., location_property: _Optional[str] = ..., place: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., where: _Optional[str] = ..., triples_asserted: _Optional[int] = ...) -> None: ...

class Learned(_message.Message):
    __slots__ = ("word", "sense", "decided_by", "dialog", "note", "update", "message")
    WORD_FIELD_NUMBER: _ClassVar[int]
    SENSE_FIELD_NUMBER: _ClassVar[int]
    DECIDED_BY_FIELD_NUMBER: _ClassVar[int]
    DIALOG_FIELD_NUMBER: _ClassVar[int]
    NOTE_FIELD_NUMBER: _ClassVar[int]
    UPDATE_FIELD_NUMBER: _ClassVar[int]
    MESSAGE_FIELD_NUMBER: _ClassVar[int]
    word: str
    sense: str
    decided_by: str
    dialog: _containers.RepeatedCompositeFieldContainer[_command_pb2.Exchange]
    note: str
    update: OntologyUpdate
    message: str
    def __init__(self, word: _Optional[str] = ..., sense: _Optional[str] = ..., decided_by: _Optional[str] = ..., dialog: _Optional[_Iterable[_Union[_command_pb2.Exchange, _Mapping]]] = ..., note: _Optional[str] = ..., update: _Optional[_Union[OntologyUpdate, _Mapping]] = ..., message: _Optional[str] = ...) -> None: ...

class LearnEvent(_message.Message):
    __slots__ = ("progress", "senses", "question", "learned")
    PROGRESS_FIELD_NUMBER: _ClassVar[int]
    SENSES_FIELD_NUMBER: _ClassVar[int]
    QUESTION_FIELD_NUMBER: _ClassVar[int]
    LEARNED_FIELD_NUMBER: _ClassVar[int]
    progress: LearnProgress
    senses: Senses
    question: _command_pb2.Question
    learned: Learned
    def __init__(self, progress: _Optional[_Union[LearnProgress, _Mapping]] = ..., senses: _Optional[_Union[Senses, _Mapping]] = ..., question: _Optional[_Union[_command_pb2.Question, _Mapping]] = ..., learned: _Optional[_Union[Learned, _Mapping]] = ...) -> None: ...
