"""Concept learning: a new object from its name and a picture (thesis chapter 3).

Modules, in the order the work flows: ``senses`` (WordNet, Algorithm 6), ``sources``,
``captions`` and ``imagenet`` (where example images come from), ``queries`` (section
3.4.1), ``images`` and ``features`` (pictures to vectors, cached), ``scoring`` (section
3.4.2), ``choose`` (section 3.5, the sense dialog), ``update`` (sections 3.3.2 and 3.6),
``truthful`` (a simulated user who knows the true sense), and ``learner``, which runs them: ``Learner(kb).learn(name, image, where, user)``.
"""

from homekb.learning.learner import Analysis, Learner, LearnResult, Progress, default_source

__all__ = ["Analysis", "Learner", "LearnResult", "Progress", "default_source"]
