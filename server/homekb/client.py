"""The public door to a homekb server: ``from homekb.client import HomekbClient``.

The client lives in the rpc layer (``homekb.rpc.client``); this module only names it, so
user code does not depend on the package's inner layout. Importing it loads no engine,
reasoner or language code: only the boundary types, the wire messages and gRPC.
"""

from homekb.rpc.client import Conversation, DialogStatus, HomekbClient, LearnOutcome, ServiceError, WriteOutcome

__all__ = ["Conversation", "DialogStatus", "HomekbClient", "LearnOutcome", "ServiceError", "WriteOutcome"]
