#!/usr/bin/env python
"""Sense choice on real photos the corpus has never seen: leave-category-out first.

For each photo in an ImageNet-style folder (default ``../shared/images/imagenet-5x200``,
file names ``<WordNet ID>_<id>_<label>.jpg``) whose label word has two or more noun
senses in WordNet (and whose WordNet ID is one of them), the word is learned from that
photo and the chosen sense is scored against the photo's WordNet ID.

Protocols: ``leave-category-out`` (the headline: every photo of the photo's category is
left out of the corpus, so the corpus never holds the thing being learned, as for a
robot shown something new) and ``leave-one-out`` (only the photo itself is left out; the
other four of its category stay, which flatters the method). Corpora: ``photos+captions``
(the photo folder, answering by the synsets under a queried one, and the captioned
clip-art) and ``photos``.

Every photo is analysed once per corpus and protocol (features, similarity per sense,
evidence, the classifier's mass under each sense); the decisions are then made by the real
``choose.assess`` / ``choose.decide`` with a truthful simulated user, for each method:

* ``images``: similarity and evidence only (the classifier's view off);
* ``images+classifier``: the classifier's mass added (the default learner).

Printed per method, for all photos and split into photos whose true sense covers at
least one of the network's 1,000 ImageNet classes ("known to the network") and those
whose sense does not: right with no question (top-1), right after questions, learnings
that asked, clear-but-wrong (no question asked and wrong); first with the defaults in
choose.py, then with the margin, classifier weight, evidence threshold, nearness weight
and the margin's widening where the network recognises no sense calibrated on the other
half of the words (2 folds) and word-out (each word's figures come from parameters chosen
on the other words: the test photo's category never tunes its own decision). The
calibration maximises right after asking - 0.25 x asked - 1.0 x clear-but-wrong
(``--question-cost``, ``--wrong-cost``). Then why each learning asks or goes wrong, by
kind. Then the time of one learning cold (empty feature cache) and warm.

    .venv/bin/python bench/bench_learning_photos.py --json out/bench-learning/photos.json
    .venv/bin/python bench/bench_learning_photos.py --limit 10          # ten words, quick look
    .venv/bin/python bench/bench_learning_photos.py --from-json out/bench-learning/photos.json
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "server"))

from homekb.learning.choose import (CLASSIFIER_WEIGHT, IMAGES_ONLY_EVIDENCE, IMAGES_ONLY_MARGIN,  # noqa: E402
                                    MIN_EVIDENCE, NEAR_WEIGHT, UNSEEN_EXTRA, assess, decide, default_margin)
from homekb.learning.classifier import ClassView, covered_classes, sense_nearness, twin_classes  # noqa: E402
from homekb.learning.features import PACK_ENV, EfficientNetLite2, embed_files  # noqa: E402
from homekb.learning.imagenet import WordNetIdSource  # noqa: E402
from homekb.learning.learner import Learner, default_source  # noqa: E402
from homekb.learning.scoring import SenseScore  # noqa: E402
from homekb.learning.senses import senses_of  # noqa: E402
from homekb.learning.sources import MultiSource  # noqa: E402
from homekb.testing.senses import TruthfulSenseUser  # noqa: E402

DEFAULT_PHOTOS = REPO.parent / "shared" / "images" / "imagenet-5x200"
QUESTION_COST = 0.25    # a question is worth a quarter of a wrong sense (--question-cost)
WRONG_COST = 1.0        # a wrong sense chosen without a question costs this much more (--wrong-cost)
MARGINS = [round(0.005 * i, 4) for i in range(0, 21)]
WEIGHTS = [0.0, 0.5, 1.0, 2.0]
EVIDENCE = [2.0, 3.0, 5.0]
NEARS = [0.0, 0.3, 0.5, 1.0]
UNSEENS = (0.0, 0.02, 0.04, 0.06)   # the margin's widening where the network recognises no sense


@dataclass
class Trial:
    photo: str
    word: str
    truth: str
    known: bool                  # the true sense covers ImageNet classes
    senses: dict                 # synset -> {"score", "images", "evidence", "covers", "mass", "near"}
    seen: list = None            # the network's 30 most probable classes, [index, p]  # type: ignore[assignment]


def photos_of(folder: Path):
    """(path, word, true synset) for the photos whose word has >= 2 noun senses incl. the truth."""
    src = WordNetIdSource(folder)
    out, skipped = [], defaultdict(int)
    for im in src.images():
        word = im.label
        try:
            senses = senses_of(word.replace("_", " "))
        except Exception:  # noqa: BLE001 - a label WordNet does not know ("cup_or_mug")
            skipped["label not a WordNet noun"] += 1
            continue
        if len(senses) < 2:
            skipped["one sense"] += 1
            continue
        if im.synset not in {s.synset for s in senses}:
            skipped["true synset not a sense of the label"] += 1
            continue
        out.append((im.path, word.replace("_", " "), im.synset))
    return out, dict(skipped)


def analyse_all(learner: Learner, photos, protocol: str, by_wnid, memo, log) -> list[Trial]:
    trials = []
    for k, (path, word, truth) in enumerate(photos, 1):
        senses = senses_for(word)
        exclude = {path} if protocol == "leave-one-out" else set(by_wnid[truth])
        a = learner.analyse(word, path, exclude=exclude, senses=senses, memo=memo)
        trials.append(Trial(path, word, truth, bool(covered_classes(truth)), {
            s.sense.synset: {"score": s.score, "images": s.images, "evidence": s.evidence,
                             "covers": s.view.covers if s.view else 0, "mass": s.mass,
                             "near": s.view.near if s.view else None}
            for s in a.scores}, [list(x) for x in a.seen]))
        if k % 50 == 0 or k == len(photos):
            log(f"    {k}/{len(photos)} photos")
    return trials


def blinded(t: Trial) -> Trial:
    """The trial as if the network had never been taught the photo's sense: the classes
    that speak for the true sense (those under it and their twins, classifier.py) are
    taken out of its output (the rest renormalised), so the true sense covers no class,
    and neither does another sense whose classes were all among them. The photo folder's
    senses all cover ImageNet classes; this is how the benchmark measures photos whose
    sense the network does not know. Without the twins the network would still know the
    thing under its twin's name (ImageNet's "sunglass" class holds sunglasses photos)."""
    twins = network_twins()
    m_truth = t.senses[t.truth]["mass"] or 0.0
    rest = max(1e-9, 1.0 - m_truth)
    under = set(covered_classes(t.truth, twins))
    p_seen = {int(i): p for i, p in (t.seen or [])}
    seen = [(int(i), p / rest) for i, p in (t.seen or []) if int(i) not in under]
    senses = {}
    for syn, v in t.senses.items():
        v = dict(v)
        if syn == t.truth:
            v["covers"], v["mass"] = 0, None
        elif v["mass"] is not None:
            own = set(covered_classes(syn, twins))
            left = own - under
            if not left:
                v["covers"], v["mass"] = 0, None
            else:
                # what it loses: all of the truth's mass where it covers all the truth's
                # classes (an ancestor), else the part of it among the 30 classes kept
                inside = m_truth if under <= own else sum(p_seen.get(i, 0.0) for i in own & under)
                v["covers"], v["mass"] = len(left), max(0.0, v["mass"] - inside) / rest
        if t.seen:
            v["near"] = sense_nearness(seen, syn)
        senses[syn] = v
    return Trial(t.photo, t.word, t.truth, False, senses, [list(x) for x in seen])


_TWINS: list = []


def network_twins():
    """The network's twin classes (classifier.twin_classes), from its head, loaded once."""
    if not _TWINS:
        _TWINS.append(twin_classes(EfficientNetLite2().classifier_weights()[0]))
    return _TWINS[0]


_SENSES: dict[str, list] = {}


def senses_for(word: str):
    if word not in _SENSES:
        _SENSES[word] = senses_of(word)
    return _SENSES[word]


_SCORES: dict[int, list[SenseScore]] = {}
_DECIDED: dict[tuple, tuple[bool, bool, bool]] = {}


def outcome(t: Trial, margin: float, weight: float, evidence: float, near: float = 0.0,
            unseen: float = 0.0) -> tuple[bool, bool, bool]:
    """(right with no question, right after questions, asked) by the real assess/decide.
    The dialog depends only on the case and the senses it names: it is kept per trial."""
    senses = senses_for(t.word)
    scores = _SCORES.get(id(t))
    if scores is None:
        scores = _SCORES[id(t)] = [
            SenseScore(s, t.senses[s.synset]["score"], t.senses[s.synset]["images"], (),
                       evidence=t.senses[s.synset]["evidence"],
                       view=ClassView(t.senses[s.synset]["covers"], t.senses[s.synset]["mass"],
                                      t.senses[s.synset].get("near")))
            for s in senses]
    a = assess(scores, margin, absolute=True, classifier_weight=weight, min_evidence=evidence,
               objects_only=True, near_weight=near, unseen_extra=unseen)
    key = (id(t), a.case, a.ranked[0].sense.synset, a.ranked[1].sense.synset if len(a.ranked) > 1 else None,
           a.doubt.synset if a.doubt else None)
    if key not in _DECIDED:
        alone = decide(a, None)
        d = decide(a, TruthfulSenseUser(t.truth, senses), "close")
        _DECIDED[key] = (alone.sense is not None and alone.sense.synset == t.truth,
                         d.sense is not None and d.sense.synset == t.truth, bool(d.asked))
    return _DECIDED[key]


def figures(rows: list[tuple[bool, bool, bool]]) -> dict:
    n = max(1, len(rows))
    return {"n": len(rows), "top1": sum(r[0] for r in rows) / n, "after": sum(r[1] for r in rows) / n,
            "asked": sum(r[2] for r in rows) / n,
            "clear_wrong": sum((not r[2]) and not r[1] for r in rows) / n}


def word_folds(words) -> dict[str, int]:
    """Two halves of the words, alternately in sorted order: fold 0 and fold 1."""
    return {w: i % 2 for i, w in enumerate(sorted(set(words)))}


def evaluate(trials: list[Trial], weights: list[float], nears: list[float], cost: float,
             unseens: tuple[float, ...] = (0.0,), wrong_cost: float = 0.0) -> dict:
    """Calibrated figures, all / known / unknown to the network: ``split`` (parameters
    chosen on one half of the words, figures of the other half, and the other way round:
    a photo's word never tunes its own decision, nor does any word of its half) and
    ``word_out`` (parameters chosen on all the other words)."""
    grid = [(m, w, e, n, u) for m in MARGINS for w in weights for e in EVIDENCE for n in nears for u in unseens]
    by_word: dict[str, list[int]] = defaultdict(list)
    for i, t in enumerate(trials):
        by_word[t.word].append(i)
    fold = word_folds(by_word)
    # outcomes per configuration, per trial
    table = {cfg: [outcome(t, *cfg) for t in trials] for cfg in grid}

    def utility(cfg, idx):
        rows = [table[cfg][i] for i in idx]
        return (sum(r[1] for r in rows) - cost * sum(r[2] for r in rows)
                - wrong_cost * sum((not r[2]) and not r[1] for r in rows))

    def best_of(score):
        return max(grid, key=lambda c: (score(c), -c[0], -c[2], -c[3], -c[4]))

    per_word = {c: {w: utility(c, idx) for w, idx in by_word.items()} for c in grid}
    total = {c: sum(per_word[c].values()) for c in grid}
    chosen: list[tuple[bool, bool, bool]] = [None] * len(trials)  # type: ignore[list-item]
    picks: dict = defaultdict(int)
    for word, idx in by_word.items():
        best = best_of(lambda c: total[c] - per_word[c][word])
        picks[best] += 1
        for i in idx:
            chosen[i] = table[best][i]
    halves: list[tuple[bool, bool, bool]] = [None] * len(trials)  # type: ignore[list-item]
    tuned = {}
    fold_params: dict[int, tuple] = {}
    for f in (0, 1):
        best = best_of(lambda c: sum(u for w, u in per_word[c].items() if fold[w] != f))
        tuned[f"tuned on fold {1 - f}, reported on fold {f}"] = list(best)
        fold_params[f] = best
        for word, idx in by_word.items():
            if fold[word] == f:
                for i in idx:
                    halves[i] = table[best][i]
    overall = best_of(lambda c: total[c])

    def split(rows):
        return {"all": figures(rows),
                "known": figures([r for r, t in zip(rows, trials) if t.known]),
                "unknown": figures([r for r, t in zip(rows, trials) if not t.known])}

    return {"split": split(halves), "split_params": tuned, "fold_params": fold_params, "word_out": split(chosen),
            "picks": {str(k): v for k, v in sorted(picks.items(), key=lambda x: -x[1])[:3]},
            "all_words_best": list(overall), "all_words_best_figures": split(table[overall])}


def print_method(name: str, default: dict, ev: dict) -> None:
    print(f"  {name}")
    print(f"    {'parameters':<40} {'photos':<8} {'n':>4} {'no question':>12} {'after asking':>13} "
          f"{'asked':>6} {'clear-but-wrong':>16}")

    def line(label, f):
        for part in ("all", "known", "unknown"):
            x = f[part]
            print(f"    {label:<40} {part:<8} {x['n']:>4} {x['top1']:>12.1%} {x['after']:>13.1%} "
                  f"{x['asked']:>6.1%} {x['clear_wrong']:>16.1%}")
            label = ""

    line("defaults (choose.py)", default)
    line("calibrated on the other half (2 folds)", ev["split"])
    line("calibrated word-out", ev["word_out"])
    m, w, e, n, u = ev["all_words_best"]
    line(f"best on all words (m {m} w {w} e {e} n {n} u {u})", ev["all_words_best_figures"])
    print(f"    2-fold parameters (margin, weight, evidence, near, unseen extra): {ev['split_params']}")
    print(f"    word-out picks (margin, weight, evidence, near, unseen extra): {ev['picks']}")


def _assessed(t: Trial, margin: float, weight: float, evidence: float, near: float, unseen: float):
    outcome(t, margin, weight, evidence, near, unseen)
    return assess(_SCORES[id(t)], margin, absolute=True, classifier_weight=weight, min_evidence=evidence,
                  objects_only=True, near_weight=near, unseen_extra=unseen)


def why(t: Trial, margin: float, weight: float, evidence: float, near: float, unseen: float) -> str | None:
    """What kind of case a trial is, where it asks or goes wrong (None: right, no question):
    the question's reason, or what ranked the wrong sense first."""
    a = _assessed(t, margin, weight, evidence, near, unseen)
    r = outcome(t, margin, weight, evidence, near, unseen)
    if r[0] and not r[2]:
        return None
    if r[2]:
        if a.case == "uncertain":
            return "asked: too few images of a sense"
        if a.case == "no_images":
            return "asked: no images for any sense"
        x, y = a.ranked[0], a.ranked[1]
        if x.score is not None and x.score == y.score and x.weight_of_evidence == y.weight_of_evidence:
            return "asked: the top two got the same images"
        return "asked: close" + (", the top sense right" if r[0] else ", the top sense wrong")
    top = a.ranked[0]
    truth = next(s for s in a.ranked if s.sense.synset == t.truth)
    if top.mass:
        kind = "the network's classes under the wrong sense"
    elif truth.rank_score >= top.rank_score:
        kind = "the nearness outweighed the images"
    elif truth.score is None:
        kind = "no images for the true sense"
    else:
        kind = "the images favour the wrong sense"
    return f"clear-but-wrong: {kind}"


def print_kinds(trials: list[Trial], cfg_of, title: str) -> None:
    """The asked and wrong cases by kind, known and blinded, and the blinded photos by how
    many classes the blinding took (a broad sense loses its whole subtree); ``cfg_of``:
    a trial's (margin, weight, evidence, near, unseen extra)."""
    print(f"    why each learning asks or goes wrong, {title}:")
    for part, rows in (("known", [t for t in trials if t.known]), ("unknown", [t for t in trials if not t.known])):
        counts: dict[str, list[str]] = defaultdict(list)
        for t in rows:
            k = why(t, *cfg_of(t))
            if k:
                counts[k].append(t.word)
        for k, words in sorted(counts.items(), key=lambda kv: (kv[0].startswith("asked"), -len(kv[1]))):
            named = ", ".join(f"{w} x{n}" if n > 1 else w for w, n in sorted(
                ((w, words.count(w)) for w in set(words)), key=lambda x: -x[1]))
            print(f"      {part:<8} {len(words) / max(1, len(rows)):6.1%} {k}"
                  + (f" ({named})" if k.startswith("clear") else ""))
    blind = [t for t in trials if not t.known]
    groups: dict[str, list] = defaultdict(list)
    for t in blind:
        k = len(covered_classes(t.truth, network_twins()))
        groups["1 class" if k == 1 else "2-5 classes" if k <= 5 else "> 5 classes"].append(outcome(t, *cfg_of(t)))
    for g in ("1 class", "2-5 classes", "> 5 classes"):
        f = figures(groups[g])
        print(f"      blinded, the true sense covering {g:<11}: n {f['n']:>3}, no question {f['top1']:.1%}, "
              f"after asking {f['after']:.1%}, asked {f['asked']:.1%}, clear-but-wrong {f['clear_wrong']:.1%}")


def summarise(runs: dict, cost: float, wrong_cost: float = 0.0) -> dict:
    out = {}
    for title, data in runs.items():
        measured = [Trial(**t) for t in data["trials"]]
        known = [t for t in measured if t.known]
        # photos whose sense the network does not know: as measured, plus every known one
        # with the network blinded to its sense (``blinded``)
        trials = measured + [blinded(t) for t in known]
        print(f"\n== {title}: {len(measured)} photos of {len({t.word for t in trials})} words; "
              f"{len(known)} known to the network; 'unknown' rows: "
              f"{len(measured) - len(known)} measured + {len(known)} with the network blinded to "
              f"the true sense")
        first = [senses_for(t.word)[0].synset == t.truth for t in measured]
        print(f"  WordNet's first sense: {sum(first) / max(1, len(first)):.1%}")
        fold = word_folds(t.word for t in measured)
        print(f"  folds: {sum(1 for v in fold.values() if v == 0)} words in fold 0, "
              f"{sum(1 for v in fold.values() if v == 1)} in fold 1 (alternate words in sorted order)")
        res = {}
        for name, weights, nears, unseens, dw, dn, du, dm, de in (
                ("images", [0.0], [0.0], (0.0,), 0.0, 0.0, 0.0, IMAGES_ONLY_MARGIN, IMAGES_ONLY_EVIDENCE),
                ("images+classifier", WEIGHTS, NEARS, UNSEENS, CLASSIFIER_WEIGHT, NEAR_WEIGHT, UNSEEN_EXTRA,
                 default_margin("efficientnet-lite2", True), MIN_EVIDENCE)):
            rows = [outcome(t, dm, dw, de, dn, du) for t in trials]
            default = {"all": figures(rows), "known": figures([r for r, t in zip(rows, trials) if t.known]),
                       "unknown": figures([r for r, t in zip(rows, trials) if not t.known])}
            ev = evaluate(trials, weights, nears, cost, unseens, wrong_cost)
            print_method(f"{name} (defaults: margin {dm}, weight {dw}, evidence {de}, near {dn}, "
                         f"unseen extra {du})", default, ev)
            if weights != [0.0]:
                print_kinds(trials, lambda t: (dm, dw, de, dn, du), "the defaults")
                print_kinds(trials, lambda t: ev["fold_params"][fold[t.word]], "2 folds (each word with the "
                            "parameters tuned on the other half)")
            ev.pop("fold_params")
            res[name] = {"default": default, **ev}
        out[title] = res
    return out


def time_learning(photo: tuple[str, str, str], log, packs: bool = True) -> dict:
    """One learning cold in a fresh process and a new data directory, then the same again
    warm in that process (features cached), as a robot's first learning after start. The
    source is the default offline one (the caption index), as a robot has. ``packs``: with
    the precomputed features and caption index of ``homekb images precompute`` where this
    machine has them (pack.py), or with none (everything computed: truly cold)."""
    path, word, _truth = photo
    tmp = Path(tempfile.mkdtemp(prefix="bench-learning-cold-"))
    env = dict(os.environ)
    if not packs:
        env[PACK_ENV] = "off"
    try:
        t = time.perf_counter()
        proc = subprocess.run([sys.executable, __file__, "--cold-child", str(path), word, str(tmp)],
                              capture_output=True, text=True, env=env, timeout=1800)
        wall = time.perf_counter() - t
        if proc.returncode != 0:
            log(f"  cold learning failed: {proc.stderr.strip()[-500:]}")
            return {}
        times = json.loads(proc.stdout.strip().splitlines()[-1])
        times["process"] = wall
        log(f"  {'with' if packs else 'without'} the precomputed pack: cold learning of '{word}' "
            f"{times['cold']:.2f} s in a fresh process ({wall:.1f} s with Python's start and imports; "
            f"{times['computed']} features computed, {times['packed']} from the pack); "
            f"warm {times['warm']:.2f} s")
        return times
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def cold_child(path: str, word: str, data_dir: str) -> int:
    """The fresh process of ``time_learning``: prints its times as one JSON line."""
    t = time.perf_counter()
    learner = Learner(None, data_dir=data_dir)
    out = {"setup": time.perf_counter() - t}
    for run in ("cold", "warm"):
        t = time.perf_counter()
        a = learner.analyse(word, path)
        learner.assess(a)
        out[run] = time.perf_counter() - t
        if run == "cold":
            out.update(computed=a.features_computed, packed=a.features_packed, cached=a.features_cached)
    print(json.dumps(out))
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--photos", type=Path, default=DEFAULT_PHOTOS)
    ap.add_argument("--data-dir", type=Path, default=REPO / "out" / "bench-learning",
                    help="caches (features, rasters, caption index); reused between runs")
    ap.add_argument("--images", type=int, default=10, help="images per query (10: the thesis's small setting)")
    ap.add_argument("--corpora", default="photos+captions")
    ap.add_argument("--protocols", default="leave-category-out")
    ap.add_argument("--limit", type=int, default=0, help="only the first N words")
    ap.add_argument("--json", type=Path, default=None, help="write every trial and figure here")
    ap.add_argument("--question-cost", type=float, default=QUESTION_COST,
                    help="what a question costs, in wrong senses, for the calibration (default 0.25)")
    ap.add_argument("--wrong-cost", type=float, default=WRONG_COST,
                    help="what a clear-but-wrong learning costs beyond being wrong, for the calibration "
                         f"(default {WRONG_COST})")
    ap.add_argument("--from-json", type=Path, default=None,
                    help="re-summarise the trials of an earlier --json run (no learning)")
    ap.add_argument("--no-timing", action="store_true", help="skip the cold / warm learning times")
    ap.add_argument("--timing-only", action="store_true", help="only the cold / warm learning times")
    ap.add_argument("--cold-child", nargs=3, metavar=("PHOTO", "WORD", "DATA_DIR"), help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.cold_child:
        return cold_child(*args.cold_child)
    if args.from_json:
        data = json.loads(args.from_json.read_text())
        summarise(data["runs"], args.question_cost, args.wrong_cost)
        return 0
    if not args.photos.is_dir():
        print(f"no photo folder {args.photos}: pass --photos DIR", file=sys.stderr)
        return 2
    t0 = time.perf_counter()

    def log(msg: str) -> None:
        print(f"[{time.perf_counter() - t0:7.1f}s] {msg}", flush=True)

    photos, skipped = photos_of(args.photos)
    if args.limit:
        words = sorted({w for _p, w, _t in photos})[:args.limit]
        photos = [p for p in photos if p[1] in words]
    by_wnid = defaultdict(list)
    for p, _w, t in photos:
        by_wnid[t].append(p)
    log(f"{len(photos)} photos of {len({w for _p, w, _t in photos})} words with >= 2 noun senses; "
        f"skipped {skipped}")
    if args.timing_only:
        log("timing one learning, cold (a fresh process, a new data directory) then warm:")
        for packs in (True, False):
            time_learning(photos[0], log, packs=packs)
        return 0
    photo_src = WordNetIdSource(args.photos, name="photos")
    net = EfficientNetLite2()
    t = time.perf_counter()
    e = embed_files([im.path for im in photo_src.images()], net,
                    Learner(None, data_dir=args.data_dir, source=photo_src, backbone=net).cache)
    log(f"{net.name}: features of {len(e.vectors)} photos ({e.computed} computed, {e.cached} cached, "
        f"{time.perf_counter() - t:.1f}s)")

    def source_for(corpus: str, data_dir: Path):
        if corpus == "photos":
            return photo_src
        return MultiSource([photo_src, default_source(data_dir)], name=corpus)

    results: dict = {"photos": len(photos), "skipped": skipped, "images": args.images, "runs": {}}
    for corpus in ([] if args.timing_only else args.corpora.split(",")):
        source = source_for(corpus, args.data_dir)
        for protocol in args.protocols.split(","):
            learner = Learner(None, data_dir=args.data_dir, source=source, backbone=net, images=args.images)
            t = time.perf_counter()
            log(f"{corpus} / {protocol}: analysing {len(photos)} photos ...")
            trials = analyse_all(learner, photos, protocol, by_wnid, {}, log)
            secs = time.perf_counter() - t
            log(f"  {1000 * secs / max(1, len(trials)):.0f} ms per learning (features mostly cached)")
            results["runs"][f"{corpus}, {protocol}"] = {"trials": [tr.__dict__ for tr in trials],
                                                       "ms_per_learning": 1000 * secs / max(1, len(trials))}
    if results["runs"]:
        results["figures"] = summarise(results["runs"], args.question_cost, args.wrong_cost)
    if not args.no_timing and photos:
        log("timing one learning, cold (a fresh process, a new data directory) then warm:")
        results["timing"] = {"packed": time_learning(photos[0], log, packs=True),
                             "unpacked": time_learning(photos[0], log, packs=False)}
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(results, indent=1, default=str))
        log(f"wrote {args.json}")
    log("done")
    return 0


if __name__ == "__main__":
    sys.exit(main())
