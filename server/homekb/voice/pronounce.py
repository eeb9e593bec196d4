"""Pronunciations for words the acoustic model's dictionary lacks, from espeak-ng.

PocketSphinx can only listen for a word it can spell in its phones (CMU ARPAbet). A word
learned by ``homekb learn`` ("wrench", a brand, a pet's name) or a house's own name is often
missing from ``cmudict-en-us.dict``, and a word it lacks is left out of every recognition
grammar: the robot could never hear it. espeak-ng already knows how to say any English
word (its letter-to-sound rules and its own dictionary), so its phonemes (``--ipa``) are
mapped to ARPAbet here and handed to the decoder. The mapping is the usual one between the
IPA of General American and the CMU set; what espeak-ng says and PocketSphinx hears are
then the same word.
"""

from __future__ import annotations

import re
import shutil
import subprocess

__all__ = ["arpabet", "pronounce", "PronunciationError"]

# longest first: "eɪ" before "e", "tʃ" before "t"
_IPA: dict[str, str] = {
    "aɪə": "AY ER", "aʊə": "AW ER",
    "iəɹ": "IH R", "iə": "IY AH", "eə": "EH R", "ʊə": "UH R", "ɪə": "IY AH",
    "eɪ": "EY", "aɪ": "AY", "ɔɪ": "OY", "aʊ": "AW", "oʊ": "OW", "əʊ": "OW",
    "tʃ": "CH", "dʒ": "JH", "ɑːɹ": "AA R", "ɔːɹ": "AO R", "ɜːɹ": "ER", "ɛɹ": "EH R",
    "iː": "IY", "uː": "UW", "ɑː": "AA", "ɔː": "AO", "ɜː": "ER", "ɜ": "ER", "ɝ": "ER", "ɚ": "ER",
    "i": "IY", "ɪ": "IH", "ᵻ": "IH", "ɛ": "EH", "e": "EH", "æ": "AE", "a": "AE", "ɐ": "AH",
    "ɑ": "AA", "ɒ": "AA", "ɔ": "AO", "o": "OW", "ʊ": "UH", "u": "UW", "ʌ": "AH", "ə": "AH",
    "p": "P", "b": "B", "t": "T", "d": "D", "k": "K", "ɡ": "G", "g": "G", "f": "F", "v": "V",
    "θ": "TH", "ð": "DH", "s": "S", "z": "Z", "ʃ": "SH", "ʒ": "ZH", "h": "HH", "m": "M",
    "n": "N", "ŋ": "NG", "l": "L", "ɫ": "L", "ɹ": "R", "r": "R", "ɾ": "T", "ʔ": "T",
    "w": "W", "j": "Y", "x": "K", "ç": "HH", "ʍ": "W",
}
_KEYS = sorted(_IPA, key=len, reverse=True)
_SILENT = re.compile(r"[ˈˌ\u0329\u0361\u032f\u02d1‿.\-]")  # stress, syllabic marks, ties
WORD = re.compile(r"[a-z]+(?:'[a-z]+)?")
"""A word a pronunciation may be made for: letters, one apostrophe (rubik's)."""


class PronunciationError(ValueError):
    """No pronunciation could be made (espeak-ng missing, a symbol with no ARPAbet phone)."""


def arpabet(ipa: str) -> str:
    """espeak-ng's IPA of one word as CMU ARPAbet phones ("ɹˈɛntʃ" -> "R EH N CH");
    PronunciationError names a symbol that has no phone."""
    s = _SILENT.sub("", ipa.strip())
    phones: list[str] = []
    i = 0
    while i < len(s):
        if s[i].isspace():
            i += 1
            continue
        for key in _KEYS:
            if s.startswith(key, i):
                phones.extend(_IPA[key].split())
                i += len(key)
                break
        else:
            if s[i] == "ː":  # a length mark after a vowel the table has short
                i += 1
                continue
            raise PronunciationError(f"espeak-ng's phoneme {s[i]!r} (in {ipa!r}) has no ARPAbet phone")
    if not phones:
        raise PronunciationError(f"espeak-ng gave no phonemes ({ipa!r})")
    return " ".join(phones)


def pronounce(word: str, voice: str = "en-us") -> str:
    """ARPAbet phones for ``word`` as espeak-ng says it in ``voice``. The word goes to
    espeak-ng as data on its standard input, never as an option."""
    if not WORD.fullmatch(word):
        raise PronunciationError(f"{word!r} is not one word of letters: no pronunciation is made for it")
    exe = shutil.which("espeak-ng")
    if exe is None:
        raise PronunciationError("making a pronunciation needs espeak-ng (scripts/setup.sh installs it)")
    proc = subprocess.run([exe, "-q", "--ipa", "-v", voice], input=word.encode("utf-8"),
                          capture_output=True, timeout=20)
    if proc.returncode != 0:
        raise PronunciationError(f"espeak-ng failed on {word!r}: "
                                 + proc.stderr.decode("utf-8", "replace").strip())
    return arpabet(proc.stdout.decode("utf-8", "replace"))
