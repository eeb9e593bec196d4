"""Errors a user of the knowledge base can cause, each with a stable code.

The codes are the ones the Prolog side reports (prolog/homekb_api.pl) and map
one-to-one onto gRPC status codes later, so a caller can tell "no such name"
from "bad query" from "that change would make the KB inconsistent".
"""

from __future__ import annotations

from typing import Any


class KBError(Exception):
    """Base class: ``code`` names the kind of error, ``str()`` says what was wrong."""

    code = "internal"

    def __init__(self, message: str, *, details: object = None):
        super().__init__(message)
        self.message = message
        self.details = details


class NotFound(KBError):
    """A name, file or entity that the KB does not have."""

    code = "not_found"


class Ambiguous(KBError):
    """A name that denotes several different entities."""

    code = "ambiguous"


class InvalidArgument(KBError):
    """A malformed query, value or request."""

    code = "invalid_argument"


class Inconsistent(KBError):
    """A change refused because it would make the KB inconsistent; nothing was written."""

    code = "failed_precondition"


class Unavailable(KBError):
    """The store could not do it now (a disk error: full, read-only, failing); nothing changed."""

    code = "unavailable"


class ResourceExhausted(KBError):
    """A request over its budget (reasoning time or inferences, input depth or size)."""

    code = "resource_exhausted"


class PlaceNotUnderstood(InvalidArgument):
    """An answer to "where?" that names no room or piece of furniture the KB knows ("I don't
    know", words that are no place, an unknown word)."""


class EngineError(KBError):
    """The reasoner failed in a way no input should cause (a bug: please report)."""

    code = "internal"


_BY_CODE = {cls.code: cls for cls in (NotFound, Ambiguous, InvalidArgument, Inconsistent, Unavailable,
                                      ResourceExhausted)}


def from_code(code: str, message: str) -> KBError:
    """The exception for an error code from the Prolog side."""
    return _BY_CODE.get(code, EngineError)(message)


class DLSyntaxError(ValueError):
    """A DL query that does not parse: says where (1-based line and column), what the
    grammar expected there (human words, sorted) and what it found instead.

    Raised by homekb.lang.manchester; it lives here, with the other errors a caller can
    cause, so that the rpc layer and the client carry it without loading the parser."""

    def __init__(
        self,
        reason: str,
        *,
        text: str,
        line: int,
        column: int,
        expected: list[str] | None = None,
        found: str = "",
        show_query: bool = True,
    ) -> None:
        self.reason = reason
        self.text = text
        self.line = line
        self.column = column
        self.expected = sorted(expected or [])
        self.found = found
        self._show_query = show_query
        where = f"column {column}" if "\n" not in text else f"line {line}, column {column}"
        message = f"DL query syntax error at {where}: {reason}"
        if show_query and text.strip():
            message += "\n" + _caret_excerpt(text, line, column)
        super().__init__(message)

    def __reduce__(self) -> tuple[Any, ...]:
        # keyword-only constructor: rebuild explicitly so the error survives pickling
        # (a worker thread or process may hand it to the caller)
        return (_rebuild_error, (self.reason, self.text, self.line, self.column,
                                 self.expected, self.found, self._show_query))


def _rebuild_error(reason: str, text: str, line: int, column: int, expected: list[str],
                   found: str, show_query: bool) -> DLSyntaxError:
    return DLSyntaxError(reason, text=text, line=line, column=column, expected=expected,
                         found=found, show_query=show_query)


def _caret_excerpt(text: str, line: int, column: int, width: int = 72) -> str:
    """The offending line (a window of it, if long) with a caret under the column."""
    lines = text.splitlines() or [""]
    src = lines[min(line, len(lines)) - 1].expandtabs(1) if line >= 1 else lines[0]
    col = max(column, 1)
    start = 0
    if len(src) > width:
        start = max(0, min(col - 1 - width // 2, len(src) - width))
        src = src[start : start + width]
        if start > 0:
            src = "…" + src[1:]
        if start + width < len(lines[min(line, len(lines)) - 1]):
            src = src[:-1] + "…"
    return "  " + src + "\n  " + " " * (col - 1 - start) + "^"
