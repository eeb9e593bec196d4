"""homekb's errors as gRPC status codes, and back.

A client must be able to tell "no such name" (NOT_FOUND) from "bad query"
(INVALID_ARGUMENT, with the column) from "that would make the KB inconsistent"
(FAILED_PRECONDITION), and nothing a client sends may come back INTERNAL. The
homekb error code also travels in trailing metadata (``homekb-error``), and a DL
syntax error's position in ``homekb-error-details-bin`` (JSON), so the Python
client raises the very exception the local facade would have raised.
"""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass

import grpc

from homekb.api import errors
from homekb.api.errors import DLSyntaxError

ERROR_KEY = "homekb-error"
DETAILS_KEY = "homekb-error-details-bin"

log = logging.getLogger("homekb.service")

_CODES = {
    "not_found": grpc.StatusCode.NOT_FOUND,
    "ambiguous": grpc.StatusCode.INVALID_ARGUMENT,
    "invalid_argument": grpc.StatusCode.INVALID_ARGUMENT,
    "failed_precondition": grpc.StatusCode.FAILED_PRECONDITION,
    "unavailable": grpc.StatusCode.UNAVAILABLE,
    "resource_exhausted": grpc.StatusCode.RESOURCE_EXHAUSTED,
}

#: errors a client raises as their very class, not only by status code: ``homekb-error``
#: carries the name (an Ambiguous is INVALID_ARGUMENT, as a bad query is)
_BY_KIND: dict[str, type[errors.KBError]] = {
    "ambiguous": errors.Ambiguous,
    "place_not_understood": errors.PlaceNotUnderstood,
    "unavailable": errors.Unavailable,
    "resource_exhausted": errors.ResourceExhausted,
}


def _kind(exc: errors.KBError) -> str:
    return next((kind for kind, cls in _BY_KIND.items() if isinstance(exc, cls)), exc.code)


@dataclass(frozen=True)
class RpcStatus:
    """A status to end a call with: code, message, trailing metadata."""

    code: grpc.StatusCode
    message: str
    metadata: tuple[tuple[str, str | bytes], ...] = ()


class Abort(Exception):
    """Raised inside a servicer to end the call with ``status`` (a client's mistake)."""

    def __init__(self, code: grpc.StatusCode, message: str, kind: str | None = None):
        super().__init__(message)
        self.status = RpcStatus(code, message, ((ERROR_KEY, kind or code.name.lower()),))


def invalid(message: str) -> Abort:
    return Abort(grpc.StatusCode.INVALID_ARGUMENT, message, "invalid_argument")


def status_for(exc: BaseException) -> RpcStatus:
    """The status for an exception raised while serving a call."""
    if isinstance(exc, Abort):
        return exc.status
    if isinstance(exc, DLSyntaxError):
        details = json.dumps({"reason": exc.reason, "line": exc.line, "column": exc.column,
                              "expected": exc.expected, "found": exc.found,
                              "show_query": exc._show_query}).encode()
        return RpcStatus(grpc.StatusCode.INVALID_ARGUMENT, str(exc),
                         ((ERROR_KEY, "dl_syntax"), (DETAILS_KEY, details)))
    if isinstance(exc, errors.KBError) and exc.code in _CODES:
        return RpcStatus(_CODES[exc.code], str(exc), ((ERROR_KEY, _kind(exc)),))
    log.error("internal error while serving a call", exc_info=exc)
    return RpcStatus(grpc.StatusCode.INTERNAL,
                     f"internal error in the homekb server (a bug, please report): "
                     f"{type(exc).__name__}: {exc}", ((ERROR_KEY, "internal"),))


def end_call(context: grpc.ServicerContext, exc: BaseException):
    """End the call with the status for ``exc`` (raises, as ``context.abort`` does)."""
    status = status_for(exc)
    context.set_trailing_metadata(status.metadata)
    context.abort(status.code, status.message)


# ---------------------------------------------------------------- client side


class ServiceError(errors.KBError):
    """A call to the homekb server that failed for a reason other than the KB's own errors:
    the server is unreachable or shutting down, a deadline passed, a limit was hit, the
    token was refused. ``status`` is the gRPC status code."""

    def __init__(self, status: grpc.StatusCode, message: str):
        super().__init__(message)
        self.status = status
        self.code = status.name.lower()


def error_from_rpc(err: grpc.RpcError, *, query: str | None = None) -> Exception:
    """The exception a local call would have raised, for a failed call."""
    code = err.code() if hasattr(err, "code") else grpc.StatusCode.UNKNOWN
    message = (err.details() if hasattr(err, "details") else None) or str(err)
    meta = dict(err.trailing_metadata() or ()) if hasattr(err, "trailing_metadata") else {}
    kind = meta.get(ERROR_KEY)
    if kind == "dl_syntax" and DETAILS_KEY in meta and query is not None:
        try:
            d = json.loads(meta[DETAILS_KEY])
            return DLSyntaxError(d["reason"], text=query, line=d["line"], column=d["column"],
                                 expected=d["expected"], found=d["found"],
                                 show_query=d["show_query"])
        except (ValueError, KeyError, TypeError):
            pass
    if kind in _BY_KIND:
        return _BY_KIND[kind](message)
    if code == grpc.StatusCode.NOT_FOUND:
        return errors.NotFound(message)
    if code == grpc.StatusCode.INVALID_ARGUMENT:
        return errors.InvalidArgument(message)
    if code == grpc.StatusCode.FAILED_PRECONDITION:
        return errors.Inconsistent(message)
    return ServiceError(code, message)
