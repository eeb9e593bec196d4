"""Voice: the robot listens (PocketSphinx, constrained by what it knows) and speaks (espeak-ng).

Recognition grammars are generated from ``grammar/*.lark`` and the KB's names
(``jsgf``, compiled by ``fsg``); ``recognizer`` hears an utterance with a confidence and
falls back to the general model; ``speech`` says robot sentences; ``conversation`` is a
spoken dialog (questions heard with their answer type's grammar, unsure hearings
confirmed). See README.md.
"""

from homekb.voice.audio import Audio, AudioError, from_pcm, from_wav, read_wav
from homekb.voice.conversation import Listener, Utterances, VoiceDialog, run_spoken
from homekb.voice.recognizer import Hearing, Recognizer, VoiceUnavailable
from homekb.voice.speech import Speaker, SpeechError, synthesize

__all__ = ["Audio", "AudioError", "from_pcm", "from_wav", "read_wav", "Listener", "Utterances",
           "VoiceDialog", "run_spoken", "Hearing", "Recognizer", "VoiceUnavailable", "Speaker",
           "SpeechError", "synthesize"]
