"""The robot's camera: what it sees when it looks at a piece of furniture.

The head camera renders pybullet's software image with a segmentation mask
(``getCameraImage``), aimed in turn at the furniture's surfaces (its top, each shelf
board, the inside of a cabinet through its open front), left, middle and right when
it is wide. An object counts as seen when at least ``MIN_PIXELS`` pixels of the mask
are its own: hidden behind something, or too far to fill a pixel, it is not seen.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import numpy as np
import pybullet as p

from homekb_sim.house import House
from homekb_sim.layout import Piece

WIDTH, HEIGHT = 320, 240
FOV = 58.0          # degrees, vertical (an Xtion-like head camera)
NEAR, FAR = 0.05, 6.0
MIN_PIXELS = 4
#: The head rides on the torso lift: it goes down to look under a shelf board.
HEAD_LOWEST, HEAD_HIGHEST = 0.6, 1.15


@dataclass(frozen=True)
class View:
    """What one look produced: object id -> pixels seen, and how many images were taken."""

    pixels: dict[str, int]
    images: int

    @property
    def seen(self) -> list[str]:
        return sorted(k for k, n in self.pixels.items() if n >= MIN_PIXELS)


def aim_points(piece: Piece) -> list[tuple[float, float, float, float]]:
    """Where the camera looks (x, y, z) and from which head height: along each surface
    of the furniture, the head lowered for the boards inside."""
    out = []
    for s in piece.surfaces:
        long_x = s.half[0] >= s.half[1]
        length = 2 * (s.half[0] if long_x else s.half[1])
        offsets = [0.0] if length <= 0.9 else [-length / 3, 0.0, length / 3]
        for t in offsets:
            lx, ly = (t, 0.0) if long_x else (0.0, t)
            x, y = piece.to_world(lx, ly)
            eye = HEAD_HIGHEST if not s.inside else max(HEAD_LOWEST, min(HEAD_HIGHEST, s.z + 0.55))
            out.append((x, y, s.z + 0.08, eye))
    return out


def look(house: House, eye: tuple[float, float], piece: Piece) -> View:
    """Render the views of a piece of furniture from the head at floor point ``eye``;
    count each object's pixels."""
    client = house.client
    proj = p.computeProjectionMatrixFOV(FOV, WIDTH / HEIGHT, NEAR, FAR, physicsClientId=client)
    counts: Counter[str] = Counter()
    targets = aim_points(piece)
    for x, y, z, height in targets:
        view = p.computeViewMatrix((eye[0], eye[1], height), (x, y, z), (0, 0, 1), physicsClientId=client)
        _, _, _, _, seg = p.getCameraImage(WIDTH, HEIGHT, view, proj, renderer=p.ER_TINY_RENDERER,
                                           physicsClientId=client)
        ids, n = np.unique(np.asarray(seg).reshape(-1), return_counts=True)
        for body, pixels in zip(ids.tolist(), n.tolist()):
            name = house.object_of(int(body))
            if name is not None:
                counts[name] = max(counts[name], pixels)
    return View(dict(counts), len(targets))
