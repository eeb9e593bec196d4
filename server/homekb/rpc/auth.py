"""Bearer-token authentication for a server that others can reach.

With a token set (``homekb serve --token-file`` or ``$HOMEKB_TOKEN``), every call
must carry the metadata ``authorization: Bearer <token>``; any other call ends
UNAUTHENTICATED before it reaches a servicer. Health checks stay open, so that a
supervisor can probe the server without the secret; they reveal nothing else.
"""

from __future__ import annotations

import hmac
from collections.abc import Callable

import grpc

OPEN_PREFIXES = ("/grpc.health.v1.Health/",)


def _refuse(message: str) -> grpc.RpcMethodHandler:
    def abort(request_or_iterator, context: grpc.ServicerContext):
        context.abort(grpc.StatusCode.UNAUTHENTICATED, message)
    return abort


class BearerTokenInterceptor(grpc.ServerInterceptor):
    """Lets a call through only with ``authorization: Bearer <token>``."""

    def __init__(self, token: str) -> None:
        if not token:
            raise ValueError("the token is empty")
        self._expected = f"Bearer {token}".encode()

    def intercept_service(self, continuation: Callable, details: grpc.HandlerCallDetails):
        if details.method.startswith(OPEN_PREFIXES):
            return continuation(details)
        sent = next((v for k, v in (details.invocation_metadata or ()) if k == "authorization"), None)
        if sent is None:
            return self._handler(continuation(details), "this server needs a token: send the metadata "
                                 "'authorization: Bearer <token>' (homekb --token-file, $HOMEKB_TOKEN)")
        sent_bytes = sent if isinstance(sent, bytes) else sent.encode("utf-8", "replace")
        if not hmac.compare_digest(sent_bytes, self._expected):
            return self._handler(continuation(details), "the token was refused")
        return continuation(details)

    @staticmethod
    def _handler(handler: grpc.RpcMethodHandler | None, message: str) -> grpc.RpcMethodHandler | None:
        """A handler of the same shape as the real one that only refuses."""
        if handler is None:
            return None  # an unknown method stays UNIMPLEMENTED
        refuse = _refuse(message)
        if handler.request_streaming and handler.response_streaming:
            return grpc.stream_stream_rpc_method_handler(refuse)
        if handler.response_streaming:
            return grpc.unary_stream_rpc_method_handler(refuse)
        if handler.request_streaming:
            return grpc.stream_unary_rpc_method_handler(refuse)
        return grpc.unary_unary_rpc_method_handler(refuse)
