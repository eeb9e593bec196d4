"""Word meaning (thesis 3.3, Algorithm 6) and image queries (3.4.1) on real WordNet 3.0."""

from __future__ import annotations

import pytest

from homekb.api import errors
from homekb.learning.queries import images_per_query, queries_for
from homekb.learning.senses import UnknownWord, is_ancestor, normalise_word, senses_of


def test_wrench_has_the_three_senses_of_figure_3_13():
    senses = senses_of("wrench")
    assert [s.synset for s in senses] == ["wrench.n.01", "twist.n.09", "wrench.n.03"]
    assert senses[2].gloss.startswith("a hand tool that is used to hold or twist a nut or bolt")
    # The names the robot asks with: "Is it a spanner or a twist?"
    assert senses[2].short_name == "spanner" and senses[1].short_name == "twist"


def test_pen_chains_match_figure_3_3():
    s1, s2 = senses_of("pen")[:2]
    assert [h.synset for h in s1.chain[:3]] == ["writing_implement.n.01", "implement.n.01",
                                              "instrumentality.n.03"]
    assert s1.chain[2].lemmas == ("instrumentality", "instrumentation")
    assert s2.chain[0].name == "enclosure"
    assert len(senses_of("pen")) == 5


def test_washer_seal_sense_goes_up_through_seal_fastener_restraint():
    s = senses_of("washer")[1]
    assert s.synset == "washer.n.02" and s.lemmas == ("washer",)
    assert [h.name for h in s.chain[:3]] == ["seal", "fastener", "restraint"]
    assert s.short_name == "seal"  # no synonym: the first hypernym names it
    assert [h.synset for h in s.all_hypernyms[:3]] == ["seal.n.08", "fastener.n.02", "restraint.n.06"]


def test_several_hypernyms_follow_the_most_specific_as_the_thesis_washer_does():
    # person.n.01 has two hypernyms (causal agent, organism): the thesis's first three
    # hypernyms of washer sense 1 are worker, person, organism.
    s = senses_of("washer")[0]
    assert [h.name for h in s.chain[:3]] == ["worker", "person", "organism"]
    names = {h.synset for h in s.all_hypernyms}
    assert {"causal_agent.n.01", "organism.n.01"} <= names  # Algorithm 6 keeps both


def test_plural_and_case_reduce_to_the_word():
    assert senses_of("Wrenches")[0].word == "wrench"
    assert normalise_word("  Hand   Tool ") == "hand tool"
    assert senses_of("hand tool")[0].synset == "hand_tool.n.01"


@pytest.mark.parametrize("name", ["blorfing", "x'), halt, ('", "", "   ", "a" * 61, "wrench;drop"])
def test_unknown_or_malformed_words_are_refused_clearly(name):
    with pytest.raises(errors.KBError) as exc:
        senses_of(name)
    assert isinstance(exc.value, (UnknownWord, errors.InvalidArgument))
    assert str(exc.value)


def test_is_ancestor():
    assert is_ancestor("tool.n.01", "hand_tool.n.01")
    assert not is_ancestor("hand_tool.n.01", "tool.n.01")
    assert is_ancestor("tool.n.01", "tool.n.01")
    assert not is_ancestor("no_such.n.99", "tool.n.01")


def test_queries_are_word_plus_hypernym_or_synonym_for_three_sets():
    s = senses_of("washer")[1]
    sets = queries_for(s, own=False)          # the thesis's queries
    assert [sq.hypernym.name for sq in sets] == ["seal", "fastener", "restraint"]
    texts = [q.text for sq in sets for q in sq.queries]
    assert texts == ["washer seal", "washer fastener", "washer fastening", "washer holdfast",
                     "washer fixing", "washer restraint", "washer constraint"]
    assert all(q.synset for sq in sets for q in sq.queries)


def test_each_sense_first_gets_queries_of_its_own():
    """Senses sharing their hypernyms (two robins) are told apart by their own names,
    kinds and gloss nouns, asked before the hypernyms."""
    old_world, american = senses_of("robin")
    own = queries_for(american)[0]
    assert own.hypernym.synset == "robin.n.02"
    assert own.queries[0].text == "robin American robin" and own.queries[0].synset == "robin.n.02"
    assert queries_for(old_world)[0].queries[0].term == "redbreast"
    seal = queries_for(senses_of("washer")[1])[0]
    # gloss nouns not already a hypernym, with the word only ("seal" is the first hypernym)
    assert [q.text for q in seal.queries[1:]] == ["washer disk", "washer leakage"]
    assert all(q.exact_only and q.synset is None for q in seal.queries[1:])
    assert [sq.hypernym.name for sq in queries_for(senses_of("washer")[1])[1:]] == ["seal", "fastener", "restraint"]
    assert not senses_of("wrench")[1].physical and senses_of("wrench")[2].physical


def test_images_per_query_settings():
    assert images_per_query("small") == 10 and images_per_query("large") == 50
    assert images_per_query(3) == 3
    for bad in ("huge", 0, 1000, True):
        with pytest.raises(errors.InvalidArgument):
            images_per_query(bad)
