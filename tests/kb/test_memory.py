"""Memory: where things were, when, and who said so (prolog/kb_memory.pl, KnowledgeBase.remember).

A place overwritten by a sighting stays in history; "where was the soda at 10:00" is
answered from it; a user's claim is kept apart from what the robot saw; the now place
(what DL queries and plans read) is the best-ranked belief; history survives a restart,
``kill -9`` and compaction; bad reports are refused whole, with the event named.
"""

from __future__ import annotations

import datetime as dt
import time

import pytest

from homekb.api import errors
from homekb.api.memory import PlaceEvent
from homekb.kb.knowledge import KnowledgeBase

HW = "https://w3id.org/homekb/world#"
HOUR = 3600.0


def day_at(hour: int, minute: int = 0) -> float:
    """A time of yesterday (always in the past, whenever the test runs)."""
    return dt.datetime.combine(dt.date.today() - dt.timedelta(days=1), dt.time(hour, minute)).timestamp()


def places(placements) -> list[str | None]:
    return [p.place.label if p.place else None for p in placements]


@pytest.fixture(scope="module")
def kb(tmp_path_factory):
    with KnowledgeBase(tmp_path_factory.mktemp("memory")) as kb:
        yield kb


def test_a_sighting_moves_the_now_place_and_keeps_the_old_one_in_history(kb):
    assert places(kb.beliefs("apple")) == [p.label for p in kb.known_places("apple")]  # the world file's
    stated = kb.known_places("apple")[0].label
    t = time.time() - HOUR
    kb.remember([PlaceEvent("apple", "dining table", at=t)])
    assert [p.label for p in kb.known_places("apple")] == ["dining table"]
    assert kb.ask("{hw:apple} and (isOn value hw:dining_table)").results    # DL reads the now place
    history = kb.history("apple")
    assert [(p.source, p.place.label, p.until is None) for p in history] == [
        ("stated", stated, False), ("saw", "dining table", True)]
    assert history[0].until == pytest.approx(t) and history[1].since == pytest.approx(t)
    kb.remember([PlaceEvent("apple", "kitchen counter", at=t + 600)])
    assert places(kb.history("apple")) == [stated, "dining table", "kitchen counter"]
    assert [p.label for p in kb.known_places("apple")] == ["kitchen counter"]
    assert not kb.ask("{hw:apple} and (isOn value hw:dining_table)").results


def test_where_was_the_soda_at_ten_answers_from_history(kb):
    kb.remember([PlaceEvent("soda", "dining table", at=day_at(9, 30)),
                 PlaceEvent("soda", "coffee table", at=day_at(10, 45)),
                 PlaceEvent("soda", "kitchen counter", at=day_at(11, 15))])
    assert places(kb.where_was("soda", day_at(10))) == ["dining table"]
    assert places(kb.where_was("soda", day_at(11))) == ["coffee table"]
    assert places(kb.where_was("soda", day_at(12))) == ["kitchen counter"]
    assert places(kb.where_was("soda", day_at(9))) == ["sideboard"]     # the world file's, before
    assert [(p.object.label, p.place.label) for p in kb.seen_at("coffee table")] == [("soda", "coffee table")]
    window = kb.seen_at("dining table", since=day_at(10, 50), until=day_at(12))
    assert window == []                  # it had left the dining table by then


def test_a_claim_is_kept_apart_from_a_sighting_and_ranked_by_freshness(kb):
    t = time.time() - 4 * HOUR
    kb.remember([PlaceEvent("bottle of water", "dining table", at=t)])
    kb.remember([PlaceEvent("bottle of water", "coffee table", source="said", agent="Ana", at=t + 5 * 60)])
    beliefs = kb.beliefs("bottle of water")
    assert [(b.source, b.agent, b.place.label) for b in beliefs] == [
        ("saw", "robot", "dining table"), ("said", "Ana", "coffee table")]
    assert beliefs[0].score > beliefs[1].score
    # the known places follow the ranking: the recent sighting first, the claim after
    assert [p.label for p in kb.known_places("bottle of water")][:2] == ["dining table", "coffee table"]
    # a claim made long after the sighting outranks it
    kb.remember([PlaceEvent("bottle of water", "sideboard", source="said", agent="Ana", at=t + 3 * HOUR)])
    beliefs = kb.beliefs("bottle of water")
    assert [(b.source, b.place.label) for b in beliefs] == [("said", "sideboard"), ("saw", "dining table")]
    assert [p.label for p in kb.known_places("bottle of water")][0] == "sideboard"
    # Ana's earlier claim is history, not a belief; seeing it closes every claim
    assert "coffee table" in places(kb.history("bottle of water"))
    kb.remember([PlaceEvent("bottle of water", "fridge", relation="in", at=t + 4 * HOUR)])
    assert [(b.source, b.place.label) for b in kb.beliefs("bottle of water")] == [("saw", "fridge")]


def test_a_sighting_where_it_was_refreshes_when_it_was_last_seen(kb):
    t = time.time() - 2 * HOUR
    kb.remember([PlaceEvent("banana", "dining table", at=t)])
    kb.remember([PlaceEvent("banana", "dining table", at=t + 1800)])
    seen = kb.last_seen("banana")
    assert len(seen) == 1 and seen[0].place.label == "dining table"
    assert seen[0].since == pytest.approx(t) and seen[0].last_seen == pytest.approx(t + 1800)
    assert len(kb.history("banana")) == 2          # the world file's place, one sighting
    assert kb.last_seen("hammer") == []             # never seen


def test_an_old_belief_counts_for_less_but_is_never_deleted(kb):
    t = time.time()
    kb.remember([PlaceEvent("orange", "dining table", at=t - 12 * HOUR)])
    old = kb.beliefs("orange")[0]
    assert old.source == "saw" and old.score < 0.25        # below a default place's weight
    assert [p.label for p in kb.known_places("orange")] == ["dining table"]   # still believed


def test_a_user_says_a_thing_is_finished(kb):
    kb.remember([PlaceEvent("milk", None, relation="gone", source="said", agent="Ana")])
    beliefs = kb.beliefs("milk")
    assert [(b.relation, b.place, b.source) for b in beliefs] == [("gone", None, "said")]
    assert kb.known_places("milk") == []
    kb.remember([PlaceEvent("milk", "fridge", relation="in")])      # seen again: not gone
    assert [(b.relation, b.place.label) for b in kb.beliefs("milk")] == [("in", "fridge")]


@pytest.mark.parametrize("event, message", [
    (PlaceEvent("durian", "dining table"), "durian"),
    (PlaceEvent("soda", "the moon"), "the moon"),
    (PlaceEvent("soda", "dining table", source="guessed"), "memory event 2: source must be saw, said or imported"),
    (PlaceEvent("soda", "dining table", confidence=1.5), "memory event 2: confidence must be"),
    (PlaceEvent("soda", "dining table", relation="under"), "memory event 2: relation must be"),
    (PlaceEvent("soda", None, source="said"), "memory event 2: relation must be on, in or room (with a place), or gone (without one)"),
    (PlaceEvent("soda", "dining table", at=-5.0), "memory event 2: at must be"),
    (PlaceEvent("soda", "dining table", at=1.0), "older than the place it would replace"),
])
def test_a_bad_report_is_refused_whole_and_changes_nothing(kb, event, message):
    before = kb.history("soda"), kb.known_places("soda"), kb.history("mug")
    good = PlaceEvent("mug", "dining table")
    with pytest.raises((errors.InvalidArgument, errors.NotFound)) as exc:
        kb.remember([good, event])
    assert message in str(exc.value)
    assert (kb.history("soda"), kb.known_places("soda"), kb.history("mug")) == before


def test_a_report_that_would_make_the_kb_inconsistent_is_refused(kb):
    before = kb.history("soda")
    with pytest.raises(errors.Inconsistent):
        kb.remember([PlaceEvent("soda", "kitchen", relation="on")])   # isOn a room: not furniture
    assert kb.history("soda") == before


def test_compaction_folds_old_runs_into_summaries_that_still_answer(kb):
    base = time.time() - 30 * HOUR
    events = [PlaceEvent("salad bowl", place, at=base + i * 60)
              for i, place in enumerate(["dining table", "kitchen counter"] * 20)]
    kb.remember(events)
    assert len(kb.history("salad bowl", limit=1000)) == 40          # the world file gives it no place
    done = kb.compact_history(before=base + 30 * 60)
    # placements 0..28 ended before the cut: 15 on the dining table, 14 on the counter
    assert (done.folded, done.summaries) == (29, 2)
    history = kb.history("salad bowl", limit=1000)
    assert len(history) == 2 + 11
    summaries = [p for p in history if p.count > 1]
    assert {p.place.label for p in summaries} == {"dining table", "kitchen counter"}
    assert sum(p.count for p in summaries) == done.folded
    assert "dining table" in places(kb.where_was("salad bowl", base + 10 * 60))
    # what was seen on the table: in compacted time its summary; in a window that a placement
    # meets too, that placement alone (the summary spans its whole run, the window's end of it
    # included, but says nothing of when within it the bowl was there)
    bowl = lambda ps: [(p.count, p.since) for p in ps if p.object.label == "salad bowl"]  # noqa: E731
    assert bowl(kb.seen_at("dining table", base + 10 * 60, base + 10 * 60 + 1)) == [(15, pytest.approx(base))]
    assert bowl(kb.seen_at("dining table", base + 28.5 * 60, base + 30.5 * 60)) == [(1, pytest.approx(base + 30 * 60))]
    assert [p.label for p in kb.known_places("salad bowl")] == ["kitchen counter"]    # now untouched
    assert kb.compact_history(before=base + 30 * 60).folded == 0      # nothing left to fold


def test_a_sighting_without_a_place_closes_what_was_believed(kb):
    """The robot handed the thing over, or did not see it where it was believed."""
    kb.remember([PlaceEvent("cereal", "kitchen counter", at=time.time() - 60)])
    kb.remember([PlaceEvent("cereal", None)])
    assert kb.beliefs("cereal") == [] and kb.known_places("cereal") == []
    assert [p.until is not None for p in kb.history("cereal")][-1]


def test_a_sighting_at_another_named_time_point_starts_a_placement_of_its_own(kb):
    # The simulator labels each step's sightings "step N": seen again where it was, at step 2,
    # the mug gets a placement labelled step 2 (step 1's closes then), so memory can say
    # where it was at each step; seen again with the same label (or none), it is refreshed.
    t = time.time() - HOUR
    kb.remember([PlaceEvent("mug", "kitchen counter", at=t, label="step 1"),
                 PlaceEvent("mug", "kitchen counter", at=t + 60, label="step 1")])
    kb.remember([PlaceEvent("mug", "kitchen counter", at=t + 120, label="step 2")])
    kb.remember([PlaceEvent("mug", "kitchen counter", at=t + 180)])
    seen = [p for p in kb.history("mug") if p.source == "saw"]
    assert [(p.label, p.since, p.until, p.last_seen) for p in seen] == [
        ("step 1", pytest.approx(t), pytest.approx(t + 120), pytest.approx(t + 60)),
        ("step 2", pytest.approx(t + 120), None, pytest.approx(t + 180))]
    assert [p.label for p in kb.where_was("mug", t + 90)] == ["step 1"]
