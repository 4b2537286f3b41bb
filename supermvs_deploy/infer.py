"""Inference over a scene: scene folder in, run folder out.

Writes ``OUT/depth/NNNNNNNN.pfm``, ``OUT/confidence/NNNNNNNN.pfm``, ``OUT/cams/NNNNNNNN_cam.txt``
(the camera of the processed image), ``OUT/images/NNNNNNNN.png`` (the image as the network
saw it), ``OUT/preview/NNNNNNNN.png`` (colour-mapped depth and confidence side by side),
``OUT/pair.txt`` and ``OUT/run.json`` (model, provider, median seconds per view of each engine call, peak memory).

Conventions as in :mod:`supermvs_deploy.scene` and :mod:`supermvs_deploy.prepare`. Every
file is written to a temporary name and renamed, and a view's depth map is written last,
so a view counts as finished when its depth map exists: a resumed run skips finished
views unless ``overwrite``. A view whose image cannot be read is skipped with a warning
(also as a source of others); the run then ends with :class:`InferError` after writing
everything else.
"""

from __future__ import annotations

import json
import statistics
import time
from collections import OrderedDict
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from .errors import OptionsError, SceneError, SupermvsError
from .formats import write_pfm, write_text_atomic
from .memory import peak_rss_mb
from .prepare import network_size, prepare_view, stage_projections
from .runner import run_chain
from .scene import DEPTH_LINE_MODES, read_image, read_scene, write_cam, write_image, write_pair


class InferError(SupermvsError):
    """Some views could not be processed (the others were written)."""


@dataclass
class InferOptions:
    views: int = 5                       # all views per reference, the reference included
    max_size: tuple[int, int] | None = None
    overwrite: bool = False
    depth_line: str = "interval"

    def validate(self) -> "InferOptions":
        if self.views < 2:
            raise OptionsError(f"views: need the reference and at least one source, got {self.views}")
        if self.max_size is not None and (self.max_size[0] < 64 or self.max_size[1] < 64):
            raise OptionsError(f"max_size: at least 64x64, got {self.max_size[0]}x{self.max_size[1]}")
        if self.depth_line not in DEPTH_LINE_MODES:
            raise OptionsError(f"depth_line: expected one of {DEPTH_LINE_MODES}, got {self.depth_line!r}")
        return self


@dataclass
class InferReport:
    processed: list = field(default_factory=list)
    skipped_existing: list = field(default_factory=list)
    failed: dict = field(default_factory=dict)
    timings: dict = field(default_factory=dict)   # engine call (chain, or each piece) -> median seconds per view
    sizes: dict = field(default_factory=dict)


def depth_preview(depth: np.ndarray, conf: np.ndarray, dmin: float, dmax: float) -> np.ndarray:
    """``(H, 2W, 3)`` uint8 RGB: turbo-coloured depth over [dmin, dmax] (black where 0), then confidence."""
    import cv2

    d = np.clip((depth - dmin) / max(dmax - dmin, 1e-12), 0, 1)
    dc = cv2.applyColorMap((d * 255).astype(np.uint8), cv2.COLORMAP_TURBO)
    dc[depth <= 0] = 0
    cc = cv2.applyColorMap((np.clip(conf, 0, 1) * 255).astype(np.uint8), cv2.COLORMAP_VIRIDIS)
    return cv2.cvtColor(np.hstack([dc, cc]), cv2.COLOR_BGR2RGB)


def infer_scene(scene_dir, out_dir, backend, opts: InferOptions | None = None, model_info: dict | None = None,
                progress: bool = True, warn=print) -> InferReport:
    """Run ``backend`` (see :mod:`supermvs_deploy.runner`) over every view of a scene."""
    from tqdm import tqdm

    opts = (opts or InferOptions()).validate()
    scene = read_scene(scene_dir, depth_line=opts.depth_line, warn=warn)  # a bad cam or pair stops here, before any work
    out = Path(out_dir)
    report = InferReport()
    sizes = {}
    for vid in scene.ids:
        try:
            sizes[vid] = read_image(scene.views[vid].image_path).shape[:2]
        except SceneError as exc:
            report.failed[vid] = str(exc)
            warn(f"warning: skipping view {vid}: {exc}")
    targets = {vid: network_size(*sizes[vid], opts.max_size) for vid in sizes}

    pairs = {vid: [(s, sc) for s, sc in scene.pairs.get(vid, []) if s in sizes] for vid in sizes}
    write_pair(out / "pair.txt", pairs)
    cache: OrderedDict = OrderedDict()

    def prepared(vid, size):
        key = (vid, size)
        if key not in cache:
            cache[key] = prepare_view(read_image(scene.views[vid].image_path), scene.views[vid].camera, size)
            while len(cache) > opts.views + 4:
                cache.popitem(last=False)
        cache.move_to_end(key)
        return cache[key]

    per_piece: dict[str, list] = {}
    t0 = time.perf_counter()
    for vid in tqdm(sorted(sizes), desc="infer", unit="view", disable=not progress):
        name = f"{vid:08d}"
        if not opts.overwrite and (out / "depth" / f"{name}.pfm").is_file():
            report.skipped_existing.append(vid)
            continue
        srcs = [s for s, _ in pairs[vid]][: opts.views - 1]
        if not srcs:
            report.failed[vid] = f"view {vid} has no readable source view in pair.txt"
            warn(f"warning: skipping view {vid}: no readable source view in pair.txt")
            continue
        srcs += [srcs[0]] * (opts.views - 1 - len(srcs))  # pad by repeating the best source
        size = targets[vid]
        views = [prepared(i, size) for i in [vid] + srcs]
        images = np.stack([img for img, _ in views]).transpose(0, 3, 1, 2)
        ref_img, ref_cam = views[0]
        proj, kinv = stage_projections(ref_cam, [cam for _, cam in views[1:]])
        timings: dict = {}
        depth, conf = run_chain(backend, images, proj, kinv, [ref_cam.depth_min, ref_cam.depth_max], timings)
        for piece, sec in timings.items():
            per_piece.setdefault(piece, []).append(sec)
        write_image(out / "images" / f"{name}.png", ref_img)
        write_cam(out / "cams" / f"{name}_cam.txt", ref_cam)
        write_pfm(out / "confidence" / f"{name}.pfm", conf)
        write_image(out / "preview" / f"{name}.png", depth_preview(depth, conf, ref_cam.depth_min, ref_cam.depth_max))
        write_pfm(out / "depth" / f"{name}.pfm", depth)  # last: its presence marks the view finished
        report.processed.append(vid)
        report.sizes[vid] = list(size)

    report.timings = {k: statistics.median(v) for k, v in per_piece.items()}
    run = {"model": model_info or {}, "provider": getattr(backend, "provider", "?"), "options": asdict(opts),
           "views": {"processed": report.processed, "skipped_existing": report.skipped_existing,
                     "failed": {str(k): v for k, v in report.failed.items()}},
           "size": sorted({tuple(s) for s in report.sizes.values()}),
           "median_seconds_per_view": {k: round(v, 4) for k, v in report.timings.items()},
           "median_total_seconds_per_view": round(sum(report.timings.values()), 4),
           "wall_seconds": round(time.perf_counter() - t0, 3),
           "peak_rss_mb": round(peak_rss_mb(), 1)}
    write_text_atomic(out / "run.json", json.dumps(run, indent=2, default=list) + "\n")
    if report.failed:
        raise InferError(f"{len(report.failed)} view(s) skipped ({', '.join(map(str, sorted(report.failed)))}); "
                         f"the other {len(report.processed) + len(report.skipped_existing)} are in {out}")
    return report
