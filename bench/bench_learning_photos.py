#!/usr/bin/env python
"""Sense choice on real photos: EfficientNet-Lite2 against colour histograms and WordNet's
first sense, in one run.

For each photo in an ImageNet-style folder (default ``../shared/images/imagenet-5x200``,
file names ``<WordNet ID>_<id>_<label>.jpg``) whose label word has two or more noun
senses in WordNet (and whose WordNet ID is one of them), the word is learned from that
photo, and the chosen sense is scored against the photo's WordNet ID. The photo itself
is always left out of the corpus ("leave one out"); the stricter protocol "leave the
category out" also removes the other photos of its category. Corpora: the photo folder
alone (answering by images whose synset falls under the queried hypernym), and that
folder together with the offline captioned clip-art (openclipart + tuxpaint).

Printed per corpus and protocol: top-1 accuracy without questions; accuracy and
questions asked with the calibrated margin and a truthful simulated user; the first-sense
baseline; then the margin calibration curves (the margin maximising accuracy - 0.5 x
questions, i.e. ask where the top sense is wrong more often than right).

    .venv/bin/python bench/bench_learning_photos.py                 # everything (~15 min cold)
    .venv/bin/python bench/bench_learning_photos.py --limit 10      # ten words, quick look
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "server"))

from homekb.learning.choose import assess, decide, default_margin  # noqa: E402
from homekb.learning.features import ColourHistogram, EfficientNetLite2, embed_files  # noqa: E402
from homekb.learning.imagenet import WordNetIdSource  # noqa: E402
from homekb.learning.learner import Learner, default_source  # noqa: E402
from homekb.learning.senses import senses_of  # noqa: E402
from homekb.learning.sources import MultiSource  # noqa: E402
from homekb.testing.senses import TruthfulSenseUser  # noqa: E402

DEFAULT_PHOTOS = REPO.parent / "shared" / "images" / "imagenet-5x200"
QUESTION_COST = 0.25    # a question is worth a quarter of a wrong sense (--question-cost)


@dataclass
class Trial:
    photo: str
    word: str
    truth: str
    ranked: list[str]           # senses, best first
    margin: float | None
    case: str
    scores: dict[str, float | None]
    absolute: bool = False      # centred scores: the margin is s1 - s2


def photos_of(folder: Path) -> list[tuple[str, str, str]]:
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


def run_trials(learner: Learner, photos, protocol: str, by_wnid, memo, log) -> list[Trial]:
    trials = []
    cache_senses: dict[str, list] = {}
    for k, (path, word, truth) in enumerate(photos, 1):
        senses = cache_senses.setdefault(word, senses_of(word))
        exclude = {path} if protocol == "leave-one-out" else set(by_wnid[truth])
        a = learner.analyse(word, path, exclude=exclude, senses=senses, memo=memo)
        asm = learner.assess(a)
        trials.append(Trial(path, word, truth, [s.sense.synset for s in asm.ranked], asm.margin, asm.case,
                            {s.sense.synset: s.score for s in a.scores}, learner.centre))
        if k % 50 == 0 or k == len(photos):
            log(f"    {k}/{len(photos)} photos")
    return trials


def oracle_run(trials: list[Trial], senses_for, margin: float) -> tuple[float, int]:
    """Accuracy and questions with a truthful user and the given margin (real decide())."""
    from homekb.learning.scoring import SenseScore

    right, asked = 0, 0
    for t in trials:
        senses = senses_for(t.word)
        by = {s.synset: s for s in senses}
        scores = [SenseScore(by[syn], t.scores[syn], 1 if t.scores[syn] is not None else 0, ()) for syn in by]
        asm = assess(scores, margin, absolute=t.absolute)
        user = TruthfulSenseUser(t.truth, senses)
        d = decide(asm, user, "close")
        asked += len(d.asked)
        right += int(d.sense is not None and d.sense.synset == t.truth)
    return right / max(1, len(trials)), asked


def calibrate(trials: list[Trial], senses_for, cost: float = QUESTION_COST
              ) -> tuple[float, list[tuple[float, float, float]]]:
    """The margin maximising accuracy - cost x question rate (ask where a question fixes
    a wrong sense at least once in 1/cost tries); and the curve."""
    curve = []
    step = 0.0025 if trials and trials[0].absolute else 0.01   # centred scores lie near 0
    for i in range(0, 41):
        m = round(i * step, 4)
        acc, asked = oracle_run(trials, senses_for, m)
        curve.append((m, acc, asked / max(1, len(trials))))
    best = max(curve, key=lambda c: (c[1] - cost * c[2], -c[0]))
    return best[0], curve


def print_run(title: str, run: dict, n: int, n_words: int, images: int, first_sense: float) -> None:
    print(f"\n== corpus {title}: {n} photos, {n_words} words ({images} images per query)")
    print(f"  {'method':<40} {'top-1':>6} {'acc+ask':>8} {'questions':>10} {'margin':>7} {'ms/learn':>9}")
    print(f"  {'WordNet first sense':<40} {first_sense:6.1%} {first_sense:8.1%} {0:>10} {'-':>7} {'-':>9}")
    for r in run.values():
        for which in ("default", "calibrated"):
            label = f"{_method(r)} ({which} margin)"
            print(f"  {label:<40} {r['top1']:6.1%} {r['acc_' + which]:8.1%} "
                  f"{r['questions_' + which]:>5} ({r['questions_' + which] / n:4.0%}) "
                  f"{r['margin_' + which]:7.4f} {r['per_learning_ms']:9.0f}")
    net, hist = run["network"], run["histogram"]
    ctr = run.get("centred", net)
    print(f"  ratios: network/first-sense top-1 {net['top1'] / max(first_sense, 1e-9):.2f}x, "
          f"network/histogram top-1 {net['top1'] / max(hist['top1'], 1e-9):.2f}x, "
          f"centred/plain network top-1 {ctr['top1'] / max(net['top1'], 1e-9):.2f}x; "
          f"photos where no sense found images: {net['no_images']}; only one sense found images: "
          f"{net['one_sense_with_images']}")
    for r in run.values():
        pts = ", ".join(f"{m:.4g}: {a:.1%}/{q:.0%}" for m, a, q in r["curve"][::5])
        print(f"  calibration {_method(r)} (margin: accuracy/asked): {pts}")


def _method(r: dict) -> str:
    return r["backbone"] + (", centred" if r.get("centred") else "")


def resummarise(path: Path, cost: float) -> int:
    data = json.loads(path.read_text())
    cache: dict[str, list] = {}

    def senses_for(word: str):
        return cache.setdefault(word, senses_of(word))

    for title, run in data["runs"].items():
        for r in run.values():
            trials = [Trial(**t) for t in r["trials"]]
            r["margin_calibrated"], r["curve"] = calibrate(trials, senses_for, cost)
            r["acc_calibrated"], r["questions_calibrated"] = oracle_run(trials, senses_for, r["margin_calibrated"])
            r["margin_default"] = default_margin(r["backbone"], r.get("centred", False))
            r["acc_default"], r["questions_default"] = oracle_run(trials, senses_for, r["margin_default"])
        print_run(title.replace("/", ", "), run, data["photos"], data["words"], data.get("images", 10),
                  data["first_sense"])
    print(f"\n(question cost {cost})")
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--photos", type=Path, default=DEFAULT_PHOTOS)
    ap.add_argument("--data-dir", type=Path, default=REPO / "out" / "bench-learning",
                    help="caches (features, rasters, caption index); reused between runs")
    ap.add_argument("--images", type=int, default=10, help="images per query (10: the thesis's small setting)")
    ap.add_argument("--corpora", default="photos,photos+captions")
    ap.add_argument("--protocols", default="leave-one-out,leave-category-out")
    ap.add_argument("--limit", type=int, default=0, help="only the first N words")
    ap.add_argument("--json", type=Path, default=None, help="write every trial and figure here")
    ap.add_argument("--question-cost", type=float, default=QUESTION_COST,
                    help="what a question costs, in wrong senses, for the calibration (default 0.25)")
    ap.add_argument("--from-json", type=Path, default=None,
                    help="re-summarise the trials of an earlier --json run (no learning)")
    args = ap.parse_args()
    if args.from_json:
        return resummarise(args.from_json, args.question_cost)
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
    words = sorted({w for _p, w, _t in photos})
    log(f"{len(photos)} photos of {len(words)} words with >= 2 noun senses; skipped {skipped}")
    senses_cache: dict[str, list] = {}

    def senses_for(word: str):
        return senses_cache.setdefault(word, senses_of(word))

    photo_src = WordNetIdSource(args.photos, name="photos")
    captions = default_source(args.data_dir)
    net = EfficientNetLite2()
    backbones = {"network": net, "histogram": ColourHistogram()}
    #: method -> (backbone, centred): the network with plain and with centred cosines
    hist = backbones["histogram"]
    methods = {"centred": (net, True), "network": (net, False), "histogram-centred": (hist, True),
               "histogram": (hist, False)}
    # Every photo's features first (cached on disk for later runs).
    for name, bb in backbones.items():
        t = time.perf_counter()
        e = embed_files([im.path for im in photo_src.images()], bb,
                        Learner(None, data_dir=args.data_dir, source=photo_src, backbone=bb).cache)
        log(f"{bb.name}: features of {len(e.vectors)} photos ({e.computed} computed, {e.cached} cached, "
            f"{time.perf_counter() - t:.1f}s)")
    results: dict = {"photos": len(photos), "words": len(words), "skipped": skipped, "runs": {},
                     "images": args.images}
    first_sense = sum(senses_for(w)[0].synset == t for _p, w, t in photos) / max(1, len(photos))
    for corpus in args.corpora.split(","):
        source = photo_src if corpus == "photos" else MultiSource([photo_src, captions], name=corpus)
        for protocol in args.protocols.split(","):
            memo: dict = {}
            run = {}
            for name, (bb, centred) in methods.items():
                learner = Learner(None, data_dir=args.data_dir, source=source, backbone=bb, images=args.images,
                                  centre=centred)
                t = time.perf_counter()
                log(f"{corpus} / {protocol} / {name}: learning {len(photos)} words ...")
                trials = run_trials(learner, photos, protocol, by_wnid, memo, log)
                secs = time.perf_counter() - t
                top1 = sum(tr.ranked[0] == tr.truth for tr in trials) / max(1, len(trials))
                no_img = sum(tr.case == "no_images" for tr in trials)
                single = sum(sum(v is not None for v in tr.scores.values()) == 1 for tr in trials)
                m_default = learner.margin
                acc_d, asked_d = oracle_run(trials, senses_for, m_default)
                m_best, curve = calibrate(trials, senses_for, args.question_cost)
                acc_b, asked_b = oracle_run(trials, senses_for, m_best)
                run[name] = {"backbone": bb.name, "centred": centred, "top1": top1, "margin_default": m_default,
                             "acc_default": acc_d, "questions_default": asked_d,
                             "margin_calibrated": m_best, "acc_calibrated": acc_b,
                             "questions_calibrated": asked_b, "no_images": no_img,
                             "one_sense_with_images": single, "seconds": secs,
                             "per_learning_ms": 1000 * secs / max(1, len(trials)), "curve": curve,
                             "trials": [tr.__dict__ for tr in trials]}
            results["runs"][f"{corpus}/{protocol}"] = run
            print_run(f"{corpus}, {protocol}", run, len(photos), len(words), args.images, first_sense)
    results["first_sense"] = first_sense
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(results, indent=1, default=str))
        log(f"wrote {args.json}")
    log("done")
    return 0


if __name__ == "__main__":
    sys.exit(main())
