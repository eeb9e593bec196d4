#!/usr/bin/env python
"""The thesis's concept-learning experiments (Tables 3.2 and 3.3), with offline images.

Table 3.2: the similarity score of each sense of "pen", colour-histogram baseline
against the network. Table 3.3: the eight objects (drill, durian, nail, pitcher, sponge,
trunk, washer, wrench), small (10 images per query) and large (50) settings, scores per
sense and whether the right sense wins. The shown picture of each object is an offline
one (a clip-art or stamp from Debian's corpora, or an ImageNet photo with --photos),
always left out of the corpus; objects with no offline picture are listed as such (give
one with --object NAME=FILE). The corpus is the captioned clip-art (+ the photos with
--photos). The network and the baseline run in the same process on the same images;
the time per learning of each is printed with their ratio.

    .venv/bin/python bench/bench_learning_thesis.py
    .venv/bin/python bench/bench_learning_thesis.py --photos ../shared/images/imagenet-5x200
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "server"))

from homekb.learning.captions import OPENCLIPART_DIR, TUXPAINT_DIR  # noqa: E402
from homekb.learning.choose import decide  # noqa: E402
from homekb.learning.features import ColourHistogram, EfficientNetLite2  # noqa: E402
from homekb.learning.imagenet import WordNetIdSource, synset_wnid  # noqa: E402
from homekb.learning.learner import Learner, default_source  # noqa: E402
from homekb.learning.sources import MultiSource  # noqa: E402
from homekb.testing.senses import TruthfulSenseUser  # noqa: E402

#: The right sense of each object in the thesis (the senses marked blue in Table 3.3).
TRUTH = {"pen": "pen.n.01", "drill": "drill.n.01", "durian": "durian.n.02", "nail": "nail.n.02",
         "pitcher": "pitcher.n.02", "sponge": "sponge.n.01", "trunk": "trunk.n.02",
         "washer": "washer.n.02", "wrench": "wrench.n.03"}
DRAWN = REPO / "episodes" / "table_3_5" / "images"
#: Offline pictures: Debian clip-art / stamps first, else the project's own drawings (the
#: pictures the Table 3.5 episodes show), then an ImageNet photo of the same sense.
PICTURES = {
    "pen": [OPENCLIPART_DIR / "education" / "pen_01.svg"],
    "drill": [OPENCLIPART_DIR / "tools" / "drill_peterm_.svg"],
    "pitcher": [TUXPAINT_DIR / "household" / "dishes" / "pitcher_small.png"],
    "wrench": [TUXPAINT_DIR / "household" / "tools" / "wrench.png"],
    "durian": [DRAWN / "durian.svg"],
    "nail": [DRAWN / "nail.svg"],
    "sponge": [DRAWN / "sponge.svg"],
    "trunk": [DRAWN / "trunk.svg"],
    "washer": [DRAWN / "washer.png"],
}
PHOTO_SENSE = {"nail": "nail.n.02", "pitcher": "pitcher.n.02", "drill": "power_drill.n.01"}


def picture_for(word: str, photos: Path | None, given: dict[str, Path]) -> Path | None:
    if word in given:
        return given[word]
    for p in PICTURES.get(word, []):
        if p.exists():
            return p
    if photos and word in PHOTO_SENSE:
        found = sorted(photos.glob(f"{synset_wnid(PHOTO_SENSE[word])}_*"))
        if found:
            return found[0]
    return None


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--photos", type=Path, default=None, help="an ImageNet-style folder to add to the corpus")
    ap.add_argument("--data-dir", type=Path, default=REPO / "out" / "bench-learning")
    ap.add_argument("--object", action="append", default=[], metavar="NAME=FILE")
    ap.add_argument("--settings", default="small,large")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    given = {}
    for item in args.object:
        name, _, path = item.partition("=")
        given[name] = Path(path)
    source = default_source(args.data_dir)
    if args.photos:
        source = MultiSource([source, WordNetIdSource(args.photos, name="photos")])
    net = EfficientNetLite2()
    #: method -> (backbone, Learner options): the thesis's method with either backbone, the
    #: centred scores with the thesis's queries, and the default learner (own queries,
    #: evidence, the classifier's view, a picture shows a thing)
    thesis = {"own_queries": False, "classifier": False, "objects_only": False, "min_evidence": 0.0}
    nets = {"baseline": (ColourHistogram(), {"centre": False, **thesis}),
            "network": (net, {"centre": False, **thesis}),
            "centred": (net, {"centre": True, **thesis}),
            "default": (net, {})}
    out = {"objects": {}}
    words = ["pen", "drill", "durian", "nail", "pitcher", "sponge", "trunk", "washer", "wrench"]
    times = {k: 0.0 for k in nets}
    runs = 0
    missing = []
    for word in words:
        pic = picture_for(word, args.photos, given)
        if pic is None:
            missing.append(word)
            continue
        out["objects"][word] = {"picture": str(pic), "settings": {}}
        for setting in args.settings.split(","):
            row = {}
            for key, (bb, options) in nets.items():
                learner = Learner(None, data_dir=args.data_dir, source=source, backbone=bb, images=setting,
                                  **options)
                t = time.perf_counter()
                a = learner.analyse(word, pic)
                times[key] += time.perf_counter() - t
                asm = learner.assess(a)
                # what a user who knows the object makes of the robot's questions, if any
                d = decide(asm, TruthfulSenseUser(TRUTH[word], a.senses), "close")
                alone = decide(asm, None)          # what the robot does with nobody to ask
                row[key] = {"scores": {s.sense.synset: s.score for s in a.scores},
                            "images": {s.sense.synset: s.images for s in a.scores},
                            "evidence": {s.sense.synset: s.evidence for s in a.scores},
                            "mass": {s.sense.synset: s.mass for s in a.scores},
                            "chosen": alone.sense.synset if alone.sense else None, "case": asm.case,
                            "margin": asm.margin,
                            "after_dialog": d.sense.synset if d.sense else None, "questions": len(d.asked),
                            "glosses": {s.sense.synset: s.sense.gloss for s in a.scores}}
            runs += 1
            out["objects"][word]["settings"][setting] = row
    # Table 3.2
    if "pen" in out["objects"]:
        print("Table 3.2: similarity per sense of 'pen' (small setting, 10 images per query)")
        row = out["objects"]["pen"]["settings"].get("small") or next(iter(out["objects"]["pen"]["settings"].values()))
        print(f"  picture: {out['objects']['pen']['picture']}")
        print(f"  {'sense':<58} {'baseline':>9} {'network':>8}  thesis (baseline / ResNet-152)")
        thesis = {"pen.n.01": (0.82, 0.15), "pen.n.02": (0.54, 0.11), "playpen.n.01": (0.70, 0.13),
                  "penitentiary.n.01": (0.22, 0.09), "pen.n.05": (0.12, 0.09)}
        for i, (syn, gloss) in enumerate(row["network"]["glosses"].items(), 1):
            b, n = row["baseline"]["scores"][syn], row["network"]["scores"][syn]
            tb, tn = thesis.get(syn, (None, None))
            print(f"  {i}. {gloss[:54]:<55} {_f(b):>9} {_f(n):>8}  {tb} / {tn}")
        for key in ("baseline", "network"):
            print(f"  {key}: chose {row[key]['chosen']} ({'right' if row[key]['chosen'] == TRUTH['pen'] else 'wrong'})")
    # Table 3.3
    print("\nTable 3.3: similarity per sense, small and large settings (* right sense, > chosen)")
    settings = args.settings.split(",")
    short = {"baseline": "base", "network": "net", "centred": "ctr", "default": "new"}
    head = "".join(f" {s + ' ' + short[k]:>10}" for s in settings for k in nets)
    print(f"  {'object':<8} {'sense':<20}{head}")
    right = {(s, k): 0 for s in settings for k in nets}
    n_obj = 0
    for word in words[1:]:
        if word not in out["objects"]:
            continue
        n_obj += 1
        rows = out["objects"][word]["settings"]
        for syn in rows[settings[0]]["network"]["scores"]:
            cells = ""
            for s in settings:
                for key in nets:
                    r = rows[s][key]
                    mark = ">" if r["chosen"] == syn else " "
                    cells += f" {mark}{_f(r['scores'][syn]):>9}"
            star = "*" if syn == TRUTH[word] else " "
            print(f"  {word:<8} {star}{syn:<19}{cells}")
        for s in settings:
            for key in nets:
                right[(s, key)] += rows[s][key]["chosen"] == TRUTH[word]
    print()
    shown = [w for w in words[1:] if w in out["objects"]]
    for s in settings:
        for key in nets:
            rows = {w: out["objects"][w]["settings"][s][key] for w in shown}
            close = sum(r["case"] in ("close", "uncertain", "no_images") for r in rows.values())
            after = sum(r["after_dialog"] == TRUTH[w] for w, r in rows.items())
            print(f"  {s:<5} {key:<8}: right sense for {right[(s, key)]}/{n_obj} objects; "
                  f"would ask: {close}; with a user who knows the object "
                  f"answering: {after}/{n_obj} right, {sum(r['questions'] for r in rows.values())} questions")
    if missing:
        print(f"  no offline picture for: {', '.join(missing)} (give one with --object NAME=FILE)")
    print(f"  time per learning: baseline {1000 * times['baseline'] / max(1, runs):.0f} ms, network "
          f"{1000 * times['network'] / max(1, runs):.0f} ms, centred {1000 * times['centred'] / max(1, runs):.0f} ms "
          f"(network/baseline {times['network'] / max(times['baseline'], 1e-9):.1f}x, centred/network "
          f"{times['centred'] / max(times['network'], 1e-9):.2f}x; features cached after the first run), "
          f"default {1000 * times['default'] / max(1, runs):.0f} ms (default/centred "
          f"{times['default'] / max(times['centred'], 1e-9):.2f}x)")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(out, indent=1))
    return 0


def _f(x: float | None) -> str:
    return "-" if x is None else f"{x:.2f}"


if __name__ == "__main__":
    sys.exit(main())
