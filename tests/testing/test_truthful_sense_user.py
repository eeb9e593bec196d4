"""The simulated user who knows the true sense (benchmarks, episodes) against the real
sense dialog and real WordNet senses."""

from __future__ import annotations

import pytest

from homekb.api import errors
from homekb.learning.choose import confirm_question, gloss_question, sense_question
from homekb.learning.senses import senses_of
from homekb.testing.senses import TruthfulSenseUser


def by(word):
    return {s.synset: s for s in senses_of(word)}


def test_names_the_true_sense_when_offered_and_says_neither_when_not():
    s = by("wrench")
    user = TruthfulSenseUser("wrench.n.03", list(s.values()))
    q = sense_question(s["wrench.n.03"], s["twist.n.09"])
    assert user.answer(q) == "a spanner"
    assert user.answer(sense_question(s["wrench.n.01"], s["twist.n.09"])) == "neither"
    assert [x.text for x in user.asked] == [q.text, sense_question(s["wrench.n.01"], s["twist.n.09"]).text]


def test_picks_the_true_gloss_and_confirms_only_the_truth():
    senses = senses_of("pitcher")
    user = TruthfulSenseUser("pitcher.n.02", senses)
    q = gloss_question(senses)
    i = [x.synset for x in senses].index("pitcher.n.02")
    assert user.answer(q) == ["the first one", "the second one", "the third one", "the fourth one",
                              "the fifth one"][i]
    assert user.answer(confirm_question(senses[i])) == "yes"
    other = next(x for x in senses if x.synset != "pitcher.n.02")
    assert user.answer(confirm_question(other)) == "no"


def test_answers_are_understood_by_the_real_decision():
    """Through decide(): a close call between the two washer senses goes the true way."""
    from homekb.learning.choose import assess, decide
    from homekb.learning.scoring import SenseScore

    senses = senses_of("washer")
    scores = [SenseScore(s, v, 3, ()) for s, v in zip(senses, (0.30, 0.31, 0.05))]
    for truth in ("washer.n.01", "washer.n.02"):
        d = decide(assess(scores, 0.1), TruthfulSenseUser(truth, senses))
        assert d.sense.synset == truth and d.decided_by == "user"


def test_a_truth_that_is_not_a_sense_of_the_word_is_refused():
    with pytest.raises(errors.InvalidArgument, match="'drill.n.01' is not a noun sense of 'wrench'"):
        TruthfulSenseUser("drill.n.01", senses_of("wrench"))
