"""Errors a user of the knowledge base can cause, each with a stable code.

The codes are the ones the Prolog side reports (prolog/homekb_api.pl) and map
one-to-one onto gRPC status codes later, so a caller can tell "no such name"
from "bad query" from "that change would make the KB inconsistent".
"""

from __future__ import annotations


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


class EngineError(KBError):
    """The reasoner failed in a way no input should cause (a bug: please report)."""

    code = "internal"


_BY_CODE = {cls.code: cls for cls in (NotFound, Ambiguous, InvalidArgument, Inconsistent)}


def from_code(code: str, message: str) -> KBError:
    """The exception for an error code from the Prolog side."""
    return _BY_CODE.get(code, EngineError)(message)
