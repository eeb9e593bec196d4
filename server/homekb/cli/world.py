"""``homekb world check|new|show``: write a world file for your own home, and see it.

``check`` reads a file as the KB would and lists every problem (line and column, what
was expected), touching no data directory; ``new`` prints a commented skeleton that
loads as it is; ``show`` loads the file into a KB of its own, in a temporary directory,
and prints the rooms, furniture, waypoints, the file's classes and where each object is
or usually is, as the KB then answers them, and the KB's consistency report (which
``check``, reading the file without a reasoner, cannot give: a category that puts a
class under two disjoint ones); exit status 1 when inconsistent.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from homekb.api.vocab import short_iri
from homekb.cli.common import EXIT_FAIL, EXIT_OK, EXIT_USAGE, Subparsers, shows_help
from homekb.kb.knowledge import KnowledgeBase
from homekb.world import World, WorldError, load_world

SKELETON = """\
# A homekb world file (format: kb/worlds/README.md). Check it: homekb world check FILE
version: 2
world: my_home                   # a name: lower-case letters, digits and _
label: My home

classes:                         # kinds of things the ontology lacks (optional)
  - name: Hallway
    parent: Room
  - name: TrashCan
    parent: Furniture
    labels: [trash can, bin]     # the first is the name, the rest synonyms
  - name: Candle                 # parent: GraspableObject when not given
    plural: candles
categories:                      # a group of classes people name together (optional)
  - name: decorations
    members: [Candle, Book]
defaults:                        # where things of a class usually are (optional)
  - class: Candle
    at: [shelf]                  # ids of this file's furniture or rooms, or their classes
  - class: Fruit
    at: [counter]
    mode: replace                # replace the ontology's defaults (default: extend)

rooms:                           # no extent anywhere: the floor plan is generated
  - {id: hall, class: Hallway}
  - {id: kitchen, class: Kitchen}
  - {id: bedroom, class: Bedroom}
furniture:
  - {id: shelf, class: Shelf, room: hall}
  - {id: counter, class: Counter, room: kitchen}
  - {id: bin, class: TrashCan, room: kitchen}
  - {id: bed, class: Bed, room: bedroom, size: [2.0, 1.6, 0.5]}
objects:
  - {id: candle, class: Candle, on: shelf}
  - {id: apple, class: Apple, on: counter, location_known: false}
  - {id: book, class: Book, on: bed}
waypoints:                       # places "go" reaches that are no room or furniture
  - {id: front_spot, class: EntryPoint, labels: [entrance], room: hall}
person: {room: bedroom}
robot: {room: hall}
"""


def add_world(sub: Subparsers) -> None:
    world = sub.add_parser("world", help="world files: check one, start a new one, show what the KB makes of one")
    world.set_defaults(handler=shows_help(world))
    ws = world.add_subparsers(dest="world_command", metavar="ACTION")
    chk = ws.add_parser("check", help="list every problem of a world file (line, column, what was expected)")
    chk.add_argument("file", type=Path)
    chk.set_defaults(handler=_check)
    new = ws.add_parser("new", help="print a commented skeleton of a world file (or write it to FILE)")
    new.add_argument("file", type=Path, nargs="?", default=None)
    new.set_defaults(handler=_new)
    show = ws.add_parser("show", help="load a world file into a scratch KB and show rooms, furniture, "
                                      "classes and defaults as the KB sees them")
    show.add_argument("file", type=Path)
    show.set_defaults(handler=_show)


def _check(args: argparse.Namespace) -> int:
    try:
        world = load_world(args.file)
    except WorldError as exc:
        for problem in exc.errors:
            print(problem.located(), file=sys.stderr)
        print(f"{len(exc.errors)} problem{'s' if len(exc.errors) != 1 else ''} in {args.file}", file=sys.stderr)
        return EXIT_USAGE
    print(f"{args.file}: world '{world.name}' (format version {world.version}) is fine: "
          + _summary(world))
    return EXIT_OK


def _summary(world: World) -> str:
    parts = [f"{len(world.rooms)} rooms", f"{len(world.furniture)} pieces of furniture",
             f"{len(world.objects)} objects"]
    for n, one, many in ((len(world.waypoints), "waypoint", "waypoints"),
                         (len(world.classes), "class of its own", "classes of its own"),
                         (len(world.defaults), "default location", "default locations")):
        if n:
            parts.append(f"{n} {one if n == 1 else many}")
    if world.generated:
        parts.append("floor plan generated")
    return ", ".join(parts)


def _new(args: argparse.Namespace) -> int:
    if args.file is None:
        sys.stdout.write(SKELETON)
        return EXIT_OK
    if args.file.exists():
        print(f"homekb: {args.file} exists; not overwriting it", file=sys.stderr)
        return EXIT_FAIL
    args.file.write_text(SKELETON, encoding="utf-8")
    print(f"wrote {args.file}; edit it, then: homekb world check {args.file}")
    return EXIT_OK


def _show(args: argparse.Namespace) -> int:
    try:
        load_world(args.file)  # every problem at once, before a KB is made
    except WorldError as exc:
        for problem in exc.errors:
            print(problem.located(), file=sys.stderr)
        return EXIT_USAGE
    with tempfile.TemporaryDirectory(prefix="homekb-world-") as tmp, \
            KnowledgeBase(tmp, world=args.file) as kb:
        world = kb.world
        assert world is not None
        print(f"World '{world.name}': {world.label} (format version {world.version}"
              + (", floor plan generated" if world.generated else "") + ")")
        print("Rooms:")
        for room in world.rooms:
            kinds = ", ".join(c.label for c in kb.get_all_classes_of_individual(room.id)
                              if c.iri in room.classes)
            x0, y0, x1, y1 = room.extent
            print(f"  {room.label:<20} {kinds:<24} x {x0:g}..{x1:g}, y {y0:g}..{y1:g}")
        print("Furniture:")
        for piece in world.furniture:
            kinds = ", ".join(c.label for c in kb.get_all_classes_of_individual(piece.id)
                              if c.iri in piece.classes)
            print(f"  {piece.label:<20} {kinds:<24} in the {world.room(piece.room).label}")
        if world.waypoints:
            print("Waypoints:")
            for point in world.waypoints:
                print(f"  {point.label:<20} in the {world.room(point.room).label}  "
                      f"(x={point.at[0]:.2f}, y={point.at[1]:.2f})")
        if world.classes:
            print("Classes of this home:")
            for cls in world.classes:
                supers = kb.ask(f"<{cls.iri}>", kind="superclasses", direct=True).results
                line = f"  {cls.labels[0]:<20} {short_iri(cls.iri)} ⊑ " + ", ".join(s.label for s in supers)
                if len(cls.labels) > 1:
                    line += f"  (also: {', '.join(cls.labels[1:])})"
                if cls.members:
                    line += f"; members: {', '.join(short_iri(m) for m in cls.members)}"
                print(line)
        if world.defaults:
            print("Default locations stated:")
            for d in world.defaults:
                at = [world.get(p).label for p in d.places] + [short_iri(c) for c in d.place_classes]
                print(f"  {short_iri(d.class_iri):<20} {d.mode:<8} {', '.join(at)}")
        print("Objects (where the KB knows it is, else where it usually is):")
        for obj in world.objects:
            known = obj.kb_placement
            if known is not None:
                where = f"{'on' if known.relation == 'on' else 'in'} the {world.get(known.target).label}"
            else:
                found = kb.default_locations(obj.id)
                where = ("usually: " + ", ".join(f"the {c.place.label}" for c in found)) if found \
                    else "no known or usual place"
            print(f"  {obj.label:<20} {where}")
        problems = kb.check()
        if not problems:
            print("Consistency: no violations")
            return EXIT_OK
        print(f"Consistency: {len(problems)} violation(s) (a class of this file under two disjoint ones?)")
        for v in problems:
            print(f"  - [{v.rule}] {v.message}")
    return EXIT_FAIL
