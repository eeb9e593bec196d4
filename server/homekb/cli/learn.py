"""``homekb learn`` and ``homekb images``: concept learning from the command line.

``learn`` runs the learner on a local KB, or with --server the server's Learn service,
and prints both in one layout (``_Report``); ``images`` maintains and searches the
offline image corpora the learner draws its example images from.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, TextIO

from homekb.api import errors
from homekb.api.questions import User
from homekb.api.vocab import short_iri
from homekb.cli.common import (EXIT_OK, Subparsers, add_common, add_remote, data_dir, open_client,
                               open_kb, shows_help, user_for)
from homekb.learning.captions import FolderRegistry
from homekb.learning.features import BACKBONES, backbone_by_name
from homekb.learning.imagenet import WordNetIdSource
from homekb.learning.learner import Learner, LearnResult, Progress, default_source, learning_dir
from homekb.learning.pack import precompute
from homekb.learning.queries import SETTINGS
from homekb.learning.scoring import describe_evidence
from homekb.learning.sources import MultiSource

if TYPE_CHECKING:
    from homekb.rpc.client import LearnOutcome

__all__ = ["add_parsers", "format_result", "format_remote"]


def _images_arg(text: str) -> str | int:
    if text in SETTINGS:
        return text
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'small', 'large' or a number, not {text!r}") from None


def add_parsers(sub: Subparsers) -> None:
    """Add ``learn`` and ``images`` to the CLI's subparsers."""
    learn = sub.add_parser(
        "learn", help="learn a new object from its name and a picture (WordNet + image analysis)",
        description="Learn a new object concept (thesis chapter 3): the noun senses of NAME in "
                    "WordNet are scored by how much the picture looks like images found for each "
                    "sense; when the two best are close the robot asks (\"Is it a spanner or a "
                    "twist?\"). Then the new classes and an instance go into the KB as one change.")
    learn.add_argument("--name", required=True, help="what the object is called, e.g. wrench")
    learn.add_argument("--image", required=True, type=Path, metavar="FILE",
                       help="a picture of it (JPEG, PNG, GIF, BMP, WebP, TIFF or SVG)")
    learn.add_argument("--where", default=None, metavar="TEXT",
                       help='where it is, e.g. "on the sideboard" (default: unknown)')
    learn.add_argument("--answer", action="append", default=[], metavar="TEXT",
                       help="an answer to the robot's next question (repeat for several); "
                            "with --answer no terminal is used")
    learn.add_argument("--images", type=_images_arg, default="small", metavar="N",
                       help="images per query: small (10, default), large (50) or a number")
    learn.add_argument("--backbone", choices=sorted(BACKBONES), default="efficientnet-lite2",
                       help="image features (default efficientnet-lite2; resnet152 needs torchvision "
                            "and its weights already on the machine)")
    learn.add_argument("--ask", choices=("close", "always", "never"), default="close",
                       help="when to ask: when the best two senses are close (default), always "
                            "(also confirm a clear winner), never")
    learn.add_argument("--margin", type=float, default=None,
                       help="margin under which the two best senses count as close: s1 - s2 for "
                            "centred scores, (s1 - s2) / s1 with --plain-scores (default: calibrated "
                            "for the backbone)")
    learn.add_argument("--plain-scores", action="store_true",
                       help="score by plain cosines, as the thesis did, instead of cosines centred "
                            "on what all the images found share (better on drawings; the colour "
                            "histograms use plain cosines anyway)")
    learn.add_argument("--corpus", action="append", default=[], type=Path, metavar="DIR",
                       help="also search a folder whose file names start with WordNet IDs "
                            "(ImageNet style, n03481172_...jpg)")
    learn.add_argument("--web", choices=("openverse", "commons", "off"), default=None,
                       help="also search the web for example images (Openverse or Wikimedia "
                            "Commons, no key needed; default: off, or $HOMEKB_WEB_IMAGES; with "
                            "--server the server searches); answers are kept in the data directory")
    learn.add_argument("--no-classifier", action="store_true",
                       help="score by image similarity alone, without the network's own "
                            "1,000-class view of the picture")
    learn.add_argument("--quiet", action="store_true", help="no progress on stderr")
    learn.add_argument("--json", action="store_true", help="print the whole result as JSON")
    add_common(learn)
    add_remote(learn)
    learn.set_defaults(handler=_learn)

    images = sub.add_parser("images", help="the image corpora used for learning: add a folder, search")
    images.set_defaults(handler=shows_help(images))
    isub = images.add_subparsers(dest="images_command", metavar="ACTION")
    add = isub.add_parser("add", help="add a folder of captioned or named pictures",
                          description="Add a folder of your own pictures to the images the robot "
                                      "learns from. A picture's caption is the first line of a .txt "
                                      "file of the same name beside it, else its file name "
                                      "(red_mug-2.jpg: 'red mug'); folder names count too.")
    add.add_argument("folder", type=Path, metavar="DIR")
    add_common(add)
    add.set_defaults(handler=_add)
    search = isub.add_parser("search", help="show the images a query finds")
    search.add_argument("query", help='e.g. "washer seal"')
    search.add_argument("-n", type=int, default=10, help="how many (default 10)")
    search.add_argument("--json", action="store_true")
    add_common(search)
    search.set_defaults(handler=_search)
    pre = isub.add_parser(
        "precompute", help="compute the corpora's image features once, so a first learning is quick",
        description="Run the network once over every picture of the default corpora (Debian's "
                    "clip-art and stamps) and keep their features in one pack file, with the caption "
                    "index (default .venv/homekb_features, or $HOMEKB_FEATURE_PACKS). A learning in "
                    "any data directory then computes the features of the user's picture only. "
                    "Resumes where it stopped.")
    pre.add_argument("--out", type=Path, default=None, metavar="DIR", help="where to write the pack")
    pre.add_argument("--reuse", action="append", default=[], type=Path, metavar="DIR",
                     help="a feature cache to take rows from instead of computing them "
                          "(a data directory's learning/features); repeatable")
    pre.add_argument("--workers", type=int, default=1, help="processes running the network (default 1)")
    pre.add_argument("--backbone", choices=("efficientnet-lite2", "resnet152"), default="efficientnet-lite2")
    pre.add_argument("--limit", type=int, default=0, help=argparse.SUPPRESS)
    pre.set_defaults(handler=_precompute)
    info = isub.add_parser("info", help="the corpora and how many images each has")
    info.add_argument("--json", action="store_true")
    add_common(info)
    info.set_defaults(handler=_info)


class _Progress:
    """Progress on stderr: one line per stage, redrawn in place on a terminal."""

    def __init__(self, out: TextIO) -> None:
        self.out = out
        self.tty = out.isatty()
        self.stage = None

    def __call__(self, p: Progress) -> None:
        line = f"[{p.stage}] {p.message}"
        if self.tty:
            self.out.write("\r\033[K" + line[:150])
            if p.done >= p.total:
                self.out.write("\n")
        elif p.stage != self.stage or p.done >= p.total:
            if p.stage != self.stage or p.stage != "search":
                self.out.write(line + "\n")
        self.stage = p.stage
        self.out.flush()


def _learn(args: argparse.Namespace) -> int:
    interactive = not args.answer
    user = user_for(args.answer, args.json)
    progress = None if args.quiet else _Progress(sys.stderr)
    if getattr(args, "server", None):
        return _learn_remote(args, user, progress, interactive)
    with open_kb(args) as kb:
        source = default_source(kb.data_dir, web=args.web)
        if args.corpus:
            source = MultiSource([source] + [WordNetIdSource(d) for d in args.corpus])
        learner = Learner(kb, source=source, backbone=backbone_by_name(args.backbone),
                          images=args.images, margin=args.margin, ask=args.ask,
                          centre=False if args.plain_scores else None,
                          classifier=not args.no_classifier)
        result = learner.learn(args.name, args.image, where=args.where, user=user, progress=progress)
    if args.json:
        print(json.dumps(result.to_json(), indent=2, ensure_ascii=False, default=str))
    else:
        print(format_result(result, show_dialog=not interactive))
    return EXIT_OK


def _learn_remote(args: argparse.Namespace, user: User, progress: _Progress | None, interactive: bool) -> int:
    """``homekb learn --server HOST:PORT``: the same learn, by the server's Learn service."""
    if (args.corpus or args.margin is not None or args.backbone != "efficientnet-lite2" or args.plain_scores
            or args.no_classifier):
        raise errors.InvalidArgument("--corpus, --margin, --plain-scores, --backbone and "
                                     "--no-classifier are the server's own settings: leave them out "
                                     "with --server")
    n = {"small": 0, "large": 50}.get(args.images, args.images)
    with open_client(args) as client:
        out = client.learn(args.name, args.image, where=args.where, user=user, images_per_query=n,
                           ask=args.ask, on_progress=progress, timeout=None, web=args.web)
    if args.json:
        print(json.dumps(out.to_json(), indent=2, ensure_ascii=False))
    else:
        print(format_remote(out, show_dialog=not interactive))
    return EXIT_OK


@dataclass
class _Report:
    """What ``homekb learn`` prints, from a local result or the server's answer alike."""

    word: str
    backbone: str
    images_per_query: int
    senses: list[tuple[bool, int, float | None, str, str, int]]  # chosen, number, score, synset, gloss, images
    case: str
    margin: float | None
    margin_kind: str | None          # "absolute" / "relative"; None where not said
    threshold: float
    dialog: list[tuple[str, str | None]]
    note: str
    classes: list[tuple[str, str, str, str | None]]              # name, label, parent, synset
    known_class: str
    instance: tuple[str, str]                                     # name, label
    place: tuple[str, str] | None                                 # property, place
    message: str
    scored: bool = True              # False: the server sent no scores (nothing to show of them)
    evidence: dict[str, str] | None = None   # synset -> what its score rests on (local results)
    why: str = ""                    # why the case is what it is ("uncertain": too few images of ...)

    def text(self, show_dialog: bool) -> str:
        lines = []
        if self.scored:
            lines.append(f"Senses of '{self.word}' ({self.backbone}, {self.images_per_query} images per query):")
            for chosen, number, score, synset, gloss, images in sorted(self.senses, key=lambda r: r[1]):
                shown = "   -  " if score is None else f"{score:6.3f}"
                lines.append(f" {'*' if chosen else ' '} {number}. {shown}  {synset:<22} {gloss[:60]}"
                             f"  ({images} images)")
                if self.evidence and synset in self.evidence:
                    lines.append(f"         {self.evidence[synset]}")
            kind = f"{self.margin_kind} margin" if self.margin_kind else "margin"
            lines.append(f"Case: {self.case}" + (f" ({kind} {self.margin:.3f}; asks below {self.threshold:.3f})"
                                                 if self.margin is not None else "")
                         + (f": {self.why}" if self.why else ""))
        if show_dialog and self.dialog:
            lines.append("Dialog:")
            for q, ans in self.dialog:
                lines.append(f"  robot: {q}")
                lines.append(f"  you:   {ans if ans is not None else '(no answer)'}")
        if self.note:
            lines.append(f"Note: {self.note}")
        if self.classes:
            lines.append("New classes:")
            for name, label, parent, synset in self.classes:
                lines.append(f"  {name} '{label}' ⊑ {parent}" + (f"  [{synset}]" if synset else ""))
        else:
            lines.append(f"Known class: {self.known_class}")
        lines.append(f"Instance: {self.instance[0]} '{self.instance[1]}'"
                     + (f" {self.place[0]} {self.place[1]}" if self.place else " (location unknown)"))
        lines.append(f"robot: {self.message}")
        return "\n".join(lines)


def format_remote(out: LearnOutcome, show_dialog: bool = True) -> str:
    """``format_result`` for a LearnOutcome from the server (protobuf messages)."""
    # The wire messages load only with --server (see ``open_client``).
    from homekb.v1 import learn_pb2 as lp

    r, u = out.learned, out.learned.update
    s = out.senses if out.senses is not None else lp.Senses()
    return _Report(
        word=s.word, backbone=s.backbone, images_per_query=s.images_per_query,
        senses=[(sc.synset == out.sense, sc.number, sc.score if sc.HasField("score") else None, sc.synset,
                 sc.gloss, sc.images) for sc in s.ranked],
        case=s.case, margin=s.margin if s.HasField("margin") else None, margin_kind=None,
        threshold=s.threshold, scored=out.senses is not None,
        dialog=[(e.question, e.answer if e.HasField("answer") else None) for e in r.dialog], note=r.note,
        classes=[(c.entity.name, c.entity.label, c.parent.rsplit("#", 1)[-1],
                  c.synset if c.HasField("synset") else None) for c in u.classes_created],
        known_class=u.word_class.name, instance=(u.instance.name, u.instance.label),
        place=(u.location_property.rsplit("#", 1)[-1], u.place.name) if u.HasField("place") else None,
        message=r.message).text(show_dialog)


def format_result(result: LearnResult, show_dialog: bool = True) -> str:
    """Scores per sense, the dialog, the sense chosen and what was added, for a terminal."""
    a, m, u = result.analysis, result.assessment, result.update
    chosen = result.sense.synset if result.sense else None
    return _Report(
        word=result.word, backbone=a.backbone, images_per_query=a.images_per_query,
        senses=[(sc.sense.synset == chosen, sc.sense.number, sc.score, sc.sense.synset, sc.sense.gloss,
                 sc.images) for sc in a.scores],
        case=m.case, margin=m.margin, margin_kind="absolute" if m.absolute else "relative",
        threshold=m.threshold,
        dialog=[(q.text, ans) for q, ans in result.decision.asked], note=result.decision.note,
        classes=[(short_iri(c.iri), c.label, short_iri(c.parent), c.synset or None) for c in u.classes],
        known_class=short_iri(u.word_class), instance=(short_iri(u.instance), u.instance_label),
        place=(short_iri(u.placement.property), short_iri(u.placement.place.iri)) if u.placement else None,
        message=result.message, evidence={sc.sense.synset: describe_evidence(sc) for sc in a.scores},
        why=m.why).text(show_dialog)


def _add(args: argparse.Namespace) -> int:
    data = data_dir(args)
    folder, count = FolderRegistry(learning_dir(data)).add(args.folder)
    total = len(default_source(data, web="off"))  # rebuilds the index with the new folder
    print(f"added {folder}: {count} image(s); {total} images in all")
    return EXIT_OK


def _search(args: argparse.Namespace) -> int:
    r = default_source(data_dir(args)).search(args.query, max(1, args.n))
    if args.json:
        print(json.dumps([h.to_json() for h in r.hits], indent=2, ensure_ascii=False))
        return EXIT_OK
    print(f"{len(r.hits)} image(s) for '{args.query}'")
    for h in r.hits:
        print(f"  {h.path}  ({h.source}: {h.caption[:60]})")
    return EXIT_OK


def _info(args: argparse.Namespace) -> int:
    data = data_dir(args)
    counts = default_source(data, web="off").counts()
    folders = [str(p) for p in FolderRegistry(learning_dir(data)).folders()]
    if args.json:
        print(json.dumps({"corpora": counts, "folders": folders}, indent=2))
        return EXIT_OK
    for name, n in counts.items():
        print(f"  {name}: {n} images")
    if not counts:
        print("  (no corpora installed: run scripts/setup.sh)")
    return EXIT_OK


def _precompute(args: argparse.Namespace) -> int:
    def progress(done: int, total: int, msg: str) -> None:
        print(f"[precompute] {msg}", file=sys.stderr, flush=True)

    r = precompute(backbone_by_name(args.backbone), out_dir=args.out, reuse=args.reuse,
                   workers=max(1, args.workers), progress=progress, limit=args.limit)
    print(f"{r.file}: features of {r.images - r.failed} images ({r.computed} computed now, "
          f"{r.reused} reused, {r.failed} unreadable) in {r.seconds:.0f} s")
    return EXIT_OK
