"""The public door to a local knowledge base: ``from homekb.knowledge import KnowledgeBase``.

The facade lives in the kb layer (``homekb.kb.knowledge``); this module only names it, so
user code does not depend on the package's inner layout.
"""

from homekb.kb.knowledge import KnowledgeBase

__all__ = ["KnowledgeBase"]
