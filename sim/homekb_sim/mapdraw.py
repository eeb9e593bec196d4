"""A top-down map of episodes as a PNG: rooms, walls, furniture, objects, the person
and the robot's path (Pillow). Several episodes become panels of one picture."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

from PIL import Image, ImageDraw

from homekb_sim.house import rgba
from homekb_sim.layout import build_layout
from homekb_sim.runner import EpisodeRun

SCALE = 60           # pixels per metre
MARGIN = 20
TITLE = 18
COLUMNS = 4
ROOM_FILL = [(250, 244, 230), (232, 243, 250), (236, 248, 234), (248, 236, 244), (244, 244, 236)]


def draw_episode(run: EpisodeRun) -> Image.Image:
    world = run.episode.world
    layout = build_layout(world)
    xmin, ymin, xmax, ymax = layout.bounds
    w = int((xmax - xmin) * SCALE) + 2 * MARGIN
    h = int((ymax - ymin) * SCALE) + 2 * MARGIN + TITLE
    img = Image.new("RGB", (w, h), (255, 255, 255))
    d = ImageDraw.Draw(img)

    def px(x: float, y: float) -> tuple[float, float]:
        return (MARGIN + (x - xmin) * SCALE, TITLE + MARGIN + (ymax - y) * SCALE)

    for i, room in enumerate(world.rooms):
        rx0, ry0, rx1, ry1 = room.extent
        d.rectangle([px(rx0, ry1), px(rx1, ry0)], fill=ROOM_FILL[i % len(ROOM_FILL)])
        d.text(px(rx0 + 0.1, ry1 - 0.1), room.label, fill=(90, 90, 90))
    for wall in layout.walls:
        (cx, cy, _), (hx, hy, _) = wall.centre, wall.half
        d.rectangle([px(cx - hx, cy + hy), px(cx + hx, cy - hy)], fill=(60, 60, 60))
    for piece in layout.pieces:
        corners = [px(*c) for c in piece.furniture.footprint()]
        r, g, b, _ = rgba(piece.furniture.colour)
        d.polygon(corners, fill=(int(180 + 75 * r) // 2, int(180 + 75 * g) // 2, int(180 + 75 * b) // 2),
                  outline=(40, 40, 40))
        cx, cy = px(*piece.furniture.pose[:2])
        d.text((cx - 3 * len(piece.furniture.label), cy - 5), piece.furniture.label, fill=(20, 20, 20))
    if world.person is not None:
        x, y = px(*world.person.at)
        d.ellipse([x - 9, y - 9, x + 9, y + 9], fill=(240, 190, 150), outline=(120, 60, 30))
        d.text((x + 10, y - 5), "person", fill=(120, 60, 30))
    for oid, (ox, oy) in run.objects.items():
        r, g, b, _ = rgba(world.get(oid).colour)
        x, y = px(ox, oy)
        colour = (int(255 * r), int(255 * g), int(255 * b))
        d.rectangle([x - 3, y - 3, x + 3, y + 3], fill=colour, outline=(0, 0, 0))
    if len(run.path) > 1:
        d.line([px(x, y) for x, y in run.path], fill=(220, 30, 30), width=3)
    if run.path:
        x, y = px(*run.path[0])
        d.ellipse([x - 6, y - 6, x + 6, y + 6], outline=(220, 30, 30), width=2)
        x, y = px(*run.path[-1])
        d.regular_polygon((x, y, 7), 3, fill=(220, 30, 30))
    status = "passed" if run.ok else "FAILED"
    d.text((MARGIN, 3), f"{run.episode.label}  ({status}, seed {run.episode.seed})", fill=(0, 0, 0))
    return img


def write_map(runs: Sequence[EpisodeRun], path: str | Path) -> Path:
    """One panel per episode, in rows of up to four, saved as PNG."""
    if not runs:
        raise ValueError("no episodes to draw")
    panels = [draw_episode(r) for r in runs]
    cols = min(COLUMNS, len(panels))
    rows = math.ceil(len(panels) / cols)
    pw = max(p.width for p in panels)
    ph = max(p.height for p in panels)
    sheet = Image.new("RGB", (cols * pw, rows * ph), (255, 255, 255))
    for i, panel in enumerate(panels):
        sheet.paste(panel, ((i % cols) * pw, (i // cols) * ph))
    out = Path(path)
    sheet.save(out, format="PNG")
    return out
