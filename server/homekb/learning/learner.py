"""Learning a new object concept from its name and a picture (thesis chapter 3).

    name + image -> WordNet noun senses and hypernym chains (senses)
      -> image queries per sense, first three hypernym sets (queries, an ImageSource)
      -> features (a Backbone, cached by content) -> cosine average per sense (scoring)
      -> the sense: by the scores, or a question when the top two are close (choose)
      -> the ontology update, one journaled all-or-nothing change (update)

``Learner.learn`` is the API the CLI (``homekb learn``) and, later, the gRPC learn
endpoint call; progress is reported through a callback as the work goes on.
``Learner.analyse`` is the part without the KB and the user, for the benchmarks.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

from homekb.api import errors
from homekb.api.questions import User
from homekb.kb.knowledge import KnowledgeBase
from homekb.learning.captions import CaptionIndex, FolderRegistry, default_corpora, user_corpus
from homekb.learning.choose import (CLASSIFIER_WEIGHT, IMAGES_ONLY_EVIDENCE, IMAGES_ONLY_MARGIN, MIN_EVIDENCE,
                                    Assessment, Decision, assess, decide, default_margin)
from homekb.learning.classifier import (NEAR_CLASSES, ClassView, covered_classes, sense_mass, sense_nearness, softmax,
                                        top_classes, top_indices, twin_classes)
from homekb.learning.features import (Backbone, EfficientNetLite2, FeatureCache, class_logits, embed_files,
                                      pack_dir)
from homekb.learning.images import LoadedImage, load_image
from homekb.learning.pack import CAPTIONS_SEED
from homekb.learning.queries import HYPERNYM_SETS, images_per_query, queries_for
from homekb.learning.scoring import SenseScore, background_of, score_sense
from homekb.learning.senses import Sense, senses_of
from homekb.learning.sources import TIERS, ImageSource, MultiSource
from homekb.learning.web import WEB_ENV, web_source
from homekb.learning.update import Placement, UpdatePlan, apply_update, parse_where, plan_update

__all__ = ["Learner", "LearnResult", "Analysis", "Progress", "default_source", "learning_dir"]


@dataclass(frozen=True)
class Progress:
    """A step of long work: ``stage`` (senses, search, features, scores, choose, update),
    how far (``done`` of ``total``), and a line for a person."""

    stage: str
    done: int
    total: int
    message: str


ProgressFn = Callable[[Progress], None]


@dataclass
class Analysis:
    """The senses of a word scored against a picture; no KB, no user."""

    word: str
    senses: list[Sense]
    scores: list[SenseScore]
    backbone: str
    images_per_query: int
    queries: int = 0
    images_found: int = 0
    features_computed: int = 0
    features_cached: int = 0
    features_packed: int = 0      # of the cached, from the precomputed pack (pack.py)
    failed_images: dict[str, str] = field(default_factory=dict)
    seconds: float = 0.0
    classified_as: list[tuple[str, float]] = field(default_factory=list)  # the network's top classes
    seen: list[tuple[int, float]] = field(default_factory=list)   # its 30 most probable, by index (benchmarks)

    def to_json(self) -> dict:
        return {"word": self.word, "backbone": self.backbone,
                "classified_as": [{"synset": c, "p": round(p, 4)} for c, p in self.classified_as],
                "images_per_query": self.images_per_query, "queries": self.queries,
                "images_found": self.images_found, "features_computed": self.features_computed,
                "features_cached": self.features_cached,
                "features_packed": self.features_packed, "failed_images": len(self.failed_images),
                "senses": [s.to_json() for s in self.scores], "seconds": round(self.seconds, 3)}


@dataclass
class LearnResult:
    """What learning did: the scores, the case and the dialog, the sense chosen, and the
    ontology update (classes created, the class it hangs from, the instance)."""

    word: str
    image: str
    analysis: Analysis
    assessment: Assessment
    decision: Decision
    update: UpdatePlan
    asserted: int
    message: str

    @property
    def sense(self) -> Sense | None:
        return self.decision.sense

    @property
    def questions(self) -> int:
        return len(self.decision.asked)

    def to_json(self) -> dict:
        return {"word": self.word, "image": self.image, "message": self.message,
                "sense": self.sense.to_json() if self.sense else None,
                "analysis": self.analysis.to_json(), "assessment": self.assessment.to_json(),
                "decision": self.decision.to_json(), "update": self.update.to_json(),
                "asserted": self.asserted}


def learning_dir(data_dir: str | Path) -> Path:
    """Where learning keeps its caches in a KB data directory."""
    return Path(data_dir) / "learning"


def default_source(data_dir: str | Path, web: str | None = None) -> ImageSource:
    """Debian's captioned corpora and the user's folders, indexed in the data directory;
    with ``web`` (or $HOMEKB_WEB_IMAGES) "openverse", a web image search as well (web.py;
    off by default: offline stays the default)."""
    ld = learning_dir(data_dir)
    corpora = default_corpora() + [user_corpus(p) for p in FolderRegistry(ld).folders() if p.is_dir()]
    packs = pack_dir()
    index = CaptionIndex(corpora, cache_file=ld / "captions.json", name="captions",
                         seed_file=packs / CAPTIONS_SEED if packs is not None else None)
    online = web_source(web if web is not None else os.environ.get(WEB_ENV), ld / "web")
    return MultiSource([index, online], name="captions+web") if online is not None else index


class Learner:
    """Learns object concepts into one KB.

    ``source``: where example images come from (default: ``default_source``);
    ``backbone``: the feature extractor (default EfficientNet-Lite2); ``images``: images
    per query, "small" (10), "large" (50) or a number; ``margin``: the margin under
    which the robot asks (default: calibrated for the backbone and the scores); ``ask``:
    "close" (ask when close), "always" (also confirm a clear winner) or "never";
    ``centre``: score by cosines centred on the images found (True; scoring.py says
    why), or by plain cosines as the thesis did (False); default: the backbone's
    ``centre_scores`` (True for the networks, False for the colour histograms).
    ``classifier``: add the network's own 1,000-class view (classifier.py) where the
    backbone has a classifier head; ``own_queries``: each sense's own queries
    (queries.py); ``min_evidence``: below this many (weighted) images a sense is
    uncertain and the robot asks; ``objects_only``: senses that are no physical thing
    rank after those that are (a picture shows a thing).
    """

    def __init__(self, kb: KnowledgeBase | None, *, source: ImageSource | None = None,
                 backbone: Backbone | None = None, data_dir: str | Path | None = None,
                 images: str | int = "small", margin: float | None = None, ask: str = "close",
                 hypernym_sets: int = HYPERNYM_SETS, centre: bool | None = None,
                 classifier: bool = True, own_queries: bool = True,
                 classifier_weight: float = CLASSIFIER_WEIGHT, min_evidence: float | None = None,
                 objects_only: bool = True) -> None:
        if data_dir is None:
            if kb is None:
                raise errors.InvalidArgument("a Learner needs a KB or a data directory")
            data_dir = kb.data_dir
        self.kb = kb
        self.dir = learning_dir(data_dir)
        self.source = source if source is not None else default_source(data_dir)
        self.backbone = backbone or EfficientNetLite2()
        self.n = images_per_query(images)
        self.centre = centre if centre is not None else getattr(self.backbone, "centre_scores", True)
        images_only = not classifier and self.centre and self.backbone.name != "colour-histogram"
        self.margin = margin if margin is not None else (
            IMAGES_ONLY_MARGIN if images_only else default_margin(self.backbone.name, self.centre))
        self.ask = ask
        self.hypernym_sets = hypernym_sets
        self.classifier = classifier
        self.own_queries = own_queries
        self.classifier_weight = classifier_weight
        self.min_evidence = min_evidence if min_evidence is not None else (
            IMAGES_ONLY_EVIDENCE if not classifier else MIN_EVIDENCE)
        self.objects_only = objects_only
        self.cache = FeatureCache(self.dir / "features")
        self.raster_dir = self.dir / "raster"

    # ------------------------------------------------------------------ analysis

    def load(self, image: str | Path) -> LoadedImage:
        """The user's picture, checked (ImageError says what is wrong)."""
        return load_image(image, self.raster_dir)

    def analyse(self, name: str, image: str | Path | LoadedImage, *, progress: ProgressFn | None = None,
                exclude: Iterable[str] = (), senses: list[Sense] | None = None,
                memo: dict | None = None) -> Analysis:
        """Score every noun sense of ``name`` against the picture (sections 3.3-3.4).
        ``exclude``: corpus paths to leave out (the picture itself is always left out,
        by content). ``memo``: a dict the caller keeps to reuse search results across
        calls (the benchmarks learn one word from several photos)."""
        t0 = time.perf_counter()
        say = progress or (lambda p: None)
        shown = image if isinstance(image, LoadedImage) else self.load(image)
        self._prepare(shown)
        senses = senses if senses is not None else senses_of(name)
        say(Progress("senses", len(senses), len(senses),
                     f"'{senses[0].word}' has {len(senses)} noun sense(s) in WordNet"))
        exclude = set(exclude) | {shown.path}
        extra = len(exclude) + 1   # room for the left-out images, filtered below
        plan = [(s, queries_for(s, self.hypernym_sets, own=self.own_queries)) for s in senses]
        total_q = sum(len(sq.queries) for _s, sets in plan for sq in sets)
        found: list[tuple[Sense, list]] = []
        done_q = 0
        paths: list[str] = []
        for s, sets in plan:
            per_set = []
            for sq in sets:
                hits, tiers, fallbacks = [], {}, []
                for q in sq.queries:
                    key = (q, self.n + extra)
                    r = memo.get(key) if memo is not None else None
                    if r is None:
                        r = self.source.search(q, self.n + extra)
                        if memo is not None:
                            memo[key] = r
                    hits.extend(r.hits)
                    fallbacks.append((r, r.fallback))
                    done_q += 1
                    say(Progress("search", done_q, total_q,
                                 f"'{q.text}': {len(r.hits)} image(s)"
                                 + (f" ({r.fallback})" if r.fallback else "")))
                per_set.append([sq, hits, fallbacks])
                paths.extend(h.path for h in hits if h.path not in exclude)
            found.append((s, per_set))
        emb = embed_files([shown.path] + paths, self.backbone, self.cache, self.raster_dir,
                          progress=lambda st, d, t, m: say(Progress(st, d, t, m)), shown=shown)
        shown_vec = emb.vectors.get(shown.path)
        if shown_vec is None:  # the picture itself could not be embedded
            raise errors.InvalidArgument(f"cannot compute features of {shown.path}: "
                                         f"{emb.failed.get(shown.path, 'unknown error')}")
        same = {p for p, sha in emb.sha256.items() if sha == shown.sha256}
        scores = []
        n_images = 0
        rows_of = []
        for s, per_set in found:
            rows = []
            for sq, hits, fallbacks in per_set:
                # Each query keeps its first n usable images (the picture itself is never one).
                kept, by_query = [], {}
                for r, _fb in fallbacks:
                    good = [h for h in r.hits if h.path in emb.vectors and h.path not in same
                            and h.path not in exclude][:self.n]
                    by_query[r.query.text] = good
                    kept.extend(good)
                fb = _worst([_fallback_of(g) for g in by_query.values()])
                tiers: dict[str, int] = {}
                for h in kept:
                    tiers[h.tier] = tiers.get(h.tier, 0) + 1
                rows.append((sq.hypernym, tuple(by_query), _dedupe(kept), fb, tiers))
            rows_of.append((s, rows))
        if self.own_queries:
            rows_of = _own_images_are_theirs(rows_of)
        background = None
        if self.centre:
            used = {h.path for _s, rows in rows_of for row in rows for h in row[2]}
            background = background_of([emb.vectors[p] for p in sorted(used)])
        shared: dict[str, int] = {}
        for _s, rows in rows_of:
            for p in {h.path for row in rows for h in row[2]}:
                shared[p] = shared.get(p, 0) + 1
        probs = None
        head = self.cache.classifier(self.backbone) if self.classifier else None
        if head is not None:
            probs = softmax(class_logits(shown_vec, head))
            seen = top_indices(probs, NEAR_CLASSES)
            twins = twin_classes(head[0])
        for s, rows in rows_of:
            view = None
            if probs is not None:
                view = ClassView(len(covered_classes(s.synset, twins)), sense_mass(probs, s.synset, twins),
                                 sense_nearness(seen, s.synset))
            sc = score_sense(s, shown_vec, rows, emb.vectors, background, shared, view)
            n_images += sc.images
            scores.append(sc)
        say(Progress("scores", len(scores), len(scores), "; ".join(
            f"sense {sc.sense.number}: {'-' if sc.score is None else f'{sc.score:.3f}'}" for sc in scores)))
        return Analysis(word=senses[0].word, senses=senses, scores=scores, backbone=self.backbone.name,
                        images_per_query=self.n, queries=total_q, images_found=n_images,
                        features_computed=emb.computed, features_cached=emb.cached, features_packed=emb.packed,
                        failed_images={p: m for p, m in emb.failed.items() if p != shown.path},
                        seconds=time.perf_counter() - t0,
                        classified_as=top_classes(probs, 3) if probs is not None else [],
                        seen=top_indices(probs, 30) if probs is not None else [])

    def _prepare(self, shown: LoadedImage) -> None:
        """The picture needs the network (its features are in no cache): start loading
        it now, so torch's import overlaps WordNet's and the image search."""
        prepare = getattr(self.backbone, "prepare", None)
        if prepare is not None and self.cache.get(self.backbone.key, shown.sha256) is None:
            prepare()

    def assess(self, analysis: Analysis) -> Assessment:
        """The case of section 3.5.1 for these scores, with this learner's margin."""
        return assess(analysis.scores, self.margin, absolute=self.centre,
                      classifier_weight=self.classifier_weight if self.classifier else 0.0,
                      min_evidence=self.min_evidence, objects_only=self.objects_only)

    # ------------------------------------------------------------------ learning

    def learn(self, name: str, image: str | Path, where: str | None = None, user: User | None = None,
              progress: ProgressFn | None = None,
              on_scores: Callable[[Analysis, Assessment], None] | None = None) -> LearnResult:
        """Learn ``name`` from ``image``: choose its sense (asking ``user`` when the top two
        are close), then add its classes and an instance (at ``where``, e.g. "on the
        sideboard") as one journaled change. Bad input (an unknown word, a missing,
        oversized or non-image file, a place the KB does not know) raises before anything
        is written; so does a change that would make the KB inconsistent. ``on_scores``
        is told the scored senses before any question (the gRPC Learn service streams them)."""
        if self.kb is None:
            raise errors.InvalidArgument("learning needs a knowledge base")
        say = progress or (lambda p: None)
        senses = senses_of(name)                 # UnknownWord first: cheapest
        shown = self.load(image)                 # ImageError
        self._prepare(shown)
        placement: Placement | None = parse_where(self.kb, where) if where else None
        analysis = self.analyse(name, shown, progress=progress, senses=senses)
        a = self.assess(analysis)
        say(Progress("choose", 0, 1, f"case: {a.case}"
                     + (f" (margin {a.margin:.3f}, asking below {a.threshold:.3f})" if a.margin is not None else "")))
        if on_scores is not None:
            on_scores(analysis, a)
        d = decide(a, user, self.ask)
        say(Progress("choose", 1, 1, f"sense: {d.sense.synset if d.sense else 'none'} (by {d.decided_by})"))
        plan = plan_update(self.kb, analysis.word, d.sense, placement)
        say(Progress("update", 0, 1, f"writing {len(plan.classes)} class(es) and the instance"))
        n = apply_update(self.kb, plan)   # the progress call above is the last chance to stop
        say(Progress("update", 1, 1, f"{len(plan.classes)} new class(es), instance {plan.instance}"))
        return LearnResult(word=analysis.word, image=str(image), analysis=analysis, assessment=a,
                           decision=d, update=plan, asserted=n, message=_report(plan, d))


def _own_images_are_theirs(rows_of: list) -> list:
    """An image a sense's own queries found shows that sense (a redbreast for robin.n.01):
    it is dropped from the other senses' hypernym sets, where it came in as "a kind of
    thrush" and would make two senses that share their hypernyms tie."""
    own = {s.synset: {h.path for h in rows[0][2]} for s, rows in rows_of if rows}
    out = []
    for s, rows in rows_of:
        theirs = set().union(*(p for syn, p in own.items() if syn != s.synset)) - own.get(s.synset, set())
        kept_rows = rows[:1]
        for hyp, queries, hits, fb, _tiers in rows[1:]:
            hits = [h for h in hits if h.path not in theirs]
            tiers: dict[str, int] = {}
            for h in hits:
                tiers[h.tier] = tiers.get(h.tier, 0) + 1
            kept_rows.append((hyp, queries, hits, fb if hits else "nothing found", tiers))
        out.append((s, kept_rows))
    return out


def _worst(fallbacks: list[str | None]) -> str | None:
    order = [None, "hypernym alone", "kinds of the hypernym", "nothing found"]
    return max(fallbacks, key=lambda f: order.index(f) if f in order else 0) if fallbacks else "nothing found"


def _fallback_of(hits: list) -> str | None:
    """What a query's kept images fell back to (None: all matched its words)."""
    if not hits:
        return "nothing found"
    worst = max(TIERS.index(h.tier) for h in hits)
    return [None, "hypernym alone", "kinds of the hypernym"][worst]


def _dedupe(hits: list) -> list:
    seen, out = set(), []
    for h in hits:
        if h.path not in seen:
            seen.add(h.path)
            out.append(h)
    return out


def _report(plan: UpdatePlan, d: Decision) -> str:
    """The robot's closing sentence (thesis 3.5.2, dialog type 2): what it saved and a
    one-word description."""
    parent = plan.attached_to.label if plan.attached_to else "object"
    what = d.sense.chain[0].name if d.sense is not None and d.sense.chain else parent
    where = f", {plan.placement.said}" if plan.placement else ""
    if not plan.classes:
        return f"I saved the {plan.word}{where}: it is a {plan.attached_to.label if plan.attached_to else 'thing'}."
    if d.sense is None:
        return f"I saved the {plan.word}{where} as an object."
    return f"I saved the {plan.word}{where}: it is a kind of {what}."
