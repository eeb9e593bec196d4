"""homekb: the knowledge brain of a home service robot.

The reasoning lives in SWI-Prolog (``prolog/``); this package is the Python side, one
subpackage per layer, imports pointing down only (``docs/architecture.md``): ``api`` (the
types and the declared API), ``world``, ``lang``, ``kb`` (the one Prolog thread and the
facade), ``dialog`` and ``learning``, ``brain``, ``rpc``, ``cli``; ``testing`` holds the
simulated users. The public doors: ``homekb.knowledge.KnowledgeBase``,
``homekb.client.HomekbClient``, ``homekb.brain.Brain``.
"""

__version__ = "0.1.0"
