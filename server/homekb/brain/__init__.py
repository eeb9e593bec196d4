"""The brain layer: the whole robot API in one process (``Brain``)."""

from homekb.brain.brain import Brain, open_brain

__all__ = ["Brain", "open_brain"]
