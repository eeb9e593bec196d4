"""gRPC method handlers built from a service's descriptor and a plain servicer object.

Written out rather than taken from the generated ``add_*Servicer_to_server`` for two
reasons a client can notice: a request that does not decode (bad bytes, invalid
UTF-8) is INVALID_ARGUMENT here instead of grpc's INTERNAL "Exception deserializing
request!", and every exception goes through one mapping to a status code
(``homekb.rpc.errors.status_for``), so no servicer method handles errors by itself.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

import grpc
from google.protobuf import message_factory
from google.protobuf.descriptor import ServiceDescriptor

from homekb.kb.answer_cache import ResponseMemo
from homekb.rpc.errors import Abort, end_call, invalid


@dataclass(frozen=True)
class Malformed:
    """What the deserializer hands on for bytes that are no valid request."""

    method: str
    error: str


@dataclass(frozen=True)
class Limits:
    """The sizes a client may send, each named in the error when it is exceeded."""

    max_message_bytes: int = 4 * 1024 * 1024
    max_name_chars: int = 1_000
    max_literal_chars: int = 100_000
    max_facts: int = 10_000
    max_command_chars: int = 1_000
    max_answer_chars: int = 1_000
    max_dialogs: int = 32
    answer_timeout_s: float = 300.0
    max_image_bytes: int = 4 * 1024 * 1024 - 64 * 1024  # a Learn image: the message limit less room
    max_learns: int = 4                                   # learns at once (each is CPU-heavy)


def checked_text(value: str, what: str, limit: int, *, required: bool = True) -> str:
    """``value`` stripped, or an INVALID_ARGUMENT that says which field and which limit."""
    text = value.strip()
    if required and not text:
        raise invalid(f"{what} is empty")
    if len(value) > limit:
        raise invalid(f"{what} is {len(value)} characters long; at most {limit} are accepted")
    if "\x00" in value:
        raise invalid(f"{what} contains a NUL character")
    check_plane(value, what)
    return text


def check_plane(value: str, what: str) -> None:
    """Refuse characters above U+FFFF (emoji and the like): the engine's JSON bridge hands
    them to Prolog as surrogate pairs, which its text predicates reject (an internal error
    otherwise). Reported for a fix in homekb.kb.engine; until then a clear INVALID_ARGUMENT."""
    for i, ch in enumerate(value):
        if ord(ch) > 0xFFFF:
            raise invalid(f"{what} has the character U+{ord(ch):X} at position {i + 1}: characters "
                          "above U+FFFF (such as emoji) are not supported yet")


def _deserializer(cls: type, method: str) -> Callable[[bytes], Any]:
    def deserialize(data: bytes) -> Any:
        try:
            return cls.FromString(data)
        except Exception as exc:  # DecodeError and friends: the client sent bad bytes
            return Malformed(method, str(exc) or type(exc).__name__)
    return deserialize


def _check(request: Any) -> None:
    if isinstance(request, Malformed):
        raise invalid(f"malformed {request.method} request: {request.error}")


def _unary(fn: Callable) -> Callable:
    def handler(request: Any, context: grpc.ServicerContext) -> Any:
        try:
            _check(request)
            return fn(request, context)
        except Exception as exc:
            end_call(context, exc)
    return handler


def _memoized(fn: Callable, method: str, memo: ResponseMemo) -> Callable:
    """A read-only unary method whose serialized answers are kept for the KB's generation."""
    def handler(request: Any, context: grpc.ServicerContext) -> Any:
        try:
            _check(request)
            key = request.SerializeToString(deterministic=True)
            answer, generation = memo.get(method, key)
            if answer is not None:
                return answer
            answer = fn(request, context).SerializeToString()
            memo.put(method, key, answer, generation)
            return answer
        except Exception as exc:
            end_call(context, exc)
    return handler


def _serializer(cls: type) -> Callable[[Any], bytes]:
    def serialize(message: Any) -> bytes:
        return message if isinstance(message, bytes) else cls.SerializeToString(message)
    return serialize


def _unary_stream(fn: Callable) -> Callable:
    def handler(request: Any, context: grpc.ServicerContext) -> Iterator[Any]:
        try:
            _check(request)
            yield from fn(request, context)
        except Exception as exc:
            end_call(context, exc)
    return handler


def _stream_stream(fn: Callable) -> Callable:
    def handler(requests: Iterator[Any], context: grpc.ServicerContext) -> Iterator[Any]:
        try:
            yield from fn(requests, context)
        except Exception as exc:
            end_call(context, exc)
    return handler


def generic_handler(service: ServiceDescriptor, servicer: object, *, memo: ResponseMemo | None = None,
                    read_only: frozenset[str] = frozenset()) -> grpc.GenericRpcHandler:
    """Handlers for every method of ``service``, each calling the servicer's method of the
    same name; a method the servicer lacks is an error here, not UNIMPLEMENTED later.
    With ``memo``, the unary methods named in ``read_only`` answer repeats from it."""
    handlers = {}
    for m in service.methods:
        fn = getattr(servicer, m.name, None)
        if fn is None:
            raise TypeError(f"{type(servicer).__name__} lacks {service.full_name}.{m.name}")
        req = message_factory.GetMessageClass(m.input_type)
        resp = message_factory.GetMessageClass(m.output_type)
        kw = dict(request_deserializer=_deserializer(req, m.name), response_serializer=_serializer(resp))
        if m.client_streaming and m.server_streaming:
            handlers[m.name] = grpc.stream_stream_rpc_method_handler(_stream_stream(fn), **kw)
        elif m.server_streaming:
            handlers[m.name] = grpc.unary_stream_rpc_method_handler(_unary_stream(fn), **kw)
        elif m.client_streaming:
            raise TypeError(f"{m.full_name}: client-streaming methods are not used by homekb")
        elif memo is not None and m.name in read_only:
            handlers[m.name] = grpc.unary_unary_rpc_method_handler(_memoized(fn, m.name, memo), **kw)
        else:
            handlers[m.name] = grpc.unary_unary_rpc_method_handler(_unary(fn), **kw)
    return grpc.method_handlers_generic_handler(service.full_name, handlers)


__all__ = ["Abort", "Limits", "Malformed", "check_plane", "checked_text", "generic_handler"]
