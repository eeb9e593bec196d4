"""Choosing the sense (thesis 3.5): the three cases, the question, and the answers."""

from __future__ import annotations

import pytest

from homekb.api.questions import ScriptedUser
from homekb.learning.choose import (CENTRED_MARGINS, DEFAULT_MARGINS, assess, decide, default_margin, gloss_question, match_description, relative_margin, sense_question)
from homekb.learning.scoring import SenseScore
from homekb.learning.senses import senses_of

WRENCH = senses_of("wrench")          # sprain, twist (pulling movement), spanner


def scores(*values):
    return [SenseScore(s, v, 10 if v is not None else 0, ()) for s, v in zip(WRENCH, values)]


def test_the_cases_of_section_3_5_1():
    assert assess(scores(0.17, 0.24, 0.36), 0.1).case == "clear"
    close = assess(scores(0.17, 0.24, 0.26), 0.1)   # Table 3.3, wrench, small dataset
    assert close.case == "close" and close.margin == pytest.approx(0.02 / 0.26)
    assert [s.sense.synset for s in close.ranked] == ["wrench.n.03", "twist.n.09", "wrench.n.01"]
    assert assess(scores(None, None, None), 0.1).case == "no_images"
    # senses with no images have not lost: too little is known to rule them out (issue 15)
    unheard = assess(scores(0.3, None, None), 0.1)
    assert unheard.case == "uncertain" and unheard.margin is None
    assert unheard.doubt.synset == "twist.n.09"        # the next sense, asked about
    assert relative_margin(None, 0.2) is None


def test_centred_scores_are_compared_by_an_absolute_margin():
    """Centred cosines lie around 0 (and may be negative): the margin is s1 - s2."""
    close = assess(scores(-0.05, 0.004, 0.02), 0.025, absolute=True)
    assert close.case == "close" and close.margin == pytest.approx(0.016) and close.absolute
    assert close.ranked[0].sense.synset == "wrench.n.03"
    clear = assess(scores(-0.07, -0.06, 0.11), 0.025, absolute=True)
    assert clear.case == "clear" and clear.margin == pytest.approx(0.17)
    assert clear.to_json()["margin_kind"] == "absolute"
    # the same negative scores read as relative margins would say nothing: they count as close
    assert assess(scores(-0.07, -0.06, -0.01), 0.05).case == "close"
    assert default_margin("efficientnet-lite2", True) == CENTRED_MARGINS["efficientnet-lite2"]
    assert default_margin("efficientnet-lite2", False) == DEFAULT_MARGINS["efficientnet-lite2"]


def test_the_question_is_the_thesis_s():
    q = sense_question(WRENCH[2], WRENCH[1])
    assert q.text == "Is it a spanner or a twist?"
    assert q.label == "sense" and q.options == ("spanner", "twist")
    pen = senses_of("pen")
    assert "(" in sense_question(pen[1], pen[1]).text  # same names: the glosses tell them apart


@pytest.mark.parametrize("answer, chosen", [
    ("a spanner", "wrench.n.03"),
    ("It's a spanner.", "wrench.n.03"),
    ("the second one", "twist.n.09"),
    ("twist", "twist.n.09"),
    ("a tool for turning nuts and bolts", "wrench.n.03"),
    ("I don't know", "wrench.n.03"),
    ("either", "wrench.n.03"),
])
def test_answers_to_the_question(answer, chosen):
    user = ScriptedUser([answer])
    d = decide(assess(scores(0.17, 0.24, 0.26), 0.1), user)
    assert len(user.asked) == 1 and user.asked[0].text == "Is it a spanner or a twist?"
    assert d.sense.synset == chosen
    assert d.decided_by == ("images" if answer in ("I don't know", "either") else "user")


def test_neither_then_the_glosses():
    user = ScriptedUser(["neither", "the first one"])
    d = decide(assess(scores(0.17, 0.24, 0.26), 0.1), user)
    assert [q.label for q in user.asked] == ["sense", "gloss"]
    assert "a sharp strain on muscles or ligaments" in user.asked[1].text
    assert d.sense.synset == "wrench.n.01" and d.decided_by == "user"
    # none of them: the word is learned as a plain object, with no WordNet sense
    d = decide(assess(scores(0.17, 0.24, 0.26), 0.1), ScriptedUser(["neither", "none of them"]))
    assert d.sense is None and len(d.asked) == 2


def test_a_clear_winner_asks_nothing_unless_always():
    user = ScriptedUser(["no"])
    assert decide(assess(scores(0.1, 0.1, 0.4), 0.1), user).sense.synset == "wrench.n.03"
    assert user.asked == []
    # ask="always" confirms, which catches a wrong winner (case 3)
    user = ScriptedUser(["no", "a jerky pulling movement"])
    d = decide(assess(scores(0.1, 0.1, 0.4), 0.1), user, ask="always")
    assert [q.label for q in user.asked] == ["confirm", "gloss"]
    assert d.sense.synset == "twist.n.09"
    assert decide(assess(scores(0.17, 0.24, 0.26), 0.1), ScriptedUser(["x"]), ask="never").asked == []


def test_no_images_for_any_sense_reads_the_glosses():
    user = ScriptedUser(["a hand tool"])
    d = decide(assess(scores(None, None, None), 0.1), user)
    assert [q.label for q in user.asked] == ["gloss"] and d.sense.synset == "wrench.n.03"
    d = decide(assess(scores(None, None, None), 0.1), None)
    assert d.sense.synset == "wrench.n.01" and d.decided_by == "wordnet"


def test_no_answer_at_all_keeps_the_best_score():
    d = decide(assess(scores(0.17, 0.24, 0.26), 0.1), ScriptedUser([]))
    assert d.sense.synset == "wrench.n.03" and d.asked[0][1] is None


def test_descriptions_match_glosses():
    assert match_description("it holds nuts and bolts", WRENCH).synset == "wrench.n.03"
    assert match_description("a muscle strain", WRENCH).synset == "wrench.n.01"
    assert match_description("something purple", WRENCH) is None
    assert gloss_question(WRENCH).options[0].startswith("a sharp strain")
