"""The sentence set (tests/dialog/sentences/*.yaml): every case right, none misread.

Each case is a test of its own, named by file and number, so a failure says which
sentence and why. bench/bench_sentences.py runs the same cases and prints accuracy per kind.
"""

from __future__ import annotations

import pytest

from homekb.testing.sentences import load_cases, run_cases

CASES = load_cases()


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    return {o.case.where: o for o in run_cases(CASES, tmp_path_factory.mktemp("sentences"))}


def test_the_set_is_large_and_varied():
    houses = {c.house for c in CASES}
    kinds = {c.kind for c in CASES}
    assert len(CASES) >= 300, f"{len(CASES)} cases"
    assert len(houses) >= 2, houses
    assert {"command", "question", "answer", "out_of_scope"} <= kinds, kinds


@pytest.mark.parametrize("case", CASES, ids=[c.where for c in CASES])
def test_case(case, outcomes):
    outcome = outcomes[case.where]
    assert outcome.verdict.status == "right", f"{case.text!r}: {outcome.verdict.status}: {outcome.verdict.why}"
