"""Near names for "did you mean" (issue 14): by letters (edit distance with transpositions,
banded) and by sound (the phonetic key): "bokks" is heard as book, "kup" as cup."""

from __future__ import annotations

import itertools
import random

import pytest

from homekb.lang.spelling import edit_distance, nearness, phonetic_key


def _osa(a: str, b: str) -> int:
    """The textbook optimal-string-alignment distance, the whole table: the reference."""
    d = [[i + j if i * j == 0 else 0 for j in range(len(b) + 1)] for i in range(len(a) + 1)]
    for i, j in itertools.product(range(1, len(a) + 1), range(1, len(b) + 1)):
        d[i][j] = min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1]))
        if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
            d[i][j] = min(d[i][j], d[i - 2][j - 2] + 1)
    return d[-1][-1]


def test_banded_distance_equals_the_full_table_up_to_its_limit():
    rng = random.Random(14)
    for _ in range(3000):
        a = "".join(rng.choice("abc ") for _ in range(rng.randint(0, 9)))
        b = "".join(rng.choice("abc ") for _ in range(rng.randint(0, 9)))
        for limit in (1, 2, 3):
            want = _osa(a, b)
            assert edit_distance(a, b, limit) == (want if want <= limit else limit + 1), (a, b, limit)


@pytest.mark.parametrize("a,b", [("book", "bokks"), ("cup", "kup"), ("phone", "fone"), ("knife", "nife"),
                                 ("bottle of wine", "botle of wyne"), ("cheese", "cheeze"),
                                 ("remote control", "remoat controll")])
def test_words_that_sound_alike_share_a_key(a, b):
    assert phonetic_key(a) == phonetic_key(b) != ""


@pytest.mark.parametrize("a,b", [("book", "boot"), ("cup", "cap tin"), ("milk", "mug"), ("sponge", "spoon"),
                                 ("kitchen", "chicken")])
def test_words_that_sound_apart_do_not(a, b):
    assert phonetic_key(a) != phonetic_key(b)


def test_nearness_ranks_a_slip_of_the_keys_before_a_sound_and_refuses_strangers():
    assert nearness("bottel of wine", "bottle of wine")[0] == 0       # a transposition
    assert nearness("bokks", "book")[0] == 1                          # two edits, but said alike
    assert nearness("kup", "cup")[0] == 1                             # three letters: by sound only
    assert nearness("kup", "cup") < nearness("kup", "cap")            # fewer edits first
    assert nearness("book", "book") is None                           # a known word is no suggestion
    assert nearness("durian", "curtain") is None
    assert nearness("xq", "ox") is None
    assert nearness("tea", "toy") is None                             # one consonant: too many alike
