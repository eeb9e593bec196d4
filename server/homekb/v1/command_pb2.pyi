from google.protobuf import empty_pb2 as _empty_pb2
from homekb.v1 import knowledge_pb2 as _knowledge_pb2
from homekb.v1 import types_pb2 as _types_pb2
from google.protobuf.internal import containers as _containers
from google.protobuf.internal import enum_type_wrapper as _enum_type_wrapper
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class Policy(int, metaclass=_enum_type_wrapper.EnumTypeWrapper):
    __slots__ = ()
    POLICY_UNSPECIFIED: _ClassVar[Policy]
    POLICY_BEST: _ClassVar[Policy]
    POLICY_FIXED: _ClassVar[Policy]
POLICY_UNSPECIFIED: Policy
POLICY_BEST: Policy
POLICY_FIXED: Policy

class Say(_message.Message):
    __slots__ = ("text", "policy", "plan_acts", "listen", "speak")
    TEXT_FIELD_NUMBER: _ClassVar[int]
    POLICY_FIELD_NUMBER: _ClassVar[int]
    PLAN_ACTS_FIELD_NUMBER: _ClassVar[int]
    LISTEN_FIELD_NUMBER: _ClassVar[int]
    SPEAK_FIELD_NUMBER: _ClassVar[int]
    text: str
    policy: Policy
    plan_acts: bool
    listen: bool
    speak: bool
    def __init__(self, text: _Optional[str] = ..., policy: _Optional[_Union[Policy, str]] = ..., plan_acts: _Optional[bool] = ..., listen: _Optional[bool] = ..., speak: _Optional[bool] = ...) -> None: ...

class Audio(_message.Message):
    __slots__ = ("pcm", "end")
    PCM_FIELD_NUMBER: _ClassVar[int]
    END_FIELD_NUMBER: _ClassVar[int]
    pcm: bytes
    end: bool
    def __init__(self, pcm: _Optional[bytes] = ..., end: _Optional[bool] = ...) -> None: ...

class Answer(_message.Message):
    __slots__ = ("text",)
    TEXT_FIELD_NUMBER: _ClassVar[int]
    text: str
    def __init__(self, text: _Optional[str] = ...) -> None: ...

class ClientTurn(_message.Message):
    __slots__ = ("say", "answer", "audio")
    SAY_FIELD_NUMBER: _ClassVar[int]
    ANSWER_FIELD_NUMBER: _ClassVar[int]
    AUDIO_FIELD_NUMBER: _ClassVar[int]
    say: Say
    answer: Answer
    audio: Audio
    def __init__(self, say: _Optional[_Union[Say, _Mapping]] = ..., answer: _Optional[_Union[Answer, _Mapping]] = ..., audio: _Optional[_Union[Audio, _Mapping]] = ...) -> None: ...

class Question(_message.Message):
    __slots__ = ("label", "text", "expects", "options", "about")
    LABEL_FIELD_NUMBER: _ClassVar[int]
    TEXT_FIELD_NUMBER: _ClassVar[int]
    EXPECTS_FIELD_NUMBER: _ClassVar[int]
    OPTIONS_FIELD_NUMBER: _ClassVar[int]
    ABOUT_FIELD_NUMBER: _ClassVar[int]
    label: str
    text: str
    expects: str
    options: _containers.RepeatedScalarFieldContainer[str]
    about: str
    def __init__(self, label: _Optional[str] = ..., text: _Optional[str] = ..., expects: _Optional[str] = ..., options: _Optional[_Iterable[str]] = ..., about: _Optional[str] = ...) -> None: ...

class Subtask(_message.Message):
    __slots__ = ("action", "target", "object", "x", "y", "room", "description", "fallback")
    ACTION_FIELD_NUMBER: _ClassVar[int]
    TARGET_FIELD_NUMBER: _ClassVar[int]
    OBJECT_FIELD_NUMBER: _ClassVar[int]
    X_FIELD_NUMBER: _ClassVar[int]
    Y_FIELD_NUMBER: _ClassVar[int]
    ROOM_FIELD_NUMBER: _ClassVar[int]
    DESCRIPTION_FIELD_NUMBER: _ClassVar[int]
    FALLBACK_FIELD_NUMBER: _ClassVar[int]
    action: str
    target: _types_pb2.Entity
    object: _types_pb2.Entity
    x: float
    y: float
    room: _types_pb2.Entity
    description: str
    fallback: _containers.RepeatedCompositeFieldContainer[_types_pb2.Entity]
    def __init__(self, action: _Optional[str] = ..., target: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., object: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., x: _Optional[float] = ..., y: _Optional[float] = ..., room: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., description: _Optional[str] = ..., fallback: _Optional[_Iterable[_Union[_types_pb2.Entity, _Mapping]]] = ...) -> None: ...

class Plan(_message.Message):
    __slots__ = ("subtasks",)
    SUBTASKS_FIELD_NUMBER: _ClassVar[int]
    subtasks: _containers.RepeatedCompositeFieldContainer[Subtask]
    def __init__(self, subtasks: _Optional[_Iterable[_Union[Subtask, _Mapping]]] = ...) -> None: ...

class ExecutionProgress(_message.Message):
    __slots__ = ("subtask", "state", "detail")
    SUBTASK_FIELD_NUMBER: _ClassVar[int]
    STATE_FIELD_NUMBER: _ClassVar[int]
    DETAIL_FIELD_NUMBER: _ClassVar[int]
    subtask: int
    state: str
    detail: str
    def __init__(self, subtask: _Optional[int] = ..., state: _Optional[str] = ..., detail: _Optional[str] = ...) -> None: ...

class Keyword(_message.Message):
    __slots__ = ("said", "words", "kind", "role", "grounded", "candidates", "definite")
    SAID_FIELD_NUMBER: _ClassVar[int]
    WORDS_FIELD_NUMBER: _ClassVar[int]
    KIND_FIELD_NUMBER: _ClassVar[int]
    ROLE_FIELD_NUMBER: _ClassVar[int]
    GROUNDED_FIELD_NUMBER: _ClassVar[int]
    CANDIDATES_FIELD_NUMBER: _ClassVar[int]
    DEFINITE_FIELD_NUMBER: _ClassVar[int]
    said: str
    words: str
    kind: str
    role: str
    grounded: _types_pb2.Entity
    candidates: _containers.RepeatedCompositeFieldContainer[_types_pb2.Entity]
    definite: bool
    def __init__(self, said: _Optional[str] = ..., words: _Optional[str] = ..., kind: _Optional[str] = ..., role: _Optional[str] = ..., grounded: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., candidates: _Optional[_Iterable[_Union[_types_pb2.Entity, _Mapping]]] = ..., definite: _Optional[bool] = ...) -> None: ...

class Goal(_message.Message):
    __slots__ = ("action", "verb", "text", "object", "source", "destination", "pronoun")
    ACTION_FIELD_NUMBER: _ClassVar[int]
    VERB_FIELD_NUMBER: _ClassVar[int]
    TEXT_FIELD_NUMBER: _ClassVar[int]
    OBJECT_FIELD_NUMBER: _ClassVar[int]
    SOURCE_FIELD_NUMBER: _ClassVar[int]
    DESTINATION_FIELD_NUMBER: _ClassVar[int]
    PRONOUN_FIELD_NUMBER: _ClassVar[int]
    action: str
    verb: str
    text: str
    object: Keyword
    source: Keyword
    destination: Keyword
    pronoun: bool
    def __init__(self, action: _Optional[str] = ..., verb: _Optional[str] = ..., text: _Optional[str] = ..., object: _Optional[_Union[Keyword, _Mapping]] = ..., source: _Optional[_Union[Keyword, _Mapping]] = ..., destination: _Optional[_Union[Keyword, _Mapping]] = ..., pronoun: _Optional[bool] = ...) -> None: ...

class Choice(_message.Message):
    __slots__ = ("action", "object", "place", "room", "destination")
    ACTION_FIELD_NUMBER: _ClassVar[int]
    OBJECT_FIELD_NUMBER: _ClassVar[int]
    PLACE_FIELD_NUMBER: _ClassVar[int]
    ROOM_FIELD_NUMBER: _ClassVar[int]
    DESTINATION_FIELD_NUMBER: _ClassVar[int]
    action: str
    object: str
    place: str
    room: str
    destination: str
    def __init__(self, action: _Optional[str] = ..., object: _Optional[str] = ..., place: _Optional[str] = ..., room: _Optional[str] = ..., destination: _Optional[str] = ...) -> None: ...

class Step(_message.Message):
    __slots__ = ("kind", "description")
    KIND_FIELD_NUMBER: _ClassVar[int]
    DESCRIPTION_FIELD_NUMBER: _ClassVar[int]
    kind: str
    description: str
    def __init__(self, kind: _Optional[str] = ..., description: _Optional[str] = ...) -> None: ...

class Exchange(_message.Message):
    __slots__ = ("label", "question", "answer")
    LABEL_FIELD_NUMBER: _ClassVar[int]
    QUESTION_FIELD_NUMBER: _ClassVar[int]
    ANSWER_FIELD_NUMBER: _ClassVar[int]
    label: str
    question: str
    answer: str
    def __init__(self, label: _Optional[str] = ..., question: _Optional[str] = ..., answer: _Optional[str] = ...) -> None: ...

class StepCounts(_message.Message):
    __slots__ = ("ask", "check", "infer", "act")
    ASK_FIELD_NUMBER: _ClassVar[int]
    CHECK_FIELD_NUMBER: _ClassVar[int]
    INFER_FIELD_NUMBER: _ClassVar[int]
    ACT_FIELD_NUMBER: _ClassVar[int]
    ask: int
    check: int
    infer: int
    act: int
    def __init__(self, ask: _Optional[int] = ..., check: _Optional[int] = ..., infer: _Optional[int] = ..., act: _Optional[int] = ...) -> None: ...

class Result(_message.Message):
    __slots__ = ("command", "ok", "message", "goals", "chosen", "steps", "transcript", "counts", "kind", "answer", "memory")
    COMMAND_FIELD_NUMBER: _ClassVar[int]
    OK_FIELD_NUMBER: _ClassVar[int]
    MESSAGE_FIELD_NUMBER: _ClassVar[int]
    GOALS_FIELD_NUMBER: _ClassVar[int]
    CHOSEN_FIELD_NUMBER: _ClassVar[int]
    STEPS_FIELD_NUMBER: _ClassVar[int]
    TRANSCRIPT_FIELD_NUMBER: _ClassVar[int]
    COUNTS_FIELD_NUMBER: _ClassVar[int]
    KIND_FIELD_NUMBER: _ClassVar[int]
    ANSWER_FIELD_NUMBER: _ClassVar[int]
    MEMORY_FIELD_NUMBER: _ClassVar[int]
    command: str
    ok: bool
    message: str
    goals: _containers.RepeatedCompositeFieldContainer[Goal]
    chosen: _containers.RepeatedCompositeFieldContainer[Choice]
    steps: _containers.RepeatedCompositeFieldContainer[Step]
    transcript: _containers.RepeatedCompositeFieldContainer[Exchange]
    counts: StepCounts
    kind: str
    answer: HomeAnswer
    memory: MemoryAnswer
    def __init__(self, command: _Optional[str] = ..., ok: _Optional[bool] = ..., message: _Optional[str] = ..., goals: _Optional[_Iterable[_Union[Goal, _Mapping]]] = ..., chosen: _Optional[_Iterable[_Union[Choice, _Mapping]]] = ..., steps: _Optional[_Iterable[_Union[Step, _Mapping]]] = ..., transcript: _Optional[_Iterable[_Union[Exchange, _Mapping]]] = ..., counts: _Optional[_Union[StepCounts, _Mapping]] = ..., kind: _Optional[str] = ..., answer: _Optional[_Union[HomeAnswer, _Mapping]] = ..., memory: _Optional[_Union[MemoryAnswer, _Mapping]] = ...) -> None: ...

class MemoryAnswer(_message.Message):
    __slots__ = ("kind", "text", "about", "place", "at", "placements")
    KIND_FIELD_NUMBER: _ClassVar[int]
    TEXT_FIELD_NUMBER: _ClassVar[int]
    ABOUT_FIELD_NUMBER: _ClassVar[int]
    PLACE_FIELD_NUMBER: _ClassVar[int]
    AT_FIELD_NUMBER: _ClassVar[int]
    PLACEMENTS_FIELD_NUMBER: _ClassVar[int]
    kind: str
    text: str
    about: _types_pb2.Entity
    place: _types_pb2.Entity
    at: float
    placements: _containers.RepeatedCompositeFieldContainer[_knowledge_pb2.Placement]
    def __init__(self, kind: _Optional[str] = ..., text: _Optional[str] = ..., about: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., place: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., at: _Optional[float] = ..., placements: _Optional[_Iterable[_Union[_knowledge_pb2.Placement, _Mapping]]] = ...) -> None: ...

class HomeAnswer(_message.Message):
    __slots__ = ("kind", "subject", "text", "items", "subject_entity", "place", "count")
    KIND_FIELD_NUMBER: _ClassVar[int]
    SUBJECT_FIELD_NUMBER: _ClassVar[int]
    TEXT_FIELD_NUMBER: _ClassVar[int]
    ITEMS_FIELD_NUMBER: _ClassVar[int]
    SUBJECT_ENTITY_FIELD_NUMBER: _ClassVar[int]
    PLACE_FIELD_NUMBER: _ClassVar[int]
    COUNT_FIELD_NUMBER: _ClassVar[int]
    kind: str
    subject: str
    text: str
    items: _containers.RepeatedCompositeFieldContainer[AnswerItem]
    subject_entity: _types_pb2.Entity
    place: _types_pb2.Entity
    count: int
    def __init__(self, kind: _Optional[str] = ..., subject: _Optional[str] = ..., text: _Optional[str] = ..., items: _Optional[_Iterable[_Union[AnswerItem, _Mapping]]] = ..., subject_entity: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., place: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., count: _Optional[int] = ...) -> None: ...

class AnswerItem(_message.Message):
    __slots__ = ("entity", "place", "room", "relation", "status", "count", "because", "classes", "gloss")
    ENTITY_FIELD_NUMBER: _ClassVar[int]
    PLACE_FIELD_NUMBER: _ClassVar[int]
    ROOM_FIELD_NUMBER: _ClassVar[int]
    RELATION_FIELD_NUMBER: _ClassVar[int]
    STATUS_FIELD_NUMBER: _ClassVar[int]
    COUNT_FIELD_NUMBER: _ClassVar[int]
    BECAUSE_FIELD_NUMBER: _ClassVar[int]
    CLASSES_FIELD_NUMBER: _ClassVar[int]
    GLOSS_FIELD_NUMBER: _ClassVar[int]
    entity: _types_pb2.Entity
    place: _types_pb2.Entity
    room: _types_pb2.Entity
    relation: str
    status: str
    count: int
    because: str
    classes: _containers.RepeatedCompositeFieldContainer[_types_pb2.Entity]
    gloss: str
    def __init__(self, entity: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., place: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., room: _Optional[_Union[_types_pb2.Entity, _Mapping]] = ..., relation: _Optional[str] = ..., status: _Optional[str] = ..., count: _Optional[int] = ..., because: _Optional[str] = ..., classes: _Optional[_Iterable[_Union[_types_pb2.Entity, _Mapping]]] = ..., gloss: _Optional[str] = ...) -> None: ...

class Heard(_message.Message):
    __slots__ = ("text", "confidence", "source", "grammar")
    TEXT_FIELD_NUMBER: _ClassVar[int]
    CONFIDENCE_FIELD_NUMBER: _ClassVar[int]
    SOURCE_FIELD_NUMBER: _ClassVar[int]
    GRAMMAR_FIELD_NUMBER: _ClassVar[int]
    text: str
    confidence: float
    source: str
    grammar: str
    def __init__(self, text: _Optional[str] = ..., confidence: _Optional[float] = ..., source: _Optional[str] = ..., grammar: _Optional[str] = ...) -> None: ...

class Speech(_message.Message):
    __slots__ = ("text", "wav")
    TEXT_FIELD_NUMBER: _ClassVar[int]
    WAV_FIELD_NUMBER: _ClassVar[int]
    text: str
    wav: bytes
    def __init__(self, text: _Optional[str] = ..., wav: _Optional[bytes] = ...) -> None: ...

class RobotTurn(_message.Message):
    __slots__ = ("question", "plan", "progress", "result", "heard", "speech")
    QUESTION_FIELD_NUMBER: _ClassVar[int]
    PLAN_FIELD_NUMBER: _ClassVar[int]
    PROGRESS_FIELD_NUMBER: _ClassVar[int]
    RESULT_FIELD_NUMBER: _ClassVar[int]
    HEARD_FIELD_NUMBER: _ClassVar[int]
    SPEECH_FIELD_NUMBER: _ClassVar[int]
    question: Question
    plan: Plan
    progress: ExecutionProgress
    result: Result
    heard: Heard
    speech: Speech
    def __init__(self, question: _Optional[_Union[Question, _Mapping]] = ..., plan: _Optional[_Union[Plan, _Mapping]] = ..., progress: _Optional[_Union[ExecutionProgress, _Mapping]] = ..., result: _Optional[_Union[Result, _Mapping]] = ..., heard: _Optional[_Union[Heard, _Mapping]] = ..., speech: _Optional[_Union[Speech, _Mapping]] = ...) -> None: ...

class ParseRequest(_message.Message):
    __slots__ = ("text",)
    TEXT_FIELD_NUMBER: _ClassVar[int]
    text: str
    def __init__(self, text: _Optional[str] = ...) -> None: ...

class ParseResult(_message.Message):
    __slots__ = ("goals",)
    GOALS_FIELD_NUMBER: _ClassVar[int]
    goals: _containers.RepeatedCompositeFieldContainer[Goal]
    def __init__(self, goals: _Optional[_Iterable[_Union[Goal, _Mapping]]] = ...) -> None: ...

class CommandStatus(_message.Message):
    __slots__ = ("active_dialogs", "max_dialogs")
    ACTIVE_DIALOGS_FIELD_NUMBER: _ClassVar[int]
    MAX_DIALOGS_FIELD_NUMBER: _ClassVar[int]
    active_dialogs: int
    max_dialogs: int
    def __init__(self, active_dialogs: _Optional[int] = ..., max_dialogs: _Optional[int] = ...) -> None: ...
