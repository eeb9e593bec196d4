"""Reading images safely: size limits, clear errors, SVG rasterised, content hashes.

Everything the learner looks at goes through here, the user's picture and the corpus
images alike, so one oversized or broken file gives a clear message (ImageError) instead
of a crash, and features can be cached by what an image is (its bytes' sha256), not by
where it lies.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from homekb.api import errors

__all__ = ["ImageError", "LoadedImage", "MAX_BYTES", "MAX_PIXELS", "RASTER_SIZE", "load_image",
           "sha256_file", "rasteriser"]

MAX_BYTES = 25 * 1024 * 1024       # a phone photo is 2-8 MB; 25 MB leaves room
MAX_PIXELS = 50_000_000            # 50 megapixels: bigger is a decompression bomb here
RASTER_SIZE = 320                  # SVG clip-art is drawn to fit this square, in pixels
SVG_SUFFIXES = (".svg", ".svgz")
IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".gif", ".bmp", ".webp", ".tif", ".tiff") + SVG_SUFFIXES


class ImageError(errors.InvalidArgument):
    """An image that cannot be used: missing, too large, not an image, or broken."""


@dataclass(frozen=True)
class LoadedImage:
    """An image as RGBA pixels (a PIL image), with the sha256 of the file it came from."""

    path: str
    sha256: str
    image: object  # PIL.Image.Image, mode RGBA


def sha256_file(path: str | Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def rasteriser() -> str | None:
    """The SVG rasteriser on this machine (Debian's librsvg2-bin), or None."""
    return shutil.which("rsvg-convert")


def _check_file(path: Path) -> None:
    if not path.exists():
        raise ImageError(f"no such image file: {path}")
    if not path.is_file():
        raise ImageError(f"not a file: {path}")
    size = path.stat().st_size
    if size == 0:
        raise ImageError(f"the image file is empty: {path}")
    if size > MAX_BYTES:
        raise ImageError(f"the image file is too large ({size / 2**20:.1f} MB; at most "
                         f"{MAX_BYTES // 2**20} MB): {path}")


def _rasterise(path: Path, out: Path) -> None:
    exe = rasteriser()
    if exe is None:
        raise ImageError(f"cannot draw the SVG image {path}: rsvg-convert is missing "
                         "(run scripts/setup.sh, which installs librsvg2-bin)")
    tmp = out.with_name(out.name + f".{os.getpid()}.tmp")
    try:
        proc = subprocess.run([exe, "-w", str(RASTER_SIZE), "-h", str(RASTER_SIZE), "-a",
                               "-f", "png", "-o", str(tmp), str(path)],
                              capture_output=True, timeout=60)
    except subprocess.TimeoutExpired:
        raise ImageError(f"drawing the SVG image took too long: {path}") from None
    if proc.returncode != 0 or not tmp.exists():
        tmp.unlink(missing_ok=True)
        why = proc.stderr.decode("utf-8", "replace").strip().splitlines()
        raise ImageError(f"not a drawable SVG image: {path}" + (f" ({why[0]})" if why else ""))
    os.replace(tmp, out)


def load_image(path: str | Path, raster_dir: str | Path | None = None) -> LoadedImage:
    """Open an image file as RGBA, checking its size first. SVG is drawn with
    rsvg-convert (into ``raster_dir`` as ``<sha256>.png``, reused next time).

    Raises ImageError, naming the file and what is wrong with it.
    """
    from PIL import Image, UnidentifiedImageError

    path = Path(path)
    _check_file(path)
    digest = sha256_file(path)
    source = path
    if path.suffix.lower() in SVG_SUFFIXES or _looks_like_svg(path):
        if raster_dir is None:
            raster_dir = Path(tempfile.gettempdir()) / "homekb-raster"
        raster_dir = Path(raster_dir)
        raster_dir.mkdir(parents=True, exist_ok=True)
        source = raster_dir / f"{digest}.png"
        if not source.exists():
            _rasterise(path, source)
    try:
        with Image.open(source) as im:
            w, h = im.size
            if w * h > MAX_PIXELS:
                raise ImageError(f"the image is too large ({w}x{h} pixels; at most "
                                 f"{MAX_PIXELS // 1_000_000} megapixels): {path}")
            if w < 8 or h < 8:
                raise ImageError(f"the image is too small ({w}x{h} pixels): {path}")
            im.draft("RGB", (1024, 1024))  # JPEG: decode at a reduced size, much faster
            rgba = im.convert("RGBA")
    except ImageError:
        raise
    except UnidentifiedImageError:
        raise ImageError(f"not an image file (JPEG, PNG, GIF, BMP, WebP, TIFF or SVG "
                         f"expected): {path}") from None
    except Image.DecompressionBombError:
        raise ImageError(f"the image is too large to decode safely: {path}") from None
    except (OSError, ValueError, SyntaxError) as exc:
        raise ImageError(f"the image file is broken ({exc}): {path}") from None
    return LoadedImage(str(path), digest, rgba)


def _looks_like_svg(path: Path) -> bool:
    if path.suffix.lower() in IMAGE_SUFFIXES:
        return False
    try:
        with open(path, "rb") as f:
            head = f.read(512).lstrip()
    except OSError:
        return False
    return head.startswith(b"<svg") or (head.startswith(b"<?xml") and b"<svg" in head)
