"""Train SuperMVS on a mix of synthetic scenes and real images.

    python tools/train.py --out train/real --init supermvs_deploy/models/demo/model.pt \\
        --mix synth=0.4,hololens=0.3,dtu=0.3 --steps 12000 [--minutes 60]

Data (``--mix`` weights which source each step draws from):

- ``synth``: scenes rendered by ``supermvs_deploy.synth`` (exact ground truth; ``--synth-style varied``,
  the default, adds photographic textures from the real training images, textureless and glossy
  objects and uniform DTU-like backdrops with no surface behind them), in mm, cm or m.
- ``hololens``: the real HoloLens training frames (``depth_gt/*.png``, 16-bit millimetres, 0 = no
  reading), the last ``HOLO_VAL_FRAMES`` frames held out for validation; each sample's sources are
  frames at a random stride of ``HOLO_STRIDES`` along the sequence, so baselines vary as in photo sets.
- ``dtu``: the real DTU scans supervised by teacher pseudo-labels (``tools/pseudo_labels.py``:
  confident, confirmed by >= 3 views, inside the object mask); one scan is held out for validation.

Every sample is the same ``--size`` window (128x192) of ``--views`` views; real views are first resized by a random factor so
the network meets many pixel scales; every view gets its own exposure, colour balance, sensor
noise and (synthetic views) JPEG re-encoding; depth ranges are loosened as users give them.

Loss per stage k (weights 0.25, 0.5, 1, 2, the paper's):
- smooth L1 of the regressed depth against ground truth, in 1/512 of the depth range (unit-free;
  quadratic below ``--l1-beta`` of those units, 1 by default);
- ``--ce-weight`` x cross-entropy of the probability volume against the ground truth split
  between its two neighbouring planes (where it lies inside the stage's planes): the regression
  alone leaves the distribution's shape free, and confidence is read off that shape;
- ``--flat-weight`` x the cross-entropy against uniform on pixels with no surface at all (synthetic
  backdrop; DTU pixels well outside the object mask), so a blank background reads as "no idea"
  rather than "sure".

``--train-stages 1`` trains stage 1 alone (its 3D U-Net; the features and stages 2-4 stay as they
are) on its own losses, a step about 7x faster than the whole cascade's. The flat term counts a
stage's cell only where all its pixels have no surface (``cells_all``), so a cell on a silhouette is
never "no idea"; with a small ``--backdrop-margin`` the cells just beside a DTU object are. (Tried
on the fused clouds' halo of object depth, which lies inside the cells on the silhouette and did
not shrink: docs/EXPERIMENTS.md, "The halo".)

``--regression-window 2,0,0,0`` regresses each stage's depth over the planes near its most probable
one (``ModelConfig.regression_window``); ``--initial-spacing log_depth`` spaces stage 1's planes
evenly in log depth (``ModelConfig.initial_spacing``) and ``--later-spacing log_depth`` gives the
later stages spans in log depth (``ModelConfig.later_spacing``), ``--ranges 1,0.3,0.12,0.03`` sets the
stages' shares of the range (``ModelConfig.ranges``); ``--min-seen-sources 1,1,1,0`` takes each
sample's variance over the sources that see it at stages 1-3 (``ModelConfig.min_seen_sources``). All
are graph changes with no weights of their own; a resumed run keeps the values it was trained with
and refuses others.

BatchNorm (``--batchnorm frozen``, the default): its statistics are set once, on whole samples of
the mix, and kept through training, so training and deployment normalise alike (``train_mode``).
A run from ``--init`` keeps that checkpoint's statistics, the ones its weights were trained with
(``--calibrate-batchnorm`` sets them anew): recalibrating the bundled model on 8 samples a source,
with no training step, took held-out HoloLens from 1.77 % to 2.25 % and scan 106 from 81.6 % to 65.7 %
within 1 %.

Resumable: ``OUT/last.pt`` (model, optimizer, step, configuration). ``--snapshot FILE`` also keeps a small
float16 copy of the weights and step (for committing; a run with no ``OUT/last.pt`` resumes from
it with a fresh optimizer). Every ``--eval-every`` steps held-out errors go to ``OUT/log.jsonl`` and the
weights to ``OUT/model.pt`` and ``OUT/model_stepN.pt``. bf16 autocast on a CPU with AMX, fp32
elsewhere (``--precision``): bf16 crops are limited to ``BF16_MAX_PIXELS`` (192x256) because
larger bf16 backward steps segfault in torch 2.13.0+cpu. A step whose gradient norm is not finite
is skipped (``optimizer_step``), so one overflowing bf16 backward cannot turn the weights into NaN.
"""

from __future__ import annotations

import argparse
import copy
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from supermvs_deploy.config import SPACINGS, STAGE_SCALES, WEIGHTLESS, ModelConfig
from supermvs_deploy.errors import OptionsError, SceneError, SupermvsError
from supermvs_deploy.evaluate import sparsification_ratio
from supermvs_deploy.formats import json_text, read_depth_pfm, write_bytes_atomic
from supermvs_deploy.prepare import network_size, prepare_view, stage_projections
from supermvs_deploy.scene import Camera, read_image_u8, read_mask, read_scene
from supermvs_deploy.synth import SynthOptions, render
from supermvs_export.checkpoint import (calibrate_batchnorm, load_model, save_checkpoint, saved_config,
                                         with_graph_options)
from supermvs_export.network import SuperMVS

from relief_scenes import ReliefOptions, render_relief  # tools/, beside this file

STAGE_WEIGHTS = (0.25, 0.5, 1.0, 2.0)
ERROR_UNITS = 512.0           # loss measures depth error in 1/512 of the depth range
TRAIN_SEED_STRIDE = 1_000_000  # scene seeds for training: seed * stride + index
HELDOUT_SEED_BASE = 900_000_000  # held-out scenes; the demo uses DEMO_SEED_BASE and above
RELIEF_HELDOUT_SEEDS = (1, 2)    # the second generator's held-out scenes (README's figures use 3, 11, 42)
POOL = 24
# What a resumed run (last.pt) must be given again: the data, the losses and the optimiser's settings
# (--steps, --stop-at, --minutes, --eval-every and the held-out sets may change between sessions).
RUN_OPTIONS = ("size", "views", "mix", "seed", "lr", "ce_weight", "flat_weight", "l1_beta", "backdrop_margin",
               "synth_style", "batchnorm", "uniform")
NEW_SCENE_EVERY = 10  # steps (of all sources) per new synthetic scene: rendering costs about 2 steps
CALIBRATION_OFFSET = 500_000  # training-stream scene indices past any run's reach, for BatchNorm statistics
RENDER_SIZES = ((128, 192), (256, 320), (384, 512), (512, 640))  # training crops come from all of these
SHARED = Path(__file__).resolve().parents[1].parent / "shared"
TRAIN_DATA = SHARED / "data" / "train"
HOLO_VAL_FRAMES = 36          # the last frames of the HoloLens training sequence: validation only
HOLO_STRIDES = (1, 2, 3, 4, 5)  # frame strides of HoloLens training sources (sequence_views)
# A loose range as users of the sensor give it (the evaluation scene's cameras say 0.5-7 m), where the
# training frames' ranges are their own ground truth's: the held-out set "hololens_loose" uses it.
HOLO_LOOSE_RANGE = (0.5, 7.0)
DTU_VAL_SCAN = "dtu-scan106"  # held out of training, scored against the teacher's pseudo-labels
BF16_MAX_PIXELS = 192 * 256   # larger bf16 crops crash torch's CPU backward (see main)
HALO_RING = 16                # px around the held-out DTU masks (at 576x768) where the halo of object depth lies
BACKDROP_MARGIN = 0.02        # share of the width around a DTU object mask that is neither object nor backdrop


# ---------------------------------------------------------------- samples


@dataclass
class Views:
    """Views of one sample before cropping: images ``(V, H, W, 3)`` float32 in [0, 1], cameras
    (view 0 the reference), ground-truth depth ``(H, W)`` (0 = unknown) and, for synthetic scenes,
    ``no_surface`` ``(H, W)``: pixels whose ray meets nothing (None where unknown)."""

    images: np.ndarray
    cams: list
    gt: np.ndarray
    no_surface: np.ndarray | None = None


def read_depth_map(path, png_scale: float = 0.001) -> np.ndarray:
    """A depth map ``(H, W)`` float32 in scene units, 0 where unknown: PFM as stored, or a 16-bit
    PNG of integers times ``png_scale`` (HoloLens and most RGB-D sensors: millimetres, so 0.001 for metres)."""
    import cv2

    path = Path(path)
    if path.suffix == ".pfm":
        return read_depth_pfm(path)
    raw = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if raw is None or raw.dtype != np.uint16 or raw.ndim != 2:
        raise SceneError(path, "unreadable (missing, truncated) or not a one-channel 16-bit PNG depth map")
    return np.where(raw > 0, raw.astype(np.float32) * png_scale, 0).astype(np.float32)


def pick_views(pairs: dict, ref: int, views: int, allowed=None) -> list[int]:
    """The reference and its best ``views - 1`` sources (from ``allowed`` when given), padded by
    repeating the best source: a batch needs one number of views (``supermvs-infer`` pads nothing)."""
    srcs = [s for s, _ in pairs[ref] if allowed is None or s in allowed][: views - 1]
    srcs += [srcs[0]] * (views - 1 - len(srcs))
    return [ref] + srcs


def sequence_views(ids: list[int], ref: int, views: int, stride: int) -> list[int]:
    """The reference and ``views - 1`` frames of a video sequence (``ids`` in capture order) at
    multiples of ``stride`` positions in ``ids`` from it, nearest first, alternating sides: ``ref,
    ref - s, ref + s, ref - 2s, ...``, padded by repeating the nearest where the sequence is too short.

    Consecutive video frames have small baselines; a photo set (or a sequence subsampled, as
    hololens-000 is every third frame) has larger ones. Trained on the best-ranked neighbours
    only, the network's gross errors on held-out HoloLens frames went from 3.4 % of pixels to
    8.3 % with every third frame as sources, while the teacher's median did not move (1.58 -> 1.59 %).
    """
    at = ids.index(ref)
    out = [ref]
    k = 1
    while len(out) < views and (at - k * stride >= 0 or at + k * stride < len(ids)):
        for j in (at - k * stride, at + k * stride):
            if 0 <= j < len(ids) and len(out) < views:
                out.append(ids[j])
        k += 1
    if len(out) == 1:
        raise ValueError(f"view {ref}: no other frame in the sequence")
    return out + [out[1]] * (views - len(out))


def crop_views(v: Views, crop: tuple[int, int], rng) -> Views:
    """The same random ``crop`` window of every view (intrinsics shifted to match).

    Sources are not re-centred on where the reference window falls in them: with windows that
    follow the reference (geometrically right: a winner-take-all over the same inputs finds the
    depth as well as on whole images), the network failed on most DTU crops (median error 30-40 %
    of the range, against 1-5 % with one window, held-out DTU crops at 0.6 scale), and in training
    it never learnt them.
    """
    ch, cw = crop
    h, w = v.images.shape[1:3]
    top, left = int(rng.integers(h - ch + 1)), int(rng.integers(w - cw + 1))
    ns = v.no_surface[top: top + ch, left: left + cw] if v.no_surface is not None else None
    return Views(np.ascontiguousarray(v.images[:, top: top + ch, left: left + cw]),
                 [c.cropped(left, top) for c in v.cams], v.gt[top: top + ch, left: left + cw], ns)


def photometric_jitter(images: np.ndarray, rng, jpeg: bool) -> np.ndarray:
    """Per view: exposure (gain, gamma), colour balance, sensor noise, sometimes blur and JPEG."""
    import cv2

    out = []
    for img in images:
        img = np.clip(img, 0, 1) ** rng.uniform(0.8, 1.25)
        img = img * rng.uniform(0.7, 1.3) * rng.uniform(0.93, 1.07, size=3)
        img = img + rng.normal(0, rng.uniform(0, 0.02), size=img.shape)
        img = np.clip(img, 0, 1).astype(np.float32)
        if rng.random() < 0.15:
            img = cv2.GaussianBlur(img, (0, 0), rng.uniform(0.3, 1.0))
        if jpeg and rng.random() < 0.5:
            ok, buf = cv2.imencode(".jpg", (img * 255 + 0.5).astype(np.uint8), [cv2.IMWRITE_JPEG_QUALITY,
                                                                                int(rng.integers(50, 96))])
            img = cv2.imdecode(buf, cv2.IMREAD_UNCHANGED).astype(np.float32) / 255.0
        out.append(img)
    return np.stack(out)


def to_inputs(v: Views, dmin=None, dmax=None):
    """Network inputs (batch of 1) and targets: ``(images, proj, kinv, dmin, dmax)``, gt ``(1, H, W)``
    and no_surface ``(1, H, W)`` (all False where unknown)."""
    cam = v.cams[0]
    dmin = cam.depth_min if dmin is None else dmin
    dmax = cam.depth_max if dmax is None else dmax
    proj, kinv = stage_projections(cam, v.cams[1:])
    ns = v.no_surface if v.no_surface is not None else np.zeros(v.gt.shape, bool)
    return ((torch.from_numpy(np.ascontiguousarray(v.images, dtype=np.float32)).permute(0, 3, 1, 2)[None],
             torch.from_numpy(proj)[None], torch.from_numpy(kinv)[None],
             torch.tensor([dmin], dtype=torch.float32), torch.tensor([dmax], dtype=torch.float32)),
            torch.from_numpy(np.ascontiguousarray(v.gt, dtype=np.float32))[None],
            torch.from_numpy(np.ascontiguousarray(ns))[None])


def loosened_range(cam: Camera, rng) -> tuple[float, float]:
    """The depth range as loose as users give it: widened by up to 30 % of the span below and 60 % above."""
    span = cam.depth_max - cam.depth_min
    return (max(cam.depth_min - rng.uniform(0, 0.3) * span, 0.3 * cam.depth_min),
            cam.depth_max + rng.uniform(0, 0.6) * span)


def training_sample(v: Views, crop, rng, jpeg: bool):
    v = crop_views(v, crop, rng)
    v.images = photometric_jitter(v.images, rng, jpeg)
    return to_inputs(v, *loosened_range(v.cams[0], rng))


def render_sizes(holds: tuple[int, int]) -> list[tuple[int, int]]:
    """The RENDER_SIZES that hold a crop of size ``holds`` (H, W)."""
    return [s for s in RENDER_SIZES if s[0] >= holds[0] and s[1] >= holds[1]]


def scene_options(seed: int, height: int | None = None, width: int | None = None, style: str = "classic",
                  textures: tuple = (), holds: tuple[int, int] = (0, 0)) -> SynthOptions:
    """Options of scene ``seed``; without a size, one of RENDER_SIZES that ``holds`` a crop of that
    size (so pixel scales vary)."""
    r = np.random.default_rng([seed, 17])
    if height is None:
        sizes = render_sizes(holds)
        if not sizes:
            raise ValueError(f"no render size holds a {holds[0]}x{holds[1]} crop (sizes: {RENDER_SIZES})")
        height, width = sizes[int(r.integers(len(sizes)))]
    return SynthOptions(views=int(r.integers(6, 10)), height=height, width=width, seed=seed,
                        scale=float(r.choice([1.0, 0.01, 0.001])), objects=int(r.integers(3, 9)),
                        azimuth_step=float(r.uniform(5.0, 11.0)), style=style, textures=textures)


def synth_views(scene, ref: int, views: int) -> Views:
    ids = pick_views(scene.pairs, ref, views)
    gt = scene.depths[ref]
    return Views(np.stack([scene.images[i] for i in ids]).astype(np.float32), [scene.cameras[i] for i in ids],
                 gt, gt <= 0)


def make_sample(scene, ref: int, views: int, rng=None, crop: tuple[int, int] | None = None):
    """Network inputs and ground truth for one reference of a rendered scene (whole, or a jittered crop)."""
    v = synth_views(scene, ref, views)
    if rng is None or crop is None:
        inputs, gt, _ = to_inputs(v)
        return inputs, gt
    inputs, gt, _ = training_sample(v, crop, rng, jpeg=True)
    return inputs, gt


class SynthSource:
    """A stream of rendered scenes: a pool of the last POOL, a new one every NEW_SCENE_EVERY steps."""

    def __init__(self, seed: int, style: str, textures: tuple):
        self.seed, self.style, self.textures = seed, style, textures
        self.pool: dict = {}

    def scene(self, index, crop):
        return render(scene_options(self.seed * TRAIN_SEED_STRIDE + index, style=self.style, textures=self.textures,
                                    holds=crop))

    def sample(self, step, rng, crop, views):
        # one of the last POOL scenes, rendered on first use: a resumed run draws what an unbroken one does
        index = step // NEW_SCENE_EVERY
        first = max(0, index - POOL + 1)
        pick = first + int(rng.integers(index + 1 - first))
        if pick not in self.pool:
            self.pool[pick] = self.scene(pick, crop)
        for old in [i for i in self.pool if i < first]:
            del self.pool[old]
        scene = self.pool[pick]
        refs = [r for r in scene.pairs if scene.pairs[r]]
        return training_sample(synth_views(scene, refs[int(rng.integers(len(refs)))], views), crop, rng, jpeg=True)

    def whole(self, i, views):
        scene = render(scene_options(self.seed * TRAIN_SEED_STRIDE + CALIBRATION_OFFSET + i, style=self.style,
                                     textures=self.textures))
        refs = [r for r in scene.pairs if scene.pairs[r]]
        return to_inputs(synth_views(scene, refs[i % len(refs)], views))


class RealSource:
    """Real views with per-view depth (sensor ground truth or pseudo-labels) from MVSNet-layout scenes.

    ``scenes``: ``(scene_dir, depth_dir, suffix[, mask_dir])`` per scene. With ``mask_dir`` (object
    masks, object > 0: DTU), pixels farther than ``BACKDROP_MARGIN`` of the image width from the
    object are ``no_surface``, so a blank backdrop is trained to read "no idea" (the flat term);
    the margin keeps object edges, where masks are loose, out of it. ``views_allowed``: which of each scene's
    view ids may be references (None: all). Views are resized by a random factor in ``scales`` first.
    ``margin``: that share (None: ``BACKDROP_MARGIN``).
    ``strides``: for video sequences (views in capture order), the frame strides sources are drawn
    at (:func:`sequence_views`), one picked at random per sample; None: the scene's pair ranking.
    16-bit PNG depth is read as integers times ``png_scale`` (millimetres to metres by default). Views
    with depth on less than ``min_labelled`` of their pixels are not used as references.
    """

    def __init__(self, scenes, views_allowed=None, scales=(0.5, 1.0), png_scale: float = 0.001,
                 min_labelled: float = 0.02, strides: tuple[int, ...] | None = None, margin: float | None = None):
        self.png_scale = png_scale
        self.margin = margin
        self.strides = strides
        self.entries = []
        for i, (root, depth_dir, suffix, *mask_dir) in enumerate(scenes):
            scene = read_scene(root)
            allowed = None if views_allowed is None else views_allowed[i]
            ids = [v for v in scene.ids if (allowed is None or v in allowed)
                   and (Path(depth_dir) / f"{v:08d}{suffix}").is_file()
                   and (read_depth_map(Path(depth_dir) / f"{v:08d}{suffix}", png_scale) > 0).mean() >= min_labelled]
            self.entries.append((scene, Path(depth_dir), suffix, ids, Path(mask_dir[0]) if mask_dir else None))
        self.scales = scales
        self.images: dict = {}

    def _image(self, scene, vid):
        key = (scene.root, vid)
        if key not in self.images:
            if len(self.images) > 600:
                self.images.pop(next(iter(self.images)))
            self.images[key] = read_image_u8(scene.views[vid].image_path)
        return self.images[key]

    def views(self, entry, ref, views, scale=None, size=None, stride=None) -> Views:
        """The sample of ``ref``: resized by ``scale``, or prepared to ``size`` as infer does;
        sources by the scene's pair ranking, or ``stride`` frames apart along the sequence."""
        import cv2

        scene, depth_dir, suffix, refs, mask_dir = entry
        # Along the sequence, sources come from the same split as the reference (training or validation).
        ids = pick_views(scene.pairs, ref, views) if stride is None else sequence_views(refs, ref, views, stride)
        gt = read_depth_map(depth_dir / f"{ref:08d}{suffix}", self.png_scale)
        backdrop = None if mask_dir is None else mask_to_backdrop(read_mask(mask_dir / f"{ref:08d}.png"), self.margin)
        imgs, cams = [], []
        for i in ids:
            img = self._image(scene, i).astype(np.float32) / 255.0
            cam = scene.views[i].camera
            if size is None:
                h, w = img.shape[:2]
                nh, nw = max(int(round(h * scale)), 1), max(int(round(w * scale)), 1)
                img = cv2.resize(img, (nw, nh), interpolation=cv2.INTER_AREA if scale < 1 else cv2.INTER_LINEAR)
                cam = cam.scaled(nw / w, nh / h)
                if i == ref:
                    gt = cv2.resize(gt, (nw, nh), interpolation=cv2.INTER_NEAREST_EXACT)  # centres as the camera's
                    if backdrop is not None:
                        backdrop = cv2.resize(backdrop.view(np.uint8), (nw, nh),
                                              interpolation=cv2.INTER_NEAREST_EXACT).astype(bool)
            else:
                if i == ref:
                    gt, _ = prepare_view(gt, cam, size, nearest=True)
                    if backdrop is not None:
                        backdrop = prepare_view(backdrop.astype(np.float32), cam, size, nearest=True)[0] > 0.5
                img, cam = prepare_view(img, cam, size)
            imgs.append(img)
            cams.append(cam)
        return Views(np.stack(imgs), cams, gt, backdrop)

    def sample(self, step, rng, crop, views):
        entry = self.entries[int(rng.integers(len(self.entries)))]
        ref = entry[3][int(rng.integers(len(entry[3])))]
        scene = entry[0]
        h, w = self._image(scene, ref).shape[:2]
        lo = max(self.scales[0], crop[0] / h, crop[1] / w)
        stride = None if self.strides is None else int(rng.choice(self.strides))
        v = self.views(entry, ref, views, scale=float(rng.uniform(lo, max(lo, self.scales[1]))), stride=stride)
        return training_sample(v, crop, rng, jpeg=False)

    def whole(self, i, views):
        entry = self.entries[i % len(self.entries)]
        ref = entry[3][(i * 7) % len(entry[3])]
        img = self._image(entry[0], ref)
        return to_inputs(self.views(entry, ref, views, size=network_size(*img.shape[:2], (512, 768))))


def mask_to_near(mask: np.ndarray, radius: int, round_: bool) -> np.ndarray:
    """``(H, W)`` bool: the pixels within ``radius`` px of an object pixel of ``mask`` ``(H, W)``, the
    object's own included: within a disc (``round_``) or a square (8-connected steps)."""
    import cv2

    side = 2 * radius + 1
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE if round_ else cv2.MORPH_RECT, (side, side))
    return cv2.dilate(mask.astype(np.uint8), kernel) > 0


def mask_to_backdrop(mask: np.ndarray, margin: float | None = None) -> np.ndarray:
    """Backdrop ``(H, W)`` bool: pixels farther than ``margin`` (share of the width, default
    ``BACKDROP_MARGIN``) from every object pixel of ``mask`` ``(H, W)``."""
    margin = BACKDROP_MARGIN if margin is None else margin
    return ~mask_to_near(mask, max(int(round(margin * mask.shape[1])), 1), round_=True)


def mask_to_ring(mask: np.ndarray, width: int) -> np.ndarray:
    """``(H, W)`` bool: the pixels outside ``mask`` ``(H, W)`` within ``width`` px of it (8-connected)."""
    return mask_to_near(mask, width, round_=False) & ~mask.astype(bool)


def holo_split(root=TRAIN_DATA / "hololens-000-train"):
    """HoloLens training-sequence view ids: (training, validation) — the last HOLO_VAL_FRAMES are validation."""
    ids = read_scene(root).ids
    return set(ids[:-HOLO_VAL_FRAMES]), set(ids[-HOLO_VAL_FRAMES:])


def build_sources(mix: dict, seed: int, style: str, pseudo_root: Path, backdrop_margin: float | None = None):
    """The data sources named in ``mix`` (``synth``, ``hololens``, ``dtu``); ``backdrop_margin``: DTU's
    ``margin`` (see :class:`RealSource`)."""
    sources = {}
    holo = TRAIN_DATA / "hololens-000-train"
    dtu = [p for p in sorted(TRAIN_DATA.glob("dtu-scan*")) if p.name != DTU_VAL_SCAN]
    if mix.get("synth"):
        textures = () if style == "classic" else texture_files()
        sources["synth"] = SynthSource(seed, style, textures)
    if mix.get("hololens"):
        train_ids, _ = holo_split(holo)
        sources["hololens"] = RealSource([(holo, holo / "depth_gt", ".png")], [train_ids], scales=(0.45, 1.0),
                                         strides=HOLO_STRIDES)
    if mix.get("dtu"):
        missing = [p.name for p in dtu if not (pseudo_root / p.name / "depth").is_dir()]
        if missing:
            sys.exit(f"{pseudo_root}: no pseudo-labels for {', '.join(missing)} (run tools/pseudo_labels.py)")
        # Small scales: a crop then holds much of the object, as the whole frames deployment sees do.
        sources["dtu"] = RealSource([(p, pseudo_root / p.name / "depth", ".pfm", p / "masks") for p in dtu],
                                    scales=(0.25, 0.8), margin=backdrop_margin)
    return sources


def texture_files() -> tuple:
    """Photographic textures for synthetic scenes: every 8th real training image, never the held-out
    HoloLens frames or DTU scan (their pixels would be trained on through the textures) nor evaluation data."""
    holo = TRAIN_DATA / "hololens-000-train"
    train_ids = holo_split(holo)[0] if holo.is_dir() else set()  # synthetic runs need no real data
    files = [f for f in sorted((holo / "images").glob("*.jpg")) if int(f.stem) in train_ids][::8]
    for scan in sorted(TRAIN_DATA.glob("dtu-scan*")):
        if scan.name != DTU_VAL_SCAN:
            files += sorted((scan / "images").glob("*.jpg"))[::8]
    return tuple(str(f) for f in files)


# ---------------------------------------------------------------- loss


def stage_residuals(depths, gt, dmin, dmax):
    """Per stage: ``(error, mask)``, the depth error as a share of the range ``(B, h, w)`` and the
    pixels whose ground truth lies inside the range, at that stage's resolution."""
    rng = (dmax - dmin).view(-1, 1, 1)
    for depth, scale in zip(depths, STAGE_SCALES):
        g = gt[:, ::scale, ::scale]
        yield (depth.float() - g) / rng, (g > dmin.view(-1, 1, 1)) & (g < dmax.view(-1, 1, 1))


def plane_cross_entropy(prob, hyp, gt, mask):
    """Cross-entropy of ``prob`` ``(B, D, h, w)`` against ``gt`` ``(B, h, w)`` split linearly between
    its two neighbouring hypotheses ``hyp``; over ``mask`` pixels whose ground truth lies between the
    first and last plane. Returns ``(sum, count)``."""
    hyp = hyp.detach().float()
    d = hyp.shape[1]
    idx = (hyp <= gt.unsqueeze(1)).sum(1) - 1  # plane just below gt, -1 if none
    inside = mask & (idx >= 0) & (idx <= d - 2)
    lo_i = idx.clamp(0, d - 2).unsqueeze(1)
    lo, hi = hyp.gather(1, lo_i), hyp.gather(1, lo_i + 1)
    w_hi = ((gt.unsqueeze(1) - lo) / (hi - lo).clamp_min(1e-12)).clamp(0, 1)
    logp = prob.float().clamp_min(1e-6).log()
    ce = -((1 - w_hi) * logp.gather(1, lo_i) + w_hi * logp.gather(1, lo_i + 1)).squeeze(1)
    return ce[inside].sum(), int(inside.sum())


def cells_all(mask, scale: int):
    """``(B, H/scale, W/scale)``: the ``scale`` x ``scale`` cells of the bool ``mask`` ``(B, H, W)`` whose pixels
    are all set. A stage-1 cell that straddles a silhouette holds object, so it is not backdrop."""
    if scale == 1:
        return mask
    return F.max_pool2d((~mask).float().unsqueeze(1), scale).squeeze(1) == 0


def stage_losses(depths, vols, gt, no_surface, dmin, dmax, ce_weight: float, flat_weight: float, l1_beta: float = 1.0):
    """Per stage given (``depths`` may hold the first stages only): (loss term, median |error| as a
    share of the range) over valid pixels; the smooth L1 is quadratic below ``l1_beta`` units
    (1/ERROR_UNITS of the range); the flat term on cells wholly ``no_surface`` (:func:`cells_all`)."""
    out = []
    for k, ((err, mask), (prob, hyp)) in enumerate(zip(stage_residuals(depths, gt, dmin, dmax), vols)):
        scale = STAGE_SCALES[k]
        loss = depths[k].sum() * 0.0
        med = float("nan")
        if mask.any():
            loss = loss + F.smooth_l1_loss(err[mask] * ERROR_UNITS, torch.zeros_like(err[mask]), beta=l1_beta)
            med = float(err[mask].detach().abs().median())
            if ce_weight:
                total, count = plane_cross_entropy(prob, hyp, gt[:, ::scale, ::scale], mask)
                if count:
                    loss = loss + ce_weight * total / count
        bg = cells_all(no_surface, scale)
        if flat_weight and bg.any():
            flat = -prob.float().clamp_min(1e-6).log().mean(1) - math.log(prob.shape[1])
            loss = loss + flat_weight * flat[bg].mean()
        out.append((loss, med))
    return out


# ---------------------------------------------------------------- evaluation


HELDOUT_SETS = ("synth", "relief", "hololens", "dtu")


def parse_heldout(text: str) -> tuple[str, ...]:
    """``--heldout``: comma-separated names of :data:`HELDOUT_SETS`, or ``none``."""
    names = tuple(text.split(","))
    unknown = sorted(set(names) - {*HELDOUT_SETS, "none"})
    if unknown:
        raise argparse.ArgumentTypeError(f"unknown sets {', '.join(unknown)} (of {', '.join(HELDOUT_SETS)}, or none)")
    return names


def heldout_sets(views: int, pseudo_root: Path, names=HELDOUT_SETS, synth_size=(512, 640)):
    """Validation samples: synthetic scenes (classic and varied, ``synth_size`` HxW), scenes of the second generator
    (``relief_scenes``, never trained on), held-out HoloLens frames, the held-out DTU scan (against
    its pseudo-labels, with its object mask and the ``HALO_RING`` px ring around it); those of ``names``
    whose data is here."""
    def samples(scene):  # the first two references with sources, whole
        refs = [r for r in scene.pairs if scene.pairs[r]][:2]
        return [to_inputs(synth_views(scene, ref, views))[:2] for ref in refs]

    sets = {"synth": []}
    for i, style in enumerate(("classic", "varied") if "synth" in names else ()):
        sets["synth"] += samples(render(scene_options(HELDOUT_SEED_BASE + i, *synth_size, style=style,
                                                      textures=texture_files() if style == "varied" else ())))
    if "relief" in names:
        sets["relief"] = [x for seed in RELIEF_HELDOUT_SEEDS
                          for x in samples(render_relief(ReliefOptions(views=views, seed=seed)))]
    holo = TRAIN_DATA / "hololens-000-train"
    if "hololens" in names and holo.is_dir():
        _, val = holo_split(holo)
        src = RealSource([(holo, holo / "depth_gt", ".png")], [val])
        entry = src.entries[0]
        refs = sorted(val)[::6]
        sets["hololens"] = [to_inputs(src.views(entry, r, views, size=(320, 512)))[:2] for r in refs]
        # The same frames with every third frame as sources: the baselines of a subsampled sequence;
        # and those again with the loose range (errors are shares of that range).
        wide = [src.views(entry, r, views, size=(320, 512), stride=3) for r in refs]
        sets["hololens_wide"] = [to_inputs(v)[:2] for v in wide]
        sets["hololens_loose"] = [to_inputs(v, *HOLO_LOOSE_RANGE)[:2] for v in wide]
    dtu = TRAIN_DATA / DTU_VAL_SCAN
    if "dtu" in names and (pseudo_root / DTU_VAL_SCAN / "depth").is_dir():
        src = RealSource([(dtu, pseudo_root / DTU_VAL_SCAN / "depth", ".pfm")])
        entry = src.entries[0]
        sets["dtu"] = []
        for r in entry[3][::16]:
            v = src.views(entry, r, views, size=(576, 768))
            mask = read_mask(dtu / "masks" / f"{r:08d}.png").astype(np.float32)
            mask, _ = prepare_view(mask, entry[0].views[r].camera, (576, 768), nearest=True)
            sets["dtu"].append(to_inputs(v)[:2] + (mask > 0, mask_to_ring(mask > 0, HALO_RING)))
    return sets


def evaluate(model, sets) -> dict:
    """Held-out figures (fp32): synthetic per-stage medians; real median error, share within 1 % of
    the range and the sparsification ratio of the final confidence (lower is better); with an object
    mask (DTU) the shares of the background, and of its ring ``HALO_RING`` px wide around the
    object (where fusion's halo comes from), whose confidence exceeds 0.5 (fusion's default)."""
    model.eval()
    rec = {}
    with torch.no_grad():
        per_stage = [[] for _ in STAGE_SCALES]
        for inputs, gt in sets["synth"]:
            depths, _ = model(*inputs)
            for k, (err, mask) in enumerate(stage_residuals(depths, gt, inputs[3], inputs[4])):
                per_stage[k].append(float(err[mask].abs().median()))
        if sets["synth"]:
            rec["synth_median"] = [round(float(np.median(x)), 5) for x in per_stage]
        for name in [n for n in sets if n != "synth"]:  # the relief and real sets heldout_sets built
            errs, confs, bg, halo = [], [], [], []
            for item in sets[name]:
                (inputs, gt), extra = item[:2], item[2:]
                depths, cs = model(*inputs)
                err, mask = list(stage_residuals(depths, gt, inputs[3], inputs[4]))[-1]
                errs.append(err[mask].abs().numpy())
                confs.append(cs[-1][mask].numpy())
                if extra:
                    sure = cs[-1][0].numpy() > 0.5
                    bg.append(sure[~extra[0]])
                    halo.append(sure[extra[1]])
            e, c = np.concatenate(errs), np.concatenate(confs)
            rec[name] = {"median": round(float(np.median(e)), 5), "within_1pct": round(float((e < 0.01).mean()), 4),
                         "sparsification": round(sparsification_ratio(e, c), 4)}
            if bg:
                rec[name]["background_confident"] = round(float(np.concatenate(bg).mean()), 4)
                rec[name]["halo_confident"] = round(float(np.concatenate(halo).mean()), 4)
    return rec


def trains_bf16() -> bool:
    """Whether ``--precision auto`` trains in bf16 here: only on a CPU with AMX.

    On an AVX512-BF16 CPU without AMX (an AMD EPYC) a bf16 step took 8.7 s against fp32's 4.2 s
    (192x256), and a 3D convolution's bf16 backward gave weight gradients of 1e35 on the first
    steps from random weights; with AMX (a Xeon) bf16 took 0.9 s a step.
    """
    return bool(getattr(torch.cpu, "_is_amx_tile_supported", lambda: False)())


def optimizer_step(model, opt, loss, max_norm: float = 5.0) -> bool:
    """Back-propagate ``loss`` and step, with the gradient norm clipped to ``max_norm``.

    Skipped (weights and optimizer state untouched) where the loss or the gradient norm is not
    finite: clipping an infinite norm multiplies the gradient by 0, which makes NaN of any infinite
    entry. Returns whether the step was taken.
    """
    opt.zero_grad(set_to_none=True)
    if not torch.isfinite(loss):
        return False
    loss.backward()
    norm = torch.nn.utils.clip_grad_norm_(model.parameters(), max_norm)
    if not torch.isfinite(norm):
        opt.zero_grad(set_to_none=True)
        return False
    opt.step()
    return True


def trained_parameters(model, stages: int) -> list:
    """The parameters trained when only the first ``stages`` stages are (``--train-stages``): their
    cost regularisation and the hypothesis nets feeding stages 2..``stages``; the others stop
    taking gradients. All of them for every stage."""
    if stages == len(model.stages):
        return list(model.parameters())
    keep = [p for m in list(model.stages[:stages]) + list(model.hypotheses[:stages - 1]) for p in m.parameters()]
    ids = {id(p) for p in keep}
    for p in model.parameters():
        p.requires_grad_(id(p) in ids)
    return keep


def train_mode(model, frozen_bn: bool):
    """Training mode; with ``frozen_bn`` BatchNorm keeps normalising with its stored statistics.

    Training sees one crop per step, so BatchNorm in training mode normalises every crop by its
    own statistics while deployment uses stored averages: on the held-out DTU scan that mismatch
    was the difference between 0.4 % and 3.5 % median error (a DTU frame is mostly backdrop, a
    crop mostly object). Frozen, training and deployment normalise alike.
    """
    model.train()
    if frozen_bn:
        for m in model.modules():
            if isinstance(m, torch.nn.modules.batchnorm._BatchNorm):
                m.eval()
    return model


def mix_batches(sources: dict, per_source: int, views: int):
    """``per_source`` whole samples of each data source (the cameras' own depth ranges, no jitter)."""
    for i in range(per_source):
        for src in sources.values():
            yield src.whole(i, views)[0]


def recalibrate(model, sources: dict, per_source: int, views: int):
    """A copy of ``model`` whose BatchNorm statistics are the plain average over :func:`mix_batches`, in eval mode.

    With ``--batchnorm batch`` training normalises each crop with its own statistics while the
    running averages kept for inference follow the last few bf16 crops with loosened ranges;
    deployment uses statistics averaged over whole samples instead.
    """
    model = copy.deepcopy(model)
    calibrate_batchnorm(model, mix_batches(sources, per_source, views))
    return model


# ---------------------------------------------------------------- main


def parse_hw(text: str) -> tuple[int, int]:
    """``"HxW"`` as ``(H, W)``, both positive multiples of 64 (the network's); an argparse type's
    fault (:class:`argparse.ArgumentTypeError`, whose message argparse shows) otherwise."""
    try:
        h, w = (int(x) for x in text.split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text}: expected HxW, e.g. 128x192") from None
    if h <= 0 or w <= 0 or h % 64 or w % 64:
        raise argparse.ArgumentTypeError(f"{text}: both sides must be positive multiples of 64")
    return h, w


def hw_text(text: str) -> str:
    """An argparse type: ``text`` as given (run records keep it so) once :func:`parse_hw` takes it."""
    parse_hw(text)
    return text


def parse_share(text: str) -> float:
    """A share in (0, 1), for argparse (which turns the ValueError into a usage line)."""
    value = float(text)
    if not 0 < value < 1:  # NaN too
        raise argparse.ArgumentTypeError(f"{text}: a share in (0, 1)")
    return value


def parse_mix(text: str) -> dict:
    mix = {}
    for part in text.split(","):
        name, _, w = part.partition("=")
        if name not in ("synth", "hololens", "dtu"):
            raise argparse.ArgumentTypeError(f"--mix: unknown source {name!r} (synth, hololens, dtu)")
        mix[name] = float(w or 1)
        if not 0 <= mix[name] < math.inf:  # NaN too
            raise argparse.ArgumentTypeError(f"--mix: {name}'s weight must be finite and not negative, got {w}")
    if not sum(mix.values()) > 0:
        raise argparse.ArgumentTypeError("--mix: the weights add up to 0")
    return mix


def run_option_text(name: str, value) -> str:
    """A RUN_OPTIONS value as it is typed: ``--mix synth=0.4,dtu=0.6``, ``--uniform`` or its absence."""
    if name == "mix":
        value = ",".join(f"{k}={v:g}" for k, v in value.items())
    elif isinstance(value, bool):
        return option_flag(name) if value else f"no {option_flag(name)}"
    return f"{option_flag(name)} {value}"


def option_flag(field: str) -> str:
    """The command-line option of a ``ModelConfig`` field: ``--min-seen-sources`` for ``min_seen_sources``."""
    return "--" + field.replace("_", "-")


def per_stage_parser(field: str, example: str, kind=int):
    """An argparse type for the per-stage ``ModelConfig`` field ``field`` (values of ``kind``, one per
    stage, like ``example``), checked as ``ModelConfig`` checks it."""
    option = option_flag(field)
    what = "whole numbers" if kind is int else "numbers"

    def parse(text: str) -> tuple:
        try:
            values = tuple(kind(x) for x in text.split(","))
            ModelConfig(**{field: values}).validate()
        except ValueError:
            raise argparse.ArgumentTypeError(f"{option}: expected {what} like {example}, got {text!r}") from None
        except OptionsError as exc:
            raise argparse.ArgumentTypeError(f"{option} {text}: {exc}") from None
        return values
    return parse


parse_window = per_stage_parser("regression_window", "2,0,0,0")
parse_min_seen = per_stage_parser("min_seen_sources", "1,1,0,0")
parse_ranges = per_stage_parser("ranges", "1,0.3,0.12,0.03", float)


# Each weightless ModelConfig field's command-line option (``option_flag``): argparse keywords, what it
# sets, and the paper's value.
GRAPH_OPTIONS = {
    "regression_window": ({"type": parse_window}, "per stage, regress depth over the planes within this many "
                          "of the most probable (e.g. 2,0,0,0; 0 = all planes)", "all planes"),
    "initial_spacing": ({"choices": SPACINGS}, "stage 1's planes evenly in depth or in log depth", "depth"),
    "later_spacing": ({"choices": SPACINGS}, "stages 2-4's hypothesis spans as a share of the range in depth "
                      "or in log depth (proportional to the previous stage's depth)", "depth"),
    "ranges": ({"type": parse_ranges}, "per stage, the hypotheses' span as a share of the range "
               "(e.g. 1,0.3,0.12,0.03)", "the paper's 1,0.38,0.16,0.04"),
    "min_seen_sources": ({"type": parse_min_seen}, "per stage, the cost variance over the sources that see "
                         "each sample where at least this many do (e.g. 1,1,0,0; 0 = over all views, the "
                         "paper's)", "all zeros"),
}


def add_graph_options(ap, default: str):
    """One option per ``WEIGHTLESS`` field, each defaulting to ``None``; ``default`` says in the help
    what ``None`` means (``{paper}`` stands for the paper's value)."""
    for name in WEIGHTLESS:
        kind, what, paper = GRAPH_OPTIONS[name]
        ap.add_argument(option_flag(name), default=None, **kind, help=f"{what}; default: {default.format(paper=paper)}")


def option_text(value) -> str:
    """A configuration value as its command-line option spells it."""
    return ",".join(map(str, value)) if isinstance(value, tuple) else str(value)


def save_snapshot(path: Path, model, step: int, meta: dict):
    """Float16 weights and the step, small enough to commit; resumed with a fresh optimizer."""
    state = {k: (v.half() if v.is_floating_point() else v) for k, v in model.state_dict().items()}
    tmp = Path(str(path) + ".tmp")
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save({"model": state, "step": step, "config": model.cfg.to_dict(), "meta": meta}, str(tmp))
    tmp.replace(path)


def main(argv=None):
    try:
        return train(argv)
    except SupermvsError as exc:  # a damaged training file or checkpoint: one line naming it
        sys.exit(str(exc))


def train(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--init", type=Path, default=None, help="start from this checkpoint's weights")
    ap.add_argument("--uniform", action="store_true", help="train the all-uniform ablation (US)")
    add_graph_options(ap, "a resumed run's, else the --init checkpoint's, else {paper}")
    ap.add_argument("--mix", type=parse_mix, default=parse_mix("synth=0.4,hololens=0.3,dtu=0.3"))
    ap.add_argument("--synth-style", choices=["classic", "varied"], default="varied")
    ap.add_argument("--pseudo", type=Path, default=Path("train/pseudo"), help="tools/pseudo_labels.py outputs")
    ap.add_argument("--steps", type=int, default=12000)
    ap.add_argument("--minutes", type=float, default=None, help="stop (resumably) after this much wall time")
    ap.add_argument("--stop-at", type=int, default=None,
                    help="stop (resumably) at this step; the schedule still runs to --steps")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--size", default="128x192", type=hw_text, help="training size HxW (multiples of 64)")
    ap.add_argument("--views", type=int, default=5)
    ap.add_argument("--lr", type=float, default=1e-3)
    ap.add_argument("--ce-weight", type=float, default=0.5)
    ap.add_argument("--flat-weight", type=float, default=0.1)
    ap.add_argument("--backdrop-margin", type=parse_share, default=BACKDROP_MARGIN,
                    help="DTU pixels farther than this share of the width from the object mask are backdrop "
                         "(the flat term); nearer ones, outside the mask, are left unsupervised")
    ap.add_argument("--train-stages", type=int, choices=range(1, len(STAGE_SCALES) + 1), default=None,
                    help="train only the first N stages (their cost regularisation and, from stage 2, SampleNet) "
                         "on their own losses; the features and later stages stay as they are (with --init and "
                         "frozen BatchNorm only). Default: a resumed run's, else all")
    ap.add_argument("--l1-beta", type=float, default=1.0,
                    help="the smooth L1's quadratic zone, in 1/512 of the range (1 = 0.2 %%: where fine errors live)")
    ap.add_argument("--eval-every", type=int, default=1000)
    ap.add_argument("--heldout", default=",".join(HELDOUT_SETS), type=parse_heldout,
                    help="validation sets to score at each evaluation, or none (a quick run: no figures logged)")
    ap.add_argument("--heldout-size", default="512x640", type=hw_text,
                    help="the held-out synthetic scenes' size HxW (their figures compare only at one size)")
    ap.add_argument("--precision", choices=["auto", "bf16", "fp32"], default="auto",
                    help="auto: bf16 autocast where the CPU has AMX (trains_bf16) and the crop is within "
                         "BF16_MAX_PIXELS, else fp32")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--calibration-samples", type=int, default=8,
                    help="whole samples per source averaged for the final BatchNorm statistics (2 at interim evaluations)")
    ap.add_argument("--calibrate-batchnorm", action="store_true",
                    help="with --init: set BatchNorm statistics anew on the mix before the first step "
                         "(default: keep the checkpoint's)")
    ap.add_argument("--snapshot", type=Path, default=None, help="also keep a float16 copy here (to commit)")
    ap.add_argument("--batchnorm", choices=["frozen", "batch"], default="frozen",
                    help="frozen: statistics set once on whole samples of the mix, then kept (see train_mode); "
                         "batch: per-crop statistics in training, recalibrated at each evaluation")
    ap.add_argument("--recalibrate-only", action="store_true",
                    help="recalibrate OUT/last.pt, evaluate and save model.pt without training")
    args = ap.parse_args(argv)
    if args.threads:
        torch.set_num_threads(args.threads)
    h, w = parse_hw(args.size)
    if args.precision == "auto":  # bf16 only where it pays and the crop is one it runs at
        args.precision = "bf16" if trains_bf16() and h * w <= BF16_MAX_PIXELS else "fp32"
        print(f"precision: {args.precision}", flush=True)
    if args.precision == "bf16" and h * w > BF16_MAX_PIXELS:
        # torch 2.13's CPU backward crashed the process (segmentation fault) in bf16 from 256x256 and
        # 192x320 crops on, and ran at 192x256; fp32 ran at 256x320, at 5.7 s a step against bf16's 0.8 s at 192x256.
        sys.exit(f"--size {args.size}: bf16 training is limited to {BF16_MAX_PIXELS} pixels here; "
                 "use --precision fp32 for larger crops")
    if args.mix.get("synth") and not render_sizes((h, w)):  # now, not after minutes of set-up
        sys.exit(f"--size {args.size}: no render size holds a {h}x{w} crop (sizes: {RENDER_SIZES})")
    args.out.mkdir(parents=True, exist_ok=True)

    torch.manual_seed(args.seed)
    if args.init is not None:
        model, _ = load_model(args.init)
    else:
        model = SuperMVS(ModelConfig.uniform() if args.uniform else ModelConfig())
        for hyp in model.hypotheses:
            if hyp.samplenet is not None:
                hyp.samplenet.zero_heads()  # start from uniform shares
    last = args.out / "last.pt"
    resume = last if last.exists() else args.snapshot if args.snapshot is not None and args.snapshot.exists() else None
    state = torch.load(resume, map_location="cpu", weights_only=True) if resume else None
    options = {name: getattr(args, name) for name in WEIGHTLESS}  # each has its --option of the same name
    if state is not None:  # these have no weights: the resumed run's own must hold
        saved = saved_config(state, resume)
        for name, value in options.items():
            if value is not None and value != getattr(saved, name):
                sys.exit(f"{resume}: trained with {option_flag(name)} {option_text(getattr(saved, name))}, not "
                         f"{option_text(value)}: leave the option out to resume, or start a new --out")
            options[name] = getattr(saved, name)
    model = with_graph_options(model, **options).float()
    all_stages = len(STAGE_SCALES)
    if state is not None:  # the optimizer's state holds the trained parameters only
        saved_stages = state.get("train_stages", state.get("meta", {}).get("train_stages", all_stages))
        if args.train_stages not in (None, saved_stages):
            sys.exit(f"{resume}: trained with --train-stages {saved_stages}, not {args.train_stages}: "
                     "leave the option out to resume, or start a new --out")
        args.train_stages = saved_stages
    args.train_stages = args.train_stages or all_stages
    if args.train_stages < all_stages and (args.init is None or args.batchnorm == "batch" or args.calibrate_batchnorm):
        # those set every BatchNorm's statistics, the untrained stages' too
        sys.exit(f"--train-stages {args.train_stages}: needs --init and BatchNorm kept as it is (--batchnorm frozen, "
                 "no --calibrate-batchnorm)")
    opt = torch.optim.Adam(trained_parameters(model, args.train_stages), lr=args.lr)
    step = 0
    if resume == last:
        for name, value in state.get("run", {}).items():  # a resumed run is one run: its data and optimisation hold
            if value != getattr(args, name):
                sys.exit(f"{last}: trained with {run_option_text(name, value)}, not "
                         f"{run_option_text(name, getattr(args, name))}: give the same options to resume, or start "
                         "a new --out")
        model.load_state_dict(state["model"])
        opt.load_state_dict(state["optim"])
        step = int(state["step"])
        print(f"resumed from {last} at step {step}", flush=True)
    elif resume is not None:
        model.load_state_dict({k: v.float() if v.is_floating_point() else v for k, v in state["model"].items()})
        step = int(state["step"])
        print(f"resumed from {resume} at step {step} (fresh optimizer)", flush=True)

    sources = build_sources(args.mix, args.seed, args.synth_style, args.pseudo, args.backdrop_margin)
    names = sorted(sources)
    weights = np.array([args.mix[n] for n in names])
    weights = weights / weights.sum()
    frozen = args.batchnorm == "frozen"
    if frozen and step == 0 and (args.init is None or args.calibrate_batchnorm):
        # statistics of the data it will see, once, before any step; --init's own were trained with
        calibrate_batchnorm(model, mix_batches(sources, args.calibration_samples, args.views))
    train_mode(model, frozen)
    sets = heldout_sets(args.views, args.pseudo, args.heldout, parse_hw(args.heldout_size))
    log = open(args.out / "log.jsonl", "a")

    def publish(model, step, samples):
        """Log held-out errors (recalibrating BatchNorm first unless frozen), save model.pt and model_stepN.pt."""
        final = copy.deepcopy(model).eval() if frozen else recalibrate(model, sources, samples, args.views)
        rec = {"step": step, "calibration_samples": 0 if frozen else samples, **evaluate(final, sets)}
        print(json_text(rec, indent=None), flush=True)
        log.write(json_text(rec, indent=None) + "\n")
        log.flush()
        meta = {"kind": "trained-mixed", "step": step, "seed": args.seed, "mix": args.mix, "heldout": rec,
                "heldout_size": args.heldout_size, "size": args.size, "views": args.views, "uniform": args.uniform, "synth_style": args.synth_style,
                "precision": args.precision, "flat_weight": args.flat_weight, "backdrop_margin": args.backdrop_margin,
                "train_stages": args.train_stages,
                "init": str(args.init) if args.init else None}
        save_checkpoint(args.out / "model.pt", final, meta=meta)
        write_bytes_atomic(args.out / f"model_step{step}.pt", (args.out / "model.pt").read_bytes())
        if args.snapshot is not None:
            save_snapshot(args.snapshot, model, step, meta)

    if args.recalibrate_only:
        publish(model, step, args.calibration_samples)
        return 0
    if args.stop_at is not None and step >= args.stop_at:
        print(f"already at step {step} (--stop-at {args.stop_at})", flush=True)
        return 0
    t_start = t_last = time.time()
    recent: dict = {}  # source -> the last trained stage's training errors since the last log line
    skipped = 0  # steps since the last log line whose loss or gradient was not finite
    while step < args.steps:
        rng = np.random.default_rng([args.seed, step])
        name = names[int(rng.choice(len(names), p=weights))]
        inputs, gt, no_surface = sources[name].sample(step, rng, (h, w), args.views)
        lr = args.lr * (0.1 + 0.9 * 0.5 * (1 + math.cos(math.pi * step / args.steps)))
        for g in opt.param_groups:
            g["lr"] = lr
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=args.precision == "bf16"):
            depths, _, vols = model(*inputs, volumes=True, stages=args.train_stages)
        terms = stage_losses(depths, vols, gt, no_surface, inputs[3], inputs[4], args.ce_weight, args.flat_weight,
                             args.l1_beta)
        loss = sum(wt * t[0] for wt, t in zip(STAGE_WEIGHTS, terms))
        skipped += not optimizer_step(model, opt, loss)
        step += 1
        recent.setdefault(name, []).append(terms[-1][1])
        if step % 20 == 0:
            rec = {"step": step, "source": name, "loss": round(float(loss.detach()), 4), "lr": lr,
                   "train_median_err": [round(t[1], 5) for t in terms],
                   "recent_last_stage_median": {k: round(float(np.nanmedian(v)), 5) for k, v in recent.items()},
                   "s_per_step": round((time.time() - t_last) / 20, 3), "skipped_steps": skipped}
            if skipped == 20:  # nothing is learning: say so where it is seen, not only in the log
                print("warning: the last 20 steps were all skipped (loss or gradient not finite); "
                      "try --precision fp32", file=sys.stderr, flush=True)
            recent, skipped = {}, 0
            t_last = time.time()
            print(json_text(rec, indent=None), flush=True)
            log.write(json_text(rec, indent=None) + "\n")
            log.flush()
        done = (step >= args.steps or (args.stop_at is not None and step >= args.stop_at)
                or (args.minutes and time.time() - t_start > 60 * args.minutes))
        # published before the checkpoint: killed while publishing, the resumed run redoes the steps and publishes
        if step % args.eval_every == 0 or done:
            publish(model, step, args.calibration_samples if done else 2)
            train_mode(model, frozen)
        if step % 100 == 0 or done:
            torch.save({"model": model.state_dict(), "optim": opt.state_dict(), "step": step,
                        "config": model.cfg.to_dict(), "train_stages": args.train_stages,
                        "run": {name: getattr(args, name) for name in RUN_OPTIONS}}, str(last) + ".tmp")
            Path(str(last) + ".tmp").replace(last)
        if done:
            break
    return 0


if __name__ == "__main__":
    sys.exit(main())
