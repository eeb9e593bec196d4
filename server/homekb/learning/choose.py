"""Choosing the sense (thesis section 3.5): the scores decide, or the user does.

Section 3.5.1's three cases: (1) the top sense is right and no other is close; (2) it
is right but a second is close; (3) it is wrong. The robot cannot tell (1) from (3) by
the scores, but it can see when the top two are close: then it asks, naming each sense
by its first synonym or hypernym -- "Is it a spanner or a twist?" (section 3.7.2.2). The
user may pick one, say "neither" (the robot then reads out the glosses), or describe the
thing in their own words, which is matched against the glosses. With ``ask="always"``
the robot also confirms a clear winner, which catches case (3). Interaction stays
short: at most two questions.

"Close" is a margin below a threshold calibrated per backbone on real photos
(bench/bench_learning_photos.py; figures in bench/README.md): relative, (s1 - s2) / s1,
for plain cosines; absolute, s1 - s2, for centred ones (scoring.py), which lie around 0.

Two more reasons to ask. A sense with little or no evidence (scoring.py: fewer than
``min_evidence`` weighted images) has not lost, it was never heard: a margin of 1.0 over
it means nothing, so the case is "uncertain" and the robot asks about it -- unless the
network's own classifier is sure of the top sense (``CLASSIFIER_SURE`` of its probability
under that sense, classifier.py). And the classifier's mass under a sense is added to its
image similarity (``classifier_weight`` x mass) where the sense covers ImageNet classes.
A picture shows a thing: with ``objects_only``, senses that are no physical entity rank
after those that are, and one physical sense among abstractions is chosen outright.
Where the network recognises none of the word's senses (less than ``UNSEEN_MASS`` under
every one: a thing it was never taught), only the pictures and the WordNet nearness of
what it does see speak, and they err more: the margin is then ``UNSEEN_EXTRA`` wider.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field

from homekb.lang.answers import AnswerSyntaxError, parse_answer
from homekb.api.questions import Question, User
from homekb.learning.captions import caption_lemma, query_term
from homekb.learning.scoring import SenseScore
from homekb.learning.senses import Sense

__all__ = ["DEFAULT_MARGINS", "ASK_POLICIES", "Assessment", "Decision", "assess", "decide",
           "sense_question", "gloss_question", "confirm_question", "match_description",
           "relative_margin", "score_margin", "with_article", "default_margin", "CENTRED_MARGINS",
           "CLASSIFIER_WEIGHT", "CLASSIFIER_SURE", "MIN_EVIDENCE", "RULE_OUT", "OVERRULED", "NEAR_WEIGHT", "IMAGES_ONLY_MARGIN", "IMAGES_ONLY_EVIDENCE", "combined_score",
           "UNSEEN_MASS", "UNSEEN_EXTRA"]

#: Relative margin under which the top two senses count as close, per backbone,
#: calibrated on the 455 ImageNet photos whose label has two or more noun senses
#: (bench/bench_learning_photos.py, leave-one-out, photos + captioned clip-art): the
#: margin that maximises accuracy - 0.25 x questions asked, i.e. ask where at least one
#: question in four fixes a wrong sense. EfficientNet-Lite2: 0.05 (top-1 88.1% -> 94.9%
#: with 23% of learnings asking; 0.06 on the photos alone, 91.0% -> 95.8%, 13% asking).
#: Colour histograms are so unreliable that the same rule asks 75% of the time (0.30).
#: ResNet-152 could not be run here: it gets the network's value, uncalibrated.
DEFAULT_MARGINS = {"efficientnet-lite2": 0.05, "colour-histogram": 0.30, "resnet152": 0.05}
FALLBACK_MARGIN = 0.05
#: Absolute margins (s1 - s2) for centred scores (Learner(centre=True), the default),
#: calibrated the same way on photos + captioned clip-art, leave-one-out: EfficientNet-Lite2
#: 0.025 (top-1 90.1% -> 96.3% with 19% asking; the plain network's 0.05 gives 88.1% ->
#: 94.9% with 23%); colour histograms (centred only when asked for) 0.095. bench/README.md
#: has the curves.
#: Since issue 15 (own queries, shared images weighed, evidence, the classifier's view),
#: recalibrated leave-category-out, word-out (each word's margin chosen on the other
#: words), photos + captions: EfficientNet-Lite2 0.035 with and without the classifier.
#: Since the WordNet nearness of what the network sees (NEAR_WEIGHT), recalibrated on the
#: same protocol with the photos blinded too: 0.06 (every word's word-out pick), with
#: CLASSIFIER_WEIGHT 0.5, MIN_EVIDENCE 2 and NEAR_WEIGHT 1.0. A learner without the
#: classifier keeps the images-only calibration (IMAGES_ONLY_MARGIN, IMAGES_ONLY_EVIDENCE).
#: Since the twin classes (classifier.py) and the wider margin where the network
#: recognises no sense (UNSEEN_EXTRA), recalibrated so with a clear-but-wrong learning
#: costing twice a wrong one after asking (the issue's first aim): margin 0.045, weight
#: 1.0, evidence 2, nearness 1.0, unseen extra 0.02 (87 of the 91 words' word-out picks).
CENTRED_MARGINS = {"efficientnet-lite2": 0.045, "colour-histogram": 0.095, "resnet152": 0.045}
CENTRED_FALLBACK_MARGIN = 0.045
IMAGES_ONLY_MARGIN = 0.035
IMAGES_ONLY_EVIDENCE = 3.0
#: How much the classifier's probability under a sense adds to its (centred) similarity,
#: and the probability at which the classifier alone settles it; fewer weighted images
#: than MIN_EVIDENCE make a sense uncertain. Calibrated leave-category-out, word-out, on
#: the photos as they are and with the network blinded to each photo's sense
#: (bench/bench_learning_photos.py, figures in bench/README.md): weight 1.0, evidence 2.
CLASSIFIER_WEIGHT = 1.0
CLASSIFIER_SURE = 0.5
MIN_EVIDENCE = 2.0
#: A sense the network covers (ImageNet classes under it) but gives less than RULE_OUT
#: of its probability is ruled out by it; where the classifier lifts a sense with less
#: than OVERRULED above the images' favourite, which it covers not at all, the robot asks.
#: Both measured on the photos (2026-12-17, leave-category-out) and left off (0): ruling
#: out at 0.01 took known photos from 95.4 % to 93.2 % right with no question for +1 point
#: on blinded ones; asking when overruled cut blinded clear-but-wrong from 4.2 % to 3.3 %
#: but doubled the questions on known photos (9.5 % to 21.5 %).
RULE_OUT = 0.0
OVERRULED = 0.0
#: How much the WordNet nearness of what the network sees (classifier.sense_nearness,
#: centred on the word's senses) adds to a sense's score: the one signal of the network's
#: that also speaks for senses it was never taught. Calibrated as the others.
NEAR_WEIGHT = 1.0
#: Below this probability under every sense of the word the network recognises none of
#: them, and the margin is UNSEEN_EXTRA wider (module docstring). Calibrated as the others.
UNSEEN_MASS = 0.05
UNSEEN_EXTRA = 0.02
ASK_POLICIES = ("close", "always", "never")

_STOP = frozenset("""a an the of and or with in on at to for from by is are it its it's this that
these those thing something used use which who what one kind sort type like i think
very some any be was do does can could""".split())


def relative_margin(top: float | None, second: float | None) -> float | None:
    """(s1 - s2) / s1; 1.0 when the second has no score; None when the top has none."""
    if top is None or top <= 0:
        return None
    if second is None:
        return 1.0
    return (top - second) / top


def score_margin(top: float | None, second: float | None, absolute: bool = False) -> float | None:
    """How far the best score is ahead of the second: relative, or with ``absolute``
    s1 - s2 (1.0 when the second has no score; None when the top has none)."""
    if not absolute:
        return relative_margin(top, second)
    if top is None:
        return None
    return 1.0 if second is None else top - second


def default_margin(backbone: str, centred: bool) -> float:
    """The calibrated threshold for a backbone's scores, plain or centred."""
    if centred:
        return CENTRED_MARGINS.get(backbone, CENTRED_FALLBACK_MARGIN)
    return DEFAULT_MARGINS.get(backbone, FALLBACK_MARGIN)


@dataclass(frozen=True)
class Assessment:
    """The ranked scores and which case of section 3.5.1 they look like."""

    case: str                       # "single" | "one_thing" | "clear" | "close" | "uncertain" | "no_images"
    ranked: tuple[SenseScore, ...]  # best first; senses without images last, in WordNet order
    margin: float | None            # margin of the top two (relative, or absolute)
    threshold: float
    absolute: bool = False
    combined: tuple[float, ...] = ()  # the score each ranked sense was ranked by
    doubt: Sense | None = None      # "uncertain": the sense too little is known about
    why: str = ""

    def to_json(self) -> dict:
        return {"case": self.case, "margin": self.margin, "threshold": self.threshold,
                "margin_kind": "absolute" if self.absolute else "relative",
                "ranking": [s.sense.synset for s in self.ranked],
                "combined": [round(c, 4) for c in self.combined],
                "doubt": self.doubt.synset if self.doubt else None, "why": self.why}


def combined_score(s: SenseScore, classifier_weight: float, near_weight: float = 0.0,
                   mean_near: float = 0.0) -> float:
    """Image similarity plus ``classifier_weight`` x the classifier's mass under the sense,
    plus ``near_weight`` x how much nearer than the word's average sense the classes the
    network sees lie in WordNet (classifier.sense_nearness)."""
    near = s.view.near if s.view is not None and s.view.near is not None else mean_near
    return s.rank_score + classifier_weight * (s.mass or 0.0) + near_weight * (near - mean_near)


def _heard(s: SenseScore, with_classifier: bool) -> bool:
    return s.score is not None or (with_classifier and bool(s.mass))


def _ruled_out(s: SenseScore, below: float) -> bool:
    """The network was taught this sense (it covers ImageNet classes) and sees almost
    none of it in the picture: evidence against the sense, not a lack of it."""
    return below > 0 and s.view is not None and s.view.covers > 0 and (s.mass or 0.0) < below


def assess(scores: Sequence[SenseScore], threshold: float, absolute: bool = False, *,
           classifier_weight: float = 0.0, min_evidence: float = MIN_EVIDENCE,
           objects_only: bool = False, sure: float = CLASSIFIER_SURE,
           rule_out: float | None = None, overruled: float | None = None,
           near_weight: float | None = None, unseen_extra: float | None = None) -> Assessment:
    """Rank the senses and name the case; ``absolute``: the margin is s1 - s2 (centred
    scores), else (s1 - s2) / s1. A top score of 0 or less counts as close (relative).
    The module docstring says what ``classifier_weight``, ``min_evidence``,
    ``objects_only``, ``rule_out`` and ``overruled`` change."""
    net = classifier_weight > 0        # the classifier's view counts only when it is weighed
    near_weight = (NEAR_WEIGHT if near_weight is None else near_weight) if net else 0.0
    nears = [s.view.near for s in scores if s.view is not None and s.view.near is not None]
    mean_near = sum(nears) / len(nears) if nears else 0.0
    rule_out = (RULE_OUT if rule_out is None else rule_out) if net else 0.0
    overruled = (OVERRULED if overruled is None else overruled) if net else 0.0
    physical = {s.sense.synset for s in scores if s.sense.physical} if objects_only else set()
    ruled = False
    if rule_out > 0:
        # senses the network rules out rank after the rest, as abstractions do after things
        keep = {s.sense.synset for s in scores if not _ruled_out(s, rule_out)}
        if physical:
            keep &= physical
        if keep and keep != physical:
            ruled = True
            physical = keep
    contender = (lambda s: s.sense.synset in physical) if physical else (lambda s: True)

    def key(s: SenseScore):
        return (not contender(s), not _heard(s, net), -combined_score(s, classifier_weight, near_weight, mean_near),
                s.sense.number)

    ranked = tuple(sorted(scores, key=key))
    combined = tuple(combined_score(s, classifier_weight, near_weight, mean_near) for s in ranked)

    def made(case, margin=None, doubt=None, why=""):
        return Assessment(case, ranked, margin, threshold, absolute, combined, doubt, why)

    if len(ranked) == 1:
        return made("single")
    rivals = [s for s in ranked if contender(s)]
    if len(rivals) == 1:
        return made("one_thing", why="the network sees none of the other senses it knows" if ruled
                    else "the only sense that is a physical thing")
    top = rivals[0]
    if not _heard(top, net):
        return made("no_images")
    sure_top = net and top.mass is not None and top.mass >= sure
    thin = [s for s in rivals[1:] if s.weight_of_evidence < min_evidence and not (net and (s.mass or 0) >= sure)]
    if not sure_top and top.weight_of_evidence < min_evidence:
        return made("uncertain", None, rivals[1].sense,
                    f"the best sense rests on {top.weight_of_evidence:.1f} image(s)")
    if not sure_top and thin:
        return made("uncertain", None, thin[0].sense,
                    f"too few images of '{thin[0].sense.short_name}' to rule it out "
                    f"({thin[0].weight_of_evidence:.1f})")
    if overruled > 0 and top.view is not None and top.view.covers > 0 and (top.mass or 0.0) < overruled:
        # The classifier lifted a sense it knows over the one the images prefer, which it
        # was never taught (covers no class): its mass there may only be the nearest
        # class it has, so the two are asked about, not settled by the network.
        by_images = max(rivals, key=lambda s: (s.rank_score, -s.sense.number))
        if by_images is not top and (by_images.view is None or by_images.view.covers == 0) \
                and by_images.score is not None:
            return Assessment("close", ranked, score_margin(combined[0], combined[1], absolute), threshold,
                              absolute, combined, by_images.sense,
                              f"the images prefer '{by_images.sense.short_name}', which the network "
                              f"was never taught")
    m = score_margin(combined[0], combined[1], absolute)
    extra = (UNSEEN_EXTRA if unseen_extra is None else unseen_extra) if net else 0.0
    if extra > 0 and all((s.mass or 0.0) < UNSEEN_MASS for s in rivals):
        if m is None or m < threshold + extra:
            return Assessment("close", ranked, m, threshold + extra, absolute, combined, None,
                              "the network recognises none of the senses: the pictures alone are less sure")
    case = "close" if m is None or m < threshold else "clear"
    return made(case, m)


@dataclass
class Decision:
    """The sense chosen (None: none of WordNet's senses, learn it as a plain object), who
    decided, and the questions asked with their answers."""

    sense: Sense | None
    decided_by: str                  # "images" | "user" | "wordnet" | "default"
    asked: list[tuple[Question, str | None]] = field(default_factory=list)
    note: str = ""

    def to_json(self) -> dict:
        return {"sense": self.sense.synset if self.sense else None, "decided_by": self.decided_by,
                "note": self.note,
                "dialog": [{"robot": q.text, "user": a, "label": q.label} for q, a in self.asked]}


def with_article(name: str) -> str:
    """The name with "a" or "an": "a spanner", "an ewer"."""
    return ("an " if name[:1].lower() in "aeiou" else "a ") + name


def sense_question(a: Sense, b: Sense) -> Question:
    """ "Is it a spanner or a twist?" (glosses added when both would sound the same)."""
    x, y = a.short_name, b.short_name
    if x.lower() == y.lower():
        text = f"Is it {with_article(x)} ({a.gloss}) or {with_article(y)} ({b.gloss})?"
    else:
        text = f"Is it {with_article(x)} or {with_article(y)}?"
    return Question("sense", text, "choice", (x, y), a.word)


def gloss_question(senses: Sequence[Sense]) -> Question:
    """The glosses read out, numbered: the user picks one, describes it, or says none."""
    items = "; ".join(f"{i}: {s.gloss}" for i, s in enumerate(senses, 1))
    word = senses[0].word if senses else "it"
    return Question("gloss", f"Which of these is the {word}? {items}. Or tell me what it is.",
                    "choice", tuple(s.gloss for s in senses), word)


def confirm_question(s: Sense) -> Question:
    return Question("confirm", f"Is it {with_article(s.short_name)}: {s.gloss}?", "yes_no",
                    (s.short_name,), s.word)


def _tokens(text: str) -> set[str]:
    return {caption_lemma(t) for t in re.findall(r"[a-z]+", text.lower()) if t not in _STOP and len(t) > 1}


def _sense_words(s: Sense) -> set[str]:
    words = _tokens(s.gloss)
    for lem in s.lemmas:
        words |= _tokens(lem)
    for h in s.chain[:2]:
        for lem in h.lemmas:
            words |= _tokens(lem)
    return words - _tokens(s.word)


def match_description(text: str, senses: Sequence[Sense]) -> Sense | None:
    """The sense whose gloss (with its synonyms and first hypernyms) shares the most words
    with a free description; None when none shares a word or two tie."""
    said = _tokens(text)
    if not said:
        return None
    scored = sorted(((len(said & _sense_words(s)), -s.number, s) for s in senses),
                    key=lambda t: (t[0], t[1]), reverse=True)
    if not scored or scored[0][0] == 0:
        return None
    if len(scored) > 1 and scored[1][0] == scored[0][0]:
        return None
    return scored[0][2]


def _named_all(words: str, senses: Sequence[Sense]) -> list[Sense]:
    """The senses that ``words`` name by a synonym or their first hypernym ("a spanner");
    several when they share the name ("a tree frog")."""
    key = query_term(words)
    if not key:
        return []
    found = []
    for s in senses:
        names = {query_term(lem) for lem in s.synonyms}
        names.add(query_term(s.short_name))
        if s.chain:
            names |= {query_term(lem) for lem in s.chain[0].lemmas}
        if key in names:
            found.append(s)
    return found


def _named(words: str, senses: Sequence[Sense]) -> Sense | None:
    """The one sense that ``words`` name, else None."""
    found = _named_all(words, senses)
    return found[0] if len(found) == 1 else None


@dataclass(frozen=True)
class _Reading:
    kind: str                  # "sense" | "several" | "neither" | "any" | "unknown" | "yes" | "no"
    sense: Sense | None = None
    several: tuple[Sense, ...] = ()


def _read(text: str | None, offered: Sequence[Sense], every: Sequence[Sense], expects: str) -> _Reading:
    """What an answer to a sense, gloss or confirm question says."""
    if text is None or not text.strip():
        return _Reading("unknown")
    try:
        ans = parse_answer(text, expects)
    except AnswerSyntaxError:
        ans = None
    if ans is not None:
        if ans.kind in ("yes", "no") and expects == "yes_no":
            return _Reading(ans.kind)
        if ans.kind == "neither":
            return _Reading("neither")
        if ans.kind == "any":
            return _Reading("any")
        if ans.kind == "unknown":
            return _Reading("unknown")
        if ans.kind == "ordinal":
            n = int(ans.value or "0")
            if n == -1:
                n = len(offered)
            if 1 <= n <= len(offered):
                return _Reading("sense", offered[n - 1])
        if ans.kind in ("thing", "place") and ans.phrase is not None:
            words = ans.phrase.text
            for group in (offered, every):
                found = _named_all(words, group)
                if len(found) == 1:
                    return _Reading("sense", found[0])
                if len(found) > 1:     # a name several senses share: ask which, never guess
                    return _Reading("several", several=tuple(found))
        if ans.kind in ("yes", "no") and ans.polarity == "no" and expects != "yes_no":
            return _Reading("neither")
    # A free description: match it against the glosses, offered senses first.
    s = match_description(text, offered) or match_description(text, every)
    if s is not None:
        return _Reading("sense", s)
    return _Reading("unknown")


def decide(a: Assessment, user: User | None, ask: str = "close") -> Decision:
    """Choose the sense: by the scores, or by asking ``user`` (section 3.5.2)."""
    if ask not in ASK_POLICIES:
        raise ValueError(f"ask must be one of {', '.join(ASK_POLICIES)}, not {ask!r}")
    ranked = [s.sense for s in a.ranked]
    top = ranked[0]
    every = sorted(ranked, key=lambda s: s.number)
    may_ask = user is not None and ask != "never"
    if a.case == "single":
        return Decision(top, "wordnet", note="WordNet knows one noun sense")
    if a.case == "one_thing" and not (ask == "always" and may_ask):
        return Decision(top, "wordnet", note="the only sense of the word that is a physical thing")
    if a.case == "no_images":
        if not may_ask:
            return Decision(top, "wordnet", note="no images found for any sense: WordNet's first sense")
        return _gloss_round(every, every, user, Decision(top, "wordnet"),
                            fallback=top, why="no images found for any sense")
    if a.case in ("close", "uncertain") and may_ask:
        other = a.doubt if a.doubt is not None else ranked[1]
        q = sense_question(top, other)
        reply = user.answer(q)
        d = Decision(top, "images", [(q, reply)], note=a.why)
        r = _read(reply, [top, other], every, "choice")
        if r.kind == "sense":
            d.sense, d.decided_by = r.sense, "user"
            return d
        if r.kind == "several":
            return _gloss_round(r.several, every, user, d, fallback=None,
                                why="the answer names several senses")
        if r.kind == "neither":
            rest = [s for s in every if s not in (top, other)]
            if not rest:
                d.sense, d.decided_by = None, "user"
                d.note = "none of WordNet's senses: learned as a plain object"
                return d
            return _gloss_round(rest, every, user, d, fallback=None, why="neither")
        d.note = "no clear answer: the best-scoring sense"
        return d
    if ask == "always" and may_ask:
        q = confirm_question(top)
        reply = user.answer(q)
        d = Decision(top, "images", [(q, reply)])
        r = _read(reply, [top], every, "yes_no")
        if r.kind in ("yes", "any"):
            d.decided_by = "user"
            return d
        if r.kind == "sense":
            d.sense, d.decided_by = r.sense, "user"
            return d
        if r.kind == "several":
            return _gloss_round(r.several, every, user, d, fallback=None,
                                why="the answer names several senses")
        if r.kind in ("no", "neither"):
            rest = [s for s in every if s is not top]
            return _gloss_round(rest, every, user, d, fallback=None, why="not the best-scoring sense")
        d.note = "no clear answer: the best-scoring sense"
        return d
    return Decision(top, "images", note=a.why)


def _gloss_round(listed: Sequence[Sense], every: Sequence[Sense], user: User, d: Decision,
                 fallback: Sense | None, why: str) -> Decision:
    """Read out the glosses; take the one picked or described."""
    q = gloss_question(listed)
    reply = user.answer(q)
    d.asked.append((q, reply))
    r = _read(reply, listed, every, "choice")
    if r.kind == "sense":
        d.sense, d.decided_by = r.sense, "user"
    elif r.kind == "neither":
        d.sense, d.decided_by = None, "user"
        d.note = "none of WordNet's senses: learned as a plain object"
    elif fallback is not None:
        d.sense, d.decided_by = fallback, "default"
        d.note = f"{why}; no clear answer: WordNet's first sense"
    else:
        d.sense, d.decided_by = None, "default"
        d.note = f"{why}; no clear answer: learned as a plain object"
    return d
