"""Precomputing the default corpora's features once, so a cold learning is quick.

A learning in a new data directory used to run the network on every example image it
found (about 100 for a word of three senses): with the SVGs drawn first, 40-75 s on the
shared cores. Those images are Debian's captioned clip-art and stamps, the same on every
machine, so their features are computed once, ahead of any learning
(``homekb images precompute``, or ``scripts/learning_cache.sh``, which setup may run),
into one pack file per backbone (features.FeaturePack, in ``features.pack_dir()``); the
caption index is kept there too, so a new data directory need not build it again. The
build resumes where it stopped (the rows go into a feature cache beside the pack first)
and reuses any other feature cache it is pointed at (``reuse``).
"""

from __future__ import annotations

import shutil
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from homekb.api import errors
from homekb.learning.captions import CaptionIndex, Corpus, default_corpora
from homekb.learning.features import Backbone, FeatureCache, FeaturePack, backbone_by_name, embed_files, pack_dir
from homekb.learning.images import sha256_file

__all__ = ["PackReport", "precompute", "CAPTIONS_SEED"]

CAPTIONS_SEED = "captions.json"    # the default corpora's caption index, beside the packs
CHUNK = 32                          # images per unit of work (and per progress line)
SAVE_EVERY = 20                     # chunks between writes of the pack so far

Progress = Callable[[int, int, str], None]


@dataclass(frozen=True)
class PackReport:
    """What a precompute did: images in the corpora, how many were computed now, reused
    from an earlier run or another cache, could not be read, and the pack written."""

    images: int
    computed: int
    reused: int
    failed: int
    file: str
    seconds: float


def _embed_chunk(args: tuple[str, list[str], str, str]) -> tuple[int, int, dict[str, str]]:
    """One chunk in a worker process: features into the parts cache (resumable)."""
    backbone_name, paths, parts, raster = args
    e = embed_files(paths, backbone_by_name(backbone_name), FeatureCache(parts, packs=None), raster)
    return e.computed, e.cached, e.failed


def _collect(paths: Sequence[str], store: FeatureCache, key: str, rows: dict[str, np.ndarray]) -> None:
    for p in paths:
        try:
            sha = sha256_file(p)
        except OSError:
            continue
        vec = store.get(key, sha)
        if vec is not None:
            rows[sha] = vec


def precompute(backbone: Backbone | None = None, *, out_dir: str | Path | None = None,
               reuse: Sequence[str | Path] = (), workers: int = 1, progress: Progress | None = None,
               limit: int = 0, corpora: Sequence[Corpus] | None = None) -> PackReport:
    """Compute the features of every image in the default corpora into
    ``<out_dir>/<backbone key>.npz`` (default ``pack_dir()``), and keep the caption index
    there. ``reuse``: other feature-cache folders (a data directory's
    ``learning/features``) whose rows are taken instead of computed. ``workers``: processes
    running the network (one torch thread each). ``limit``: only the first N images.
    ``corpora``: other corpora than Debian's (tests)."""
    import time

    t0 = time.perf_counter()
    backbone = backbone or backbone_by_name("efficientnet-lite2")
    out = Path(out_dir) if out_dir is not None else pack_dir()
    if out is None:
        raise errors.InvalidArgument("no pack folder: $HOMEKB_FEATURE_PACKS is off")
    out.mkdir(parents=True, exist_ok=True)
    say = progress or (lambda done, total, msg: None)
    index = CaptionIndex(default_corpora() if corpora is None else corpora, cache_file=out / CAPTIONS_SEED)
    paths = list(dict.fromkeys(e.path for e in index.entries()))
    if limit:
        paths = paths[:limit]
    if not paths:
        raise errors.InvalidArgument("no corpus images on this machine (openclipart-svg, "
                                     "tuxpaint-stamps-default): run scripts/setup.sh")
    file = out / f"{backbone.key}.npz"
    parts = out / f"{backbone.key}.parts"
    raster = out / "raster"
    store = FeatureCache(parts, packs=None)
    old = FeaturePack(file)
    others = [FeatureCache(r, packs=None) for r in reuse]
    rows: dict[str, np.ndarray] = {}
    todo: list[str] = []
    failed = 0
    for p in paths:
        try:
            sha = sha256_file(p)
        except OSError:
            failed += 1
            continue
        vec = store.get(backbone.key, sha)
        if vec is None:
            vec = old.get(sha)
        for c in others:
            if vec is not None:
                break
            vec = c.get(backbone.key, sha)
        if vec is None:
            todo.append(p)
        else:
            rows[sha] = vec
    reused = len(rows)
    if todo and reused > len(old):
        FeaturePack.write(file, rows)   # what is there already is of use while the rest is computed
    say(0, len(todo), f"{len(paths)} corpus images: {reused} already computed, {len(todo)} to compute")
    chunks = [todo[i:i + CHUNK] for i in range(0, len(todo), CHUNK)]
    jobs = [(backbone.name, c, str(parts), str(raster)) for c in chunks]
    computed, done = 0, 0
    if jobs:
        if workers > 1:
            import multiprocessing

            with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
                results = pool.map(_embed_chunk, jobs)
                for job, (c, _cached, bad) in zip(jobs, results):
                    computed, done, failed = computed + c, done + len(job[1]), failed + len(bad)
                    say(done, len(todo), f"{done}/{len(todo)} images")
        else:
            for k, job in enumerate(jobs, 1):
                e = embed_files(job[1], backbone, store, raster)
                computed, done, failed = computed + e.computed, done + len(job[1]), failed + len(e.failed)
                say(done, len(todo), f"{done}/{len(todo)} images")
                if k % SAVE_EVERY == 0:   # a long build is of use before it ends
                    _collect(todo[:done], store, backbone.key, rows)
                    FeaturePack.write(file, rows)
        _collect(todo, store, backbone.key, rows)
    FeaturePack.write(file, rows)
    shutil.rmtree(parts, ignore_errors=True)
    shutil.rmtree(raster, ignore_errors=True)
    return PackReport(images=len(paths), computed=computed, reused=reused, failed=failed, file=str(file),
                      seconds=time.perf_counter() - t0)
