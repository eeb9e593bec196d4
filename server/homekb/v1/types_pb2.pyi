from google.protobuf.internal import containers as _containers
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class Entity(_message.Message):
    __slots__ = ("iri", "name", "label")
    IRI_FIELD_NUMBER: _ClassVar[int]
    NAME_FIELD_NUMBER: _ClassVar[int]
    LABEL_FIELD_NUMBER: _ClassVar[int]
    iri: str
    name: str
    label: str
    def __init__(self, iri: _Optional[str] = ..., name: _Optional[str] = ..., label: _Optional[str] = ...) -> None: ...

class Literal(_message.Message):
    __slots__ = ("value", "datatype", "lang")
    VALUE_FIELD_NUMBER: _ClassVar[int]
    DATATYPE_FIELD_NUMBER: _ClassVar[int]
    LANG_FIELD_NUMBER: _ClassVar[int]
    value: str
    datatype: str
    lang: str
    def __init__(self, value: _Optional[str] = ..., datatype: _Optional[str] = ..., lang: _Optional[str] = ...) -> None: ...

class Value(_message.Message):
    __slots__ = ("entity", "literal")
    ENTITY_FIELD_NUMBER: _ClassVar[int]
    LITERAL_FIELD_NUMBER: _ClassVar[int]
    entity: Entity
    literal: Literal
    def __init__(self, entity: _Optional[_Union[Entity, _Mapping]] = ..., literal: _Optional[_Union[Literal, _Mapping]] = ...) -> None: ...

class Triple(_message.Message):
    __slots__ = ("subject", "predicate", "iri", "literal")
    SUBJECT_FIELD_NUMBER: _ClassVar[int]
    PREDICATE_FIELD_NUMBER: _ClassVar[int]
    IRI_FIELD_NUMBER: _ClassVar[int]
    LITERAL_FIELD_NUMBER: _ClassVar[int]
    subject: str
    predicate: str
    iri: str
    literal: Literal
    def __init__(self, subject: _Optional[str] = ..., predicate: _Optional[str] = ..., iri: _Optional[str] = ..., literal: _Optional[_Union[Literal, _Mapping]] = ...) -> None: ...

class Violation(_message.Message):
    __slots__ = ("rule", "message", "triples")
    RULE_FIELD_NUMBER: _ClassVar[int]
    MESSAGE_FIELD_NUMBER: _ClassVar[int]
    TRIPLES_FIELD_NUMBER: _ClassVar[int]
    rule: str
    message: str
    triples: _containers.RepeatedCompositeFieldContainer[Triple]
    def __init__(self, rule: _Optional[str] = ..., message: _Optional[str] = ..., triples: _Optional[_Iterable[_Union[Triple, _Mapping]]] = ...) -> None: ...
