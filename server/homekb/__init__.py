"""homekb: the knowledge brain of a home service robot.

The reasoning lives in SWI-Prolog (``prolog/``); this package is the Python side:
the one thread that owns the Prolog engine, the typed knowledge facade over it,
language, dialog, planning, learning, the gRPC service and the ``homekb`` CLI.
"""

__version__ = "0.1.0"
